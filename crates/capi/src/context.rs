//! The contexts a C program creates (through OSMesa or as GLUT windows): a registry of
//! live contexts, one current context per thread, and [`present`], the one place where
//! minigl's framebuffer becomes visible in the user's memory.
//!
//! A context handle given to C is the address of its shared cell; every function taking
//! a handle looks it up in the registry first, so a stale or made-up handle is refused
//! instead of dereferenced. A thread's current context is held by that thread, so
//! destroying a context current on another thread frees it only when that thread lets
//! it go: its calls never touch freed memory.

use crate::buffer::UserBuffer;
use minigl::glt::Recorder;
use minigl::{Context, Gl};
use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

/// What GL calls go to: minigl's context, or that context behind a recorder when
/// `MINIGL_TRACE` is set.
#[derive(Debug)]
pub enum Backend {
    /// Calls go straight to minigl.
    Plain(Context),
    /// Calls are recorded, then go to minigl.
    Traced(Recorder<Context>),
}

impl Backend {
    /// The `Gl` the calls go through.
    pub fn gl(&mut self) -> &mut dyn Gl {
        match self {
            Backend::Plain(c) => c,
            Backend::Traced(r) => r,
        }
    }

    /// minigl's context behind it (calls made on it directly are not recorded).
    pub fn context_mut(&mut self) -> &mut Context {
        match self {
            Backend::Plain(c) => c,
            Backend::Traced(r) => r.inner_mut(),
        }
    }

    /// minigl's context behind it.
    pub fn context(&self) -> &Context {
        match self {
            Backend::Plain(c) => c,
            Backend::Traced(r) => r.inner(),
        }
    }
}

/// The buffers a context was created with (`OSMesaCreateContextExt`'s arguments).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Visual {
    /// `OSMESA_RGBA`, `OSMESA_BGRA`, …
    pub format: u32,
    /// Depth bits asked for (0: no depth buffer).
    pub depth_bits: i32,
    /// Stencil bits asked for.
    pub stencil_bits: i32,
    /// Accumulation bits asked for.
    pub accum_bits: i32,
}

/// One C context: minigl's context (made at the first `OSMesaMakeCurrent`, with the
/// buffer's size) and the window-system state around it.
#[derive(Debug)]
pub struct CContext {
    /// What it was created with.
    pub visual: Visual,
    /// `None` until first made current.
    pub backend: Option<Backend>,
    /// The user's colour buffer (OSMesa), if any.
    pub buffer: Option<UserBuffer>,
    /// `OSMESA_ROW_LENGTH` (0: the buffer's width).
    pub row_length: i32,
    /// `OSMESA_Y_UP` (true: bottom row first).
    pub y_up: bool,
    /// Whether the context's first unmodelled feature was reported.
    pub reported_unmodelled: bool,
    /// The program's vertex array pointers (see `client_memory.rs`).
    pub pointers: crate::client_memory::Pointers,
    /// A one-pixel context on which `glArrayElement` converts its element.
    pub scratch: Option<Box<Context>>,
    /// This context's quadrics mirroring the program's (see `quadrics.rs`): by the
    /// program's quadric, minigl's handle and the settings it was last given.
    pub quadrics: HashMap<usize, (u32, minigl::glu::Quadric)>,
}

impl CContext {
    /// A context not yet made current.
    pub fn new(visual: Visual) -> CContext {
        CContext {
            visual,
            backend: None,
            buffer: None,
            row_length: 0,
            y_up: true,
            reported_unmodelled: false,
            pointers: Default::default(),
            scratch: None,
            quadrics: HashMap::new(),
        }
    }

    /// The `Gl` calls go through, once made current.
    pub fn gl(&mut self) -> Option<&mut dyn Gl> {
        self.backend.as_mut().map(Backend::gl)
    }

    /// minigl's context, once made current.
    pub fn context_mut(&mut self) -> Option<&mut Context> {
        self.backend.as_mut().map(Backend::context_mut)
    }

    /// Makes minigl's context exist with a `width` × `height` framebuffer: created at the
    /// first call (viewport and scissor box the whole window, as Mesa sets them when a
    /// context is first made current), resized after (state kept).
    pub fn bind_size(&mut self, width: u32, height: u32) -> Result<(), minigl::ContextError> {
        match &mut self.backend {
            Some(b) => b.context_mut().resize(width, height),
            None => {
                let mut ctx = Context::new(width, height)?;
                ctx.set_depth_buffer(self.visual.depth_bits > 0);
                self.backend = Some(if crate::trace::enabled() {
                    crate::trace::begin(width, height);
                    Backend::Traced(Recorder::new(ctx))
                } else {
                    Backend::Plain(ctx)
                });
                Ok(())
            }
        }
    }

