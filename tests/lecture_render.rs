//! The lecture's renderer: the GL calls it makes for each display mode, and its
//! pixels checked against an independent double-precision evaluation of the
//! lecture's viewing and illumination model written here from the spec.

mod lecture_support;

use glam::DVec3;
use lecture_support::Log;
use minigl::gl::*;
use minigl::glt::{self, Recorder};
use minigl::lecture::*;
use minigl::Context;
use std::path::{Path, PathBuf};

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes")
}

fn load(name: &str) -> Scene {
    Scene::load(scenes_dir().join(name)).unwrap_or_else(|e| panic!("{e}"))
}

fn opts(mode: Mode, lighting: Lighting) -> RenderOptions {
    RenderOptions {
        mode,
        lighting,
        ..RenderOptions::default()
    }
}

fn log_of(scene: &Scene, o: &RenderOptions) -> Log {
    let mut log = Log::default();
    render(scene, o, &mut log).unwrap();
    log
}

// ---------------------------------------------------------------------------
// The lecture's model, written out independently of minigl::lecture.

/// World → left-handed viewing coordinates (spec §4).
fn viewing(s: &Scene, p: DVec3) -> DVec3 {
    let (t, f) = (s.view.theta.to_radians(), s.view.phi.to_radians());
    DVec3::new(
        -p.x * t.sin() + p.y * t.cos(),
        -p.x * t.cos() * f.cos() - p.y * t.sin() * f.cos() + p.z * f.sin(),
        -p.x * f.sin() * t.cos() - p.y * f.sin() * t.sin() - p.z * f.cos() + s.view.rho,
    )
}

fn eye(s: &Scene) -> DVec3 {
    let (t, f) = (s.view.theta.to_radians(), s.view.phi.to_radians());
    s.view.rho * DVec3::new(f.sin() * t.cos(), f.sin() * t.sin(), f.cos())
}

/// GL window coordinates (origin bottom-left) of a world point: screen origin at
/// the window centre, one screen unit per pixel.
fn window(s: &Scene, w: u32, h: u32, p: DVec3) -> (f64, f64) {
    let v = viewing(s, p);
    let d = s.view.scrn_dist;
    (
        f64::from(w) / 2.0 + d * v.x / v.z,
        f64::from(h) / 2.0 + d * v.y / v.z,
    )
}

fn cross_normal(p: &[DVec3]) -> DVec3 {
    (p[1] - p[0]).cross(p[2] - p[0]).normalize()
}

/// `255·I(c)/Imax(c)` (spec §1), reflection vector or (for GL) half vector.
fn lecture_fb(s: &Scene, m: &Material, local: bool, half: bool, p: DVec3, n: DVec3) -> [f64; 3] {
    let kd = [m.kr, m.kg, m.kb];
    let v = (eye(s) - p).normalize();
    let mut out = [0.0; 3];
    for c in 0..3 {
        let mut i = kd[c] * s.ia;
        let mut imax = kd[c] * s.ia;
        for l in &s.lights {
            let pos = DVec3::new(l.x, l.y, l.z);
            let lv = if local {
                (pos - p).normalize()
            } else {
                pos.normalize()
            };
            imax += l.ip * (kd[c] + m.ks);
            let nl = n.dot(lv);
            if nl <= 0.0 {
                continue;
            }
            let r = 2.0 * nl * n - lv;
            let spec = if half {
                n.dot((lv + v).normalize())
            } else {
                r.dot(v)
            };
            i += l.ip
                * (kd[c] * nl
                    + if spec > 0.0 {
                        m.ks * spec.powf(m.n)
                    } else {
                        0.0
                    });
        }
        out[c] = 255.0 * i / imax;
    }
    out
}

/// The pixel at GL window position (x, y) (bottom-left origin).
fn pixel(img: &image::RgbaImage, x: i64, y: i64) -> [u8; 4] {
    img.get_pixel(x as u32, img.height() - 1 - y as u32).0
}

fn assert_close(got: [u8; 4], want: [f64; 3], tol: f64, what: &str) {
    for c in 0..3 {
        assert!(
            (f64::from(got[c]) - want[c]).abs() <= tol,
            "{what}: channel {c}: got {got:?}, want {want:?}"
        );
    }
}

// ---------------------------------------------------------------------------
// Options and errors.

#[test]
fn modes_and_lightings_parse_from_their_names() {
    for (name, mode) in [
        ("wire", Mode::Wire),
        ("wire-cull", Mode::WireCull),
        ("flat", Mode::Flat),
        ("gouraud", Mode::Gouraud),
        ("phong", Mode::Phong),
    ] {
        assert_eq!(name.parse::<Mode>().unwrap(), mode);
        assert_eq!(mode.to_string(), name);
    }
    assert_eq!("gl".parse::<Lighting>().unwrap(), Lighting::Gl);
    assert_eq!("lecture".parse::<Lighting>().unwrap(), Lighting::Lecture);
    assert_eq!("local".parse::<LightAt>().unwrap(), LightAt::Local);
    assert_eq!("infinity".parse::<LightAt>().unwrap(), LightAt::Infinity);
    let e = "Phong".parse::<Mode>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown mode 'Phong': expected one of wire, wire-cull, flat, gouraud, phong"
    );
    let e = "blinn".parse::<Lighting>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown lighting 'blinn': expected one of gl, lecture"
    );
}

