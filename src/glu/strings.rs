//! `gluErrorString` and `gluGetString`: libGLU 9.0.2's texts, word for word, since a
//! program may print them.

use super::enums::*;
use crate::gl::*;

/// `GL_TABLE_TOO_LARGE` (ARB_imaging), which libGLU's table names.
const TABLE_TOO_LARGE: GLenum = 0x8031;
/// `GL_INVALID_FRAMEBUFFER_OPERATION_EXT`, which libGLU's table names.
const INVALID_FRAMEBUFFER_OPERATION: GLenum = 0x0506;

/// GL's errors, then GLU's, as libGLU's table lists them (`GL_TABLE_TOO_LARGE` and
/// `GL_INVALID_FRAMEBUFFER_OPERATION` included, as Mesa's headers define both).
const ERRORS: &[(GLenum, &str)] = &[
    (GL_NO_ERROR, "no error"),
    (GL_INVALID_ENUM, "invalid enumerant"),
    (GL_INVALID_VALUE, "invalid value"),
    (GL_INVALID_OPERATION, "invalid operation"),
    (GL_STACK_OVERFLOW, "stack overflow"),
    (GL_STACK_UNDERFLOW, "stack underflow"),
    (GL_OUT_OF_MEMORY, "out of memory"),
    (TABLE_TOO_LARGE, "table too large"),
    (
        INVALID_FRAMEBUFFER_OPERATION,
        "invalid framebuffer operation",
    ),
    (GLU_INVALID_ENUM, "invalid enumerant"),
    (GLU_INVALID_VALUE, "invalid value"),
    (GLU_OUT_OF_MEMORY, "out of memory"),
    (GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"),
    (GLU_INVALID_OPERATION, "invalid operation"),
];

/// The NURBS errors `GLU_NURBS_ERROR1` ..= `GLU_NURBS_ERROR37`.
const NURBS_ERRORS: [&str; 37] = [
    "spline order un-supported",
    "too few knots",
    "valid knot range is empty",
    "decreasing knot sequence knot",
    "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()",
    "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data",
    "can't draw piecewise linear trimming curves",
    "missing or extra domain data",
    "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()",
    "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve",
    "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()",
    "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve",
    "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type",
    "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice",
    "invalid property",
    "gluEndSurface() must follow gluBeginSurface()",
    "intersecting or misoriented trim curves",
    "intersecting trim curves",
    "UNUSED",
    "unconnected trim curves",
    "unknown knot error",
    "negative vertex count encountered",
    "negative byte-stride encounteed",
    "unknown type descriptor",
    "null control point reference",
    "duplicate point on piecewise linear trimming curve",
];

/// The tessellator errors `GLU_TESS_ERROR1` ..= `GLU_TESS_ERROR6`.
const TESS_ERRORS: [&str; 6] = [
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    "gluTessBeginContour() must precede a gluTessEndContour()",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    "gluTessEndContour() must follow a gluTessBeginContour()",
    "a coordinate is too large",
    "need combine callback",
];

/// `gluErrorString`: the text of a GL or GLU error code; `None` (libGLU's `NULL`)
/// for any other value.
///
/// ```
/// use minigl::glu::{error_string, GLU_INVALID_VALUE};
/// assert_eq!(error_string(minigl::gl::GL_STACK_OVERFLOW), Some("stack overflow"));
/// assert_eq!(error_string(GLU_INVALID_VALUE), Some("invalid value"));
/// assert_eq!(error_string(0x1234), None);
/// ```
pub fn error_string(code: GLenum) -> Option<&'static str> {
    if let Some((_, s)) = ERRORS.iter().find(|(c, _)| *c == code) {
        return Some(s);
    }
    if (GLU_NURBS_ERROR1..=GLU_NURBS_ERROR37).contains(&code) {
        return Some(NURBS_ERRORS[(code - GLU_NURBS_ERROR1) as usize]);
    }
    if (GLU_TESS_ERROR1..=GLU_TESS_ERROR6).contains(&code) {
        return Some(TESS_ERRORS[(code - GLU_TESS_ERROR1) as usize]);
    }
    None
}

/// `gluGetString`: `GLU_VERSION` is "1.3", as libGLU's; `None` for a name other
/// than `GLU_VERSION` and `GLU_EXTENSIONS`. `GLU_EXTENSIONS` is empty: libGLU
/// lists `GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess`, but minigl's GLU
/// has no NURBS and no tessellator, and says so.
pub fn get_string(name: GLenum) -> Option<&'static str> {
    match name {
        GLU_VERSION => Some("1.3"),
        GLU_EXTENSIONS => Some(""),
        _ => None,
    }
}
