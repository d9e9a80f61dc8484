//! `.glt` call streams: parse, write, replay and record (the format: `docs/glt.md`).

mod call;
mod error;
mod format;
mod forms;
mod memory;
pub use memory::{encode as encode_value, record as memory_record};
mod parse;
pub(crate) mod recorder;
mod replay;
mod signature;
mod utility;
mod write;

pub use call::{Arg, Call, QueryValue, Stream};
pub use error::{ParseError, ParseErrorKind, ReplayError, UnmodelledCall};
pub use format::{format_f32, format_f64, format_query};
pub use forms::queries_agree;
pub use parse::{parse, parse_file, DEFAULT_SIZE, MAX_READ_PIXELS, MAX_SIZE};
pub(crate) use recorder::record_arg;
pub use recorder::{make_call, Recorder};
pub use replay::{replay, replay_call, replay_minigl};
pub use signature::{
    get_count, is_unmodelled, pname_count, signature, Count, Elem, Layout, Param, Ret, Signature,
    GLU_FUNCTIONS, SIGNATURES,
};
pub use utility::MAX_STREAM_LOOPS;
pub use write::{write, write_call};
