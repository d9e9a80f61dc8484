//! The C signature of every GL (and GLU) function a call stream may hold.
//!
//! This table is the contract between the `.glt` parser, the writer, the
//! minigl replayer and the Mesa replayer: each reads a call's arguments by the
//! [`Param`] kinds listed here, in C order.

/// Scalar element type of an array parameter, as C sees it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elem {
    /// `GLfloat`
    F32,
    /// `GLdouble`
    F64,
    /// `GLint`
    I32,
    /// `GLshort`
    I16,
    /// `GLbyte`
    I8,
    /// `GLubyte`
    U8,
    /// `GLushort`
    U16,
    /// `GLuint`
    U32,
    /// `GLboolean`
    Bool,
}

impl Elem {
    /// Bytes one value takes in client memory.
    pub fn size(self) -> usize {
        match self {
            Elem::F64 => 8,
            Elem::F32 | Elem::I32 | Elem::U32 => 4,
            Elem::I16 | Elem::U16 => 2,
            Elem::I8 | Elem::U8 | Elem::Bool => 1,
        }
    }

    /// The C type a GL type enum names in client memory (`GL_FLOAT` → `GLfloat`):
    /// Table 5.2's `GL_2_BYTES` … `GL_4_BYTES` and any enum GL rejects read as bytes.
    pub fn of_gl_type(ty: u32) -> Elem {
        use crate::gl::*;
        match ty {
            GL_BYTE => Elem::I8,
            GL_SHORT => Elem::I16,
            GL_UNSIGNED_SHORT | GL_HALF_FLOAT => Elem::U16,
            GL_INT => Elem::I32,
            GL_UNSIGNED_INT | GL_INT_2_10_10_10_REV | GL_UNSIGNED_INT_2_10_10_10_REV => Elem::U32,
            GL_FLOAT => Elem::F32,
            GL_DOUBLE => Elem::F64,
            _ => Elem::U8,
        }
    }
}

/// How the values of a client-memory argument are typed (the block is written as
/// values of these C types, in order, repeating).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// The C type named by the `GLenum` argument at this parameter index.
    TypeArg(usize),
    /// `glInterleavedArrays`: the records of the format at this parameter index, with
    /// the stride at the next index (bytes beyond a record's components are `GLubyte`s).
    Interleaved(usize),
    /// Always this C type.
    Fixed(Elem),
}

/// How many values an array parameter holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Count {
    /// Always this many.
    Fixed(usize),
    /// Decided by the `pname` enum found at this parameter index
    /// (see [`pname_count`]).
    ByPname(usize),
    /// The integer argument at this parameter index (`glMultiDrawArrays`' drawcount).
    ByArg(usize),
}

/// One parameter of a GL function, in C order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// `GLenum`, written by name or number.
    Enum,
    /// `GLbitfield`, names joined with `|`.
    Bitfield,
    /// `GLboolean`.
    Bool,
    /// `GLint`.
    Int,
    /// `GLsizei`.
    Sizei,
    /// `GLfloat` (also `GLclampf`).
    Float,
    /// `GLdouble` (also `GLclampd`).
    Double,
    /// `GLshort`.
    Short,
    /// `GLbyte`.
    Byte,
    /// `GLubyte`.
    UByte,
    /// `GLushort`.
    UShort,
    /// `GLuint` (also a display list's or a GLU quadric's number).
    UInt,
    /// `const GLvoid *` client memory, written inline as a block of values.
    Memory(Layout),
    /// `const GLvoid *const *`: several blocks (`glMultiDrawElements`), in braces.
    Memories(Layout),
    /// `const T *` input array.
    Array(Elem, Count),
    /// `T *` output array of a query; not written in the stream, printed by the replayer.
    Out(Elem, Count),
}

/// What a function returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ret {
    /// `void`
    Void,
    /// `GLenum` (glGetError).
    Enum,
    /// `GLboolean` (glIsEnabled), or GLU's `GLint` `GL_TRUE`/`GL_FALSE` (gluProject).
    Bool,
    /// `GLuint`: a name (glGenLists, gluNewQuadric), printed as a number.
    UInt,
    /// `const GLubyte *`: a C string or `NULL` (glGetString, gluErrorString).
    Text,
}

