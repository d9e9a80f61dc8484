//! [`Context`]: the GL state machine over minigl's framebuffer. This file holds the
//! context itself, errors, and `glBegin`/`glEnd` with vertex specification (GL 1.5
//! section 2.6); each other group of GL calls lives in its own file of this module.

use super::state::State;
use crate::framebuffer::{Framebuffer, MAX_VIEWPORT_DIM};
use crate::gl::*;
use crate::pipeline::{self, vertex::Vertex, vertex::VertexSetup};

/// Why a [`Context`] could not be created.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContextError {
    /// Width or height was 0.
    ZeroSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// Width or height exceeded [`MAX_VIEWPORT_DIM`] (`GL_MAX_VIEWPORT_DIMS`).
    TooLarge {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
}

impl std::fmt::Display for ContextError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ContextError::ZeroSize { width, height } => {
                write!(f, "framebuffer size {width}x{height}: width and height must be at least 1")
            }
            ContextError::TooLarge { width, height } => write!(
                f,
                "framebuffer size {width}x{height}: width and height must be at most {MAX_VIEWPORT_DIM} (GL_MAX_VIEWPORT_DIMS)"
            ),
        }
    }
}

impl std::error::Error for ContextError {}

/// A real GL feature that minigl does not model, used through a modelled function
/// (e.g. `glEnable(GL_TEXTURE_2D)`). minigl never ignores such a call silently: every
/// one is kept (the first [`MAX_UNMODELLED_KEPT`]) and reported by
/// [`Gl::unmodelled`](crate::Gl::unmodelled) and [`Gl::unmodelled_calls`](crate::Gl::unmodelled_calls),
/// and at once as the context's [`UnmodelledPolicy`] says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unmodelled {
    /// The GL function called.
    pub function: &'static str,
    /// What it asked for, e.g. `GL_TEXTURE_2D`.
    pub what: String,
}

impl std::fmt::Display for Unmodelled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}({}) is outside the modelled subset",
            self.function, self.what
        )
    }
}

impl std::error::Error for Unmodelled {}

/// Most unmodelled calls a context keeps (it counts them all).
pub const MAX_UNMODELLED_KEPT: usize = 4096;

/// What a [`Context`] does at once when a call asks for GL outside the modelled subset
/// ([`Context::set_unmodelled_policy`]). Every policy also records the call
/// ([`Gl::unmodelled_calls`](crate::Gl::unmodelled_calls)).
#[derive(Clone, Default)]
pub enum UnmodelledPolicy {
    /// Only record it; GL's error flag stays as GL would leave it (the default).
    #[default]
    Record,
    /// Strict: also raise `GL_INVALID_OPERATION`, so a program checking `glGetError`
    /// finds out at that call (GL itself raises no error: the feature exists in GL).
    GlError,
    /// Strict: also call this function with the call, at once.
    Callback(std::sync::Arc<dyn Fn(&Unmodelled) + Send + Sync>),
    /// Strict: panic with the call's description (only for programs that opt in, e.g. a
    /// port's tests).
    Panic,
}

impl std::fmt::Debug for UnmodelledPolicy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            UnmodelledPolicy::Record => "Record",
            UnmodelledPolicy::GlError => "GlError",
            UnmodelledPolicy::Callback(_) => "Callback(..)",
            UnmodelledPolicy::Panic => "Panic",
        })
    }
}

