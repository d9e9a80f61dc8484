//! Colour sources used only by the `fast` profile (`crate::profile`): screen-linear
//! colour stepped along each span in fixed-point integers instead of evaluating a float
//! plane at every pixel. GL 1.5 section 3.5.1 asks only that colour be interpolated
//! approximately as equation 3.6 (and section 5.6 lets `GL_FASTEST` drop the
//! perspective correction); the result differs from the `exact` profile by at most
//! [`MAX_COLOR_ERROR`] per channel.
//!
//! Coverage, depth, the fragment operations and the span loop are the `exact` ones
//! ([`super::raster`]); only the colour of a covered pixel is computed differently.

use super::fragment::{pack_color, Blend, DepthTest};
use super::raster::{
    fill_triangle, row_span, span_depth, write_words, Flat, RowPlane, Rows, Shader, Target, CHUNK,
    SMALL,
};
use super::setup::{Coverage, Plane};

/// Fraction bits below the 8-bit colour value in the fixed-point colour steps.
pub const COLOR_FRAC_BITS: u32 = 16;
/// Largest 8-bit colour value.
const UNORM8_MAX: f32 = 255.0;
/// A colour value of 1.0 in fixed point: 255 with [`COLOR_FRAC_BITS`] fraction bits.
const COLOR_SCALE: f32 = UNORM8_MAX * (1u32 << COLOR_FRAC_BITS) as f32;
/// Half of one 8-bit step in fixed point: added once so that truncation rounds to nearest.
const COLOR_HALF: f32 = (1u32 << (COLOR_FRAC_BITS - 1)) as f32;
/// Largest fixed-point value that converts to 255 (`256 << COLOR_FRAC_BITS` - 1).
const COLOR_FIXED_MAX: i64 = (256i64 << COLOR_FRAC_BITS) - 1;
/// Bits per packed channel.
const CHANNEL_BITS: u32 = 8;

/// Largest difference per 8-bit channel from the `exact` profile's colour, for
/// screen-linear primitives (constant `w`): the float start value of each span is within
/// a small fraction of a step of `exact`'s per-pixel plane value, the fixed-point step
/// loses less than 2^-16 of a step per pixel over at most [`super::raster::CHUNK`]
/// pixels, and ties round up instead of to even, so a value can land one 8-bit step away.
/// Blending combines such colours (and alphas) again, so blended pixels may differ by
/// [`MAX_BLENDED_COLOR_ERROR`] (measured on the `profile` tests' scene).
pub const MAX_COLOR_ERROR: u8 = 1;
/// Largest measured difference per channel from `exact` on blended scenes with
/// constant `w` (a source colour and its alpha each off by one step).
pub const MAX_BLENDED_COLOR_ERROR: u8 = 2;

/// Screen-linear colour (`GL_FASTEST`, GL 1.5 section 5.6) stepped in fixed point along
/// each span: per span one plane evaluation per channel, then one integer addition per
/// channel and pixel.
#[derive(Clone, Copy, Debug)]
pub struct FixedAffine {
    /// Planes of the colour channels (RGBA) already scaled by [`COLOR_SCALE`], with
    /// [`COLOR_HALF`] added.
    planes: [Plane; 4],
}

impl FixedAffine {
    /// From the colour planes (RGBA, values in [0, 1]).
    pub fn new(planes: [Plane; 4]) -> FixedAffine {
        FixedAffine {
            planes: planes.map(|p| Plane {
                a0: p.a0 * COLOR_SCALE + COLOR_HALF,
                dx: p.dx * COLOR_SCALE,
                dy: p.dy * COLOR_SCALE,
                bias: 0.0,
            }),
        }
    }
}

/// A fixed-point colour value (or step) from its scaled float: truncated, saturated to
/// `i32` (NaN gives 0), as `as` converts.
#[inline(always)]
fn to_fixed(v: f32) -> i32 {
    v as i32
}

impl FixedAffine {
    /// The fixed-point colour of pixel `x0` of row `y` and its step per pixel, when the
    /// `n` pixels from `x0` on all stay within the 8-bit range (the values are linear
    /// along the row, so testing both ends suffices); `None` when some need clamping.
    #[inline(always)]
    fn steps(&self, x0: i64, y: f32, n: usize) -> Option<([i32; 4], [i32; 4])> {
        let x = x0 as f32;
        let start = self.planes.map(|p| to_fixed(p.at(x, y)));
        let step = self.planes.map(|p| to_fixed(p.dx));
        let last = n.saturating_sub(1) as i64;
        let in_range = (0..4).all(|k| {
            let s = i64::from(start[k]);
            let e = s + last * i64::from(step[k]);
            (0..=COLOR_FIXED_MAX).contains(&s) && (0..=COLOR_FIXED_MAX).contains(&e)
        });
        in_range.then_some((start, step))
    }
}