/// A modelled function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signature {
    /// C name, e.g. `glVertex3f`.
    pub name: &'static str,
    /// Parameters in C order.
    pub params: &'static [Param],
    /// Return type.
    pub ret: Ret,
}

impl Signature {
    /// True for GLU functions, which Mesa's GL library does not export.
    pub fn is_glu(&self) -> bool {
        self.name.starts_with("glu")
    }
    /// True for GLU and GLUT functions: replayed as the GL calls they issue.
    pub fn is_utility(&self) -> bool {
        self.is_glu() || self.name.starts_with("glut")
    }
    /// True when the first argument names a quadric `gluNewQuadric` returned.
    pub fn takes_quadric(&self) -> bool {
        self.is_glu() && (self.name.starts_with("gluQuadric") || QUADRIC_CALLS.contains(&self.name))
    }
    /// True when the call prints a line on replay (a return value or an output array).
    pub fn is_query(&self) -> bool {
        self.ret != Ret::Void || self.params.iter().any(|p| matches!(p, Param::Out(..)))
    }
}

use Elem as E;
use Param::*;

const fn arr(e: Elem, n: usize) -> Param {
    Array(e, Count::Fixed(n))
}

macro_rules! sigs {
    ($($name:literal : [$($p:expr),*] $(-> $ret:ident)?;)*) => {
        /// Every function minigl models, in the order of the GL 1.5 specification's chapters.
        pub const SIGNATURES: &[Signature] = &[$(
            Signature { name: $name, params: &[$($p),*], ret: sigs!(@ret $($ret)?) }
        ),*];
    };
    (@ret) => { Ret::Void };
    (@ret $r:ident) => { Ret::$r };
}

