//! [`ThroughC`]: a [`Gl`] whose every call goes through this library's C entry points
//! on the thread's current context, for tests and fuzzing of the C boundary from Rust
//! (a `.glt` stream replayed on it exercises exactly what a C program's calls do).

use crate::client_memory::{declare, withdraw};
use crate::gl_exports as c;
use minigl::gl::types::*;
use minigl::gl::ClientMemory;
use minigl::Gl;
use std::ffi::c_void;

/// Calls the C entry points; the current context is whatever `OSMesaMakeCurrent` (or a
/// GLUT window) made current on this thread.
/// GLU and GLUT calls on it run minigl's own GLU and GLUT over those entry points.
///
/// Client memory is passed as pointers into the blocks, which it keeps (and declares
/// with their sizes, [`declare`]) for as long as it lives, so that the C layer's copies
/// at the draws read the blocks and never past them: a draw through a `ThroughC` reads
/// exactly what it reads on minigl directly. After it is dropped, pointers into its
/// blocks read nothing.
#[derive(Debug, Default)]
pub struct ThroughC {
    utility: minigl::utility::UtilityState,
    kept: Vec<ClientMemory>,
}

impl ThroughC {
    /// A pointer to `m`'s bytes, kept alive and declared until `self` is dropped.
    fn keep(&mut self, m: &ClientMemory) -> *const c_void {
        let m = m.clone();
        let p = if m.is_empty() {
            std::ptr::NonNull::<u8>::dangling().as_ptr().cast_const()
        } else {
            m.as_ptr()
        };
        declare(p, m.len());
        self.kept.push(m);
        p.cast()
    }

    /// A pointer to an array of pointers to the blocks (`glMultiDrawElements`), all kept.
    fn keep_all(&mut self, blocks: &[ClientMemory]) -> *const *const c_void {
        let ptrs: Vec<usize> = blocks.iter().map(|m| self.keep(m) as usize).collect();
        let bytes: Vec<u8> = ptrs.iter().flat_map(|p| p.to_ne_bytes()).collect();
        self.keep(&ClientMemory::from_bytes(&bytes)).cast()
    }

    /// A pointer to `v` padded to [`MAX_PNAME_VALUES`], kept and declared (a function
    /// reading more values than that, as `glMultiDrawArrays` reads `drawcount`, sees
    /// where it ends).
    fn keep_values<T: CValue>(&mut self, v: &[T]) -> *const T {
        let mut bytes = Vec::new();
        for x in padded(v) {
            x.put(&mut bytes);
        }
        self.keep(&ClientMemory::from_bytes(&bytes)).cast()
    }
}

/// The C scalar types of parameter arrays, laid out in the machine's byte order.
trait CValue: Copy + Default {
    fn put(self, out: &mut Vec<u8>);
}

macro_rules! c_value {
    ($($t:ty),*) => {$(
        impl CValue for $t {
            fn put(self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_ne_bytes());
            }
        }
    )*};
}
c_value!(f32, f64, i8, u8, i16, u16, i32, u32);

impl Drop for ThroughC {
    fn drop(&mut self) {
        for m in &self.kept {
            let p = if m.is_empty() {
                std::ptr::NonNull::<u8>::dangling().as_ptr().cast_const()
            } else {
                m.as_ptr()
            };
            withdraw(p, m.len());
        }
    }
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
    (val $t:tt, $p:ident, $s:ident) => {
        $p
    };
    (in [$t:ty; $n:literal], $p:ident, $s:ident) => {
        $p.as_ptr()
    };
    (in [$t:ty], $p:ident, $s:ident) => {
        $s.keep_values($p)
    };
    (out [$t:ty; $n:literal], $p:ident, $s:ident) => {
        $p.as_mut_ptr()
    };
    (out [$t:ty], $p:ident, $s:ident) => {
        $p.as_mut_ptr()
    };
    // Client memory: pointers into blocks kept by `self`.
    (mem $t:ident, $p:ident, $s:ident) => {
        $s.keep($p)
    };
    (mems $t:ident, $p:ident, $s:ident) => {
        $s.keep_all($p)
    };
}

macro_rules! define_through_c {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        #[allow(clippy::too_many_arguments)]
        impl Gl for ThroughC {
            $(
                fn $method(&mut self $(, $p: minigl::gl_param_type!($kind $t))*) $(-> $ret)? {
                    #[allow(unused_variables)]
                    let self_ = &mut *self;
                    // SAFETY: every pointer comes from a live slice or array of at least
                    // the count the entry point reads (fixed arrays by type, pname arrays
                    // padded, result arrays sized by the replayer for their pname), or
                    // is client memory kept and declared by `self` (read at most to its
                    // declared end).
                    unsafe { c::$method($(c_arg!($kind $t, $p, self_)),*) }
                }
            )*

            fn utility_state(&mut self) -> &mut minigl::utility::UtilityState {
                &mut self.utility
            }
        }
    };
}

minigl::for_each_gl_function!(define_through_c);
