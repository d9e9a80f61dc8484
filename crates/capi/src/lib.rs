//! minigl as a C library (`libminigl_c.so` / `.a`): the GL 1.x entry points with the C
//! names and ABI of `GL/gl.h`, the OSMesa API of `GL/osmesa.h`, GLU's helpers and a
//! headless GLUT (`GL/glut.h`), so C programs written for Mesa's OSMesa or for GLUT run on
//! minigl unchanged, linked or preloaded.
//!
//! - [`context`]: the contexts C programs create, one current per thread, and the one
//!   function through which every "pixels needed now" point passes ([`context::present`])
//! - [`buffer`]: the OSMesa user buffer's formats and types
//! - [`gl_exports`]: the `gl*` entry points, generated from `minigl::for_each_gl_function!`
//! - [`client_memory`]: the entry points that read C memory (vertex arrays, indices,
//!   list names), copying what each draw reads
//! - [`utility_exports`], [`quadrics`]: minigl's GLU and GLUT shapes with their C names
//! - [`unmodelled`]: every other GL 1.x entry point, reporting itself once
//! - [`osmesa`], [`glu`], [`glut`]: the other three APIs
//! - [`trace`]: `MINIGL_TRACE=out.glt` records every call as a `.glt` stream
//! - [`guard`]: no panic crosses the C boundary
//!
//! `unsafe` lives only in this crate, at the C boundary; each block says why it is sound.

/// Writes a message line to stderr, ignoring a failed write (`eprintln!` would panic, and
/// no panic may cross the C boundary).
#[macro_export]
macro_rules! warn {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

pub mod buffer;
pub mod client_memory;
pub mod context;
pub mod gl_exports;
pub mod glu;
pub mod glut;
pub mod guard;
pub mod osmesa;
pub mod procs;
pub mod quadrics;
pub mod strings;
pub mod through_c;
pub mod trace;
pub mod unmodelled;
pub mod utility_exports;

pub use minigl;
