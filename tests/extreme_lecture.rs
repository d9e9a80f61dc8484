//! The lecture's formulas at their extremes (issue 5): `CalcNormal` on collinear,
//! repeated and nearly collinear points, `Imax = 0` (a black material), and vertices
//! with `z_v <= 0` in the lecture's perspective divide.

use glam::DVec3;
use minigl::lecture::geom::{calc_normal, newell, to_screen, to_viewing};
use minigl::lecture::shade::{Illumination, Specular};
use minigl::lecture::{
    parse_des, render_to_image, Light, LightAt, Lighting, Mode, NormalMethod, RenderOptions, Scene,
    View,
};
use std::path::Path;

fn finite(v: DVec3) -> bool {
    v.is_finite()
}

#[test]
fn calc_normal_of_collinear_and_repeated_points_is_zero_never_nan() {
    let p = DVec3::new(1.0, 2.0, 3.0);
    let d = DVec3::new(0.5, -1.0, 2.0);
    let cases = [
        // Collinear: p, p + d, p + 3d.
        (p, p + d, p + 3.0 * d),
        // The middle point beyond the ends.
        (p, p + 3.0 * d, p + d),
        // p1 = p0.
        (p, p, p + d),
        // p2 = p0.
        (p, p + d, p),
        // p1 = p2.
        (p, p + d, p + d),
        // All three the same.
        (p, p, p),
        // All zero.
        (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO),
        // Collinear far from the origin.
        (
            DVec3::splat(1e150),
            DVec3::splat(1e150) + d,
            DVec3::splat(1e150) + 2.0 * d,
        ),
    ];
    for (a, b, c) in cases {
        let n = calc_normal(a, b, c);
        assert_eq!(n, DVec3::ZERO, "CalcNormal({a}, {b}, {c}) = {n}");
        let m = newell(&[a, b, c]);
        assert_eq!(m, DVec3::ZERO, "Newell({a}, {b}, {c}) = {m}");
    }
}

#[test]
fn calc_normal_of_nearly_collinear_points_is_unit_or_zero() {
    // A triangle of base 1 and height h: a unit normal for ordinary h, zero once the
    // height is below the documented threshold (about 2e-9 of the base), never a
    // vector of another length and never NaN.
    for k in 0..=20 {
        let h = 10f64.powi(-k);
        let n = calc_normal(DVec3::ZERO, DVec3::X, DVec3::new(0.5, h, 0.0));
        assert!(finite(n), "h = {h}: {n}");
        assert!(
            n == DVec3::ZERO || (n - DVec3::Z).length() < 1e-12,
            "h = {h}: {n}"
        );
        if k <= 6 {
            assert_eq!(n, DVec3::Z, "h = {h}");
        }
        if k >= 10 {
            assert_eq!(n, DVec3::ZERO, "h = {h}");
        }
    }
    // Tiny and huge but well-shaped triangles keep their normal.
    for s in [1e-60, 1e-30, 1e30, 1e60] {
        let n = calc_normal(DVec3::ZERO, DVec3::X * s, DVec3::Y * s);
        assert!((n - DVec3::Z).length() < 1e-12, "scale {s}: {n}");
    }
    // From 1e±150 on, the squared length of the unscaled cross product would under- or
    // overflow double; the power-of-two prescaling keeps the normal, down to subnormal
    // coordinates and up to the largest finite ones, for both methods.
    for s in [
        1e-150,
        1e150,
        1e-300,
        1e300,
        1e-310,
        f64::MIN_POSITIVE,
        1e307,
    ] {
        let n = calc_normal(DVec3::ZERO, DVec3::X * s, DVec3::Y * s);
        assert_eq!(n, DVec3::Z, "scale {s}");
        let square = [
            DVec3::ZERO,
            DVec3::X * s,
            (DVec3::X + DVec3::Y) * s,
            DVec3::Y * s,
        ];
        assert_eq!(newell(&square), DVec3::Z, "scale {s}");
        // Far from the origin too (the centroid sum stays finite).
        let off = DVec3::splat(3.0 * s);
        assert_eq!(
            newell(&square.map(|p| p + off)),
            DVec3::Z,
            "scale {s}, offset"
        );
    }
    // The scaling is exact: an ordinary polygon's normal is the same bits as the
    // unscaled formula gives.
    let (p0, p1, p2) = (
        DVec3::new(0.3, -1.7, 2.2),
        DVec3::new(4.1, 0.9, -0.6),
        DVec3::new(-2.5, 3.3, 1.05),
    );
    let (a, b) = (p1 - p0, p2 - p0);
    assert_eq!(calc_normal(p0, p1, p2), a.cross(b) / a.cross(b).length());
    // Non-finite input gives zero, not NaN.
    let n = calc_normal(DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 0.0), DVec3::Y);
    assert_eq!(n, DVec3::ZERO);
    let n = calc_normal(DVec3::ZERO, DVec3::new(f64::INFINITY, 0.0, 0.0), DVec3::Y);
    assert_eq!(n, DVec3::ZERO);
}

const VIEW: View = View {
    scrn_dist: 200.0,
    rho: 1000.0,
    theta: 45.0,
    phi: 60.0,
};

fn pyramid(material: &str) -> minigl::lecture::Object {
    let text = format!(
        "5, 5\n(0,0,0), (150,0,0), (150,150,0), (0,150,0), (75,75,150)\n\
         3,(0,1,4), 3,(1,2,4), 3,(2,3,4), 3,(0,4,3), 4,(0,3,2,1)\n{material}\n"
    );
    parse_des(&text, Path::new("pyramid.des")).expect("the pyramid parses")
}

