//! minigl-mesa: replays minigl's GL calls on real Mesa, so that minigl's images can be
//! compared with Mesa's pixel by pixel.
//!
//! [`MesaContext`] implements [`minigl::Gl`]: every method calls the driver's own entry
//! point. Two ways to reach Mesa are offered ([`Backend`]): EGL (surfaceless, with a
//! pbuffer) and OSMesa (a client-side buffer); both run the same Gallium drivers and
//! give identical pixels. The driver ([`Driver`]: llvmpipe or softpipe) and llvmpipe's
//! rasterizer thread count are chosen per context with [`MesaOptions`].
//!
//! ```no_run
//! use minigl::gl::*;
//! use minigl::Gl;
//! use minigl_mesa::{MesaContext, MesaOptions};
//!
//! let mut gl = MesaContext::new(MesaOptions::default()).expect("Mesa");
//! gl.clear_color(0.0, 0.0, 1.0, 1.0);
//! gl.clear(GL_COLOR_BUFFER_BIT);
//! let rgba = gl.read_color(); // bottom row first, as glReadPixels returns it
//! assert_eq!(&rgba[..4], &[0, 0, 255, 255]);
//! ```
//!
//! # Drivers and screens
//! Mesa reads `GALLIUM_DRIVER` and `LP_NUM_THREADS` only when it creates a driver
//! screen. This crate sets both for that moment (under a process-wide lock) and puts
//! the previous values back:
//! - OSMesa has one screen per process, made by its first context: every later OSMesa
//!   context gets the same driver and thread count, and asking for others is
//!   [`MesaError::DriverUnavailable`].
//! - EGL has one screen per initialized display. This crate uses two displays (the
//!   surfaceless platform and the device platform on Mesa's software device), so two
//!   settings can be live at once; a display whose contexts are all dropped is
//!   re-initialized (`eglTerminate` + `eglInitialize`) when another setting is asked
//!   for. A third concurrent EGL setting is [`MesaError::DriverUnavailable`].
//!
//! So up to three settings coexist in one process: e.g. llvmpipe with
//! `LP_NUM_THREADS=0` and llvmpipe with the default on the two EGL displays, and
//! softpipe on OSMesa.
//!
//! # Threads
//! A `MesaContext` is not `Send`: it lives on the thread that created it. Several
//! contexts on one thread work; each call makes its own context current when another
//! one was used last (a thread-local comparison, so consecutive calls on one context
//! cost nothing extra). EGL and OSMesa share Mesa's GL dispatch, which this handles too.

#![warn(missing_docs)]

mod client;
mod egl;
mod env;
mod error;
mod float;
pub mod frame;
mod glfns;
mod osmesa;

pub use error::MesaError;
pub use float::{
    quantize, replay_float, FeedbackItem, FeedbackKind, FloatImage, FloatReadout, FloatRender,
    FEEDBACK_CAPACITY,
};

use glfns::GlFns;
use minigl::gl::types::*;
use minigl::gl::{GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT};
use minigl::Gl;
use std::cell::Cell;
use std::ffi::{c_void, CStr};
use std::fmt;
use std::marker::PhantomData;
use std::sync::atomic::{AtomicU64, Ordering};