#[test]
fn too_many_lights_for_gl_lighting_is_an_error_before_any_call() {
    let mut s = load("pyramid.scn");
    s.lights = vec![s.lights[0]; 9];
    for o in [
        opts(Mode::Gouraud, Lighting::Gl),
        opts(Mode::Phong, Lighting::Lecture),
    ] {
        let mut log = Log::default();
        let e = render(&s, &o, &mut log).unwrap_err();
        assert_eq!(e, RenderError::TooManyLights { count: 9 });
        assert_eq!(
            e.to_string(),
            "the scene has 9 lights; GL lighting supports at most 8"
        );
        assert!(log.calls.is_empty(), "no partial stream");
    }
    // The lecture's CPU path has no such limit.
    let log = log_of(&s, &opts(Mode::Gouraud, Lighting::Lecture));
    assert!(!log.calls.is_empty());
}

#[test]
fn shininess_beyond_gl_range_is_an_error_for_gl_lighting() {
    let mut s = load("pyramid.scn");
    s.objects[0].material.n = 200.0;
    let mut log = Log::default();
    let e = render(&s, &opts(Mode::Flat, Lighting::Gl), &mut log).unwrap_err();
    assert_eq!(
        e.to_string(),
        "object pyramid.des: specular exponent 200 is outside GL's shininess range [0, 128]"
    );
    assert!(log.calls.is_empty());
    assert!(render(&s, &opts(Mode::Phong, Lighting::Lecture), &mut log).is_err());
    render(&s, &opts(Mode::Flat, Lighting::Lecture), &mut log).unwrap();
    render(&s, &opts(Mode::Wire, Lighting::Gl), &mut log).unwrap();
}

#[test]
fn light_at_infinity_needs_a_direction() {
    let mut s = load("pyramid.scn");
    s.lights[0] = Light {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        ip: 100.0,
    };
    let e = render(
        &s,
        &opts(Mode::Flat, Lighting::Lecture),
        &mut Log::default(),
    )
    .unwrap_err();
    assert_eq!(e, RenderError::LightDirection { light: 1 });
    let local = RenderOptions {
        light_at: LightAt::Local,
        ..opts(Mode::Flat, Lighting::Lecture)
    };
    render(&s, &local, &mut Log::default()).unwrap();
}

#[test]
fn values_beyond_single_precision_are_refused_before_any_gl_call() {
    let base = load("pyramid.scn");
    let modes = [Mode::Wire, Mode::Flat, Mode::Gouraud, Mode::Phong];
    let refused = |s: &Scene, needle: &str| {
        for mode in modes {
            let mut log = Log::default();
            let e = render(s, &opts(mode, Lighting::Lecture), &mut log).unwrap_err();
            assert!(
                matches!(e, RenderError::SinglePrecision { .. }),
                "{mode:?}: {e}"
            );
            let text = e.to_string();
            assert!(text.contains(needle), "{text}");
            assert!(text.contains("beyond single precision"), "{text}");
            assert!(log.calls.is_empty(), "{mode:?}: GL was called");
        }
    };
    // A point that GL's float would turn into an infinity.
    let mut s = base.clone();
    s.objects[0].world[4].z = 1e39;
    refused(&s, "object pyramid.des: point 5 at world coordinates (");
    // A point of 1e38 still fits, and renders.
    let mut s = base.clone();
    s.objects[0].world[4].z = 1e38;
    render(
        &s,
        &opts(Mode::Flat, Lighting::Lecture),
        &mut Log::default(),
    )
    .unwrap();
    // A light position.
    let mut s = base.clone();
    s.lights[0].x = -1e300;
    refused(&s, "light 1: position (-1e300, ");
    // A view whose projection overflows single precision.
    let mut s = base.clone();
    s.view.rho = 1e308;
    refused(&s, "the view (screen distance 200.0, rho 1e308)");
    // A screen distance so small that the frustum's sides become infinite.
    let mut s = base.clone();
    s.view.scrn_dist = 1e-40;
    refused(&s, "glFrustum(-inf, inf");
}

#[test]
fn window_size_is_checked() {
    let s = load("pyramid.scn");
    let o = RenderOptions {
        width: 0,
        ..RenderOptions::default()
    };
    assert!(matches!(
        render(&s, &o, &mut Log::default()),
        Err(RenderError::Size { .. })
    ));
    assert!(render_to_image(&s, &o).is_err());
}

// ---------------------------------------------------------------------------
// The GL call stream.

