//! GL 1.x commands the specification defines as a sequence of other commands, exported
//! as that sequence of minigl's modelled calls (so a trace records the sequence).
//!
//! `glRect{sifd}[v]` (GL 1.5 section 2.9): `Rect(x1, y1, x2, y2)` is
//! `Begin(POLYGON); Vertex2(x1, y1); Vertex2(x2, y1); Vertex2(x2, y2); Vertex2(x1, y2); End()`.
//! Between `glBegin` and `glEnd` it is `GL_INVALID_OPERATION` and draws nothing.
#![allow(clippy::missing_safety_doc)]

use crate::context;
use crate::gl_exports::after_call;
use minigl::gl::GL_POLYGON;
use minigl::{Gl, GlError};

/// Draws the rectangle with `vertex` as the `glVertex2` of the rectangle's type.
fn rect<T: Copy>(x1: T, y1: T, x2: T, y2: T, vertex: fn(&mut dyn Gl, T, T)) {
    crate::guard::guard("glRect", (), || {
        context::with_current(|cc| {
            let Some(backend) = cc.backend.as_mut() else {
                return;
            };
            if backend.context().inside_primitive() {
                backend
                    .context_mut()
                    .report_error(GlError::InvalidOperation);
                return;
            }
            let gl = backend.gl();
            gl.begin(GL_POLYGON);
            vertex(gl, x1, y1);
            vertex(gl, x2, y1);
            vertex(gl, x2, y2);
            vertex(gl, x1, y2);
            gl.end();
            after_call(cc);
        });
    })
}

/// Reads the two corners of a `glRect*v` call; `None` (and `GL_INVALID_VALUE`) for null.
fn corners<T: Copy>(v1: *const T, v2: *const T) -> Option<[T; 4]> {
    if v1.is_null() || v2.is_null() {
        context::with_current(|cc| {
            if let Some(c) = cc.context_mut() {
                c.report_error(GlError::InvalidValue);
            }
        });
        return None;
    }
    // SAFETY: GL's contract for glRect*v: each pointer holds two values (checked non-null).
    unsafe {
        Some([
            v1.read_unaligned(),
            v1.add(1).read_unaligned(),
            v2.read_unaligned(),
            v2.add(1).read_unaligned(),
        ])
    }
}

/// `glRectf`: a rectangle as a polygon.
#[export_name = "glRectf"]
pub extern "C" fn rect_f(x1: f32, y1: f32, x2: f32, y2: f32) {
    rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2f(x, y));
}

/// `glRectfv`: a rectangle between two corner arrays.
#[export_name = "glRectfv"]
pub unsafe extern "C" fn rect_fv(v1: *const f32, v2: *const f32) {
    if let Some([x1, y1, x2, y2]) = corners(v1, v2) {
        rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2f(x, y));
    }
}

/// `glRectd`: a rectangle as a polygon.
#[export_name = "glRectd"]
pub extern "C" fn rect_d(x1: f64, y1: f64, x2: f64, y2: f64) {
    rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2d(x, y));
}

/// `glRectdv`: a rectangle between two corner arrays.
#[export_name = "glRectdv"]
pub unsafe extern "C" fn rect_dv(v1: *const f64, v2: *const f64) {
    if let Some([x1, y1, x2, y2]) = corners(v1, v2) {
        rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2d(x, y));
    }
}

/// `glRecti`: a rectangle as a polygon.
#[export_name = "glRecti"]
pub extern "C" fn rect_i(x1: i32, y1: i32, x2: i32, y2: i32) {
    rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2i(x, y));
}

/// `glRectiv`: a rectangle between two corner arrays.
#[export_name = "glRectiv"]
pub unsafe extern "C" fn rect_iv(v1: *const i32, v2: *const i32) {
    if let Some([x1, y1, x2, y2]) = corners(v1, v2) {
        rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2i(x, y));
    }
}

/// `glRects`: a rectangle as a polygon.
#[export_name = "glRects"]
pub extern "C" fn rect_s(x1: i16, y1: i16, x2: i16, y2: i16) {
    rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2s(x, y));
}

/// `glRectsv`: a rectangle between two corner arrays.
#[export_name = "glRectsv"]
pub unsafe extern "C" fn rect_sv(v1: *const i16, v2: *const i16) {
    if let Some([x1, y1, x2, y2]) = corners(v1, v2) {
        rect(x1, y1, x2, y2, |gl, x, y| gl.vertex2s(x, y));
    }
}