const GL_RENDERER: GLenum = 0x1F01;
const GL_VERSION: GLenum = 0x1F02;
const GL_PACK_ALIGNMENT: GLenum = 0x0D05;
const GL_PACK_ROW_LENGTH: GLenum = 0x0D02;
const GL_PACK_SKIP_ROWS: GLenum = 0x0D03;
const GL_PACK_SKIP_PIXELS: GLenum = 0x0D04;
const GL_READ_BUFFER: GLenum = 0x0C02;
const GL_FRONT: GLenum = 0x0404;
/// The pack modes `read_color` resets, and GL's initial values of them.
const PACK_NAMES: [GLenum; 4] = [
    GL_PACK_ALIGNMENT,
    GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS,
];
const PACK_DEFAULTS: [GLint; 4] = [4, 0, 0, 0];
const GL_RGBA: GLenum = 0x1908;
const GL_UNSIGNED_BYTE: GLenum = 0x1401;
const GL_UNSIGNED_INT: GLenum = 0x1405;
const GL_DEPTH_COMPONENT: GLenum = 0x1902;
/// Queries whose `glGet*v` result has a driver-dependent length, and the pnames
/// giving that length.
const VARIABLE_LENGTH_GETS: [GLenum; 3] = [
    0x86A2, // GL_NUM_COMPRESSED_TEXTURE_FORMATS
    0x87FE, // GL_NUM_PROGRAM_BINARY_FORMATS
    0x8DF9, // GL_NUM_SHADER_BINARY_FORMATS
];
/// Largest framebuffer side Mesa's software drivers render (`GL_MAX_VIEWPORT_DIMS`).
pub const MAX_SIZE: u32 = osmesa::MAX_SIZE;
/// Largest temporary buffer `read_pixels` allocates to keep Mesa inside bounds.
const READ_PIXELS_CAP: u128 = 1 << 28;

/// The direction of a polygon-stipple transfer (see `MesaContext::stipple_transfer`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum StippleTransfer {
    /// `glPolygonStipple`.
    Unpack,
    /// `glGetPolygonStipple`.
    Pack,
}

/// How the context reaches Mesa.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// `libEGL.so.1`, `EGL_PLATFORM_SURFACELESS_MESA` (or the device platform on Mesa's
    /// software device), a compatibility-profile context and an RGBA8/depth-24 pbuffer.
    Egl,
    /// `libOSMesa.so.8`: `OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL)` over a
    /// client-side RGBA8 buffer.
    OsMesa,
}

/// The Gallium software driver (`GALLIUM_DRIVER`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Driver {
    /// llvmpipe: JIT-compiled, multithreaded, 8 subpixel bits; Mesa's default.
    Llvmpipe,
    /// softpipe: the reference rasterizer, single-threaded, 4 subpixel bits.
    Softpipe,
}

impl Driver {
    /// The value of `GALLIUM_DRIVER`, which `GL_RENDERER` starts with.
    pub fn name(self) -> &'static str {
        match self {
            Driver::Llvmpipe => "llvmpipe",
            Driver::Softpipe => "softpipe",
        }
    }
}

/// What [`MesaContext::new`] creates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MesaOptions {
    /// EGL or OSMesa.
    pub backend: Backend,
    /// llvmpipe or softpipe.
    pub driver: Driver,
    /// Framebuffer width in pixels, 1..=[`MAX_SIZE`].
    pub width: u32,
    /// Framebuffer height in pixels, 1..=[`MAX_SIZE`].
    pub height: u32,
    /// llvmpipe's rasterizer threads (`LP_NUM_THREADS`; 0 rasterizes on the calling
    /// thread). `None` keeps the process environment's value (unset: one per CPU).
    /// Ignored for softpipe.
    pub lp_num_threads: Option<u32>,
}

impl MesaOptions {
    /// Options for `backend` and `driver` at `width` × `height`, default thread count.
    pub fn new(backend: Backend, driver: Driver, width: u32, height: u32) -> MesaOptions {
        MesaOptions {
            backend,
            driver,
            width,
            height,
            lp_num_threads: None,
        }
    }
}

impl Default for MesaOptions {
    /// EGL, llvmpipe, 256 × 256 (the `.glt` default size), default thread count.
    fn default() -> MesaOptions {
        MesaOptions::new(Backend::Egl, Driver::Llvmpipe, 256, 256)
    }
}

/// The settings Mesa fixes when it creates a driver screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Screen {
    pub(crate) driver: Driver,
    pub(crate) threads: Option<u32>,
}

impl fmt::Display for Screen {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.driver.name())?;
        match self.threads {
            Some(n) => write!(f, " LP_NUM_THREADS={n}"),
            None if self.driver == Driver::Llvmpipe => f.write_str(" default threads"),
            None => Ok(()),
        }
    }
}

enum Native {
    Egl(egl::EglContext),
    OsMesa(osmesa::OsMesaContext),
}