#[test]
fn wire_modes_draw_lines_without_depth_test() {
    let s = load("pyramid.scn");
    let wire = log_of(&s, &opts(Mode::Wire, Lighting::Lecture));
    assert!(wire.has(
        "glPolygonMode",
        &[f64::from(GL_FRONT_AND_BACK), f64::from(GL_LINE)]
    ));
    assert!(wire.has("glDisable", &[f64::from(GL_DEPTH_TEST)]));
    assert!(wire.has("glDisable", &[f64::from(GL_CULL_FACE)]));
    assert!(wire.has("glDisable", &[f64::from(GL_LIGHTING)]));
    assert!(!wire.has("glEnable", &[f64::from(GL_CULL_FACE)]));
    assert_eq!(wire.named("glBegin").count(), 5, "every polygon");
    let cull = log_of(&s, &opts(Mode::WireCull, Lighting::Lecture));
    assert!(cull.has("glEnable", &[f64::from(GL_CULL_FACE)]));
    assert!(cull.has("glCullFace", &[f64::from(GL_BACK)]));
    assert!(cull.has("glFrontFace", &[f64::from(GL_CCW)]));
    assert!(cull.has("glDisable", &[f64::from(GL_DEPTH_TEST)]));
}

#[test]
fn shaded_modes_use_the_z_buffer() {
    let s = load("pyramid.scn");
    for mode in [Mode::Flat, Mode::Gouraud, Mode::Phong] {
        let log = log_of(&s, &opts(mode, Lighting::Lecture));
        assert!(log.has("glEnable", &[f64::from(GL_DEPTH_TEST)]));
        assert!(log.has("glDepthFunc", &[f64::from(GL_LESS)]));
        assert!(log.has(
            "glClear",
            &[f64::from(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)]
        ));
        assert!(log.has(
            "glPolygonMode",
            &[f64::from(GL_FRONT_AND_BACK), f64::from(GL_FILL)]
        ));
        let shade = match mode {
            Mode::Flat => GL_FLAT,
            Mode::Gouraud => GL_SMOOTH,
            _ => GL_PHONG_WIN,
        };
        assert!(log.has("glShadeModel", &[f64::from(shade)]));
    }
}

#[test]
fn projection_reproduces_the_lecture_screen() {
    // Apply the emitted GL matrices to every vertex and compare the window
    // position with the lecture's x_s = d·x_v/z_v, y_s = d·y_v/z_v.
    for name in ["pyramid.scn", "multi.scn", "torus.scn"] {
        let s = load(name);
        let o = RenderOptions {
            width: 640,
            height: 480,
            ..RenderOptions::default()
        };
        let log = log_of(&s, &o);
        let f = log.named("glFrustum").next().unwrap();
        let [l, r, b, t, n, far] = [0, 1, 2, 3, 4, 5].map(|i| f.val(i));
        let m = log.named("glLoadMatrixd").next().unwrap().arr(0).to_vec();
        assert!(log.has("glViewport", &[0.0, 0.0, 640.0, 480.0]));
        for obj in &s.objects {
            for (k, &p) in obj.world.iter().enumerate() {
                let e: Vec<f64> = (0..4)
                    .map(|row| m[row] * p.x + m[4 + row] * p.y + m[8 + row] * p.z + m[12 + row])
                    .collect();
                // glFrustum.
                let cx = (2.0 * n / (r - l)) * e[0] + ((r + l) / (r - l)) * e[2];
                let cy = (2.0 * n / (t - b)) * e[1] + ((t + b) / (t - b)) * e[2];
                let cz = -(far + n) / (far - n) * e[2] - 2.0 * far * n / (far - n);
                let cw = -e[2];
                assert!(cz.abs() < cw, "{name}: vertex {k} clipped by near/far");
                let wx = (cx / cw + 1.0) * 320.0;
                let wy = (cy / cw + 1.0) * 240.0;
                let (ex, ey) = window(&s, 640, 480, p);
                assert!(
                    (wx - ex).abs() < 1e-6 && (wy - ey).abs() < 1e-6,
                    "{name} {k}"
                );
                // The data model's screen points agree too.
                let sp = obj.screen[k].unwrap();
                assert!((sp.x + 320.0 - ex).abs() < 1e-9 && (sp.y + 240.0 - ey).abs() < 1e-9);
                assert!((obj.viewing[k] - viewing(&s, p)).length() < 1e-9);
            }
        }
    }
}

#[test]
fn points_behind_the_eye_are_clipped_not_divided() {
    // Put the eye inside the floor's extent, just above it: part of the floor is
    // behind the eye (z_v <= 0).
    let mut s = load("multi.scn");
    s.set_view(View {
        scrn_dist: 300.0,
        rho: 200.0,
        theta: 30.0,
        phi: 80.0,
    });
    let floor = &s.objects[0];
    assert!(floor.viewing.iter().any(|v| v.z <= 0.0));
    assert!(floor
        .viewing
        .iter()
        .zip(&floor.screen)
        .all(|(v, sp)| (v.z <= 0.0) == sp.is_none()));
    let [.., near, far] = frustum_for(&s, 512, 512);
    assert!(near > 0.0 && near < far);
    let img = render_to_image(&s, &opts(Mode::Flat, Lighting::Lecture)).unwrap();
    // The floor fills the lower part of the window, drawn where it is in front.
    let lit = img.pixels().filter(|p| p.0[..3] != [0, 0, 0]).count();
    assert!(lit > 512 * 100, "{lit}");
    let log = log_of(&s, &opts(Mode::Flat, Lighting::Lecture));
    for c in &log.calls {
        for a in &c.args {
            if let lecture_support::LogArg::Val(v) = a {
                assert!(v.is_finite(), "{}", c.name);
            }
        }
    }
}

