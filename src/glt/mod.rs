//! `.glt` call streams: parse, write, replay and record (see `shared/spec/callstream.md`).

mod call;
mod signature;

pub use call::{Arg, Call, QueryValue, Stream};
pub use signature::{
    get_count, pname_count, signature, Count, Elem, Param, Ret, Signature, SIGNATURES, UNMODELLED,
};
