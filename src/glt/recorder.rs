//! [`Recorder`]: a [`Gl`] that forwards every call to another `Gl` and keeps it
//! as a [`Call`], so a running program becomes a `.glt` stream.

use super::parse::{array_len, out_len};
use super::{signature, Arg, Call, Param, Stream};
use crate::gl::types::*;
use crate::Gl;

/// Wraps a [`Gl`], forwarding each call to it and recording it.
///
/// A GLU or GLUT call made through the recorder's own methods
/// (`rec.glu_sphere(…)`, `rec.glut_solid_teapot(…)`) is recorded as that one call,
/// as the program wrote it; the wrapped `Gl` issues the GL calls it stands for, and
/// so does every replay of the stream. The free functions of [`crate::glu`] and
/// [`crate::glut`] called on a recorder (`glu::sphere(&mut rec, …)`) record the GL
/// calls themselves instead.
///
/// ```
/// use minigl::glt::{Recorder, write};
/// # use minigl::Gl;
/// # fn draw<G: Gl>(gl: &mut G) { gl.clear(minigl::gl::GL_COLOR_BUFFER_BIT); }
/// # fn demo<G: Gl>(backend: G) {
/// let mut rec = Recorder::new(backend);
/// draw(&mut rec);
/// let text = write(&rec.stream(256, 256));
/// # }
/// ```
///
/// Each recorded call's `line` is the line it has in [`write`](super::write)'s
/// text of the recorded stream (`@size` is line 1, call `i` is line `i + 2`),
/// so replaying the written file prints the same query lines as replaying the
/// recorded stream.
///
/// A pname-sized input array is recorded with the values GL reads (a longer
/// slice is cut to the pname's count); an output array is recorded by the
/// length a stream gives it ([`Arg::Out`]), whatever the slice passed.
#[derive(Clone, Debug, Default)]
pub struct Recorder<G: Gl> {
    inner: G,
    calls: Vec<Call>,
    /// Calls handed out by [`Recorder::take_calls`].
    taken: usize,
}

impl<G: Gl> Recorder<G> {
    /// Starts recording in front of `inner`.
    pub fn new(inner: G) -> Self {
        Recorder {
            inner,
            calls: Vec::new(),
            taken: 0,
        }
    }

    /// The calls recorded so far.
    pub fn calls(&self) -> &[Call] {
        &self.calls
    }

    /// The recorded calls as a stream of the given framebuffer size.
    pub fn stream(&self, width: u32, height: u32) -> Stream {
        Stream {
            width,
            height,
            calls: self.calls.clone(),
        }
    }

    /// The wrapped `Gl`.
    pub fn inner(&self) -> &G {
        &self.inner
    }

    /// The wrapped `Gl`, mutably (calls made on it directly are not recorded).
    pub fn inner_mut(&mut self) -> &mut G {
        &mut self.inner
    }

    /// Takes the calls recorded so far, leaving none (for writing a long recording as it
    /// goes); later calls keep their line numbers counted from the start.
    pub fn take_calls(&mut self) -> Vec<Call> {
        self.taken += self.calls.len();
        std::mem::take(&mut self.calls)
    }

    /// Ends recording and gives back the wrapped `Gl`.
    pub fn into_inner(self) -> G {
        self.inner
    }

    /// Ends recording and gives back the wrapped `Gl` and the recorded stream.
    pub fn finish(self, width: u32, height: u32) -> (G, Stream) {
        (
            self.inner,
            Stream {
                width,
                height,
                calls: self.calls,
            },
        )
    }

    fn record(&mut self, name: &str, args: Vec<Arg>) {
        if let Some(mut call) = make_call(name, args) {
            call.line = self.taken + self.calls.len() + 2;
            self.calls.push(call);
        }
    }
}

