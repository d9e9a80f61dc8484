//! The GL API layer: state, validation and error flags. Draw calls hand resolved
//! state to [`crate::pipeline`].
//!
//! - [`context`]: the [`Context`], errors, `glBegin`/`glEnd`, vertices
//! - [`transform`]: matrices, viewport, depth range, clip planes (GL 1.5 section 2.10-2.12)
//! - [`lighting`]: lights, light model, materials (section 2.14)
//! - [`raster_state`]: rasterization and fragment state, `glClear` (chapters 3-4)
//! - [`query`]: enables and `glGet*` (chapter 6)
//! - [`attrib`]: the attribute stack (`glPushAttrib`, `glPopAttrib`)
//! - [`pixels`]: pixel storage, draw and read buffers, `glReadPixels`, the stipple's transfer
//! - [`strings`]: the strings of `glGetString`
//! - [`vertex_array`], [`array_draw`]: vertex arrays and drawing from them (section 2.8)
//! - [`display_list`]: display lists (section 5.4); [`dispatch`] compiles calls into them
//! - [`immediate`]: where Mesa's immediate-mode buffer cuts long primitives
//! - [`resolve`]: GL state → the pipeline's per-draw inputs
//! - [`rust_api`]: GL errors as `Result`, typed primitives, saving PNGs

pub mod array_draw;
pub mod attrib;
pub mod context;
mod dispatch;
pub mod display_list;
pub mod functions;
pub mod get;
mod gl_impl;
pub mod immediate;
pub mod lighting;
pub mod pixels;
pub mod query;
pub mod raster_state;
pub mod resolve;
pub mod rust_api;
pub mod state;
pub mod strings;
pub mod transform;
pub mod vertex_array;

pub use context::{
    Context, ContextError, MemoryError, Unmodelled, UnmodelledPolicy, MAX_UNMODELLED_KEPT,
};
pub use functions::Gl;
pub use rust_api::{ArrayType, GlArrays, GlError, IndexType, Primitive, VertexArrays};
