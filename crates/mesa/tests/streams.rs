//! `.glt` streams replayed on Mesa through minigl's generic replayer.

mod common;

use common::*;
use minigl::glt::parse;
use minigl_mesa::{replay, Backend, Driver, MesaOptions};

const QUERIES: &str = "\
@size 16 8
glClearColor(0, 0, 1, 1);
glClear(GL_COLOR_BUFFER_BIT);
glBegin(100);
glGetError();
glGetError();
glGetIntegerv(GL_VIEWPORT);
glIsEnabled(GL_LIGHTING);
glColor3f(0.25, 0.5, 1);
glGetFloatv(GL_CURRENT_COLOR);
glTranslated(1, 2, 3);
glGetDoublev(GL_MODELVIEW_MATRIX);
glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, {0 1 0});
glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION);
glGetMaterialfv(GL_FRONT, GL_SHININESS);
glGetIntegerv(GL_MAX_LIGHTS);
";

#[test]
fn query_lines_come_from_mesa() {
    let stream = parse(QUERIES, "queries.glt").expect("parses");
    for backend in [Backend::Egl, Backend::OsMesa] {
        let options = MesaOptions::new(backend, Driver::Llvmpipe, 1, 1);
        let (mut gl, lines) = match replay(&stream, options) {
            Ok(r) => r,
            Err(e) => {
                skip_or_fail(options, e);
                return;
            }
        };
        assert_eq!((gl.width(), gl.height()), (16, 8), "the stream's @size");
        assert_eq!(
            lines,
            [
                "5: glGetError -> GL_INVALID_ENUM",
                "6: glGetError -> GL_NO_ERROR",
                "7: glGetIntegerv GL_VIEWPORT -> {0 0 16 8}",
                "8: glIsEnabled GL_LIGHTING -> GL_FALSE",
                "10: glGetFloatv GL_CURRENT_COLOR -> {0.25 0.5 1 1}",
                "12: glGetDoublev GL_MODELVIEW_MATRIX -> {1 0 0 0 0 1 0 0 0 0 1 0 1 2 3 1}",
                "14: glGetLightfv GL_LIGHT1 GL_SPOT_DIRECTION -> {0 1 0}",
                "15: glGetMaterialfv GL_FRONT GL_SHININESS -> {0}",
                "16: glGetIntegerv GL_MAX_LIGHTS -> {8}",
            ],
            "{backend:?}"
        );
        assert!(gl
            .read_color()
            .chunks_exact(4)
            .all(|p| p == [0, 0, 255, 255]));
    }
}

const CUBE: &str = "\
@size 64 64
glShadeModel(GL_FLAT);
glEnable(GL_DEPTH_TEST);
glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
glMatrixMode(GL_PROJECTION);
glLoadIdentity();
glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 7.0);
glMatrixMode(GL_MODELVIEW);
glLoadIdentity();
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, {0.0f, 0.7f, 0.0f, 1.0f});
glLightfv(GL_LIGHT0, GL_AMBIENT, {0.3f, 0.3f, 0.3f, 1.0f});
glLightfv(GL_LIGHT0, GL_DIFFUSE, {0.5f, 0.5f, 0.5f, 1.0f});
glLightfv(GL_LIGHT0, GL_SPECULAR, {0.0f, 0.0f, 0.0f, 1.0f});
glLightfv(GL_LIGHT0, GL_POSITION, {0.0f, 0.0f, 1.0f, 0.0f});
glEnable(GL_LIGHTING);
glEnable(GL_LIGHT0);
glTranslatef(0.0f, 0.0f, -3.0f);
glBegin(GL_POLYGON);
glNormal3f(0, 0, 1);
glVertex3f(-0.5, 0.5, 0.5);
glVertex3f(-0.5, -0.5, 0.5);
glVertex3f(0.5, -0.5, 0.5);
glVertex3f(0.5, 0.5, 0.5);
glEnd();
glGetError();
";

#[test]
fn lit_face_has_the_gl_lighting_colour_on_both_backends() {
    let stream = parse(CUBE, "cube.glt").expect("parses");
    let mut images = Vec::new();
    for backend in [Backend::Egl, Backend::OsMesa] {
        let options = MesaOptions::new(backend, Driver::Llvmpipe, 1, 1);
        let (mut gl, lines) = match replay(&stream, options) {
            Ok(r) => r,
            Err(e) => {
                skip_or_fail(options, e);
                return;
            }
        };
        assert_eq!(lines, ["26: glGetError -> GL_NO_ERROR"]);
        let rgba = gl.read_color();
        // The face faces the light head-on: green = 0.2*0.7 (light model ambient)
        // + 0.3*0.7 (light ambient) + 0.5*0.7 (diffuse, N.L = 1) = 0.7 -> 179.
        assert_eq!(pixel(&rgba, 64, 32, 32), [0, 179, 0, 255], "{backend:?}");
        assert_eq!(pixel(&rgba, 64, 1, 1), [255, 255, 255, 255], "{backend:?}");
        images.push(rgba);
    }
    assert_eq!(images[0], images[1]);
}
