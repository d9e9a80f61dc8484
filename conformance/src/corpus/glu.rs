//! `glu/`: GLU's quadrics (every draw style, normal mode and orientation, texture
//! coordinates on and off), `gluPickMatrix`, the projection helpers and strings as
//! queries, GLU's error cases (which draw nothing), and a scene in the style of
//! the classic GLU samples. Each GLU call replays as the GL calls libGLU 9.0.2
//! issues, on minigl and on Mesa alike.

use super::{Builder, GenCase, BG};
use crate::compare::Class;

/// Why a lit, smoothly shaded case is SHADED.
pub(crate) const LIT_SMOOTH: &str = "GL 1.5 section 2.14.1: lit colours are computed per vertex \
    in floating point; minigl's differ from llvmpipe's in the last bits, which smooth shading \
    (section 2.14.7) interpolates into a 1-LSB difference at a few pixels (flat-shaded, the same \
    colours are byte-identical)";

/// The perspective and light every lit case starts with.
pub(super) fn lit_scene(b: &mut Builder, flat: bool) {
    b.clear(BG);
    if flat {
        b.l("glShadeModel GL_FLAT");
    }
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 40 1 1 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {1 1.5 2 0}");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.8 0.5 0.2 1}");
    b.l("glTranslatef 0 0 -4");
    b.l("glRotatef -60 1 0 0").l("glRotatef 20 0 0 1");
}

/// An unlit view for the line and point styles.
pub(super) fn flat_scene(b: &mut Builder) {
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 40 1 1 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glColor3f 1 1 0.6");
    b.l("glTranslatef 0 0 -4");
    b.l("glRotatef -60 1 0 0").l("glRotatef 20 0 0 1");
}

/// One quadric call under one setting.
struct Quad {
    name: &'static str,
    about: &'static str,
    /// `gluQuadric*` calls on quadric 1, after `gluNewQuadric`.
    setup: &'static [&'static str],
    /// The drawing call(s).
    draw: &'static [&'static str],
    lit: Lit,
}

/// How a quadric case is lit.
#[derive(Clone, Copy, PartialEq)]
enum Lit {
    /// Unlit, one colour (the line and point styles).
    No,
    /// Lit, smooth shading: SHADED.
    Smooth,
    /// Lit, smooth shading, measured byte-identical to llvmpipe (one normal for the whole
    /// disk; the flat-normal cylinder's colours round alike): EXACT.
    SmoothExact,
    /// Lit, flat shading: EXACT.
    Flat,
}
use Lit::{Flat, No, Smooth, SmoothExact};

const fn q(
    name: &'static str,
    about: &'static str,
    setup: &'static [&'static str],
    draw: &'static [&'static str],
    lit: Lit,
) -> Quad {
    Quad {
        name,
        about,
        setup,
        draw,
        lit,
    }
}

const SPHERE: &[&str] = &["gluSphere 1 1 24 16"];
const CYLINDER: &[&str] = &["glTranslatef 0 0 -0.8", "gluCylinder 1 0.8 0.4 1.6 20 4"];
const DISK: &[&str] = &["gluDisk 1 0.3 1 20 3"];
const PARTIAL: &[&str] = &["gluPartialDisk 1 0.2 1 16 3 30 -250"];

