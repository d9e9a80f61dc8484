//! State areas: transformations (`transform/`), GL errors (`errors/`), state queries
//! (`queries/`) and the remaining entry points (`functions/`).

use super::{reasons, rgba, Builder, GenCase, BG, PALETTE};
use crate::compare::Class;

pub(crate) fn cases() -> Vec<GenCase> {
    let mut out = Vec::new();
    out.extend(transform());
    out.extend(errors());
    out.extend(queries());
    out.extend(functions());
    out
}

// ---------------------------------------------------------------------------------
// transform/

/// An asymmetric flat "F" of three quads and a triangle in [-0.6, 0.6]², at z = 0, so
/// that flips, rotations and shears all show.
fn letter_f(b: &mut Builder) {
    b.rect(-0.6, -0.6, -0.3, 0.6, 0.0, rgba(PALETTE[0]));
    b.rect(-0.3, 0.35, 0.6, 0.6, 0.0, rgba(PALETTE[1]));
    b.rect(-0.3, -0.05, 0.3, 0.2, 0.0, rgba(PALETTE[2]));
    b.color3(PALETTE[3]);
    b.l("glBegin GL_TRIANGLES");
    b.v3([0.1, -0.6, 0.0])
        .v3([0.6, -0.6, 0.0])
        .v3([0.6, -0.2, 0.0]);
    b.l("glEnd");
}

