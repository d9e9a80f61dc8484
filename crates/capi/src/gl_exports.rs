//! The `gl*` (and `glu*` matrix) entry points minigl models, with the C names and
//! types of `GL/gl.h`, generated from `minigl::for_each_gl_function!`: a function added
//! to minigl's list is exported here with no other change.
//!
//! Each wrapper converts its C arguments to the Rust ones and calls the current
//! context's [`Gl`](minigl::Gl) method:
//! - `const T *` arrays are read with the count GL reads: fixed (`glVertex3fv`: 3) or
//!   given by the pname (`glLightfv(…, GL_POSITION, …)`: 4). A null pointer is
//!   `GL_INVALID_VALUE` (minigl's rule for an array shorter than the function reads;
//!   GL itself defines nothing and Mesa crashes). An unknown pname reads nothing, and
//!   the call raises GL's own `GL_INVALID_ENUM`.
//! - `T *` results are written back with the count GL writes, and not at all when the
//!   call raised an error (GL leaves them unchanged then).
//! - With no current context the call does nothing and returns 0, as in Mesa.
//! - The functions that read client memory (vertex arrays, `glDrawElements`' indices,
//!   `glCallLists`' names) and those whose effect on it the C layer follows (the draws,
//!   `glArrayElement`, the client attribute stack) are written by hand in
//!   [`client_memory`](crate::client_memory), which copies what each draw reads.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::context::{self, CContext};
use minigl::gl::types::*;
use minigl::gl::{GL_NO_ERROR, GL_RGBA, GL_UNSIGNED_BYTE};
use minigl::glt::{pname_count, signature, Count, Param};
use minigl::GlError;

/// Largest `glReadPixels` result minigl fills (bytes): the largest framebuffer,
/// 16384² RGBA pixels; more is `GL_OUT_OF_MEMORY`.
pub const MAX_READ_BYTES: usize = 1 << 30;

/// Reads `n` values of an input array; `None` for a null pointer.
pub(crate) fn read_in<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    if p.is_null() {
        return None;
    }
    let v = (0..n)
        // SAFETY: GL's contract for this entry point: `p` points at the `n` values the
        // function reads (its fixed count, or the count its pname defines); unaligned
        // pointers are read as such.
        .map(|i| unsafe { p.add(i).read_unaligned() })
        .collect();
    Some(v)
}

/// Writes a result array back to C memory (`p` checked non-null by the caller).
fn write_out<T: Copy>(p: *mut T, v: &[T]) {
    for (i, x) in v.iter().enumerate() {
        // SAFETY: GL's contract: `p` has room for the values the function writes, and
        // `v` holds exactly that count (fixed, by pname, or by glReadPixels' size).
        unsafe { p.add(i).write_unaligned(*x) }
    }
}

/// The count of the pname-sized array of `cname`, from the call's integer arguments.
fn pname_len(cname: &str, ints: &[i64]) -> Option<usize> {
    let sig = signature(cname)?;
    let at = sig.params.iter().find_map(|p| match p {
        Param::Array(_, Count::ByPname(i)) | Param::Out(_, Count::ByPname(i)) => Some(*i),
        _ => None,
    })?;
    let pname = u32::try_from(*ints.get(at)?).ok()?;
    pname_count(cname, pname)
}

/// Bytes `glReadPixels(x, y, w, h, format, type)` writes in the formats minigl
/// models (`GL_RGBA`/`GL_UNSIGNED_BYTE`, rows of `4 w` bytes, so the pack alignment
/// never pads); 0 for others, which minigl reports and leaves unwritten.
fn read_pixels_len(ints: &[i64]) -> Result<usize, GlError> {
    let (w, h) = (ints[2], ints[3]);
    if ints[4] != i64::from(GL_RGBA) || ints[5] != i64::from(GL_UNSIGNED_BYTE) || w < 0 || h < 0 {
        return Ok(0);
    }
    let bytes = (w as u64).saturating_mul(h as u64).saturating_mul(4);
    if bytes > MAX_READ_BYTES as u64 {
        return Err(GlError::OutOfMemory);
    }
    Ok(bytes as usize)
}

/// The length of a pname- or size-dependent result array.
fn out_len(cname: &str, ints: &[i64]) -> Result<usize, GlError> {
    if cname == "glReadPixels" {
        read_pixels_len(ints)
    } else {
        Ok(pname_len(cname, ints).unwrap_or(0))
    }
}

