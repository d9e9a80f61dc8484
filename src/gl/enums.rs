//! GL enumerants by name: every GL 1.x name (the generated [`registry`](super::registry),
//! with the alias names tools print for GL 1.x values, e.g. `GL_CLIP_DISTANCE0` for
//! `GL_CLIP_PLANE0`) and minigl's own extension names.
//!
//! One table drives both the constants and the name lookup that the call-stream
//! parser and writer use, so a name and its value cannot drift apart.

use super::types::GLenum;
use std::collections::HashMap;
use std::sync::OnceLock;

pub use super::registry::*;

macro_rules! minigl_enums {
    ($($name:ident = $value:expr),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "` (minigl extension)")]
            pub const $name: GLenum = $value;
        )*
        /// minigl's own enumerants (not GL 1.x).
        pub const MINIGL_ENUMS: &[EnumInfo] = &[$(EnumInfo {
            name: stringify!($name),
            value: $value,
            origin: Some(Origin::Minigl),
            primary: stringify!($name),
            get_pname: false,
        }),*];
    };
}

minigl_enums! {
    // GL_WIN_phong_shading: per-fragment lighting.
    GL_PHONG_WIN = 0x80EA,
    GL_PHONG_HINT_WIN = 0x80EB,
    // The lecture's reflection-vector specular term (glLightModeli).
    GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL = 0x6C00,
    GL_HALF_VECTOR_MINIGL = 0x6C01,
    GL_REFLECTION_VECTOR_MINIGL = 0x6C02,
}

/// `GL_HALF_FLOAT` (GL 3.0).
pub const GL_HALF_FLOAT: GLenum = 0x140B;
/// `GL_INT_2_10_10_10_REV` (GL 3.3).
pub const GL_INT_2_10_10_10_REV: GLenum = 0x8D9F;

/// Names of later GL versions whose values Mesa 22.3's GL 1.x vertex array calls accept
/// (`glVertexPointer(…, GL_HALF_FLOAT, …)`), so streams may write them.
pub const LATER_GL_ENUMS: &[EnumInfo] = &[
    EnumInfo {
        name: "GL_HALF_FLOAT",
        value: GL_HALF_FLOAT,
        origin: Some(Origin::Version("3.0")),
        primary: "GL_HALF_FLOAT",
        get_pname: false,
    },
    EnumInfo {
        name: "GL_INT_2_10_10_10_REV",
        value: GL_INT_2_10_10_10_REV,
        origin: Some(Origin::Version("3.3")),
        primary: "GL_INT_2_10_10_10_REV",
        get_pname: false,
    },
];

/// Every known enumerant name: the GL 1.x names, their aliases, the later names vertex
/// arrays accept, then minigl's own.
pub fn all_enums() -> impl Iterator<Item = &'static EnumInfo> + Clone {
    GL1X_ENUMS.iter().chain(LATER_GL_ENUMS).chain(MINIGL_ENUMS)
}

/// Whether `e` is an alias (accepted when read, never written).
pub fn is_alias(e: &EnumInfo) -> bool {
    e.origin.is_none()
}

fn by_name() -> &'static HashMap<&'static str, GLenum> {
    static MAP: OnceLock<HashMap<&'static str, GLenum>> = OnceLock::new();
    MAP.get_or_init(|| all_enums().map(|e| (e.name, e.value)).collect())
}

/// The name written for `value`: its GL 1.x name (one per value; several names share
/// a value, e.g. `GL_ZERO`/`GL_POINTS`/`GL_FALSE`, and a caller that knows the
/// parameter picks among them, see `glt`), or minigl's extension name.
pub fn enum_name(value: GLenum) -> Option<&'static str> {
    all_enums().find(|e| e.value == value).map(|e| e.primary)
}

/// The value of a `GL_` name (GL 1.x names, alias names and minigl's own).
pub fn enum_value(name: &str) -> Option<GLenum> {
    by_name().get(name).copied()
}

/// Whether `value` is a `glGet` parameter of GL 1.x (the registry's `GetPName` group).
pub fn is_get_pname(value: GLenum) -> bool {
    GL1X_ENUMS.iter().any(|e| e.value == value && e.get_pname)
}

/// The names (not aliases) that have `value`, in table order.
pub fn names_of(value: GLenum) -> impl Iterator<Item = &'static str> {
    all_enums()
        .filter(move |e| e.value == value && !is_alias(e))
        .map(|e| e.name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_values_agree() {
        for e in all_enums() {
            assert_eq!(enum_value(e.name), Some(e.value), "{}", e.name);
            assert_eq!(enum_value(e.primary), Some(e.value), "{}", e.name);
            assert!(!is_alias(
                all_enums()
                    .find(|p| p.name == e.primary)
                    .expect("primary listed")
            ));
        }
        assert_eq!(enum_value("GL_CLIP_DISTANCE0"), Some(GL_CLIP_PLANE0));
        assert_eq!(enum_name(GL_CLIP_PLANE0), Some("GL_CLIP_PLANE0"));
        assert_eq!(enum_value("GL_FUNC_ADD_EXT"), Some(GL_FUNC_ADD));
        assert_eq!(enum_name(GL_PHONG_WIN), Some("GL_PHONG_WIN"));
        assert_eq!(enum_value("GL_NOT_A_NAME"), None);
    }

    #[test]
    fn gl_1x_names_are_complete_for_the_spec_tables() {
        // A sample of every version's names (GL 1.5 specification, Tables 6.5-6.31).
        for (name, value) in [
            ("GL_ACCUM", 0x0100),
            ("GL_LINE_STIPPLE_PATTERN", 0x0B25),
            ("GL_ALIASED_LINE_WIDTH_RANGE", 0x846E),
            ("GL_CONSTANT_COLOR", 0x8001),
            ("GL_FUNC_REVERSE_SUBTRACT", 0x800B),
            ("GL_MAX_ATTRIB_STACK_DEPTH", 0x0D35),
            ("GL_EDGE_FLAG_ARRAY", 0x8074 + 5),
            ("GL_ARRAY_BUFFER", 0x8892),
            ("GL_ALL_ATTRIB_BITS", 0xFFFF_FFFF),
        ] {
            assert_eq!(enum_value(name), Some(value), "{name}");
        }
    }
}
