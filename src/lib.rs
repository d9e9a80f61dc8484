//! minigl: OpenGL 1.x fixed function over a software rasterizer.

pub mod api;
pub mod gl;
pub mod glt;
pub mod glu;

pub use api::Gl;
