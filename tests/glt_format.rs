//! The query line every replayer prints: `LINE: name args -> value`.

use minigl::gl::*;
use minigl::glt::{format_f32, format_f64, format_query, parse, Call, QueryValue};

fn call(text: &str, line: usize) -> Call {
    let mut c = parse(text, "q.glt").unwrap().calls.remove(0);
    c.line = line;
    c
}

#[test]
fn spec_examples() {
    assert_eq!(
        format_query(&call("glGetError", 12), &QueryValue::Error(GL_INVALID_ENUM)),
        "12: glGetError -> GL_INVALID_ENUM"
    );
    let identity = [
        1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.,
    ];
    assert_eq!(
        format_query(
            &call("glGetFloatv(GL_MODELVIEW_MATRIX);", 7),
            &QueryValue::Floats(identity.to_vec())
        ),
        "7: glGetFloatv GL_MODELVIEW_MATRIX -> {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}"
    );
}

#[test]
fn every_kind_of_value() {
    let f = |text: &str, v: QueryValue| format_query(&call(text, 3), &v);
    assert_eq!(
        f("glGetError", QueryValue::Error(0)),
        "3: glGetError -> GL_NO_ERROR"
    );
    assert_eq!(
        f("glGetError", QueryValue::Error(GL_STACK_UNDERFLOW)),
        "3: glGetError -> GL_STACK_UNDERFLOW"
    );
    assert_eq!(
        f("glGetError", QueryValue::Error(0x0999)),
        "3: glGetError -> 0x0999"
    );
    assert_eq!(
        f("glIsEnabled GL_LIGHTING", QueryValue::Bools(vec![true])),
        "3: glIsEnabled GL_LIGHTING -> GL_TRUE"
    );
    assert_eq!(
        f("glIsEnabled GL_LIGHT0", QueryValue::Bools(vec![false])),
        "3: glIsEnabled GL_LIGHT0 -> GL_FALSE"
    );
    assert_eq!(
        f(
            "glGetBooleanv GL_COLOR_WRITEMASK",
            QueryValue::Bools(vec![true, false, true, true])
        ),
        "3: glGetBooleanv GL_COLOR_WRITEMASK -> {GL_TRUE GL_FALSE GL_TRUE GL_TRUE}"
    );
    assert_eq!(
        f(
            "glGetBooleanv GL_DEPTH_WRITEMASK",
            QueryValue::Bools(vec![true])
        ),
        "3: glGetBooleanv GL_DEPTH_WRITEMASK -> {GL_TRUE}"
    );
    assert_eq!(
        f(
            "glGetIntegerv GL_VIEWPORT",
            QueryValue::Ints(vec![0, -1, 256, 2147483647])
        ),
        "3: glGetIntegerv GL_VIEWPORT -> {0 -1 256 2147483647}"
    );
    assert_eq!(
        f(
            "glGetLightfv GL_LIGHT0 GL_POSITION",
            QueryValue::Floats(vec![0.0, 0.0, 1.0, 0.0])
        ),
        "3: glGetLightfv GL_LIGHT0 GL_POSITION -> {0 0 1 0}"
    );
    assert_eq!(
        f(
            "glGetClipPlane GL_CLIP_PLANE2",
            QueryValue::Floats(vec![0.1, -2.5, 1e-300, 3.0])
        ),
        "3: glGetClipPlane GL_CLIP_PLANE2 -> {0.1 -2.5 1e-300 3}"
    );
    assert_eq!(
        f(
            "glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE",
            QueryValue::Bytes(vec![255, 0, 7, 128])
        ),
        "3: glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE -> {255 0 7 128}"
    );
    assert_eq!(
        f("glGetFloatv GL_FOG", QueryValue::Floats(vec![])),
        "3: glGetFloatv GL_FOG -> {}"
    );
    assert_eq!(
        f("glGetFloatv 0", QueryValue::Floats(vec![])),
        "3: glGetFloatv GL_NONE -> {}"
    );
}

#[test]
fn floats_equal_in_f32_print_alike_and_differences_show() {
    // A GLfloat result: 0.1 as a double and the float nearest 0.1 are the same f32.
    let g = |v: f64| {
        format_query(
            &call("glGetFloatv GL_POINT_SIZE", 1),
            &QueryValue::Floats(vec![v]),
        )
    };
    assert_eq!(g(0.1), g(f64::from(0.1f32)));
    assert_eq!(g(0.1), "1: glGetFloatv GL_POINT_SIZE -> {0.1}");
    assert_ne!(g(1.0), g(f64::from(1.0f32 + f32::EPSILON)));
    assert_eq!(
        g(f64::from(1.0f32 + f32::EPSILON)),
        "1: glGetFloatv GL_POINT_SIZE -> {1.0000001}"
    );
    assert_eq!(g(-0.0), g(0.0));
    assert_eq!(g(f64::NAN), "1: glGetFloatv GL_POINT_SIZE -> {nan}");
    assert_eq!(
        g(f64::NEG_INFINITY),
        "1: glGetFloatv GL_POINT_SIZE -> {-inf}"
    );
    // A GLdouble result keeps double precision.
    let d = |v: f64| {
        format_query(
            &call("glGetDoublev GL_DEPTH_CLEAR_VALUE", 1),
            &QueryValue::Floats(vec![v]),
        )
    };
    assert_ne!(d(0.1), d(f64::from(0.1f32)));
    assert_eq!(
        d(f64::from(0.1f32)),
        "1: glGetDoublev GL_DEPTH_CLEAR_VALUE -> {0.10000000149011612}"
    );
    assert_ne!(d(1.0), d(1.0 + f64::EPSILON));
}

#[test]
fn float_text() {
    assert_eq!(format_f32(1.0), "1");
    assert_eq!(format_f32(-2.0), "-2");
    assert_eq!(format_f32(0.5), "0.5");
    assert_eq!(format_f32(-0.0), "0");
    assert_eq!(format_f32(1e-7), "1e-7");
    assert_eq!(format_f32(16777216.0), "16777216");
    assert_eq!(format_f32(1e20), "1e20");
    assert_eq!(format_f32(f32::INFINITY), "inf");
    assert_eq!(format_f32(f32::MAX), "3.4028235e38");
    assert_eq!(format_f64(1.0 / 3.0), "0.3333333333333333");
    assert_eq!(format_f64(-0.0), "0");
    assert_eq!(format_f64(f64::NAN), "nan");
    for v in [0.1f32, 1.0 / 3.0, 1e-38, 123456.79, -7.5e-12] {
        assert_eq!(format_f32(v).parse::<f32>().unwrap(), v);
    }
}
