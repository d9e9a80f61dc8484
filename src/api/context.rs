//! [`Context`]: the GL state machine over minigl's framebuffer. This file holds the
//! context itself, errors, and `glBegin`/`glEnd` with vertex specification (GL 1.5
//! section 2.6); each other group of GL calls lives in its own file of this module.

use super::display_list::DisplayLists;
use super::immediate::{Attr, Cut, Immediate};
use super::state::State;
use super::vertex_array::ClientState;
use crate::framebuffer::MAX_VIEWPORT_DIM;
use crate::gl::*;
use crate::pipeline::binned::Binned;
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

/// A draw that would read past the end of its client memory (a vertex array, the
/// indices or the list names): it draws nothing and sets `GL_INVALID_OPERATION`; the
/// first one is kept and reported by [`Context::memory_error`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MemoryError {
    /// The GL function called.
    pub function: &'static str,
    /// What it would have read.
    pub detail: String,
}

impl std::fmt::Display for MemoryError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} reads past the end of its client memory: {}",
            self.function, self.detail
        )
    }
}

impl std::error::Error for MemoryError {}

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
    /// The framebuffer and the draws recorded for it: its pixels are reached only
    /// through accessors that rasterize those draws first.
    pub(crate) fb: Binned,
    pub(crate) error: GLenum,
    /// `Some(mode)` between `glBegin` and `glEnd`.
    pub(crate) begin_mode: Option<GLenum>,
    /// The open primitive's current piece (see [`super::immediate`]).
    pub(crate) vertices: Vec<Vertex>,
    /// Ended primitives Mesa's buffer still holds as one draw, which the next
    /// `glBegin`/`glEnd` of the same mode may extend (`vbo_merge_draws`); drawn before
    /// anything that needs pixels or changes state.
    pub(crate) pending: Option<PendingDraw>,
    /// Where Mesa's immediate-mode buffer cuts long primitives.
    pub(crate) imm: Immediate,
    /// Vertex arrays and the client attribute stack.
    pub(crate) client: ClientState,
    /// Display lists.
    pub(crate) lists: DisplayLists,
    pub(crate) memory_error: Option<MemoryError>,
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
    /// Rendering profile (`crate::profile`).
    pub(crate) profile: crate::profile::Profile,
    /// GLU's and GLUT's state for the `glu_*`/`glut_*` calls.
    pub(crate) utility: crate::utility::UtilityState,
    /// False for a window without a depth buffer: the depth test then always passes and
    /// nothing is written (GL 1.5 section 4.1.5), as for an OSMesa or GLUT window made
    /// without depth bits.
    pub(crate) has_depth: bool,
}

/// Ended primitives drawn as one draw ([`Context::pending`]).
#[derive(Clone, Debug)]
pub(crate) struct PendingDraw {
    /// The mode after Mesa's conversion of short strips and fans.
    pub(crate) mode: GLenum,
    pub(crate) verts: Vec<Vertex>,
}

