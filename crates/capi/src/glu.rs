//! GLU: the matrix helpers (`gluPerspective`, `gluLookAt`, `gluOrtho2D`), issued as
//! minigl's GLU issues them, and GLU's strings. Every other GLU function is exported by
//! `unmodelled.rs`. A program may link the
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

/// Runs a GLU matrix helper on the current context (nothing without one).
fn with_gl(name: &'static str, f: impl FnOnce(&mut dyn minigl::Gl)) {
    crate::guard::guard(name, (), || {
        crate::context::with_current(|cc| {
            if let Some(gl) = cc.gl() {
                f(gl);
            }
            crate::gl_exports::after_call(cc);
        });
    })
}

/// `gluPerspective`, issued as libGLU issues it (`minigl::glu`).
#[export_name = "gluPerspective"]
pub extern "C" fn glu_perspective(fovy: f64, aspect: f64, near: f64, far: f64) {
    with_gl("gluPerspective", |gl| {
        gl.glu_perspective(fovy, aspect, near, far)
    });
}

/// `gluLookAt`, issued as libGLU issues it.
#[export_name = "gluLookAt"]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glu_look_at(
    eye_x: f64,
    eye_y: f64,
    eye_z: f64,
    center_x: f64,
    center_y: f64,
    center_z: f64,
    up_x: f64,
    up_y: f64,
    up_z: f64,
) {
    with_gl("gluLookAt", |gl| {
        gl.glu_look_at(
            eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z,
        )
    });
}

/// `gluOrtho2D`, issued as libGLU issues it.
#[export_name = "gluOrtho2D"]
pub extern "C" fn glu_ortho2d(left: f64, right: f64, bottom: f64, top: f64) {
    with_gl("gluOrtho2D", |gl| gl.glu_ortho2d(left, right, bottom, top));
}
