//! The OSMesa backend: `libOSMesa.so.8` rendering into a client-side RGBA buffer.
//!
//! OSMesa has one driver screen per process, created by the first
//! `OSMesaCreateContextExt`; `GALLIUM_DRIVER` and `LP_NUM_THREADS` are read then and
//! fixed for the life of the process.

use crate::env::ScreenEnv;
use crate::{Backend, MesaError, Screen};
use std::ffi::c_void;
use std::sync::{Mutex, OnceLock};

const OSMESA_RGBA: u32 = 0x1908;
const GL_UNSIGNED_BYTE: u32 = 0x1401;
/// OSMesa's maximum framebuffer width and height (`OSMESA_MAX_WIDTH`/`HEIGHT`).
pub(crate) const MAX_SIZE: u32 = 16384;

type CreateContextExt = unsafe extern "C" fn(u32, i32, i32, i32, *mut c_void) -> *mut c_void;
type MakeCurrent = unsafe extern "C" fn(*mut c_void, *mut c_void, u32, i32, i32) -> u8;
type DestroyContext = unsafe extern "C" fn(*mut c_void);
type GetCurrentContext = unsafe extern "C" fn() -> *mut c_void;

struct Lib {
    lib: libloading::Library,
    create_context_ext: CreateContextExt,
    make_current: MakeCurrent,
    destroy_context: DestroyContext,
    get_current_context: GetCurrentContext,
}

static LIB: OnceLock<Result<Lib, MesaError>> = OnceLock::new();

/// The settings of the process's OSMesa screen, once this crate created it.
static SCREEN: Mutex<Option<Screen>> = Mutex::new(None);

fn lib() -> Result<&'static Lib, MesaError> {
    LIB.get_or_init(load_lib).as_ref().map_err(Clone::clone)
}

fn load_lib() -> Result<Lib, MesaError> {
    const NAME: &str = "libOSMesa.so.8";
    // SAFETY: libOSMesa is Mesa's off-screen library; its initializers are safe to run,
    // and the library stays loaded for the life of the process (kept in a static).
    let lib = unsafe { libloading::Library::new(NAME) }.map_err(|e| MesaError::Unavailable {
        what: NAME.into(),
        reason: e.to_string(),
    })?;
    let missing = |name: &str, e: libloading::Error| MesaError::Unavailable {
        what: format!("{NAME}: {name}"),
        reason: e.to_string(),
    };
    // SAFETY: each symbol is looked up by its OSMesa name and typed with its prototype
    // from GL/osmesa.h.
    unsafe {
        let create_context_ext = *lib
            .get::<CreateContextExt>(b"OSMesaCreateContextExt\0")
            .map_err(|e| missing("OSMesaCreateContextExt", e))?;
        let make_current = *lib
            .get::<MakeCurrent>(b"OSMesaMakeCurrent\0")
            .map_err(|e| missing("OSMesaMakeCurrent", e))?;
        let destroy_context = *lib
            .get::<DestroyContext>(b"OSMesaDestroyContext\0")
            .map_err(|e| missing("OSMesaDestroyContext", e))?;
        let get_current_context = *lib
            .get::<GetCurrentContext>(b"OSMesaGetCurrentContext\0")
            .map_err(|e| missing("OSMesaGetCurrentContext", e))?;
        Ok(Lib {
            lib,
            create_context_ext,
            make_current,
            destroy_context,
            get_current_context,
        })
    }
}

/// One OSMesa context with the colour buffer it renders into.
pub(crate) struct OsMesaContext {
    lib: &'static Lib,
    context: *mut c_void,
    /// RGBA8, width × height, bottom row first; OSMesa keeps a pointer to it.
    buffer: Vec<u8>,
    width: i32,
    height: i32,
}

