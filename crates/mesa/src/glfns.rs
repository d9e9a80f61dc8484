//! The table of real GL entry points and `impl minigl::Gl for MesaContext`, both
//! generated from [`minigl::for_each_gl_function!`].
//!
//! Every modelled function gets one field in [`GlFns`], typed with the function's C
//! signature and filled once when the context is created. A method makes sure its
//! context is current (a thread-local comparison), then calls the entry point with
//! the C types: scalars by value; an `in` array through a zero-padded copy of at least
//! [`PAD`] elements, so that Mesa never reads past a short slice; an `out` array
//! through a zero-filled buffer of at least [`MesaContext::out_min`] elements, copied
//! back into the slice. The GLU helpers run [`minigl::glu`] on the context itself.

use crate::{MesaContext, MesaError};
use minigl::gl::types::*;
use minigl::Gl;
use std::ffi::c_void;

/// Minimum number of elements Mesa may read from an `in` array or write to an
/// `out` array of a modelled function (a 4×4 matrix).
pub(crate) const PAD: usize = 16;

/// The C type of a parameter of kind `val`, `in` or `out`.
macro_rules! c_param {
    (val $t:ty) => { $t };
    (in [$t:ty; $n:literal]) => { *const $t };
    (in [$t:ty]) => { *const $t };
    (out [$t:ty; $n:literal]) => { *mut $t };
    (out [$t:ty]) => { *mut $t };
}

/// The C return type of a function whose Rust method returns `Self`: a string is
/// `const GLubyte *` in C, the other types are the C types themselves.
pub(crate) trait CRet {
    type C;
}
impl CRet for GLenum {
    type C = GLenum;
}
impl CRet for GLboolean {
    type C = GLboolean;
}
impl CRet for Option<String> {
    type C = *const GLubyte;
}

/// Turns a Rust argument into the value that stays alive across the C call.
macro_rules! c_hold {
    ($min:ident, val, $p:ident) => {
        $p
    };
    ($min:ident, in, $p:ident) => {
        InArray::new(&$p[..])
    };
    ($min:ident, out, $p:ident) => {
        OutArray::new(&mut $p[..], $min)
    };
}

/// The C argument taken from a held value.
macro_rules! c_arg {
    (val, $h:ident) => {
        $h
    };
    (in, $h:ident) => {
        $h.ptr()
    };
    (out, $h:ident) => {
        $h.ptr()
    };
}

/// Finishes a held value after the C call (copies `out` arrays back).
macro_rules! c_done {
    (val, $h:ident) => {
        let _ = $h;
    };
    (in, $h:ident) => {
        let _ = $h;
    };
    (out, $h:ident) => {
        $h.finish();
    };
}

/// One `Gl` method: GLU helpers and glReadPixels by hand, everything else generated.
macro_rules! mesa_method {
    (glu_perspective $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn glu_perspective(&mut self, $($p: minigl::gl_param_type!($k $t)),*) {
            minigl::glu::perspective(self, $($p),*)
        }
    };
    (glu_look_at $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn glu_look_at(&mut self, $($p: minigl::gl_param_type!($k $t)),*) {
            minigl::glu::look_at(self, $($p),*)
        }
    };
    (glu_ortho2d $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn glu_ortho2d(&mut self, $($p: minigl::gl_param_type!($k $t)),*) {
            minigl::glu::ortho2d(self, $($p),*)
        }
    };
    (read_pixels $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn read_pixels(&mut self, $($p: minigl::gl_param_type!($k $t)),*) {
            self.read_pixels_guarded($($p),*)
        }
    };
    (get_string $c:literal ($($p:ident : $k:ident $t:tt),*) $(-> $ret:ty)?) => {
        fn get_string(&mut self, name: GLenum) -> Option<String> {
            self.get_string_guarded(name)
        }
    };
    (polygon_stipple $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn polygon_stipple(&mut self, mask: &[GLubyte; 128]) {
            self.stipple_transfer(crate::StippleTransfer::Unpack, &mut mask.clone())
        }
    };
    (get_polygon_stipple $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn get_polygon_stipple(&mut self, mask: &mut [GLubyte; 128]) {
            self.stipple_transfer(crate::StippleTransfer::Pack, mask)
        }
    };
    ($method:ident $c:literal ($($p:ident : $k:ident $t:tt),*) $(-> $ret:ty)?) => {
        #[allow(unused_mut)]
        fn $method(&mut self, $(mut $p: minigl::gl_param_type!($k $t)),*) $(-> $ret)? {
            if !self.ensure_current() {
                return Default::default();
            }
            let Some(entry) = self.fns.$method else {
                return Default::default();
            };
            let out_min = self.out_min;
            let _ = out_min;
            $( let mut $p = c_hold!(out_min, $k, $p); )*
            // SAFETY: `entry` is the driver's own entry point for this function, loaded
            // for this context and called with the C types of its prototype; the
            // context is current on this thread (checked above); every pointer argument
            // points to at least PAD (or the slice length, if larger) initialized
            // elements that stay alive until the call returns, which covers the most
            // any modelled function reads or writes (out arrays: out_min elements).
            let result = unsafe { entry($(c_arg!($k, $p)),*) };
            $( c_done!($k, $p); )*
            result
        }
    };
}

