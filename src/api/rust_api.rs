//! The idiomatic side of the API: GL errors as a Rust `Result`, typed primitive and
//! capability names, and saving the picture. Everything here is a thin layer over the
//! GL-named [`Gl`](crate::Gl) methods, which stay the reference.

use super::context::Context;
use crate::gl::*;
use crate::Gl;

/// A GL error flag (GL 1.5 section 2.5, Table 2.3) as a Rust error.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    /// `GL_INVALID_ENUM`: an enum argument out of range; the call was ignored.
    InvalidEnum,
    /// `GL_INVALID_VALUE`: a numeric argument out of range; the call was ignored.
    InvalidValue,
    /// `GL_INVALID_OPERATION`: the call is illegal in the current state (e.g. between
    /// `glBegin` and `glEnd`); it was ignored.
    InvalidOperation,
    /// `GL_STACK_OVERFLOW`: `glPushMatrix` on a full stack.
    StackOverflow,
    /// `GL_STACK_UNDERFLOW`: `glPopMatrix` on a stack of one.
    StackUnderflow,
    /// `GL_OUT_OF_MEMORY`: a primitive too large to hold; it was not drawn.
    OutOfMemory,
}

impl GlError {
    /// The error for a `glGetError` value, `None` for `GL_NO_ERROR` (or an unknown value).
    pub fn from_gl(e: GLenum) -> Option<GlError> {
        Some(match e {
            GL_INVALID_ENUM => GlError::InvalidEnum,
            GL_INVALID_VALUE => GlError::InvalidValue,
            GL_INVALID_OPERATION => GlError::InvalidOperation,
            GL_STACK_OVERFLOW => GlError::StackOverflow,
            GL_STACK_UNDERFLOW => GlError::StackUnderflow,
            GL_OUT_OF_MEMORY => GlError::OutOfMemory,
            _ => return None,
        })
    }

    /// The GL enum of this error.
    pub fn to_gl(self) -> GLenum {
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }
}

impl std::fmt::Display for GlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(enum_name(self.to_gl()).unwrap_or("GL error"))
    }
}

impl std::error::Error for GlError {}

/// The ten `glBegin` primitives (GL 1.5 section 2.6.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Primitive {
    /// `GL_POINTS`
    Points,
    /// `GL_LINES`
    Lines,
    /// `GL_LINE_LOOP`
    LineLoop,
    /// `GL_LINE_STRIP`
    LineStrip,
    /// `GL_TRIANGLES`
    Triangles,
    /// `GL_TRIANGLE_STRIP`
    TriangleStrip,
    /// `GL_TRIANGLE_FAN`
    TriangleFan,
    /// `GL_QUADS`
    Quads,
    /// `GL_QUAD_STRIP`
    QuadStrip,
    /// `GL_POLYGON`
    Polygon,
}

impl From<Primitive> for GLenum {
    fn from(p: Primitive) -> GLenum {
        match p {
            Primitive::Points => GL_POINTS,
            Primitive::Lines => GL_LINES,
            Primitive::LineLoop => GL_LINE_LOOP,
            Primitive::LineStrip => GL_LINE_STRIP,
            Primitive::Triangles => GL_TRIANGLES,
            Primitive::TriangleStrip => GL_TRIANGLE_STRIP,
            Primitive::TriangleFan => GL_TRIANGLE_FAN,
            Primitive::Quads => GL_QUADS,
            Primitive::QuadStrip => GL_QUAD_STRIP,
            Primitive::Polygon => GL_POLYGON,
        }
    }
}

impl Context {
    /// Records `error` as a GL command does (kept unless an earlier error is unread), for
    /// a window-system layer that rejects a call before it reaches minigl (e.g. a null
    /// pointer handed to a C entry point).
    pub fn report_error(&mut self, error: GlError) {
        self.set_error(error.to_gl());
    }

    /// The error flag without reading it (`glGetError` would return and clear it).
    pub fn pending_error(&self) -> GLenum {
        self.error
    }

    /// Reads and clears the error flag: `Err` with the first error since the last read.
    pub fn check_error(&mut self) -> Result<(), GlError> {
        match GlError::from_gl(self.get_error()) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Draws one primitive: `glBegin(primitive)`, the calls `vertices` makes, `glEnd()`,
    /// then reports the first GL error of the whole sequence.
    ///
    /// ```
    /// use minigl::{Context, Gl, Primitive};
    /// let mut gl = Context::new(16, 16).unwrap();
    /// gl.primitive(Primitive::Triangles, |gl| {
    ///     gl.vertex2f(-1.0, -1.0);
    ///     gl.vertex2f(1.0, -1.0);
    ///     gl.vertex2f(0.0, 1.0);
    /// })
    /// .unwrap();
    /// assert_eq!(&gl.color_buffer()[(8 * 16 + 8) * 4..][..4], &[255, 255, 255, 255]);
    /// ```
    pub fn primitive(
        &mut self,
        primitive: Primitive,
        vertices: impl FnOnce(&mut Self),
    ) -> Result<(), GlError> {
        self.begin(primitive.into());
        vertices(self);
        self.end();
        self.check_error()
    }

    /// Writes the colour buffer as an RGBA PNG, top row first.
    pub fn save_png(&self, path: impl AsRef<std::path::Path>) -> Result<(), image::ImageError> {
        self.to_image()
            .save_with_format(path, image::ImageFormat::Png)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_round_trip_and_read_once() {
        for e in [
            GlError::InvalidEnum,
            GlError::InvalidValue,
            GlError::InvalidOperation,
            GlError::StackOverflow,
            GlError::StackUnderflow,
            GlError::OutOfMemory,
        ] {
            assert_eq!(GlError::from_gl(e.to_gl()), Some(e));
        }
        let mut gl = Context::new(4, 4).unwrap();
        gl.pop_matrix();
        assert_eq!(gl.check_error(), Err(GlError::StackUnderflow));
        assert_eq!(gl.check_error(), Ok(()));
        assert_eq!(GlError::InvalidEnum.to_string(), "GL_INVALID_ENUM");
    }

    #[test]
    fn primitive_reports_errors_inside() {
        let mut gl = Context::new(4, 4).unwrap();
        let r = gl.primitive(Primitive::Points, |gl| gl.matrix_mode(GL_PROJECTION));
        assert_eq!(r, Err(GlError::InvalidOperation));
        assert_eq!(u32::from(Primitive::Polygon), GL_POLYGON);
    }

    #[test]
    fn save_png_writes_a_decodable_image() {
        let mut gl = Context::new(3, 2).unwrap();
        gl.clear_color(1.0, 0.0, 0.0, 1.0);
        gl.clear(GL_COLOR_BUFFER_BIT);
        let path = std::env::temp_dir().join(format!("minigl-save-{}.png", std::process::id()));
        gl.save_png(&path).unwrap();
        let img = image::open(&path).unwrap().to_rgba8();
        std::fs::remove_file(&path).ok();
        assert_eq!(img.dimensions(), (3, 2));
        assert_eq!(img.get_pixel(2, 1).0, [255, 0, 0, 255]);
    }
}
