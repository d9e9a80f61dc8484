//! GL errors exactly as GL 1.5 section 2.5 and the function definitions say, and the
//! state queries of chapter 6.

use minigl::gl::*;
use minigl::{Context, Gl};

/// A named GL call that should raise an error.
type Case = (&'static str, Box<dyn Fn(&mut Context)>);

fn ctx() -> Context {
    Context::new(8, 8).unwrap()
}

#[test]
fn context_is_send() {
    fn assert_send<T: Send>() {}
    assert_send::<Context>();
}

#[test]
fn first_error_sticks_until_read() {
    let mut gl = ctx();
    gl.begin(GL_POLYGON + 1);
    gl.viewport(0, 0, -1, 1);
    assert_eq!(gl.get_error(), GL_INVALID_ENUM);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
}

#[test]
fn invalid_enum_for_each_enum_parameter() {
    let mut gl = ctx();
    let calls: Vec<Case> = vec![
        ("glBegin", Box::new(|g| g.begin(0x1234))),
        ("glMatrixMode", Box::new(|g| g.matrix_mode(GL_COLOR))),
        ("glEnable", Box::new(|g| g.enable(0x1234))),
        ("glDisable", Box::new(|g| g.disable(0x1234))),
        ("glShadeModel", Box::new(|g| g.shade_model(GL_FILL))),
        ("glCullFace", Box::new(|g| g.cull_face(GL_CW))),
        ("glFrontFace", Box::new(|g| g.front_face(GL_FRONT))),
        (
            "glPolygonMode face",
            Box::new(|g| g.polygon_mode(GL_CW, GL_LINE)),
        ),
        (
            "glPolygonMode mode",
            Box::new(|g| g.polygon_mode(GL_FRONT_AND_BACK, GL_FLAT)),
        ),
        ("glDepthFunc", Box::new(|g| g.depth_func(GL_ZERO + 1))),
        ("glBlendFunc", Box::new(|g| g.blend_func(GL_LESS, GL_ONE))),
        ("glHint target", Box::new(|g| g.hint(GL_FRONT, GL_NICEST))),
        (
            "glHint mode",
            Box::new(|g| g.hint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FRONT)),
        ),
        (
            "glLightfv light",
            Box::new(|g| g.lightfv(GL_LIGHT0 + 8, GL_AMBIENT, &[0.0; 4])),
        ),
        (
            "glLightfv pname",
            Box::new(|g| g.lightfv(GL_LIGHT0, GL_SHININESS, &[0.0; 4])),
        ),
        (
            "glLightf vector pname",
            Box::new(|g| g.lightf(GL_LIGHT0, GL_POSITION, 1.0)),
        ),
        (
            "glLightModelf",
            Box::new(|g| g.light_modelf(GL_SHININESS, 1.0)),
        ),
        (
            "glMaterialfv face",
            Box::new(|g| g.materialfv(GL_CW, GL_AMBIENT, &[0.0; 4])),
        ),
        (
            "glMaterialfv pname",
            Box::new(|g| g.materialfv(GL_FRONT, GL_POSITION, &[0.0; 4])),
        ),
        (
            "glColorMaterial",
            Box::new(|g| g.color_material(GL_FRONT, GL_POSITION)),
        ),
        (
            "glClipPlane",
            Box::new(|g| g.clip_plane(GL_CLIP_PLANE0 + 8, &[0.0; 4])),
        ),
        (
            "glIsEnabled",
            Box::new(|g| {
                let _ = g.is_enabled(0x1234);
            }),
        ),
        (
            "glGetFloatv",
            Box::new(|g| g.get_floatv(0x1234, &mut [0.0; 16])),
        ),
        (
            "glGetLightfv",
            Box::new(|g| g.get_lightfv(GL_LIGHT0, GL_SHININESS, &mut [0.0; 4])),
        ),
        (
            "glGetMaterialfv",
            Box::new(|g| g.get_materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &mut [0.0; 4])),
        ),
        (
            "glReadPixels",
            Box::new(|g| g.read_pixels(0, 0, 1, 1, GL_RGBA, GL_FRONT, &mut [0; 4])),
        ),
    ];
    for (name, call) in calls {
        call(&mut gl);
        assert_eq!(gl.get_error(), GL_INVALID_ENUM, "{name}");
    }
}