impl Native {
    fn lookup(&self, name: &str) -> Option<*const c_void> {
        match self {
            Native::Egl(c) => c.lookup(name),
            Native::OsMesa(c) => c.lookup(name),
        }
    }

    fn make_current(&self) -> Result<(), MesaError> {
        match self {
            Native::Egl(c) => c.make_current(),
            Native::OsMesa(c) => c.make_current(),
        }
    }

    fn destroy(&mut self, current: bool) -> bool {
        match self {
            Native::Egl(c) => c.destroy(current),
            Native::OsMesa(c) => c.destroy(current),
        }
    }
}

thread_local! {
    /// Id of the context this crate made current on this thread last (0: none).
    static CURRENT: Cell<u64> = const { Cell::new(0) };
}

fn current_id() -> u64 {
    CURRENT.try_with(Cell::get).unwrap_or(0)
}

fn set_current_id(id: u64) {
    let _ = CURRENT.try_with(|c| c.set(id));
}

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

type GetString = unsafe extern "C" fn(GLenum) -> *const u8;
type PixelStorei = unsafe extern "C" fn(GLenum, GLint);

/// Reads `GL_RENDERER` and `GL_VERSION` of the current context and checks that they
/// come from a compatibility context of the wanted driver. `eglGetProcAddress`
/// returns a dispatch stub for any name, so this is what proves the entry points
/// reach a driver.
pub(crate) fn verify(
    want: Driver,
    lookup: &mut dyn FnMut(&'static str) -> Option<*const c_void>,
) -> Result<(String, String), MesaError> {
    let address =
        lookup("glGetString")
            .filter(|p| !p.is_null())
            .ok_or(MesaError::MissingEntryPoint {
                name: "glGetString",
            })?;
    // SAFETY: the address is the driver's glGetString, whose C prototype is GetString.
    let get_string = unsafe { std::mem::transmute::<*const c_void, GetString>(address) };
    let read = |name: GLenum| {
        // SAFETY: a context is current on this thread; glGetString returns NULL or a
        // NUL-terminated static string.
        unsafe {
            let s = get_string(name);
            (!s.is_null()).then(|| CStr::from_ptr(s.cast()).to_string_lossy().into_owned())
        }
    };
    let (Some(renderer), Some(version)) = (read(GL_RENDERER), read(GL_VERSION)) else {
        return Err(MesaError::BadContext {
            detail: "glGetString(GL_RENDERER/GL_VERSION) returned NULL".into(),
        });
    };
    if version.contains("Core Profile") {
        return Err(MesaError::BadContext {
            detail: format!("got a core-profile context ({version}), which rejects glBegin"),
        });
    }
    if !renderer.starts_with(want.name()) {
        return Err(MesaError::WrongDriver {
            wanted: want,
            renderer,
        });
    }
    Ok((renderer, version))
}

/// A Mesa GL context with its own RGBA8 + 24-bit depth framebuffer; implements
/// [`minigl::Gl`].
pub struct MesaContext {
    id: u64,
    native: Native,
    fns: GlFns,
    pixel_storei: PixelStorei,
    /// Mesa's client state mirrored (`client.rs`); it keeps the arrays' blocks alive.
    mirror: minigl::Context,
    /// The block last passed for each array, kept alive too.
    last_blocks: [minigl::gl::ClientMemory; client::SLOTS],
    /// An error of a call refused before it reached Mesa, returned by `glGetError` first.
    pending_error: GLenum,
    memory_error: Option<String>,
    options: MesaOptions,
    renderer: String,
    version: String,
    /// Minimum length of the buffer an `out` array is passed through.
    out_min: usize,
    /// Set when making the context current failed; calls are ignored from then on.
    failure: Option<MesaError>,
    /// GLU's and GLUT's state for the `glu_*`/`glut_*` calls.
    utility: minigl::utility::UtilityState,
    _not_send: PhantomData<*mut ()>,
}

impl fmt::Debug for MesaContext {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MesaContext")
            .field("options", &self.options)
            .field("renderer", &self.renderer)
            .field("version", &self.version)
            .finish_non_exhaustive()
    }
}

