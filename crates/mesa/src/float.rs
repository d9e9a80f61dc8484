//! Mesa's colours before quantization: a stream replayed into a framebuffer object with
//! an `GL_RGBA32F` colour buffer (and `GL_DEPTH24_STENCIL8` depth) in the frame of the
//! RGBA8 pbuffer ([`crate::frame`]), read back as floats; and the same replay in
//! feedback mode (GL 1.5 section 5.3), which lists the primitives after Mesa's clipper
//! with their window positions and colours.
//!
//! Quantizing the float colours as llvmpipe stores RGBA8 (clamp to [0, 1], `c * 255`
//! in single precision, rounded half to even) gives the pbuffer's bytes for streams
//! without blending or logic ops: those read back the stored colour, which in the
//! float buffer is not quantized.

use crate::frame::{FrameFlip, ViewportLimits};
use crate::{MesaContext, MesaError, MesaOptions};
use minigl::gl::types::*;
use minigl::Gl;
use std::ffi::c_void;

const GL_FRAMEBUFFER: GLenum = 0x8D40;
const GL_RENDERBUFFER: GLenum = 0x8D41;
const GL_RGBA32F: GLenum = 0x8814;
const GL_DEPTH24_STENCIL8: GLenum = 0x88F0;
const GL_COLOR_ATTACHMENT0: GLenum = 0x8CE0;
const GL_DEPTH_STENCIL_ATTACHMENT: GLenum = 0x821A;
const GL_FRAMEBUFFER_COMPLETE: GLenum = 0x8CD5;
const GL_CLAMP_READ_COLOR: GLenum = 0x891C;
const GL_FLOAT: GLenum = 0x1406;
const GL_RGBA: GLenum = 0x1908;
const GL_FALSE: GLenum = 0;
const GL_MAX_VIEWPORT_DIMS: GLenum = 0x0D3A;
const GL_VIEWPORT_BOUNDS_RANGE: GLenum = 0x825D;
const GL_FEEDBACK: GLenum = 0x1C01;
const GL_RENDER: GLenum = 0x1C00;
const GL_3D_COLOR: GLenum = 0x0602;
/// Floats of one `GL_3D_COLOR` vertex: window x, y, z and RGBA.
const VERTEX_FLOATS: usize = 7;
/// Floats of the feedback buffer (16 MiB).
pub const FEEDBACK_CAPACITY: usize = 1 << 22;

type GenNames = unsafe extern "C" fn(GLsizei, *mut GLuint);
type BindName = unsafe extern "C" fn(GLenum, GLuint);
type RenderbufferStorage = unsafe extern "C" fn(GLenum, GLenum, GLsizei, GLsizei);
type FramebufferRenderbuffer = unsafe extern "C" fn(GLenum, GLenum, GLenum, GLuint);
type CheckFramebufferStatus = unsafe extern "C" fn(GLenum) -> GLenum;
type ClampColor = unsafe extern "C" fn(GLenum, GLenum);
type FeedbackBuffer = unsafe extern "C" fn(GLsizei, GLenum, *mut GLfloat);
type RenderMode = unsafe extern "C" fn(GLenum) -> GLint;

/// The entry points of framebuffer objects and feedback, which the modelled
/// functions ([`crate::glfns::GlFns`]) do not include.
#[derive(Clone, Copy)]
struct FloatFns {
    gen_framebuffers: GenNames,
    bind_framebuffer: BindName,
    gen_renderbuffers: GenNames,
    bind_renderbuffer: BindName,
    renderbuffer_storage: RenderbufferStorage,
    framebuffer_renderbuffer: FramebufferRenderbuffer,
    check_framebuffer_status: CheckFramebufferStatus,
    clamp_color: ClampColor,
    feedback_buffer: FeedbackBuffer,
    render_mode: RenderMode,
}

macro_rules! load_fns {
    ($ctx:ident, $($field:ident: $ty:ty = $name:literal),* $(,)?) => {
        FloatFns {
            $($field: {
                let address = $ctx
                    .native
                    .lookup($name)
                    .filter(|p| !p.is_null())
                    .ok_or(MesaError::MissingEntryPoint { name: $name })?;
                // SAFETY: the address is the driver's export of this function, whose C
                // prototype (GL 4.5 / GL 1.0 as glext.h and gl.h declare it) is `$ty`.
                unsafe { std::mem::transmute::<*const c_void, $ty>(address) }
            },)*
        }
    };
}

