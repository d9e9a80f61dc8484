//! The OSMesa user buffer: the formats and types Mesa 22.3's OSMesa renders into, and
//! the conversion of minigl's RGBA8 framebuffer into them.
//!
//! Measured on Mesa 22.3.6 (`OSMesaMakeCurrent` with each pair):
//! - `GL_UNSIGNED_BYTE`: `OSMESA_RGBA`, `OSMESA_BGRA`, `OSMESA_ARGB` (4 bytes, in the
//!   named order), `OSMESA_RGB` (3 bytes); `OSMESA_BGR` creates a context but making it
//!   current fails ("unsupported format/type"), as do `OSMESA_RGB_565` and
//!   `OSMESA_COLOR_INDEX` with this type;
//! - `GL_UNSIGNED_SHORT_5_6_5`: `OSMESA_RGB_565` only (red in the top 5 bits);
//! - `GL_UNSIGNED_SHORT` and `GL_FLOAT`: `OSMESA_RGBA`, `OSMESA_BGRA` and `OSMESA_ARGB`
//!   all give R, G, B, A in that order (Mesa picks the same RGBA format for the three),
//!   `OSMESA_RGB` gives R, G, B.
//!
//! minigl renders at 8 bits per channel and converts: 16-bit channels are `c * 257`,
//! floats `c / 255`, 5/6-bit channels `round(c * (2^n - 1) / 255)`. Mesa renders the
//! 16-bit, float and 565 buffers at their own precision, so those three differ from
//! Mesa by the 8-bit quantization (e.g. a clear to 0.1 is 0.1 in Mesa's float buffer and
//! 26/255 in minigl's).

use minigl::gl::{GL_FLOAT, GL_RGB, GL_RGBA, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT};

/// `OSMESA_COLOR_INDEX` (= `GL_COLOR_INDEX`).
pub const OSMESA_COLOR_INDEX: u32 = 0x1900;
/// `OSMESA_RGBA` (= `GL_RGBA`).
pub const OSMESA_RGBA: u32 = GL_RGBA;
/// `OSMESA_BGRA`.
pub const OSMESA_BGRA: u32 = 0x1;
/// `OSMESA_ARGB`.
pub const OSMESA_ARGB: u32 = 0x2;
/// `OSMESA_RGB` (= `GL_RGB`).
pub const OSMESA_RGB: u32 = GL_RGB;
/// `OSMESA_BGR`.
pub const OSMESA_BGR: u32 = 0x4;
/// `OSMESA_RGB_565`.
pub const OSMESA_RGB_565: u32 = 0x5;
/// `GL_UNSIGNED_SHORT_5_6_5`.
pub const GL_UNSIGNED_SHORT_5_6_5: u32 = 0x8363;

/// True for the formats `OSMesaCreateContext*` accepts (a context is made; whether it
/// can be made current depends on the type, see [`Layout::of`]).
pub fn creatable_format(format: u32) -> bool {
    matches!(
        format,
        OSMESA_COLOR_INDEX
            | OSMESA_RGBA
            | OSMESA_BGRA
            | OSMESA_ARGB
            | OSMESA_RGB
            | OSMESA_BGR
            | OSMESA_RGB_565
    )
}

/// How one pixel is stored in the user's buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// Bytes; the four (or three) byte positions of R, G, B and A (A `None` for RGB).
    Bytes { order: [usize; 4], size: usize },
    /// 16-bit channels R, G, B (, A).
    Shorts { channels: usize },
    /// 32-bit float channels R, G, B (, A).
    Floats { channels: usize },
    /// One 16-bit `5_6_5` value, red high.
    Rgb565,
}

impl Layout {
    /// The layout Mesa renders `format` with `ty` in, or `None` where
    /// `OSMesaMakeCurrent` fails.
    pub fn of(format: u32, ty: u32) -> Option<Layout> {
        let channels = match format {
            OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB => 4,
            OSMESA_RGB => 3,
            OSMESA_RGB_565 => return (ty == GL_UNSIGNED_SHORT_5_6_5).then_some(Layout::Rgb565),
            _ => return None,
        };
        match ty {
            GL_UNSIGNED_BYTE => Some(Layout::Bytes {
                // The byte offset at which R, G, B, A are stored.
                order: match format {
                    OSMESA_RGBA => [0, 1, 2, 3],
                    OSMESA_BGRA => [2, 1, 0, 3],
                    OSMESA_ARGB => [1, 2, 3, 0],
                    _ => [0, 1, 2, usize::MAX],
                },
                size: channels,
            }),
            GL_UNSIGNED_SHORT => Some(Layout::Shorts { channels }),
            GL_FLOAT => Some(Layout::Floats { channels }),
            _ => None,
        }
    }

    /// Bytes per pixel.
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            Layout::Bytes { size, .. } => size,
            Layout::Shorts { channels } => 2 * channels,
            Layout::Floats { channels } => 4 * channels,
            Layout::Rgb565 => 2,
        }
    }

    /// Writes one RGBA8 pixel into `out` (`bytes_per_pixel` bytes).
    fn store(self, px: &[u8], out: &mut [u8]) {
        match self {
            Layout::Bytes { order, size } => {
                for (c, &at) in order.iter().enumerate() {
                    if at < size {
                        out[at] = px[c];
                    }
                }
            }
            Layout::Shorts { channels } => {
                for c in 0..channels {
                    let v = u16::from(px[c]) * 257;
                    out[2 * c..2 * c + 2].copy_from_slice(&v.to_ne_bytes());
                }
            }
            Layout::Floats { channels } => {
                for c in 0..channels {
                    let v = f32::from(px[c]) / 255.0;
                    out[4 * c..4 * c + 4].copy_from_slice(&v.to_ne_bytes());
                }
            }
            Layout::Rgb565 => {
                let q = |v: u8, max: u32| (u32::from(v) * max + 127) / 255;
                let v = (q(px[0], 31) << 11) | (q(px[1], 63) << 5) | q(px[2], 31);
                out.copy_from_slice(&(v as u16).to_ne_bytes());
            }
        }
    }
}

