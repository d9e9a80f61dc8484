//! No panic crosses the C boundary: every exported function runs its body through
//! [`guard`], which turns a panic into a message on stderr and the function's default
//! return value (and `GL_OUT_OF_MEMORY` on the current context, GL's error for "the
//! state of the GL is undefined" after a failure inside a command, GL 1.5 section 2.5).

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};

static CAUGHT: AtomicUsize = AtomicUsize::new(0);

/// How many panics the entry points have caught (for fuzzing: any is a bug found).
pub fn panics_caught() -> usize {
    CAUGHT.load(Ordering::Relaxed)
}

/// Runs `f`; on a panic, reports it as an error of `function` and returns `default`.
pub fn guard<R>(function: &str, default: R, f: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            CAUGHT.fetch_add(1, Ordering::Relaxed);
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            crate::warn!("minigl: internal error in {function}: {what}");
            crate::context::with_current(|cc| {
                if let Some(ctx) = cc.context_mut() {
                    ctx.report_error(minigl::GlError::OutOfMemory);
                }
            });
            default
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_the_default() {
        let r = guard("glTest", 7, || -> i32 { panic!("boom") });
        assert_eq!(r, 7);
        assert_eq!(guard("glTest", 7, || 3), 3);
    }
}