impl FloatFns {
    fn load(ctx: &MesaContext) -> Result<FloatFns, MesaError> {
        Ok(load_fns!(ctx,
            gen_framebuffers: GenNames = "glGenFramebuffers",
            bind_framebuffer: BindName = "glBindFramebuffer",
            gen_renderbuffers: GenNames = "glGenRenderbuffers",
            bind_renderbuffer: BindName = "glBindRenderbuffer",
            renderbuffer_storage: RenderbufferStorage = "glRenderbufferStorage",
            framebuffer_renderbuffer: FramebufferRenderbuffer = "glFramebufferRenderbuffer",
            check_framebuffer_status: CheckFramebufferStatus = "glCheckFramebufferStatus",
            clamp_color: ClampColor = "glClampColor",
            feedback_buffer: FeedbackBuffer = "glFeedbackBuffer",
            render_mode: RenderMode = "glRenderMode",
        ))
    }
}

/// Mesa's float render of a stream.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA per pixel, top row first (as the pbuffer's image rows).
    pub rgba: Vec<[f32; 4]>,
}

impl FloatImage {
    /// The colour of pixel `(x, y)`, `y` counted from the top.
    pub fn at(&self, x: u32, y: u32) -> Option<[f32; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        self.rgba
            .get(y as usize * self.width as usize + x as usize)
            .copied()
    }

    /// The RGBA8 image llvmpipe's unorm8 store makes of these colours, top row first.
    pub fn quantized(&self) -> Vec<u8> {
        self.rgba.iter().flat_map(|c| c.map(quantize)).collect()
    }
}

/// A colour channel as llvmpipe stores it in an 8-bit unorm buffer: clamped to
/// [0, 1], times 255 in single precision, rounded to nearest, ties to even.
pub fn quantize(c: f32) -> u8 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    (c * 255.0).round_ties_even() as u8
}

/// The kind of a feedback item (GL 1.5 table 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeedbackKind {
    /// `GL_POINT_TOKEN`.
    Point,
    /// `GL_LINE_TOKEN`.
    Line,
    /// `GL_LINE_RESET_TOKEN`: a line whose stipple restarts.
    LineReset,
    /// `GL_POLYGON_TOKEN`.
    Polygon,
}

/// One primitive in feedback mode: its vertices' window x, y (counted from the top
/// of the pbuffer's image, as the frame rewrite renders it), z and RGBA.
#[derive(Clone, Debug, PartialEq)]
pub struct FeedbackItem {
    /// Point, line or polygon.
    pub kind: FeedbackKind,
    /// Window x, y, z, then r, g, b, a, per vertex.
    pub vertices: Vec<[f32; VERTEX_FLOATS]>,
}

/// Parses a `GL_3D_COLOR` feedback buffer (GL 1.5 section 5.3, figure 5.2).
fn parse_feedback(buf: &[f32]) -> Result<Vec<FeedbackItem>, MesaError> {
    let bad = |at: usize, what: &str| MesaError::FloatTarget {
        detail: format!("feedback buffer at {at}: {what}"),
    };
    let mut items = Vec::new();
    let mut i = 0;
    while i < buf.len() {
        let token = buf[i] as u32;
        i += 1;
        let (kind, n) = match token {
            0x0701 => (FeedbackKind::Point, 1),
            0x0702 => (FeedbackKind::Line, 2),
            0x0707 => (FeedbackKind::LineReset, 2),
            0x0703 => {
                let n = buf
                    .get(i)
                    .copied()
                    .ok_or_else(|| bad(i, "no vertex count"))?;
                i += 1;
                (FeedbackKind::Polygon, n as usize)
            }
            0x0700 => {
                i += 1; // GL_PASS_THROUGH_TOKEN and its value
                continue;
            }
            // Bitmap, draw and copy pixel tokens: one vertex, not a primitive.
            0x0704..=0x0706 => {
                i += VERTEX_FLOATS;
                continue;
            }
            t => return Err(bad(i - 1, &format!("unknown token {t:#x}"))),
        };
        let mut vertices = Vec::with_capacity(n);
        for _ in 0..n {
            let v = buf
                .get(i..i + VERTEX_FLOATS)
                .ok_or_else(|| bad(i, "vertex cut short"))?;
            let mut a = [0.0; VERTEX_FLOATS];
            a.copy_from_slice(v);
            vertices.push(a);
            i += VERTEX_FLOATS;
        }
        items.push(FeedbackItem { kind, vertices });
    }
    Ok(items)
}

