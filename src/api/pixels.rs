//! Pixel storage and the framebuffer's colour buffers (GL 1.5 sections 3.6.1, 4.2.1,
//! 4.3.2): `glPixelStore`, `glDrawBuffer`, `glReadBuffer`, `glReadPixels`, and the
//! polygon stipple's transfer (`glPolygonStipple`, `glGetPolygonStipple`), which reads
//! and writes client memory through the pixel storage modes.

use super::context::Context;
use super::state::PixelStore;
use crate::gl::*;

/// Bytes of a polygon stipple as a tightly packed 32×32 bitmap.
pub const STIPPLE_BYTES: usize = 128;

/// Whether `format` names a buffer `glReadPixels` can read, as Mesa decides it: a colour
/// format (pixel formats, the legacy component counts 1-4 and internal formats), or a
/// depth or stencil format.
fn reads_a_buffer(format: GLenum) -> bool {
    matches!(format,
        1..=4
        | 0x1901..=0x190A // stencil, depth, red, green, blue, alpha, RGB, RGBA, luminance(-alpha)
        | 0x2A10 // GL_R3_G3_B2
        | 0x803B..=0x805B // sized alpha/luminance/intensity/RGB/RGBA formats, GL_INTENSITY
        | 0x80E0 | 0x80E1 // GL_BGR, GL_BGRA
        | 0x81A5..=0x81A7 // GL_DEPTH_COMPONENT16/24/32
        | 0x84F9 // GL_DEPTH_STENCIL
        | 0x8227..=0x823C // GL_RG, GL_RG_INTEGER, sized R/RG formats
        | 0x8D94..=0x8D9D) // integer colour formats
}

/// The layout `glReadPixels` (and any image transfer) gives client memory: where row
/// `r` and pixel `p` of a `width`-pixel image of `bpp`-byte pixels start (GL 1.5
/// section 4.3.2, the packing of section 3.6.4 in reverse). `None` when the offsets
/// overflow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Bytes from one row to the next.
    pub stride: usize,
    /// Offset of the first byte of the image (the skipped rows and pixels).
    pub start: usize,
    /// Bytes of one row's pixels.
    pub row_bytes: usize,
}

impl Layout {
    /// The layout of a `width` × `height` image of `bpp`-byte pixels under `store`.
    pub fn new(store: &PixelStore, width: usize, bpp: usize) -> Option<Layout> {
        let row_pixels = if store.row_length > 0 {
            store.row_length as usize
        } else {
            width
        };
        let a = store.alignment.max(1) as usize;
        let stride = row_pixels.checked_mul(bpp)?.checked_next_multiple_of(a)?;
        let start = (store.skip_rows as usize)
            .checked_mul(stride)?
            .checked_add((store.skip_pixels as usize).checked_mul(bpp)?)?;
        Some(Layout {
            stride,
            start,
            row_bytes: width.checked_mul(bpp)?,
        })
    }

    /// One past the last byte of a `height`-row image.
    pub fn extent(&self, height: usize) -> Option<usize> {
        if height == 0 || self.row_bytes == 0 {
            return Some(0);
        }
        (height - 1)
            .checked_mul(self.stride)?
            .checked_add(self.start)?
            .checked_add(self.row_bytes)
    }
}

/// The bytes `glReadPixels(…, width, height, GL_RGBA, GL_UNSIGNED_BYTE, …)` writes
/// under pack state `pack`: the size a client buffer needs (0 for an empty rectangle).
pub fn read_pixels_len(pack: &PixelStore, width: i32, height: i32) -> Option<usize> {
    if width <= 0 || height <= 0 {
        return Some(0);
    }
    Layout::new(pack, width as usize, 4)?.extent(height as usize)
}

