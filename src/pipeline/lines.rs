//! Line and point rasterization (GL 1.5 sections 3.3 and 3.4, non-antialiased).
//!
//! A line is rasterized as Mesa's llvmpipe does (GL 1.5 section 3.4.1 allows any
//! rule that meets its diamond-exit conditions approximately; minigl takes llvmpipe's
//! pixel for pixel). The segment becomes a parallelogram: its two long sides lie
//! `width / 2` pixels (the width rounded to whole pixels) either side of the segment
//! along the minor axis, its two ends are cut perpendicular to the major axis. An end
//! is moved by half a pixel along the segment where the diamond-exit rule asks for it:
//! a pixel belongs to the segment when the segment leaves the pixel's diamond
//! `|x - xc| + |y - yc| < 1/2`, so the pixel where a segment ends is left to the next
//! segment of a strip. The four corners are snapped to [`SUBPIXEL_BITS`] of fixed point
//! and the parallelogram is filled by four edge functions with the tie rule of
//! triangles (a pixel centre on a left or on a bottom edge is inside).
//!
//! Depth and colour follow the "preferred wide-lines formula": their gradient runs
//! along the major axis only, so every pixel of a column (x-major) or row (y-major)
//! gets the same value. They are evaluated at pixel centres with fused multiply-adds,
//! as llvmpipe's generated fragment code does.
//!
//! The set-up is done in window coordinates with y pointing down (row 0 at the top of
//! the framebuffer), the frame llvmpipe rasterizes in: the end tests and the rounding
//! of corners are not symmetric under a flip of y, so they give llvmpipe's pixels only
//! in its frame.
//!
//! Points are the square of `size` pixels centred on the vertex.

use super::fragment::{Blend, DepthTest};
use super::raster::{fragment, Target};
use super::setup::{FIXED_ONE, PIXEL_CENTER, SUBPIXEL_BITS};
use crate::framebuffer::Framebuffer;

/// A line or point end in window coordinates, with its colour and 1/w.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinVertex {
    /// Window x, y, z (z in [0, 1] after the depth-range transform).
    pub pos: [f32; 3],
    /// Window x and y as Mesa's line setup sees them: y measured down from the
    /// framebuffer's top edge, computed directly as Mesa's y-flipped viewport does (not
    /// as `height - pos[1]`, which rounds twice); see `DrawState::window`.
    pub line_pos: [f32; 2],
    /// Window y measured down from the top edge as triangle setup sees it (unfused).
    pub y_down: f32,
    /// 1 / clip w (perspective-correct interpolation).
    pub inv_w: f32,
    /// RGBA (the primary colour).
    pub color: [f32; 4],
    /// The secondary colour (`GL_SEPARATE_SPECULAR_COLOR`; zero otherwise), interpolated
    /// apart from the primary and added per fragment (GL 1.5 section 3.9).
    pub secondary: [f32; 3],
}

impl WinVertex {
    /// The primary and secondary colours summed, as a fragment at this vertex has them.
    pub fn total_color(&self) -> [f32; 4] {
        let (c, s) = (self.color, self.secondary);
        if s == [0.0; 3] {
            return c;
        }
        let cl = |x: f32| x.min(1.0);
        [cl(c[0] + s[0]), cl(c[1] + s[1]), cl(c[2] + s[2]), c[3]]
    }
}

/// Largest window-coordinate magnitude considered; clipped primitives stay far inside,
/// and fixed-point corners and edge functions cannot overflow below it.
const LIMIT: f32 = (1 << 20) as f32;

/// llvmpipe's fixed-point y adjustment of a point under the bottom-edge fill rule (the
/// state tracker sets that rule for GL's window framebuffers): one 1/256 pixel.
const BOTTOM_EDGE_ADJUST: i64 = 1;

fn finite(v: &WinVertex) -> bool {
    v.pos.iter().all(|c| c.is_finite() && c.abs() < LIMIT) && v.inv_w.is_finite()
}

/// Round to nearest with halfway cases away from zero, computed as `(int)(f + 0.5f)`
/// is in single precision: the addition rounds first (so 0.49999997 gives 1), as
/// llvmpipe's line set-up rounds. NaN gives 0.
#[inline]
fn iround(f: f32) -> i64 {
    if f >= 0.0 {
        (f + 0.5) as i64
    } else {
        (f - 0.5) as i64
    }
}

/// A window coordinate (pixel centres already moved to integers) in fixed point.
#[inline]
fn snap(v: f32) -> i64 {
    iround(v * FIXED_ONE as f32)
}

/// `f - floor(f)`.
#[inline]
fn fract(f: f32) -> f32 {
    f - f.floor()
}

