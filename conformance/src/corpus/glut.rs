//! `glut/`: every `glutSolid*` and `glutWire*` shape of freeglut 3.4, lit and unlit,
//! and programs in the style of the classic GLUT samples (a lit sphere, a robot arm
//! of pushed and popped matrices, lit teapots, the platonic solids). Each GLUT call
//! replays as the client-array calls freeglut issues, on minigl and on Mesa alike.

use super::glu::LIT_SMOOTH;
use super::{Builder, GenCase, BG};
use crate::compare::Class;

/// How a shape case is drawn (every one measured byte-identical to llvmpipe).
#[derive(Clone, Copy, PartialEq)]
enum Look {
    /// Lit, smooth shading.
    Lit,
    /// Unlit, one colour (the wire shapes).
    Unlit,
}

/// One shape case: name, about, the GLUT call, a scale for the view, the look.
struct Shape {
    name: &'static str,
    about: &'static str,
    call: &'static str,
    scale: f32,
    look: Look,
}

const fn s(
    name: &'static str,
    about: &'static str,
    call: &'static str,
    scale: f32,
    look: Look,
) -> Shape {
    Shape {
        name,
        about,
        call,
        scale,
        look,
    }
}

use Look::{Lit, Unlit};

fn shapes() -> Vec<Shape> {
    vec![
        s("glut/solid-sphere", "glutSolidSphere(1, 20, 16): one triangle strip per stack through 16-bit indices, lit", "glutSolidSphere 1 20 16", 1.0, Lit),
        s("glut/wire-sphere", "glutWireSphere(1, 20, 16): line strips along the slices, loops around the stacks", "glutWireSphere 1 20 16", 1.0, Unlit),
        s("glut/solid-cone", "glutSolidCone(1, 2, 16, 4): the base as a strip around its centre, then the side strips, lit", "glutSolidCone 1 2 16 4", 0.8, Lit),
        s("glut/wire-cone", "glutWireCone(1, 2, 16, 4): GL_LINES from base to apex and a loop per stack", "glutWireCone 1 2 16 4", 0.8, Unlit),
        s("glut/solid-cylinder", "glutSolidCylinder(0.8, 1.6, 18, 3): closed at both ends, lit", "glutSolidCylinder 0.8 1.6 18 3", 0.9, Lit),
        s("glut/wire-cylinder", "glutWireCylinder(0.8, 1.6, 18, 3)", "glutWireCylinder 0.8 1.6 18 3", 0.9, Unlit),
        s("glut/solid-torus", "glutSolidTorus(0.3, 0.9, 12, 24): one strip per side around the rings, lit", "glutSolidTorus 0.3 0.9 12 24", 1.0, Lit),
        s("glut/wire-torus", "glutWireTorus(0.3, 0.9, 12, 24): a loop per ring and per side", "glutWireTorus 0.3 0.9 12 24", 1.0, Unlit),
        s("glut/solid-cube", "glutSolidCube(1.2): 36 indices of triangles, each face its normal, lit", "glutSolidCube 1.2", 1.0, Lit),
        s("glut/wire-cube", "glutWireCube(1.2): a GL_LINE_LOOP per face from glDrawArrays", "glutWireCube 1.2", 1.0, Unlit),
        s("glut/solid-tetrahedron", "glutSolidTetrahedron: glDrawArrays of 12 vertices, lit", "glutSolidTetrahedron", 1.0, Lit),
        s("glut/wire-tetrahedron", "glutWireTetrahedron", "glutWireTetrahedron", 1.0, Unlit),
        s("glut/solid-octahedron", "glutSolidOctahedron, lit", "glutSolidOctahedron", 1.0, Lit),
        s("glut/wire-octahedron", "glutWireOctahedron", "glutWireOctahedron", 1.0, Unlit),
        s("glut/solid-dodecahedron", "glutSolidDodecahedron: pentagons as three triangles each, lit", "glutSolidDodecahedron", 0.6, Lit),
        s("glut/wire-dodecahedron", "glutWireDodecahedron", "glutWireDodecahedron", 0.6, Unlit),
        s("glut/solid-icosahedron", "glutSolidIcosahedron, lit", "glutSolidIcosahedron", 1.0, Lit),
        s("glut/wire-icosahedron", "glutWireIcosahedron", "glutWireIcosahedron", 1.0, Unlit),
        s("glut/solid-rhombic-dodecahedron", "glutSolidRhombicDodecahedron: rhombi as two triangles each, lit", "glutSolidRhombicDodecahedron", 1.0, Lit),
        s("glut/wire-rhombic-dodecahedron", "glutWireRhombicDodecahedron", "glutWireRhombicDodecahedron", 1.0, Unlit),
        s("glut/solid-sierpinski-sponge", "glutSolidSierpinskiSponge(3, {0 0 0}, 1): 64 tetrahedra from one glDrawArrays, lit, depth test GL_LEQUAL", "glutSolidSierpinskiSponge 3 {0 0 0} 1", 1.0, Lit),
        s("glut/wire-sierpinski-sponge", "glutWireSierpinskiSponge(2, {0.1 0 0}, 1.2): a loop per face", "glutWireSierpinskiSponge 2 {0.1 0 0} 1.2", 1.0, Unlit),
        s("glut/solid-teapot", "glutSolidTeapot(1): 32 Bézier patches evaluated 8×8, triangles through indices, texture coordinates as a client array (texturing off), lit", "glutSolidTeapot 1", 0.9, Lit),
        s("glut/wire-teapot", "glutWireTeapot(1): the patches' 10×10 grid as line strips", "glutWireTeapot 1", 0.9, Unlit),
        s("glut/solid-teacup", "glutSolidTeacup(2), lit", "glutSolidTeacup 2", 1.2, Lit),
        s("glut/wire-teacup", "glutWireTeacup(2)", "glutWireTeacup 2", 1.2, Unlit),
        s("glut/solid-teaspoon", "glutSolidTeaspoon(2), lit", "glutSolidTeaspoon 2", 1.2, Lit),
        s("glut/wire-teaspoon", "glutWireTeaspoon(2)", "glutWireTeaspoon 2", 1.2, Unlit),
    ]
}

