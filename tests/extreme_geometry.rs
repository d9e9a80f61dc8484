//! Geometry at the extremes where minigl and Mesa llvmpipe legitimately differ, so the
//! case cannot live in the Mesa-compared corpus (`conformance/cases/extreme/geometry/`
//! holds the rest): minigl's behaviour is asserted against a reference rendering of the
//! same scene with ordinary numbers.

use minigl::gl::*;
use minigl::{Context, Gl};

fn ctx() -> Context {
    let mut gl = Context::new(64, 64).expect("context");
    gl.clear_color(0.2, 0.2, 0.2, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl
}

fn tri(gl: &mut Context, p: [[f32; 3]; 3]) {
    gl.begin(GL_TRIANGLES);
    for v in p {
        gl.vertex3f(v[0], v[1], v[2]);
    }
    gl.end();
}

fn covered(gl: &mut Context) -> usize {
    gl.color_buffer()
        .chunks(4)
        .filter(|p| *p != [51, 51, 51, 255])
        .count()
}

/// GL 1.5 section 2.1.1 only requires positions up to 2^32 in magnitude; at 3e38
/// (near `f32::MAX`) llvmpipe draws nothing of a triangle whose apex is there, while
/// minigl, clipping from the vertex nearer each plane, draws exactly what an apex at
/// 1e7 gives (the edges toward the apex are vertical to within 1e-7).
#[test]
fn a_vertex_at_3e38_is_clipped_like_a_far_one() {
    for (apex, slope) in [([-0.3f32, 3e38, 0.0], false), ([3e38, 1.5e38, 0.0], true)] {
        let mut far = ctx();
        tri(&mut far, [[-0.5, -0.9, 0.0], [-0.1, -0.9, 0.0], apex]);
        let mut near = ctx();
        let reference = if slope {
            [1e7, 5e6, 0.0]
        } else {
            [-0.3, 1e7, 0.0]
        };
        tri(&mut near, [[-0.5, -0.9, 0.0], [-0.1, -0.9, 0.0], reference]);
        assert!(covered(&mut far) > 100, "apex {apex:?} draws");
        assert_eq!(far.color_buffer(), near.color_buffer(), "apex {apex:?}");
    }
    // The apex 3e38 beyond the far plane leaves a sliver 3e-39 high: nothing.
    for z in [3e38f32, -3e38] {
        let mut gl = ctx();
        tri(&mut gl, [[0.2, 0.1, 0.0], [0.9, 0.1, 0.0], [0.6, 0.9, z]]);
        assert_eq!(covered(&mut gl), 0, "z {z}");
    }
}

/// Subnormal coordinates scaled into range: minigl computes with IEEE gradual
/// underflow, so 5e-39 × 1e38 is 0.5. llvmpipe's vertex stage flushes subnormals to
/// zero (allowed from GL 3.0 section 2.1.1 on) and draws nothing.
#[test]
fn subnormal_coordinates_are_kept() {
    let mut tiny = ctx();
    tiny.scalef(1e38, 1e38, 1.0);
    tri(
        &mut tiny,
        [
            [-9e-39, -9e-39, 0.0],
            [5e-39, -8e-39, 0.0],
            [-2e-39, 7e-39, 0.0],
        ],
    );
    let mut plain = ctx();
    tri(
        &mut plain,
        [[-0.9, -0.9, 0.0], [0.5, -0.8, 0.0], [-0.2, 0.7, 0.0]],
    );
    assert!(covered(&mut tiny) > 1000);
    assert_eq!(tiny.color_buffer(), plain.color_buffer());
}

/// Window coordinates far beyond the viewport never overflow the fixed-point
/// rasterizer. A band between rows 20 and 30 made of two triangles whose x ends are
/// 1e6 pixels away covers exactly those rows; at 1e9 pixels the clip coordinates
/// (3e7 for a 64-pixel window) have an ulp of 2, so where the two triangles meet
/// along their shared diagonal is only known to some pixels (as on llvmpipe, whose
/// clipper is single precision too; GL 1.5 section 2.1.1 asks for 1 part in 10^5),
/// but nothing lands outside the band and nothing overflows. Triangles entirely far
/// away draw nothing.
#[test]
fn far_window_coordinates_do_not_overflow() {
    let window = || {
        let mut gl = Context::new(64, 64).expect("context");
        gl.clear_color(0.2, 0.2, 0.2, 1.0);
        gl.clear(GL_COLOR_BUFFER_BIT);
        gl.matrix_mode(GL_PROJECTION);
        gl.ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
        gl.matrix_mode(GL_MODELVIEW);
        gl
    };
    let mut gl = window();
    for far in [1e7f32, 1e9, 1e12, 1e20, 3e38] {
        tri(
            &mut gl,
            [
                [far, far, 0.0],
                [far + 50.0, far, 0.0],
                [far, far + 50.0, 0.0],
            ],
        );
        tri(
            &mut gl,
            [
                [-far, -far, 0.0],
                [-far + 9.0, -far, 0.0],
                [-far, 10.0, 0.0],
            ],
        );
    }
    assert_eq!(covered(&mut gl), 0);
    for far in [1e6f32, 1e9, 1e20] {
        let mut gl = window();
        tri(
            &mut gl,
            [[-far, 20.0, 0.0], [far, 20.0, 0.0], [far, 30.0, 0.0]],
        );
        tri(
            &mut gl,
            [[-far, 20.0, 0.0], [far, 30.0, 0.0], [-far, 30.0, 0.0]],
        );
        let rows: Vec<usize> = gl
            .color_buffer()
            .chunks(4)
            .enumerate()
            .filter(|(_, p)| *p != [51, 51, 51, 255])
            .map(|(i, _)| i / 64)
            .collect();
        assert!(rows.iter().all(|r| (20..30).contains(r)), "far {far}");
        if far <= 1e6 {
            assert_eq!(rows.len(), 64 * 10, "far {far}");
        }
    }
}

/// An 8192×8192 viewport on a small window and a 16384-wide one (the largest):
/// positions scale exactly.
#[test]
fn huge_viewports_scale_exactly() {
    for (size, offset) in [(8192, -4064), (16384, -8160)] {
        let mut gl = ctx();
        gl.viewport(offset, offset, size, size);
        // NDC square [-s, s]² with s = 8 pixels / (size / 2).
        let s = 8.0 / (size as f32 / 2.0);
        gl.begin(GL_QUADS);
        gl.vertex2f(-s, -s);
        gl.vertex2f(s, -s);
        gl.vertex2f(s, s);
        gl.vertex2f(-s, s);
        gl.end();
        // The window centre (offset + size/2 = 32) ± 8 pixels: a 16×16 square.
        assert_eq!(covered(&mut gl), 16 * 16, "viewport {size}");
        let buf = gl.color_buffer().to_vec();
        let px = |x: usize, y: usize| &buf[(y * 64 + x) * 4..][..4];
        assert_ne!(px(24, 24), [51, 51, 51, 255]);
        assert_eq!(px(23, 24), [51, 51, 51, 255]);
        assert_ne!(px(39, 39), [51, 51, 51, 255]);
        assert_eq!(px(40, 39), [51, 51, 51, 255]);
    }
}