impl Context {
    /// `glPixelStorei` (GL 1.5 section 3.6.1, Table 3.1).
    pub(crate) fn pixel_store_impl(&mut self, pname: GLenum, param: i32) {
        self.set_state(|c| {
            let (store, what) = match pname {
                GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT
                | GL_PACK_SKIP_IMAGES
                | GL_PACK_IMAGE_HEIGHT => (&mut c.state.pack, pname),
                GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT
                | GL_UNPACK_SKIP_IMAGES
                | GL_UNPACK_IMAGE_HEIGHT => (&mut c.state.unpack, pname),
                // Later pixel-store names Mesa accepts (GL_MESA_pack_invert,
                // GL_ANGLE_pack_reverse_row_order, GL 4.2's compressed block sizes).
                0x8758 | 0x93A4 | 0x9127..=0x912E => {
                    c.set_unmodelled("glPixelStorei", format!("0x{pname:04X}"));
                    return Ok(());
                }
                _ => return Err(GL_INVALID_ENUM),
            };
            // The pack and unpack names differ by a fixed offset.
            let unpack_name = |p: GLenum| match p {
                GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT => {
                    p - GL_PACK_SWAP_BYTES + GL_UNPACK_SWAP_BYTES
                }
                GL_PACK_SKIP_IMAGES => GL_UNPACK_SKIP_IMAGES,
                GL_PACK_IMAGE_HEIGHT => GL_UNPACK_IMAGE_HEIGHT,
                p => p,
            };
            match unpack_name(what) {
                GL_UNPACK_SWAP_BYTES => store.swap_bytes = param != 0,
                GL_UNPACK_LSB_FIRST => store.lsb_first = param != 0,
                GL_UNPACK_ALIGNMENT => {
                    if !matches!(param, 1 | 2 | 4 | 8) {
                        return Err(GL_INVALID_VALUE);
                    }
                    store.alignment = param;
                }
                counted => {
                    if param < 0 {
                        return Err(GL_INVALID_VALUE);
                    }
                    match counted {
                        GL_UNPACK_ROW_LENGTH => store.row_length = param,
                        GL_UNPACK_SKIP_ROWS => store.skip_rows = param,
                        GL_UNPACK_SKIP_PIXELS => store.skip_pixels = param,
                        GL_UNPACK_SKIP_IMAGES => store.skip_images = param,
                        _ => store.image_height = param,
                    }
                }
            }
            Ok(())
        });
    }

    /// `glDrawBuffer` (GL 1.5 section 4.2.1) on a single-buffered, monoscopic offscreen
    /// framebuffer, as Mesa's OSMesa answers it: the names that include the front left
    /// buffer select it, and on a single-buffered framebuffer `GL_BACK` and
    /// `GL_BACK_LEFT` name that same buffer (Mesa's `_mesa_back_to_front_if_single_buffered`);
    /// right, auxiliary and framebuffer-object buffers do not exist here
    /// (`GL_INVALID_OPERATION`); any other value is `GL_INVALID_ENUM`. `GL_NONE` draws
    /// no colour.
    pub(crate) fn draw_buffer_impl(&mut self, mode: GLenum) {
        self.set_state(|c| {
            buffer_exists(mode)?;
            c.state.draw_buffer = mode;
            Ok(())
        });
    }

    /// `glReadBuffer` (GL 1.5 section 4.3.2), with the buffers of `glDrawBuffer`.
    pub(crate) fn read_buffer_impl(&mut self, mode: GLenum) {
        self.set_state(|c| {
            buffer_exists(mode)?;
            c.state.read_buffer = mode;
            Ok(())
        });
    }

    /// `glPolygonStipple` (GL 1.5 section 3.5.2): the 32×32 bitmap is read from `mask`
    /// through the unpack modes (`GL_UNPACK_LSB_FIRST`, row length, skips, alignment).
    /// A layout that reads beyond the 128 bytes given is outside the modelled subset.
    pub(crate) fn polygon_stipple_impl(&mut self, mask: &[u8; STIPPLE_BYTES]) {
        if self.inside_begin_end() {
            return;
        }
        let store = self.state.unpack;
        let Some(rows) = bitmap_rows(&store, mask.len(), |i| mask[i]) else {
            self.set_unmodelled(
                "glPolygonStipple",
                "an unpack layout reading beyond 128 bytes".into(),
            );
            return;
        };
        self.state.stipple.polygon = rows;
        self.invalidate();
    }

