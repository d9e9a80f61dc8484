//! Line and point rasterization (GL 1.5 sections 3.3 and 3.4, non-antialiased):
//! lines by the diamond-exit rule approximated per major-axis pixel column (a line
//! covers the pixel its centre column crosses; the last pixel is left to the next
//! segment), points as the square of `size` pixels centred on the vertex.

use super::fragment::{Blend, DepthTest};
use super::raster::{fragment, Target};
use crate::framebuffer::Framebuffer;

/// A line or point end in window coordinates, with its colour and 1/w.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinVertex {
    /// Window x, y, z (z in [0, 1] after the depth-range transform).
    pub pos: [f32; 3],
    /// 1 / clip w (perspective-correct interpolation).
    pub inv_w: f32,
    /// RGBA.
    pub color: [f32; 4],
}

/// Largest window-coordinate magnitude considered; clipped primitives stay far inside.
const LIMIT: f32 = (1 << 24) as f32;

fn finite(v: &WinVertex) -> bool {
    v.pos.iter().all(|c| c.is_finite() && c.abs() < LIMIT) && v.inv_w.is_finite()
}

/// Draws the segment `a`–`b` of `width` pixels (rounded, at least 1). `perspective`
/// selects perspective-correct colour interpolation; `flat` gives one colour.
#[allow(clippy::too_many_arguments)]
pub fn draw_line<D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    target: &Target<B>,
    rect: [i64; 4],
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    perspective: bool,
    flat: Option<[f32; 4]>,
) {
    if !finite(a) || !finite(b) {
        return;
    }
    let dx = b.pos[0] - a.pos[0];
    let dy = b.pos[1] - a.pos[1];
    if dx == 0.0 && dy == 0.0 {
        return;
    }
    let x_major = dx.abs() >= dy.abs();
    let (major0, major1, d_major) = if x_major { (a.pos[0], b.pos[0], dx) } else { (a.pos[1], b.pos[1], dy) };
    let w = width.round().max(1.0) as i64;
    // Pixel centres m + 0.5 in the half-open interval from major0 toward major1.
    let (first, last) = if d_major > 0.0 {
        ((major0 - 0.5).ceil() as i64, (major1 - 0.5).ceil() as i64 - 1)
    } else {
        ((major1 - 0.5).floor() as i64 + 1, (major0 - 0.5).floor() as i64)
    };
    let (lo, hi) = if x_major { (rect[0], rect[2] - 1) } else { (rect[1], rect[3] - 1) };
    let width_px = fb.width as usize;
    for m in first.max(lo)..=last.min(hi) {
        let t = ((m as f32 + 0.5) - major0) / d_major;
        let minor = if x_major { a.pos[1] + t * dy } else { a.pos[0] + t * dx };
        let z = a.pos[2] + t * (b.pos[2] - a.pos[2]);
        let color = flat.unwrap_or_else(|| {
            let (ta, tb) = if perspective {
                let wa = (1.0 - t) * a.inv_w;
                let wb = t * b.inv_w;
                let s = wa + wb;
                (wa / s, wb / s)
            } else {
                (1.0 - t, t)
            };
            std::array::from_fn(|i| a.color[i] * ta + b.color[i] * tb)
        });
        let centre = minor.floor() as i64;
        let start = centre - (w - 1) / 2;
        for k in start..start + w {
            let (x, y) = if x_major { (m, k) } else { (k, m) };
            if x < rect[0] || x >= rect[2] || y < rect[1] || y >= rect[3] {
                continue;
            }
            fragment::<D, B>(fb, target, y as usize * width_px + x as usize, z, color);
        }
    }
}

/// Draws a point of `size` pixels (rounded, at least 1) at `v`.
pub fn draw_point<D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    target: &Target<B>,
    rect: [i64; 4],
    v: &WinVertex,
    size: f32,
) {
    if !finite(v) {
        return;
    }
    let s = size.round().max(1.0);
    let half = s / 2.0;
    let x0 = ((v.pos[0] - half) - 0.5).ceil() as i64;
    let y0 = ((v.pos[1] - half) - 0.5).ceil() as i64;
    let n = s as i64;
    let width_px = fb.width as usize;
    for y in y0.max(rect[1])..(y0 + n).min(rect[3]) {
        for x in x0.max(rect[0])..(x0 + n).min(rect[2]) {
            fragment::<D, B>(fb, target, y as usize * width_px + x as usize, v.pos[2], v.color);
        }
    }
}