#[test]
fn gl_lighting_reproduces_the_imax_scaling() {
    let s = load("multi.scn");
    let log = log_of(&s, &opts(Mode::Gouraud, Lighting::Gl));
    assert!(log.has(
        "glLightModeli",
        &[f64::from(GL_LIGHT_MODEL_LOCAL_VIEWER), 1.0]
    ));
    assert!(!log.calls.iter().any(|c| c.name == "glLightModeli"
        && c.val(0) == f64::from(GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL)));
    let ambient: Vec<_> = log
        .named("glLightModelfv")
        .filter(|c| c.val(0) == f64::from(GL_LIGHT_MODEL_AMBIENT))
        .collect();
    assert_eq!(ambient.len(), s.objects.len(), "per object");
    let diffuse: Vec<_> = log
        .named("glLightfv")
        .filter(|c| c.val(1) == f64::from(GL_DIFFUSE))
        .collect();
    let specular: Vec<_> = log
        .named("glLightfv")
        .filter(|c| c.val(1) == f64::from(GL_SPECULAR))
        .collect();
    let sum_ip: f64 = s.lights.iter().map(|l| l.ip).sum();
    for (k, obj) in s.objects.iter().enumerate() {
        let m = obj.material;
        let kd = [m.kr, m.kg, m.kb];
        let imax = kd.map(|k| k * s.ia + sum_ip * (k + m.ks));
        for (c, &imax) in imax.iter().enumerate() {
            let want = (s.ia / imax) as f32;
            assert_eq!(ambient[k].arr(1)[c] as f32, want);
            for (i, l) in s.lights.iter().enumerate() {
                let want = (l.ip / imax) as f32;
                assert_eq!(diffuse[k * 2 + i].arr(2)[c] as f32, want);
                assert_eq!(specular[k * 2 + i].arr(2)[c] as f32, want);
                assert_eq!(diffuse[k * 2 + i].val(0), f64::from(GL_LIGHT0 + i as u32));
            }
        }
    }
    // Light ambient 0, positions in world coordinates with w = 0 (at infinity).
    for (i, l) in s.lights.iter().enumerate() {
        let id = f64::from(GL_LIGHT0 + i as u32);
        let pos = log
            .named("glLightfv")
            .find(|c| c.val(0) == id && c.val(1) == f64::from(GL_POSITION))
            .unwrap();
        assert_eq!(pos.arr(2), [l.x, l.y, l.z, 0.0]);
        let amb = log
            .named("glLightfv")
            .find(|c| c.val(0) == id && c.val(1) == f64::from(GL_AMBIENT))
            .unwrap();
        assert_eq!(amb.arr(2), [0.0, 0.0, 0.0, 1.0]);
        assert!(log.has("glEnable", &[id]));
    }
    for i in s.lights.len()..8 {
        assert!(log.has("glDisable", &[f64::from(GL_LIGHT0 + i as u32)]));
    }
    // Local lights have w = 1.
    let local = RenderOptions {
        light_at: LightAt::Local,
        ..opts(Mode::Gouraud, Lighting::Gl)
    };
    let log = log_of(&s, &local);
    let pos = log
        .named("glLightfv")
        .find(|c| c.val(1) == f64::from(GL_POSITION))
        .unwrap();
    assert_eq!(pos.arr(2)[3], 1.0);
}

#[test]
fn lecture_phong_selects_the_reflection_vector() {
    let s = load("sphere.scn");
    let log = log_of(&s, &opts(Mode::Phong, Lighting::Lecture));
    assert!(log.has(
        "glLightModeli",
        &[
            f64::from(GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL),
            f64::from(GL_REFLECTION_VECTOR_MINIGL)
        ]
    ));
    assert!(log.has("glShadeModel", &[f64::from(GL_PHONG_WIN)]));
    assert!(log.has("glEnable", &[f64::from(GL_LIGHTING)]));
}

