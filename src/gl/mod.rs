//! GL's types and enumerants, named as in C (`GLenum`, `GL_POLYGON`).

pub mod enums;
pub mod types;

pub use enums::*;
pub use types::*;
