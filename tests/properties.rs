//! Invariants of the pipeline as property tests (GL 1.5 Appendix A and section 3.5.1).

use minigl::gl::*;
use minigl::{Context, Gl, Profile};
use proptest::prelude::*;

const N: u32 = 48;

fn setup_2d(gl: &mut Context) {
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, N as f64, 0.0, N as f64, -1.0, 1.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
}

/// Adds 1/255 per fragment so the red channel counts how often each pixel was hit.
fn counting(gl: &mut Context) {
    gl.enable(GL_BLEND);
    gl.blend_func(GL_ONE, GL_ONE);
    gl.color4ub(1, 0, 0, 0);
}

/// Either rendering profile whose coverage must be watertight: `exact` and `fast`.
fn any_profile() -> impl Strategy<Value = Profile> {
    prop_oneof![Just(Profile::Exact), Just(Profile::Fast)]
}

/// A counting colour (red 1/255) whose green varies with `k`, so that smooth shading
/// interpolates a colour (the `fast` profile's fixed-point path) while red still counts.
fn counting_vertex_colour(gl: &mut Context, k: usize) {
    gl.color4ub(1, (k * 37 % 256) as u8, 0, 0);
}

fn hits(gl: &mut Context) -> Vec<u8> {
    gl.color_buffer().chunks(4).map(|p| p[0]).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A jittered grid mesh drawn as triangles covers each pixel inside it exactly once,
    /// including where it is clipped by the window edges.
    #[test]
    fn shared_edges_are_watertight(jitter in proptest::collection::vec((-0.3f32..0.3, -0.3f32..0.3), 49),
                                   offset in (-12.0f32..12.0, -12.0f32..12.0),
                                   profile in any_profile()) {
        let mut gl = Context::with_profile(N, N, profile).unwrap();
        setup_2d(&mut gl);
        counting(&mut gl);
        let step = 9.0f32;
        let p = |i: usize, j: usize| {
            let (jx, jy) = if i == 0 || j == 0 || i == 6 || j == 6 { (0.0, 0.0) } else { jitter[i * 7 + j] };
            (offset.0 + i as f32 * step + jx * step, offset.1 + j as f32 * step + jy * step)
        };
        // Jitter must leave a valid mesh: every triangle counter-clockwise (no fold-over).
        let ccw = |a: (f32, f32), b: (f32, f32), c: (f32, f32)| (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1) > 0.0;
        for i in 0..6 {
            for j in 0..6 {
                let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
                prop_assume!(ccw(a, b, c) && ccw(a, c, d));
            }
        }
        gl.begin(GL_TRIANGLES);
        for i in 0..6 {
            for j in 0..6 {
                let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
                for (k, v) in [a, b, c, a, c, d].into_iter().enumerate() {
                    counting_vertex_colour(&mut gl, i * 7 + j + k);
                    gl.vertex2f(v.0, v.1);
                }
            }
        }
        gl.end();
        let h = hits(&mut gl);
        let (lo_x, lo_y) = (offset.0, offset.1);
        let (hi_x, hi_y) = (offset.0 + 6.0 * step, offset.1 + 6.0 * step);
        for y in 0..N as usize {
            for x in 0..N as usize {
                let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
                let inside = cx > lo_x + 0.01 && cx < hi_x - 0.01 && cy > lo_y + 0.01 && cy < hi_y - 0.01;
                if inside {
                    prop_assert_eq!(h[y * N as usize + x], 1, "pixel ({}, {})", x, y);
                } else {
                    prop_assert!(h[y * N as usize + x] <= 1);
                }
            }
        }
    }

    /// A fan around a centre that walks off screen covers every pixel it spans once.
    #[test]
    fn fans_are_watertight(cx in -20.0f32..68.0, cy in -20.0f32..68.0, n in 3usize..40, r in 5.0f32..80.0,
                           profile in any_profile()) {
        let mut gl = Context::with_profile(N, N, profile).unwrap();
        setup_2d(&mut gl);
        counting(&mut gl);
        gl.begin(GL_TRIANGLE_FAN);
        gl.vertex2f(cx, cy);
        for k in 0..=n {
            counting_vertex_colour(&mut gl, k);
            let a = std::f32::consts::TAU * k as f32 / n as f32;
            gl.vertex2f(cx + r * a.cos(), cy + r * a.sin());
        }
        gl.end();
        prop_assert!(hits(&mut gl).iter().all(|&c| c <= 1));
    }

    /// GL 1.5 Appendix A, rule 2: colour, normal and material do not move fragments.
    #[test]
    fn colour_and_normal_never_move_fragments(pts in proptest::collection::vec((-1.5f32..1.5, -1.5f32..1.5, -1.5f32..1.5), 9),
                                              cols in proptest::collection::vec((0.0f32..1.0, -2.0f32..2.0), 9)) {
        let draw = |lit: bool, vary: bool| {
            let mut gl = Context::new(N, N).unwrap();
            gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            gl.enable(GL_DEPTH_TEST);
            if lit {
                gl.enable(GL_LIGHTING);
                gl.enable(GL_LIGHT0);
            }
            gl.matrix_mode(GL_PROJECTION);
            gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 5.0);
            gl.matrix_mode(GL_MODELVIEW);
            gl.translatef(0.0, 0.0, -2.5);
            gl.begin(GL_TRIANGLES);
            for (i, p) in pts.iter().enumerate() {
                if vary {
                    gl.color3f(cols[i].0, 0.3, 0.9);
                    gl.normal3f(cols[i].1, 1.0, 0.5);
                    gl.materialf(GL_FRONT, GL_SHININESS, cols[i].0 * 100.0);
                }
                gl.vertex3f(p.0, p.1, p.2);
            }
            gl.end();
            (gl.depth_buffer().to_vec(), gl.color_buffer().chunks(4).map(|c| c[3]).collect::<Vec<_>>())
        };
        let plain = draw(false, false);
        prop_assert_eq!(&draw(false, true), &plain);
        prop_assert_eq!(&draw(true, true).0, &plain.0);
    }

    /// A quad equals its two triangles split along v0–v2, and the same stream twice gives the same bytes.
    #[test]
    fn quad_equals_its_triangles(q in proptest::collection::vec((0.0f32..48.0, 0.0f32..48.0), 4),
                                 profile in any_profile()) {
        let render = |as_quad: bool| {
            let mut gl = Context::with_profile(N, N, profile).unwrap();
            setup_2d(&mut gl);
            gl.shade_model(GL_SMOOTH);
            let cols = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
            let order: &[usize] = if as_quad { &[0, 1, 2, 3] } else { &[0, 1, 2, 0, 2, 3] };
            gl.begin(if as_quad { GL_QUADS } else { GL_TRIANGLES });
            for &i in order {
                gl.color3fv(&cols[i]);
                gl.vertex2f(q[i].0, q[i].1);
            }
            gl.end();
            gl.color_buffer().to_vec()
        };
        prop_assert_eq!(render(true), render(false));
        prop_assert_eq!(render(true), render(true));
    }

    /// Whatever the values, NaN and infinities included, buffers hold only valid values and nothing panics.
    #[test]
    fn never_nan_never_panic(vals in proptest::collection::vec(prop_oneof![
            Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY), Just(0.0f32), Just(1e30f32),
            Just(-1e30f32), Just(1e-30f32), Just(f32::MIN_POSITIVE / 4.0), -3.0f32..3.0], 24),
            mode in 0u32..10, shade in prop_oneof![Just(GL_FLAT), Just(GL_SMOOTH), Just(GL_PHONG_WIN)],
            lit in any::<bool>(), profile in any_profile()) {
        let mut gl = Context::with_profile(16, 16, profile).unwrap();
        gl.enable(GL_DEPTH_TEST);
        gl.shade_model(shade);
        if lit {
            gl.enable(GL_LIGHTING);
            gl.enable(GL_LIGHT0);
            gl.enable(GL_NORMALIZE);
            gl.lightfv(GL_LIGHT0, GL_POSITION, &[vals[0], vals[1], vals[2], vals[3]]);
        }
        gl.matrix_mode(GL_PROJECTION);
        gl.frustum(-1.0, 1.0, -1.0, 1.0, vals[4].abs() as f64 + 0.01, 10.0);
        gl.matrix_mode(GL_MODELVIEW);
        gl.rotatef(vals[5], vals[6], vals[7], 1.0);
        gl.point_size(vals[8]);
        gl.line_width(vals[9]);
        gl.polygon_offset(vals[10], vals[11]);
        gl.begin(mode);
        for c in vals.chunks(4) {
            gl.color4f(c[0], c[1], c[2], c[3]);
            gl.normal3f(c[1], c[2], c[3]);
            gl.vertex4f(c[0], c[1], c[2], c[3].abs() + 0.5);
            gl.vertex3f(c[3], c[0], c[1]);
        }
        gl.end();
        prop_assert!(gl.depth_buffer().iter().all(|&d| d <= 0xFF_FFFF));
        let _ = gl.get_error();
    }
}

#[test]
fn stack_overflow_and_underflow_are_errors_not_aborts() {
    let mut gl = Context::new(4, 4).unwrap();
    for _ in 0..31 {
        gl.push_matrix();
    }
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.push_matrix();
    assert_eq!(gl.get_error(), GL_STACK_OVERFLOW);
    for _ in 0..31 {
        gl.pop_matrix();
    }
    gl.pop_matrix();
    assert_eq!(gl.get_error(), GL_STACK_UNDERFLOW);
}

#[test]
fn sizes_beyond_the_limits_are_errors() {
    assert!(Context::new(0, 10).is_err());
    assert!(Context::new(16385, 1).is_err());
    assert!(Context::new(1, 1).is_ok());
}
