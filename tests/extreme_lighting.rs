//! Lighting at the extremes where minigl and Mesa llvmpipe differ, asserted against
//! minigl's own rendering with ordinary numbers (the cases both agree on are in
//! `conformance/cases/extreme/lighting/`).

use minigl::gl::*;
use minigl::{Context, Gl};

/// A lit, specular sphere of radius 0.8 with normals of length `len` (per-vertex,
/// latitude/longitude quads), on a 64×64 window.
fn sphere(len: f32, normalize: bool) -> Vec<u8> {
    let mut gl = Context::new(64, 64).expect("context");
    gl.clear_color(0.2, 0.2, 0.2, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.enable(GL_DEPTH_TEST);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    if normalize {
        gl.enable(GL_NORMALIZE);
    }
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[0.5, 0.6, 1.0, 0.0]);
    gl.materialfv(GL_FRONT, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialf(GL_FRONT, GL_SHININESS, 10.0);
    let (stacks, slices) = (12, 16);
    let point = |i: usize, j: usize| {
        let phi = std::f32::consts::PI * i as f32 / stacks as f32;
        let theta = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
        [phi.sin() * theta.cos(), phi.sin() * theta.sin(), phi.cos()]
    };
    gl.begin(GL_QUADS);
    for i in 0..stacks {
        for j in 0..slices {
            for (a, c) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let n = point(a, c);
                gl.normal3f(n[0] * len, n[1] * len, n[2] * len);
                gl.vertex3f(n[0] * 0.8, n[1] * 0.8, n[2] * 0.8);
            }
        }
    }
    gl.end();
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.color_buffer().to_vec()
}

fn max_delta(a: &[u8], b: &[u8]) -> u8 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// GL_NORMALIZE divides the normal by its length (GL 1.5 section 2.11.3): 1e30 and
/// 1e-30 long normals give the unit normals' image. minigl scales before squaring;
/// llvmpipe's reciprocal square root of the squared length overflows to 0 for 1e30
/// (ambient only) and underflows to infinity for 1e-30.
#[test]
fn normalize_rescues_huge_and_tiny_normals() {
    let unit = sphere(1.0, true);
    let lit = unit.chunks(4).filter(|p| p[0] > 100).count();
    assert!(lit > 300, "the unit-normal sphere is lit ({lit} pixels)");
    for len in [1e30f32, 1e20, 1e-20, 1e-30, 1e-38] {
        let img = sphere(len, true);
        assert!(max_delta(&img, &unit) <= 1, "length {len}");
    }
}

/// Without GL_NORMALIZE the length multiplies N·L: zero-length normals light
/// nothing (ambient only: 0.2 × 0.2 = 0.04 → 10), and a normal with a non-finite
/// component too.
#[test]
fn zero_and_non_finite_normals_light_nothing() {
    for normalize in [false, true] {
        let img = sphere(0.0, normalize);
        for p in img.chunks(4) {
            assert!(p == [51, 51, 51, 255] || p == [10, 10, 10, 255], "{p:?}");
        }
        let img = sphere(f32::NAN, normalize);
        for p in img.chunks(4) {
            assert!(p == [51, 51, 51, 255] || p == [10, 10, 10, 255], "{p:?}");
        }
    }
}