impl MesaContext {
    /// Creates a context and makes it current on this thread.
    ///
    /// Errors: [`MesaError::Unavailable`] when Mesa cannot be loaded at all,
    /// [`MesaError::DriverUnavailable`] when the driver or thread count cannot be had
    /// in this process any more (see the crate docs), [`MesaError::InvalidSize`], and
    /// the EGL/OSMesa failures, each naming the call.
    pub fn new(options: MesaOptions) -> Result<MesaContext, MesaError> {
        let MesaOptions { width, height, .. } = options;
        if width == 0 || height == 0 || width > MAX_SIZE || height > MAX_SIZE {
            return Err(MesaError::InvalidSize {
                width,
                height,
                limit: format!("each side must be 1..={MAX_SIZE}"),
            });
        }
        let mut options = options;
        if options.driver == Driver::Softpipe {
            options.lp_num_threads = None;
        }
        let want = Screen {
            driver: options.driver,
            threads: options.lp_num_threads,
        };
        // Whatever this thread had current is displaced by the new context.
        set_current_id(0);
        let (mut native, renderer, version) = match options.backend {
            Backend::Egl => {
                let mut c = egl::create(want, width, height)?;
                match verify(want.driver, &mut |name| c.lookup(name)) {
                    Ok((r, v)) => (Native::Egl(c), r, v),
                    Err(e) => {
                        c.destroy(true);
                        return Err(e);
                    }
                }
            }
            Backend::OsMesa => {
                let (c, r, v) = osmesa::create(want, width, height)?;
                (Native::OsMesa(c), r, v)
            }
        };
        let loaded = GlFns::load(&mut |name| native.lookup(name)).and_then(|fns| {
            let address = native
                .lookup("glPixelStorei")
                .ok_or(MesaError::MissingEntryPoint {
                    name: "glPixelStorei",
                })?;
            // SAFETY: the driver's glPixelStorei, whose C prototype is PixelStorei.
            let pixel_storei =
                unsafe { std::mem::transmute::<*const c_void, PixelStorei>(address) };
            Ok((fns, pixel_storei))
        });
        let (fns, pixel_storei) = match loaded {
            Ok(f) => f,
            Err(e) => {
                native.destroy(true);
                return Err(e);
            }
        };
        let id = NEXT_ID.fetch_add(1, Ordering::Relaxed);
        set_current_id(id);
        let mut ctx = MesaContext {
            id,
            native,
            fns,
            pixel_storei,
            mirror: minigl::Context::new(1, 1).expect("a 1x1 context"),
            last_blocks: Default::default(),
            pending_error: 0,
            memory_error: None,
            options,
            renderer,
            version,
            out_min: glfns::PAD,
            failure: None,
            utility: minigl::utility::UtilityState::default(),
            _not_send: PhantomData,
        };
        let mut longest = glfns::PAD;
        for pname in VARIABLE_LENGTH_GETS {
            let mut n = [0];
            ctx.get_integerv(pname, &mut n);
            longest = longest.max(usize::try_from(n[0]).unwrap_or(0));
        }
        // A pname the driver does not know raised GL_INVALID_ENUM: start clean.
        for _ in 0..VARIABLE_LENGTH_GETS.len() + 1 {
            if ctx.get_error() == 0 {
                break;
            }
        }
        ctx.out_min = longest;
        // Start from the `.glt` format's initial buffers, colour all 0 and depth 1.0,
        // as minigl does: an EGL pbuffer's contents are undefined until drawn (EGL 1.5
        // section 3.5.2) and llvmpipe leaves them so. With the initial clear colour
        // (0, 0, 0, 0) and clear depth 1.0 of a new context, one clear gives exactly
        // these buffers and changes no GL state.
        ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        ctx.status()?;
        Ok(ctx)
    }

    /// The options the context was created with (`lp_num_threads` is `None` for softpipe).
    pub fn options(&self) -> MesaOptions {
        self.options
    }

    /// Framebuffer width.
    pub fn width(&self) -> u32 {
        self.options.width
    }

    /// Framebuffer height.
    pub fn height(&self) -> u32 {
        self.options.height
    }