/// Creates a context (made current on this thread) and returns it with its
/// `GL_RENDERER` and `GL_VERSION`.
pub(crate) fn create(
    want: Screen,
    width: u32,
    height: u32,
) -> Result<(OsMesaContext, String, String), MesaError> {
    let lib = lib()?;
    if width > MAX_SIZE || height > MAX_SIZE {
        return Err(MesaError::InvalidSize {
            width,
            height,
            limit: format!("OSMesa allows at most {MAX_SIZE}x{MAX_SIZE}"),
        });
    }
    let mut screen = SCREEN.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(active) = *screen {
        if active != want {
            return Err(MesaError::DriverUnavailable {
                backend: Backend::OsMesa,
                wanted: want.driver,
                wanted_threads: want.threads,
                detail: format!(
                    "OSMesa has one driver screen per process, created by its first context \
                     with {active}; use Backend::Egl (each EGL display has its own screen) or \
                     another process"
                ),
            });
        }
    }
    let bytes = (width as usize) * (height as usize) * 4;
    let mut buffer = Vec::new();
    buffer
        .try_reserve_exact(bytes)
        .map_err(|_| MesaError::OutOfMemory { bytes })?;
    buffer.resize(bytes, 0);
    let context = {
        let _env = screen
            .is_none()
            .then(|| ScreenEnv::set(want.driver, want.threads));
        // SAFETY: OSMESA_RGBA with a 24-bit depth buffer, no stencil or accumulation
        // buffer, no shared context (NULL), as GL/osmesa.h declares the call.
        unsafe { (lib.create_context_ext)(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut()) }
    };
    if context.is_null() {
        return Err(MesaError::OsMesa {
            call: "OSMesaCreateContextExt",
            detail: "returned NULL".into(),
        });
    }
    let mut ctx = OsMesaContext {
        lib,
        context,
        buffer,
        width: width as i32,
        height: height as i32,
    };
    let verified = ctx
        .make_current()
        .and_then(|()| crate::verify(want.driver, &mut |name| ctx.lookup(name)));
    match verified {
        Ok((renderer, version)) => {
            *screen = Some(want);
            Ok((ctx, renderer, version))
        }
        Err(e) => {
            ctx.destroy(true);
            Err(e)
        }
    }
}

impl OsMesaContext {
    /// The GL entry point `name`, exported by libOSMesa itself (NULL for unknown names).
    pub(crate) fn lookup(&self, name: &str) -> Option<*const c_void> {
        let mut symbol = Vec::with_capacity(name.len() + 1);
        symbol.extend_from_slice(name.as_bytes());
        symbol.push(0);
        // SAFETY: the symbol is only read as an address, never called here.
        unsafe { self.lib.lib.get::<*const c_void>(&symbol) }
            .ok()
            .map(|s| *s)
            .filter(|p| !p.is_null())
    }

    /// Makes this context current on this thread (OSMesa rebinds even when it believes
    /// the context is current already, which restores the shared GL dispatch).
    pub(crate) fn make_current(&self) -> Result<(), MesaError> {
        // SAFETY: `context` is live; the buffer holds width × height × 4 bytes, lives as
        // long as the context (it is dropped after OSMesaDestroyContext) and never moves
        // (the Vec is never resized).
        let ok = unsafe {
            (self.lib.make_current)(
                self.context,
                self.buffer.as_ptr() as *mut c_void,
                GL_UNSIGNED_BYTE,
                self.width,
                self.height,
            )
        };
        if ok == 0 {
            Err(MesaError::OsMesa {
                call: "OSMesaMakeCurrent",
                detail: format!("rejected a {}x{} RGBA8 buffer", self.width, self.height),
            })
        } else {
            Ok(())
        }
    }

    /// Releases and destroys the context; returns whether the thread's binding was released.
    pub(crate) fn destroy(&mut self, current: bool) -> bool {
        // SAFETY: plain queries and calls on a live context; OSMesaMakeCurrent(NULL, NULL,
        // 0, 0, 0) releases the current context, as osmesa.c documents.
        unsafe {
            let release = current || (self.lib.get_current_context)() == self.context;
            if release {
                (self.lib.make_current)(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            }
            (self.lib.destroy_context)(self.context);
            release
        }
    }
}