/// An OpenGL 1.x context rendering into its own RGBA8 + 24-bit depth framebuffer.
///
/// All GL calls are methods of the [`Gl`](crate::Gl) trait, named as in C without the
/// `gl` prefix (`ctx.begin(GL_POLYGON)`, `ctx.vertex3f(..)`). Errors set the flag that
/// `get_error` returns, exactly as GL defines them.
///
/// ```
/// use minigl::{gl::*, Context, Gl};
/// let mut gl = Context::new(64, 64).unwrap();
/// gl.clear_color(1.0, 1.0, 1.0, 1.0);
/// gl.clear(GL_COLOR_BUFFER_BIT);
/// gl.color3f(1.0, 0.0, 0.0);
/// gl.begin(GL_TRIANGLES);
/// gl.vertex2f(-1.0, -1.0);
/// gl.vertex2f(1.0, -1.0);
/// gl.vertex2f(0.0, 1.0);
/// gl.end();
/// assert_eq!(gl.get_error(), GL_NO_ERROR);
/// assert_eq!(&gl.color_buffer()[(32 * 64 + 32) * 4..][..4], &[255, 0, 0, 255]);
/// ```
#[derive(Clone, Debug)]
pub struct Context {
    pub(crate) state: State,
    pub(crate) fb: Framebuffer,
    pub(crate) error: GLenum,
    /// `Some(mode)` between `glBegin` and `glEnd`.
    pub(crate) begin_mode: Option<GLenum>,
    pub(crate) vertices: Vec<Vertex>,
    /// Resolved per-vertex state, rebuilt after any state change.
    pub(crate) vertex_setup: Option<VertexSetup>,
    /// Unmodelled calls (the first [`MAX_UNMODELLED_KEPT`]) and how many there were.
    pub(crate) unmodelled: Vec<Unmodelled>,
    pub(crate) unmodelled_count: usize,
    pub(crate) unmodelled_policy: UnmodelledPolicy,
    /// Capabilities outside the subset that were enabled (for `glIsEnabled`).
    pub(crate) unmodelled_caps: Vec<GLenum>,
    /// `glPushAttrib`'s stack (`GL_ATTRIB_STACK_DEPTH` entries).
    pub(crate) attrib_stack: Vec<super::attrib::AttribEntry>,
    /// Rendering profile and rasterizer threads (`crate::profile`).
    pub(crate) profile: crate::profile::Profile,
    pub(crate) threads: usize,
}

/// Most vertices one `glBegin`/`glEnd` may hold (about 1.2 GiB of vertex data);
/// more sets `GL_OUT_OF_MEMORY` and the primitive is not drawn.
pub const MAX_VERTICES_PER_PRIMITIVE: usize = 1 << 24;

impl Context {
    /// A context with a `width` × `height` framebuffer, all zero colour and depth 1.0,
    /// and GL's initial state (viewport and scissor box the whole window).
    pub fn new(width: u32, height: u32) -> Result<Context, ContextError> {
        if width == 0 || height == 0 {
            return Err(ContextError::ZeroSize { width, height });
        }
        if width > MAX_VIEWPORT_DIM || height > MAX_VIEWPORT_DIM {
            return Err(ContextError::TooLarge { width, height });
        }
        Ok(Context {
            state: State::new(width, height),
            fb: Framebuffer::new(width, height),
            error: GL_NO_ERROR,
            begin_mode: None,
            vertices: Vec::new(),
            vertex_setup: None,
            unmodelled: Vec::new(),
            unmodelled_count: 0,
            unmodelled_policy: UnmodelledPolicy::Record,
            unmodelled_caps: Vec::new(),
            attrib_stack: Vec::new(),
            profile: crate::profile::Profile::Exact,
            threads: 1,
        })
    }

    /// Framebuffer width.
    pub fn width(&self) -> u32 {
        self.fb.width
    }

    /// Framebuffer height.
    pub fn height(&self) -> u32 {
        self.fb.height
    }

    /// The colour buffer, RGBA8, bottom row first (the order `glReadPixels` returns).
    pub fn color_buffer(&self) -> &[u8] {
        &self.fb.color
    }

    /// The depth buffer, 24-bit values, bottom row first.
    pub fn depth_buffer(&self) -> &[u32] {
        &self.fb.depth
    }

    /// The colour buffer as an image, top row first (as a PNG shows it).
    pub fn to_image(&self) -> image::RgbaImage {
        let (w, h) = (self.fb.width, self.fb.height);
        let row = w as usize * 4;
        let mut top_down = Vec::with_capacity(self.fb.color.len());
        for y in (0..h as usize).rev() {
            top_down.extend_from_slice(&self.fb.color[y * row..(y + 1) * row]);
        }
        image::RgbaImage::from_raw(w, h, top_down).expect("buffer has width*height*4 bytes")
    }

    /// The first call that asked for GL outside the modelled subset, if any (the same as
    /// [`Gl::unmodelled`](crate::Gl::unmodelled), without the trait in scope).
    pub fn unmodelled(&self) -> Option<&Unmodelled> {
        self.unmodelled.first()
    }