/// `v >= 0` (so +0 and -0 count as positive).
#[inline]
fn sign(v: f32) -> bool {
    v >= 0.0
}

/// Where the two ends of the parallelogram go: offsets (x, y) added to the first and
/// second end (in corner order) before snapping, and whether the corner order runs
/// from the segment's second vertex to its first.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Ends {
    off1: (f32, f32),
    off2: (f32, f32),
    swapped: bool,
}

/// The end tests of an x-major segment `p1`–`p2` (top-down frame), `d = p1 - p2`.
///
/// `draw_start` and `draw_end` say whether the diamond-exit rule gives the pixel of
/// each end; "will draw" whether the parallelogram cut at the end's own x already
/// covers that pixel's centre. Where the two disagree the end moves half a pixel along
/// the segment, to the edge of its pixel column.
fn x_major_ends(p1: [f32; 2], p2: [f32; 2], d: (f32, f32)) -> Ends {
    let (dx, dy) = d;
    let x1diff = fract(p1[0]) - 0.5;
    let y1diff = fract(p1[1]) - 0.5;
    let x2diff = fract(p2[0]) - 0.5;
    let mut y2diff = fract(p2[1]) - 0.5;
    let dydx = dy / dx;
    if y2diff == -0.5 && dy < 0.0 {
        y2diff = 0.5;
    }
    let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
        true
    } else if sign(x1diff) == sign(-dx) {
        false
    } else if sign(-y1diff) != sign(dy) {
        true
    } else {
        let yi = fract(p1[1]) + x1diff * dydx;
        yi < 1.0 && yi > 0.0
    };
    // An end inside its diamond, or before the pixel centre, does not produce the pixel.
    let draw_end = x2diff.abs() + y2diff.abs() >= 0.5
        && sign(x2diff) == sign(-dx)
        && (sign(-y2diff) == sign(dy) || {
            let yi = fract(p2[1]) + x2diff * dydx;
            yi < 1.0 && yi > 0.0
        });
    let will_draw_start = sign(-x1diff) != sign(dx);
    let will_draw_end = sign(x2diff) == sign(-dx) || x2diff == 0.0;
    let along = |o: f32| (o, o * dydx);
    let mut start = (0.0, 0.0);
    let mut end = (0.0, 0.0);
    // Corners run from the end with the larger x.
    let swapped = dx < 0.0;
    let half = if swapped { -0.5 } else { 0.5 };
    if will_draw_start != draw_start {
        start = along(-x1diff + half);
    }
    if will_draw_end != draw_end {
        end = along(-x2diff + half);
    }
    if swapped {
        Ends {
            off1: end,
            off2: start,
            swapped,
        }
    } else {
        Ends {
            off1: start,
            off2: end,
            swapped,
        }
    }
}

/// The end tests of a y-major segment: [`x_major_ends`] with the roles of x and y
/// exchanged, except that the end's intersection test includes 0.
fn y_major_ends(p1: [f32; 2], p2: [f32; 2], d: (f32, f32)) -> Ends {
    let (dx, dy) = d;
    let x1diff = fract(p1[0]) - 0.5;
    let y1diff = fract(p1[1]) - 0.5;
    let mut x2diff = fract(p2[0]) - 0.5;
    let y2diff = fract(p2[1]) - 0.5;
    let dxdy = dx / dy;
    if x2diff == -0.5 && dx < 0.0 {
        x2diff = 0.5;
    }
    let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
        true
    } else if sign(-y1diff) == sign(dy) {
        false
    } else if sign(x1diff) != sign(-dx) {
        true
    } else {
        let xi = fract(p1[0]) + y1diff * dxdy;
        xi < 1.0 && xi > 0.0
    };
    let draw_end = x2diff.abs() + y2diff.abs() >= 0.5
        && sign(-y2diff) == sign(dy)
        && (sign(x2diff) == sign(-dx) || (0.0..1.0).contains(&(fract(p2[0]) + y2diff * dxdy)));
    let will_draw_start = sign(y1diff) == sign(dy);
    let will_draw_end = sign(-y2diff) == sign(dy) || y2diff == 0.0;
    let along = |o: f32| (o * dxdy, o);
    let mut start = (0.0, 0.0);
    let mut end = (0.0, 0.0);
    // Corners run from the end with the smaller y.
    let swapped = dy > 0.0;
    let half = if swapped { 0.5 } else { -0.5 };
    if will_draw_start != draw_start {
        start = along(-y1diff + half);
    }
    if will_draw_end != draw_end {
        end = along(-y2diff + half);
    }
    if swapped {
        Ends {
            off1: end,
            off2: start,
            swapped,
        }
    } else {
        Ends {
            off1: start,
            off2: end,
            swapped,
        }
    }
}

