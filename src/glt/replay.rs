//! Replaying a [`Stream`] on any [`Gl`]: each [`Call`] becomes the matching
//! trait method with its arguments converted to the C types, and each query
//! prints one line with [`format_query`].

use super::error::{ReplayError, UnmodelledCall};
use super::format::format_query;
use super::{Arg, Call, Elem, Param, QueryValue, Ret, Stream};
use crate::gl::types::*;
use crate::Gl;

/// Largest output array a replay allocates (a hand-built [`Stream`] may ask for more;
/// [`parse`](super::parse) never does).
const MAX_OUT: usize = 1 << 28;

/// A C scalar type an [`Arg`] converts to.
trait Scalar: Copy + Default {
    fn from_f64(v: f64) -> Self;
    fn from_i64(v: i64) -> Self;
    fn to_f64(self) -> f64;
    fn from_arg(a: Option<&Arg>) -> Self {
        match a {
            Some(Arg::Int(v)) => Self::from_i64(*v),
            Some(Arg::Float(v)) => Self::from_f64(*v),
            _ => Self::default(),
        }
    }
}

macro_rules! scalar {
    ($($t:ty),*) => {$(
        impl Scalar for $t {
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            fn from_i64(v: i64) -> Self {
                v as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
        }
    )*};
}
scalar!(f32, f64, i32, u32, i16, u16, i8, u8);

/// The values of an input array argument, converted (missing values are 0).
fn array_vec<T: Scalar>(a: Option<&Arg>) -> Vec<T> {
    match a {
        Some(Arg::Array(v)) => v.iter().map(|&x| T::from_f64(x)).collect(),
        _ => Vec::new(),
    }
}

fn array_fixed<T: Scalar, const N: usize>(a: Option<&Arg>) -> [T; N] {
    let mut out = [T::default(); N];
    if let Some(Arg::Array(v)) = a {
        for (o, &x) in out.iter_mut().zip(v) {
            *o = T::from_f64(x);
        }
    }
    out
}

fn out_vec<T: Scalar>(a: Option<&Arg>) -> Vec<T> {
    match a {
        Some(Arg::Out(n)) => vec![T::default(); (*n).min(MAX_OUT)],
        _ => Vec::new(),
    }
}

/// The query value of an output array whose elements are `elem`.
fn out_value<T: Scalar>(buf: &[T], elem: Elem) -> QueryValue {
    let f = buf.iter().map(|x| x.to_f64());
    match elem {
        Elem::F32 | Elem::F64 => QueryValue::Floats(f.collect()),
        Elem::Bool => QueryValue::Bools(f.map(|x| x != 0.0).collect()),
        Elem::U8 => QueryValue::Bytes(f.map(|x| x as u8).collect()),
        Elem::I32 | Elem::I16 | Elem::I8 | Elem::U16 | Elem::U32 => {
            QueryValue::Ints(f.map(|x| x as i64).collect())
        }
    }
}

/// A function's return value as a query value.
trait RetValue {
    fn query(self, ret: Ret) -> Option<QueryValue>;
}

impl RetValue for () {
    fn query(self, _: Ret) -> Option<QueryValue> {
        None
    }
}

impl RetValue for u8 {
    fn query(self, _: Ret) -> Option<QueryValue> {
        Some(QueryValue::Bools(vec![self != 0]))
    }
}

impl RetValue for Option<String> {
    fn query(self, _: Ret) -> Option<QueryValue> {
        Some(QueryValue::Text(self))
    }
}

impl RetValue for u32 {
    fn query(self, ret: Ret) -> Option<QueryValue> {
        Some(match ret {
            Ret::Bool => QueryValue::Bools(vec![self != 0]),
            Ret::UInt => QueryValue::Ints(vec![i64::from(self)]),
            _ => QueryValue::Error(self),
        })
    }
}

/// GLU's `GLint` results (`gluProject`): `GL_TRUE` or `GL_FALSE`.
impl RetValue for i32 {
    fn query(self, _: Ret) -> Option<QueryValue> {
        Some(QueryValue::Bools(vec![self != 0]))
    }
}

/// A C string result, `None` for `NULL`.
impl RetValue for Option<&'static str> {
    fn query(self, _: Ret) -> Option<QueryValue> {
        Some(QueryValue::Text(self.map(str::to_string)))
    }
}

/// The query value of a call that returned `ret` (if anything) and wrote `out`.
fn with_out(ret: Option<QueryValue>, out: QueryValue) -> QueryValue {
    match ret {
        Some(r) => QueryValue::Returned(Box::new(r), Box::new(out)),
        None => out,
    }
}