    /// Sets what the context does at once when a call asks for GL outside the modelled
    /// subset (recording it always happens).
    ///
    /// ```
    /// use minigl::{gl::*, Context, Gl, UnmodelledPolicy};
    /// let mut gl = Context::new(8, 8).unwrap();
    /// gl.set_unmodelled_policy(UnmodelledPolicy::GlError);
    /// gl.enable(GL_TEXTURE_2D);
    /// assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    /// assert_eq!(gl.unmodelled().unwrap().to_string(), "glEnable(GL_TEXTURE_2D) is outside the modelled subset");
    /// ```
    pub fn set_unmodelled_policy(&mut self, policy: UnmodelledPolicy) {
        self.unmodelled_policy = policy;
    }

    /// The GL state (read-only), for tools and tests.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Records `err` unless an earlier error is still unread (GL 1.5 section 2.5).
    pub(crate) fn set_error(&mut self, err: GLenum) {
        if self.error == GL_NO_ERROR {
            self.error = err;
        }
    }

    /// Records a call outside the modelled subset and reports it as the policy says.
    pub(crate) fn set_unmodelled(&mut self, function: &'static str, what: String) {
        let u = Unmodelled { function, what };
        self.unmodelled_count += 1;
        match &self.unmodelled_policy {
            UnmodelledPolicy::Record => {}
            UnmodelledPolicy::GlError => self.set_error(GL_INVALID_OPERATION),
            UnmodelledPolicy::Callback(f) => f(&u),
            UnmodelledPolicy::Panic => panic!("minigl: {u}"),
        }
        if self.unmodelled.len() < MAX_UNMODELLED_KEPT {
            self.unmodelled.push(u);
        }
    }

    /// `true` (and `GL_INVALID_OPERATION` recorded) when called between Begin and End,
    /// where only vertex, normal, colour and material calls are allowed (GL 1.5 section 2.6.3).
    pub(crate) fn inside_begin_end(&mut self) -> bool {
        if self.begin_mode.is_some() {
            self.set_error(GL_INVALID_OPERATION);
            true
        } else {
            false
        }
    }

    /// Marks derived per-vertex state stale after a state change.
    pub(crate) fn invalidate(&mut self) {
        self.vertex_setup = None;
    }

    pub(crate) fn begin_impl(&mut self, mode: GLenum) {
        if mode > GL_POLYGON {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        if self.inside_begin_end() {
            return;
        }
        self.begin_mode = Some(mode);
        self.vertices.clear();
    }

    pub(crate) fn end_impl(&mut self) {
        let Some(mode) = self.begin_mode.take() else {
            self.set_error(GL_INVALID_OPERATION);
            return;
        };
        let verts = std::mem::take(&mut self.vertices);
        if verts.len() > MAX_VERTICES_PER_PRIMITIVE {
            self.set_error(GL_OUT_OF_MEMORY);
        } else {
            let ds = self.draw_state();
            pipeline::draw(&mut self.fb, &ds, mode, &verts);
        }
        self.vertices = verts;
        self.vertices.clear();
    }

    /// `glVertex4f`: runs the per-vertex stage with the current colour and normal.
    pub(crate) fn vertex_impl(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.begin_mode.is_none() {
            // GL 1.5 section 2.7: a vertex outside Begin/End has undefined effect; minigl,
            // like Mesa, ignores it without an error.
            return;
        }
        if self.vertices.len() > MAX_VERTICES_PER_PRIMITIVE {
            return;
        }
        if self.vertex_setup.is_none() {
            self.vertex_setup = Some(self.resolve_vertex_setup());
        }
        let setup = self.vertex_setup.as_ref().expect("just resolved");
        let mut v = setup.process([x, y, z, w], self.state.color, self.state.normal);
        v.edge = self.state.edge_flag;
        self.vertices.push(v);
    }

    /// `glRect` (GL 1.5 section 2.9), issued as Mesa issues it: `glBegin(GL_QUADS)`, the
    /// corners (x1, y1), (x2, y1), (x2, y2), (x1, y2) as `glVertex2f`, `glEnd`.
    pub(crate) fn rect_impl(&mut self, [x1, y1, x2, y2]: [f32; 4]) {
        if self.inside_begin_end() {
            return;
        }
        self.begin_impl(GL_QUADS);
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex_impl(x, y, 0.0, 1.0);
        }
        self.end_impl();
    }
}
