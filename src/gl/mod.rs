//! GL's types and enumerants, named as in C (`GLenum`, `GL_POLYGON`), the list of every
//! GL 1.x function ([`registry`]), and the client memory that vertex arrays and
//! display-list names are read from.

pub mod enums;
pub mod memory;
pub mod registry;
pub mod types;

pub use enums::*;
pub use memory::ClientMemory;
pub use types::*;