fn quads() -> Vec<Quad> {
    vec![
        q("glu/sphere-smooth", "gluSphere, GLU_FILL with GLU_SMOOTH normals (the defaults), lit: triangle fans at the poles, quad strips between", &[], SPHERE, Smooth),
        q("glu/sphere-flat", "gluSphere, GLU_FILL with GLU_FLAT normals, lit: one normal per facet", &["gluQuadricNormals 1 GLU_FLAT"], SPHERE, Smooth),
        q("glu/sphere-inside", "gluSphere drawn GLU_INSIDE, lit with two-sided lighting off: the winding and normals flip, the front half is culled away", &["gluQuadricOrientation 1 GLU_INSIDE", "glEnable GL_CULL_FACE"], SPHERE, Smooth),
        q("glu/sphere-texture", "gluSphere with gluQuadricTexture(GL_TRUE): no pole fans, a glTexCoord2f before every vertex (texturing is off, so the image is the lit sphere)", &["gluQuadricTexture 1 GL_TRUE", "gluQuadricNormals 1 GLU_FLAT"], SPHERE, Smooth),
        q("glu/sphere-line", "gluSphere in GLU_LINE: circles of latitude and meridians as line strips", &["gluQuadricDrawStyle 1 GLU_LINE"], SPHERE, No),
        q("glu/sphere-silhouette", "gluSphere in GLU_SILHOUETTE (libGLU draws a sphere's silhouette as its full line grid)", &["gluQuadricDrawStyle 1 GLU_SILHOUETTE", "gluQuadricNormals 1 GLU_NONE"], SPHERE, No),
        q("glu/sphere-point", "gluSphere in GLU_POINT: every vertex once, as a point", &["gluQuadricDrawStyle 1 GLU_POINT", "glPointSize 2"], SPHERE, No),
        q("glu/sphere-flat-shaded", "gluSphere with GLU_FLAT normals under glShadeModel(GL_FLAT), lit: each facet one colour", &["gluQuadricNormals 1 GLU_FLAT"], SPHERE, Flat),
        q("glu/sphere-smooth-flat-shaded", "gluSphere with GLU_SMOOTH normals under glShadeModel(GL_FLAT): each facet takes its provoking vertex's lit colour", &[], SPHERE, Flat),
        q("glu/cylinder-smooth", "gluCylinder as a truncated cone, GLU_FILL with smooth normals, lit", &[], CYLINDER, Smooth),
        q("glu/cylinder-flat-inside", "gluCylinder GLU_FLAT and GLU_INSIDE, lit two-sided: the inner wall shows through the open ends", &["gluQuadricNormals 1 GLU_FLAT", "gluQuadricOrientation 1 GLU_INSIDE", "glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1"], CYLINDER, SmoothExact),
        q("glu/cylinder-texture", "gluCylinder with texture coordinates issued (texturing off)", &["gluQuadricTexture 1 GL_TRUE"], CYLINDER, Smooth),
        q("glu/cylinder-flat-shaded", "gluCylinder with GLU_FLAT normals, glShadeModel(GL_FLAT), lit, with texture coordinates issued", &["gluQuadricNormals 1 GLU_FLAT", "gluQuadricTexture 1 GL_TRUE"], CYLINDER, Flat),
        q("glu/cylinder-line", "gluCylinder in GLU_LINE: the stack circles and the lines along the side", &["gluQuadricDrawStyle 1 GLU_LINE"], CYLINDER, No),
        q("glu/cylinder-silhouette", "gluCylinder in GLU_SILHOUETTE: the two end circles and the side lines", &["gluQuadricDrawStyle 1 GLU_SILHOUETTE"], CYLINDER, No),
        q("glu/cylinder-point", "gluCylinder in GLU_POINT", &["gluQuadricDrawStyle 1 GLU_POINT", "glPointSize 2"], CYLINDER, No),
        q("glu/disk-fill", "gluDisk with a hole, GLU_FILL, lit: its normal is one glNormal3f(0, 0, 1) before the quad strips", &[], DISK, SmoothExact),
        q("glu/disk-fill-centre", "gluDisk without a hole: a triangle fan in the middle, GLU_INSIDE", &["gluQuadricOrientation 1 GLU_INSIDE", "glLightModeli GL_LIGHT_MODEL_TWO_SIDE 1"], &["gluDisk 1 0 1 20 3"], SmoothExact),
        q("glu/disk-line", "gluDisk in GLU_LINE: the loops and the spokes", &["gluQuadricDrawStyle 1 GLU_LINE"], DISK, No),
        q("glu/disk-silhouette", "gluDisk in GLU_SILHOUETTE: inner and outer circle only", &["gluQuadricDrawStyle 1 GLU_SILHOUETTE"], DISK, No),
        q("glu/disk-point", "gluDisk in GLU_POINT", &["gluQuadricDrawStyle 1 GLU_POINT", "glPointSize 2"], DISK, No),
        q("glu/partial-disk-fill", "gluPartialDisk with a negative sweep (drawn from start + sweep forwards), GLU_FILL, textured", &["gluQuadricTexture 1 GL_TRUE"], PARTIAL, SmoothExact),
        q("glu/partial-disk-line", "gluPartialDisk in GLU_LINE: one spoke more than a full disk", &["gluQuadricDrawStyle 1 GLU_LINE"], PARTIAL, No),
        q("glu/partial-disk-silhouette", "gluPartialDisk in GLU_SILHOUETTE: both arcs and the two straight edges", &["gluQuadricDrawStyle 1 GLU_SILHOUETTE"], PARTIAL, No),
        q("glu/partial-disk-point", "gluPartialDisk in GLU_POINT", &["gluQuadricDrawStyle 1 GLU_POINT", "glPointSize 2"], PARTIAL, No),
    ]
}

