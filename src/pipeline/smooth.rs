//! Antialiased lines and points (`GL_LINE_SMOOTH`, `GL_POINT_SMOOTH`; GL 1.5 sections
//! 3.4.3 and 3.3.2), as Mesa's llvmpipe draws them: through the draw module's
//! `draw_pipe_aaline.c` and `draw_pipe_aapoint.c`, which turn each line or point into a
//! quad of two triangles carrying a generic attribute, and a fragment shader that
//! multiplies the fragment's alpha by a coverage computed from that attribute.
//!
//! A line of half-width `hw` (1 for widths up to 1, else `width / 2 + 1/2`) becomes the
//! rectangle around it lengthened by half a pixel at each end; the attribute runs from
//! `(-hw, hw, -hl, hl)` to `(hw, hw, hl, hl)` across and along it (`hl` half the length
//! plus 1/2, or twice the half length under one pixel), and the coverage is
//! `sat(hw - |s|) · sat(hl - |r|)`. A point of radius `r` (1 for sizes up to 2, else
//! `size / 2`) becomes the square `±r` around it with the attribute `(±1, ±1, k, 1)`,
//! `k = (1 - 1/r)²`; a fragment whose `d = s² + t²` exceeds 1 is discarded, and the
//! alpha is multiplied by `(1 - d) / (1 - k)` where `d <= k` (1 elsewhere) — the
//! comparison as Mesa 22.3's `nir_lower_aapoint_fs` writes it.
//!
//! The triangles are rasterized as any triangle is (snapped, with the tie rule),
//! without culling, stipple or polygon offset (the stages switch to a plain rasterizer
//! state), and the attributes are interpolated like colours.

use super::fragment::{Blend, DepthTest};
use super::lines::WinVertex;
use super::raster::{fragment, row_span, Target};
use super::setup::{coverage, fixed_area, setup_order, snap, snap_y_down, PlaneBasis};
use crate::framebuffer::Framebuffer;

/// A vertex of the quads made of a smooth line or point: window position (y measured
/// down from the top edge, as the draw module holds it), depth, 1/w, colour and the
/// coverage attribute.
#[derive(Clone, Copy, Debug, PartialEq)]
struct AaVertex {
    x: f32,
    y_down: f32,
    z: f32,
    inv_w: f32,
    color: [f32; 4],
    attr: [f32; 4],
}

/// Which coverage the fragment shader computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Line,
    Point,
}

fn vertex(v: &WinVertex, dx: f32, dy: f32, attr: [f32; 4]) -> AaVertex {
    AaVertex {
        x: v.line_pos[0] + dx,
        y_down: v.line_pos[1] + dy,
        z: v.pos[2],
        inv_w: v.inv_w,
        color: v.total_color(),
        attr,
    }
}

/// `min(max(x, 0), 1)`: NIR's `fsat`, lowered for llvmpipe (NaN gives 0, which
/// `f32::clamp` would not).
#[allow(clippy::manual_clamp)]
fn sat(x: f32) -> f32 {
    x.max(0.0).min(1.0)
}

/// The two triangles of a smooth line `a`–`b` of `width` (already clamped).
fn line_quad(a: &WinVertex, b: &WinVertex, width: f32) -> [[AaVertex; 3]; 2] {
    let half_width = if width <= 1.0 { 1.0 } else { 0.5 * width + 0.5 };
    let dx = b.line_pos[0] - a.line_pos[0];
    let dy = b.line_pos[1] - a.line_pos[1];
    let angle = dy.atan2(dx);
    let (c, s) = (angle.cos(), angle.sin());
    let mut half_length = 0.5 * (dx * dx + dy * dy).sqrt();
    if half_length < 0.5 {
        half_length *= 2.0;
    } else {
        half_length += 0.5;
    }
    let (tw, tl) = (half_width, 0.5f32);
    let (hw, hl) = (half_width, half_length);
    let v0 = vertex(a, -tl * c - tw * s, -tl * s + tw * c, [-hw, hw, -hl, hl]);
    let v1 = vertex(a, -tl * c - -tw * s, -tl * s + -tw * c, [hw, hw, -hl, hl]);
    let v2 = vertex(b, tl * c - tw * s, tl * s + tw * c, [-hw, hw, hl, hl]);
    let v3 = vertex(b, tl * c - -tw * s, tl * s + -tw * c, [hw, hw, hl, hl]);
    [[v2, v1, v0], [v3, v1, v2]]
}

/// The two triangles of a smooth point at `v` of `size` (already clamped).
fn point_quad(v: &WinVertex, size: f32) -> [[AaVertex; 3]; 2] {
    let r = if size <= 2.0 { 1.0 } else { 0.5 * size };
    let k = 1.0 / r;
    let k = 1.0 - 2.0 * k + k * k;
    let v0 = vertex(v, -r, -r, [-1.0, -1.0, k, 1.0]);
    let v1 = vertex(v, r, -r, [1.0, -1.0, k, 1.0]);
    let v2 = vertex(v, r, r, [1.0, 1.0, k, 1.0]);
    let v3 = vertex(v, -r, r, [-1.0, 1.0, k, 1.0]);
    [[v0, v1, v2], [v0, v2, v3]]
}