#[test]
fn lecture_gouraud_sends_the_lecture_vertex_colours() {
    // Each glColor3d before a glVertex3d is I/Imax at that vertex with the vertex
    // normal (average of the adjacent polygon normals), evaluated here.
    for name in ["pyramid.scn", "sphere.scn", "multi.scn"] {
        for local in [false, true] {
            let s = load(name);
            let o = RenderOptions {
                light_at: if local {
                    LightAt::Local
                } else {
                    LightAt::Infinity
                },
                ..opts(Mode::Gouraud, Lighting::Lecture)
            };
            let log = log_of(&s, &o);
            assert!(log.has("glDisable", &[f64::from(GL_LIGHTING)]));
            // Expected (colour, vertex) pairs in drawing order.
            let mut want = Vec::new();
            for obj in &s.objects {
                let normals: Vec<DVec3> = obj
                    .polygons
                    .iter()
                    .map(|p| {
                        cross_normal(&p.indices.iter().map(|&i| obj.world[i]).collect::<Vec<_>>())
                    })
                    .collect();
                for p in &obj.polygons {
                    for &i in &p.indices {
                        let n = obj
                            .polygons
                            .iter()
                            .zip(&normals)
                            .filter(|(q, _)| q.indices.contains(&i))
                            .map(|(_, n)| *n)
                            .sum::<DVec3>()
                            .normalize();
                        let fb = lecture_fb(&s, &obj.material, local, false, obj.world[i], n);
                        want.push((fb.map(|v| v / 255.0), obj.world[i]));
                    }
                }
            }
            let mut got = Vec::new();
            let mut colour = [f64::NAN; 3];
            for c in &log.calls {
                match c.name {
                    "glColor3d" => colour = [c.val(0), c.val(1), c.val(2)],
                    "glVertex3d" => got.push((colour, DVec3::new(c.val(0), c.val(1), c.val(2)))),
                    _ => {}
                }
            }
            assert_eq!(got.len(), want.len(), "{name}");
            for (k, ((gc, gv), (wc, wv))) in got.iter().zip(&want).enumerate() {
                assert_eq!(gv, wv, "{name} vertex {k}");
                for c in 0..3 {
                    assert!(
                        (gc[c] - wc[c]).abs() < 1e-5,
                        "{name} local={local} vertex {k}: {gc:?} vs {wc:?}"
                    );
                }
            }
        }
    }
}

/// Pixels well inside each visible polygon of convex objects show the lecture's
/// flat colour, evaluated at the polygon's centroid (Lighting::Lecture) or GL's
/// equation at vertex 0, the provoking vertex of GL_POLYGON (Lighting::Gl).
fn check_flat(name: &str, lighting: Lighting, local: bool) -> usize {
    let s = load(name);
    let o = RenderOptions {
        light_at: if local {
            LightAt::Local
        } else {
            LightAt::Infinity
        },
        ..opts(Mode::Flat, lighting)
    };
    let img = render_to_image(&s, &o).unwrap();
    let e = eye(&s);
    let mut checked = 0;
    for obj in &s.objects {
        for p in &obj.polygons {
            let pts: Vec<DVec3> = p.indices.iter().map(|&i| obj.world[i]).collect();
            let n = cross_normal(&pts);
            if n.dot(e - pts[0]) <= 0.0 {
                continue; // a back face
            }
            let win: Vec<(f64, f64)> = pts
                .iter()
                .map(|&q| window(&s, o.width, o.height, q))
                .collect();
            let cx = win.iter().map(|w| w.0).sum::<f64>() / win.len() as f64;
            let cy = win.iter().map(|w| w.1).sum::<f64>() / win.len() as f64;
            let (px, py) = (cx.floor(), cy.floor());
            // Skip polygons too thin on screen for a pixel 2 away from every edge.
            let inside = (0..win.len()).all(|k| {
                let (a, b) = (win[k], win[(k + 1) % win.len()]);
                let (ex, ey) = (b.0 - a.0, b.1 - a.1);
                let dist =
                    (ex * (py + 0.5 - a.1) - ey * (px + 0.5 - a.0)) / (ex * ex + ey * ey).sqrt();
                dist > 2.0
            });
            if !inside {
                continue;
            }
            let want = match lighting {
                Lighting::Lecture => {
                    let centroid = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
                    lecture_fb(&s, &obj.material, local, false, centroid, n)
                }
                Lighting::Gl => lecture_fb(&s, &obj.material, local, true, pts[0], n),
            };
            assert_close(
                pixel(&img, px as i64, py as i64),
                want,
                1.0,
                &format!("{name} {lighting} polygon {:?} at ({px}, {py})", p.indices),
            );
            checked += 1;
        }
    }
    eprintln!("{name} {lighting} local={local}: {checked} polygons");
    checked
}

#[test]
fn flat_pixels_match_the_lecture_formula() {
    assert!(check_flat("pyramid.scn", Lighting::Lecture, false) >= 2);
    assert!(check_flat("cube.scn", Lighting::Lecture, false) == 3);
    assert!(check_flat("cube.scn", Lighting::Lecture, true) == 3);
    assert!(check_flat("sphere.scn", Lighting::Lecture, false) > 60);
    assert!(check_flat("sphere.scn", Lighting::Lecture, true) > 60);
}

#[test]
fn flat_pixels_with_gl_lighting_match_gl_equation_scaled_by_imax() {
    assert!(check_flat("cube.scn", Lighting::Gl, false) == 3);
    assert!(check_flat("sphere.scn", Lighting::Gl, false) > 60);
    assert!(check_flat("sphere.scn", Lighting::Gl, true) > 60);
}