#[test]
fn imax_zero_gives_black_not_nan() {
    let lights = [Light {
        x: 500.0,
        y: 500.0,
        z: 500.0,
        ip: 100.0,
    }];
    let black = pyramid("0, 0, 0\n0\n20").material;
    for specular in [Specular::Reflection, Specular::HalfVector] {
        for at in [LightAt::Infinity, LightAt::Local] {
            let ill = Illumination {
                lights: &lights,
                ia: 50.0,
                at,
                specular,
            };
            assert_eq!(ill.imax(&black), [0.0; 3]);
            let c = ill.colour(&black, DVec3::ZERO, DVec3::Z, DVec3::splat(1000.0));
            assert_eq!(c, [0.0; 3], "{specular:?} {at:?}");
        }
    }
    // No light and no ambient: Imax = 0 for every material, even a white one.
    let white = pyramid("1, 1, 1\n1\n20").material;
    let dark = Illumination {
        lights: &[],
        ia: 0.0,
        at: LightAt::Infinity,
        specular: Specular::Reflection,
    };
    assert_eq!(dark.imax(&white), [0.0; 3]);
    assert_eq!(
        dark.colour(&white, DVec3::ZERO, DVec3::Z, DVec3::splat(1000.0)),
        [0.0; 3]
    );
    // One channel black, the others lit: only that channel is 0.
    let red = pyramid("1, 0, 0\n0\n20").material;
    let ill = Illumination {
        lights: &lights,
        ia: 50.0,
        at: LightAt::Infinity,
        specular: Specular::Reflection,
    };
    let n = DVec3::new(1.0, 1.0, 1.0).normalize();
    let c = ill.colour(&red, DVec3::ZERO, n, DVec3::splat(1000.0));
    assert!(c[0] > 0.9, "{c:?}");
    assert_eq!(c[1..], [0.0, 0.0]);
}

#[test]
fn a_black_material_renders_black_in_every_shaded_mode() {
    let scene = Scene::new(
        VIEW,
        vec![pyramid("0, 0, 0\n0\n20")],
        vec![Light {
            x: 500.0,
            y: 500.0,
            z: 500.0,
            ip: 100.0,
        }],
        50.0,
    );
    for mode in [Mode::Flat, Mode::Gouraud, Mode::Phong] {
        for lighting in [Lighting::Lecture, Lighting::Gl] {
            let opts = RenderOptions {
                mode,
                lighting,
                width: 64,
                height: 64,
                ..RenderOptions::default()
            };
            let img = render_to_image(&scene, &opts).expect("renders");
            // Every pixel is the black background or the black pyramid: never a NaN
            // turned into some colour.
            for p in img.pixels() {
                assert_eq!(p.0[..3], [0, 0, 0], "{mode} {lighting}");
            }
        }
    }
}

#[test]
fn points_at_or_behind_the_eye_are_not_divided() {
    for z in [
        0.0,
        -0.0,
        -1e-300,
        -1.0,
        -1e300,
        f64::NEG_INFINITY,
        f64::NAN,
    ] {
        assert_eq!(to_screen(&VIEW, DVec3::new(1.0, 2.0, z)), None, "z_v = {z}");
    }
    // Just in front of the eye: a finite (large) screen position.
    for z in [1e-300, 1e-12, 1.0] {
        let s = to_screen(&VIEW, DVec3::new(1.0, 2.0, z)).expect("in front");
        assert!(s.is_finite(), "z_v = {z}: {s}");
        assert!((s.y / s.x - 2.0).abs() < 1e-12);
    }
    // The eye itself (world position at distance rho along the view direction) has
    // z_v = 0 and the origin z_v = rho.
    let eye = minigl::lecture::geom::eye_position(&VIEW);
    assert!(to_viewing(&VIEW, eye).z.abs() < 1e-9);
    assert!((to_viewing(&VIEW, DVec3::ZERO).z - VIEW.rho).abs() < 1e-9);
}

#[test]
fn an_object_around_the_eye_renders_without_nan_in_every_mode() {
    // A pyramid scaled up so that the eye is inside it: its apex is behind the eye
    // (z_v < 0), some vertices straddle z_v = 0.
    for rho in [60.0, 75.0, 100.0] {
        let view = View { rho, ..VIEW };
        let mut obj = pyramid("0.2, 0.5, 0.9\n0.4\n20");
        obj.compute_normals(NormalMethod::CrossProduct);
        let scene = Scene::new(
            view,
            vec![obj],
            vec![Light {
                x: 500.0,
                y: 500.0,
                z: 500.0,
                ip: 100.0,
            }],
            50.0,
        );
        let behind = scene.objects[0]
            .viewing
            .iter()
            .filter(|v| v.z <= 0.0)
            .count();
        assert!(behind > 0, "rho {rho}: some vertex behind the eye");
        assert!(scene.objects[0]
            .screen
            .iter()
            .zip(&scene.objects[0].viewing)
            .all(|(s, v)| s.is_some() == (v.z > 0.0)));
        for mode in Mode::ALL {
            let opts = RenderOptions {
                mode,
                width: 48,
                height: 48,
                ..RenderOptions::default()
            };
            let img = render_to_image(&scene, &opts).expect("renders");
            assert_eq!(img.width(), 48);
        }
    }
}