    /// `GL_RENDERER`, e.g. `llvmpipe (LLVM 15.0.6, 256 bits)` or `softpipe`.
    pub fn renderer(&self) -> String {
        self.renderer.clone()
    }

    /// `GL_VERSION`, e.g. `4.5 (Compatibility Profile) Mesa 22.3.6`.
    pub fn version(&self) -> String {
        self.version.clone()
    }

    /// Where the context lives: the EGL platform of its display, or `OSMesa`.
    pub fn platform(&self) -> &'static str {
        match &self.native {
            Native::Egl(c) => c.platform(),
            Native::OsMesa(_) => "OSMesa",
        }
    }

    /// `Err` once making the context current has failed (GL calls are then ignored
    /// and reads return zeros).
    pub fn status(&self) -> Result<(), MesaError> {
        match &self.failure {
            Some(e) => Err(e.clone()),
            None => Ok(()),
        }
    }

    /// Makes this context current on this thread unless this crate made it current
    /// last. False when that fails (see [`MesaContext::status`]).
    pub(crate) fn ensure_current(&mut self) -> bool {
        if self.failure.is_some() {
            return false;
        }
        if current_id() == self.id {
            return true;
        }
        match self.native.make_current() {
            Ok(()) => {
                set_current_id(self.id);
                true
            }
            Err(e) => {
                set_current_id(0);
                self.failure = Some(e);
                false
            }
        }
    }

    /// The colour buffer, RGBA8, bottom row first (glReadPixels order),
    /// width × height × 4 bytes; `glFinish` then `glReadPixels(GL_RGBA,
    /// GL_UNSIGNED_BYTE)` with `GL_PACK_ALIGNMENT` 4.
    pub fn read_color(&mut self) -> Vec<u8> {
        let (w, h) = (self.options.width as usize, self.options.height as usize);
        let mut pixels = vec![0u8; w * h * 4];
        self.read_framebuffer(GL_RGBA, GL_UNSIGNED_BYTE, &mut pixels, true);
        pixels
    }

    /// The depth buffer as 24-bit integers (0 ..= 0xFFFFFF), bottom row first:
    /// `glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)` shifted right by 8.
    pub fn read_depth(&mut self) -> Vec<u32> {
        let (w, h) = (self.options.width as usize, self.options.height as usize);
        let mut bytes = vec![0u8; w * h * 4];
        self.read_framebuffer(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &mut bytes, true);
        bytes
            .chunks_exact(4)
            .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) >> 8)
            .collect()
    }

    /// `glReadPixels` of the whole framebuffer with GL's initial pack modes, from the
    /// front buffer when `front` (a window-system buffer's only one; a framebuffer
    /// object reads its colour attachment).
    pub(crate) fn read_framebuffer(
        &mut self,
        format: GLenum,
        ty: GLenum,
        out: &mut [u8],
        front: bool,
    ) {
        if !self.ensure_current() {
            return;
        }
        // Read with GL's initial pack modes and the front buffer (the only one), then
        // give the program its own back: a stream may have changed them.
        let saved = PACK_NAMES.map(|p| {
            let mut v = [0];
            self.get_integerv(p, &mut v);
            v[0]
        });
        let mut read_buffer = [0];
        self.get_integerv(GL_READ_BUFFER, &mut read_buffer);
        for (p, v) in PACK_NAMES.iter().zip(PACK_DEFAULTS) {
            // SAFETY: the driver's glPixelStorei, called with a valid pname and value
            // while the context is current.
            unsafe { (self.pixel_storei)(*p, v) };
        }
        if front {
            self.read_buffer(GL_FRONT);
        }
        self.finish();
        let (w, h) = (
            self.options.width as GLsizei,
            self.options.height as GLsizei,
        );
        self.read_pixels_guarded(0, 0, w, h, format, ty, out);
        for (p, v) in PACK_NAMES.iter().zip(saved) {
            // SAFETY: as above, with the values the driver reported.
            unsafe { (self.pixel_storei)(*p, v) };
        }
        if front {
            self.read_buffer(read_buffer[0] as GLenum);
        }
    }

    /// `glGetString`: the driver's string, `None` for NULL.
    pub(crate) fn get_string_guarded(&mut self, name: GLenum) -> Option<String> {
        if !self.ensure_current() {
            return None;
        }
        let entry = self.fns.get_string?;
        // SAFETY: the driver's glGetString with the context current; it returns NULL or
        // a NUL-terminated string that stays valid at least until the next GL call.
        unsafe {
            let p = entry(name);
            (!p.is_null()).then(|| CStr::from_ptr(p.cast()).to_string_lossy().into_owned())
        }
    }

    /// `glPolygonStipple` (`Unpack`, from `mask`) or `glGetPolygonStipple` (`Pack`, into
    /// `mask`) through a buffer as large as the driver's pixel-store modes make the
    /// 32×32 bitmap, so that Mesa never reads or writes beyond client memory; the first
    /// 128 bytes are `mask`'s.
    pub(crate) fn stipple_transfer(&mut self, dir: StippleTransfer, mask: &mut [GLubyte; 128]) {
        if !self.ensure_current() {
            return;
        }
        let base: GLenum = match dir {
            StippleTransfer::Unpack => 0x0CF2, // GL_UNPACK_ROW_LENGTH
            StippleTransfer::Pack => 0x0D02,   // GL_PACK_ROW_LENGTH
        };
        // Row length, skipped rows, skipped pixels, alignment.
        let [row_length, skip_rows, skip_pixels, alignment] = [0, 1, 2, 3].map(|k| {
            let mut v = [0];
            self.get_integerv(base + k, &mut v);
            v[0].max(0) as u128
        });
        let row_bits = if row_length > 0 { row_length } else { 32 };
        let stride = row_bits.div_ceil(8).div_ceil(alignment.max(1)) * alignment.max(1);
        let extent = (skip_rows + 32) * stride + skip_pixels / 8 + 5;
        if extent > READ_PIXELS_CAP {
            // No client buffer of that size exists; Mesa would read or write beyond it.
            return;
        }
        let mut buffer = vec![0u8; (extent as usize).max(mask.len())];
        buffer[..mask.len()].copy_from_slice(mask);
        match dir {
            StippleTransfer::Unpack => {
                if let Some(entry) = self.fns.polygon_stipple {
                    // SAFETY: the driver's glPolygonStipple, with the context current,
                    // reading at most `extent` bytes of `buffer` under its unpack modes.
                    unsafe { entry(buffer.as_ptr()) };
                }
            }
            StippleTransfer::Pack => {
                if let Some(entry) = self.fns.get_polygon_stipple {
                    // SAFETY: as above, writing at most `extent` bytes.
                    unsafe { entry(buffer.as_mut_ptr()) };
                    mask.copy_from_slice(&buffer[..128]);
                }
            }
        }
    }

    /// The bytes `glReadPixels(…, width, height, GL_RGBA, GL_UNSIGNED_BYTE, …)` writes
    /// under the driver's pack modes.
    pub(crate) fn pack_read_len(&mut self, width: GLsizei, height: GLsizei) -> usize {
        let [row_length, skip_pixels, skip_rows] = self.pack_layout();
        let mut alignment = [4];
        self.get_integerv(GL_PACK_ALIGNMENT, &mut alignment);
        let pack = minigl::api::state::PixelStore {
            row_length,
            skip_pixels,
            skip_rows,
            alignment: alignment[0],
            ..Default::default()
        };
        minigl::api::pixels::read_pixels_len(&pack, width, height).unwrap_or(usize::MAX)
    }

    /// The pack modes that move `glReadPixels`' output (row length, skipped pixels and
    /// rows), as the driver holds them.
    pub(crate) fn pack_layout(&mut self) -> [GLint; 3] {
        [GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS].map(|p| {
            let mut v = [0];
            self.get_integerv(p, &mut v);
            v[0].max(0)
        })
    }

    /// `glReadPixels` into a buffer large enough for whatever Mesa may write, whatever
    /// the length of `pixels` (the first `pixels.len()` bytes are copied back).
    #[allow(clippy::too_many_arguments)]
    fn read_pixels_guarded(
        &mut self,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        ty: GLenum,
        pixels: &mut [GLubyte],
    ) {
        if !self.ensure_current() {
            return;
        }
        let Some(entry) = self.fns.read_pixels else {
            return;
        };
        let pack = self.pack_layout();
        let extent = read_pixels_extent(
            x,
            y,
            width,
            height,
            format,
            ty,
            pack,
            self.options.width,
            self.options.height,
        );
        match extent {
            Some(n) if n <= pixels.len() as u128 && !pixels.is_empty() => {
                // SAFETY: Mesa writes at most `n` bytes from the pointer (rows of
                // `width` pixels at the largest alignment, clipped to the window), and
                // `pixels` holds at least that many.
                unsafe { entry(x, y, width, height, format, ty, pixels.as_mut_ptr()) }
            }
            Some(n) => {
                let n = (n as usize).max(glfns::PAD);
                let mut buffer = vec![0u8; n.max(pixels.len())];
                buffer[..pixels.len()].copy_from_slice(pixels);
                // SAFETY: as above, with a buffer of at least `n` bytes.
                unsafe { entry(x, y, width, height, format, ty, buffer.as_mut_ptr()) };
                pixels.copy_from_slice(&buffer[..pixels.len()]);
            }
            None => {
                // Too large to back with memory: let Mesa validate the arguments (it
                // checks format and type before it looks at the size) and write nothing.
                let mut buffer = [0u8; glfns::PAD];
                // SAFETY: a zero-sized read writes no pixels.
                unsafe { entry(x, y, 0, 0, format, ty, buffer.as_mut_ptr()) };
            }
        }
    }
}