/// Ray-casts every pixel centre against the fan triangles of the visible
/// polygons; returns per pixel the nearest hit's interpolated unit normal and
/// world point (perspective-correct: the barycentrics of the 3D hit point).
fn ray_cast(s: &Scene, w: u32, h: u32) -> Vec<Option<(usize, DVec3, DVec3)>> {
    let e = eye(s);
    let d = s.view.scrn_dist;
    // Viewing → world for directions: the rows of the viewing rotation.
    let (t, f) = (s.view.theta.to_radians(), s.view.phi.to_radians());
    let xv = DVec3::new(-t.sin(), t.cos(), 0.0);
    let yv = DVec3::new(-t.cos() * f.cos(), -t.sin() * f.cos(), f.sin());
    let zv = DVec3::new(-f.sin() * t.cos(), -f.sin() * t.sin(), -f.cos());
    let mut tris = Vec::new();
    for (k, obj) in s.objects.iter().enumerate() {
        let pn: Vec<DVec3> = obj
            .polygons
            .iter()
            .map(|p| cross_normal(&p.indices.iter().map(|&i| obj.world[i]).collect::<Vec<_>>()))
            .collect();
        let vn = |i: usize| {
            obj.polygons
                .iter()
                .zip(&pn)
                .filter(|(q, _)| q.indices.contains(&i))
                .map(|(_, n)| *n)
                .sum::<DVec3>()
                .normalize()
        };
        for (p, n) in obj.polygons.iter().zip(&pn) {
            if n.dot(e - obj.world[p.indices[0]]) <= 0.0 {
                continue;
            }
            for j in 1..p.indices.len() - 1 {
                let idx = [p.indices[0], p.indices[j], p.indices[j + 1]];
                tris.push((k, idx.map(|i| obj.world[i]), idx.map(vn)));
            }
        }
    }
    let mut out = vec![None; (w * h) as usize];
    for py in 0..h {
        for px in 0..w {
            let xs = f64::from(px) + 0.5 - f64::from(w) / 2.0;
            let ys = f64::from(py) + 0.5 - f64::from(h) / 2.0;
            let dir = xs * xv + ys * yv + d * zv;
            let mut best: Option<(f64, usize, DVec3, DVec3)> = None;
            for (k, p, n) in &tris {
                // Möller–Trumbore.
                let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
                let q = dir.cross(e2);
                let det = e1.dot(q);
                if det.abs() < 1e-12 {
                    continue;
                }
                let sv = e - p[0];
                let u = sv.dot(q) / det;
                let r = sv.cross(e1);
                let v = dir.dot(r) / det;
                let tt = e2.dot(r) / det;
                if u < 0.0 || v < 0.0 || u + v > 1.0 || tt <= 0.0 {
                    continue;
                }
                if best.is_none_or(|b| tt < b.0) {
                    let normal = ((1.0 - u - v) * n[0] + u * n[1] + v * n[2]).normalize();
                    best = Some((tt, *k, e + tt * dir, normal));
                }
            }
            out[(py * w + px) as usize] = best.map(|(_, k, p, n)| (k, p, n));
        }
    }
    out
}

/// Phong: every pixel whose 3×3 neighbourhood is covered shows the model
/// evaluated with the normal interpolated at the pixel centre, within 1 LSB.
fn check_phong(name: &str, lighting: Lighting, size: u32) -> usize {
    let s = load(name);
    let o = RenderOptions {
        width: size,
        height: size,
        ..opts(Mode::Phong, lighting)
    };
    let img = render_to_image(&s, &o).unwrap();
    let hits = ray_cast(&s, size, size);
    let at = |x: i64, y: i64| {
        if x < 0 || y < 0 || x >= i64::from(size) || y >= i64::from(size) {
            None
        } else {
            hits[(y * i64::from(size) + x) as usize]
        }
    };
    let mut checked = 0;
    let mut worst = 0.0f64;
    for y in 0..i64::from(size) {
        for x in 0..i64::from(size) {
            let Some((k, p, n)) = at(x, y) else {
                // Far from the object the background stays black.
                let near = (-2..=2).any(|dy| (-2..=2).any(|dx| at(x + dx, y + dy).is_some()));
                if !near {
                    assert_eq!(pixel(&img, x, y), [0, 0, 0, 255], "{name} ({x}, {y})");
                }
                continue;
            };
            let interior =
                (-1..=1).all(|dy| (-1..=1).all(|dx| at(x + dx, y + dy).is_some_and(|h| h.0 == k)));
            if !interior {
                continue;
            }
            let want = lecture_fb(
                &s,
                &s.objects[k].material,
                false,
                lighting == Lighting::Gl,
                p,
                n,
            );
            let got = pixel(&img, x, y);
            for c in 0..3 {
                worst = worst.max((f64::from(got[c]) - want[c]).abs());
            }
            assert_close(
                got,
                want,
                1.0,
                &format!("{name} {lighting} phong ({x}, {y})"),
            );
            checked += 1;
        }
    }
    eprintln!("{name} {lighting}: {checked} pixels, worst {worst:.3} LSB");
    checked
}