/// Draws a smooth line (GL 1.5 section 3.4.3) into the pixels of `rect`.
#[allow(clippy::too_many_arguments)]
pub fn draw_aa_line<D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    target: &Target<B>,
    rect: [i64; 4],
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    perspective: bool,
    flat: Option<[f32; 4]>,
) {
    let (mut a, mut b) = (*a, *b);
    if let Some(c) = flat {
        // The draw module's flat-shade stage gives both ends the provoking colour.
        a.color = c;
        b.color = c;
    }
    for tri in line_quad(&a, &b, width) {
        raster::<D, B>(fb, target, rect, &tri, perspective, Kind::Line);
    }
}

/// Draws a smooth point (GL 1.5 section 3.3.2) into the pixels of `rect`.
pub fn draw_aa_point<D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    target: &Target<B>,
    rect: [i64; 4],
    v: &WinVertex,
    size: f32,
    perspective: bool,
) {
    for tri in point_quad(v, size) {
        raster::<D, B>(fb, target, rect, &tri, perspective, Kind::Point);
    }
}

/// Rasterizes one triangle of a quad with the coverage shader of `kind`.
fn raster<D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    target: &Target<B>,
    rect: [i64; 4],
    tri: &[AaVertex; 3],
    perspective: bool,
    kind: Kind,
) {
    let finite = |v: &AaVertex| {
        [v.x, v.y_down, v.z, v.inv_w]
            .iter()
            .all(|c| c.is_finite() && c.abs() < (1 << 20) as f32)
    };
    if !tri.iter().all(finite) {
        return;
    }
    let h = fb.height as f32;
    let fixed = tri.map(|v| (snap(v.x), snap_y_down(v.y_down, h)));
    let area = fixed_area(&fixed);
    if area == 0 {
        return;
    }
    let Some(cov) = coverage(fixed, area, rect, i64::from(fb.height) - 1) else {
        return;
    };
    // Planes in llvmpipe's vertex order and y-down frame, as for any triangle.
    let tri = setup_order(area).map(|i| tri[i]);
    let Some(basis) = PlaneBasis::new(tri.map(|v| [v.x, v.y_down])) else {
        return;
    };
    let z = basis.plane(tri.map(|v| v.z));
    let w = |k: usize| if perspective { tri[k].inv_w } else { 1.0 };
    let inv_w = basis.plane([w(0), w(1), w(2)]);
    let plane_of = |f: &dyn Fn(&AaVertex) -> f32| {
        basis.plane([f(&tri[0]) * w(0), f(&tri[1]) * w(1), f(&tri[2]) * w(2)])
    };
    let color: [_; 4] = std::array::from_fn(|i| plane_of(&|v| v.color[i]));
    let attr: [_; 4] = std::array::from_fn(|i| plane_of(&|v| v.attr[i]));
    let width = fb.width as usize;
    for y in cov.y0..=cov.y1 {
        let c = cov.edges.each_ref().map(|e| e.at(cov.x0, y));
        let (lo, hi) = row_span(&cov.edges, c, cov.x0, cov.x1);
        let fy = cov.plane_y(y);
        for x in lo.max(0)..=hi {
            let fx = x as f32;
            let r = 1.0 / inv_w.at(fx, fy);
            let t = attr.map(|p| p.at(fx, fy) * r);
            let mut rgba = color.map(|p| p.at(fx, fy) * r);
            let factor = match kind {
                Kind::Line => sat(t[1] + -t[0].abs()) * sat(t[3] + -t[2].abs()),
                Kind::Point => {
                    let d = t[0] * t[0] + t[1] * t[1];
                    if t[3] < d {
                        continue;
                    }
                    let coverage = (1.0 / (t[3] + -t[2])) * (t[3] + -d);
                    if t[2] >= d {
                        coverage
                    } else {
                        t[3]
                    }
                }
            };
            rgba[3] *= factor;
            fragment::<D, B>(
                fb,
                target,
                y as usize * width + x as usize,
                z.at(fx, fy),
                rgba,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f32, y: f32) -> WinVertex {
        WinVertex {
            pos: [x, 64.0 - y, 0.5],
            line_pos: [x, y],
            y_down: y,
            inv_w: 1.0,
            color: [1.0; 4],
            secondary: [0.0; 3],
        }
    }

    #[test]
    fn a_horizontal_line_becomes_its_rectangle_half_a_pixel_longer() {
        let [t0, t1] = line_quad(&at(10.0, 5.0), &at(20.0, 5.0), 1.0);
        // v0 and v1 at the start, 1 pixel either side, half a pixel back.
        assert_eq!((t0[2].x, t0[2].y_down), (9.5, 6.0));
        assert_eq!((t0[1].x, t0[1].y_down), (9.5, 4.0));
        assert_eq!((t1[0].x, t1[0].y_down), (20.5, 4.0));
        assert_eq!(t0[2].attr, [-1.0, 1.0, -5.5, 5.5]);
    }

    #[test]
    fn small_points_have_radius_one_and_no_attenuation_band() {
        let [t, _] = point_quad(&at(3.0, 3.0), 1.0);
        assert_eq!(t[0].attr[2], 0.0);
        assert_eq!((t[0].x, t[2].x), (2.0, 4.0));
        let [t, _] = point_quad(&at(3.0, 3.0), 8.0);
        assert_eq!(t[0].attr[2], 0.5625, "(1 - 1/4)^2");
    }
}