/// Replays a `.glt` stream on a new Mesa context of the stream's size (the width and
/// height of `options` are replaced by the stream's `@size`); returns the context,
/// whose [`MesaContext::read_color`] is the result, and the query lines, formatted
/// as minigl's replayer formats them.
pub fn replay(
    stream: &minigl::glt::Stream,
    options: MesaOptions,
) -> Result<(MesaContext, Vec<String>), MesaError> {
    let mut ctx = MesaContext::new(MesaOptions {
        width: stream.width,
        height: stream.height,
        ..options
    })?;
    let mut lines = Vec::new();
    for call in &stream.calls {
        lines.extend(minigl::glt::replay_call(call, &mut ctx));
        if let Some(detail) = ctx.memory_error() {
            return Err(MesaError::ClientMemory {
                line: call.line,
                detail: detail.to_string(),
            });
        }
    }
    ctx.status()?;
    Ok((ctx, lines))
}

/// Bytes per pixel `glReadPixels` writes for `format`/`ty` (an upper bound for
/// combinations it does not know).
fn bytes_per_pixel(format: GLenum, ty: GLenum) -> u128 {
    let components = match format {
        0x1900..=0x1906 | 0x1909 | 0x8D94..=0x8D97 => 1, // index, stencil, depth, R/G/B/A, luminance, *_INTEGER
        0x190A | 0x8227 | 0x8228 | 0x84F9 => 2, // luminance-alpha, RG, RG_INTEGER, depth-stencil
        0x1907 | 0x80E0 | 0x8D98 => 3,          // RGB, BGR, RGB_INTEGER
        _ => 4,
    };
    match ty {
        0x1400 | 0x1401 => components,              // BYTE, UNSIGNED_BYTE
        0x1402 | 0x1403 | 0x140B => 2 * components, // SHORT, UNSIGNED_SHORT, HALF_FLOAT
        0x1404..=0x1406 => 4 * components,          // INT, UNSIGNED_INT, FLOAT
        0x8032 | 0x8362 => 1,                       // 3_3_2, 2_3_3_REV
        0x8033 | 0x8034 | 0x8363..=0x8366 => 2,     // 16-bit packed
        0x8035 | 0x8036 | 0x8367 | 0x8368 | 0x84FA | 0x8C3B | 0x8C3E => 4, // 32-bit packed
        0x8DAD => 8,                                // FLOAT_32_UNSIGNED_INT_24_8_REV
        _ => 16,
    }
}

