//! The GLU calls of the [`Gl`] trait (`gl.glu_sphere(1, …)`): quadrics named by
//! the number `gluNewQuadric` returned, kept in the `Gl`'s
//! [`UtilityState`](crate::utility::UtilityState). These are the trait methods'
//! default bodies; a `.glt` stream's GLU calls replay through them.
//!
//! A number that names no live quadric is a dangling `GLUquadric *` in C; here the
//! call does nothing (a `.glt` stream that uses one is rejected when parsed). GLU
//! errors go to a quadric's error callback in libGLU, which these calls have not:
//! they are dropped, as libGLU drops them for a quadric without a callback.

use super::{cylinder, partial_disk, project, sphere, unproject, unproject4, Quadric};
use crate::gl::types::*;
use crate::Gl;

fn quadric<G: Gl + ?Sized>(gl: &mut G, handle: GLuint) -> Option<Quadric> {
    gl.utility_state().quadrics.get(handle).copied()
}

fn with_quadric<G: Gl + ?Sized>(gl: &mut G, handle: GLuint, f: impl FnOnce(&mut Quadric)) {
    if let Some(q) = gl.utility_state().quadrics.get_mut(handle) {
        f(q);
    }
}

/// `gluNewQuadric`: the new quadric's number (1, 2, … in order).
pub fn new_quadric<G: Gl + ?Sized>(gl: &mut G) -> GLuint {
    gl.utility_state().quadrics.create()
}

/// `gluDeleteQuadric`.
pub fn delete_quadric<G: Gl + ?Sized>(gl: &mut G, quad: GLuint) {
    gl.utility_state().quadrics.delete(quad);
}

/// `gluQuadricNormals`.
pub fn quadric_normals<G: Gl + ?Sized>(gl: &mut G, quad: GLuint, normals: GLenum) {
    with_quadric(gl, quad, |q| {
        let _ = q.set_normals(normals);
    });
}

/// `gluQuadricTexture`.
pub fn quadric_texture<G: Gl + ?Sized>(gl: &mut G, quad: GLuint, texture: GLboolean) {
    with_quadric(gl, quad, |q| q.set_texture(texture));
}

/// `gluQuadricOrientation`.
pub fn quadric_orientation<G: Gl + ?Sized>(gl: &mut G, quad: GLuint, orientation: GLenum) {
    with_quadric(gl, quad, |q| {
        let _ = q.set_orientation(orientation);
    });
}

/// `gluQuadricDrawStyle`.
pub fn quadric_draw_style<G: Gl + ?Sized>(gl: &mut G, quad: GLuint, style: GLenum) {
    with_quadric(gl, quad, |q| {
        let _ = q.set_draw_style(style);
    });
}

/// `gluSphere`.
pub fn sphere_of<G: Gl + ?Sized>(gl: &mut G, quad: GLuint, radius: f64, slices: i32, stacks: i32) {
    if let Some(q) = quadric(gl, quad) {
        let _ = sphere(gl, &q, radius, slices, stacks);
    }
}

/// `gluCylinder`.
#[allow(clippy::too_many_arguments)]
pub fn cylinder_of<G: Gl + ?Sized>(
    gl: &mut G,
    quad: GLuint,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) {
    if let Some(q) = quadric(gl, quad) {
        let _ = cylinder(gl, &q, base, top, height, slices, stacks);
    }
}

/// `gluDisk`.
pub fn disk_of<G: Gl + ?Sized>(
    gl: &mut G,
    quad: GLuint,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
) {
    partial_disk_of(gl, quad, inner, outer, slices, loops, 0.0, 360.0);
}

/// `gluPartialDisk`.
#[allow(clippy::too_many_arguments)]
pub fn partial_disk_of<G: Gl + ?Sized>(
    gl: &mut G,
    quad: GLuint,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) {
    if let Some(q) = quadric(gl, quad) {
        let _ = partial_disk(gl, &q, inner, outer, slices, loops, start, sweep);
    }
}

/// The argument list of `gluProject` and `gluUnProject` (after the `Gl`).
type Transform = fn([f64; 3], &[f64; 16], &[f64; 16], &[i32; 4]) -> Option<[f64; 3]>;

/// `gluProject` with its three result pointers as one array; `GL_TRUE` on success
/// (the array is then written), `GL_FALSE` otherwise.
#[allow(clippy::too_many_arguments)]
pub fn project_into<G: Gl + ?Sized>(
    _gl: &mut G,
    x: f64,
    y: f64,
    z: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    win: &mut [f64; 3],
) -> GLint {
    transform_into(project, [x, y, z], [model, proj], viewport, win)
}

/// `gluUnProject`, as [`project_into`].
#[allow(clippy::too_many_arguments)]
pub fn unproject_into<G: Gl + ?Sized>(
    _gl: &mut G,
    x: f64,
    y: f64,
    z: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    obj: &mut [f64; 3],
) -> GLint {
    transform_into(unproject, [x, y, z], [model, proj], viewport, obj)
}

fn transform_into(
    f: Transform,
    point: [f64; 3],
    [model, proj]: [&[f64; 16]; 2],
    viewport: &[i32; 4],
    out: &mut [f64; 3],
) -> GLint {
    write_result(f(point, model, proj, viewport), out)
}

/// `gluUnProject4`, as [`project_into`] with four results.
#[allow(clippy::too_many_arguments)]
pub fn unproject4_into<G: Gl + ?Sized>(
    _gl: &mut G,
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    near: f64,
    far: f64,
    obj: &mut [f64; 4],
) -> GLint {
    write_result(
        unproject4([x, y, z, w], model, proj, viewport, near, far),
        obj,
    )
}

fn write_result<const N: usize>(r: Option<[f64; N]>, out: &mut [f64; N]) -> GLint {
    match r {
        Some(v) => {
            *out = v;
            1
        }
        None => 0,
    }
}

/// `gluErrorString`.
pub fn error_string_of<G: Gl + ?Sized>(_gl: &mut G, code: GLenum) -> Option<&'static str> {
    super::error_string(code)
}

/// `gluGetString`.
pub fn get_string_of<G: Gl + ?Sized>(_gl: &mut G, name: GLenum) -> Option<&'static str> {
    super::get_string(name)
}
