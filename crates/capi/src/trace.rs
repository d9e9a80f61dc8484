//! `MINIGL_TRACE=out.glt`: every GL and GLU call a C program makes is written to
//! `out.glt` as a `.glt` call stream (GLUT calls and unmodelled functions as comments),
//! so the program becomes a stream that replays on minigl and on Mesa alike. The
//! stream's `@size` is the size of the first context made current; the calls of all
//! contexts follow in the order they were made.

use minigl::glt::{write_call, Call};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::sync::{Mutex, OnceLock};

/// The variable naming the trace file.
pub const TRACE_VAR: &str = "MINIGL_TRACE";

struct Trace {
    out: Option<BufWriter<File>>,
}

fn trace() -> &'static Mutex<Trace> {
    static TRACE: OnceLock<Mutex<Trace>> = OnceLock::new();
    TRACE.get_or_init(|| Mutex::new(Trace { out: None }))
}

/// True when `MINIGL_TRACE` names a file.
pub fn enabled() -> bool {
    static PATH: OnceLock<Option<String>> = OnceLock::new();
    PATH.get_or_init(|| std::env::var(TRACE_VAR).ok().filter(|p| !p.is_empty()))
        .is_some()
}

extern "C" fn flush_at_exit() {
    flush();
}

extern "C" {
    fn atexit(f: extern "C" fn()) -> i32;
}

/// Opens the trace file at the first context made current, with its `@size` line.
pub fn begin(width: u32, height: u32) {
    let mut t = crate::context::lock(trace());
    if t.out.is_some() || !enabled() {
        return;
    }
    let path = std::env::var(TRACE_VAR).unwrap_or_default();
    match File::create(&path) {
        Ok(f) => {
            let mut w = BufWriter::new(f);
            let _ = writeln!(w, "@size {width} {height}");
            t.out = Some(w);
            // SAFETY: registers a plain function with no arguments; the C library
            // calls it once at exit, when the trace mutex is still alive (a static).
            unsafe {
                atexit(flush_at_exit);
            }
        }
        Err(e) => crate::warn!("minigl: {TRACE_VAR}={path}: cannot create the trace: {e}"),
    }
}

/// Appends recorded calls.
pub fn write_calls(calls: &[Call]) {
    if calls.is_empty() {
        return;
    }
    let mut t = crate::context::lock(trace());
    if let Some(w) = &mut t.out {
        for c in calls {
            let _ = writeln!(w, "{}", write_call(c));
        }
    }
}

/// Appends a comment line (a GLUT call, an unmodelled function).
pub fn comment(text: &str) {
    if !enabled() {
        return;
    }
    let mut t = crate::context::lock(trace());
    if let Some(w) = &mut t.out {
        let _ = writeln!(w, "# {text}");
    }
}

/// Writes buffered lines to the file (at frame ends and at exit).
pub fn flush() {
    if let Ok(mut t) = trace().try_lock() {
        if let Some(w) = &mut t.out {
            let _ = w.flush();
        }
    }
}
