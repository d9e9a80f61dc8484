//! The table of real GL entry points and `impl minigl::Gl for MesaContext`, both
//! generated from [`minigl::for_each_gl_function!`].
//!
//! Every modelled function gets one field in [`GlFns`], typed with the function's C
//! signature and filled once when the context is created. A method makes sure its
//! context is current (a thread-local comparison), then calls the entry point with
//! the C types: scalars by value; an `in` array through a zero-padded copy of at least
//! [`PAD`] elements, so that Mesa never reads past a short slice; an `out` array
//! through a zero-filled buffer of at least [`MesaContext::out_min`] elements, copied
//! back into the slice. The GLU and GLUT calls are the trait's provided methods: they
//! run [`minigl::glu`] and [`minigl::glut`] on the context itself, so Mesa receives
//! the GL calls libGLU and freeglut would send it.

use crate::{MesaContext, MesaError};
use minigl::gl::types::*;
use minigl::gl::ClientMemory;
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
    (mem $t:ident) => { *const c_void };
    (mems $t:ident) => { *const *const c_void };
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

/// One `Gl` method: glReadPixels by hand, everything else generated.
macro_rules! mesa_method {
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
    (vertex_pointer $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn vertex_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
            call!(self, vertex_pointer(size, ty, stride, pointer.as_ptr().cast()));
            self.mirror.vertex_pointer(size, ty, stride, pointer);
            self.keep(0, pointer);
        }
    };
    (normal_pointer $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn normal_pointer(&mut self, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
            call!(self, normal_pointer(ty, stride, pointer.as_ptr().cast()));
            self.mirror.normal_pointer(ty, stride, pointer);
            self.keep(1, pointer);
        }
    };
    (color_pointer $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn color_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
            call!(self, color_pointer(size, ty, stride, pointer.as_ptr().cast()));
            self.mirror.color_pointer(size, ty, stride, pointer);
            self.keep(2, pointer);
        }
    };
    (edge_flag_pointer $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn edge_flag_pointer(&mut self, stride: GLsizei, pointer: &ClientMemory) {
            call!(self, edge_flag_pointer(stride, pointer.as_ptr().cast()));
            self.mirror.edge_flag_pointer(stride, pointer);
            self.keep(3, pointer);
        }
    };
    (tex_coord_pointer $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn tex_coord_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
            call!(self, tex_coord_pointer(size, ty, stride, pointer.as_ptr().cast()));
            self.mirror.tex_coord_pointer(size, ty, stride, pointer);
            self.keep(4, pointer);
        }
    };
    (interleaved_arrays $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn interleaved_arrays(&mut self, format: GLenum, stride: GLsizei, pointer: &ClientMemory) {
            call!(self, interleaved_arrays(format, stride, pointer.as_ptr().cast()));
            self.mirror.interleaved_arrays(format, stride, pointer);
            self.keep(5, pointer);
        }
    };
    (enable_client_state $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn enable_client_state(&mut self, array: GLenum) {
            if crate::client::UNMODELLED_ARRAYS.contains(&array) {
                return;
            }
            call!(self, enable_client_state(array));
            self.mirror.enable_client_state(array);
        }
    };
    (get_error $c:literal ($($p:ident : $k:ident $t:tt),*) -> $ret:ty) => {
        fn get_error(&mut self) -> GLenum {
            if self.pending_error == 0 || self.mirror.inside_begin_end_state() {
                return call!(self, get_error());
            }
            // The refused call's error came first: errors Mesa raised since are
            // dropped, as GL keeps only the first (GL 1.5 section 2.5).
            let _ = call!(self, get_error());
            std::mem::take(&mut self.pending_error)
        }
    };
    (array_element $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn array_element(&mut self, i: GLint) {
            if i < 0 || !self.arrays_fit(Some(i as usize)) {
                // glArrayElement has no count: Mesa would read; it is not called.
                return self.refuse("glArrayElement", format!("element {i} is outside the arrays"), |_| {});
            }
            call!(self, array_element(i));
        }
    };
    (draw_arrays $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn draw_arrays(&mut self, mode: GLenum, first: GLint, count: GLsizei) {
            if first < 0 && count > 0 {
                return self.refuse(
                    "glDrawArrays",
                    format!("element {first} is before the start of the arrays"),
                    |c| call!(c, draw_arrays(mode, 0, 0)),
                );
            }
            if count > 0 {
                let last = first as usize + count as usize - 1;
                if !self.arrays_fit(Some(last)) {
                    return self.refuse(
                        "glDrawArrays",
                        format!("element {last} is past an array's end"),
                        |c| call!(c, draw_arrays(mode, first, 0)),
                    );
                }
            }
            call!(self, draw_arrays(mode, first, count));
        }
    };
    (draw_elements $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn draw_elements(&mut self, mode: GLenum, count: GLsizei, ty: GLenum, indices: &ClientMemory) {
            if !self.elements_fit("glDrawElements", count, ty, indices, None, &mut |c| {
                call!(c, draw_elements(mode, 0, ty, std::ptr::null()))
            }) {
                return;
            }
            call!(self, draw_elements(mode, count, ty, indices.as_ptr().cast()));
        }
    };
    (draw_range_elements $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn draw_range_elements(&mut self, mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, ty: GLenum, indices: &ClientMemory) {
            if end >= start && !self.elements_fit("glDrawRangeElements", count, ty, indices, Some(end), &mut |c| {
                call!(c, draw_range_elements(mode, start, end, 0, ty, std::ptr::null()))
            }) {
                return;
            }
            call!(self, draw_range_elements(mode, start, end, count, ty, indices.as_ptr().cast()));
        }
    };
    (multi_draw_arrays $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn multi_draw_arrays(&mut self, mode: GLenum, first: &[GLint], count: &[GLsizei], drawcount: GLsizei) {
            let n = drawcount.max(0) as usize;
            if first.len() < n || count.len() < n {
                return self.refuse("glMultiDrawArrays", format!("{n} draws, fewer firsts or counts"), |c| {
                    call!(c, multi_draw_arrays(mode, first.as_ptr(), count.as_ptr(), 0))
                });
            }
            if count[..n].iter().any(|&c| c < 0) {
                // GL_INVALID_VALUE: Mesa reads no vertex.
                return call!(self, multi_draw_arrays(mode, first.as_ptr(), count.as_ptr(), drawcount));
            }
            if (0..n).any(|k| first[k] < 0 && count[k] > 0) {
                return self.refuse("glMultiDrawArrays", "a first element is before the arrays".into(), |c| {
                    call!(c, multi_draw_arrays(mode, first.as_ptr(), count.as_ptr(), 0))
                });
            }
            let last = (0..n)
                .filter(|&k| count[k] > 0)
                .map(|k| first[k] as usize + count[k] as usize - 1)
                .max();
            if !self.arrays_fit(last) {
                return self.refuse(
                    "glMultiDrawArrays",
                    "an element is past an array's end".into(),
                    |c| call!(c, multi_draw_arrays(mode, first.as_ptr(), count.as_ptr(), 0)),
                );
            }
            call!(self, multi_draw_arrays(mode, first.as_ptr(), count.as_ptr(), drawcount));
        }
    };
    (multi_draw_elements $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn multi_draw_elements(&mut self, mode: GLenum, count: &[GLsizei], ty: GLenum, indices: &[ClientMemory], drawcount: GLsizei) {
            let n = drawcount.max(0) as usize;
            if count.len() < n || indices.len() < n {
                return self.refuse("glMultiDrawElements", format!("{n} draws, fewer counts or index blocks"), |c| {
                    call!(c, multi_draw_elements(mode, count.as_ptr(), ty, std::ptr::null(), 0))
                });
            }
            let pointers: Vec<*const c_void> = indices.iter().map(|b| b.as_ptr().cast()).collect();
            if count[..n].iter().any(|&c| c < 0) {
                // GL_INVALID_VALUE: Mesa reads no index.
                return call!(self, multi_draw_elements(mode, count.as_ptr(), ty, pointers.as_ptr(), drawcount));
            }
            for k in 0..n {
                if !self.elements_fit("glMultiDrawElements", count[k], ty, &indices[k], None, &mut |c| {
                    call!(c, multi_draw_elements(mode, count.as_ptr(), ty, std::ptr::null(), 0))
                }) {
                    return;
                }
            }
            call!(self, multi_draw_elements(mode, count.as_ptr(), ty, pointers.as_ptr(), drawcount));
        }
    };
    (call_lists $c:literal ($($p:ident : $k:ident $t:tt),*)) => {
        fn call_lists(&mut self, n: GLsizei, ty: GLenum, lists: &ClientMemory) {
            let size = match ty {
                0x1400 | 0x1401 => 1,              // GL_BYTE, GL_UNSIGNED_BYTE
                0x1402 | 0x1403 | 0x1407 => 2,     // GL_SHORT, GL_UNSIGNED_SHORT, GL_2_BYTES
                0x1408 => 3,                       // GL_3_BYTES
                0x1404..=0x1406 | 0x1409 => 4,     // GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_4_BYTES
                _ => 0,
            };
            if n > 0 && size > 0 && lists.len() < n as usize * size {
                return self.refuse(
                    "glCallLists",
                    format!("{n} names need {} bytes; the block holds {}", n as usize * size, lists.len()),
                    |c| call!(c, call_lists(0, ty, std::ptr::null())),
                );
            }
            call!(self, call_lists(n, ty, lists.as_ptr().cast()));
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
            if crate::client::mirrored($c) {
                let _ = minigl::Gl::$method(&mut self.mirror $(, $p)*);
            }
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

/// Calls a loaded entry point with raw arguments (the `mem` functions).
macro_rules! call {
    ($self:ident, $method:ident($($a:expr),*)) => {{
        if !$self.ensure_current() {
            return Default::default();
        }
        let Some(entry) = $self.fns.$method else {
            return Default::default();
        };
        // SAFETY: `entry` is the driver's entry point for this function, called with the
        // C types of its prototype while the context is current. Pointer arguments point
        // into client-memory blocks this context keeps alive while Mesa's state points
        // at them (`MesaContext::keep`), into slices checked to hold what Mesa reads, or
        // into blocks checked to hold every element the call reads (`arrays_fit`).
        unsafe { entry($($a),*) }
    }};
}

macro_rules! define_mesa_gl {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        /// The driver's entry point for every modelled GL function.
        #[derive(Clone, Copy)]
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

            fn utility_state(&mut self) -> &mut minigl::utility::UtilityState {
                &mut self.utility
            }
        }
    };
}