/// One past the last byte `glReadPixels(x, y, width, height, format, ty)` can write
/// into client memory for a `fb_width` × `fb_height` window, with the pack row length,
/// skipped pixels and skipped rows `pack` and the largest pack alignment (8); `None`
/// when even the part inside the window needs more than [`READ_PIXELS_CAP`] bytes.
#[allow(clippy::too_many_arguments)]
fn read_pixels_extent(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pack: [GLint; 3],
    fb_width: u32,
    fb_height: u32,
) -> Option<u128> {
    if width <= 0 || height <= 0 {
        return Some(0);
    }
    let bpp = bytes_per_pixel(format, ty);
    let (w, h) = (width as u128, height as u128);
    let [row_length, skip_pixels, skip_rows] = pack.map(|v| v.max(0) as u128);
    let row_pixels = if row_length > 0 { row_length } else { w };
    let stride = (row_pixels * bpp).div_ceil(8) * 8;
    let start = skip_rows * stride + skip_pixels * bpp;
    let full = start + (h - 1) * stride + w * bpp;
    if full <= READ_PIXELS_CAP {
        return Some(full);
    }
    // Mesa clips the rectangle to the window and writes only the pixels inside it,
    // each at its place in the full-size layout.
    let (x, y) = (i64::from(x), i64::from(y));
    let x0 = x.max(0);
    let y0 = y.max(0);
    let x1 = (x + i64::from(width)).min(i64::from(fb_width));
    let y1 = (y + i64::from(height)).min(i64::from(fb_height));
    if x1 <= x0 || y1 <= y0 {
        return Some(0);
    }
    let last_row = (y1 - 1 - y) as u128;
    let row_end = (x1 - x) as u128 * bpp;
    let clipped = start + last_row * stride + row_end;
    (clipped <= READ_PIXELS_CAP).then_some(clipped)
}