fn transform() -> Vec<GenCase> {
    let mut out = Vec::new();
    let list: Vec<(&str, &str, Vec<&str>, Vec<&str>)> = vec![
        ("ortho-offcentre", "glOrtho(-0.5, 2, -1, 1.5, -1, 1)", vec!["glOrtho -0.5 2 -1 1.5 -1 1"], vec![]),
        ("ortho-mirrored", "glOrtho with left > right: a mirror image", vec!["glOrtho 1 -1 -1 1 -1 1"], vec![]),
        ("ortho2d", "gluOrtho2D(-1, 1.5, -0.8, 1.2)", vec!["gluOrtho2D -1 1.5 -0.8 1.2"], vec![]),
        ("frustum", "an off-centre glFrustum, the figure at z = -2.5", vec!["glFrustum -0.3 0.5 -0.4 0.35 1 5"], vec!["glTranslatef 0 0 -2.5"]),
        ("perspective", "gluPerspective(60, 1.3, 0.5, 10), the figure tilted away", vec!["gluPerspective 60 1.3 0.5 10"], vec!["glTranslatef 0 0 -1.8", "glRotatef -50 1 0 0"]),
        ("lookat", "gluLookAt from (1, 0.8, 2) at (0, 0, 0), y up", vec!["gluPerspective 45 1 0.5 10"], vec!["gluLookAt 1 0.8 2 0 0 0 0 1 0"]),
        ("lookat-tilted-up", "gluLookAt with a tilted, unnormalized up vector", vec!["gluPerspective 45 1 0.5 10"], vec!["gluLookAt -0.5 -1 2 0.1 0 0 2 3 0"]),
        ("trs-float", "glTranslatef, glRotatef about z, glScalef", vec![], vec!["glTranslatef 0.2 -0.1 0", "glRotatef 33 0 0 1", "glScalef 1.2 0.7 1"]),
        ("trs-double", "glTranslated, glRotated, glScaled", vec![], vec!["glTranslated 0.2 -0.1 0", "glRotated 33 0 0 1", "glScaled 1.2 0.7 1"]),
        ("rotate-axis", "glRotatef about an unnormalized oblique axis", vec![], vec!["glRotatef 75 1 2 3"]),
        ("rotate-large-angles", "glRotatef by 180, -90 and 720 degrees", vec![], vec!["glRotatef 180 0 1 0", "glRotatef -90 0 0 1", "glRotatef 720 1 0 0"]),
        ("scale-negative", "glScalef(-1, 1, 1) mirrors, reversing the winding of front faces (culled with GL_CULL_FACE)", vec![], vec!["glScalef -1 1 1", "glEnable GL_CULL_FACE", "glCullFace GL_FRONT"]),
        ("load-matrixf", "glLoadMatrixf of a shear", vec![], vec!["glLoadMatrixf {1 0.3 0 0 -0.4 1 0 0 0 0 1 0 0.1 -0.1 0 1}"]),
        ("load-matrixd", "glLoadMatrixd of a rotation and scale", vec![], vec!["glLoadMatrixd {0.6 0.8 0 0 -0.8 0.6 0 0 0 0 1 0 0 0 0 1.25}"]),
        ("mult-matrixf", "glMultMatrixf after a translation", vec![], vec!["glTranslatef 0.1 0.1 0", "glMultMatrixf {0.9 0 0 0 0.2 0.9 0 0 0 0 1 0 0 0 0 1}"]),
        ("mult-matrixd", "glMultMatrixd of a projective matrix (w varies with x)", vec![], vec!["glMultMatrixd {1 0 0 0.3 0 1 0 0 0 0 1 0 0 0 0 1}"]),
        ("push-pop-modelview", "glPushMatrix/glPopMatrix: transforms inside a push do not leak", vec![], vec!["glPushMatrix", "glRotatef 90 0 0 1", "glScalef 3 3 3", "glPopMatrix", "glPushMatrix", "glTranslatef 0.1 0 0", "glPopMatrix"]),
        ("push-pop-projection", "glPushMatrix/glPopMatrix on the projection stack", vec!["glPushMatrix", "glOrtho -3 3 -3 3 -1 1", "glPopMatrix", "glOrtho -1.2 1 -1 1.2 -1 1"], vec![]),
    ];
    for (tag, about, projection, modelview) in list {
        let name = format!("transform/{tag}");
        let mut b = Builder::new(&name, Class::Exact, about, 64, 64);
        b.clear(BG);
        b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
        for s in projection {
            b.l(s);
        }
        b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
        for s in modelview {
            b.l(s);
        }
        letter_f(&mut b);
        out.push(b.finish());
    }

    let mut b = Builder::new(
        "transform/hierarchy",
        Class::Exact,
        "a jointed arm drawn with nested glPushMatrix/glPopMatrix, glTranslatef and glRotatef",
        96,
        96,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glTranslatef -0.6 -0.6 0");
    for (k, c) in PALETTE.iter().take(4).enumerate() {
        b.l("glPushMatrix");
        b.l("glScalef 0.5 0.12 1");
        b.rect(0.0, -1.0, 1.0, 1.0, 0.0, rgba(*c));
        b.l("glPopMatrix");
        b.l("glTranslatef 0.5 0 0");
        b.l(format!("glRotatef {} 0 0 1", 25 + 10 * k));
        b.l("glPushMatrix")
            .l("glRotatef 45 0 0 1")
            .l("glScalef 0.08 0.08 1");
        b.rect(-1.0, -1.0, 1.0, 1.0, 0.0, rgba(PALETTE[11]));
        b.l("glPopMatrix");
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "transform/matrix-mode-interleaved",
        Class::Exact,
        "glMatrixMode switched back and forth; each call acts on the current mode's matrix",
        64,
        64,
    );
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION")
        .l("glLoadIdentity")
        .l("glOrtho -1 1 -1 1 -1 1");
    b.l("glMatrixMode GL_MODELVIEW")
        .l("glLoadIdentity")
        .l("glRotatef 10 0 0 1");
    b.l("glMatrixMode GL_PROJECTION").l("glScalef 0.8 0.8 1");
    b.l("glMatrixMode GL_MODELVIEW").l("glTranslatef 0.1 0.1 0");
    letter_f(&mut b);
    out.push(b.finish());

    let mut b = Builder::new(
        "transform/vertex-w",
        Class::Exact,
        "glVertex4f with w = 2 and w = 0.5: positions are divided by w",
        64,
        64,
    );
    b.clear(BG);
    b.color3(PALETTE[4]);
    b.l("glBegin GL_QUADS");
    b.l("glVertex4f -1.6 -1.6 0 2")
        .l("glVertex4f 0 -1.6 0 2")
        .l("glVertex4f 0 0 0 2")
        .l("glVertex4f -1.6 0 0 2");
    b.l("glEnd");
    b.color3(PALETTE[5]);
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex4f 0.05 0.05 0 0.5")
        .l("glVertex4f 0.45 0.05 0 0.5")
        .l("glVertex4f 0.25 0.45 0 0.5");
    b.l("glEnd");
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// errors/

/// A group of calls that must raise `error`, each followed by glGetError.
fn expect_each(b: &mut Builder, calls: &[&str]) {
    for c in calls {
        b.l(*c);
        b.get_error();
    }
}

/// A small flat triangle inside glBegin/glEnd with one illegal call in the middle.
fn illegal_inside(b: &mut Builder, call: &str, k: usize) {
    let x = -0.95 + (k % 6) as f32 * 0.32;
    let y = -0.95 + (k / 6) as f32 * 0.32;
    b.color3(PALETTE[k % PALETTE.len()]);
    b.l("glBegin GL_TRIANGLES");
    b.v2(x, y).v2(x + 0.28, y);
    b.l(call);
    b.v2(x + 0.14, y + 0.28);
    b.l("glEnd");
    b.get_error();
}

/// The calls that are illegal between glBegin and glEnd, grouped into streams.
const ILLEGAL_IN_BEGIN_END: [(&str, &[&str]); 4] = [
    (
        "matrix",
        &[
            "glMatrixMode GL_PROJECTION",
            "glLoadIdentity",
            "glLoadMatrixf {2 0 0 0 0 2 0 0 0 0 1 0 0 0 0 1}",
            "glLoadMatrixd {2 0 0 0 0 2 0 0 0 0 1 0 0 0 0 1}",
            "glMultMatrixf {2 0 0 0 0 2 0 0 0 0 1 0 0 0 0 1}",
            "glMultMatrixd {2 0 0 0 0 2 0 0 0 0 1 0 0 0 0 1}",
            "glPushMatrix",
            "glPopMatrix",
            "glTranslatef 0.5 0 0",
            "glTranslated 0.5 0 0",
            "glRotatef 90 0 0 1",
            "glRotated 90 0 0 1",
            "glScalef 2 2 2",
            "glScaled 2 2 2",
            "glFrustum -1 1 -1 1 1 3",
            "glOrtho -2 2 -2 2 -1 1",
            "gluPerspective 90 1 1 3",
            "gluLookAt 0 0 1 0 0 0 0 1 0",
            "gluOrtho2D -2 2 -2 2",
            "glViewport 0 0 10 10",
            "glDepthRange 0.5 1",
        ],
    ),
    (
        "state",
        &[
            "glEnable GL_CULL_FACE",
            "glDisable GL_DITHER",
            "glShadeModel GL_SMOOTH",
            "glPolygonMode GL_FRONT_AND_BACK GL_LINE",
            "glCullFace GL_FRONT",
            "glFrontFace GL_CW",
            "glPointSize 4",
            "glLineWidth 3",
            "glPolygonOffset 1 1",
            "glHint GL_PERSPECTIVE_CORRECTION_HINT GL_NICEST",
            "glScissor 0 0 5 5",
            "glDepthFunc GL_NEVER",
            "glDepthMask GL_FALSE",
            "glBlendFunc GL_ZERO GL_ZERO",
            "glColorMask GL_FALSE GL_FALSE GL_FALSE GL_FALSE",
            "glClipPlane GL_CLIP_PLANE0 {1 0 0 0}",
            "glColorMaterial GL_FRONT GL_EMISSION",
        ],
    ),
    (
        "lighting-and-framebuffer",
        &[
            "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 10",
            "glLighti GL_LIGHT0 GL_SPOT_EXPONENT 10",
            "glLightfv GL_LIGHT0 GL_DIFFUSE {1 0 0 1}",
            "glLightiv GL_LIGHT0 GL_POSITION {0 1 0 0}",
            "glLightModelf GL_LIGHT_MODEL_TWO_SIDE 1",
            "glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 1",
            "glLightModelfv GL_LIGHT_MODEL_AMBIENT {1 1 1 1}",
            "glLightModeliv GL_LIGHT_MODEL_AMBIENT {0 0 0 0}",
            "glClear GL_COLOR_BUFFER_BIT",
            "glClearColor 1 1 1 1",
            "glClearDepth 0",
            "glFlush",
            "glFinish",
            "glBegin GL_POINTS",
        ],
    ),
    (
        "queries",
        &[
            "glGetError",
            "glIsEnabled GL_DITHER",
            "glGetFloatv GL_CURRENT_COLOR",
            "glGetIntegerv GL_VIEWPORT",
            "glGetDoublev GL_DEPTH_RANGE",
            "glGetBooleanv GL_DEPTH_WRITEMASK",
            "glGetLightfv GL_LIGHT0 GL_DIFFUSE",
            "glGetMaterialfv GL_FRONT GL_DIFFUSE",
            "glGetClipPlane GL_CLIP_PLANE0",
            "glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE",
        ],
    ),
];

fn errors() -> Vec<GenCase> {
    let mut out = Vec::new();
    let scene = |b: &mut Builder| {
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glShadeModel GL_FLAT");
        b.get_error();
    };
    let mut b = Builder::new(
        "errors/invalid-enum",
        Class::Exact,
        "GL_INVALID_ENUM from every modelled setter given an enum outside its set; each call \
         is ignored (the quads drawn after show the state unchanged)",
        64,
        64,
    );
    scene(&mut b);
    expect_each(
        &mut b,
        &[
            "glEnable GL_FRONT",
            "glDisable GL_LESS",
            "glBegin GL_FRONT",
            "glMatrixMode GL_FRONT",
            "glShadeModel GL_LINE",
            "glPolygonMode GL_FRONT GL_SMOOTH",
            "glPolygonMode GL_LINE GL_FILL",
            "glCullFace GL_LINE",
            "glFrontFace GL_FRONT",
            "glDepthFunc GL_ONE",
            "glBlendFunc GL_FRONT GL_ONE",
            "glBlendFunc GL_ONE GL_FRONT",
            "glLightfv GL_LIGHT0 GL_SHININESS {1}",
            "glLightf GL_FRONT GL_SPOT_CUTOFF 10",
            "glMaterialf GL_LIGHT0 GL_SHININESS 10",
            "glMaterialfv GL_FRONT GL_SPOT_DIRECTION {1 0 0}",
            "glColorMaterial GL_FRONT GL_SHININESS",
            "glColorMaterial GL_LIGHT0 GL_DIFFUSE",
            "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL 6913",
            "glLightModelf GL_SHININESS 1",
            "glHint GL_FRONT GL_NICEST",
            "glHint GL_PERSPECTIVE_CORRECTION_HINT GL_FRONT",
            "glClipPlane GL_LIGHT0 {1 0 0 0}",
            "glEnable 0x4008",
        ],
    );
    b.rect(-0.9, -0.9, 0.9, 0.9, 0.0, rgba(PALETTE[0]));
    b.color3(PALETTE[1]);
    b.l("glBegin GL_TRIANGLES");
    b.v2(-0.5, -0.5).v2(0.5, -0.5).v2(0.0, 0.5);
    b.l("glEnd");
    b.get_error();
    out.push(b.finish());

    let mut b = Builder::new(
        "errors/invalid-enum-queries",
        Class::Exact,
        "GL_INVALID_ENUM from the query functions given a pname or target outside their set",
        64,
        64,
    );
    scene(&mut b);
    expect_each(
        &mut b,
        &[
            "glIsEnabled GL_FRONT",
            "glGetLightfv GL_LIGHT0 GL_SHININESS",
            "glGetLightfv GL_FRONT GL_DIFFUSE",
            "glGetMaterialfv GL_FRONT GL_SPOT_CUTOFF",
            "glGetMaterialfv GL_FRONT_AND_BACK GL_DIFFUSE",
            "glGetClipPlane GL_LIGHT0",
            "glReadPixels 0 0 1 1 GL_FRONT GL_UNSIGNED_BYTE",
            "glReadPixels 0 0 1 1 GL_RGBA GL_FRONT",
        ],
    );
    out.push(b.finish());

    let mut b = Builder::new(
        "errors/invalid-value",
        Class::Exact,
        "GL_INVALID_VALUE from negative sizes, line widths and point sizes of zero or less, \
         spot, attenuation and shininess values out of range, and unknown glClear bits",
        64,
        64,
    );
    scene(&mut b);
    expect_each(
        &mut b,
        &[
            "glViewport 0 0 -1 10",
            "glViewport 0 0 10 -1",
            "glScissor 0 0 -10 10",
            "glScissor 0 0 10 -1",
            "glLineWidth 0",
            "glLineWidth -1",
            "glPointSize 0",
            "glPointSize -2",
            "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 129",
            "glLightf GL_LIGHT0 GL_SPOT_EXPONENT -1",
            "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 91",
            "glLightf GL_LIGHT0 GL_SPOT_CUTOFF -1",
            "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 179",
            "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION -1",
            "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION -0.5",
            "glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION -2",
            "glMaterialf GL_FRONT GL_SHININESS 129",
            "glMaterialf GL_FRONT GL_SHININESS -1",
            "glClear 0x1",
            "glReadPixels 0 0 -1 1 GL_RGBA GL_UNSIGNED_BYTE",
        ],
    );
    b.l("glGetIntegerv GL_VIEWPORT")
        .l("glGetFloatv GL_LINE_WIDTH")
        .l("glGetFloatv GL_POINT_SIZE");
    b.l("glGetLightfv GL_LIGHT0 GL_SPOT_CUTOFF")
        .l("glGetMaterialfv GL_FRONT GL_SHININESS");
    b.rect(-0.9, -0.9, 0.9, 0.9, 0.0, rgba(PALETTE[2]));
    out.push(b.finish());

    for (tag, calls) in ILLEGAL_IN_BEGIN_END {
        let name = format!("errors/begin-end-{tag}");
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!(
                "GL_INVALID_OPERATION for each {tag} call between glBegin and glEnd; the call is \
                 ignored and the triangle around it still drawn"
            ),
            64,
            64,
        );
        scene(&mut b);
        for (k, c) in calls.iter().enumerate() {
            illegal_inside(&mut b, c, k);
        }
        b.l("glGetIntegerv GL_MATRIX_MODE")
            .l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH");
        b.l("glGetFloatv GL_MODELVIEW_MATRIX")
            .l("glGetIntegerv GL_VIEWPORT");
        out.push(b.finish());
    }

    let mut b = Builder::new(
        "errors/begin-end-legal",
        Class::Exact,
        "the calls that are legal between glBegin and glEnd (vertex, colour, normal, material) raise no error",
        64,
        64,
    );
    scene(&mut b);
    b.l("glBegin GL_TRIANGLES");
    b.l("glColor3f 1 0 0")
        .l("glNormal3f 0 0 1")
        .l("glMaterialf GL_FRONT GL_SHININESS 5");
    b.l("glMaterialfv GL_FRONT GL_DIFFUSE {0.5 0.5 0.5 1}")
        .l("glMateriali GL_BACK GL_SHININESS 3");
    b.l("glMaterialiv GL_FRONT GL_EMISSION {0 0 0 2147483647}");
    b.l("glVertex2f -0.8 -0.8")
        .l("glColor4ub 0 255 0 255")
        .l("glVertex2f 0.8 -0.8");
    b.l("glNormal3b 0 0 127")
        .l("glColor3d 0 0 1")
        .l("glVertex2f 0 0.8");
    b.l("glEnd");
    b.get_error();
    b.l("glGetMaterialfv GL_FRONT GL_SHININESS")
        .l("glGetMaterialfv GL_BACK GL_SHININESS");
    out.push(b.finish());

    let mut b = Builder::new(
        "errors/begin-end-pairing",
        Class::Exact,
        "glEnd without glBegin and glBegin inside glBegin raise GL_INVALID_OPERATION; the outer primitive continues",
        64,
        64,
    );
    scene(&mut b);
    b.l("glEnd");
    b.get_error();
    b.color3(PALETTE[3]);
    b.l("glBegin GL_TRIANGLES").v2(-0.9, -0.9).v2(0.9, -0.9);
    b.l("glBegin GL_LINES");
    b.v2(0.0, 0.9).l("glEnd");
    b.get_error();
    b.l("glEnd");
    b.get_error();
    out.push(b.finish());

    let mut b = Builder::new(
        "errors/stacks",
        Class::Exact,
        "GL_STACK_UNDERFLOW popping a stack of depth 1 and GL_STACK_OVERFLOW pushing past 32, \
         on the modelview and projection stacks; the failed push or pop leaves the matrix as it was",
        64,
        64,
    );
    scene(&mut b);
    b.l("glPopMatrix");
    b.get_error();
    b.l("glTranslatef 0.2 0 0");
    for _ in 0..31 {
        b.l("glPushMatrix");
    }
    b.get_error();
    b.l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH");
    b.l("glPushMatrix");
    b.get_error();
    b.l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH");
    b.l("glMatrixMode GL_PROJECTION");
    for _ in 0..32 {
        b.l("glPushMatrix");
    }
    b.get_error();
    b.l("glGetIntegerv GL_PROJECTION_STACK_DEPTH");
    for _ in 0..32 {
        b.l("glPopMatrix");
    }
    b.get_error();
    b.l("glGetIntegerv GL_PROJECTION_STACK_DEPTH");
    b.l("glMatrixMode GL_MODELVIEW");
    b.rect(-0.5, -0.5, 0.5, 0.5, 0.0, rgba(PALETTE[4]));
    b.l("glGetFloatv GL_MODELVIEW_MATRIX");
    out.push(b.finish());

    let mut b = Builder::new(
        "errors/first-error-kept",
        Class::Exact,
        "the error flag keeps the first error until glGetError reads it; then GL_NO_ERROR",
        64,
        64,
    );
    scene(&mut b);
    b.l("glEnable GL_FRONT").l("glLineWidth 0").l("glPopMatrix");
    b.get_error();
    b.get_error();
    b.l("glLineWidth -1").l("glEnable GL_FRONT");
    b.get_error();
    b.get_error();
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// queries/

/// Every state value `glGet*` reads that does not depend on the implementation.
const STATE_PNAMES: &[&str] = &[
    "GL_CURRENT_COLOR",
    "GL_CURRENT_NORMAL",
    "GL_POINT_SIZE",
    "GL_LINE_WIDTH",
    "GL_POLYGON_MODE",
    "GL_CULL_FACE_MODE",
    "GL_FRONT_FACE",
    "GL_SHADE_MODEL",
    "GL_COLOR_MATERIAL_FACE",
    "GL_COLOR_MATERIAL_PARAMETER",
    "GL_DEPTH_RANGE",
    "GL_DEPTH_WRITEMASK",
    "GL_DEPTH_CLEAR_VALUE",
    "GL_DEPTH_FUNC",
    "GL_MATRIX_MODE",
    "GL_VIEWPORT",
    "GL_MODELVIEW_STACK_DEPTH",
    "GL_PROJECTION_STACK_DEPTH",
    "GL_MODELVIEW_MATRIX",
    "GL_PROJECTION_MATRIX",
    "GL_BLEND_DST",
    "GL_BLEND_SRC",
    "GL_SCISSOR_BOX",
    "GL_COLOR_CLEAR_VALUE",
    "GL_COLOR_WRITEMASK",
    "GL_LIGHT_MODEL_AMBIENT",
    "GL_LIGHT_MODEL_LOCAL_VIEWER",
    "GL_LIGHT_MODEL_TWO_SIDE",
    "GL_LIGHT_MODEL_COLOR_CONTROL",
    "GL_PERSPECTIVE_CORRECTION_HINT",
    "GL_POLYGON_OFFSET_UNITS",
    "GL_POLYGON_OFFSET_FACTOR",
];

/// Capabilities of glEnable/glIsEnabled.
const CAPS: &[&str] = &[
    "GL_CULL_FACE",
    "GL_LIGHTING",
    "GL_COLOR_MATERIAL",
    "GL_DEPTH_TEST",
    "GL_NORMALIZE",
    "GL_BLEND",
    "GL_SCISSOR_TEST",
    "GL_POLYGON_OFFSET_POINT",
    "GL_POLYGON_OFFSET_LINE",
    "GL_POLYGON_OFFSET_FILL",
    "GL_RESCALE_NORMAL",
    "GL_CLIP_PLANE0",
    "GL_CLIP_PLANE1",
    "GL_CLIP_PLANE2",
    "GL_CLIP_PLANE3",
    "GL_CLIP_PLANE4",
    "GL_CLIP_PLANE5",
    "GL_LIGHT0",
    "GL_LIGHT1",
    "GL_LIGHT2",
    "GL_LIGHT3",
    "GL_LIGHT4",
    "GL_LIGHT5",
    "GL_LIGHT6",
    "GL_LIGHT7",
    "GL_DITHER",
];

/// Limits and framebuffer properties: fixed by the implementation.
const LIMIT_PNAMES: &[&str] = &[
    "GL_MAX_LIGHTS",
    "GL_MAX_CLIP_PLANES",
    "GL_MAX_MODELVIEW_STACK_DEPTH",
    "GL_MAX_PROJECTION_STACK_DEPTH",
    "GL_MAX_VIEWPORT_DIMS",
    "GL_SUBPIXEL_BITS",
    "GL_RED_BITS",
    "GL_GREEN_BITS",
    "GL_BLUE_BITS",
    "GL_ALPHA_BITS",
    "GL_DEPTH_BITS",
    "GL_POINT_SIZE_RANGE",
    "GL_LINE_WIDTH_RANGE",
];

const LIGHT_PNAMES: &[&str] = &[
    "GL_AMBIENT",
    "GL_DIFFUSE",
    "GL_SPECULAR",
    "GL_POSITION",
    "GL_SPOT_DIRECTION",
    "GL_SPOT_EXPONENT",
    "GL_SPOT_CUTOFF",
    "GL_CONSTANT_ATTENUATION",
    "GL_LINEAR_ATTENUATION",
    "GL_QUADRATIC_ATTENUATION",
];

const MATERIAL_PNAMES: &[&str] = &[
    "GL_AMBIENT",
    "GL_DIFFUSE",
    "GL_SPECULAR",
    "GL_EMISSION",
    "GL_SHININESS",
    "GL_COLOR_INDEXES",
];

const GETTERS: [&str; 4] = [
    "glGetFloatv",
    "glGetIntegerv",
    "glGetBooleanv",
    "glGetDoublev",
];

/// [`STATE_PNAMES`] for `getter`; the matrices are not read as integers (Mesa does not
/// round them as GL 1.5 section 6.1.2 says; see `queries()`).
fn state_pnames(getter: &str) -> Vec<&'static str> {
    STATE_PNAMES
        .iter()
        .copied()
        .filter(|p| getter != "glGetIntegerv" || !p.ends_with("_MATRIX"))
        .collect()
}

fn get_all(b: &mut Builder, getter: &str, pnames: &[&str]) {
    for p in pnames {
        b.l(format!("{getter} {p}"));
    }
}

/// Sets every piece of state in [`STATE_PNAMES`] away from its default.
fn set_state(b: &mut Builder) {
    for s in [
        "glColor4f 0.25 0.5 0.75 0.125",
        "glNormal3f 0.5 -0.25 2",
        "glPointSize 3.5",
        "glLineWidth 2.25",
        "glPolygonMode GL_FRONT GL_LINE",
        "glPolygonMode GL_BACK GL_POINT",
        "glCullFace GL_FRONT_AND_BACK",
        "glFrontFace GL_CW",
        "glShadeModel GL_FLAT",
        "glColorMaterial GL_BACK GL_SPECULAR",
        "glDepthRange 0.25 0.75",
        "glDepthMask GL_FALSE",
        "glClearDepth 0.375",
        "glDepthFunc GL_GEQUAL",
        "glViewport 3 5 40 30",
        "glMatrixMode GL_PROJECTION",
        "glPushMatrix",
        "glOrtho -2 2 -1 1 0.5 4",
        "glMatrixMode GL_MODELVIEW",
        "glPushMatrix",
        "glPushMatrix",
        "glTranslatef 1 2 3",
        "glScalef 2 0.5 4",
        "glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_DST_COLOR",
        "glScissor 1 2 30 40",
        "glClearColor 0.125 0.25 0.5 1",
        "glColorMask GL_TRUE GL_FALSE GL_TRUE GL_FALSE",
        "glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.1 0.3 0.5 0.7}",
        "glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 1",
        "glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1",
        "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL 0x81FA",
        "glHint GL_PERSPECTIVE_CORRECTION_HINT GL_NICEST",
        "glPolygonOffset 1.5 -2",
    ] {
        b.l(s);
    }
}

fn queries() -> Vec<GenCase> {
    let mut out = Vec::new();
    let q = |name: &str, about: &str| -> Builder {
        let mut b = Builder::new(name, Class::Exact, about, 64, 64);
        b.clear(BG);
        b
    };
    for getter in GETTERS {
        let short = getter[5..getter.len() - 1].to_ascii_lowercase();
        let mut b = q(
            &format!("queries/defaults-{short}"),
            &format!("{getter} of every modelled state value and capability at its initial value"),
        );
        get_all(&mut b, getter, &state_pnames(getter));
        get_all(&mut b, getter, CAPS);
        b.get_error();
        out.push(b.finish());

        let mut b = q(
            &format!("queries/set-{short}"),
            &format!(
                "{getter} of every modelled state value after setting it away from its default \
                 (conversions between float, integer and boolean, GL 1.5 section 6.1.2)"
            ),
        );
        set_state(&mut b);
        get_all(&mut b, getter, &state_pnames(getter));
        b.get_error();
        out.push(b.finish());
    }

    // glGetIntegerv of a matrix is left out of the Mesa corpus: GL 1.5 section 6.1.2
    // rounds matrix entries to the nearest integer, Mesa 22.3 maps them like colours
    // (1.0 to 2^31 - 1). minigl follows the specification (tests/mesa_divergences.rs).

    let mut b = q(
        "queries/is-enabled",
        "glIsEnabled of every capability at its default, after glEnable, and after glDisable",
    );
    for cap in CAPS {
        b.l(format!("glIsEnabled {cap}"));
    }
    for cap in CAPS {
        b.l(format!("glEnable {cap}"));
    }
    for cap in CAPS {
        b.l(format!("glIsEnabled {cap}"));
    }
    for cap in CAPS.iter().step_by(2) {
        b.l(format!("glDisable {cap}"));
    }
    for cap in CAPS {
        b.l(format!("glIsEnabled {cap}"));
    }
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/limits",
        "implementation limits and framebuffer bits, as Mesa llvmpipe reports them",
    );
    for getter in ["glGetIntegerv", "glGetFloatv"] {
        get_all(&mut b, getter, LIMIT_PNAMES);
    }
    out.push(b.finish());

    let mut b = q(
        "queries/lights-default",
        "glGetLightfv of every parameter of GL_LIGHT0 (white diffuse and specular) and of \
         GL_LIGHT1 and GL_LIGHT7 (black)",
    );
    for light in ["GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7"] {
        for p in LIGHT_PNAMES {
            b.l(format!("glGetLightfv {light} {p}"));
        }
    }
    out.push(b.finish());

    let mut b = q(
        "queries/lights-set",
        "glGetLightfv after setting each parameter; position and spot direction are returned \
         in eye coordinates (transformed by the modelview at the time they were set)",
    );
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glLightfv GL_LIGHT2 GL_AMBIENT {0.1 0.2 0.3 0.4}");
    b.l("glLightfv GL_LIGHT2 GL_DIFFUSE {1.5 -0.5 0.25 1}");
    b.l("glLightiv GL_LIGHT2 GL_SPECULAR {2147483647 0 1073741823 2147483647}");
    b.l("glTranslatef 1 2 3").l("glRotatef 90 0 1 0");
    b.l("glLightfv GL_LIGHT2 GL_POSITION {1 0 0 1}");
    b.l("glLightfv GL_LIGHT3 GL_POSITION {0 0 1 0}");
    b.l("glLightfv GL_LIGHT2 GL_SPOT_DIRECTION {0 0 -1}");
    b.l("glLoadIdentity");
    b.l("glLightf GL_LIGHT2 GL_SPOT_EXPONENT 12.5")
        .l("glLighti GL_LIGHT2 GL_SPOT_CUTOFF 45");
    b.l("glLightf GL_LIGHT2 GL_CONSTANT_ATTENUATION 0.5");
    b.l("glLightf GL_LIGHT2 GL_LINEAR_ATTENUATION 0.25");
    b.l("glLightf GL_LIGHT2 GL_QUADRATIC_ATTENUATION 0.125");
    for light in ["GL_LIGHT2", "GL_LIGHT3"] {
        for p in LIGHT_PNAMES {
            b.l(format!("glGetLightfv {light} {p}"));
        }
    }
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/materials",
        "glGetMaterialfv of every parameter for GL_FRONT and GL_BACK: defaults, then after \
         glMaterial* on one face, both faces, and through GL_COLOR_MATERIAL",
    );
    let dump = |b: &mut Builder| {
        for face in ["GL_FRONT", "GL_BACK"] {
            for p in MATERIAL_PNAMES {
                b.l(format!("glGetMaterialfv {face} {p}"));
            }
        }
    };
    dump(&mut b);
    b.l("glMaterialfv GL_FRONT GL_AMBIENT {0.1 0.2 0.3 0.4}");
    b.l("glMaterialfv GL_BACK GL_DIFFUSE {0.5 0.6 0.7 0.8}");
    b.l("glMaterialfv GL_FRONT_AND_BACK GL_SPECULAR {0.9 1 0 0.5}");
    b.l("glMaterialiv GL_FRONT GL_EMISSION {0 1073741823 2147483647 2147483647}");
    b.l("glMaterialf GL_BACK GL_SHININESS 64.5");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.3 0.3 0.9 1}");
    dump(&mut b);
    b.l("glColorMaterial GL_BACK GL_EMISSION")
        .l("glEnable GL_COLOR_MATERIAL");
    b.l("glColor4f 0.75 0.5 0.25 1");
    dump(&mut b);
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/clip-planes",
        "glGetClipPlane: defaults, then planes given under a modelview, returned in eye \
         coordinates (GL 1.5 section 2.12)",
    );
    b.l("glGetClipPlane GL_CLIP_PLANE0");
    b.l("glClipPlane GL_CLIP_PLANE0 {1 2 3 4}");
    b.l("glTranslatef 1 0 0").l("glScalef 2 2 2");
    b.l("glClipPlane GL_CLIP_PLANE5 {0 1 0 -0.5}");
    b.l("glRotatef 90 0 0 1");
    b.l("glClipPlane GL_CLIP_PLANE3 {1 0 0 0}");
    for i in 0..6 {
        b.l(format!("glGetClipPlane GL_CLIP_PLANE{i}"));
    }
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/matrices",
        "the modelview and projection matrices (glGetFloatv and glGetDoublev) after each \
         transformation call: rounding of rotations and of the GLU helpers against Mesa",
    );
    for s in [
        "glTranslatef 1.5 -2 0.25",
        "glRotatef 30 1 0 0",
        "glRotatef 45 0 1 0",
        "glRotatef 60 0 0 1",
        "glRotatef 90 0 0 1",
        "glRotatef 120 1 1 1",
        "glRotated 33.3 0.2 0.4 -1",
        "glScalef 2 3 0.5",
        "glScaled 0.1 0.2 0.3",
        "glTranslated 1e-3 1e3 -7",
        "glMultMatrixf {1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16}",
        "glLoadMatrixd {0.5 0 0 0 0 0.25 0 0 0 0 0.125 0 1 2 3 1}",
        "gluLookAt 1 2 3 0 0 0 0 1 0",
    ] {
        b.l("glLoadIdentity").l(s);
        b.l("glGetFloatv GL_MODELVIEW_MATRIX");
    }
    b.l("glGetDoublev GL_MODELVIEW_MATRIX");
    b.l("glMatrixMode GL_PROJECTION");
    for s in [
        "glFrustum -1 1 -1 1 1 10",
        "glFrustum -0.3 0.7 -0.2 0.4 0.5 100",
        "glOrtho -1 1 -1 1 -1 1",
        "glOrtho 0 640 0 480 -5 5",
        "gluPerspective 60 1.333 0.1 100",
        "gluPerspective 30 0.5 2 3",
        "gluOrtho2D -2 3 -4 5",
    ] {
        b.l("glLoadIdentity").l(s);
        b.l("glGetFloatv GL_PROJECTION_MATRIX");
    }
    b.l("glGetDoublev GL_PROJECTION_MATRIX");
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/current-values",
        "GL_CURRENT_COLOR and GL_CURRENT_NORMAL after each glColor*/glNormal* variant: \
         integer-to-float conversions (GL 1.5 table 2.9) and no clamping on input",
    );
    for s in [
        "glColor3f 0.1 0.2 0.3",
        "glColor4f 1.5 -0.5 0.25 2",
        "glColor3d 0.7 0.8 0.9",
        "glColor4d 0.1 0.2 0.3 0.4",
        "glColor3ub 255 128 1",
        "glColor4ub 0 64 127 200",
        "glColor3fv {0.5 0.25 0.125}",
        "glColor4fv {0.5 0.25 0.125 0.0625}",
        "glColor3dv {0.3 0.6 0.9}",
        "glColor4dv {0.9 0.6 0.3 0}",
        "glColor3ubv {10 20 30}",
        "glColor4ubv {40 50 60 70}",
    ] {
        b.l(s).l("glGetFloatv GL_CURRENT_COLOR");
    }
    b.l("glGetIntegerv GL_CURRENT_COLOR");
    for s in [
        "glNormal3f 0.1 0.2 0.3",
        "glNormal3d 3 4 5",
        "glNormal3b 127 -128 0",
        "glNormal3s 32767 -32768 100",
        "glNormal3i 2147483647 -2147483648 0",
        "glNormal3fv {0 0 -1}",
        "glNormal3dv {1 1 1}",
        "glNormal3bv {1 -1 64}",
        "glNormal3sv {16384 0 -16384}",
        "glNormal3iv {1073741824 0 0}",
    ] {
        b.l(s).l("glGetFloatv GL_CURRENT_NORMAL");
    }
    b.l("glGetIntegerv GL_CURRENT_NORMAL");
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/clamping",
        "values GL clamps when they are set (clear colour, clear depth, depth range) and \
         values it keeps unclamped (light-model ambient, material colours), read back",
    );
    b.l("glClearColor 2 -1 0.5 1.5")
        .l("glGetFloatv GL_COLOR_CLEAR_VALUE");
    b.l("glClearDepth 2").l("glGetFloatv GL_DEPTH_CLEAR_VALUE");
    b.l("glClearDepth -1")
        .l("glGetDoublev GL_DEPTH_CLEAR_VALUE");
    b.l("glDepthRange -1 2").l("glGetFloatv GL_DEPTH_RANGE");
    b.l("glDepthRange 0.75 0.25")
        .l("glGetDoublev GL_DEPTH_RANGE");
    b.l("glLightModelfv GL_LIGHT_MODEL_AMBIENT {2 -1 0.5 1}")
        .l("glGetFloatv GL_LIGHT_MODEL_AMBIENT");
    b.l("glMaterialfv GL_FRONT GL_DIFFUSE {3 -2 0.5 1}")
        .l("glGetMaterialfv GL_FRONT GL_DIFFUSE");
    b.l("glLightfv GL_LIGHT0 GL_AMBIENT {-1 2 0 1}")
        .l("glGetLightfv GL_LIGHT0 GL_AMBIENT");
    b.l("glPointSize 1000").l("glGetFloatv GL_POINT_SIZE");
    b.l("glLineWidth 1000").l("glGetFloatv GL_LINE_WIDTH");
    b.l("glClear GL_COLOR_BUFFER_BIT");
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/read-pixels",
        "glReadPixels of flat regions: single pixels, a 3×2 block across two colours, a \
         block reaching past the window edge, and an empty read",
    );
    b.pixel_ortho();
    b.rect(0.0, 0.0, 20.0, 64.0, 0.0, [1.0, 0.0, 0.0, 1.0]);
    b.rect(20.0, 0.0, 40.0, 64.0, 0.0, [0.0, 0.6, 1.0, 0.4]);
    b.l("glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glReadPixels 63 63 1 1 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glReadPixels 18 10 3 2 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glReadPixels 19 30 2 1 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glReadPixels 62 62 4 4 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glReadPixels 0 0 0 0 GL_RGBA GL_UNSIGNED_BYTE");
    b.get_error();
    out.push(b.finish());

    let mut b = q(
        "queries/stack-depths",
        "GL_MODELVIEW_STACK_DEPTH and GL_PROJECTION_STACK_DEPTH through pushes and pops, and \
         the matrix restored by each pop",
    );
    for k in 0..4 {
        b.l("glPushMatrix").l(format!("glTranslatef {k} 0 0"));
        b.l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH");
    }
    for _ in 0..4 {
        b.l("glPopMatrix")
            .l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH")
            .l("glGetFloatv GL_MODELVIEW_MATRIX");
    }
    b.l("glMatrixMode GL_PROJECTION")
        .l("glPushMatrix")
        .l("glPushMatrix");
    b.l("glGetIntegerv GL_PROJECTION_STACK_DEPTH")
        .l("glGetIntegerv GL_MODELVIEW_STACK_DEPTH");
    b.l("glPopMatrix")
        .l("glGetIntegerv GL_PROJECTION_STACK_DEPTH");
    b.get_error();
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// functions/