minigl::for_each_gl_function!(define_mesa_gl);

/// Resolves one C name; a missing GL function is an error.
fn load_entry(
    name: &'static str,
    lookup: &mut dyn FnMut(&'static str) -> Option<*const c_void>,
) -> Result<Option<*const c_void>, MesaError> {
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

impl MesaContext {
    /// Checks a `glDrawElements`-like call's indices and the array elements they name
    /// (and `end` for `glDrawRangeElements`, which Mesa may read up to); refuses it when
    /// either is past the end of its block. Invalid arguments pass: Mesa rejects them
    /// before it reads anything.
    fn elements_fit(
        &mut self,
        function: &'static str,
        count: GLsizei,
        ty: GLenum,
        indices: &ClientMemory,
        end: Option<GLuint>,
        zero: &mut dyn FnMut(&mut MesaContext),
    ) -> bool {
        let (size, clamp) = match ty {
            0x1401 => (1, 0xFF),     // GL_UNSIGNED_BYTE
            0x1403 => (2, 0xFFFF),   // GL_UNSIGNED_SHORT
            0x1405 => (4, u32::MAX), // GL_UNSIGNED_INT
            _ => return true,
        };
        if count <= 0 {
            return true;
        }
        let n = count as usize;
        let Some(bytes) = indices.get(0, n * size) else {
            self.refuse(
                function,
                format!(
                    "{n} indices need {} bytes; the block holds {}",
                    n * size,
                    indices.len()
                ),
                zero,
            );
            return false;
        };
        let max = bytes
            .chunks_exact(size)
            .map(|c| match size {
                1 => u32::from(c[0]),
                2 => u32::from(u16::from_ne_bytes([c[0], c[1]])),
                _ => u32::from_ne_bytes([c[0], c[1], c[2], c[3]]),
            })
            .chain(end.map(|e| e.min(clamp)))
            .max();
        if !self.arrays_fit(max.map(|m| m as usize)) {
            self.refuse(
                function,
                "an index names an element past an array's end".into(),
                zero,
            );
            return false;
        }
        true
    }
}