    /// `glGetPolygonStipple` (GL 1.5 section 6.1.6): the bitmap written through the pack
    /// modes. A layout that writes beyond the 128 bytes given is outside the modelled subset.
    pub(crate) fn get_polygon_stipple_impl(&mut self, out: &mut [u8; STIPPLE_BYTES]) {
        if self.inside_begin_end() {
            return;
        }
        let store = self.state.pack;
        let fits = Layout::new(&store, 4, 1)
            .and_then(|l| l.extent(32))
            .is_some_and(|n| n <= out.len());
        if !fits {
            self.set_unmodelled(
                "glGetPolygonStipple",
                "a pack layout writing beyond 128 bytes".into(),
            );
            return;
        }
        let layout = Layout::new(&store, 4, 1).expect("checked above");
        for (r, word) in self.state.stipple.polygon.iter().enumerate() {
            for b in 0..4 {
                let byte = (word >> (24 - 8 * b)) as u8;
                out[layout.start + r * layout.stride + b] = if store.lsb_first {
                    byte.reverse_bits()
                } else {
                    byte
                };
            }
        }
    }

    /// `glReadPixels` for `GL_RGBA`/`GL_UNSIGNED_BYTE` into `out`, laid out by the pack
    /// modes (GL 1.5 section 4.3.2); bytes the layout skips are left as they are. Pixels
    /// outside the window read as zero.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn read_pixels_impl(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: GLenum,
        ty: GLenum,
        out: &mut [u8],
    ) {
        if self.inside_begin_end() {
            return;
        }
        if w < 0 || h < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        // Mesa first looks for the buffer the format reads (colour, depth or stencil):
        // a format naming none is GL_INVALID_OPERATION ("no read buffer"), where GL 1.5
        // section 4.3.2 would say GL_INVALID_ENUM. Then an invalid type, or a colour
        // format that is not a pixel format (e.g. the legacy component count 4), is
        // GL_INVALID_ENUM. minigl reports what Mesa reports.
        if !reads_a_buffer(format) {
            self.set_error(GL_INVALID_OPERATION);
            return;
        }
        let pixel_formats = [
            GL_RGBA, GL_RGB, 0x1903, 0x1904, 0x1905, 0x1906, 0x1909, 0x190A, 0x80E0, 0x80E1,
            0x1902, 0x1901, 0x84F9,
        ];
        let types = [
            GL_UNSIGNED_BYTE,
            GL_BYTE,
            GL_SHORT,
            GL_UNSIGNED_SHORT,
            GL_INT,
            GL_UNSIGNED_INT,
            GL_FLOAT,
        ];
        if !types.contains(&ty) || !pixel_formats.contains(&format) {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        if self.state.read_buffer == GL_NONE && format != GL_DEPTH_COMPONENT {
            // No colour buffer to read (Mesa: "no color read buffer").
            self.set_error(GL_INVALID_OPERATION);
            return;
        }
        if format != GL_RGBA || ty != GL_UNSIGNED_BYTE {
            self.set_unmodelled(
                "glReadPixels",
                "formats other than GL_RGBA/GL_UNSIGNED_BYTE".into(),
            );
            return;
        }
        let pack = self.state.pack;
        let Some(layout) = Layout::new(&pack, w as usize, 4) else {
            self.set_error(GL_INVALID_VALUE);
            return;
        };
        match layout.extent(h as usize) {
            Some(n) if n <= out.len() => {}
            _ => {
                self.set_error(GL_INVALID_VALUE);
                return;
            }
        }
        let fb = self.fb.framebuffer();
        let (fw, fh) = (i64::from(fb.width), i64::from(fb.height));
        for row in 0..h as usize {
            let base = layout.start + row * layout.stride;
            for col in 0..w as usize {
                let (sx, sy) = (i64::from(x) + col as i64, i64::from(y) + row as i64);
                let o = base + col * 4;
                if (0..fw).contains(&sx) && (0..fh).contains(&sy) {
                    let s = ((sy * fw + sx) * 4) as usize;
                    out[o..o + 4].copy_from_slice(&fb.color[s..s + 4]);
                } else {
                    out[o..o + 4].fill(0);
                }
            }
        }
    }
}