sigs! {
    // 2.6 Begin/End and vertex specification.
    "glBegin": [Enum];
    "glEnd": [];
    "glVertex2f": [Float, Float];
    "glVertex3f": [Float, Float, Float];
    "glVertex4f": [Float, Float, Float, Float];
    "glVertex2d": [Double, Double];
    "glVertex3d": [Double, Double, Double];
    "glVertex4d": [Double, Double, Double, Double];
    "glVertex2i": [Int, Int];
    "glVertex3i": [Int, Int, Int];
    "glVertex4i": [Int, Int, Int, Int];
    "glVertex2s": [Short, Short];
    "glVertex3s": [Short, Short, Short];
    "glVertex4s": [Short, Short, Short, Short];
    "glVertex2fv": [arr(E::F32, 2)];
    "glVertex3fv": [arr(E::F32, 3)];
    "glVertex4fv": [arr(E::F32, 4)];
    "glVertex2dv": [arr(E::F64, 2)];
    "glVertex3dv": [arr(E::F64, 3)];
    "glVertex4dv": [arr(E::F64, 4)];
    "glVertex2iv": [arr(E::I32, 2)];
    "glVertex3iv": [arr(E::I32, 3)];
    "glVertex4iv": [arr(E::I32, 4)];
    "glVertex2sv": [arr(E::I16, 2)];
    "glVertex3sv": [arr(E::I16, 3)];
    "glVertex4sv": [arr(E::I16, 4)];
    "glNormal3f": [Float, Float, Float];
    "glNormal3d": [Double, Double, Double];
    "glNormal3b": [Byte, Byte, Byte];
    "glNormal3s": [Short, Short, Short];
    "glNormal3i": [Int, Int, Int];
    "glNormal3fv": [arr(E::F32, 3)];
    "glNormal3dv": [arr(E::F64, 3)];
    "glNormal3bv": [arr(E::I8, 3)];
    "glNormal3sv": [arr(E::I16, 3)];
    "glNormal3iv": [arr(E::I32, 3)];
    "glColor3f": [Float, Float, Float];
    "glColor4f": [Float, Float, Float, Float];
    "glColor3d": [Double, Double, Double];
    "glColor4d": [Double, Double, Double, Double];
    "glColor3ub": [UByte, UByte, UByte];
    "glColor4ub": [UByte, UByte, UByte, UByte];
    "glColor3fv": [arr(E::F32, 3)];
    "glColor4fv": [arr(E::F32, 4)];
    "glColor3dv": [arr(E::F64, 3)];
    "glColor4dv": [arr(E::F64, 4)];
    "glColor3ubv": [arr(E::U8, 3)];
    "glColor4ubv": [arr(E::U8, 4)];
    "glColor3b": [Byte, Byte, Byte];
    "glColor4b": [Byte, Byte, Byte, Byte];
    "glColor3s": [Short, Short, Short];
    "glColor4s": [Short, Short, Short, Short];
    "glColor3i": [Int, Int, Int];
    "glColor4i": [Int, Int, Int, Int];
    "glColor3us": [UShort, UShort, UShort];
    "glColor4us": [UShort, UShort, UShort, UShort];
    "glColor3ui": [UInt, UInt, UInt];
    "glColor4ui": [UInt, UInt, UInt, UInt];
    "glColor3bv": [arr(E::I8, 3)];
    "glColor4bv": [arr(E::I8, 4)];
    "glColor3sv": [arr(E::I16, 3)];
    "glColor4sv": [arr(E::I16, 4)];
    "glColor3iv": [arr(E::I32, 3)];
    "glColor4iv": [arr(E::I32, 4)];
    "glColor3usv": [arr(E::U16, 3)];
    "glColor4usv": [arr(E::U16, 4)];
    "glColor3uiv": [arr(E::U32, 3)];
    "glColor4uiv": [arr(E::U32, 4)];
    "glEdgeFlag": [Bool];
    "glEdgeFlagv": [arr(E::Bool, 1)];
    // 2.9 Rectangles.
    "glRects": [Short, Short, Short, Short];
    "glRecti": [Int, Int, Int, Int];
    "glRectf": [Float, Float, Float, Float];
    "glRectd": [Double, Double, Double, Double];
    "glRectsv": [arr(E::I16, 2), arr(E::I16, 2)];
    "glRectiv": [arr(E::I32, 2), arr(E::I32, 2)];
    "glRectfv": [arr(E::F32, 2), arr(E::F32, 2)];
    "glRectdv": [arr(E::F64, 2), arr(E::F64, 2)];
    // 2.7 Vertex specification: texture coordinates, kept as current state.
    "glTexCoord2f": [Float, Float];
    // 2.8 Vertex arrays.
    "glVertexPointer": [Int, Enum, Sizei, Memory(Layout::TypeArg(1))];
    "glNormalPointer": [Enum, Sizei, Memory(Layout::TypeArg(0))];
    "glColorPointer": [Int, Enum, Sizei, Memory(Layout::TypeArg(1))];
    "glEdgeFlagPointer": [Sizei, Memory(Layout::Fixed(E::Bool))];
    "glTexCoordPointer": [Int, Enum, Sizei, Memory(Layout::TypeArg(1))];
    "glEnableClientState": [Enum];
    "glDisableClientState": [Enum];
    "glArrayElement": [Int];
    "glDrawArrays": [Enum, Int, Sizei];
    "glDrawElements": [Enum, Sizei, Enum, Memory(Layout::TypeArg(2))];
    "glDrawRangeElements": [Enum, UInt, UInt, Sizei, Enum, Memory(Layout::TypeArg(4))];
    "glMultiDrawArrays": [Enum, Array(E::I32, Count::ByArg(3)), Array(E::I32, Count::ByArg(3)), Sizei];
    "glMultiDrawElements": [Enum, Array(E::I32, Count::ByArg(4)), Enum, Memories(Layout::TypeArg(2)), Sizei];
    "glInterleavedArrays": [Enum, Sizei, Memory(Layout::Interleaved(0))];
    "glPushClientAttrib": [Bitfield];
    "glPopClientAttrib": [];
    // 2.10 Coordinate transformations.
    "glMatrixMode": [Enum];
    "glLoadIdentity": [];
    "glLoadMatrixf": [arr(E::F32, 16)];
    "glLoadMatrixd": [arr(E::F64, 16)];
    "glMultMatrixf": [arr(E::F32, 16)];
    "glMultMatrixd": [arr(E::F64, 16)];
    "glPushMatrix": [];
    "glPopMatrix": [];
    "glTranslatef": [Float, Float, Float];
    "glTranslated": [Double, Double, Double];
    "glRotatef": [Float, Float, Float, Float];
    "glRotated": [Double, Double, Double, Double];
    "glScalef": [Float, Float, Float];
    "glScaled": [Double, Double, Double];
    "glFrustum": [Double, Double, Double, Double, Double, Double];
    "glOrtho": [Double, Double, Double, Double, Double, Double];
    "glViewport": [Int, Int, Sizei, Sizei];
    "glDepthRange": [Double, Double];
    // 2.12 Clipping.
    "glClipPlane": [Enum, arr(E::F64, 4)];
    // 2.14 Colors and coloring.
    "glLightf": [Enum, Enum, Float];
    "glLighti": [Enum, Enum, Int];
    "glLightfv": [Enum, Enum, Array(E::F32, Count::ByPname(1))];
    "glLightiv": [Enum, Enum, Array(E::I32, Count::ByPname(1))];
    "glLightModelf": [Enum, Float];
    "glLightModeli": [Enum, Int];
    "glLightModelfv": [Enum, Array(E::F32, Count::ByPname(0))];
    "glLightModeliv": [Enum, Array(E::I32, Count::ByPname(0))];
    "glMaterialf": [Enum, Enum, Float];
    "glMateriali": [Enum, Enum, Int];
    "glMaterialfv": [Enum, Enum, Array(E::F32, Count::ByPname(1))];
    "glMaterialiv": [Enum, Enum, Array(E::I32, Count::ByPname(1))];
    "glColorMaterial": [Enum, Enum];
    "glShadeModel": [Enum];
    // 3 Rasterization.
    "glPointSize": [Float];
    "glLineWidth": [Float];
    "glLineStipple": [Int, UShort];
    "glPolygonStipple": [arr(E::U8, 128)];
    "glGetPolygonStipple": [Out(E::U8, Count::Fixed(128))];
    "glCullFace": [Enum];
    "glFrontFace": [Enum];
    "glPolygonMode": [Enum, Enum];
    "glPolygonOffset": [Float, Float];
    "glHint": [Enum, Enum];
    // 4 Per-fragment operations and the framebuffer.
    "glScissor": [Int, Int, Sizei, Sizei];
    "glDepthFunc": [Enum];
    "glDepthMask": [Bool];
    "glAlphaFunc": [Enum, Float];
    "glBlendFunc": [Enum, Enum];
    "glBlendFuncSeparate": [Enum, Enum, Enum, Enum];
    "glBlendEquation": [Enum];
    "glBlendColor": [Float, Float, Float, Float];
    "glLogicOp": [Enum];
    "glDrawBuffer": [Enum];
    "glReadBuffer": [Enum];
    "glColorMask": [Bool, Bool, Bool, Bool];
    "glClear": [Bitfield];
    "glClearColor": [Float, Float, Float, Float];
    "glClearDepth": [Double];
    "glPixelStorei": [Enum, Int];
    "glPixelStoref": [Enum, Float];
    "glReadPixels": [Int, Int, Sizei, Sizei, Enum, Enum, Out(E::U8, Count::Fixed(0))];
    // 5 Special functions.
    "glFlush": [];
    "glFinish": [];
    "glPushAttrib": [Bitfield];
    "glPopAttrib": [];
    // 5.4 Display lists.
    "glNewList": [UInt, Enum];
    "glEndList": [];
    "glCallList": [UInt];
    "glCallLists": [Sizei, Enum, Memory(Layout::TypeArg(1))];
    "glListBase": [UInt];
    "glGenLists": [Sizei] -> UInt;
    "glDeleteLists": [UInt, Sizei];
    "glIsList": [UInt] -> Bool;
    // 6 State and state requests.
    "glEnable": [Enum];
    "glDisable": [Enum];
    "glIsEnabled": [Enum] -> Bool;
    "glGetError": [] -> Enum;
    "glGetString": [Enum] -> Text;
    "glGetFloatv": [Enum, Out(E::F32, Count::ByPname(0))];
    "glGetDoublev": [Enum, Out(E::F64, Count::ByPname(0))];
    "glGetIntegerv": [Enum, Out(E::I32, Count::ByPname(0))];
    "glGetBooleanv": [Enum, Out(E::Bool, Count::ByPname(0))];
    "glGetLightfv": [Enum, Enum, Out(E::F32, Count::ByPname(1))];
    "glGetLightiv": [Enum, Enum, Out(E::I32, Count::ByPname(1))];
    "glGetMaterialfv": [Enum, Enum, Out(E::F32, Count::ByPname(1))];
    "glGetMaterialiv": [Enum, Enum, Out(E::I32, Count::ByPname(1))];
    "glGetClipPlane": [Enum, Out(E::F64, Count::Fixed(4))];
    // GLU 1.3: matrix helpers (section 4), projection, strings, quadrics (section 6).
    "gluPerspective": [Double, Double, Double, Double];
    "gluLookAt": [Double, Double, Double, Double, Double, Double, Double, Double, Double];
    "gluOrtho2D": [Double, Double, Double, Double];
    "gluPickMatrix": [Double, Double, Double, Double, arr(E::I32, 4)];
    "gluProject": [Double, Double, Double, arr(E::F64, 16), arr(E::F64, 16), arr(E::I32, 4), Out(E::F64, Count::Fixed(3))] -> Bool;
    "gluUnProject": [Double, Double, Double, arr(E::F64, 16), arr(E::F64, 16), arr(E::I32, 4), Out(E::F64, Count::Fixed(3))] -> Bool;
    "gluUnProject4": [Double, Double, Double, Double, arr(E::F64, 16), arr(E::F64, 16), arr(E::I32, 4), Double, Double, Out(E::F64, Count::Fixed(4))] -> Bool;
    "gluErrorString": [Enum] -> Text;
    "gluGetString": [Enum] -> Text;
    "gluNewQuadric": [] -> UInt;
    "gluQuadricNormals": [UInt, Enum];
    "gluQuadricOrientation": [UInt, Enum];
    "gluQuadricDrawStyle": [UInt, Enum];
    "gluQuadricTexture": [UInt, Bool];
    "gluSphere": [UInt, Double, Int, Int];
    "gluCylinder": [UInt, Double, Double, Double, Int, Int];
    "gluDisk": [UInt, Double, Double, Int, Int];
    "gluPartialDisk": [UInt, Double, Double, Int, Int, Double, Double];
    "gluDeleteQuadric": [UInt];
    // GLUT: freeglut 3.4's shapes.
    "glutSolidSphere": [Double, Int, Int];
    "glutWireSphere": [Double, Int, Int];
    "glutSolidCone": [Double, Double, Int, Int];
    "glutWireCone": [Double, Double, Int, Int];
    "glutSolidCylinder": [Double, Double, Int, Int];
    "glutWireCylinder": [Double, Double, Int, Int];
    "glutSolidTorus": [Double, Double, Int, Int];
    "glutWireTorus": [Double, Double, Int, Int];
    "glutSolidCube": [Double];
    "glutWireCube": [Double];
    "glutSolidTeapot": [Double];
    "glutWireTeapot": [Double];
    "glutSolidTeacup": [Double];
    "glutWireTeacup": [Double];
    "glutSolidTeaspoon": [Double];
    "glutWireTeaspoon": [Double];
    "glutSolidTetrahedron": [];
    "glutWireTetrahedron": [];
    "glutSolidOctahedron": [];
    "glutWireOctahedron": [];
    "glutSolidDodecahedron": [];
    "glutWireDodecahedron": [];
    "glutSolidIcosahedron": [];
    "glutWireIcosahedron": [];
    "glutSolidRhombicDodecahedron": [];
    "glutWireRhombicDodecahedron": [];
    "glutSolidSierpinskiSponge": [Int, arr(E::F64, 3), Double];
    "glutWireSierpinskiSponge": [Int, arr(E::F64, 3), Double];
}