impl MesaContext {
    fn float_fns(&self) -> Result<FloatFns, MesaError> {
        FloatFns::load(self)
    }

    /// Mesa's viewport limits the frame rewrite checks against.
    fn viewport_limits(&mut self) -> ViewportLimits {
        let mut dims = [0; 2];
        self.get_integerv(GL_MAX_VIEWPORT_DIMS, &mut dims);
        let mut bounds = [0.0f32; 2];
        self.get_floatv(GL_VIEWPORT_BOUNDS_RANGE, &mut bounds);
        ViewportLimits {
            max_height: i64::from(dims[1]),
            bounds: bounds.map(f64::from),
        }
    }

    /// Binds a new framebuffer object with an `GL_RGBA32F` colour buffer and a
    /// `GL_DEPTH24_STENCIL8` depth buffer of the context's size, cleared to the
    /// `.glt` format's initial contents (colour 0, depth 1), with read clamping off.
    fn bind_float_target(&mut self, fns: &FloatFns) -> Result<(), MesaError> {
        if !self.ensure_current() {
            return self.status();
        }
        let (w, h) = (self.width() as GLsizei, self.height() as GLsizei);
        let mut fbo = 0;
        let mut rbo = [0; 2];
        // SAFETY: the driver's own entry points, called with the context current; the
        // name arrays hold as many names as asked for.
        let status = unsafe {
            (fns.gen_framebuffers)(1, &mut fbo);
            (fns.bind_framebuffer)(GL_FRAMEBUFFER, fbo);
            (fns.gen_renderbuffers)(2, rbo.as_mut_ptr());
            for (name, format, attachment) in [
                (rbo[0], GL_RGBA32F, GL_COLOR_ATTACHMENT0),
                (rbo[1], GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT),
            ] {
                (fns.bind_renderbuffer)(GL_RENDERBUFFER, name);
                (fns.renderbuffer_storage)(GL_RENDERBUFFER, format, w, h);
                (fns.framebuffer_renderbuffer)(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, name);
            }
            (fns.clamp_color)(GL_CLAMP_READ_COLOR, GL_FALSE);
            (fns.check_framebuffer_status)(GL_FRAMEBUFFER)
        };
        if status != GL_FRAMEBUFFER_COMPLETE {
            return Err(MesaError::FloatTarget {
                detail: format!("glCheckFramebufferStatus is {status:#x}"),
            });
        }
        // The new context's clear colour (0, 0, 0, 0) and depth 1.0.
        self.clear(minigl::gl::GL_COLOR_BUFFER_BIT | minigl::gl::GL_DEPTH_BUFFER_BIT);
        let error = self.get_error();
        if error != 0 {
            return Err(MesaError::FloatTarget {
                detail: format!("making the framebuffer object raised GL error {error:#x}"),
            });
        }
        Ok(())
    }

    /// The float colour buffer of the bound framebuffer object, top row first (the
    /// frame rewrite renders row `r` of the pbuffer's image into its row `r`).
    fn read_float_color(&mut self) -> FloatImage {
        let (w, h) = (self.width(), self.height());
        let mut bytes = vec![0u8; w as usize * h as usize * 16];
        self.read_framebuffer(GL_RGBA, GL_FLOAT, &mut bytes, false);
        let rgba = bytes
            .chunks_exact(16)
            .map(|p| {
                std::array::from_fn(|k| {
                    f32::from_ne_bytes([p[4 * k], p[4 * k + 1], p[4 * k + 2], p[4 * k + 3]])
                })
            })
            .collect();
        FloatImage {
            width: w,
            height: h,
            rgba,
        }
    }
}

/// How [`replay_float`] reads Mesa.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloatReadout {
    /// Render, and read the float colour buffer.
    Colors,
    /// Replay in feedback mode (`GL_3D_COLOR`), and list the primitives.
    Feedback,
}

/// What [`replay_float`] read.
#[derive(Clone, Debug, PartialEq)]
pub enum FloatRender {
    /// The float colours.
    Colors(FloatImage),
    /// The primitives, in the order they reach rasterization.
    Feedback(Vec<FeedbackItem>),
}

