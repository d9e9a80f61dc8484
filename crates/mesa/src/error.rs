//! The error type of every fallible operation of this crate.

use crate::{Backend, Driver};
use std::fmt;

/// Why a [`MesaContext`](crate::MesaContext) could not be created or used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MesaError {
    /// Mesa is not installed or cannot be initialized on this machine (a library is
    /// missing, or EGL has no usable display). Tests skip on this error unless `CI=true`.
    Unavailable {
        /// What was tried, e.g. `libOSMesa.so.8` or `eglInitialize`.
        what: String,
        /// The loader's or EGL's reason.
        reason: String,
    },
    /// An EGL call failed.
    Egl {
        /// The EGL function, e.g. `eglCreatePbufferSurface`.
        call: &'static str,
        /// The EGL error, e.g. `EGL_BAD_MATCH`.
        error: String,
    },
    /// An OSMesa call failed.
    OsMesa {
        /// The OSMesa function, e.g. `OSMesaCreateContextExt`.
        call: &'static str,
        /// What went wrong.
        detail: String,
    },
    /// No EGL config has exactly 8 bits of red, green, blue and alpha, a 24-bit depth
    /// buffer, no multisampling and pbuffer support for OpenGL.
    NoMatchingConfig {
        /// The configs EGL offered, for diagnosis.
        offered: String,
    },
    /// The framebuffer size is zero or larger than Mesa allows.
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The limit that was exceeded.
        limit: String,
    },
    /// The requested driver (or `LP_NUM_THREADS` value) cannot be honoured in this
    /// process, because Mesa reads both only when it creates a driver screen and the
    /// screens this backend can have are already in use with other settings.
    DriverUnavailable {
        /// The backend that was asked.
        backend: Backend,
        /// The driver that was asked for.
        wanted: Driver,
        /// The `LP_NUM_THREADS` that was asked for (`None`: the environment's).
        wanted_threads: Option<u32>,
        /// What is in use and what to do instead.
        detail: String,
    },
    /// The context Mesa created does not run the requested driver (its `GL_RENDERER`
    /// names another), e.g. because something else in the process created the OSMesa
    /// screen first.
    WrongDriver {
        /// The driver that was asked for.
        wanted: Driver,
        /// `GL_RENDERER` of the context Mesa created.
        renderer: String,
    },
    /// A GL entry point could not be found.
    MissingEntryPoint {
        /// The C name of the function.
        name: &'static str,
    },
    /// The context does not behave as a GL context (e.g. `glGetString(GL_VERSION)`
    /// returned NULL, so the entry points do not reach a driver).
    BadContext {
        /// What was observed.
        detail: String,
    },
    /// Making the context current failed; GL calls on it are ignored from then on.
    MakeCurrent {
        /// The backend's reason.
        detail: String,
    },
    /// The stream was not passed to Mesa: the driver is known to crash the process on
    /// it (a Mesa bug; the stream line of the draw that would trigger it).
    DriverCrash {
        /// The driver that crashes.
        driver: Driver,
        /// The stream line of the draw.
        line: usize,
        /// What Mesa does there.
        detail: String,
    },
    /// A stream's call would have made Mesa read past the end of its client memory
    /// (a vertex array block, the indices or the list names); it was not passed to Mesa.
    ClientMemory {
        /// The stream line of the call.
        line: usize,
        /// What it would have read.
        detail: String,
    },
    /// A stream cannot be replayed into the float framebuffer in the frame of Mesa's
    /// window-system buffers ([`crate::frame`]): a call whose effect the rewrite does not
    /// carry over.
    Unflippable {
        /// The stream line of the call.
        line: usize,
        /// The stream column of the call.
        col: usize,
        /// The call's name.
        call: &'static str,
        /// Why it cannot be carried over.
        reason: String,
    },
    /// The float framebuffer object could not be made, or feedback mode failed.
    FloatTarget {
        /// What went wrong.
        detail: String,
    },
    /// The client-side colour buffer could not be allocated.
    OutOfMemory {
        /// Bytes requested.
        bytes: usize,
    },
}

impl MesaError {
    /// True when Mesa itself is missing or unusable on this machine (as opposed to a
    /// request this crate or Mesa rejected): callers may skip Mesa comparisons then.
    pub fn is_unavailable(&self) -> bool {
        matches!(self, MesaError::Unavailable { .. })
    }
}

impl fmt::Display for MesaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MesaError::Unavailable { what, reason } => {
                write!(f, "Mesa is not available: {what}: {reason}")
            }
            MesaError::Egl { call, error } => write!(f, "{call} failed: {error}"),
            MesaError::OsMesa { call, detail } => write!(f, "{call} failed: {detail}"),
            MesaError::NoMatchingConfig { offered } => write!(
                f,
                "no EGL config with exactly R8 G8 B8 A8, depth 24, no multisampling and \
                 OpenGL pbuffer support (offered: {offered})"
            ),
            MesaError::InvalidSize {
                width,
                height,
                limit,
            } => write!(
                f,
                "framebuffer size {width}x{height} is not allowed: {limit}"
            ),
            MesaError::DriverUnavailable {
                backend,
                wanted,
                wanted_threads,
                detail,
            } => {
                write!(
                    f,
                    "cannot create an {backend:?} context with {}",
                    wanted.name()
                )?;
                if let Some(n) = wanted_threads {
                    write!(f, " and LP_NUM_THREADS={n}")?;
                }
                write!(f, " in this process: {detail}")
            }
            MesaError::WrongDriver { wanted, renderer } => write!(
                f,
                "asked Mesa for {} but the context runs \"{renderer}\"",
                wanted.name()
            ),
            MesaError::MissingEntryPoint { name } => {
                write!(f, "Mesa does not export the GL entry point {name}")
            }
            MesaError::BadContext { detail } => write!(f, "the Mesa context is unusable: {detail}"),
            MesaError::MakeCurrent { detail } => {
                write!(f, "could not make the Mesa context current: {detail}")
            }
            MesaError::DriverCrash {
                driver,
                line,
                detail,
            } => write!(
                f,
                "line {line}: not drawn on Mesa {}, which crashes there: {detail}",
                driver.name()
            ),
            MesaError::ClientMemory { line, detail } => write!(f, "line {line}: {detail}"),
            MesaError::Unflippable {
                line,
                col,
                call,
                reason,
            } => write!(f, "{line}:{col}: {call}: {reason}"),
            MesaError::FloatTarget { detail } => write!(f, "float framebuffer: {detail}"),
            MesaError::OutOfMemory { bytes } => {
                write!(f, "could not allocate {bytes} bytes for the colour buffer")
            }
        }
    }
}

impl std::error::Error for MesaError {}