/// The memory a user handed to `OSMesaMakeCurrent`.
#[derive(Debug)]
pub struct UserBuffer {
    ptr: *mut u8,
    /// Its layout.
    pub layout: Layout,
    /// The `type` argument.
    pub ty: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

// SAFETY: the pointer is only dereferenced by `write_from`, called with the context
// locked on the thread it is current on; the OSMesa contract makes the buffer valid
// for the context's use until the next `OSMesaMakeCurrent` on it.
unsafe impl Send for UserBuffer {}

impl UserBuffer {
    /// The user's buffer; `ptr` non-null (checked by the caller).
    pub fn new(ptr: *mut u8, layout: Layout, ty: u32, width: u32, height: u32) -> UserBuffer {
        UserBuffer {
            ptr,
            layout,
            ty,
            width,
            height,
        }
    }

    /// The address handed in.
    pub fn ptr(&self) -> *mut u8 {
        self.ptr
    }

    /// The row stride in pixels: `OSMESA_ROW_LENGTH` when it is at least the width,
    /// else the width (a smaller positive row length would overlap rows; a negative one
    /// would write before the buffer).
    pub fn stride_pixels(&self, row_length: i32) -> usize {
        (row_length.max(0) as usize).max(self.width as usize)
    }

    /// Writes minigl's colour buffer (RGBA8, bottom row first, the buffer's size) into
    /// the user's memory: bottom row first when `y_up`, top row first otherwise.
    pub fn write_from(&self, rgba: &[u8], row_length: i32, y_up: bool) {
        let (w, h) = (self.width as usize, self.height as usize);
        if rgba.len() != w * h * 4 {
            return;
        }
        let bpp = self.layout.bytes_per_pixel();
        let stride = self.stride_pixels(row_length) * bpp;
        let total = stride * (h - 1) + w * bpp;
        // SAFETY: OSMesaMakeCurrent's contract: the buffer holds `height` rows of
        // `stride` (width, or OSMESA_ROW_LENGTH) pixels of this format; nothing else
        // in minigl holds a reference to it.
        let out = unsafe { std::slice::from_raw_parts_mut(self.ptr, total) };
        for y in 0..h {
            let dst_row = if y_up { y } else { h - 1 - y };
            let src = &rgba[y * w * 4..(y + 1) * w * 4];
            let dst = &mut out[dst_row * stride..dst_row * stride + w * bpp];
            if self.layout
                == (Layout::Bytes {
                    order: [0, 1, 2, 3],
                    size: 4,
                })
            {
                dst.copy_from_slice(src);
                continue;
            }
            for (px, o) in src.chunks_exact(4).zip(dst.chunks_exact_mut(bpp)) {
                self.layout.store(px, o);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each layout stores the pixel (255, 128, 64, 191) as Mesa's buffer held it
    /// (bytes measured on Mesa 22.3.6 for the same colour; the float, 16-bit and 565
    /// values are minigl's conversions of the 8-bit colour).
    #[test]
    fn layouts_store_measured_bytes() {
        let px = [255u8, 128, 64, 191];
        let cases: [(u32, u32, &[u8]); 4] = [
            (OSMESA_RGBA, GL_UNSIGNED_BYTE, &[0xff, 0x80, 0x40, 0xbf]),
            (OSMESA_BGRA, GL_UNSIGNED_BYTE, &[0x40, 0x80, 0xff, 0xbf]),
            (OSMESA_ARGB, GL_UNSIGNED_BYTE, &[0xbf, 0xff, 0x80, 0x40]),
            (OSMESA_RGB, GL_UNSIGNED_BYTE, &[0xff, 0x80, 0x40]),
        ];
        for (f, t, want) in cases {
            let l = Layout::of(f, t).unwrap();
            let mut out = vec![0; l.bytes_per_pixel()];
            l.store(&px, &mut out);
            assert_eq!(out, want, "format {f:#x}");
        }
        // Mesa's 565 for (1.0, 0.5, 0.25): 0xfc08; minigl's from 8-bit (255, 128, 64) is the same.
        let mut out = [0; 2];
        Layout::Rgb565.store(&px, &mut out);
        assert_eq!(u16::from_ne_bytes(out), 0xfc08);
    }

    #[test]
    fn refused_pairs_have_no_layout() {
        assert_eq!(Layout::of(OSMESA_BGR, GL_UNSIGNED_BYTE), None);
        assert_eq!(Layout::of(OSMESA_RGB_565, GL_UNSIGNED_BYTE), None);
        assert_eq!(Layout::of(OSMESA_RGBA, GL_UNSIGNED_SHORT_5_6_5), None);
        assert_eq!(Layout::of(OSMESA_COLOR_INDEX, GL_UNSIGNED_BYTE), None);
        assert_eq!(Layout::of(OSMESA_RGBA, 0x1400), None); // GL_BYTE
        assert_eq!(
            Layout::of(OSMESA_BGRA, GL_FLOAT),
            Some(Layout::Floats { channels: 4 })
        );
        assert_eq!(
            Layout::of(OSMESA_RGB, GL_UNSIGNED_SHORT),
            Some(Layout::Shorts { channels: 3 })
        );
    }
}
