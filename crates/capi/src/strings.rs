//! `glGetString`: minigl names itself (GL 1.5 section 6.1.11). The strings are static,
//! NUL-terminated, and live as long as the library.
#![allow(clippy::missing_safety_doc)]

/// `GL_VENDOR`.
pub const GL_VENDOR: u32 = 0x1F00;
/// `GL_RENDERER`.
pub const GL_RENDERER: u32 = 0x1F01;
/// `GL_VERSION`.
pub const GL_VERSION: u32 = 0x1F02;
/// `GL_EXTENSIONS`.
pub const GL_EXTENSIONS: u32 = 0x1F03;
use minigl::GlError;

/// The `GL_VENDOR` string.
pub const VENDOR: &str = "minigl";
/// The `GL_RENDERER` string.
pub const RENDERER: &str = "minigl software rasterizer";
/// `GL_VERSION`: GL 1.5's fixed-function pipeline is what minigl models (a subset of it,
/// reported function by function), then minigl's own version.
pub const VERSION: &str = concat!("1.5 minigl ", env!("CARGO_PKG_VERSION"));
/// The `GL_EXTENSIONS` string: none.
pub const EXTENSIONS: &str = "";

/// The string for `name` with its terminating NUL, or `None` for an invalid name.
pub fn get_string(name: u32) -> Option<&'static [u8]> {
    Some(match name {
        GL_VENDOR => b"minigl\0",
        GL_RENDERER => b"minigl software rasterizer\0",
        GL_VERSION => concat!("1.5 minigl ", env!("CARGO_PKG_VERSION"), "\0").as_bytes(),
        GL_EXTENSIONS => b"\0",
        _ => return None,
    })
}

/// `glGetString(name)`: NULL and `GL_INVALID_ENUM` for a name GL does not define; NULL
/// without a current context.
#[export_name = "glGetString"]
pub unsafe extern "C" fn gl_get_string(name: u32) -> *const u8 {
    crate::guard::guard("glGetString", std::ptr::null(), || {
        crate::context::with_current(|cc| {
            let ctx = cc.context_mut()?;
            match get_string(name) {
                Some(s) => Some(s.as_ptr()),
                None => {
                    ctx.report_error(GlError::InvalidEnum);
                    None
                }
            }
        })
        .flatten()
        .unwrap_or(std::ptr::null())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_match_their_constants() {
        for (name, s) in [
            (GL_VENDOR, VENDOR),
            (GL_RENDERER, RENDERER),
            (GL_VERSION, VERSION),
            (GL_EXTENSIONS, EXTENSIONS),
        ] {
            let b = get_string(name).unwrap();
            assert_eq!(&b[..b.len() - 1], s.as_bytes());
            assert_eq!(b.last(), Some(&0));
        }
        assert_eq!(get_string(0x8B8C), None);
    }
}