impl Drop for MesaContext {
    fn drop(&mut self) {
        let current = current_id() == self.id;
        let released = self.native.destroy(current);
        if current || released {
            set_current_id(0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn read_pixels_extent_covers_rows_and_alignment() {
        // 3 RGB pixels = 9 bytes, padded to 16 per row at alignment 8; last row unpadded.
        assert_eq!(
            read_pixels_extent(0, 0, 3, 2, 0x1907, 0x1401, [0; 3], 4, 4),
            Some(16 + 9)
        );
        assert_eq!(
            read_pixels_extent(0, 0, 0, 5, GL_RGBA, GL_UNSIGNED_BYTE, [0; 3], 4, 4),
            Some(0)
        );
        assert_eq!(
            read_pixels_extent(0, 0, -1, 5, GL_RGBA, GL_UNSIGNED_BYTE, [0; 3], 4, 4),
            Some(0)
        );
        // Row length 5 and one skipped row: the second row starts at 24, after 8.
        assert_eq!(
            read_pixels_extent(0, 0, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, [5, 0, 1], 4, 4),
            Some(24 + 24 + 4)
        );
        // Unknown format and type: 16 bytes a pixel.
        assert_eq!(read_pixels_extent(0, 0, 2, 1, 0, 0, [0; 3], 4, 4), Some(32));
    }

    #[test]
    fn huge_read_pixels_is_clipped_to_the_window() {
        let (w, h) = (1 << 30, 1 << 30);
        let n = read_pixels_extent(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, [0; 3], 4, 4);
        assert_eq!(n, None, "4 rows of a 4 GiB stride do not fit the cap");
        let n = read_pixels_extent(0, 0, 1 << 27, 1, GL_RGBA, GL_UNSIGNED_BYTE, [0; 3], 4, 4);
        assert_eq!(n, Some(16), "one row: only the 4 pixels inside the window");
        let n = read_pixels_extent(
            8,
            0,
            1 << 26,
            1 << 26,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            [0; 3],
            4,
            4,
        );
        assert_eq!(n, Some(0), "starts right of the window");
    }
}
