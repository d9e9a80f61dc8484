//! `glGetString` (GL 1.5 section 6.1.11): minigl's own answers, naming minigl.

use super::context::Context;
use crate::gl::*;

/// `GL_VENDOR`.
pub const VENDOR: &str = "minigl";
/// `GL_RENDERER`.
pub const RENDERER: &str = "minigl software rasterizer";
/// `GL_VERSION`: GL 1.5 (the version whose state and calls minigl models; section 6.1.11's
/// form "major.minor, a space, vendor-specific information").
pub const VERSION: &str = concat!("1.5 minigl ", env!("CARGO_PKG_VERSION"));
/// `GL_EXTENSIONS`: the extensions whose whole functionality minigl models (they add
/// enumerants, no entry points).
pub const EXTENSIONS: &str =
    "GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_WIN_phong_shading";

impl Context {
    /// `glGetString`: `None` (C's NULL) and `GL_INVALID_ENUM` for an unknown name,
    /// `GL_INVALID_OPERATION` between Begin and End.
    pub(crate) fn get_string_impl(&mut self, name: GLenum) -> Option<&'static str> {
        if self.inside_begin_end() {
            return None;
        }
        Some(match name {
            GL_VENDOR => VENDOR,
            GL_RENDERER => RENDERER,
            GL_VERSION => VERSION,
            GL_EXTENSIONS => EXTENSIONS,
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }
}
