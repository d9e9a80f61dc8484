//! `.glt` call streams: parse, write, replay and record (see `shared/spec/callstream.md`).

mod call;
mod error;
mod format;
mod forms;
mod parse;
mod recorder;
mod replay;
mod signature;
mod write;

pub use call::{Arg, Call, QueryValue, Stream};
pub use error::{ParseError, ParseErrorKind, ReplayError, UnmodelledCall};
pub use format::{format_f32, format_f64, format_query};
pub use forms::queries_agree;
pub use parse::{parse, parse_file, DEFAULT_SIZE, MAX_READ_PIXELS, MAX_SIZE};
pub use recorder::Recorder;
pub use replay::{replay, replay_call, replay_minigl};
pub use signature::{
    get_count, is_unmodelled, pname_count, signature, Count, Elem, Param, Ret, Signature,
    GLU_FUNCTIONS, SIGNATURES,
};
pub use write::{write, write_call};