/// One edge function `E(x, y) = c + step_x x + step_y y` over pixel indices of the
/// top-down frame; a pixel is inside the parallelogram where all four are > 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Edge {
    c: i64,
    step_x: i64,
    step_y: i64,
}

/// A set-up line: its four edges and the inclusive pixel box of its corners.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Quad {
    edges: [Edge; 4],
    x0: i64,
    y0: i64,
    x1: i64,
    y1: i64,
    x_major: bool,
}

impl Quad {
    /// The parallelogram of segment `p1`–`p2` (top-down window coordinates), `width`
    /// whole pixels wide. `None` for a segment of zero length.
    fn new(p1: [f32; 2], p2: [f32; 2], width: i64) -> Option<Quad> {
        let dx = p1[0] - p2[0];
        let dy = p1[1] - p2[1];
        if dx * dx + dy * dy == 0.0 {
            return None;
        }
        let half = width * FIXED_ONE / 2;
        let x_major = dx.abs() >= dy.abs();
        let ends = if x_major {
            x_major_ends(p1, p2, (dx, dy))
        } else {
            y_major_ends(p1, p2, (dx, dy))
        };
        let (q1, q2) = if ends.swapped { (p2, p1) } else { (p1, p2) };
        let x1 = snap(q1[0] + ends.off1.0 - PIXEL_CENTER);
        let y1 = snap(q1[1] + ends.off1.1 - PIXEL_CENTER);
        let x2 = snap(q2[0] + ends.off2.0 - PIXEL_CENTER);
        let y2 = snap(q2[1] + ends.off2.1 - PIXEL_CENTER);
        // Clockwise in the top-down frame (interior on the right of each edge in
        // y-up terms, where the edge functions are positive).
        let (x, y) = if x_major {
            (
                [x1, x2, x2, x1],
                [y1 - half, y2 - half, y2 + half, y1 + half],
            )
        } else {
            (
                [x1 - half, x2 - half, x2 + half, x1 + half],
                [y1, y2, y2, y1],
            )
        };
        let edges = std::array::from_fn(|i| {
            let j = (i + 1) % 4;
            let dcdy = x[i] - x[j];
            let dcdx = y[i] - y[j];
            // A centre on the edge is inside for left edges and, in the top-down frame,
            // for horizontal edges below the interior (the bottom ones on screen).
            let included = dcdx < 0 || (dcdx == 0 && dcdy < 0);
            Edge {
                c: dcdx * x[i] - dcdy * y[i] + i64::from(included),
                step_x: -dcdx * FIXED_ONE,
                step_y: dcdy * FIXED_ONE,
            }
        });
        let (min_x, max_x) = (x.iter().min()?, x.iter().max()?);
        let (min_y, max_y) = (y.iter().min()?, y.iter().max()?);
        // llvmpipe's box: pixels whose centres lie in [min, max) in x and (min, max] in y.
        Some(Quad {
            edges,
            x0: (min_x + FIXED_ONE - 1) >> SUBPIXEL_BITS,
            x1: ((max_x + FIXED_ONE - 1) >> SUBPIXEL_BITS) - 1,
            y0: (min_y + FIXED_ONE) >> SUBPIXEL_BITS,
            y1: ((max_y + FIXED_ONE) >> SUBPIXEL_BITS) - 1,
            x_major,
        })
    }

    /// The covered pixels `lo..=hi` of row `y` within columns `x0..=x1` (empty when
    /// `lo > hi`): exactly the pixels whose four edge functions are positive.
    fn span(&self, y: i64, x0: i64, x1: i64) -> (i64, i64) {
        let (mut lo, mut hi) = (x0, x1);
        for e in &self.edges {
            let v = e.c + e.step_y * y;
            if e.step_x > 0 {
                // v + s x > 0  <=>  x >= ceil((1 - v) / s)
                lo = lo.max(-(v - 1).div_euclid(e.step_x));
            } else if e.step_x < 0 {
                // v - s x > 0  <=>  x <= floor((v - 1) / s)
                hi = hi.min((v - 1).div_euclid(-e.step_x));
            } else if v <= 0 {
                return (1, 0);
            }
        }
        (lo, hi)
    }
}

/// An attribute along the line, `a(x, y) = a0 + dx x + dy y` over pixel indices of the
/// top-down frame (one of `dx`, `dy` is zero).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct LinePlane {
    a0: f32,
    dx: f32,
    dy: f32,
}

