//! GLU 1.3's enumerants (`GL/glu.h`), with their `GLU_` names for the `.glt`
//! parser and writer. They live apart from GL's table: GLU values are in their own
//! range (100000 and up) and name no GL state.

use crate::gl::types::GLenum;

macro_rules! glu_enums {
    ($($name:ident = $value:expr),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`")]
            pub const $name: GLenum = $value;
        )*
        /// Every GLU enumerant minigl names, as (`GLU_` name, value).
        pub const GLU_ENUM_NAMES: &[(&str, GLenum)] = &[$((stringify!($name), $value)),*];
    };
}

glu_enums! {
    // gluGetString.
    GLU_VERSION = 100800,
    GLU_EXTENSIONS = 100801,
    // Errors (gluErrorString, the quadric error callback).
    GLU_INVALID_ENUM = 100900,
    GLU_INVALID_VALUE = 100901,
    GLU_OUT_OF_MEMORY = 100902,
    GLU_INCOMPATIBLE_GL_VERSION = 100903,
    GLU_INVALID_OPERATION = 100904,
    // gluQuadricCallback.
    GLU_ERROR = 100103,
    // gluQuadricDrawStyle.
    GLU_POINT = 100010,
    GLU_LINE = 100011,
    GLU_FILL = 100012,
    GLU_SILHOUETTE = 100013,
    // gluQuadricNormals.
    GLU_SMOOTH = 100000,
    GLU_FLAT = 100001,
    GLU_NONE = 100002,
    // gluQuadricOrientation.
    GLU_OUTSIDE = 100020,
    GLU_INSIDE = 100021,
    // The first and last NURBS and tessellator errors (gluErrorString ranges).
    GLU_NURBS_ERROR1 = 100251,
    GLU_NURBS_ERROR37 = 100287,
    GLU_TESS_ERROR1 = 100151,
    GLU_TESS_ERROR6 = 100156,
}

/// The value of a `GLU_` name.
pub fn glu_enum_value(name: &str) -> Option<GLenum> {
    GLU_ENUM_NAMES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, v)| *v)
}

/// The `GLU_` name of `value`, if it has one.
pub fn glu_enum_name(value: GLenum) -> Option<&'static str> {
    GLU_ENUM_NAMES
        .iter()
        .find(|(_, v)| *v == value)
        .map(|(n, _)| *n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_values_are_unique_and_round_trip() {
        for (i, (n, v)) in GLU_ENUM_NAMES.iter().enumerate() {
            assert!(n.starts_with("GLU_"));
            assert_eq!(glu_enum_value(n), Some(*v));
            assert_eq!(glu_enum_name(*v), Some(*n));
            assert!(GLU_ENUM_NAMES[..i].iter().all(|(m, w)| m != n && w != v));
        }
        assert_eq!(glu_enum_value("GLU_NOPE"), None);
    }
}
