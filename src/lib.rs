//! minigl: OpenGL 1.x fixed function over a software rasterizer, checked pixel by
//! pixel against Mesa's llvmpipe.
//!
//! A [`Context`] owns an RGBA8 colour buffer and a 24-bit depth buffer. Every GL call
//! is a method of the [`Gl`] trait, named as in C without the `gl` prefix, so GL sample
//! code ports line by line. The GL API layer ([`api`]: state, validation, error flags)
//! is kept apart from the pipeline ([`pipeline`]: transform and lighting, assembly,
//! clipping, setup, rasterization, fragment operations).
//!
//! # The lecture's lit cube
//!
//! ```
//! use minigl::{gl::*, Context, Gl};
//!
//! let mut gl = Context::new(256, 256).unwrap();
//! gl.shade_model(GL_FLAT);
//! gl.enable(GL_DEPTH_TEST);
//! gl.clear_color(1.0, 1.0, 1.0, 1.0);
//! gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
//! gl.matrix_mode(GL_PROJECTION);
//! gl.load_identity();
//! gl.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 7.0);
//! gl.matrix_mode(GL_MODELVIEW);
//! gl.load_identity();
//! gl.materialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, &[0.0, 0.7, 0.0, 1.0]);
//! gl.lightfv(GL_LIGHT0, GL_AMBIENT, &[0.3, 0.3, 0.3, 1.0]);
//! gl.lightfv(GL_LIGHT0, GL_DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
//! gl.lightfv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 1.0, 0.0]);
//! gl.enable(GL_LIGHTING);
//! gl.enable(GL_LIGHT0);
//! gl.translatef(0.0, 0.0, -3.0);
//! gl.rotatef(20.0, 1.0, 0.0, 0.0);
//! gl.rotatef(20.0, 0.0, 1.0, 0.0);
//! // One face of the cube per (normal, four corners), each a GL_POLYGON.
//! let faces: [([f32; 3], [[f32; 3]; 4]); 6] = [
//!     ([0.0, 0.0, 1.0], [[-0.5, 0.5, 0.5], [-0.5, -0.5, 0.5], [0.5, -0.5, 0.5], [0.5, 0.5, 0.5]]),
//!     ([0.0, 0.0, -1.0], [[0.5, 0.5, -0.5], [0.5, -0.5, -0.5], [-0.5, -0.5, -0.5], [-0.5, 0.5, -0.5]]),
//!     ([-1.0, 0.0, 0.0], [[-0.5, 0.5, -0.5], [-0.5, -0.5, -0.5], [-0.5, -0.5, 0.5], [-0.5, 0.5, 0.5]]),
//!     ([1.0, 0.0, 0.0], [[0.5, 0.5, 0.5], [0.5, -0.5, 0.5], [0.5, -0.5, -0.5], [0.5, 0.5, -0.5]]),
//!     ([0.0, 1.0, 0.0], [[-0.5, 0.5, -0.5], [-0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [0.5, 0.5, -0.5]]),
//!     ([0.0, -1.0, 0.0], [[-0.5, -0.5, 0.5], [-0.5, -0.5, -0.5], [0.5, -0.5, -0.5], [0.5, -0.5, 0.5]]),
//! ];
//! for (n, corners) in faces {
//!     gl.begin(GL_POLYGON);
//!     gl.normal3f(n[0], n[1], n[2]);
//!     for v in corners {
//!         gl.vertex3f(v[0], v[1], v[2]);
//!     }
//!     gl.end();
//! }
//! gl.flush();
//! assert_eq!(gl.get_error(), GL_NO_ERROR);
//! // The front face, lit at n·L = 0.67: green = 255 · (0.2·0.7 + 0.3·0.7 + 0.5·0.7·n·L).
//! let centre = (128 * 256 + 128) * 4;
//! let px = &gl.color_buffer()[centre..centre + 4];
//! assert_eq!((px[0], px[2], px[3]), (0, 0, 255));
//! assert!(px[1] > 120 && px[1] < 160, "{px:?}");
//! let image = gl.to_image(); // top row first, ready for image::save
//! assert_eq!(image.dimensions(), (256, 256));
//! ```
#![warn(missing_docs)]

pub mod api;
pub mod framebuffer;
pub mod gl;
pub mod glt;
pub mod glu;
pub mod glut;
pub mod lecture;
pub mod math;
pub mod matrix;
pub mod pipeline;
pub mod probe;
pub mod profile;
pub mod utility;

pub use api::{
    ArrayType, Context, ContextError, Gl, GlArrays, GlError, IndexType, MemoryError, Primitive,
    Unmodelled, UnmodelledPolicy, VertexArrays,
};
pub use profile::Profile;
