//! minigl: OpenGL 1.x fixed function over a software rasterizer.

pub mod api;
pub mod gl;
pub mod glt;
pub mod glu;
pub mod lecture;

pub use api::Gl;