fn quad_case(c: &Quad) -> GenCase {
    let class = if c.lit == Smooth {
        Class::Shaded
    } else {
        Class::Exact
    };
    let mut b = Builder::new(c.name, class, c.about, 96, 96);
    if c.lit == Smooth {
        b = b.reason(LIT_SMOOTH);
    }
    match c.lit {
        No => flat_scene(&mut b),
        Smooth | SmoothExact => lit_scene(&mut b, false),
        Flat => lit_scene(&mut b, true),
    }
    b.l("gluNewQuadric");
    for s in c.setup {
        b.l(*s);
    }
    for s in c.draw {
        b.l(*s);
    }
    b.l("gluDeleteQuadric 1");
    b.get_error();
    b.finish()
}

/// GLU's own errors: out-of-range sizes and counts draw nothing, unknown settings
/// leave the quadric unchanged, and neither touches GL's error flag.
fn errors() -> GenCase {
    let mut b = Builder::new(
        "glu/errors",
        Class::Exact,
        "GLU_INVALID_VALUE and GLU_INVALID_ENUM: negative radii, too few slices or stacks, an inner radius beyond the outer, a zero-length cylinder side draw nothing; an unknown draw style or normal mode leaves the quadric as it was (filled, smooth); gluPickMatrix with a zero-sized region does nothing; GL's error flag stays GL_NO_ERROR",
        64,
        64,
    );
    flat_scene(&mut b);
    b.l("gluNewQuadric").l("gluNewQuadric");
    b.l("gluQuadricDrawStyle 1 GLU_SMOOTH");
    b.l("gluQuadricNormals 1 GLU_INSIDE");
    b.l("gluQuadricOrientation 1 12345");
    for bad in [
        "gluSphere 1 -1 10 10",
        "gluSphere 1 1 1 10",
        "gluSphere 1 1 10 0",
        "gluCylinder 1 -0.5 1 1 10 2",
        "gluCylinder 1 1 1 -1 10 2",
        "gluCylinder 1 0.5 0.5 0 10 2",
        "gluCylinder 1 1 1 1 10 0",
        "gluDisk 1 0.5 0.4 10 2",
        "gluDisk 1 0 0 10 2",
        "gluDisk 1 0 1 1 2",
        "gluPartialDisk 1 -0.1 1 10 2 0 90",
        "gluPartialDisk 1 0 1 10 0 0 90",
        "gluPickMatrix 10 10 0 5 {0 0 64 64}",
        "gluPickMatrix 10 10 5 -1 {0 0 64 64}",
    ] {
        b.l(bad).get_error();
    }
    b.l("gluQuadricTexture 2 7");
    b.l("gluSphere 1 0.6 10 6").get_error();
    b.l("gluDeleteQuadric 2").l("gluDeleteQuadric 1");
    b.l("gluNewQuadric");
    b.l("glGetFloatv GL_MODELVIEW_MATRIX");
    b.finish()
}

/// Queries: the projection helpers, strings and texture coordinates.
fn queries() -> GenCase {
    let mut b = Builder::new(
        "glu/queries",
        Class::Exact,
        "gluProject, gluUnProject and gluUnProject4 through a perspective and a modelview (and through a singular matrix: GL_FALSE), gluErrorString of every GL and GLU error and of unknown codes (NULL), gluGetString, and glTexCoord2f's current texture coordinates",
        16,
        16,
    );
    b.clear(BG);
    let model = "{0.8 0.3 0 0  0 1.3 0 0  0 0 1 0  0.25 -0.5 -4 1}";
    let proj = "{1.7 0 0 0  0 2.1 0 0  0 0 -1.2 -1  0 0 -0.9 0}";
    let zero = "{0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0}";
    let vp = "{3 5 320 240}";
    b.l(format!("gluProject 0.1 0.2 -0.3 {model} {proj} {vp}"));
    b.l(format!("gluProject 1.5 -2 0.7 {model} {proj} {vp}"));
    b.l(format!("gluProject 1 1 1 {model} {zero} {vp}"));
    b.l(format!("gluUnProject 100 50 0.25 {model} {proj} {vp}"));
    b.l(format!("gluUnProject 1 2 0.5 {zero} {proj} {vp}"));
    b.l(format!(
        "gluUnProject4 100 50 0.25 0.75 {model} {proj} {vp} 0.1 0.9"
    ));
    for e in [
        "GL_NO_ERROR",
        "GL_INVALID_ENUM",
        "GL_INVALID_VALUE",
        "GL_INVALID_OPERATION",
        "GL_STACK_OVERFLOW",
        "GL_STACK_UNDERFLOW",
        "GL_OUT_OF_MEMORY",
        "GLU_INVALID_ENUM",
        "GLU_INVALID_VALUE",
        "GLU_OUT_OF_MEMORY",
        "GLU_INCOMPATIBLE_GL_VERSION",
        "GLU_INVALID_OPERATION",
        "100251",
        "100287",
        "100151",
        "100156",
        "0x1234",
    ] {
        b.l(format!("gluErrorString {e}"));
    }
    b.l("gluGetString GLU_VERSION")
        .l("gluGetString GLU_EXTENSIONS");
    b.l("gluGetString 0");
    b.l("glGetFloatv GL_CURRENT_TEXTURE_COORDS");
    b.l("glTexCoord2f 0.25 -3");
    b.l("glGetFloatv GL_CURRENT_TEXTURE_COORDS");
    b.l("glBegin GL_POINTS").l("glTexCoord2f 1 2").l("glEnd");
    b.l("glGetFloatv GL_CURRENT_TEXTURE_COORDS").get_error();
    b.finish()
}

