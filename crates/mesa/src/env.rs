//! `GALLIUM_DRIVER` and `LP_NUM_THREADS` around the creation of a Mesa driver screen.
//!
//! Mesa reads both variables with `getenv` exactly when it creates a screen: at
//! `eglInitialize` for an EGL display, at the first `OSMesaCreateContextExt` of the
//! process for OSMesa. This module sets them for that moment only, under one
//! process-wide lock, and puts the previous values back afterwards.

use crate::Driver;
use std::ffi::OsString;
use std::sync::{Mutex, MutexGuard};

/// Serializes every screen creation of this crate (and so every change of the variables).
static ENV_LOCK: Mutex<()> = Mutex::new(());

/// Holds the environment as a screen creation needs it; restores it when dropped.
pub(crate) struct ScreenEnv {
    saved: Vec<(&'static str, Option<OsString>)>,
    _lock: MutexGuard<'static, ()>,
}

impl ScreenEnv {
    /// Sets `GALLIUM_DRIVER` to the driver and, when `threads` is given, `LP_NUM_THREADS`.
    ///
    /// `None` leaves `LP_NUM_THREADS` as the process environment has it (unset: Mesa
    /// starts one rasterizer thread per CPU).
    pub(crate) fn set(driver: Driver, threads: Option<u32>) -> ScreenEnv {
        let lock = ENV_LOCK
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        let mut saved = Vec::new();
        saved.push(("GALLIUM_DRIVER", std::env::var_os("GALLIUM_DRIVER")));
        std::env::set_var("GALLIUM_DRIVER", driver.name());
        if let Some(n) = threads {
            saved.push(("LP_NUM_THREADS", std::env::var_os("LP_NUM_THREADS")));
            std::env::set_var("LP_NUM_THREADS", n.to_string());
        }
        ScreenEnv { saved, _lock: lock }
    }
}

impl Drop for ScreenEnv {
    fn drop(&mut self) {
        for (name, value) in self.saved.drain(..) {
            match value {
                Some(v) => std::env::set_var(name, v),
                None => std::env::remove_var(name),
            }
        }
    }
}