fn functions() -> Vec<GenCase> {
    let mut out = Vec::new();
    let mut b = Builder::new(
        "functions/vertex-variants",
        Class::Exact,
        "every glVertex* variant (2/3/4 components; f, d, i, s; scalar and vector) draws one \
         flat triangle in window coordinates",
        96,
        96,
    );
    b.clear(BG).pixel_ortho();
    let variants = [
        "2f", "3f", "4f", "2d", "3d", "4d", "2i", "3i", "4i", "2s", "3s", "4s", "2fv", "3fv",
        "4fv", "2dv", "3dv", "4dv", "2iv", "3iv", "4iv", "2sv", "3sv", "4sv",
    ];
    for (k, v) in variants.iter().enumerate() {
        let (x, y) = ((k % 6) as i32 * 16 + 1, (k / 6) as i32 * 24 + 2);
        b.color3(PALETTE[k % PALETTE.len()]);
        b.l("glBegin GL_TRIANGLES");
        let n: usize = v[..1].parse().unwrap_or(2);
        for (px, py) in [(x, y), (x + 14, y + 3), (x + 5, y + 20)] {
            let mut vals = vec![px.to_string(), py.to_string()];
            if n >= 3 {
                vals.push("0".into());
            }
            if n == 4 {
                vals.push("1".into());
            }
            let args = vals.join(" ");
            if v.ends_with('v') {
                b.l(format!("glVertex{v} {{{args}}}"));
            } else {
                b.l(format!("glVertex{v} {args}"));
            }
        }
        b.l("glEnd");
    }
    b.get_error();
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/color-variants",
        Class::Exact,
        "every glColor* variant on a flat quad, with values that test the float-to-8-bit \
         conversion (0.5, 1/3, 0.999, 0.001) and clamping at rasterization (1.5, -0.5)",
        96,
        64,
    );
    b.clear(BG).pixel_ortho();
    let colors = [
        "glColor3f 0.5 0.33333334 0.999",
        "glColor4f 0.001 0.499 0.501 1",
        "glColor3d 0.2509803921 0.7490196078 0.0019607843",
        "glColor4d 1.5 -0.5 0.5 1",
        "glColor3ub 1 127 254",
        "glColor4ub 128 129 130 255",
        "glColor3fv {0.1 0.2 0.3}",
        "glColor4fv {0.4 0.5 0.6 0.7}",
        "glColor3dv {0.7 0.8 0.9}",
        "glColor4dv {0.25 0.75 0.125 0.875}",
        "glColor3ubv {17 34 51}",
        "glColor4ubv {68 85 102 119}",
    ];
    for (k, c) in colors.iter().enumerate() {
        let (x, y) = ((k % 6) as f32 * 16.0, (k / 6) as f32 * 32.0);
        b.l(*c);
        b.l("glBegin GL_QUADS");
        b.v2(x, y)
            .v2(x + 16.0, y)
            .v2(x + 16.0, y + 32.0)
            .v2(x, y + 32.0);
        b.l("glEnd");
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/normal-variants",
        Class::Shaded,
        "every glNormal3* variant on a lit flat quad (integer normals map to [-1, 1])",
        96,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {0.3 0.4 1 0}");
    let normals = [
        "glNormal3f 0.2 0.1 0.9",
        "glNormal3d -0.3 0.2 0.8",
        "glNormal3b 20 -40 100",
        "glNormal3s 8000 3000 30000",
        "glNormal3i 300000000 -600000000 1800000000",
        "glNormal3fv {0 0.6 0.8}",
        "glNormal3dv {0.6 0 0.8}",
        "glNormal3bv {-60 10 90}",
        "glNormal3sv {0 -10000 30000}",
        "glNormal3iv {1000000000 1000000000 1000000000}",
        "glNormal3f 0 0 1",
        "glNormal3f 0 0 -1",
    ];
    for (k, n) in normals.iter().enumerate() {
        let (x, y) = ((k % 6) as f32 * 16.0, (k / 6) as f32 * 32.0);
        b.l(*n);
        b.l("glBegin GL_QUADS");
        b.v2(x, y)
            .v2(x + 16.0, y)
            .v2(x + 16.0, y + 32.0)
            .v2(x, y + 32.0);
        b.l("glEnd");
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/hint-flush-finish",
        Class::Exact,
        "glHint for every target and mode, glFlush and glFinish: no effect on the picture",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    for target in [
        "GL_PERSPECTIVE_CORRECTION_HINT",
        "GL_POINT_SMOOTH_HINT",
        "GL_LINE_SMOOTH_HINT",
        "GL_POLYGON_SMOOTH_HINT",
        "GL_FOG_HINT",
    ] {
        for mode in ["GL_FASTEST", "GL_NICEST", "GL_DONT_CARE"] {
            b.l(format!("glHint {target} {mode}"));
        }
    }
    b.get_error();
    b.rect(-0.7, -0.7, 0.7, 0.7, 0.0, rgba(PALETTE[6]));
    b.l("glFlush");
    b.rect(-0.3, -0.9, 0.9, 0.2, 0.0, rgba(PALETTE[7]));
    b.l("glFinish");
    b.get_error();
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/clear-buffers",
        Class::Exact,
        "glClear of the colour buffer alone keeps the depth buffer and vice versa",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glEnable GL_DEPTH_TEST");
    b.rect(-0.8, -0.8, 0.4, 0.4, 0.5, rgba(PALETTE[0]));
    b.l("glClearColor 0 0.4 0.6 1")
        .l("glClear GL_COLOR_BUFFER_BIT");
    b.rect(-0.5, -0.5, 0.8, 0.8, 0.0, rgba(PALETTE[1]));
    b.l("glClear GL_DEPTH_BUFFER_BIT");
    b.rect(0.2, -0.9, 0.9, 0.9, 0.3, rgba(PALETTE[2]));
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/point-sizes",
        Class::Loose,
        "glPointSize 1 to 6 on points at pixel centres, pixel corners and between",
        64,
        64,
    )
    .reason(reasons::POINTS);
    b.clear(BG).pixel_ortho();
    for (k, size) in [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0].into_iter().enumerate() {
        b.l(format!("glPointSize {size}"));
        b.color3(PALETTE[k]);
        b.l("glBegin GL_POINTS");
        for (j, frac) in [0.5f32, 0.0, 0.3, 0.75].into_iter().enumerate() {
            b.v2(6.0 + 10.0 * k as f32 + frac, 8.0 + 14.0 * j as f32 + frac);
        }
        b.l("glEnd");
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/line-widths",
        Class::Loose,
        "glLineWidth 1 to 5 on lines at several slopes",
        64,
        64,
    )
    .reason(reasons::LINES);
    b.clear(BG).pixel_ortho();
    for (k, width) in [1.0f32, 2.0, 3.0, 4.0, 5.0].into_iter().enumerate() {
        b.l(format!("glLineWidth {width}"));
        b.color3(PALETTE[k]);
        let y = 6.0 + 12.0 * k as f32;
        b.l("glBegin GL_LINES");
        b.v2(3.0, y).v2(30.0, y + 0.5);
        b.v2(34.0, y - 3.0).v2(60.0, y + 8.0);
        b.l("glEnd");
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "functions/smooth-lines",
        Class::Loose,
        "smooth-shaded lines and a line loop: colour interpolated along each line",
        64,
        64,
    )
    .reason(reasons::LINES);
    b.clear(BG).pixel_ortho();
    b.l("glShadeModel GL_SMOOTH");
    b.l("glBegin GL_LINES");
    b.color3([1.0, 0.0, 0.0]).v2(2.0, 3.0);
    b.color3([0.0, 0.0, 1.0]).v2(62.0, 40.0);
    b.color3([0.0, 1.0, 0.0]).v2(5.5, 60.5);
    b.color3([1.0, 1.0, 0.0]).v2(50.5, 5.5);
    b.l("glEnd");
    b.l("glBegin GL_LINE_LOOP");
    b.color3([1.0, 0.0, 1.0]).v2(20.0, 20.0);
    b.color3([0.0, 1.0, 1.0]).v2(44.0, 24.0);
    b.color3([1.0, 1.0, 1.0]).v2(30.0, 50.0);
    b.l("glEnd");
    out.push(b.finish());
    out
}