/// gluPickMatrix zooming into part of a scene.
fn pick() -> GenCase {
    let mut b = Builder::new(
        "glu/pick-matrix",
        Class::Exact,
        "gluPickMatrix(40, 30, 24, 16) before gluPerspective maps a 24×16 region around window (40, 30) onto the whole viewport: the sphere there fills the picture",
        64,
        64,
    );
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPickMatrix 40 30 24 16 {0 0 64 64}");
    b.l("gluPerspective 40 1 1 10");
    b.l("glGetFloatv GL_PROJECTION_MATRIX");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glTranslatef 0.3 -0.1 -4");
    b.l("glColor3f 0.4 0.8 1");
    b.l("gluNewQuadric");
    b.l("gluSphere 1 0.5 16 12");
    b.finish()
}

/// A scene in the style of the classic GLU samples: a lit table of quadrics.
fn scene() -> GenCase {
    let mut b = Builder::new(
        "glu/sample-quadric-scene",
        Class::Shaded,
        "a classic-sample style scene: a cylinder capped with two disks, a cone, a sphere and a partial disk, each with its own material, lit, with depth test and back-face culling; four quadrics with different settings",
        128,
        128,
    )
    .reason(LIT_SMOOTH);
    b.clear([0.1, 0.1, 0.2, 1.0]);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 45 1 1 20");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("gluLookAt 3 4 5 0 0 0.3 0 0 1");
    b.l("glEnable GL_DEPTH_TEST").l("glEnable GL_CULL_FACE");
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {2 3 6 1}");
    b.l("glLightfv GL_LIGHT0 GL_SPECULAR {1 1 1 1}");
    b.l("glMaterialfv GL_FRONT GL_SPECULAR {0.6 0.6 0.6 1}");
    b.l("glMaterialf GL_FRONT GL_SHININESS 40");
    b.l("gluNewQuadric").l("gluNewQuadric").l("gluNewQuadric");
    b.l("gluNewQuadric");
    b.l("gluQuadricNormals 2 GLU_FLAT");
    b.l("gluQuadricOrientation 3 GLU_INSIDE");
    b.l("gluQuadricTexture 4 GL_TRUE");
    // The capped cylinder.
    b.l("glPushMatrix");
    b.l("glTranslatef -1 -0.5 0");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.8 0.2 0.2 1}");
    b.l("gluCylinder 1 0.5 0.5 1.2 24 2");
    b.l("gluDisk 3 0 0.5 24 1");
    b.l("glTranslatef 0 0 1.2");
    b.l("gluDisk 1 0 0.5 24 1");
    b.l("glPopMatrix");
    // The cone, with flat normals.
    b.l("glPushMatrix");
    b.l("glTranslatef 1 -0.8 0");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.2 0.8 0.3 1}");
    b.l("gluCylinder 2 0.6 0 1.5 12 3");
    b.l("glPopMatrix");
    // The sphere, with texture coordinates.
    b.l("glPushMatrix");
    b.l("glTranslatef 0.2 1.2 0.6");
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.3 0.4 0.9 1}");
    b.l("gluSphere 4 0.6 20 14");
    b.l("glPopMatrix");
    // The floor: a partial disk.
    b.l("glMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.7 0.7 0.6 1}");
    b.l("gluPartialDisk 1 0.4 2.5 32 4 -20 300");
    b.l("gluDeleteQuadric 1").l("gluDeleteQuadric 2");
    b.l("gluDeleteQuadric 3").l("gluDeleteQuadric 4");
    b.get_error();
    b.finish()
}

pub(crate) fn cases() -> Vec<GenCase> {
    let mut out: Vec<GenCase> = quads().iter().map(quad_case).collect();
    out.push(errors());
    out.push(queries());
    out.push(pick());
    out.push(scene());
    out
}