#[test]
fn invalid_value_for_out_of_range_values() {
    let mut gl = ctx();
    let calls: Vec<Case> = vec![
        ("glViewport", Box::new(|g| g.viewport(0, 0, -1, 4))),
        ("glScissor", Box::new(|g| g.scissor(0, 0, 4, -1))),
        (
            "glFrustum near 0",
            Box::new(|g| g.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 1.0)),
        ),
        (
            "glFrustum l = r",
            Box::new(|g| g.frustum(1.0, 1.0, -1.0, 1.0, 1.0, 2.0)),
        ),
        (
            "glOrtho n = f",
            Box::new(|g| g.ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 1.0)),
        ),
        (
            "glOrtho l = r",
            Box::new(|g| g.ortho(1.0, 1.0, -1.0, 1.0, -1.0, 1.0)),
        ),
        ("glPointSize", Box::new(|g| g.point_size(0.0))),
        ("glLineWidth", Box::new(|g| g.line_width(-1.0))),
        (
            "spot exponent",
            Box::new(|g| g.lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0)),
        ),
        (
            "spot cutoff",
            Box::new(|g| g.lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91.0)),
        ),
        (
            "attenuation",
            Box::new(|g| g.lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0)),
        ),
        (
            "shininess",
            Box::new(|g| g.materialf(GL_FRONT, GL_SHININESS, 128.5)),
        ),
        ("glClear bits", Box::new(|g| g.clear(0x8000_0000))),
    ];
    for (name, call) in calls {
        call(&mut gl);
        assert_eq!(gl.get_error(), GL_INVALID_VALUE, "{name}");
    }
}

#[test]
fn calls_between_begin_and_end_are_invalid_operations() {
    let mut gl = ctx();
    gl.begin(GL_TRIANGLES);
    gl.color3f(1.0, 0.0, 0.0);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.materialf(GL_FRONT, GL_SHININESS, 5.0);
    gl.vertex2f(0.0, 0.0);
    gl.matrix_mode(GL_PROJECTION);
    gl.end();
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    let mut m = [0.0f32; 16];
    gl.get_floatv(GL_MATRIX_MODE, &mut m);
    assert_eq!(
        m[0], GL_MODELVIEW as f32,
        "the call between Begin and End was ignored"
    );
    gl.begin(GL_POINTS);
    assert_eq!(
        gl.get_error(),
        GL_NO_ERROR,
        "glGetError itself is illegal inside Begin/End"
    );
    gl.end();
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    gl.end();
    assert_eq!(
        gl.get_error(),
        GL_INVALID_OPERATION,
        "glEnd without glBegin"
    );
    gl.begin(GL_POINTS);
    gl.begin(GL_POINTS);
    gl.end();
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION, "nested glBegin");
}

#[test]
fn initial_state_is_gls() {
    let mut gl = ctx();
    let mut f = [0.0f32; 16];
    gl.get_floatv(GL_CURRENT_COLOR, &mut f);
    assert_eq!(&f[..4], &[1.0, 1.0, 1.0, 1.0]);
    gl.get_floatv(GL_CURRENT_NORMAL, &mut f);
    assert_eq!(&f[..3], &[0.0, 0.0, 1.0]);
    gl.get_lightfv(GL_LIGHT0, GL_DIFFUSE, &mut f);
    assert_eq!(&f[..4], &[1.0, 1.0, 1.0, 1.0]);
    gl.get_lightfv(GL_LIGHT1, GL_SPECULAR, &mut f);
    assert_eq!(&f[..4], &[0.0, 0.0, 0.0, 1.0]);
    gl.get_lightfv(GL_LIGHT3, GL_POSITION, &mut f);
    assert_eq!(&f[..4], &[0.0, 0.0, 1.0, 0.0]);
    gl.get_materialfv(GL_FRONT, GL_AMBIENT, &mut f);
    assert_eq!(&f[..4], &[0.2, 0.2, 0.2, 1.0]);
    gl.get_materialfv(GL_BACK, GL_DIFFUSE, &mut f);
    assert_eq!(&f[..4], &[0.8, 0.8, 0.8, 1.0]);
    gl.get_floatv(GL_LIGHT_MODEL_AMBIENT, &mut f);
    assert_eq!(&f[..4], &[0.2, 0.2, 0.2, 1.0]);
    let mut i = [0i32; 4];
    gl.get_integerv(GL_VIEWPORT, &mut i);
    assert_eq!(i, [0, 0, 8, 8]);
    gl.get_integerv(GL_SUBPIXEL_BITS, &mut i);
    assert_eq!(i[0], 8);
    gl.get_integerv(GL_DEPTH_FUNC, &mut i);
    assert_eq!(i[0], GL_LESS as i32);
    assert_eq!(gl.is_enabled(GL_DITHER), GL_TRUE as u8);
    assert_eq!(gl.is_enabled(GL_LIGHTING), GL_FALSE as u8);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
}

#[test]
fn light_position_is_transformed_by_the_modelview_at_call_time() {
    let mut gl = ctx();
    gl.translatef(1.0, 2.0, 3.0);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[0.0, 0.0, 0.0, 1.0]);
    gl.load_identity();
    let mut p = [0.0f32; 4];
    gl.get_lightfv(GL_LIGHT0, GL_POSITION, &mut p);
    assert_eq!(p, [1.0, 2.0, 3.0, 1.0]);
    gl.rotatef(90.0, 0.0, 0.0, 1.0);
    gl.lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &[1.0, 0.0, 0.0]);
    gl.get_lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &mut p);
    assert!(p[0].abs() < 1e-6 && (p[1] - 1.0).abs() < 1e-6, "{p:?}");
}

