//! GLU 1.3 as libGLU 9.0.2 (the GLU Mesa ships) implements it: every function
//! here issues exactly the GL calls libGLU issues — the same primitives, vertices,
//! normals and texture coordinates in the same order, computed with libGLU's mix
//! of single and double precision — so a program using GLU renders on minigl as
//! it does on Mesa with libGLU. All of it is generic over [`Gl`](crate::Gl): the
//! same code drives minigl, the [`Recorder`](crate::glt::Recorder) and the Mesa
//! backend.
//!
//! - [`matrix`]: `gluPerspective`, `gluLookAt`, `gluOrtho2D`, `gluPickMatrix`
//! - [`project`]: `gluProject`, `gluUnProject`, `gluUnProject4`
//! - [`quadric`]: quadric objects and their settings
//! - [`sphere`], [`cylinder`], [`disk`]: the quadric drawing calls
//! - [`strings`]: `gluErrorString`, `gluGetString`
//! - [`handles`]: the same calls on quadrics named by number, as the
//!   [`Gl`](crate::Gl) trait's `glu_*` methods and `.glt` streams use them
//!
//! GLU reports errors to a quadric's `GLU_ERROR` callback, not through GL's error
//! flag; the drawing and setting functions here return them as [`GluError`].
//! Texture coordinates (`gluQuadricTexture(q, GL_TRUE)`) are issued as
//! `glTexCoord2f` calls, which minigl keeps as current state; texturing itself is
//! outside the modelled subset.

pub mod cylinder;
pub mod disk;
mod enums;
pub mod handles;
pub mod matrix;
pub mod project;
pub mod quadric;
pub mod sphere;
pub mod strings;

pub use cylinder::cylinder;
pub use disk::{disk, partial_disk};
pub use enums::*;
pub use matrix::{look_at, ortho2d, perspective, pick_matrix};
pub use project::{project, unproject, unproject4};
pub use quadric::{DrawStyle, GluError, Normals, Orientation, Quadric, Quadrics};
pub use sphere::sphere;
pub use strings::{error_string, get_string};

/// libGLU's `PI`, a double.
const PI: f64 = std::f64::consts::PI;

/// libGLU's sine and cosine tables hold 240 entries, so the quadrics draw at most
/// 239 slices (and spheres at most 239 stacks).
pub const CACHE_SIZE: usize = 240;

/// C's `sin` and `cos` of a `GLfloat` angle: in double precision (libGLU is
/// built with `SIN`/`COS` as `sin`/`cos`).
fn sin_cos(angle: f32) -> (f64, f64) {
    let a = f64::from(angle);
    (a.sin(), a.cos())
}