/// The view every shape case starts with: perspective, the shape turned towards the
/// eye; lit cases get a light and a material.
fn view(b: &mut Builder, look: Look, scale: f32) {
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 40 1 1 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    if look == Unlit {
        b.l("glColor3f 0.6 1 0.8");
    } else {
        b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
        b.l("glLightfv GL_LIGHT0 GL_POSITION {1 2 3 0}");
        b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.3 0.6 0.9 1}");
    }
    b.l("glTranslatef 0 0 -4.5");
    b.l("glRotatef 25 1 0 0").l("glRotatef -35 0 1 0");
    if scale != 1.0 {
        b.l(format!("glScalef {scale} {scale} {scale}"));
    }
}

fn shape_case(c: &Shape) -> GenCase {
    let mut b = Builder::new(c.name, Class::Exact, c.about, 96, 96);
    view(&mut b, c.look, c.scale);
    if c.name.contains("sierpinski") {
        // The tetrahedra touch. Under GL_LESS one pixel where two meet differs from
        // llvmpipe (measured: their depths tie in one renderer, not in the other, a
        // last-bit difference of depth interpolation); GL_LEQUAL resolves the tie the
        // same way in both.
        b.l("glDepthFunc GL_LEQUAL");
    }
    b.l(c.call);
    b.l("glIsEnabled GL_VERTEX_ARRAY").get_error();
    b.finish()
}

/// A lit sphere, as the classic light sample draws it.
fn lit_sphere() -> GenCase {
    let mut b = Builder::new(
        "glut/sample-lit-sphere",
        Class::Shaded,
        "the classic lit-sphere sample: glutSolidSphere(1, 20, 16) under an orthographic projection kept square to the window, a white specular material of shininess 50 and a positional light",
        128,
        128,
    )
    .reason(LIT_SMOOTH);
    b.clear([0.0, 0.0, 0.0, 0.0]);
    b.l("glShadeModel GL_SMOOTH");
    b.l("glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}");
    b.l("glMaterialfv GL_FRONT GL_SHININESS {50}");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0}");
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glViewport 0 0 128 128");
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("glOrtho -1.5 1.5 -1.5 1.5 -10 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT");
    b.l("glutSolidSphere 1 20 16");
    b.l("glFlush");
    b.finish()
}

