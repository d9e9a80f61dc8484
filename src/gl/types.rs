//! The GL scalar types, as the GL 1.5 specification's Table 2.2 defines them.

/// Enumerated value.
pub type GLenum = u32;
/// Bit field.
pub type GLbitfield = u32;
/// Boolean (`GL_TRUE`/`GL_FALSE`).
pub type GLboolean = u8;
/// Signed 32-bit integer.
pub type GLint = i32;
/// Unsigned 32-bit integer.
pub type GLuint = u32;
/// Non-negative size.
pub type GLsizei = i32;
/// Signed 8-bit integer.
pub type GLbyte = i8;
/// Unsigned 8-bit integer.
pub type GLubyte = u8;
/// Signed 16-bit integer.
pub type GLshort = i16;
/// Unsigned 16-bit integer.
pub type GLushort = u16;
/// Single-precision float.
pub type GLfloat = f32;
/// Single-precision float clamped to [0, 1].
pub type GLclampf = f32;
/// Double-precision float.
pub type GLdouble = f64;
/// Double-precision float clamped to [0, 1].
pub type GLclampd = f64;
/// Signed integer the size of a pointer (buffer offsets, GL 1.5).
pub type GLintptr = isize;
/// Non-negative size the size of a pointer (buffer sizes, GL 1.5).
pub type GLsizeiptr = isize;