/// Replays `stream` on a new Mesa context of its size into a float framebuffer object
/// in the pbuffer's frame ([`crate::frame`]), and reads the colours or, in feedback
/// mode, the primitives. A stream the rewrite cannot carry over is refused
/// ([`MesaError::Unflippable`]) before anything is drawn.
pub fn replay_float(
    stream: &minigl::glt::Stream,
    options: MesaOptions,
    readout: FloatReadout,
) -> Result<FloatRender, MesaError> {
    let mut ctx = MesaContext::new(MesaOptions {
        width: stream.width,
        height: stream.height,
        ..options
    })?;
    let mut flip = FrameFlip::new(stream.height, ctx.viewport_limits());
    let mut calls = FrameFlip::prologue();
    for call in &stream.calls {
        calls.extend(flip.rewrite(call)?);
    }
    let fns = ctx.float_fns()?;
    ctx.bind_float_target(&fns)?;
    let mut feedback = Vec::new();
    if readout == FloatReadout::Feedback {
        feedback = vec![0.0f32; FEEDBACK_CAPACITY];
        if !ctx.ensure_current() {
            return Err(ctx.status().err().unwrap_or(MesaError::FloatTarget {
                detail: "the context is not current".into(),
            }));
        }
        // SAFETY: the driver's glFeedbackBuffer and glRenderMode with the context
        // current; `feedback` holds FEEDBACK_CAPACITY floats and is neither moved nor
        // dropped until glRenderMode(GL_RENDER) below stops Mesa writing to it.
        unsafe {
            (fns.feedback_buffer)(
                FEEDBACK_CAPACITY as GLsizei,
                GL_3D_COLOR,
                feedback.as_mut_ptr(),
            );
            (fns.render_mode)(GL_FEEDBACK);
        }
    }
    for call in &calls {
        minigl::glt::replay_call(call, &mut ctx);
        if let Some(detail) = ctx.memory_error() {
            let detail = detail.to_string();
            if readout == FloatReadout::Feedback {
                // SAFETY: as above; leaving feedback mode before `feedback` is dropped.
                unsafe { (fns.render_mode)(GL_RENDER) };
            }
            return Err(MesaError::ClientMemory {
                line: call.line,
                detail,
            });
        }
    }
    let render = match readout {
        FloatReadout::Colors => FloatRender::Colors(ctx.read_float_color()),
        FloatReadout::Feedback => {
            ctx.finish();
            // SAFETY: as above; Mesa stops writing to `feedback` and returns the number
            // of floats it wrote (negative on overflow).
            let n = unsafe { (fns.render_mode)(GL_RENDER) };
            let Ok(n) = usize::try_from(n) else {
                return Err(MesaError::FloatTarget {
                    detail: format!("the feedback buffer of {FEEDBACK_CAPACITY} floats overflowed"),
                });
            };
            FloatRender::Feedback(parse_feedback(&feedback[..n.min(feedback.len())])?)
        }
    };
    ctx.status()?;
    Ok(render)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantize_rounds_half_to_even_after_the_single_precision_product() {
        assert_eq!(quantize(0.5), 128); // 127.5 -> 128 (even)
        assert_eq!(quantize(1.5 / 255.0), 2);
        assert_eq!(quantize(-1.0), 0);
        assert_eq!(quantize(7.0), 255);
        assert_eq!(quantize(f32::NAN), 0);
    }

    #[test]
    fn feedback_tokens_are_parsed_with_their_vertex_counts() {
        let v = |k: f32| [k, k, k, 1.0, 0.5, 0.25, 1.0];
        let mut buf = vec![0x0703 as f32, 3.0];
        for k in [1.0, 2.0, 3.0] {
            buf.extend(v(k));
        }
        buf.extend([0x0700 as f32, 9.0, 0x0702 as f32]);
        buf.extend(v(4.0));
        buf.extend(v(5.0));
        let items = parse_feedback(&buf).expect("parses");
        assert_eq!(items.len(), 2);
        assert_eq!(items[0].kind, FeedbackKind::Polygon);
        assert_eq!(items[0].vertices[2][0], 3.0);
        assert_eq!(items[1].kind, FeedbackKind::Line);
        assert_eq!(items[1].vertices[1][0], 5.0);
        assert!(parse_feedback(&[0x0703 as f32, 2.0, 1.0]).is_err());
    }
}