/// A result array for `p`: `GL_INVALID_VALUE` when `p` is null and values are due.
fn out_buf<T: Copy + Default>(p: *mut T, len: usize) -> Result<(*mut T, Vec<T>), GlError> {
    if p.is_null() && len > 0 {
        return Err(GlError::InvalidValue);
    }
    Ok((p, vec![T::default(); len]))
}

/// After a call: reports the context's first unmodelled feature once, writes trace lines.
pub(crate) fn after_call(cc: &mut CContext) {
    if !cc.reported_unmodelled {
        if let Some(u) = cc.context_mut().and_then(|c| c.unmodelled().cloned()) {
            cc.reported_unmodelled = true;
            crate::unmodelled::report(&format!("{}({})", u.function, u.what));
        }
    }
    cc.flush_trace();
}

pub use crate::client_memory::{
    array_element, call_lists, color_pointer, draw_arrays, draw_elements, draw_range_elements,
    edge_flag_pointer, interleaved_arrays, multi_draw_arrays, multi_draw_elements, normal_pointer,
    pop_client_attrib, push_client_attrib, tex_coord_pointer, vertex_pointer,
};

/// Why a wrapper does not make its call.
enum Refusal {
    /// A GL error (a null pointer, a size too large).
    Error(GlError),
    /// The function reads client memory whose extent this generic wrapper cannot know:
    /// a function of minigl's list with a `mem`/`mems` parameter that `client_memory.rs`
    /// does not serve yet reports itself as outside the modelled subset and does nothing.
    #[allow(dead_code)]
    ClientMemory,
}

impl From<GlError> for Refusal {
    fn from(e: GlError) -> Refusal {
        Refusal::Error(e)
    }
}

macro_rules! c_type {
    (val $t:ty) => { $t };
    (mem $t:ident) => { *const std::ffi::c_void };
    (mems $t:ident) => { *const *const std::ffi::c_void };
    (in [$t:ty; $n:literal]) => { *const $t };
    (in [$t:ty]) => { *const $t };
    (out [$t:ty; $n:literal]) => { *mut $t };
    (out [$t:ty]) => { *mut $t };
}

macro_rules! int_of {
    (val $t:tt, $p:ident) => {
        $p as i64
    };
    ($k:ident $t:tt, $p:ident) => {
        0i64
    };
}

/// The converted argument, paired with the raw pointer for results: `(raw, value)`.
macro_rules! take {
    (val $t:tt, $p:ident, $c:expr, $ints:expr) => {
        Ok::<_, GlError>(((), $p))
    };
    (mem $t:ident, $p:ident, $c:expr, $ints:expr) => {{
        let _ = $p;
        Err::<((), minigl::gl::$t), Refusal>(Refusal::ClientMemory)
    }};
    (mems $t:ident, $p:ident, $c:expr, $ints:expr) => {{
        let _ = $p;
        Err::<((), Vec<minigl::gl::$t>), Refusal>(Refusal::ClientMemory)
    }};
    (in [$t:ty; $n:literal], $p:ident, $c:expr, $ints:expr) => {
        read_in($p, $n)
            .map(|v| {
                let mut a = [<$t>::default(); $n];
                a.copy_from_slice(&v);
                ((), a)
            })
            .ok_or(GlError::InvalidValue)
    };
    (in [$t:ty], $p:ident, $c:expr, $ints:expr) => {
        match pname_len($c, $ints) {
            Some(n) => read_in($p, n).map(|v| ((), v)).ok_or(GlError::InvalidValue),
            None => Ok(((), vec![<$t>::default()])),
        }
    };
    (out [$t:ty; $n:literal], $p:ident, $c:expr, $ints:expr) => {
        out_buf($p, $n).map(|(p, _)| (p, [<$t>::default(); $n]))
    };
    (out [$t:ty], $p:ident, $c:expr, $ints:expr) => {
        out_len($c, $ints).and_then(|n| out_buf($p, n))
    };
}

macro_rules! pass {
    (val $t:tt, $h:ident) => {
        $h.1
    };
    (in [$t:ty; $n:literal], $h:ident) => {
        &$h.1
    };
    (in [$t:ty], $h:ident) => {
        &$h.1[..]
    };
    (out [$t:ty; $n:literal], $h:ident) => {
        &mut $h.1
    };
    (out [$t:ty], $h:ident) => {
        &mut $h.1[..]
    };
    (mem $t:ident, $h:ident) => {
        &$h.1
    };
    (mems $t:ident, $h:ident) => {
        &$h.1[..]
    };
}

