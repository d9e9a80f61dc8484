//! minigl's GLU (quadrics, matrix helpers, projection, pick matrix) and GLUT shapes
//! (every `glutSolid*`/`glutWire*`) with the C names and types of `GL/glu.h` and
//! `GL/glut.h`, generated from `minigl::for_each_utility_function!`, so a C program
//! needs no other library. Each call runs on the current context's [`Gl`](minigl::Gl):
//! minigl's GLU and GLUT issue the GL calls libGLU 9.0.2 and freeglut 3.4 issue, and
//! `MINIGL_TRACE` records the GLU/GLUT call itself.
//!
//! - Quadrics are in [`quadrics`](crate::quadrics): process-wide, as libGLU's.
//! - `const` array arguments are read with their fixed counts; results (`gluProject`'s
//!   window coordinates) are written only when the function returns `GL_TRUE`, as
//!   libGLU does. A NULL array argument makes the call return `GL_FALSE` and do nothing.
//! - `gluErrorString` and `gluGetString` are in [`glu`](crate::glu) (they need no
//!   context).
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::context;
use crate::gl_exports::{after_call, read_in};
use minigl::gl::types::*;

macro_rules! u_c_type {
    ($p:ident val $t:ty) => { $t };
    ($p:ident in [$t:ty; $n:literal]) => { *const $t };
    ($p:ident out [$t:ty; $n:literal]) => { *mut $t };
}

/// The argument for Rust: `(raw pointer or (), value)`; `None` for a NULL array.
macro_rules! u_take {
    ($p:ident val $t:ty, $v:ident) => {
        Some(((), $v))
    };
    ($p:ident in [$t:ty; $n:literal], $v:ident) => {
        read_in($v, $n).map(|v| {
            let mut a = [<$t>::default(); $n];
            a.copy_from_slice(&v);
            ((), a)
        })
    };
    ($p:ident out [$t:ty; $n:literal], $v:ident) => {
        (!$v.is_null()).then_some(($v, [<$t>::default(); $n]))
    };
}

macro_rules! u_pass {
    (val $t:tt, $h:ident) => {
        $h.1
    };
    (in $t:tt, $h:ident) => {
        &$h.1
    };
    (out $t:tt, $h:ident) => {
        &mut $h.1
    };
}

/// Writes a result array back when the function succeeded (`GL_TRUE`).
macro_rules! u_give {
    (out $t:tt, $h:ident, $r:ident) => {
        if $r == 1 {
            for (i, x) in $h.1.iter().enumerate() {
                // SAFETY: GL's contract: the result array has room for the fixed count
                // the function writes (checked non-null when taken).
                unsafe { $h.0.add(i).write_unaligned(*x) }
            }
        }
    };
    ($k:ident $t:tt, $h:ident, $r:ident) => {};
}

macro_rules! u_ret {
    () => {
        ()
    };
    ($r:ty) => {
        $r
    };
}

macro_rules! define_c_utility {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)? => $imp:path;)*) => {
        $( c_utility_entry!($method $cname ($($p : $kind $t),*) $(-> $ret)?); )*
    };
}

macro_rules! c_utility_entry {
    // Need no context: hand-written in glu.rs.
    (glu_error_string $($x:tt)*) => {};
    (glu_get_string $($x:tt)*) => {};
    // Process-wide quadrics: hand-written in quadrics.rs.
    (glu_new_quadric $($x:tt)*) => {};
    (glu_delete_quadric $($x:tt)*) => {};
    (glu_quadric_normals $($x:tt)*) => {};
    (glu_quadric_orientation $($x:tt)*) => {};
    (glu_quadric_draw_style $($x:tt)*) => {};
    (glu_quadric_texture $($x:tt)*) => {};
    (glu_sphere $($x:tt)*) => {};
    (glu_cylinder $($x:tt)*) => {};
    (glu_disk $($x:tt)*) => {};
    (glu_partial_disk $($x:tt)*) => {};
    ($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?) => {
        #[doc = concat!("`", $cname, "`, on the current context.")]
        #[export_name = $cname]
        pub unsafe extern "C" fn $method($($p: u_c_type!($p $kind $t)),*) -> u_ret!($($ret)?) {
            crate::guard::guard($cname, Default::default(), || {
                context::with_current(|cc| {
                    $(
                        #[allow(unused_mut)]
                        let Some(mut $p) = u_take!($p $kind $t, $p) else {
                            return Default::default();
                        };
                    )*
                    let Some(gl) = cc.gl() else {
                        return Default::default();
                    };
                    #[allow(clippy::let_unit_value)]
                    let r = gl.$method($(u_pass!($kind $t, $p)),*);
                    $( u_give!($kind $t, $p, r); )*
                    after_call(cc);
                    r
                })
                .unwrap_or_default()
            })
        }
    };
}

minigl::for_each_utility_function!(define_c_utility);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_a_context_glu_and_glut_do_nothing() {
        // SAFETY: valid arguments; no context is current, so nothing is read.
        unsafe {
            glut_solid_teapot(1.0);
            glut_wire_sierpinski_sponge(2, [0.0; 3].as_ptr(), 1.0);
        }
        let id = [0.0f64; 16];
        let vp = [0, 0, 8, 8];
        let mut win = [7.0f64; 3];
        // SAFETY: arrays of the counts gluProject reads and writes.
        let ok = unsafe {
            glu_project(
                0.0,
                0.0,
                0.0,
                id.as_ptr(),
                id.as_ptr(),
                vp.as_ptr(),
                win.as_mut_ptr(),
            )
        };
        assert_eq!(ok, 0);
        assert_eq!(win, [7.0; 3], "no result written on failure");
    }
}
