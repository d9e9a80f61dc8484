//! GL's types and enumerants, named as in C (`GLenum`, `GL_POLYGON`), and the list of
//! every GL 1.x function ([`registry`]).

pub mod enums;
pub mod registry;
pub mod types;

pub use enums::*;
pub use types::*;
