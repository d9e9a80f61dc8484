//! minigl: OpenGL 1.x fixed function over a software rasterizer.

pub mod api;
pub mod framebuffer;
pub mod gl;
pub mod glt;
pub mod glu;
pub mod math;
pub mod pipeline;
pub mod lecture;

pub use api::{Context, ContextError, Gl, Unmodelled};
