//! The places where minigl deliberately differs from Mesa 22.3, because the GL
//! specification leaves no choice and Mesa does otherwise. Each is left out of the
//! Mesa-compared corpus and checked here against the specification instead.

use minigl::gl::*;
use minigl::{Context, Gl};

/// GL 1.5 section 6.1.2: "If GetIntegerv is called, a floating-point value is rounded
/// to the nearest integer", except colours, normals and depth values. Mesa maps matrix
/// entries like colours (1.0 to 2147483647).
#[test]
fn integer_matrix_queries_round_to_nearest() {
    let mut gl = Context::new(4, 4).unwrap();
    gl.scalef(2.0, 0.5, 4.0);
    gl.translatef(1.4, -2.6, 300.0);
    let mut m = [0i32; 16];
    gl.get_integerv(GL_MODELVIEW_MATRIX, &mut m);
    // 0.5 rounds away from zero; 2.8 to 3, -1.3 to -1.
    assert_eq!(m, [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 4, 0, 3, -1, 1200, 1]);
}

/// GL 1.5 section 2.14.3: with `glColorMaterial(GL_BACK, GL_DIFFUSE)` the back material's
/// diffuse colour tracks the current colour at every vertex. Mesa 22.3 lights back faces
/// with one colour for the whole primitive in that mode (it tracks per vertex for
/// `GL_FRONT_AND_BACK`).
#[test]
fn back_colour_material_tracks_each_vertex() {
    let mut gl = Context::new(32, 32).unwrap();
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.light_modeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    gl.color_material(GL_BACK, GL_DIFFUSE);
    gl.enable(GL_COLOR_MATERIAL);
    gl.light_modelfv(GL_LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
    // A clockwise (back-facing) quad whose normal points away from the viewer, so the
    // back side is lit head-on by the default light; red on the left, blue on the right.
    gl.normal3f(0.0, 0.0, -1.0);
    gl.begin(GL_QUADS);
    for (x, y, c) in [
        (-1.0, -1.0, [1.0, 0.0, 0.0]),
        (-1.0, 1.0, [1.0, 0.0, 0.0]),
        (1.0, 1.0, [0.0, 0.0, 1.0]),
        (1.0, -1.0, [0.0, 0.0, 1.0]),
    ] {
        gl.color3f(c[0], c[1], c[2]);
        gl.vertex2f(x, y);
    }
    gl.end();
    let buf = gl.color_buffer().to_vec();
    let px = |x: usize| {
        let i = (16 * 32 + x) * 4;
        buf[i..i + 3].to_vec()
    };
    let (left, right) = (px(1), px(30));
    assert!(left[0] > 200 && left[2] < 30, "left {left:?}");
    assert!(right[2] > 200 && right[0] < 30, "right {right:?}");
}

/// GL 1.5 section 6.1.14: `glPopAttrib` restores every group its `glPushAttrib` saved,
/// the current colour of `GL_CURRENT_BIT` included. Mesa 22.3 restores only the groups
/// it has seen change since the push, and a nested push and pop forgets a colour
/// change made before the inner push and flushed after it (`attrib.c` restores
/// `PopAttribState` at the inner pop), so the outer pop keeps the changed colour.
#[test]
fn nested_pop_attrib_restores_the_current_colour() {
    let mut gl = Context::new(8, 8).unwrap();
    gl.color3f(0.0, 0.0, 1.0);
    gl.push_attrib(GL_CURRENT_BIT);
    gl.color3f(1.0, 0.0, 0.0);
    gl.push_attrib(GL_LINE_BIT);
    gl.begin(GL_LINES);
    gl.vertex2f(-1.0, 0.0);
    gl.vertex2f(1.0, 0.0);
    gl.end();
    gl.pop_attrib();
    gl.pop_attrib();
    let mut c = [0.0f32; 4];
    gl.get_floatv(GL_CURRENT_COLOR, &mut c);
    assert_eq!(c, [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
}

/// Enabling `GL_COLOR_MATERIAL` copies the current colour into the tracked parameters
/// (GL 1.5 section 2.14.3: they "track the current color at all times"), except one set
/// by glMaterial since the immediate-mode vertex was last flushed: Mesa 22.3 keeps that
/// pending value (measured: a grey diffuse material set before the enable stays grey
/// while the untouched ambient takes the colour) until a `glColor` call updates it.
#[test]
fn enabling_colour_material_keeps_the_material_until_a_colour_call() {
    use minigl::gl::*;
    use minigl::{Context, Gl};
    let draw = |gl: &mut Context| {
        gl.normal3f(0.0, 0.0, 1.0);
        gl.begin(GL_QUADS);
        gl.vertex2f(-1.0, -1.0);
        gl.vertex2f(1.0, -1.0);
        gl.vertex2f(1.0, 1.0);
        gl.vertex2f(-1.0, 1.0);
        gl.end();
        gl.color_buffer()[..4].to_vec()
    };
    let mut gl = Context::new(4, 4).unwrap();
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
    gl.color_material(GL_FRONT_AND_BACK, GL_DIFFUSE);
    gl.enable(GL_COLOR_MATERIAL);
    // Ambient 0.2 * 0.2 (model ambient times the default material ambient) + 0.5 diffuse.
    let grey = (((0.2f32 * 0.2 + 0.5) * 255.0).round()) as u8;
    assert_eq!(draw(&mut gl), [grey, grey, grey, 255]);
    let mut m = [0.0f32; 4];
    gl.get_materialfv(GL_FRONT, GL_DIFFUSE, &mut m);
    assert_eq!(m, [0.5, 0.5, 0.5, 1.0]);
    gl.color3f(1.0, 0.0, 0.0);
    let red = draw(&mut gl);
    assert_eq!(red[0], 255);
    assert_eq!(red[1], (0.2f32 * 0.2 * 255.0).round() as u8);
}

/// Without a pending glMaterial, the enable copies the colour at once (Mesa 22.3, measured:
/// `glColor3f(0.9, 0.8, 0.1)` then `glEnable(GL_COLOR_MATERIAL)` draws yellow).
#[test]
fn enabling_colour_material_copies_the_current_colour() {
    use minigl::gl::*;
    use minigl::{Context, Gl};
    let mut gl = Context::new(4, 4).unwrap();
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.color3f(0.9, 0.8, 0.1);
    gl.enable(GL_COLOR_MATERIAL);
    let mut m = [0.0f32; 4];
    gl.get_materialfv(GL_FRONT, GL_DIFFUSE, &mut m);
    assert_eq!(m, [0.9, 0.8, 0.1, 1.0]);
    gl.get_materialfv(GL_BACK, GL_AMBIENT, &mut m);
    assert_eq!(m, [0.9, 0.8, 0.1, 1.0]);
    // The default mode tracks ambient and diffuse; a glMaterial before the enable keeps
    // only the parameter it set.
    let mut gl = Context::new(4, 4).unwrap();
    gl.materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
    gl.enable(GL_COLOR_MATERIAL);
    gl.get_materialfv(GL_FRONT, GL_DIFFUSE, &mut m);
    assert_eq!(m, [0.5, 0.5, 0.5, 1.0]);
    gl.get_materialfv(GL_FRONT, GL_AMBIENT, &mut m);
    assert_eq!(m, [1.0, 1.0, 1.0, 1.0]);
}