fn out_elem(call: &Call) -> Elem {
    call.func
        .params
        .iter()
        .find_map(|p| match p {
            Param::Out(e, _) => Some(*e),
            _ => None,
        })
        .unwrap_or(Elem::F32)
}

/// Binds a parameter's argument to a local of its C type.
macro_rules! bind_arg {
    (val $t:tt, $a:expr) => {
        <$t as Scalar>::from_arg($a)
    };
    (in [$t:ty; $n:literal], $a:expr) => {
        array_fixed::<$t, $n>($a)
    };
    (in [$t:ty], $a:expr) => {
        array_vec::<$t>($a)
    };
    (out [$t:ty; $n:literal], $a:expr) => {
        [<$t>::default(); $n]
    };
    (out [$t:ty], $a:expr) => {
        out_vec::<$t>($a)
    };
    (mem $t:tt, $a:expr) => {
        match $a {
            Some(Arg::Memory(m)) => m.clone(),
            _ => $crate::gl::ClientMemory::default(),
        }
    };
    (mems $t:tt, $a:expr) => {
        match $a {
            Some(Arg::Memories(m)) => m.clone(),
            _ => Vec::new(),
        }
    };
}

/// Passes a bound local to the trait method.
macro_rules! pass_arg {
    (val $t:tt, $v:ident) => {
        $v
    };
    (in [$t:ty; $n:literal], $v:ident) => {
        &$v
    };
    (in [$t:ty], $v:ident) => {
        &$v[..]
    };
    (out [$t:ty; $n:literal], $v:ident) => {
        &mut $v
    };
    (out [$t:ty], $v:ident) => {
        &mut $v[..]
    };
    (mem $t:tt, $v:ident) => {
        &$v
    };
    (mems $t:tt, $v:ident) => {
        &$v[..]
    };
}

/// Reads back an output local after the call.
macro_rules! collect_out {
    (out $t:tt, $v:ident, $q:ident, $e:expr) => {
        $q = Some(with_out($q.take(), out_value(&$v[..], $e)));
    };
    ($kind:ident $t:tt, $v:ident, $q:ident, $e:expr) => {};
}

/// A `match` over the calls of one function list: `Some(query)` when `$call`
/// is one of them (after calling it on `$gl`), `None` otherwise.
macro_rules! replay_match {
    ($call:ident, $gl:ident; $($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*);)*) => {{
        let mut args = $call.args.iter();
        match $call.func.name {
            $($cname => {
                $(let mut $p = bind_arg!($kind $t, args.next());)*
                let ret = $gl.$method($(pass_arg!($kind $t, $p)),*);
                let mut query = RetValue::query(ret, $call.func.ret);
                $(collect_out!($kind $t, $p, query, out_elem($call));)*
                Some(query)
            })*
            _ => None,
        }
    }};
}

macro_rules! define_replay_gl {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        /// Replays `call` if it is a GL call.
        #[allow(unused_mut, unused_variables, unused_assignments, clippy::let_unit_value)]
        fn replay_gl<G: Gl + ?Sized>(call: &Call, gl: &mut G) -> Option<Option<QueryValue>> {
            replay_match!(call, gl; $($method $cname ($($p : $kind $t),*);)*)
        }
    };
}

macro_rules! define_replay_utility {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)? => $imp:path;)*) => {
        /// Replays `call` if it is a GLU or GLUT call.
        #[allow(unused_mut, unused_variables, unused_assignments, clippy::let_unit_value)]
        fn replay_utility<G: Gl + ?Sized>(call: &Call, gl: &mut G) -> Option<Option<QueryValue>> {
            replay_match!(call, gl; $($method $cname ($($p : $kind $t),*);)*)
        }
    };
}

crate::for_each_gl_function!(define_replay_gl);
crate::for_each_utility_function!(define_replay_utility);

/// Replays one call on `gl`; returns its query line (see [`format_query`]) when
/// the call is a query.
///
/// Arguments convert to the C types as a C compiler would (`as f32` for a
/// `GLfloat`, `as i16` for a `GLshort`, …); a [`Call`] built by hand with
/// missing arguments gets zeros, never a panic. GLU and GLUT calls replay as
/// the `Gl`'s `glu_*`/`glut_*` methods, which issue their GL calls on `gl`.
pub fn replay_call<G: Gl + ?Sized>(call: &Call, gl: &mut G) -> Option<String> {
    let sized;
    let call = match read_pixels_sized(call, gl) {
        Some(c) => {
            sized = c;
            &sized
        }
        None => call,
    };
    let value = replay_gl(call, gl)
        .or_else(|| replay_utility(call, gl))
        .flatten();
    value.map(|v| format_query(call, &v))
}