impl Shader for FixedAffine {
    /// Colours are stepped in fixed point from the start of the span.
    const SPAN_IS_PER_PIXEL: bool = false;

    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        self.planes
            .map(|p| (p.at(x, y) - COLOR_HALF) * (1.0 / COLOR_SCALE))
    }

    #[inline(always)]
    fn span(&self, x0: i64, y: f32, out: &mut [u32]) {
        if out.is_empty() {
            return;
        }
        match self.steps(x0, y, out.len()) {
            Some((start, step)) => span_in_range(start, step, out),
            None => {
                // Far from the 8-bit range the values may not fit 32 bits: 64-bit here.
                let x = x0 as f32;
                let start = self.planes.map(|p| p.at(x, y) as i64);
                let step = self.planes.map(|p| p.dx as i64);
                span_clamped(start, step, out);
            }
        }
    }
}

/// Packs the colours `start + i step` (fixed point, all within the 8-bit range) of
/// pixels `i = 0, 1, ..` into `out`: four induction variables, which the compiler
/// vectorizes without a multiplication.
#[inline(always)]
fn span_in_range(start: [i32; 4], step: [i32; 4], out: &mut [u32]) {
    let [mut r, mut g, mut b, mut a] = start;
    let [sr, sg, sb, sa] = step;
    for o in out.iter_mut() {
        *o = pack_fixed(r, g, b, a);
        r = r.wrapping_add(sr);
        g = g.wrapping_add(sg);
        b = b.wrapping_add(sb);
        a = a.wrapping_add(sa);
    }
}

/// [`span_in_range`] for spans whose ends leave the 8-bit range: each value
/// `start + i step` (64-bit fixed point) clamped.
#[inline(never)]
fn span_clamped(start: [i64; 4], step: [i64; 4], out: &mut [u32]) {
    for (i, o) in out.iter_mut().enumerate() {
        let i = i as i64;
        let ch = |k: usize| {
            let v = start[k].saturating_add(i.saturating_mul(step[k]));
            (v.clamp(0, COLOR_FIXED_MAX) >> COLOR_FRAC_BITS) as u32
        };
        *o = ch(0)
            | ch(1) << CHANNEL_BITS
            | ch(2) << (2 * CHANNEL_BITS)
            | ch(3) << (3 * CHANNEL_BITS);
    }
}

/// Packs four fixed-point channels (each within the 8-bit range) into RGBA8.
#[inline(always)]
fn pack_fixed(r: i32, g: i32, b: i32, a: i32) -> u32 {
    let ch = |v: i32| (v as u32) >> COLOR_FRAC_BITS;
    ch(r) | ch(g) << CHANNEL_BITS | ch(b) << (2 * CHANNEL_BITS) | ch(a) << (3 * CHANNEL_BITS)
}

/// Fills a triangle with [`FixedAffine`] colour: the pixels, depths and fragment
/// operations of [`fill_triangle`], with each row's span processed in one fused loop
/// (colour stepped in integers, depth test, blend and writes together) instead of in
/// staged chunks. Spans whose colour needs clamping, narrow triangles and unaligned
/// colour storage take [`fill_triangle`]'s staged path with the same colour source.
pub fn fill_fixed<D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &FixedAffine,
) {
    if cov.x1 - cov.x0 < SMALL as i64 {
        return fill_triangle::<FixedAffine, D, B>(rows, target, cov, z, shader);
    }
    let edges = &cov.edges;
    for y in cov.y0..=cov.y1 {
        let c = edges.each_ref().map(|e| e.at(cov.x0, y));
        let (lo, hi) = row_span(edges, c, cov.x0, cov.x1);
        if lo > hi || lo < 0 {
            continue;
        }
        let n = (hi - lo + 1) as usize;
        let Some((color, depth)) = rows.span(y, lo as usize, n) else {
            continue;
        };
        let fy = cov.plane_y(y);
        let Some((start, step)) = shader.steps(lo, fy, n) else {
            staged::<D, B>(target, z, fy, lo, shader, depth, color);
            continue;
        };
        let Ok(words) = bytemuck::try_cast_slice_mut::<u8, u32>(&mut *color) else {
            staged::<D, B>(target, z, fy, lo, shader, depth, color);
            continue;
        };
        let zrow = RowPlane::new(z, fy);
        let f = match (zrow.dx == 0.0, target.depth_write) {
            (true, true) => fused::<D, B, true, true>,
            (true, false) => fused::<D, B, true, false>,
            (false, true) => fused::<D, B, false, true>,
            (false, false) => fused::<D, B, false, false>,
        };
        f(target, &zrow, lo, start, step, depth, words);
    }
}

