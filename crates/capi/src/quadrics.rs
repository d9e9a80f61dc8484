//! GLU quadrics in C: `gluNewQuadric`, `gluDeleteQuadric`, the four `gluQuadric*`
//! settings and the four shapes.
//!
//! libGLU's quadric is plain memory, made and set with or without a current context
//! (programs commonly call `gluNewQuadric` before `OSMesaMakeCurrent`) and usable on
//! any context. minigl's GLU names quadrics per [`Gl`](minigl::Gl) instead. So a
//! `GLUquadric *` here is a process-wide quadric (its settings, a
//! [`minigl::glu::Quadric`]); at each shape, the current context gets a quadric of its
//! own mirroring it (made at the first shape, its settings brought up to date with
//! `gluQuadric*` calls), and draws it. The calls go through the context's `Gl`, so
//! `MINIGL_TRACE` records `gluNewQuadric`, the settings and the shape.
//!
//! A settings call with a value GLU refuses leaves the quadric as it was (libGLU
//! reports it to the quadric's error callback, which minigl does not model). A NULL or
//! deleted quadric draws nothing (libGLU would read freed memory).
#![allow(clippy::missing_safety_doc)]

use crate::context::{self, CContext};
use crate::gl_exports::after_call;
use minigl::gl::types::*;
use minigl::glu::{DrawStyle, Normals, Orientation, Quadric};
use std::collections::HashMap;
use std::ffi::c_void;
use std::sync::{Mutex, OnceLock};

/// The live quadrics by the number their `GLUquadric *` holds, and the next number.
struct Registry {
    quadrics: HashMap<usize, Quadric>,
    next: usize,
}

fn registry() -> std::sync::MutexGuard<'static, Registry> {
    static R: OnceLock<Mutex<Registry>> = OnceLock::new();
    context::lock(R.get_or_init(|| {
        Mutex::new(Registry {
            quadrics: HashMap::new(),
            next: 1,
        })
    }))
}

fn settings(q: *mut c_void) -> Option<Quadric> {
    registry().quadrics.get(&(q as usize)).copied()
}

/// `gluNewQuadric()`: a quadric with GLU's defaults (`GLU_SMOOTH`, `GLU_OUTSIDE`,
/// `GLU_FILL`, no texture coordinates); needs no context.
#[no_mangle]
pub extern "C" fn gluNewQuadric() -> *mut c_void {
    crate::guard::guard("gluNewQuadric", std::ptr::null_mut(), || {
        let mut r = registry();
        let id = r.next;
        r.next += 1;
        r.quadrics.insert(id, Quadric::default());
        id as *mut c_void
    })
}

/// `gluDeleteQuadric(q)`; the current context's mirror of it is deleted too.
#[no_mangle]
pub extern "C" fn gluDeleteQuadric(q: *mut c_void) {
    crate::guard::guard("gluDeleteQuadric", (), || {
        registry().quadrics.remove(&(q as usize));
        context::with_current(|cc| {
            if let Some((handle, _)) = cc.quadrics.remove(&(q as usize)) {
                if let Some(gl) = cc.gl() {
                    gl.glu_delete_quadric(handle);
                }
                after_call(cc);
            }
        });
    })
}

/// Applies a settings call to the quadric (a refused value changes nothing).
fn set(name: &str, q: *mut c_void, f: impl FnOnce(&mut Quadric)) {
    crate::guard::guard(name, (), || {
        if let Some(s) = registry().quadrics.get_mut(&(q as usize)) {
            f(s);
        }
    })
}

/// `gluQuadricNormals(q, normals)`.
#[no_mangle]
pub extern "C" fn gluQuadricNormals(q: *mut c_void, normals: GLenum) {
    set("gluQuadricNormals", q, |s| {
        let _ = s.set_normals(normals);
    })
}

/// `gluQuadricOrientation(q, orientation)`.
#[no_mangle]
pub extern "C" fn gluQuadricOrientation(q: *mut c_void, orientation: GLenum) {
    set("gluQuadricOrientation", q, |s| {
        let _ = s.set_orientation(orientation);
    })
}

/// `gluQuadricDrawStyle(q, style)`.
#[no_mangle]
pub extern "C" fn gluQuadricDrawStyle(q: *mut c_void, style: GLenum) {
    set("gluQuadricDrawStyle", q, |s| {
        let _ = s.set_draw_style(style);
    })
}