/// The [`Call`] of function `name` with the arguments a program passed: a pname-sized
/// input array cut to the values GL reads, an output array as the length a stream gives
/// it. `None` for a name that is not modelled. The call's line is 0.
pub fn make_call(name: &str, mut args: Vec<Arg>) -> Option<Call> {
    let func = signature(name)?;
    for i in 0..func.params.len() {
        match func.params[i] {
            Param::Array(..) => {
                if let Some(n) = array_len(func, &args, i) {
                    if let Some(Arg::Array(v)) = args.get_mut(i) {
                        v.truncate(n);
                    }
                }
            }
            Param::Out(..) => {
                let n = out_len(func, &args, i);
                if let Some(a) = args.get_mut(i) {
                    *a = Arg::Out(n);
                }
            }
            _ => {}
        }
    }
    Some(Call {
        func,
        args,
        line: 0,
        col: 1,
    })
}

/// A C value as a recorded [`Arg`].
pub(crate) trait Record {
    fn arg(self) -> Arg;
    fn num(self) -> f64;
}

macro_rules! record_int {
    ($($t:ty),*) => {$(
        impl Record for $t {
            fn arg(self) -> Arg {
                Arg::Int(i64::from(self))
            }
            fn num(self) -> f64 {
                f64::from(self)
            }
        }
    )*};
}
record_int!(i32, u32, i16, u16, i8, u8);

macro_rules! record_float {
    ($($t:ty),*) => {$(
        impl Record for $t {
            fn arg(self) -> Arg {
                Arg::Float(f64::from(self))
            }
            fn num(self) -> f64 {
                f64::from(self)
            }
        }
    )*};
}
record_float!(f32, f64);

/// A method parameter as a recorded [`Arg`], by its kind in
/// [`for_each_gl_function!`](crate::for_each_gl_function).
macro_rules! record_arg {
    (val $t:tt, $v:ident) => {
        $crate::glt::recorder::Record::arg($v)
    };
    (in $t:tt, $v:ident) => {
        $crate::glt::Arg::Array(
            $v.iter()
                .map(|x| $crate::glt::recorder::Record::num(*x))
                .collect(),
        )
    };
    (out $t:tt, $v:ident) => {
        $crate::glt::Arg::Out($v.len())
    };
    (mem $t:tt, $v:ident) => {
        $crate::glt::Arg::Memory($v.clone())
    };
    (mems $t:tt, $v:ident) => {
        $crate::glt::Arg::Memories($v.to_vec())
    };
}
pub(crate) use record_arg;

/// One recording method per function of a list (GL or GLU/GLUT).
macro_rules! record_methods {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        $(
            fn $method(&mut self $(, $p: $crate::gl_param_type!($kind $t))*) $(-> $ret)? {
                let args = vec![$(record_arg!($kind $t, $p)),*];
                self.record($cname, args);
                self.inner.$method($($p),*)
            }
        )*
    };
}

/// GLU and GLUT calls are recorded as themselves: the wrapped `Gl` issues their GL
/// calls (unrecorded), and replaying the stream issues them again.
macro_rules! record_utility_methods {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)? => $imp:path;)*) => {
        record_methods! { $($method $cname ($($p : $kind $t),*) $(-> $ret)?;)* }
    };
}

macro_rules! define_recorder {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        #[allow(clippy::too_many_arguments)]
        impl<G: Gl> Gl for Recorder<G> {
            fn unmodelled_calls(&self) -> &[crate::Unmodelled] {
                self.inner.unmodelled_calls()
            }
            fn unmodelled_count(&self) -> usize {
                self.inner.unmodelled_count()
            }
            fn read_pixels_len(&mut self, width: GLsizei, height: GLsizei) -> usize {
                self.inner.read_pixels_len(width, height)
            }
            record_methods! { $($method $cname ($($p : $kind $t),*) $(-> $ret)?;)* }

            fn utility_state(&mut self) -> &mut $crate::utility::UtilityState {
                self.inner.utility_state()
            }

            crate::for_each_utility_function!(record_utility_methods);
        }
    };
}

crate::for_each_gl_function!(define_recorder);