/// A two-joint robot arm of scaled wire cubes, each joint a pushed matrix.
fn robot_arm() -> GenCase {
    let mut b = Builder::new(
        "glut/sample-robot-arm",
        Class::Exact,
        "the classic robot-arm sample: a shoulder and an elbow, each a rotation about its joint and a glutWireCube scaled into a bone inside glPushMatrix/glPopMatrix, then a solid cube hand, unlit",
        128,
        128,
    );
    b.clear(BG);
    b.l("glShadeModel GL_FLAT");
    b.l("glViewport 0 0 128 128");
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 65 1 1 20");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glTranslatef 0 0 -5");
    b.l("glColor3f 1 1 1");
    b.l("glPushMatrix");
    b.l("glTranslatef -1 0 0");
    b.l("glRotatef 30 0 0 1");
    b.l("glTranslatef 1 0 0");
    b.l("glPushMatrix")
        .l("glScalef 2 0.4 1")
        .l("glutWireCube 1")
        .l("glPopMatrix");
    b.l("glTranslatef 1 0 0");
    b.l("glRotatef 45 0 0 1");
    b.l("glTranslatef 1 0 0");
    b.l("glPushMatrix")
        .l("glScalef 2 0.4 1")
        .l("glutWireCube 1")
        .l("glPopMatrix");
    b.l("glTranslatef 1.1 0 0");
    b.l("glColor3f 1 0.6 0.2");
    b.l("glutSolidCube 0.3");
    b.l("glPopMatrix");
    b.l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH");
    b.finish()
}

/// Lit teapots of different materials and sizes.
fn teapots() -> GenCase {
    let mut b = Builder::new(
        "glut/sample-teapots",
        Class::Shaded,
        "the classic teapots sample, smaller: four glutSolidTeapots of different materials (ambient, diffuse, specular, shininess) on a grid, two lights; the first teapot drawn fixes the normals of the others (freeglut computes them once, at size 0.45)",
        128,
        128,
    )
    .reason(LIT_SMOOTH);
    b.clear([0.1, 0.1, 0.1, 1.0]);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("glOrtho 0 4 0 4 -10 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glEnable GL_LIGHTING")
        .l("glEnable GL_LIGHT0")
        .l("glEnable GL_LIGHT1");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {0 3 3 0}");
    b.l("glLightfv GL_LIGHT1 GL_POSITION {-2 1 1 0}");
    b.l("glLightfv GL_LIGHT1 GL_DIFFUSE {0.3 0.3 0.6 1}");
    b.l("glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.2 0.2 0.2 1}");
    let pots: [(f32, f32, f32, [&str; 3], u32); 4] = [
        (
            1.0,
            3.0,
            0.45,
            ["0.25 0.15 0.06", "0.7 0.4 0.1", "0.77 0.46 0.2"],
            25,
        ),
        (
            3.0,
            3.0,
            0.6,
            ["0.02 0.17 0.02", "0.08 0.6 0.08", "0.63 0.73 0.63"],
            77,
        ),
        (
            1.0,
            1.0,
            0.7,
            ["0.2 0.2 0.2", "0.55 0.55 0.55", "0.7 0.7 0.7"],
            32,
        ),
        (
            3.0,
            1.0,
            0.5,
            ["0.17 0.01 0.01", "0.61 0.04 0.04", "0.73 0.63 0.63"],
            10,
        ),
    ];
    for (x, y, size, [amb, dif, spec], shine) in pots {
        b.l("glPushMatrix");
        b.l(format!("glTranslatef {x} {y} 0"));
        b.l("glRotatef 20 1 0 0");
        b.l(format!("glMaterialfv GL_FRONT GL_AMBIENT {{{amb} 1}}"));
        b.l(format!("glMaterialfv GL_FRONT GL_DIFFUSE {{{dif} 1}}"));
        b.l(format!("glMaterialfv GL_FRONT GL_SPECULAR {{{spec} 1}}"));
        b.l(format!("glMaterialf GL_FRONT GL_SHININESS {shine}"));
        b.l(format!("glutSolidTeapot {size}"));
        b.l("glPopMatrix");
    }
    b.get_error();
    b.finish()
}