macro_rules! define_mesa_gl {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        /// The driver's entry point for every modelled GL function (`None` for the GLU
        /// helpers, which minigl computes itself).
        #[derive(Clone, Copy)]
        #[allow(dead_code)] // the GLU fields stay None
        pub(crate) struct GlFns {
            $( pub(crate) $method: Option<unsafe extern "C" fn($(c_param!($kind $t)),*) $(-> <$ret as CRet>::C)?>, )*
        }

        impl GlFns {
            /// Looks up every function through `lookup` (C name → address).
            pub(crate) fn load(
                lookup: &mut dyn FnMut(&'static str) -> Option<*const c_void>,
            ) -> Result<GlFns, MesaError> {
                Ok(GlFns {
                    $(
                        $method: match load_entry($cname, lookup)? {
                            None => None,
                            // SAFETY: the address is the driver's export of `$cname`,
                            // whose C prototype is exactly this function pointer type
                            // (GL 1.x as the GL headers declare it); it is non-null.
                            Some(address) => Some(unsafe {
                                std::mem::transmute::<
                                    *const c_void,
                                    unsafe extern "C" fn($(c_param!($kind $t)),*) $(-> <$ret as CRet>::C)?,
                                >(address)
                            }),
                        },
                    )*
                })
            }
        }

        impl Gl for MesaContext {
            $( mesa_method! { $method $cname ($($p : $kind $t),*) $(-> $ret)? } )*

            fn read_pixels_len(&mut self, width: GLsizei, height: GLsizei) -> usize {
                self.pack_read_len(width, height)
            }
        }
    };
}

minigl::for_each_gl_function!(define_mesa_gl);

/// Resolves one C name; GLU helpers are not loaded (`None`), a missing GL function is
/// an error.
fn load_entry(
    name: &'static str,
    lookup: &mut dyn FnMut(&'static str) -> Option<*const c_void>,
) -> Result<Option<*const c_void>, MesaError> {
    if name.starts_with("glu") {
        return Ok(None);
    }
    match lookup(name) {
        Some(address) if !address.is_null() => Ok(Some(address)),
        _ => Err(MesaError::MissingEntryPoint { name }),
    }
}

/// An `in` array as Mesa receives it: the slice itself when it has at least [`PAD`]
/// elements, otherwise a copy padded with zeros to [`PAD`].
pub(crate) struct InArray<'a, T: Copy + Default> {
    padded: [T; PAD],
    slice: &'a [T],
}

impl<'a, T: Copy + Default> InArray<'a, T> {
    pub(crate) fn new(slice: &'a [T]) -> Self {
        let mut padded = [T::default(); PAD];
        if slice.len() < PAD {
            padded[..slice.len()].copy_from_slice(slice);
        }
        InArray { padded, slice }
    }

    pub(crate) fn ptr(&self) -> *const T {
        if self.slice.len() >= PAD {
            self.slice.as_ptr()
        } else {
            self.padded.as_ptr()
        }
    }
}

/// An `out` array as Mesa receives it: a zero-filled buffer of at least `min`
/// elements (and at least the slice's length), copied back into the slice by
/// [`OutArray::finish`].
pub(crate) struct OutArray<'a, T: Copy + Default> {
    buffer: Vec<T>,
    slice: &'a mut [T],
}

impl<'a, T: Copy + Default> OutArray<'a, T> {
    pub(crate) fn new(slice: &'a mut [T], min: usize) -> Self {
        let mut buffer = vec![T::default(); slice.len().max(min).max(PAD)];
        buffer[..slice.len()].copy_from_slice(slice);
        OutArray { buffer, slice }
    }

    pub(crate) fn ptr(&mut self) -> *mut T {
        self.buffer.as_mut_ptr()
    }

    pub(crate) fn finish(self) {
        let n = self.slice.len();
        self.slice.copy_from_slice(&self.buffer[..n]);
    }
}