#[test]
fn colour_queries_convert_to_integers_linearly() {
    let mut gl = ctx();
    gl.color4f(1.0, 0.5, 0.0, 1.0);
    let mut i = [0i32; 4];
    gl.get_integerv(GL_CURRENT_COLOR, &mut i);
    assert_eq!(i[0], i32::MAX);
    assert_eq!(i[2], 0);
    let mut b = [9u8; 4];
    gl.get_booleanv(GL_COLOR_WRITEMASK, &mut b);
    assert_eq!(b, [GL_TRUE as u8; 4]);
}

#[test]
fn unmodelled_features_are_reported_not_ignored() {
    let mut gl = ctx();
    gl.disable(GL_TEXTURE_2D);
    assert!(
        gl.unmodelled().is_none(),
        "disabling an off feature is harmless"
    );
    gl.enable(GL_TEXTURE_2D);
    let u = gl.unmodelled().expect("reported");
    assert_eq!(
        u.to_string(),
        "glEnable(GL_TEXTURE_2D) is outside the modelled subset"
    );
    assert_eq!(gl.is_enabled(GL_TEXTURE_2D), GL_TRUE as u8);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.matrix_mode(GL_TEXTURE);
    assert_eq!(gl.unmodelled_count(), 2);
    assert_eq!(gl.unmodelled_calls()[1].function, "glMatrixMode");
}

/// What a generic program sees: the query on the `Gl` trait.
fn first_unmodelled<G: Gl>(gl: &mut G) -> Option<String> {
    gl.enable(GL_FOG);
    gl.unmodelled().map(|u| u.to_string())
}

#[test]
fn unmodelled_calls_are_visible_to_generic_code() {
    let mut gl = ctx();
    assert_eq!(
        first_unmodelled(&mut gl).as_deref(),
        Some("glEnable(GL_FOG) is outside the modelled subset")
    );
    let mut rec = minigl::glt::Recorder::new(ctx());
    assert!(
        first_unmodelled(&mut rec).is_some(),
        "the recorder forwards the query"
    );
}

#[test]
fn a_strict_context_reports_the_first_unmodelled_call_at_once() {
    use std::sync::{Arc, Mutex};
    // As a GL error, readable at that call.
    let mut gl = ctx();
    gl.set_unmodelled_policy(minigl::UnmodelledPolicy::GlError);
    gl.clear(GL_COLOR_BUFFER_BIT);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.enable(GL_TEXTURE_1D);
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    // Through a callback, at the call.
    let seen = Arc::new(Mutex::new(Vec::new()));
    let log = seen.clone();
    let mut gl = ctx();
    gl.set_unmodelled_policy(minigl::UnmodelledPolicy::Callback(Arc::new(move |u| {
        log.lock().unwrap().push(u.to_string())
    })));
    gl.enable(GL_TEXTURE_2D);
    assert_eq!(
        *seen.lock().unwrap(),
        ["glEnable(GL_TEXTURE_2D) is outside the modelled subset"]
    );
    assert_eq!(gl.get_error(), GL_NO_ERROR, "a callback raises no GL error");
    // A panic only for a context that asks for one.
    let r = std::panic::catch_unwind(|| {
        let mut gl = ctx();
        gl.set_unmodelled_policy(minigl::UnmodelledPolicy::Panic);
        gl.enable(GL_TEXTURE_2D);
    });
    let msg = r.unwrap_err();
    let msg = msg.downcast_ref::<String>().unwrap();
    assert_eq!(
        msg,
        "minigl: glEnable(GL_TEXTURE_2D) is outside the modelled subset"
    );
}

#[test]
fn read_pixels_with_an_unknown_format_is_an_invalid_operation_as_on_mesa() {
    let mut gl = ctx();
    gl.read_pixels(0, 0, 1, 1, GL_FRONT, GL_UNSIGNED_BYTE, &mut [0; 4]);
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
}

#[test]
fn normalized_integer_queries_truncate_as_mesa() {
    let mut gl = ctx();
    gl.color4f(0.25, 0.5, 1.0, -1.0);
    let mut i = [0i32; 4];
    gl.get_integerv(GL_CURRENT_COLOR, &mut i);
    assert_eq!(i, [536870911, 1073741823, 2147483647, -2147483647]);
    gl.normal3f(2.0, f32::NAN, -0.5);
    gl.get_integerv(GL_CURRENT_NORMAL, &mut i);
    assert_eq!(&i[..3], &[i32::MIN, i32::MIN, -1073741823]);
    gl.normal3b(1, -128, 127);
    let mut f = [0.0f32; 3];
    gl.get_floatv(GL_CURRENT_NORMAL, &mut f);
    assert_eq!(f, [3.0 * (1.0 / 255.0), -1.0, 1.0]);
}