/// Whether a later `glBegin`/`glEnd` can extend a draw of `mode` (`vbo_merge_draws`).
fn mergeable(mode: GLenum) -> bool {
    matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS)
}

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
            fb: Binned::new(width, height),
            error: GL_NO_ERROR,
            begin_mode: None,
            vertices: Vec::new(),
            pending: None,
            imm: Immediate::default(),
            client: ClientState::default(),
            lists: DisplayLists::default(),
            memory_error: None,
            vertex_setup: None,
            utility: crate::utility::UtilityState::default(),
            unmodelled: Vec::new(),
            unmodelled_count: 0,
            unmodelled_policy: UnmodelledPolicy::Record,
            unmodelled_caps: Vec::new(),
            attrib_stack: Vec::new(),
            profile: crate::profile::Profile::Exact,
            has_depth: true,
        })
    }

    /// Gives the window a new `width` × `height` framebuffer (all zero colour, depth 1.0),
    /// keeping every GL state, the viewport and scissor box included, as a window system
    /// does when the drawable behind a context changes size. Errors as [`Context::new`].
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), ContextError> {
        if width == 0 || height == 0 {
            return Err(ContextError::ZeroSize { width, height });
        }
        if width > MAX_VIEWPORT_DIM || height > MAX_VIEWPORT_DIM {
            return Err(ContextError::TooLarge { width, height });
        }
        if (width, height) != (self.fb.width(), self.fb.height()) {
            // What was drawn into the old buffer goes with it, the primitives Mesa's
            // buffer still holds included (making a context current flushes them).
            self.draw_pending();
            let (threads, shift) = (self.fb.threads(), self.fb.tile_rows_shift());
            let deferred = self.fb.deferred();
            self.fb = Binned::new(width, height);
            self.fb.set_threads(threads);
            self.fb.set_tile_rows_shift(shift);
            self.fb.set_deferred(deferred);
        }
        Ok(())
    }

    /// Whether the window has a depth buffer (true unless [`Context::set_depth_buffer`]
    /// removed it).
    pub fn has_depth_buffer(&self) -> bool {
        self.has_depth
    }

    /// Gives the window a depth buffer or takes it away. Without one, `GL_DEPTH_BITS` is 0,
    /// the depth test passes every fragment and writes nothing, and clearing depth does
    /// nothing (GL 1.5 section 4.1.5: "if there is no depth buffer, it is as if the depth
    /// test always passes").
    pub fn set_depth_buffer(&mut self, present: bool) {
        self.has_depth = present;
        self.invalidate();
    }

    /// The depth buffer for writing by a window system that hands it to its user
    /// (`OSMesaGetDepthBuffer`), 24-bit values, bottom row first.
    pub fn depth_buffer_mut(&mut self) -> &mut [u32] {
        &mut self.fb.pixels().depth
    }

    /// Framebuffer width.
    pub fn width(&self) -> u32 {
        self.fb.width()
    }

    /// Framebuffer height.
    pub fn height(&self) -> u32 {
        self.fb.height()
    }

    /// The colour buffer, RGBA8, bottom row first (the order `glReadPixels` returns),
    /// with every draw issued so far in it.
    pub fn color_buffer(&mut self) -> &[u8] {
        self.draw_pending();
        &self.fb.framebuffer().color
    }

    /// The depth buffer, 24-bit values, bottom row first, with every draw issued so
    /// far in it.
    pub fn depth_buffer(&mut self) -> &[u32] {
        self.draw_pending();
        &self.fb.framebuffer().depth
    }

    /// Rasterizes every draw issued so far (what `glFinish` does; every accessor of
    /// the pixels does it first).
    pub fn finish_rendering(&mut self) {
        self.draw_pending();
        self.fb.flush();
    }

    /// Whether draws are recorded and not yet rasterized (see [`crate::pipeline::binned`]).
    /// (An ended primitive that Mesa's buffer would still hold for the next to extend is
    /// not a recorded draw yet: every reader draws it first.)
    pub fn rendering_pending(&self) -> bool {
        self.fb.pending()
    }

    /// Whether filled triangles are recorded and rasterized per tile when pixels are
    /// needed (the default), see [`crate::pipeline::binned`].
    pub fn deferred_rendering(&self) -> bool {
        self.fb.deferred()
    }

    /// With `false`, every draw is rasterized at once over the whole framebuffer on the
    /// calling thread (the reference the deferred path is tested against); the bytes
    /// are the same either way.
    pub fn set_deferred_rendering(&mut self, deferred: bool) {
        self.fb.set_deferred(deferred);
    }

    /// Sets the fewest pixels a flush must cover to use the rasterizer threads
    /// ([`crate::pipeline::binned::PARALLEL_MIN_PIXELS`] by default; 0: always).
    pub fn set_parallel_min_pixels(&mut self, pixels: u64) {
        self.fb.set_parallel_min_pixels(pixels);
    }

    /// Rows per rasterizer tile, as a shift (see [`crate::pipeline::binned`]).
    pub fn tile_rows_shift(&self) -> u32 {
        self.fb.tile_rows_shift()
    }

    /// Sets the rows per rasterizer tile to `1 << shift` (at most
    /// [`crate::pipeline::binned::MAX_TILE_ROWS_SHIFT`]); the rendered bytes do not
    /// depend on it.
    pub fn set_tile_rows_shift(&mut self, shift: u32) {
        self.fb.set_tile_rows_shift(shift);
    }

    /// The colour buffer as an image, top row first (as a PNG shows it), with every
    /// draw issued so far in it.
    pub fn to_image(&mut self) -> image::RgbaImage {
        self.draw_pending();
        let fb = self.fb.framebuffer();
        let (w, h) = (fb.width, fb.height);
        let row = w as usize * 4;
        let mut top_down = Vec::with_capacity(fb.color.len());
        for y in (0..h as usize).rev() {
            top_down.extend_from_slice(&fb.color[y * row..(y + 1) * row]);
        }
        image::RgbaImage::from_raw(w, h, top_down).expect("buffer has width*height*4 bytes")
    }

    /// True between `glBegin` and `glEnd`.
    pub fn inside_primitive(&self) -> bool {
        self.begin_mode.is_some()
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

    /// True between `glBegin` and `glEnd`.
    pub fn inside_begin_end_state(&self) -> bool {
        self.begin_mode.is_some()
    }

    /// The first draw that would have read past the end of its client memory, if any.
    pub fn memory_error(&self) -> Option<&MemoryError> {
        self.memory_error.as_ref()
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
        // Mesa validates its state at glBegin, analysing the matrices.
        self.state.analyse_matrices();
        self.begin_mode = Some(mode);
        self.vertices.clear();
        self.imm.begin(mode);
        if mode == GL_LINE_LOOP && self.immediate() {
            // Mesa is compared on a stream whose loops never grow its vertex format
            // (`conformance/src/spec_answer.rs`: the current colour and normal right after
            // glBegin, four-component vertices), since minigl draws a loop whole; the
            // buffer is modelled as holding that format, which the primitives after
            // the loop inherit.
            self.note_attr(Attr::Color as usize, 4);
            self.note_attr(Attr::Normal as usize, 3);
        }
    }

    pub(crate) fn end_impl(&mut self) {
        let Some(mode) = self.begin_mode.take() else {
            self.set_error(GL_INVALID_OPERATION);
            return;
        };
        let line_stipple = self.state.stipple.line_enabled;
        let end = self.imm.end(line_stipple);
        let mut verts = std::mem::take(&mut self.vertices);
        if end.loop_tail {
            // A cut line loop kept every vertex ([`Context::apply_cut`]): it is drawn
            // whole, one loop with one stipple pattern (GL 1.5 sections 2.6.1, 3.4.2).
            self.draw_piece(mode, &verts);
        } else if end.merged && self.pending.is_some() {
            if let Some(p) = self.pending.as_mut() {
                p.verts.extend_from_slice(&verts);
            }
        } else {
            // The piece's vertices become the pending draw; the drawn one's buffer is
            // reused for the next piece.
            let spare = self.draw_pending_into_spare();
            self.pending = Some(PendingDraw {
                mode: end.mode,
                verts: std::mem::replace(&mut verts, spare),
            });
        }
        if end.drawn || !mergeable(end.mode) {
            self.draw_pending();
        }
        self.vertices = verts;
        self.vertices.clear();
    }

    /// Draws the ended primitives Mesa's buffer holds as one draw, if any.
    pub(crate) fn draw_pending(&mut self) {
        self.draw_pending_into_spare();
    }

    /// [`Context::draw_pending`], returning the drawn vertices' buffer, emptied (an
    /// empty one when nothing was pending).
    fn draw_pending_into_spare(&mut self) -> Vec<Vertex> {
        let Some(mut p) = self.pending.take() else {
            return Vec::new();
        };
        if !p.verts.is_empty() {
            self.state.analyse_matrices();
            let ds = self.draw_state();
            pipeline::draw(&mut self.fb, &ds, p.mode, &p.verts);
        }
        p.verts.clear();
        p.verts
    }

    /// Draws one piece of a primitive: one draw of the pipeline, after the ended
    /// primitives before it in the buffer.
    fn draw_piece(&mut self, mode: GLenum, verts: &[Vertex]) {
        self.draw_pending();
        if verts.is_empty() {
            return;
        }
        self.state.analyse_matrices();
        let ds = self.draw_state();
        pipeline::draw(&mut self.fb, &ds, mode, verts);
    }

    /// Draws the open primitive's piece as `cut` says and keeps the vertices it carries.
    /// A line loop is not drawn in pieces: GL 1.5 section 2.6.1 joins each vertex to
    /// the next and the last to the first, and section 3.4.2 runs one stipple pattern
    /// along the loop. Mesa draws each piece of a cut loop as a strip of its own (the
    /// pattern restarts there, and a loop of two vertices cut after its second gets a
    /// third segment); the loop keeps all its vertices until `glEnd` instead.
    fn apply_cut(&mut self, cut: Cut) {
        if self.begin_mode == Some(GL_LINE_LOOP) {
            self.draw_pending();
            return;
        }
        let verts = std::mem::take(&mut self.vertices);
        let end = (cut.start + cut.count).min(verts.len());
        self.draw_piece(cut.mode, &verts[cut.start.min(end)..end]);
        let mut next = verts;
        let keep = cut.carry.indices(next.len());
        for (k, &i) in keep.iter().enumerate() {
            next[k] = next[i];
        }
        next.truncate(keep.len());
        self.vertices = next;
    }

    /// A vertex attribute other than the position was set with `n` components.
    pub(crate) fn note_attr(&mut self, slot: usize, n: u32) {
        if let Some(cut) = self.imm.attr(slot, n, self.vertices.len()) {
            self.apply_cut(cut);
        }
    }

    /// The per-vertex stage for object position `p` with the current colour and normal.
    pub(crate) fn process_vertex(&mut self, p: [f32; 4]) -> Vertex {
        if self.vertex_setup.is_none() {
            self.state.analyse_matrices();
            self.vertex_setup = Some(self.resolve_vertex_setup());
        }
        let setup = self.vertex_setup.as_ref().expect("just resolved");
        setup.process(p, self.state.color, self.state.normal)
    }

    /// `glVertex` with `size` components given: runs the per-vertex stage with the
    /// current colour and normal; a full buffer draws the piece so far.
    pub(crate) fn vertex_impl(&mut self, x: f32, y: f32, z: f32, w: f32, size: u32) {
        if self.begin_mode.is_none() {
            // GL 1.5 section 2.7: a vertex outside Begin/End has undefined effect; minigl,
            // like Mesa, ignores it without an error.
            return;
        }
        let size = if self.begin_mode == Some(GL_LINE_LOOP) && self.immediate() {
            4
        } else {
            size
        };
        let (before, full) = self.imm.vertex(size, self.vertices.len());
        if let Some(cut) = before {
            self.apply_cut(cut);
        }
        let mut v = self.process_vertex([x, y, z, w]);
        v.edge = self.state.edge_flag;
        self.vertices.push(v);
        if full {
            if let Some(cut) = self.imm.full(self.vertices.len()) {
                self.apply_cut(cut);
            }
        }
    }

    /// `glRect` (GL 1.5 section 2.9), issued as Mesa issues it: `glBegin(GL_QUADS)`, the
    /// corners (x1, y1), (x2, y1), (x2, y2), (x1, y2) as `glVertex2f`, `glEnd`.
    pub(crate) fn rect_impl(&mut self, [x1, y1, x2, y2]: [f32; 4]) {
        if self.inside_begin_end() {
            return;
        }
        self.begin_impl(GL_QUADS);
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex_impl(x, y, 0.0, 1.0, 2);
        }
        self.end_impl();
    }
}