/// `gluQuadricTexture(q, texture)`.
#[no_mangle]
pub extern "C" fn gluQuadricTexture(q: *mut c_void, texture: GLboolean) {
    set("gluQuadricTexture", q, |s| s.set_texture(texture))
}

fn normals_enum(n: Normals) -> GLenum {
    match n {
        Normals::Smooth => minigl::glu::GLU_SMOOTH,
        Normals::Flat => minigl::glu::GLU_FLAT,
        Normals::None => minigl::glu::GLU_NONE,
    }
}

fn orientation_enum(o: Orientation) -> GLenum {
    match o {
        Orientation::Outside => minigl::glu::GLU_OUTSIDE,
        Orientation::Inside => minigl::glu::GLU_INSIDE,
    }
}

fn style_enum(d: DrawStyle) -> GLenum {
    match d {
        DrawStyle::Fill => minigl::glu::GLU_FILL,
        DrawStyle::Line => minigl::glu::GLU_LINE,
        DrawStyle::Silhouette => minigl::glu::GLU_SILHOUETTE,
        DrawStyle::Point => minigl::glu::GLU_POINT,
    }
}

/// The current context's quadric mirroring `q`, made or brought up to date.
fn mirror(cc: &mut CContext, q: *mut c_void) -> Option<GLuint> {
    let want = settings(q)?;
    let gl = cc.backend.as_mut()?.gl();
    let entry = cc
        .quadrics
        .entry(q as usize)
        .or_insert_with(|| (gl.glu_new_quadric(), Quadric::default()));
    let (handle, have) = entry;
    if want.normals != have.normals {
        gl.glu_quadric_normals(*handle, normals_enum(want.normals));
    }
    if want.orientation != have.orientation {
        gl.glu_quadric_orientation(*handle, orientation_enum(want.orientation));
    }
    if want.draw_style != have.draw_style {
        gl.glu_quadric_draw_style(*handle, style_enum(want.draw_style));
    }
    if want.texture != have.texture {
        gl.glu_quadric_texture(*handle, u8::from(want.texture));
    }
    *have = want;
    Some(*handle)
}

/// Draws with the current context's mirror of `q`.
fn draw(name: &str, q: *mut c_void, f: impl FnOnce(&mut dyn minigl::Gl, GLuint)) {
    crate::guard::guard(name, (), || {
        context::with_current(|cc| {
            if let Some(handle) = mirror(cc, q) {
                f(cc.backend.as_mut().expect("mirrored").gl(), handle);
            }
            after_call(cc);
        });
    })
}

/// `gluSphere(q, radius, slices, stacks)`.
#[no_mangle]
pub extern "C" fn gluSphere(q: *mut c_void, radius: GLdouble, slices: GLint, stacks: GLint) {
    draw("gluSphere", q, |gl, h| {
        gl.glu_sphere(h, radius, slices, stacks)
    })
}

/// `gluCylinder(q, base, top, height, slices, stacks)`.
#[no_mangle]
pub extern "C" fn gluCylinder(
    q: *mut c_void,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw("gluCylinder", q, |gl, h| {
        gl.glu_cylinder(h, base, top, height, slices, stacks)
    })
}

/// `gluDisk(q, inner, outer, slices, loops)`.
#[no_mangle]
pub extern "C" fn gluDisk(
    q: *mut c_void,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
) {
    draw("gluDisk", q, |gl, h| {
        gl.glu_disk(h, inner, outer, slices, loops)
    })
}

/// `gluPartialDisk(q, inner, outer, slices, loops, start, sweep)`.
#[no_mangle]
pub extern "C" fn gluPartialDisk(
    q: *mut c_void,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    draw("gluPartialDisk", q, |gl, h| {
        gl.glu_partial_disk(h, inner, outer, slices, loops, start, sweep)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadrics_need_no_context_and_keep_their_settings() {
        let q = gluNewQuadric();
        assert!(!q.is_null());
        gluQuadricNormals(q, minigl::glu::GLU_FLAT);
        gluQuadricDrawStyle(q, 12345); // refused: unchanged
        let s = settings(q).unwrap();
        assert_eq!(s.normals, Normals::Flat);
        assert_eq!(s.draw_style, DrawStyle::Fill);
        gluSphere(q, 1.0, 8, 8); // no context: nothing
        gluDeleteQuadric(q);
        assert!(settings(q).is_none());
        gluSphere(q, 1.0, 8, 8); // deleted: nothing
        gluSphere(std::ptr::null_mut(), 1.0, 8, 8);
    }
}