/// A `glReadPixels` of `GL_RGBA`/`GL_UNSIGNED_BYTE` with its output array sized by the
/// pack modes current in `gl` (a stream's array is the tightly packed size, which
/// `glPixelStorei(GL_PACK_*)` can change); `None` for any other call.
fn read_pixels_sized<G: Gl + ?Sized>(call: &Call, gl: &mut G) -> Option<Call> {
    if call.func.name != "glReadPixels" {
        return None;
    }
    let int = |i: usize| match call.args.get(i) {
        Some(Arg::Int(v)) => Some(*v),
        _ => None,
    };
    let rgba = int(4) == Some(i64::from(crate::gl::GL_RGBA))
        && int(5) == Some(i64::from(crate::gl::GL_UNSIGNED_BYTE));
    let (w, h) = (int(2)?, int(3)?);
    if !rgba || w <= 0 || h <= 0 {
        return None;
    }
    let n = gl.read_pixels_len(w as GLsizei, h as GLsizei).min(MAX_OUT);
    let mut sized = call.clone();
    if let Some(out) = sized.args.get_mut(6) {
        *out = Arg::Out(n);
    }
    Some(sized)
}

/// Replays every call of `stream` on `gl`, in order; returns the query lines.
///
/// GL errors in the stream (`GL_INVALID_ENUM`, …) are GL's business: they set
/// the error flag and replay goes on.
pub fn replay<G: Gl + ?Sized>(stream: &Stream, gl: &mut G) -> Vec<String> {
    stream
        .calls
        .iter()
        .filter_map(|call| replay_call(call, gl))
        .collect()
}

/// Replays `stream` on a new minigl [`Context`](crate::Context) of the
/// stream's size; returns the context (its colour buffer is the result) and
/// the query lines.
///
/// A stream with calls outside the modelled subset
/// ([`Gl::unmodelled_calls`](crate::Gl::unmodelled_calls)) is replayed to its end
/// and refused with every such call listed ([`ReplayError::Unmodelled`]; name the
/// file with [`ReplayError::in_file`]).
pub fn replay_minigl(stream: &Stream) -> Result<(crate::Context, Vec<String>), ReplayError> {
    let mut ctx = crate::Context::new(stream.width, stream.height).map_err(ReplayError::Context)?;
    let (lines, calls, memory) = replay_collecting(stream, &mut ctx);
    if !calls.is_empty() {
        return Err(ReplayError::Unmodelled {
            file: String::new(),
            calls,
        });
    }
    if let Some((line, error)) = memory {
        return Err(ReplayError::ClientMemory { line, error });
    }
    Ok((ctx, lines))
}

/// What replaying a stream on a context found besides its query lines.
type Collected = (
    Vec<String>,
    Vec<UnmodelledCall>,
    Option<(usize, crate::api::MemoryError)>,
);

/// Replays every call on `ctx`; returns the query lines, the calls that asked for
/// unmodelled GL, each with its stream position, and the first draw that would have
/// read past its client memory, with its stream line.
fn replay_collecting(stream: &Stream, ctx: &mut crate::Context) -> Collected {
    let mut lines = Vec::new();
    let mut refused = Vec::new();
    let mut memory = None;
    for call in &stream.calls {
        if let Some(line) = replay_call(call, ctx) {
            lines.push(line);
        }
        for u in ctx.unmodelled.drain(..) {
            refused.push(UnmodelledCall {
                line: call.line,
                col: call.col,
                what: format!("{}({})", u.function, u.what),
            });
        }
        if memory.is_none() {
            memory = ctx.memory_error().map(|m| (call.line, m.clone()));
        }
    }
    (lines, refused, memory)
}

/// The calls of `stream` that ask minigl for GL outside the modelled subset, found by
/// replaying it on a 1×1 context (what is modelled does not depend on the size).
pub(crate) fn unmodelled_in(stream: &Stream) -> Vec<UnmodelledCall> {
    match crate::Context::new(1, 1) {
        Ok(mut ctx) => replay_collecting(stream, &mut ctx).1,
        Err(_) => Vec::new(),
    }
}
