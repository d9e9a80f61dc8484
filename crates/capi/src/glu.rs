//! GLU: the matrix helpers (`gluPerspective`, `gluLookAt`, `gluOrtho2D`) are part of
//! minigl's function list and exported by `gl_exports.rs`; this file adds GLU's strings.
//! Every other GLU function is exported by `unmodelled.rs`. A program may link the
//! system's libGLU instead: its GL calls then resolve to minigl's when minigl comes
//! first in the link order (or is preloaded).
#![allow(non_snake_case)]

use std::ffi::c_char;

/// The string `gluErrorString(error)` returns for a GL or GLU error code, as SGI's GLU
/// words them; NULL for other codes.
pub fn error_string(error: u32) -> Option<&'static [u8]> {
    Some(match error {
        0 => b"no error\0",
        0x0500 => b"invalid enumerant\0",
        0x0501 => b"invalid value\0",
        0x0502 => b"invalid operation\0",
        0x0503 => b"stack overflow\0",
        0x0504 => b"stack underflow\0",
        0x0505 => b"out of memory\0",
        100_900 => b"invalid enumerant\0",
        100_901 => b"invalid value\0",
        100_902 => b"out of memory\0",
        100_904 => b"invalid operation\0",
        _ => return None,
    })
}

/// `gluErrorString(error)`.
#[no_mangle]
pub extern "C" fn gluErrorString(error: u32) -> *const u8 {
    error_string(error).map_or(std::ptr::null(), <[u8]>::as_ptr)
}

/// `gluGetString(name)`: `GLU_VERSION` is "1.3", `GLU_EXTENSIONS` empty.
#[no_mangle]
pub extern "C" fn gluGetString(name: u32) -> *const c_char {
    let s: &'static [u8] = match name {
        100_800 => b"1.3\0",
        100_801 => b"\0",
        _ => return std::ptr::null(),
    };
    s.as_ptr().cast()
}