/// The GLU calls besides `gluQuadric*` whose first argument is a quadric.
const QUADRIC_CALLS: &[&str] = &[
    "gluSphere",
    "gluCylinder",
    "gluDisk",
    "gluPartialDisk",
    "gluDeleteQuadric",
];

/// The signature of a modelled function.
pub fn signature(name: &str) -> Option<&'static Signature> {
    SIGNATURES.iter().find(|s| s.name == name)
}

/// Every GLU 1.3 function (`glu.h`), modelled or not.
pub const GLU_FUNCTIONS: &[&str] = &[
    "gluBeginCurve",
    "gluBeginPolygon",
    "gluBeginSurface",
    "gluBeginTrim",
    "gluBuild1DMipmapLevels",
    "gluBuild1DMipmaps",
    "gluBuild2DMipmapLevels",
    "gluBuild2DMipmaps",
    "gluBuild3DMipmapLevels",
    "gluBuild3DMipmaps",
    "gluCheckExtension",
    "gluCylinder",
    "gluDeleteNurbsRenderer",
    "gluDeleteQuadric",
    "gluDeleteTess",
    "gluDisk",
    "gluEndCurve",
    "gluEndPolygon",
    "gluEndSurface",
    "gluEndTrim",
    "gluErrorString",
    "gluGetNurbsProperty",
    "gluGetString",
    "gluGetTessProperty",
    "gluLoadSamplingMatrices",
    "gluLookAt",
    "gluNewNurbsRenderer",
    "gluNewQuadric",
    "gluNewTess",
    "gluNextContour",
    "gluNurbsCallback",
    "gluNurbsCallbackData",
    "gluNurbsCallbackDataEXT",
    "gluNurbsCurve",
    "gluNurbsProperty",
    "gluNurbsSurface",
    "gluOrtho2D",
    "gluPartialDisk",
    "gluPerspective",
    "gluPickMatrix",
    "gluProject",
    "gluPwlCurve",
    "gluQuadricCallback",
    "gluQuadricDrawStyle",
    "gluQuadricNormals",
    "gluQuadricOrientation",
    "gluQuadricTexture",
    "gluScaleImage",
    "gluSphere",
    "gluTessBeginContour",
    "gluTessBeginPolygon",
    "gluTessCallback",
    "gluTessEndContour",
    "gluTessEndPolygon",
    "gluTessNormal",
    "gluTessProperty",
    "gluTessVertex",
    "gluUnProject",
    "gluUnProject4",
];

