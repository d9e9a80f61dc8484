//! The idiomatic side of the API: GL errors as a Rust `Result`, typed primitive and
//! capability names, vertex arrays from slices ([`VertexArrays`]), and saving the picture. Everything here is a thin layer over the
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
    pub fn save_png(&mut self, path: impl AsRef<std::path::Path>) -> Result<(), image::ImageError> {
        self.to_image()
            .save_with_format(path, image::ImageFormat::Png)
    }
}

/// A C scalar type a vertex array can hold, with its GL type enum.
pub trait ArrayType: crate::gl::memory::MemoryValue {
    /// `GL_FLOAT` for `f32`, …
    const GL_TYPE: GLenum;
}

/// An index type of `glDrawElements`.
pub trait IndexType: ArrayType {}

macro_rules! array_types {
    ($($t:ty => $e:ident),*) => {$(
        impl ArrayType for $t {
            const GL_TYPE: GLenum = $e;
        }
    )*};
}
array_types!(f32 => GL_FLOAT, f64 => GL_DOUBLE, i8 => GL_BYTE, u8 => GL_UNSIGNED_BYTE,
    i16 => GL_SHORT, u16 => GL_UNSIGNED_SHORT, i32 => GL_INT, u32 => GL_UNSIGNED_INT);
impl IndexType for u8 {}
impl IndexType for u16 {}
impl IndexType for u32 {}

/// One array of a [`VertexArrays`] draw.
#[derive(Clone, Debug)]
struct ArraySpec {
    cap: GLenum,
    size: i32,
    ty: GLenum,
    memory: ClientMemory,
}

/// Vertex arrays given as Rust slices for one draw (GL 1.5 section 2.8), with no raw
/// pointers: the slices are read when the arrays are given, and the draw uses exactly
/// these arrays. The context's own array state is saved before the draw and restored
/// after it (`glPushClientAttrib`/`glPopClientAttrib`), so nothing leaks into later
/// draws. GL errors are reported by `glGetError` as for any call.
///
/// ```
/// use minigl::{gl::*, Context, Gl, GlArrays, Primitive};
/// let mut gl = Context::new(16, 16).unwrap();
/// let positions = [-1.0f32, -1.0, 1.0, -1.0, 0.0, 1.0];
/// let colours = [255u8, 0, 0, 0, 255, 0, 0, 0, 255];
/// gl.arrays()
///     .vertex(2, &positions)
///     .color(3, &colours)
///     .draw_elements(Primitive::Triangles, &[0u16, 1, 2]);
/// assert_eq!(gl.get_error(), GL_NO_ERROR);
/// assert!(!gl.client_arrays().vertex.enabled, "the array state is restored");
/// assert_ne!(&gl.color_buffer()[(8 * 16 + 8) * 4..][..4], &[0, 0, 0, 0]);
/// ```
pub struct VertexArrays<'g, G: crate::Gl + ?Sized> {
    gl: &'g mut G,
    arrays: Vec<ArraySpec>,
}

/// [`VertexArrays`] for every [`Gl`](crate::Gl): `gl.arrays().vertex(3, &p).draw_arrays(…)`.
pub trait GlArrays: crate::Gl {
    /// Starts a draw from vertex arrays given as slices.
    fn arrays(&mut self) -> VertexArrays<'_, Self> {
        VertexArrays {
            gl: self,
            arrays: Vec::new(),
        }
    }
}

impl<G: crate::Gl + ?Sized> GlArrays for G {}

impl<G: crate::Gl + ?Sized> VertexArrays<'_, G> {
    fn with<T: ArrayType>(mut self, cap: GLenum, size: i32, data: &[T]) -> Self {
        self.arrays.push(ArraySpec {
            cap,
            size,
            ty: T::GL_TYPE,
            memory: ClientMemory::from_slice(data),
        });
        self
    }

    /// `glVertexPointer(size, T, 0, data)`: `size` components a vertex.
    pub fn vertex<T: ArrayType>(self, size: i32, data: &[T]) -> Self {
        self.with(GL_VERTEX_ARRAY, size, data)
    }

    /// `glNormalPointer(T, 0, data)`: three components a vertex.
    pub fn normal<T: ArrayType>(self, data: &[T]) -> Self {
        self.with(GL_NORMAL_ARRAY, 3, data)
    }

    /// `glColorPointer(size, T, 0, data)`.
    pub fn color<T: ArrayType>(self, size: i32, data: &[T]) -> Self {
        self.with(GL_COLOR_ARRAY, size, data)
    }

    /// `glEdgeFlagPointer(0, data)`.
    pub fn edge_flag(self, data: &[bool]) -> Self {
        let bytes: Vec<u8> = data.iter().map(|&b| u8::from(b)).collect();
        self.with(GL_EDGE_FLAG_ARRAY, 1, &bytes)
    }

    /// Sets exactly these arrays, runs `draw`, restores the previous array state.
    fn run(self, draw: impl FnOnce(&mut G)) {
        let gl = self.gl;
        gl.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        for cap in [
            GL_VERTEX_ARRAY,
            GL_NORMAL_ARRAY,
            GL_COLOR_ARRAY,
            GL_EDGE_FLAG_ARRAY,
            GL_TEXTURE_COORD_ARRAY,
        ] {
            gl.disable_client_state(cap);
        }
        for a in &self.arrays {
            match a.cap {
                GL_VERTEX_ARRAY => gl.vertex_pointer(a.size, a.ty, 0, &a.memory),
                GL_NORMAL_ARRAY => gl.normal_pointer(a.ty, 0, &a.memory),
                GL_COLOR_ARRAY => gl.color_pointer(a.size, a.ty, 0, &a.memory),
                _ => gl.edge_flag_pointer(0, &a.memory),
            }
            gl.enable_client_state(a.cap);
        }
        draw(gl);
        gl.pop_client_attrib();
    }

    /// `glDrawArrays(mode, first, count)`.
    pub fn draw_arrays(self, mode: Primitive, first: i32, count: i32) {
        self.run(|gl| gl.draw_arrays(mode.into(), first, count));
    }

    /// `glDrawElements(mode, indices.len(), I, indices)`.
    pub fn draw_elements<I: IndexType>(self, mode: Primitive, indices: &[I]) {
        let block = ClientMemory::from_slice(indices);
        let count = i32::try_from(indices.len()).unwrap_or(i32::MAX);
        self.run(|gl| gl.draw_elements(mode.into(), count, I::GL_TYPE, &block));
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