/// The 32 rows of a 32×32 bitmap of `len` bytes (byte `i` read by `byte(i)`) under the
/// unpack modes `store`, each as bit 31 - x for pixel x; `None` when the layout reads
/// beyond `len` bytes.
fn bitmap_rows(store: &PixelStore, len: usize, byte: impl Fn(usize) -> u8) -> Option<[u32; 32]> {
    // A bitmap row is `row_length` (or 32) bits, padded to the alignment in bytes;
    // `skip_pixels` is in bits (GL 1.5 section 3.6.4).
    let row_bits = if store.row_length > 0 {
        store.row_length as usize
    } else {
        32
    };
    let a = store.alignment.max(1) as usize;
    let stride = row_bits.div_ceil(8).checked_next_multiple_of(a)?;
    let skip_bits = store.skip_pixels as usize;
    let first = (store.skip_rows as usize).checked_mul(stride)?;
    let last_bit = skip_bits.checked_add(31)?;
    let end = first
        .checked_add(31usize.checked_mul(stride)?)?
        .checked_add(last_bit / 8 + 1)?;
    if end > len {
        return None;
    }
    let mut rows = [0u32; 32];
    for (r, word) in rows.iter_mut().enumerate() {
        let base = first + r * stride;
        for x in 0..32 {
            let bit = skip_bits + x;
            let b = byte(base + bit / 8);
            let set = if store.lsb_first {
                b >> (bit % 8) & 1
            } else {
                b >> (7 - bit % 8) & 1
            };
            *word |= u32::from(set) << (31 - x);
        }
    }
    Some(rows)
}

/// Whether `mode` names a colour buffer of a single-buffered, monoscopic window
/// framebuffer (`Ok`), a buffer GL knows but this framebuffer lacks
/// (`GL_INVALID_OPERATION`), or nothing (`GL_INVALID_ENUM`), as Mesa decides it.
fn buffer_exists(mode: GLenum) -> Result<(), GLenum> {
    match mode {
        GL_NONE | GL_FRONT | GL_BACK | GL_LEFT | GL_FRONT_LEFT | GL_BACK_LEFT
        | GL_FRONT_AND_BACK => Ok(()),
        GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_AUX0..=GL_AUX3 => Err(GL_INVALID_OPERATION),
        // GL_COLOR_ATTACHMENT0..31 (framebuffer objects, GL 3.0): Mesa knows them.
        0x8CE0..=0x8CFF => Err(GL_INVALID_OPERATION),
        _ => Err(GL_INVALID_ENUM),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_unpacking_reads_rows_bottom_first_msb_first() {
        let mut mask = [0u8; 128];
        mask[0] = 0x80; // row 0, pixel 0
        mask[4 * 31 + 3] = 0x01; // row 31, pixel 31
        let rows = bitmap_rows(&PixelStore::default(), 128, |i| mask[i]).unwrap();
        assert_eq!(rows[0], 1 << 31);
        assert_eq!(rows[31], 1);
        let lsb = PixelStore {
            lsb_first: true,
            ..PixelStore::default()
        };
        let rows = bitmap_rows(&lsb, 128, |i| mask[i]).unwrap();
        assert_eq!(rows[0], 1 << 24, "bit 7 of the first byte is pixel 7");
        let wide = PixelStore {
            row_length: 64,
            ..PixelStore::default()
        };
        assert!(bitmap_rows(&wide, 128, |i| mask[i]).is_none());
    }

    #[test]
    fn pack_layout_pads_rows_and_skips() {
        let p = PixelStore {
            alignment: 8,
            row_length: 3,
            skip_pixels: 1,
            skip_rows: 2,
            ..PixelStore::default()
        };
        let l = Layout::new(&p, 2, 4).unwrap();
        assert_eq!(l.stride, 16);
        assert_eq!(l.start, 2 * 16 + 4);
        assert_eq!(l.extent(3), Some(2 * 16 + 36 + 8));
        assert_eq!(read_pixels_len(&PixelStore::default(), 3, 2), Some(24));
        assert_eq!(read_pixels_len(&PixelStore::default(), 0, 2), Some(0));
    }
}