impl LinePlane {
    /// The value at pixel `(x, y)`, with llvmpipe's two fused multiply-adds.
    #[inline(always)]
    fn at(&self, x: f32, y: f32) -> f32 {
        self.dy.mul_add(y, self.dx.mul_add(x, self.a0))
    }
}

/// Draws the segment `a`–`b` of `width` pixels (rounded half up, at least 1) into the
/// pixels of `rect` = [x0, y0, x1, y1) (GL window coordinates). `perspective` selects
/// perspective-correct colour interpolation; `flat` gives one colour.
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
    let height = i64::from(fb.height);
    // The top-down frame.
    let p1 = a.line_pos;
    let p2 = b.line_pos;
    let width = if width >= 1.0 {
        iround(width.min(LIMIT))
    } else {
        1
    };
    let Some(quad) = Quad::new(p1, p2, width) else {
        return;
    };
    let x0 = quad.x0.max(rect[0]);
    let x1 = quad.x1.min(rect[2] - 1);
    let y0 = quad.y0.max(height - rect[3]);
    let y1 = quad.y1.min(height - 1 - rect[1]);
    if x0 > x1 || y0 > y1 {
        return;
    }

    // The preferred wide-lines formula: the gradient of an attribute runs along the
    // major axis, d a / d major = (a1 - a2) / (major1 - major2).
    let dx = p1[0] - p2[0];
    let dy = p1[1] - p2[1];
    let inv_len2 = 1.0 / (dx * dx + dy * dy);
    let (gx, gy) = if quad.x_major {
        let dydx = dy / dx;
        (dx * (1.0 + dydx * dydx), 0.0)
    } else {
        let dxdy = dx / dy;
        (0.0, dy * (1.0 + dxdy * dxdy))
    };
    let plane = |a1: f32, a2: f32| {
        let da = a1 - a2;
        let pdx = da * gx * inv_len2;
        let pdy = da * gy * inv_len2;
        let a0 = a1 - (pdx * (p1[0] - PIXEL_CENTER) + pdy * (p1[1] - PIXEL_CENTER));
        LinePlane {
            a0,
            dx: pdx,
            dy: pdy,
        }
    };
    let z = plane(a.pos[2], b.pos[2]);
    let colors: [LinePlane; 4] = match flat {
        Some(_) => [LinePlane::default(); 4],
        None if perspective => {
            std::array::from_fn(|i| plane(a.color[i] * a.inv_w, b.color[i] * b.inv_w))
        }
        None => std::array::from_fn(|i| plane(a.color[i], b.color[i])),
    };
    // The secondary colour's planes, when there is one (a zero secondary adds nothing).
    let secondary: Option<[LinePlane; 3]> = match flat {
        Some(_) => None,
        None if a.secondary == [0.0; 3] && b.secondary == [0.0; 3] => None,
        None if perspective => Some(std::array::from_fn(|i| {
            plane(a.secondary[i] * a.inv_w, b.secondary[i] * b.inv_w)
        })),
        None => Some(std::array::from_fn(|i| {
            plane(a.secondary[i], b.secondary[i])
        })),
    };
    let inv_w = (flat.is_none() && perspective).then(|| plane(a.inv_w, b.inv_w));

    let width_px = fb.width as usize;
    for y in y0..=y1 {
        let (lo, hi) = quad.span(y, x0, x1);
        let row = (height - 1 - y) as usize * width_px;
        let fy = y as f32;
        for x in lo..=hi {
            let fx = x as f32;
            let color = match flat {
                Some(c) => c,
                None => {
                    let c = colors.map(|p| p.at(fx, fy));
                    let r = inv_w.map(|w| 1.0 / w.at(fx, fy));
                    let c = match r {
                        Some(r) => c.map(|v| v * r),
                        None => c,
                    };
                    match &secondary {
                        // The fragment shader adds the interpolated secondary colour to
                        // the primary, unclamped (as `raster::WithSecondary`).
                        Some(sp) => {
                            let s = sp.map(|p| p.at(fx, fy));
                            let s = match r {
                                Some(r) => s.map(|v| v * r),
                                None => s,
                            };
                            [c[0] + s[0], c[1] + s[1], c[2] + s[2], c[3]]
                        }
                        None => c,
                    }
                }
            };
            fragment::<D, B>(fb, target, row + x as usize, z.at(fx, fy), color);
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
    // GL 1.5 section 3.3.1: the width rounds to an integer (at least 1; as llvmpipe
    // rounds the 8-bit fixed-point width); an odd width centres the square on the pixel
    // containing the point, an even one on the nearest pixel corner. llvmpipe decides
    // "containing" on the position snapped to 1/256 pixel in its y-down frame, with the
    // bottom-edge rule's one-unit adjustment of y (`try_setup_point`, legacy points), so
    // a point within 1/512 of a pixel edge lands in the next pixel; minigl does the same.
    let n = ((snap(size) + FIXED_ONE / 2 - 1) >> SUBPIXEL_BITS).max(1);
    let first = |fixed: i64| {
        if n % 2 == 1 {
            (fixed >> SUBPIXEL_BITS) - (n - 1) / 2
        } else {
            ((fixed + FIXED_ONE / 2) >> SUBPIXEL_BITS) - n / 2
        }
    };
    let x0 = first(snap(v.line_pos[0]));
    // First row from the top, then the square's lowest row counted up from the bottom.
    let top = first(snap(v.line_pos[1]) - BOTTOM_EDGE_ADJUST);
    let y0 = fb.height as i64 - top - n;
    let width_px = fb.width as usize;
    for y in y0.max(rect[1])..(y0 + n).min(rect[3]) {
        for x in x0.max(rect[0])..(x0 + n).min(rect[2]) {
            fragment::<D, B>(
                fb,
                target,
                y as usize * width_px + x as usize,
                v.pos[2],
                v.total_color(),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Covered pixels of a segment in the top-down frame, by brute force over the box.
    fn brute(q: &Quad) -> Vec<(i64, i64)> {
        let mut out = vec![];
        for y in q.y0..=q.y1 {
            for x in q.x0..=q.x1 {
                if q.edges
                    .iter()
                    .all(|e| e.c + e.step_x * x + e.step_y * y > 0)
                {
                    out.push((x, y));
                }
            }
        }
        out
    }

    fn spans(q: &Quad) -> Vec<(i64, i64)> {
        let mut out = vec![];
        for y in q.y0..=q.y1 {
            let (lo, hi) = q.span(y, q.x0, q.x1);
            out.extend((lo..=hi).map(|x| (x, y)));
        }
        out
    }

    #[test]
    fn row_spans_are_the_pixels_the_edge_functions_select() {
        // A small deterministic generator (no external randomness).
        let mut s: u32 = 0x1234_5678;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let coord = |n: &mut dyn FnMut() -> u32| {
            // Mix of pixel centres, pixel edges, quarter pixels and arbitrary values.
            let base = (n() % 40) as f32;
            match n() % 4 {
                0 => base + 0.5,
                1 => base,
                2 => base + (n() % 4) as f32 * 0.25,
                _ => base + (n() % 1000) as f32 / 1000.0,
            }
        };
        let mut nonempty = 0;
        for i in 0..4000 {
            let p1 = [coord(&mut next), coord(&mut next)];
            let p2 = [coord(&mut next), coord(&mut next)];
            let Some(q) = Quad::new(p1, p2, 1 + i % 4) else {
                continue;
            };
            let b = brute(&q);
            nonempty += usize::from(!b.is_empty());
            assert_eq!(spans(&q), b, "{p1:?} {p2:?} width {}", 1 + i % 4);
        }
        assert!(nonempty > 3500, "{nonempty}");
    }

    #[test]
    fn rounding_is_half_away_from_zero_in_single_precision() {
        assert_eq!(iround(2.5), 3);
        assert_eq!(iround(-2.5), -3);
        assert_eq!(iround(1.4999999), 1);
        // 0.49999997 + 0.5 rounds to 1.0 in f32.
        assert_eq!(iround(0.499_999_97), 1);
        assert_eq!(iround(f32::NAN), 0);
        assert_eq!(snap(0.5 / 256.0), 1);
        assert_eq!(snap(-0.5 / 256.0), -1);
    }

    #[test]
    fn zero_length_segments_have_no_quad() {
        assert!(Quad::new([3.5, 2.5], [3.5, 2.5], 1).is_none());
    }

    #[test]
    fn a_horizontal_segment_between_centres_covers_its_half_open_run() {
        // Centres 2.5 .. 6.5 on row 1 (top-down): pixels 2..=5, the end pixel left out.
        let q = Quad::new([2.5, 1.5], [6.5, 1.5], 1).unwrap();
        assert_eq!(spans(&q), (2..=5).map(|x| (x, 1)).collect::<Vec<_>>());
        // Reversed: 6.5 -> 2.5 gives pixels 3..=6.
        let q = Quad::new([6.5, 1.5], [2.5, 1.5], 1).unwrap();
        assert_eq!(spans(&q), (3..=6).map(|x| (x, 1)).collect::<Vec<_>>());
    }
}
