//! The GL API layer: state, validation and error flags. Draw calls hand resolved
//! state to [`crate::pipeline`].

pub mod functions;

pub use functions::Gl;