/// Fills a triangle of one colour (`src`, packed RGBA8; `color` the same in float for
/// the wide path): boxes narrower than [`SMALL`] pixels row by row in one scalar loop
/// per span (depth, test, blend and writes together, no staging buffers), wider ones by
/// [`fill_triangle`]. The pixels, depths and colours are those of [`fill_triangle`]
/// with the `Flat` shader.
pub fn fill_flat<D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    color: [f32; 4],
) {
    if cov.x1 - cov.x0 >= SMALL as i64 {
        return fill_triangle::<Flat, D, B>(rows, target, cov, z, &Flat::new(color));
    }
    // Depth constant along rows (`dx x` is the same zero for every x >= 0): one
    // conversion per row instead of per pixel, the same value.
    if z.dx == 0.0 {
        fill_flat_small::<D, B, true>(rows, target, cov, z, pack_color(color));
    } else {
        fill_flat_small::<D, B, false>(rows, target, cov, z, pack_color(color));
    }
}

/// [`fill_flat`] for boxes narrower than [`SMALL`] pixels, with packed colour `src`;
/// `Z_CONST` when the depth plane does not vary in x. Every pixel of each row of the
/// box is visited in one branch-free loop: the edge functions are stepped in integers
/// (exactly the values [`fill_triangle`] tests) and a pixel outside the triangle is
/// written back unchanged, instead of first searching each row's span.
#[inline(always)]
fn fill_flat_small<D: DepthTest, B: Blend, const Z_CONST: bool>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    src: u32,
) {
    if B::TESTS && !target.blend.keep(src) {
        // One colour for the whole triangle: the alpha test rejects all of it.
        return;
    }
    let (Ok(xs), Ok(w)) = (
        usize::try_from(cov.x0),
        usize::try_from(cov.x1 - cov.x0 + 1),
    ) else {
        return;
    };
    let [e0, e1, e2] = &cov.edges;
    let (s0, s1, s2) = (e0.step_x, e1.step_x, e2.step_x);
    let mut left = [
        e0.at(cov.x0, cov.y0),
        e1.at(cov.x0, cov.y0),
        e2.at(cov.x0, cov.y0),
    ];
    let mask = target.color_mask;
    let depth_write = target.depth_write;
    for y in cov.y0..=cov.y1 {
        let [mut c0, mut c1, mut c2] = left;
        left = [
            left[0] + e0.step_y,
            left[1] + e1.step_y,
            left[2] + e2.step_y,
        ];
        // Sliced from the row rather than by `Rows::span`: measured 1% fewer
        // instructions on W4 in this loop.
        let Some((color_row, depth_row)) = rows.row(y) else {
            continue;
        };
        let (Some(depth), Some(color)) = (
            depth_row.get_mut(xs..xs + w),
            color_row.get_mut(xs * 4..(xs + w) * 4),
        ) else {
            continue;
        };
        let zrow = RowPlane::new(z, cov.plane_y(y));
        let z0 = zrow.depth_at(cov.x0);
        for (i, (d, px)) in depth.iter_mut().zip(color.chunks_exact_mut(4)).enumerate() {
            let inside = (c0 | c1 | c2) >= 0;
            (c0, c1, c2) = (c0 + s0, c1 + s1, c2 + s2);
            let pass = if D::ENABLED {
                let zi = if Z_CONST {
                    z0
                } else {
                    zrow.depth_at(cov.x0 + i as i64)
                };
                let pass = inside & D::pass(zi, *d);
                *d = if pass & depth_write { zi } else { *d };
                pass
            } else {
                inside
            };
            let dst = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
            let m = if pass { mask } else { 0 };
            let out = (target.blend.apply(src, dst) & m) | (dst & !m);
            px.copy_from_slice(&out.to_le_bytes());
        }
    }
}

