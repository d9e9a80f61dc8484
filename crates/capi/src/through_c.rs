//! [`ThroughC`]: a [`Gl`] whose every call goes through this library's C entry points
//! on the thread's current context, for tests and fuzzing of the C boundary from Rust
//! (a `.glt` stream replayed on it exercises exactly what a C program's calls do).

use crate::gl_exports as c;
use minigl::gl::types::*;
use minigl::Gl;

/// Calls the C entry points; the current context is whatever `OSMesaMakeCurrent` (or a
/// GLUT window) made current on this thread.
/// GLU and GLUT calls on it run minigl's own GLU and GLUT over those entry points.
#[derive(Clone, Debug, Default)]
pub struct ThroughC {
    utility: minigl::utility::UtilityState,
}

/// Most values a pname-sized input array of a modelled function holds (a light's
/// position or colour); shorter slices are padded to it with zeros so that the C entry
/// point, which reads the pname's count, never reads past the caller's memory.
const MAX_PNAME_VALUES: usize = 4;

fn padded<T: Copy + Default>(v: &[T]) -> Vec<T> {
    let mut out = v.to_vec();
    if out.len() < MAX_PNAME_VALUES {
        out.resize(MAX_PNAME_VALUES, T::default());
    }
    out
}

macro_rules! c_arg {
    (val $t:tt, $p:ident) => {
        $p
    };
    (in [$t:ty; $n:literal], $p:ident) => {
        $p.as_ptr()
    };
    (in [$t:ty], $p:ident) => {
        padded($p).as_ptr()
    };
    (out [$t:ty; $n:literal], $p:ident) => {
        $p.as_mut_ptr()
    };
    (out [$t:ty], $p:ident) => {
        $p.as_mut_ptr()
    };
    // Client memory: the C wrappers do not read it yet (`gl_exports::pending`).
    (mem $t:ident, $p:ident) => {{
        let _ = $p;
        std::ptr::null()
    }};
    (mems $t:ident, $p:ident) => {{
        let _ = $p;
        std::ptr::null()
    }};
}

macro_rules! define_through_c {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        #[allow(clippy::too_many_arguments)]
        impl Gl for ThroughC {
            $(
                fn $method(&mut self $(, $p: minigl::gl_param_type!($kind $t))*) $(-> $ret)? {
                    // SAFETY: every pointer comes from a live slice or array of at least
                    // the count the entry point reads (fixed arrays by type, pname arrays
                    // padded, result arrays sized by the replayer for their pname).
                    unsafe { c::$method($(c_arg!($kind $t, $p)),*) }
                }
            )*

            fn utility_state(&mut self) -> &mut minigl::utility::UtilityState {
                &mut self.utility
            }
        }
    };
}

minigl::for_each_gl_function!(define_through_c);
