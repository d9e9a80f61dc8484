//! Coordinate transformations (GL 1.5 section 2.10): matrix mode and stacks, the
//! matrix builders, viewport and depth range, user clip planes (section 2.12).

use super::context::Context;
use super::state::{MAX_CLIP_PLANES, MAX_STACK_DEPTH};
use crate::framebuffer::MAX_VIEWPORT_DIM;
use crate::gl::*;
use crate::math::{self, Mat4};
use crate::matrix::Matrix;

impl Context {
    /// The current matrix stack, or `None` when the matrix mode is outside the subset.
    fn stack(&mut self) -> Option<&mut Vec<Matrix>> {
        match self.state.matrix_mode {
            GL_MODELVIEW => Some(&mut self.state.modelview),
            GL_PROJECTION => Some(&mut self.state.projection),
            _ => None,
        }
    }

    /// Applies `f` to the top of the current stack (outside Begin/End).
    pub(crate) fn with_matrix(&mut self, f: impl FnOnce(&mut Matrix)) {
        if self.inside_begin_end() {
            return;
        }
        if let Some(stack) = self.stack() {
            f(stack.last_mut().expect("stack never empty"));
        }
        self.invalidate();
    }

    pub(crate) fn matrix_mode_impl(&mut self, mode: GLenum) {
        if self.inside_begin_end() {
            return;
        }
        match mode {
            GL_MODELVIEW | GL_PROJECTION => self.state.matrix_mode = mode,
            GL_TEXTURE => {
                self.set_unmodelled("glMatrixMode", "GL_TEXTURE".into());
                self.state.matrix_mode = mode;
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    pub(crate) fn load_matrix_impl(&mut self, m: Mat4) {
        self.with_matrix(|top| top.load(&m));
    }

    pub(crate) fn load_identity_impl(&mut self) {
        self.with_matrix(Matrix::load_identity);
    }

    pub(crate) fn mult_matrix_impl(&mut self, m: Mat4) {
        self.with_matrix(|top| top.mult(&m));
    }

    pub(crate) fn push_matrix_impl(&mut self) {
        if self.inside_begin_end() {
            return;
        }
        let Some(stack) = self.stack() else { return };
        if stack.len() >= MAX_STACK_DEPTH {
            self.set_error(GL_STACK_OVERFLOW);
            return;
        }
        // Mesa analyses the matrix it copies.
        let top = stack.last_mut().expect("stack never empty");
        top.analyse();
        let top = *top;
        stack.push(top);
    }

    pub(crate) fn pop_matrix_impl(&mut self) {
        if self.inside_begin_end() {
            return;
        }
        let Some(stack) = self.stack() else { return };
        if stack.len() <= 1 {
            self.set_error(GL_STACK_UNDERFLOW);
            return;
        }
        stack.pop();
        self.invalidate();
    }

    pub(crate) fn rotate_impl(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        if self.inside_begin_end() {
            return;
        }
        self.with_matrix(|top| top.rotate(angle, x, y, z));
    }

    /// `glFrustum` (GL 1.5 section 2.10.2): `GL_INVALID_VALUE` for non-positive near or far,
    /// or for left = right, bottom = top, near = far.
    pub(crate) fn frustum_impl(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if self.inside_begin_end() {
            return;
        }
        // The matrix is built in float, so the arguments are checked as floats (as Mesa
        // does): near = 1 and far = 1 + 1e-12 are equal once converted.
        let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        let m = math::frustum(l, r, b, t, n, f);
        self.with_matrix(|top| top.frustum(&m));
    }

    /// `glOrtho`: `GL_INVALID_VALUE` for left = right, bottom = top or near = far.
    pub(crate) fn ortho_impl(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if self.inside_begin_end() {
            return;
        }
        // Checked as the floats the matrix is built from, as Mesa does.
        let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
        if l == r || b == t || n == f {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        let m = math::ortho(l, r, b, t, n, f);
        self.with_matrix(|top| top.ortho(&m));
    }

    /// `glViewport` (GL 1.5 section 2.11.1): negative sizes are `GL_INVALID_VALUE`; sizes
    /// are clamped to `GL_MAX_VIEWPORT_DIMS`.
    pub(crate) fn viewport_impl(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if self.inside_begin_end() {
            return;
        }
        if w < 0 || h < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        let max = MAX_VIEWPORT_DIM as i32;
        self.state.viewport = [x, y, w.min(max), h.min(max)];
    }

    /// `glDepthRange`: both values clamped to [0, 1] (NaN becomes 0).
    pub(crate) fn depth_range_impl(&mut self, n: f64, f: f64) {
        if self.inside_begin_end() {
            return;
        }
        let c = |v: f64| if v >= 0.0 { v.min(1.0) } else { 0.0 };
        self.state.depth_range = [c(n), c(f)];
    }

    /// `glClipPlane` (GL 1.5 section 2.12): the plane is transformed to eye coordinates by
    /// the inverse of the current modelview matrix.
    pub(crate) fn clip_plane_impl(&mut self, plane: GLenum, eq: [f64; 4]) {
        if self.inside_begin_end() {
            return;
        }
        let Some(i) = clip_plane_index(plane) else {
            self.set_error(GL_INVALID_ENUM);
            return;
        };
        let mv = self.state.modelview.last_mut().expect("stack never empty");
        mv.analyse();
        let inv = *mv.inverse();
        // Row vector times inverse: e' = e M^-1.
        let out = math::row_times(eq.map(|v| v as f32), &inv);
        self.state.clip_planes[i] = out.map(f64::from);
        self.invalidate();
    }
}

/// The index of `GL_CLIP_PLANEi`.
pub(crate) fn clip_plane_index(plane: GLenum) -> Option<usize> {
    let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
    (i < MAX_CLIP_PLANES).then_some(i)
}
