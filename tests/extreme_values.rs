//! Non-finite values and out-of-range arguments where GL leaves the result to the
//! implementation (issue 5): what minigl does is asserted here, because the Mesa
//! comparison of `conformance/cases/extreme/values/` can only compare what GL
//! specifies (the error flag) and draws with every write masked.
//!
//! minigl's documented behaviour (README, "Limits"): vertices with non-finite
//! coordinates are clipped away, degenerate normals light nothing, colours and depths
//! are clamped before conversion, and no value makes minigl panic.

use minigl::gl::*;
use minigl::{Context, Gl};

const BAD: [f32; 3] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];

/// A cleared 32×32 context with the unit ortho projection.
fn ctx() -> Context {
    let mut gl = Context::new(32, 32).expect("context");
    gl.clear_color(0.2, 0.2, 0.2, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl
}

fn untouched(gl: &mut Context) -> bool {
    gl.color_buffer().chunks(4).all(|p| p == [51, 51, 51, 255])
}

#[test]
fn a_primitive_with_a_non_finite_vertex_coordinate_draws_nothing() {
    let good = [
        [-0.9f32, -0.9, 0.0, 1.0],
        [0.9, -0.9, 0.0, 1.0],
        [0.0, 0.9, 0.0, 1.0],
    ];
    for mode in [GL_TRIANGLES, GL_POLYGON, GL_LINE_LOOP, GL_POINTS] {
        for vertex in 0..3 {
            for coord in 0..4 {
                for bad in BAD {
                    let mut gl = ctx();
                    gl.point_size(40.0);
                    gl.begin(mode);
                    for (i, v) in good.iter().enumerate() {
                        let mut v = *v;
                        if i == vertex {
                            v[coord] = bad;
                        }
                        gl.vertex4f(v[0], v[1], v[2], v[3]);
                    }
                    gl.end();
                    assert_eq!(gl.get_error(), GL_NO_ERROR);
                    if mode == GL_POINTS {
                        // Only the bad point disappears.
                        let drawn = gl
                            .color_buffer()
                            .chunks(4)
                            .filter(|p| *p != [51, 51, 51, 255])
                            .count();
                        assert!(drawn > 0, "points: the good ones stay");
                        let mut reference = ctx();
                        reference.point_size(40.0);
                        reference.begin(GL_POINTS);
                        for (i, v) in good.iter().enumerate() {
                            if i != vertex {
                                reference.vertex4f(v[0], v[1], v[2], v[3]);
                            }
                        }
                        reference.end();
                        assert_eq!(
                            gl.color_buffer(),
                            reference.color_buffer(),
                            "point {vertex} coordinate {coord} = {bad}"
                        );
                    } else if mode == GL_LINE_LOOP {
                        // The two segments through the bad vertex vanish; the third stays.
                        let mut reference = ctx();
                        let (a, b) = match vertex {
                            0 => (good[1], good[2]),
                            1 => (good[2], good[0]),
                            _ => (good[0], good[1]),
                        };
                        reference.begin(GL_LINES);
                        reference.vertex4f(a[0], a[1], a[2], a[3]);
                        reference.vertex4f(b[0], b[1], b[2], b[3]);
                        reference.end();
                        assert_eq!(
                            gl.color_buffer(),
                            reference.color_buffer(),
                            "line loop vertex {vertex} coordinate {coord} = {bad}"
                        );
                    } else {
                        assert!(
                            untouched(&mut gl),
                            "mode {mode:#x} vertex {vertex} coordinate {coord} = {bad}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn non_finite_colours_and_normals_are_clamped_or_light_nothing() {
    for bad in BAD {
        // A colour channel: NaN and -Inf clamp to 0, +Inf to 1; the others unchanged.
        let mut gl = ctx();
        gl.color3f(bad, 0.6, 0.2);
        gl.begin(GL_TRIANGLES);
        gl.vertex2f(-1.0, -1.0);
        gl.vertex2f(3.0, -1.0);
        gl.vertex2f(-1.0, 3.0);
        gl.end();
        let want_r = if bad == f32::INFINITY { 255 } else { 0 };
        assert!(
            gl.color_buffer()
                .chunks(4)
                .all(|p| p == [want_r, 153, 51, 255]),
            "glColor3f({bad}, 0.6, 0.2)"
        );
        // A normal with a non-finite component lights nothing: ambient only.
        let mut gl = ctx();
        gl.enable(GL_LIGHTING);
        gl.enable(GL_LIGHT0);
        gl.normal3f(0.0, bad, 1.0);
        gl.begin(GL_TRIANGLES);
        gl.vertex2f(-1.0, -1.0);
        gl.vertex2f(3.0, -1.0);
        gl.vertex2f(-1.0, 3.0);
        gl.end();
        let p = &gl.color_buffer()[..4];
        // Default material ambient 0.2 × light-model ambient 0.2 = 0.04 → 10.
        assert_eq!(p, [10, 10, 10, 255], "glNormal3f(0, {bad}, 1)");
    }
}

#[test]
fn non_finite_sizes_and_parameters_are_accepted_as_mesa_does() {
    // GL 1.5 section 2.1.1: the result is unspecified; minigl, like Mesa, compares
    // with `<= 0` (false for NaN), so NaN sets the state without an error, and
    // drawing with it neither panics nor draws garbage outside the primitive.
    let mut gl = ctx();
    gl.point_size(f32::NAN);
    gl.line_width(f32::NAN);
    gl.lightf(GL_LIGHT0, GL_SPOT_EXPONENT, f32::NAN);
    gl.lightf(GL_LIGHT0, GL_SPOT_CUTOFF, f32::NAN);
    gl.lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, f32::NAN);
    gl.materialf(GL_FRONT, GL_SHININESS, f32::NAN);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    let mut v = [0.0f32; 1];
    gl.get_floatv(GL_POINT_SIZE, &mut v);
    assert!(v[0].is_nan());
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.begin(GL_POINTS);
    gl.vertex2f(0.0, 0.0);
    gl.end();
    gl.begin(GL_LINES);
    gl.vertex2f(-0.5, -0.5);
    gl.vertex2f(0.5, 0.5);
    gl.end();
    gl.begin(GL_TRIANGLES);
    gl.vertex2f(-0.5, -0.5);
    gl.vertex2f(0.5, -0.5);
    gl.vertex2f(0.0, 0.5);
    gl.end();
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    // Infinite sizes: +Inf is accepted (rasterized at the 255 limit), -Inf is <= 0.
    gl.point_size(f32::INFINITY);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.point_size(f32::NEG_INFINITY);
    assert_eq!(gl.get_error(), GL_INVALID_VALUE);
    gl.line_width(f32::NEG_INFINITY);
    assert_eq!(gl.get_error(), GL_INVALID_VALUE);
    gl.lightf(GL_LIGHT0, GL_SPOT_EXPONENT, f32::INFINITY);
    assert_eq!(gl.get_error(), GL_INVALID_VALUE);
    gl.materialf(GL_FRONT, GL_SHININESS, f32::NEG_INFINITY);
    assert_eq!(gl.get_error(), GL_INVALID_VALUE);
}

#[test]
fn a_non_finite_matrix_draws_nothing() {
    for bad in BAD {
        for call in 0..4 {
            let mut gl = ctx();
            match call {
                0 => gl.translatef(bad, 0.0, 0.0),
                1 => gl.scalef(1.0, bad, 1.0),
                2 => gl.rotatef(bad, 0.0, 0.0, 1.0),
                _ => gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, f64::from(bad)),
            }
            gl.begin(GL_TRIANGLES);
            gl.vertex3f(-0.9, -0.9, -1.0);
            gl.vertex3f(0.9, -0.9, -1.0);
            gl.vertex3f(0.0, 0.9, -1.0);
            gl.end();
            let err = gl.get_error();
            if call == 3 && bad == f32::NEG_INFINITY {
                // far <= 0.
                assert_eq!(err, GL_INVALID_VALUE);
                continue;
            }
            assert_eq!(err, GL_NO_ERROR, "call {call} with {bad}");
            if call == 3 && bad == f32::INFINITY {
                // far = +Inf is a legal (infinitely deep) frustum: the triangle at
                // z = -1 lies on the near plane and is drawn.
                continue;
            }
            if call == 1 && bad.is_infinite() {
                // An infinite y scale: y = ±Inf, clipped away except where y = 0 ⋅ Inf.
                continue;
            }
            assert!(untouched(&mut gl), "call {call} with {bad}");
        }
    }
}

#[test]
fn viewport_positions_are_not_clamped() {
    // GL 1.5 section 2.11.1 does not clamp the viewport's x and y. Mesa, a GL 4.5
    // implementation, clamps them to GL_VIEWPORT_BOUNDS_RANGE ([-32768, 32767] on
    // llvmpipe; GL 4.5 section 13.6.1), so this is compared here, not with Mesa.
    let mut gl = ctx();
    for (x, y) in [(i32::MIN, i32::MIN), (i32::MAX, i32::MAX), (-40000, 50000)] {
        gl.viewport(x, y, 16, 16);
        let mut v = [0i32; 4];
        gl.get_integerv(GL_VIEWPORT, &mut v);
        assert_eq!(v, [x, y, 16, 16]);
        gl.begin(GL_TRIANGLES);
        gl.vertex2f(-1.0, -1.0);
        gl.vertex2f(1.0, -1.0);
        gl.vertex2f(0.0, 1.0);
        gl.end();
        assert_eq!(gl.get_error(), GL_NO_ERROR);
        assert!(untouched(&mut gl), "viewport at {x}, {y} is off the window");
    }
    // Sizes are clamped to GL_MAX_VIEWPORT_DIMS as in every GL version.
    gl.viewport(0, 0, i32::MAX, i32::MAX);
    let mut v = [0i32; 4];
    gl.get_integerv(GL_VIEWPORT, &mut v);
    assert_eq!(v, [0, 0, 16384, 16384]);
}