/// One span in one loop: colour `start + i step` (fixed point, in range), depth from
/// `zrow` (one value for the span when `Z_CONST`: `dx x` is the same zero for every
/// x >= 0), depth test, blend, colour mask and writes. The depth and colour written
/// are those of the staged loops given the same colour.
#[inline(always)]
fn fused<D: DepthTest, B: Blend, const Z_CONST: bool, const DEPTH_WRITE: bool>(
    t: &Target<B>,
    zrow: &RowPlane,
    x0: i64,
    start: [i32; 4],
    step: [i32; 4],
    depth: &mut [u32],
    color: &mut [u32],
) {
    let n = depth.len().min(color.len());
    let (depth, color) = (&mut depth[..n], &mut color[..n]);
    let z0 = zrow.depth_at(x0);
    let mask = t.color_mask;
    let [mut r, mut g, mut b, mut a] = start;
    let [sr, sg, sb, sa] = step;
    for i in 0..n {
        let zi = if !D::ENABLED || Z_CONST {
            z0
        } else {
            zrow.depth_at(x0 + i as i64)
        };
        let src = pack_fixed(r, g, b, a);
        let dst = u32::from_le(color[i]);
        let pass = (!B::TESTS || t.blend.keep(src)) && (!D::ENABLED || D::pass(zi, depth[i]));
        if D::ENABLED && DEPTH_WRITE {
            depth[i] = if pass { zi } else { depth[i] };
        }
        let m = if pass { mask } else { 0 };
        color[i] = ((t.blend.apply(src, dst) & m) | (dst & !m)).to_le();
        r = r.wrapping_add(sr);
        g = g.wrapping_add(sg);
        b = b.wrapping_add(sb);
        a = a.wrapping_add(sa);
    }
}

/// One span in chunks of [`CHUNK`] through the staged write (clamped colour or
/// unaligned storage).
#[inline(never)]
fn staged<D: DepthTest, B: Blend>(
    t: &Target<B>,
    z: &Plane,
    fy: f32,
    lo: i64,
    shader: &FixedAffine,
    depth: &mut [u32],
    color: &mut [u8],
) {
    let zrow = RowPlane::new(z, fy);
    let mut zbuf = [0u32; CHUNK];
    let mut cbuf = [0u32; CHUNK];
    for (k, (d, c)) in depth
        .chunks_mut(CHUNK)
        .zip(color.chunks_mut(CHUNK * 4))
        .enumerate()
    {
        let x = lo + (k * CHUNK) as i64;
        let n = d.len().min(c.len() / 4);
        let zs = &mut zbuf[..n];
        span_depth::<D>(&zrow, x, zs);
        let cs = &mut cbuf[..n];
        shader.span(x, fy, cs);
        write_words::<D, B>(t, zs, cs, &mut d[..n], &mut c[..n * 4]);
    }
}

/// The colour of a triangle whose three vertices have the same colour: the `Flat`
/// shader of that colour, which is what a plane with zero gradients evaluates to.
pub fn uniform_color(cols: &[[f32; 3]; 4]) -> Option<[f32; 4]> {
    cols.iter()
        .all(|c| c[0] == c[1] && c[1] == c[2])
        .then(|| cols.map(|c| c[0]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::fragment::pack_color as pack;
    use crate::pipeline::setup::PlaneBasis;

    #[test]
    fn fixed_spans_are_within_one_step_of_the_float_planes() {
        let mut seed = 11u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut worst = 0u8;
        for _ in 0..2000 {
            let p = [(); 3].map(|_| [rnd() * 300.0, rnd() * 300.0]);
            let Some(basis) = PlaneBasis::new(p) else {
                continue;
            };
            let planes: [Plane; 4] = std::array::from_fn(|_| basis.plane([rnd(), rnd(), rnd()]));
            let fast = FixedAffine::new(planes);
            let y = (rnd() * 300.0).floor();
            let x0 = (rnd() * 300.0).floor() as i64;
            let mut out = [0u32; crate::pipeline::raster::CHUNK];
            fast.span(x0, y, &mut out);
            for (i, &got) in out.iter().enumerate() {
                let x = (x0 + i as i64) as f32;
                let want = pack(planes.map(|p| p.at(x, y)));
                for k in 0..4 {
                    let (a, b) = ((got >> (8 * k)) as u8, (want >> (8 * k)) as u8);
                    worst = worst.max(a.abs_diff(b));
                }
            }
        }
        assert!(worst <= MAX_COLOR_ERROR, "worst {worst}");
    }
}