#[test]
fn phong_pixels_match_the_lecture_formula() {
    assert!(check_phong("sphere.scn", Lighting::Lecture, 256) > 5000);
}

#[test]
fn phong_pixels_with_gl_lighting_match_the_half_vector_formula() {
    assert!(check_phong("sphere.scn", Lighting::Gl, 256) > 5000);
}

#[test]
fn phong_catches_the_highlight_gouraud_misses() {
    let s = load("sphere.scn");
    let g = render_to_image(&s, &opts(Mode::Gouraud, Lighting::Lecture)).unwrap();
    let p = render_to_image(&s, &opts(Mode::Phong, Lighting::Lecture)).unwrap();
    let peak = |img: &image::RgbaImage| img.pixels().map(|q| q.0[1]).max().unwrap();
    // Green is 0.2·kd: only the highlight brightens it.
    let (pg, pp) = (peak(&g), peak(&p));
    assert!(pp >= 250 && pp > pg + 20, "phong {pp}, gouraud {pg}");
    let differ = g
        .pixels()
        .zip(p.pixels())
        .filter(|(a, b)| (i32::from(a.0[1]) - i32::from(b.0[1])).abs() > 8)
        .count();
    assert!(differ > 200, "{differ}");
}

#[test]
fn wire_cull_hides_back_edges() {
    let s = load("sphere.scn");
    let count = |mode| {
        render_to_image(&s, &opts(mode, Lighting::Lecture))
            .unwrap()
            .pixels()
            .filter(|p| p.0[..3] == [255, 255, 255])
            .count()
    };
    let (all, culled) = (count(Mode::Wire), count(Mode::WireCull));
    assert!(
        culled > 1000 && culled * 10 < all * 7,
        "wire {all}, wire-cull {culled}"
    );
}

#[test]
fn newell_and_calc_normal_differ_on_awkward_polygons() {
    use minigl::lecture::geom::{calc_normal, newell};
    // First three vertices collinear: CalcNormal has no normal, Newell has +z.
    let pentagon = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(2.0, 0.0, 0.0),
        DVec3::new(2.0, 2.0, 0.0),
        DVec3::new(0.0, 2.0, 0.0),
    ];
    assert_eq!(
        calc_normal(pentagon[0], pentagon[1], pentagon[2]),
        DVec3::ZERO
    );
    assert_eq!(newell(&pentagon), DVec3::Z);
    // Repeated first vertex.
    let repeated = [DVec3::ZERO, DVec3::ZERO, DVec3::X, DVec3::Y];
    assert_eq!(
        calc_normal(repeated[0], repeated[1], repeated[2]),
        DVec3::ZERO
    );
    assert_eq!(newell(&repeated), DVec3::Z);
    // A non-planar quad: CalcNormal sees only its first corner, Newell the
    // average plane.
    let warped = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 1.0, 0.5),
        DVec3::new(0.0, 1.0, 0.0),
    ];
    let a = calc_normal(warped[0], warped[1], warped[2]);
    let b = newell(&warped);
    assert!((a - DVec3::new(0.0, -0.5, 1.0).normalize()).length() < 1e-12);
    assert!((b - DVec3::new(-0.25, -0.25, 1.0).normalize()).length() < 1e-12);
    // Fully degenerate: both zero, never NaN.
    let line = [DVec3::ZERO, DVec3::X, 2.0 * DVec3::X, 3.0 * DVec3::X];
    assert_eq!(newell(&line), DVec3::ZERO);
    assert_eq!(calc_normal(line[0], line[1], line[2]), DVec3::ZERO);
}

const AWKWARD_DES: &str = "7, 3
(0,0,0), (50,0,0), (100,0,0), (100,100,0), (0,100,0), (200,0,0), (300,0,0)
5,(0,1,2,3,4)     // first three vertices collinear
3,(0,5,6)         // all collinear: degenerate
4,(1,1,3,4)       // repeated vertex
0.5, 0.5, 0.5
0.5
10
";