/// Whether `name` is a real GL 1.x function (see [`crate::gl::registry`]) or GLU
/// function that minigl does not model: naming one in a stream is the error
/// "outside the modelled subset", not "unknown function".
pub fn is_unmodelled(name: &str) -> bool {
    signature(name).is_none()
        && (crate::gl::registry::GL1X_FUNCTIONS
            .iter()
            .any(|f| f.name == name)
            || GLU_FUNCTIONS.contains(&name))
}

/// Number of values the array parameter of `func` carries for `pname`, or `None`
/// when `pname` is not valid for it (then GL raises GL_INVALID_ENUM on the call,
/// and a stream may give any number of values, at least one).
pub fn pname_count(func: &str, pname: u32) -> Option<usize> {
    use crate::gl::*;
    let base = func.trim_end_matches(['f', 'i', 'v', 'd']);
    match base {
        "glLight" | "glGetLight" => match pname {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => Some(4),
            GL_SPOT_DIRECTION => Some(3),
            GL_SPOT_EXPONENT
            | GL_SPOT_CUTOFF
            | GL_CONSTANT_ATTENUATION
            | GL_LINEAR_ATTENUATION
            | GL_QUADRATIC_ATTENUATION => Some(1),
            _ => None,
        },
        "glMaterial" | "glGetMaterial" => match pname {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => Some(4),
            GL_SHININESS => Some(1),
            GL_COLOR_INDEXES => Some(3),
            _ => None,
        },
        "glLightModel" => match pname {
            GL_LIGHT_MODEL_AMBIENT => Some(4),
            GL_LIGHT_MODEL_LOCAL_VIEWER
            | GL_LIGHT_MODEL_TWO_SIDE
            | GL_LIGHT_MODEL_COLOR_CONTROL => Some(1),
            _ => None,
        },
        "glGetFloat" | "glGetDouble" | "glGetInteger" | "glGetBoolean" => get_count(pname),
        _ => None,
    }
}

pub use crate::api::get::get_count;
