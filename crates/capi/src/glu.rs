//! GLU's strings, which need no context: `gluErrorString` and `gluGetString`, as
//! minigl's GLU words them (libGLU 9.0.2's texts). Every other GLU function minigl
//! provides is exported by [`utility_exports`](crate::utility_exports); the rest
//! (NURBS, tessellators, mipmaps) by `unmodelled.rs`. A program may link the system's
//! libGLU instead: its GL calls then resolve to minigl's when minigl comes first in the
//! link order (or is preloaded).
#![allow(non_snake_case)]

use std::collections::HashMap;
use std::ffi::c_char;
use std::sync::{Mutex, OnceLock};

/// `s` as a NUL-terminated C string that lives as long as the process (one copy per
/// distinct string: GLU's strings are a fixed set).
fn c_string(s: &'static str) -> *const u8 {
    type Strings = HashMap<&'static str, Box<[u8]>>;
    static STRINGS: OnceLock<Mutex<Strings>> = OnceLock::new();
    let mut map = crate::context::lock(STRINGS.get_or_init(Default::default));
    map.entry(s)
        .or_insert_with(|| s.bytes().chain([0]).collect())
        .as_ptr()
}

/// `gluErrorString(error)`: the text of a GL or GLU error code; NULL for others.
#[no_mangle]
pub extern "C" fn gluErrorString(error: u32) -> *const u8 {
    crate::guard::guard("gluErrorString", std::ptr::null(), || {
        minigl::glu::error_string(error).map_or(std::ptr::null(), c_string)
    })
}

/// `gluGetString(name)`: `GLU_VERSION` is "1.3", `GLU_EXTENSIONS` empty; NULL for others.
#[no_mangle]
pub extern "C" fn gluGetString(name: u32) -> *const c_char {
    crate::guard::guard("gluGetString", std::ptr::null(), || {
        minigl::glu::get_string(name).map_or(std::ptr::null(), |s| c_string(s).cast())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    #[test]
    fn strings_are_libglus() {
        // SAFETY: non-null results are NUL-terminated strings that live forever.
        let text = |p: *const u8| unsafe { CStr::from_ptr(p.cast()) }.to_str().unwrap();
        assert_eq!(text(gluErrorString(0x0503)), "stack overflow");
        assert_eq!(text(gluErrorString(100_901)), "invalid value");
        assert!(gluErrorString(0x7000_1234).is_null());
        assert_eq!(text(gluGetString(100_800).cast()), "1.3");
        assert!(gluGetString(1).is_null());
        assert_eq!(gluErrorString(0x0503), gluErrorString(0x0503), "one copy");
    }
}
