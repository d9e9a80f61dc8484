//! GLU and GLUT as `Gl` calls: recorded as themselves, replayed as the GL calls they
//! issue, compiled into display lists as those GL calls, and the same through the
//! trait's methods as through the free functions.

use minigl::gl::*;
use minigl::glt::{parse, replay_minigl, write, Recorder};
use minigl::glu::{self, Quadric, GLU_FLAT, GLU_LINE};
use minigl::{glut, Context, Gl};

fn scene<G: Gl>(gl: &mut G) {
    gl.clear_color(0.1, 0.1, 0.1, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.glu_perspective(40.0, 1.0, 1.0, 10.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.translatef(0.0, 0.0, -5.0);
    gl.enable(GL_DEPTH_TEST);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
}

/// The scene drawn through the trait's GLU and GLUT methods.
fn through_methods<G: Gl>(gl: &mut G) {
    scene(gl);
    let q = gl.glu_new_quadric();
    gl.glu_quadric_normals(q, GLU_FLAT);
    gl.glu_sphere(q, 0.8, 16, 10);
    gl.translatef(1.2, 0.0, 0.0);
    gl.glut_solid_torus(0.2, 0.5, 8, 16);
    gl.glu_quadric_draw_style(q, GLU_LINE);
    gl.glu_cylinder(q, 0.3, 0.1, 1.0, 8, 2);
    gl.glu_delete_quadric(q);
}

/// The same through the free functions.
fn through_functions(gl: &mut Context) {
    scene(gl);
    let mut q = Quadric::default();
    q.set_normals(GLU_FLAT).unwrap();
    glu::sphere(gl, &q, 0.8, 16, 10).unwrap();
    gl.translatef(1.2, 0.0, 0.0);
    glut::solid_torus(gl, 0.2, 0.5, 8, 16).unwrap();
    q.set_draw_style(GLU_LINE).unwrap();
    glu::cylinder(gl, &q, 0.3, 0.1, 1.0, 8, 2).unwrap();
}

#[test]
fn methods_functions_recording_and_replay_agree() {
    let mut direct = Context::new(64, 64).unwrap();
    through_functions(&mut direct);
    assert_eq!(direct.get_error(), GL_NO_ERROR);
    assert!(direct.color_buffer().chunks(4).any(|p| p[0] > 100));

    let mut rec = Recorder::new(Context::new(64, 64).unwrap());
    through_methods(&mut rec);
    let (mut ctx, stream) = rec.finish(64, 64);
    assert_eq!(ctx.color_buffer(), direct.color_buffer());

    // Recorded as the GLU and GLUT calls themselves.
    let text = write(&stream);
    for line in [
        "gluPerspective 40.0 1.0 1.0 10.0",
        "gluNewQuadric",
        "gluQuadricNormals 1 GLU_FLAT",
        "gluSphere 1 0.8 16 10",
        "glutSolidTorus 0.2 0.5 8 16",
        "gluQuadricDrawStyle 1 GLU_LINE",
        "gluDeleteQuadric 1",
    ] {
        assert!(text.lines().any(|l| l == line), "{line:?} not in\n{text}");
    }
    assert!(!text.contains("glVertexPointer") && !text.contains("glBegin"));

    // The written stream replays to the same picture and names quadric 1.
    let (mut replayed, lines) = replay_minigl(&parse(&text, "r.glt").unwrap()).unwrap();
    assert_eq!(replayed.color_buffer(), direct.color_buffer());
    assert_eq!(lines, vec!["11: gluNewQuadric -> 1".to_string()]);
}

#[test]
fn glu_and_glut_compile_into_display_lists_as_their_gl_calls() {
    let draw = |gl: &mut Context| {
        gl.glut_wire_cube(1.0);
        gl.glut_solid_teapot(0.5);
        let q = gl.glu_new_quadric();
        gl.glu_disk(q, 0.2, 0.9, 12, 2);
    };
    let mut direct = Context::new(48, 48).unwrap();
    scene(&mut direct);
    draw(&mut direct);

    let mut listed = Context::new(48, 48).unwrap();
    scene(&mut listed);
    let cleared = listed.color_buffer().to_vec();
    let list = listed.gen_lists(1);
    listed.new_list(list, GL_COMPILE);
    draw(&mut listed);
    listed.end_list();
    // Compiling drew nothing; calling the list draws what the calls drew.
    assert_eq!(listed.color_buffer(), &cleared[..]);
    listed.call_list(list);
    assert_eq!(listed.get_error(), GL_NO_ERROR);
    assert_eq!(listed.color_buffer(), direct.color_buffer());
    // Quadrics are not GL state: the list's gluNewQuadric ran when compiled.
    assert_eq!(listed.glu_new_quadric(), 2);
}

#[test]
fn a_dangling_quadric_number_draws_nothing() {
    let mut gl = Context::new(16, 16).unwrap();
    gl.glu_sphere(7, 1.0, 8, 8);
    gl.glu_quadric_draw_style(7, GLU_LINE);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    assert!(gl.color_buffer().iter().all(|&b| b == 0));
    assert_eq!(gl.glu_error_string(GL_INVALID_VALUE), Some("invalid value"));
    let mut out = [0.0; 3];
    let id = [
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    assert_eq!(
        gl.glu_project(0.0, 0.0, 0.0, &id, &id, &[0, 0, 16, 16], &mut out),
        1
    );
    assert_eq!(out, [8.0, 8.0, 0.5]);
}
