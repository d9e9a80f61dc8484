//! A parsed call stream: the data every replayer (minigl, Mesa) consumes.

/// One argument of a call, already checked against the function's [`Param`](super::Param).
#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    /// Enum, bitfield, boolean or any integer parameter (converted to the C type by the replayer).
    Int(i64),
    /// Float or double parameter (kept in f64; a `GLfloat` parameter is rounded to f32 on use).
    Float(f64),
    /// An input array, as f64 values (integers exactly representable).
    Array(Vec<f64>),
    /// An output array of a query: only its length.
    Out(usize),
    /// A block of client memory (vertex arrays, indices, list names).
    Memory(crate::gl::ClientMemory),
    /// Several blocks (`glMultiDrawElements`' indices).
    Memories(Vec<crate::gl::ClientMemory>),
}

/// One GL call of a stream.
#[derive(Clone, Debug, PartialEq)]
pub struct Call {
    /// Index into [`SIGNATURES`](super::SIGNATURES).
    pub func: &'static super::Signature,
    /// Arguments in C order, one per parameter.
    pub args: Vec<Arg>,
    /// 1-based source line (for a recorded call, its line in the written stream).
    pub line: usize,
    /// 1-based column of the function name on its line (1 for a recorded call).
    pub col: usize,
}

/// A parsed `.glt` stream.
#[derive(Clone, Debug, PartialEq)]
pub struct Stream {
    /// Framebuffer width (`@size`, default 256).
    pub width: u32,
    /// Framebuffer height (`@size`, default 256).
    pub height: u32,
    /// The calls, in order.
    pub calls: Vec<Call>,
}

/// The result of a query call, formatted identically by every replayer.
#[derive(Clone, Debug, PartialEq)]
pub enum QueryValue {
    /// glGetError.
    Error(u32),
    /// glIsEnabled, glGetBooleanv.
    Bools(Vec<bool>),
    /// glGetIntegerv, glGenLists.
    Ints(Vec<i64>),
    /// glGetFloatv, glGetDoublev, glGetLightfv, glGetMaterialfv, glGetClipPlane.
    Floats(Vec<f64>),
    /// glReadPixels, glGetPolygonStipple.
    Bytes(Vec<u8>),
    /// A C string (gluErrorString), `None` for `NULL`.
    Text(Option<String>),
    /// A return value and the output array the call wrote (gluProject).
    Returned(Box<QueryValue>, Box<QueryValue>),
}