macro_rules! give_back {
    (out $t:tt, $h:ident) => {
        write_out($h.0, &$h.1[..])
    };
    ($k:ident $t:tt, $h:ident) => {};
}

/// What happens after a call besides the common part: `glFlush`/`glFinish` make the
/// pixels visible in the user's buffer.
macro_rules! after {
    (flush, $cc:ident) => {
        context::present($cc)
    };
    (finish, $cc:ident) => {
        context::present($cc)
    };
    ($m:ident, $cc:ident) => {};
}

macro_rules! ret_ty {
    () => {
        ()
    };
    ($r:ty) => {
        $r
    };
}

macro_rules! define_c_gl {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        $( c_gl_entry!($method $cname ($($p : $kind $t),*) $(-> $ret)?); )*
    };
}

/// One wrapper; the functions of `client_memory.rs` are skipped here. `glGetString` is
/// exported by hand ([`crate::strings`]), its result a static C string; `get_string` here
/// reads that export back as the `Option<String>` of
/// [`Gl::get_string`](minigl::Gl::get_string) (for [`crate::through_c`]).
macro_rules! c_gl_entry {
    (vertex_pointer $($x:tt)*) => {};
    (normal_pointer $($x:tt)*) => {};
    (color_pointer $($x:tt)*) => {};
    (edge_flag_pointer $($x:tt)*) => {};
    (tex_coord_pointer $($x:tt)*) => {};
    (interleaved_arrays $($x:tt)*) => {};
    (push_client_attrib $($x:tt)*) => {};
    (pop_client_attrib $($x:tt)*) => {};
    (array_element $($x:tt)*) => {};
    (draw_arrays $($x:tt)*) => {};
    (draw_elements $($x:tt)*) => {};
    (draw_range_elements $($x:tt)*) => {};
    (multi_draw_arrays $($x:tt)*) => {};
    (multi_draw_elements $($x:tt)*) => {};
    (call_lists $($x:tt)*) => {};
    (get_string $($rest:tt)*) => {
        /// `glGetString` through the C export, as a Rust string.
        pub unsafe fn get_string(name: GLenum) -> Option<String> {
            // SAFETY: the export takes any name and returns null or a static string.
            let p = unsafe { crate::strings::gl_get_string(name) };
            if p.is_null() {
                return None;
            }
            // SAFETY: a non-null result is NUL-terminated and lives as long as the library.
            let s = unsafe { std::ffi::CStr::from_ptr(p.cast()) };
            Some(s.to_string_lossy().into_owned())
        }
    };
    ($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?) => {
            #[doc = concat!("`", $cname, "`, on the current context.")]
            #[export_name = $cname]
            pub unsafe extern "C" fn $method($($p: c_type!($kind $t)),*) -> ret_ty!($($ret)?) {
                crate::guard::guard($cname, Default::default(), || {
                    let ints: &[i64] = &[$(int_of!($kind $t, $p)),*];
                    let _ = ints;
                    context::with_current(|cc| {
                        let Some(backend) = cc.backend.as_mut() else {
                            return Default::default();
                        };
                        $(
                            #[allow(unused_mut)]
                            let mut $p = match take!($kind $t, $p, $cname, ints).map_err(Refusal::from) {
                                Ok(h) => h,
                                Err(Refusal::Error(e)) => {
                                    backend.context_mut().report_error(e);
                                    return Default::default();
                                }
                                Err(Refusal::ClientMemory) => {
                                    crate::unmodelled::report($cname);
                                    return Default::default();
                                }
                            };
                        )*
                        let before = backend.context().pending_error();
                        let r = backend.gl().$method($(pass!($kind $t, $p)),*);
                        let failed = before == GL_NO_ERROR
                            && backend.context().pending_error() != GL_NO_ERROR;
                        if !failed {
                            $( give_back!($kind $t, $p); )*
                        }
                        after!($method, cc);
                        after_call(cc);
                        r
                    })
                    .unwrap_or_default()
                })
            }
    };
}

minigl::for_each_gl_function!(define_c_gl);

macro_rules! define_address {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        /// The address of the generated wrapper named `name`.
        pub fn address(name: &str) -> Option<*const std::ffi::c_void> {
            Some(match name {
                // Exported by hand (`crate::strings`).
                n if n == "glGetString" => return None,
                $($cname => $method as *const std::ffi::c_void,)*
                _ => return None,
            })
        }
    };
}

minigl::for_each_gl_function!(define_address);