    /// Writes recorded calls to the trace file (nothing when not tracing).
    pub fn flush_trace(&mut self) {
        if let Some(Backend::Traced(r)) = &mut self.backend {
            crate::trace::write_calls(&r.take_calls());
        }
    }
}

/// A shared, lockable context.
pub type Shared = Arc<Mutex<CContext>>;

fn registry() -> MutexGuard<'static, HashMap<usize, Shared>> {
    static REGISTRY: OnceLock<Mutex<HashMap<usize, Shared>>> = OnceLock::new();
    lock(REGISTRY.get_or_init(Default::default))
}

/// Locks a mutex, also after a panic elsewhere poisoned it (the guarded entry points
/// leave the state consistent enough to go on).
pub fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

thread_local! {
    static CURRENT: RefCell<Option<(usize, Shared)>> = const { RefCell::new(None) };
}

/// Registers a new context and returns its handle (never 0).
pub fn create(cc: CContext) -> usize {
    let shared = Arc::new(Mutex::new(cc));
    let handle = Arc::as_ptr(&shared) as usize;
    registry().insert(handle, shared);
    handle
}

/// The context of `handle`, if it is a live one.
pub fn lookup(handle: usize) -> Option<Shared> {
    registry().get(&handle).cloned()
}

/// Unregisters `handle`; if it is current on this thread, no context is current after.
/// Returns false for an unknown handle.
pub fn destroy(handle: usize) -> bool {
    let removed = registry().remove(&handle).is_some();
    if removed && current_handle() == Some(handle) {
        release_current();
    }
    removed
}

/// The number of live contexts (for leak tests).
pub fn live_contexts() -> usize {
    registry().len()
}

/// Makes `handle`'s context current on this thread (the caller has checked it is live).
pub fn set_current(handle: usize, shared: Shared) {
    flush_current_trace();
    CURRENT.with(|c| *c.borrow_mut() = Some((handle, shared)));
}

/// No context is current on this thread after this.
pub fn release_current() {
    flush_current_trace();
    CURRENT.with(|c| *c.borrow_mut() = None);
}

fn flush_current_trace() {
    with_current(CContext::flush_trace);
}

/// The handle of this thread's current context.
pub fn current_handle() -> Option<usize> {
    CURRENT.with(|c| c.borrow().as_ref().map(|(h, _)| *h))
}

/// Runs `f` on this thread's current context; `None` (and nothing done) without one,
/// as GL calls without a current context do nothing.
pub fn with_current<R>(f: impl FnOnce(&mut CContext) -> R) -> Option<R> {
    // `try_with`: a call from a thread-local destructor at thread exit finds no context.
    CURRENT
        .try_with(|c| {
            let cur = c.try_borrow().ok()?;
            let (_, shared) = cur.as_ref()?;
            let mut cc = lock(shared);
            Some(f(&mut cc))
        })
        .ok()
        .flatten()
}

/// Runs `f` on the current context's `Gl`; `None` without a current context.
pub fn with_gl<R>(f: impl FnOnce(&mut dyn Gl) -> R) -> Option<R> {
    with_current(|cc| {
        let r = cc.gl().map(f);
        cc.flush_trace();
        r
    })
    .flatten()
}

/// The one point where pixels must be visible now: completes minigl's rendering of
/// everything issued so far and, for an OSMesa context, writes the colour buffer into
/// the user's memory in its format. GL makes pixels visible here: `glFlush`,
/// `glFinish`, `OSMesaGetColorBuffer`/`OSMesaGetDepthBuffer`, and a GLUT frame.
/// (Mesa 22.3's OSMesa writes the user's buffer at `glFlush`/`glFinish` only; minigl
/// writes it at those points too.)
pub fn present(cc: &mut CContext) {
    let (Some(backend), Some(buf)) = (&mut cc.backend, &cc.buffer) else {
        return;
    };
    let ctx = backend.context_mut();
    buf.write_from(ctx.color_buffer(), cc.row_length, cc.y_up);
}