/// The five platonic solids, each solid and wire.
fn platonic() -> GenCase {
    let mut b = Builder::new(
        "glut/sample-platonic-solids",
        Class::Exact,
        "the five platonic solids in a row, lit and solid, each with its wire edges drawn over it unlit (glPolygonOffset pushes the faces back), turned by different angles",
        160,
        64,
    );
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("glOrtho -5 5 -2 2 -10 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glEnable GL_POLYGON_OFFSET_FILL")
        .l("glPolygonOffset 1 1");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {1 1 2 0}");
    b.l("glEnable GL_LIGHT0");
    let solids = [
        ("Tetrahedron", -4.0, 0.9),
        ("Cube", -2.0, 1.1),
        ("Octahedron", 0.0, 0.9),
        ("Dodecahedron", 2.0, 0.5),
        ("Icosahedron", 4.0, 0.9),
    ];
    for (i, (name, x, scale)) in solids.into_iter().enumerate() {
        let args = if name == "Cube" { " 1" } else { "" };
        b.l("glPushMatrix");
        b.l(format!("glTranslatef {x} 0 0"));
        b.l(format!("glRotatef {} 1 1 0", 20 + 15 * i));
        b.l(format!("glScalef {scale} {scale} {scale}"));
        b.l("glEnable GL_LIGHTING");
        b.l(format!("glutSolid{name}{args}"));
        b.l("glDisable GL_LIGHTING");
        b.l("glColor3f 1 1 1");
        b.l(format!("glutWire{name}{args}"));
        b.l("glPopMatrix");
    }
    b.get_error();
    b.finish()
}

/// A solar system of display lists: the sun, a planet with its moon, a ringed planet.
fn solar_system() -> GenCase {
    let mut b = Builder::new(
        "glut/sample-solar-system",
        Class::Shaded,
        "the classic planets sample with display lists: a glutSolidSphere, a gluSphere of a flat-normal quadric and a gluDisk ring compiled into lists (the GLU and GLUT calls compile as the GL calls they issue, freeglut's array draws as the vertices they read), then called under pushed rotations and translations, lit",
        128,
        128,
    )
    .reason(LIT_SMOOTH);
    b.clear([0.0, 0.0, 0.05, 1.0]);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 50 1 1 30");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("gluLookAt 0 6 9 0 0 0 0 1 0");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {0 0 0 1}");
    b.l("glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.3 0.3 0.3 1}");
    b.l("gluNewQuadric");
    b.l("gluQuadricNormals 1 GLU_FLAT");
    b.l("glGenLists 3");
    b.l("glNewList 1 GL_COMPILE");
    b.l("glutSolidSphere 1 20 16");
    b.l("glEndList");
    b.l("glNewList 2 GL_COMPILE");
    b.l("gluSphere 1 0.3 12 8");
    b.l("glEndList");
    b.l("glNewList 3 GL_COMPILE_AND_EXECUTE");
    b.l("gluQuadricDrawStyle 1 GLU_FILL");
    b.l("glRotatef 80 1 0 0");
    b.l("gluDisk 1 0.5 0.8 24 2");
    b.l("glEndList");
    b.l("glLoadIdentity");
    b.l("gluLookAt 0 6 9 0 0 0 0 1 0");
    b.l("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT");
    // The sun glows: emission only.
    b.l("glMaterialfv GL_FRONT GL_EMISSION {1 0.8 0.2 1}");
    b.l("glCallList 1");
    b.l("glMaterialfv GL_FRONT GL_EMISSION {0 0 0 1}");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.3 0.5 1 1}");
    b.l("glPushMatrix");
    b.l("glRotatef 40 0 1 0").l("glTranslatef 3 0 0");
    b.l("glCallList 2");
    b.l("glPushMatrix");
    b.l("glRotatef 120 0 1 0")
        .l("glTranslatef 0.7 0 0")
        .l("glScalef 0.3 0.3 0.3");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.7 0.7 0.7 1}");
    b.l("glCallList 2");
    b.l("glPopMatrix");
    b.l("glPopMatrix");
    b.l("glPushMatrix");
    b.l("glRotatef -100 0 1 0").l("glTranslatef 4.5 0 0");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.9 0.7 0.4 1}");
    b.l("glScalef 0.5 0.5 0.5");
    b.l("glCallList 1");
    b.l("glCallList 3");
    b.l("glPopMatrix");
    b.get_error();
    b.finish()
}

pub(crate) fn cases() -> Vec<GenCase> {
    let mut out: Vec<GenCase> = shapes().iter().map(shape_case).collect();
    out.push(lit_sphere());
    out.push(robot_arm());
    out.push(teapots());
    out.push(platonic());
    out.push(solar_system());
    out
}