#[test]
fn degenerate_polygons_are_skipped_and_never_nan() {
    let mut obj = parse_des(AWKWARD_DES, Path::new("awkward.des")).unwrap();
    assert_eq!(obj.polygons[0].normal, DVec3::Z);
    assert!(obj.polygons[1].is_degenerate());
    assert_eq!(obj.polygons[2].normal, DVec3::Z);
    let view = View {
        scrn_dist: 500.0,
        rho: 500.0,
        theta: 10.0,
        phi: 20.0,
    };
    let light = Light {
        x: 1.0,
        y: 2.0,
        z: 3.0,
        ip: 100.0,
    };
    let scene = Scene::new(view, vec![obj.clone()], vec![light], 50.0);
    for mode in Mode::ALL {
        for lighting in [Lighting::Gl, Lighting::Lecture] {
            let log = log_of(&scene, &opts(mode, lighting));
            assert_eq!(log.named("glBegin").count(), 2, "{mode} {lighting}");
            for c in &log.calls {
                for a in &c.args {
                    match a {
                        lecture_support::LogArg::Val(v) => assert!(v.is_finite(), "{}", c.name),
                        lecture_support::LogArg::Arr(v) => {
                            assert!(v.iter().all(|x| x.is_finite()), "{}", c.name)
                        }
                        lecture_support::LogArg::Out => {}
                    }
                }
            }
        }
    }
    // With the lecture's CalcNormal neither the pentagon (collinear first three
    // vertices) nor the quad (repeated first vertex) has a normal: both skipped.
    obj.compute_normals(NormalMethod::CrossProduct);
    assert!(obj.polygons.iter().all(|p| p.is_degenerate()));
    let mut scene = Scene::new(view, vec![obj], vec![light], 50.0);
    assert_eq!(
        log_of(&scene, &opts(Mode::Flat, Lighting::Lecture))
            .named("glBegin")
            .count(),
        0
    );
    let img = render_to_image(&scene, &opts(Mode::Flat, Lighting::Lecture)).unwrap();
    let cross_pixels = img.pixels().filter(|p| p.0[..3] != [0, 0, 0]).count();
    scene.compute_normals(NormalMethod::Newell);
    let img = render_to_image(&scene, &opts(Mode::Flat, Lighting::Lecture)).unwrap();
    let newell_pixels = img.pixels().filter(|p| p.0[..3] != [0, 0, 0]).count();
    assert!(
        newell_pixels > cross_pixels + 1000,
        "{cross_pixels} vs {newell_pixels}"
    );
}

#[test]
fn zero_scale_object_renders_nothing_and_no_nan() {
    let mut s = load("cube.scn");
    let o = &s.objects[0];
    let mut t = o.transform;
    t.scale = [0.0, 1.0, 1.0];
    let flat = Object::new(
        o.name.clone(),
        o.des_points.clone(),
        o.polygons.iter().map(|p| p.indices.clone()).collect(),
        o.material,
        t,
    );
    s = Scene::new(s.view, vec![flat], s.lights.clone(), s.ia);
    // The two faces x = ±50 become coincident squares; the other four collapse.
    let faces = s.objects[0]
        .polygons
        .iter()
        .filter(|p| !p.is_degenerate())
        .count();
    assert_eq!(faces, 2);
    assert!(s.objects[0].vertex_normals.iter().all(|n| n.is_finite()));
    let img = render_to_image(&s, &opts(Mode::Gouraud, Lighting::Lecture)).unwrap();
    assert!(img.pixels().all(|p| p.0[3] == 255));
}

#[test]
fn mirrored_objects_keep_their_faces_outward() {
    let s = load("cube.scn");
    let o = &s.objects[0];
    let mut t = o.transform;
    t.scale = [-1.0, 1.0, 1.0];
    let m = Object::new(
        o.name.clone(),
        o.des_points.clone(),
        o.polygons.iter().map(|p| p.indices.clone()).collect(),
        o.material,
        t,
    );
    for (i, p) in m.polygons.iter().enumerate() {
        assert!(p.normal.dot(m.centroid(i)) > 0.0);
        assert_eq!(p.indices[0], o.polygons[i].indices[0]);
    }
}

#[test]
fn recorded_stream_replays_to_the_same_image() {
    // The --emit-glt path: record, write, parse, replay.
    let s = load("multi.scn");
    for mode in Mode::ALL {
        let o = RenderOptions {
            width: 200,
            height: 150,
            ..opts(mode, Lighting::Gl)
        };
        let direct = render_to_image(&s, &o).unwrap();
        let mut rec = Recorder::new(Context::new(o.width, o.height).unwrap());
        render(&s, &o, &mut rec).unwrap();
        let (mut ctx, stream) = rec.finish(o.width, o.height);
        assert_eq!(ctx.to_image(), direct);
        let text = glt::write(&stream);
        let parsed = glt::parse(&text, "multi.glt").unwrap();
        let mut replayed = Context::new(parsed.width, parsed.height).unwrap();
        glt::replay(&parsed, &mut replayed);
        assert_eq!(replayed.to_image(), direct, "{mode}");
    }
}

#[test]
fn every_scene_renders_in_every_mode() {
    for name in [
        "pyramid.scn",
        "cube.scn",
        "sphere.scn",
        "torus.scn",
        "multi.scn",
    ] {
        let s = load(name);
        for mode in Mode::ALL {
            for lighting in [Lighting::Gl, Lighting::Lecture] {
                let o = RenderOptions {
                    width: 128,
                    height: 128,
                    ..opts(mode, lighting)
                };
                let img = render_to_image(&s, &o).unwrap_or_else(|e| panic!("{name} {mode}: {e}"));
                let lit = img.pixels().filter(|p| p.0[..3] != [0, 0, 0]).count();
                assert!(lit > 20, "{name} {mode} {lighting}: {lit} pixels");
            }
        }
    }
}
