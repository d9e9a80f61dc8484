//! The window-system framebuffer minigl draws into: RGBA8 colour and 24-bit depth,
//! as Mesa's OSMesa gives it for `OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL)`.

/// Largest width or height of a framebuffer and of the viewport (`GL_MAX_VIEWPORT_DIMS`).
pub const MAX_VIEWPORT_DIM: u32 = 16384;

/// Largest depth value, 2^24 - 1 (GL 1.5 section 2.11.1: depth is a fixed-point value of 24 bits).
pub const DEPTH_MAX: u32 = 0x00FF_FFFF;

/// Colour and depth buffers, bottom row first (window coordinates, GL 1.5 section 2.11).
#[derive(Clone, Debug)]
pub struct Framebuffer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA8, `4 * width * height` bytes, row 0 at the bottom.
    pub color: Vec<u8>,
    /// 24-bit depth values in the low bits, `width * height`, row 0 at the bottom.
    pub depth: Vec<u32>,
}

impl Framebuffer {
    /// A framebuffer of all-zero colour and depth 1.0 (the state before the first call).
    pub fn new(width: u32, height: u32) -> Framebuffer {
        let n = width as usize * height as usize;
        Framebuffer {
            width,
            height,
            color: vec![0; n * 4],
            depth: vec![DEPTH_MAX; n],
        }
    }
}
