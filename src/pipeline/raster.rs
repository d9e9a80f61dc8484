//! Rasterization (per pixel, GL 1.5 sections 3.4-3.5): walks the pixels of a set-up
//! triangle, line or point, computes each fragment's depth and colour, and hands it to
//! the fragment operations. Monomorphized over the colour source, the depth test and
//! the blend, so the inner loop holds no branch on GL state.
//!
//! Triangles are filled row by row: the three edge functions give each row's covered
//! span exactly (integer arithmetic, the same pixels a per-pixel test selects), and the
//! span is processed in chunks of [`CHUNK`] pixels, one stage at a time (depth values,
//! colours, then the depth test and writes) in branch-free loops the compiler
//! vectorizes. Every attribute is still evaluated as `(a0 + dx x) + dy y` at each pixel,
//! the same operations in the same order as the per-pixel definition, so the result is
//! bit-identical to it.
//!
//! Rows are reached through [`Rows`], a band of whole rows of the framebuffer: a tile
//! of [`super::binned`] rasterizes every triangle touching it, in draw order, on its own
//! rows only, so a pixel sees exactly the fragments, in the same order, as in drawing
//! the whole framebuffer one draw at a time.

use super::fragment::{depth_to_fixed, pack_color, Blend, DepthTest};
use super::lighting::{normalize, LightSetup};
use super::setup::{Coverage, Plane};
use super::stipple::StippleRuns;
use crate::framebuffer::Framebuffer;

/// Where a fragment's colour comes from.
pub trait Shader {
    /// Whether [`Shader::span`] gives every pixel `pack_color(color(x, y))` (true unless
    /// a shader steps its colours along the row, as the `fast` profile's do), so that a
    /// single pixel's colour may be computed alone.
    const SPAN_IS_PER_PIXEL: bool = true;

    /// RGBA at pixel `(x, y)` (pixel indices; centres implied).
    fn color(&self, x: f32, y: f32) -> [f32; 4];

    /// Packed RGBA8 of pixels `x0, x0 + 1, ..` of row `y` into `out` (one per pixel),
    /// identical to packing [`Shader::color`] pixel by pixel.
    #[inline(always)]
    fn span(&self, x0: i64, y: f32, out: &mut [u32]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = pack_color(self.color((x0 as i32 + i as i32) as f32, y));
        }
    }

    /// The packed colour of every pixel when it is the same for the whole primitive
    /// (what [`Shader::span`] then writes everywhere), `None` when it may vary.
    #[inline(always)]
    fn uniform(&self) -> Option<u32> {
        None
    }
}

/// A plane evaluated along one row `y` (of the plane's y-down frame), exactly as
/// [`Plane::at`].
#[derive(Clone, Copy)]
pub(crate) struct RowPlane {
    p: Plane,
    pub(crate) dx: f32,
    y: f32,
}

impl RowPlane {
    /// The plane `p` on row `y` (down from the top, `Coverage::plane_y`).
    #[inline(always)]
    pub(crate) fn new(p: &Plane, y: f32) -> RowPlane {
        RowPlane { p: *p, dx: p.dx, y }
    }
    /// The value at column `x`.
    #[inline(always)]
    pub(crate) fn at(&self, x: f32) -> f32 {
        self.p.at(x, self.y)
    }
    /// The 24-bit depth at pixel `x` of the row (the plane being a depth plane).
    #[inline(always)]
    pub(crate) fn depth_at(&self, x: i64) -> u32 {
        depth_to_fixed(self.at(x as i32 as f32))
    }
}

/// One colour for the whole primitive (flat shading, or equal vertex colours), packed
/// once per primitive rather than once per row.
#[derive(Clone, Copy, Debug)]
pub struct Flat {
    /// The colour.
    color: [f32; 4],
    /// `pack_color(color)`.
    packed: u32,
}
impl Flat {
    /// The shader that gives every pixel `color`.
    #[inline]
    pub fn new(color: [f32; 4]) -> Flat {
        Flat {
            color,
            packed: pack_color(color),
        }
    }
}
impl Shader for Flat {
    #[inline(always)]
    fn color(&self, _x: f32, _y: f32) -> [f32; 4] {
        self.color
    }
    #[inline(always)]
    fn span(&self, _x0: i64, _y: f32, out: &mut [u32]) {
        out.fill(self.packed);
    }
    #[inline(always)]
    fn uniform(&self) -> Option<u32> {
        Some(self.packed)
    }
}

/// Perspective-correct interpolation (GL 1.5 equation 3.6): planes of `a / w` and `1 / w`.
#[derive(Clone, Copy, Debug)]
pub struct Perspective {
    /// Planes of colour / w (RGBA).
    pub color: [Plane; 4],
    /// Plane of 1 / w.
    pub inv_w: Plane,
}
impl Shader for Perspective {
    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        let w = 1.0 / self.inv_w.at(x, y);
        [
            self.color[0].at(x, y) * w,
            self.color[1].at(x, y) * w,
            self.color[2].at(x, y) * w,
            self.color[3].at(x, y) * w,
        ]
    }
    #[inline(always)]
    fn span(&self, x0: i64, y: f32, out: &mut [u32]) {
        let iw = RowPlane::new(&self.inv_w, y);
        let c = self.color.map(|p| RowPlane::new(&p, y));
        if iw.dx == 0.0 {
            // 1/w constant along the row (orthographic projections): `dx x` is the same
            // zero for every x >= 0, so one division gives every pixel's w.
            let w = 1.0 / iw.at(x0 as f32);
            if w == 1.0 {
                // c * 1 == c.
                return affine_span(&c, x0, out);
            }
            if c.iter().all(|p| p.dx == 0.0) {
                let x = x0 as f32;
                return out.fill(pack_color([
                    c[0].at(x) * w,
                    c[1].at(x) * w,
                    c[2].at(x) * w,
                    c[3].at(x) * w,
                ]));
            }
            for (i, o) in out.iter_mut().enumerate() {
                let x = (x0 as i32 + i as i32) as f32;
                *o = pack_color([
                    c[0].at(x) * w,
                    c[1].at(x) * w,
                    c[2].at(x) * w,
                    c[3].at(x) * w,
                ]);
            }
            return;
        }
        for (i, o) in out.iter_mut().enumerate() {
            let x = (x0 as i32 + i as i32) as f32;
            let w = 1.0 / iw.at(x);
            *o = pack_color([
                c[0].at(x) * w,
                c[1].at(x) * w,
                c[2].at(x) * w,
                c[3].at(x) * w,
            ]);
        }
    }
}

impl Perspective {
    /// The colour every pixel gets when the colour and `1 / w` planes are constant
    /// (zero gradients: equal vertex colours and depths of an orthographic triangle),
    /// `None` otherwise. Exact: with finite pixel coordinates `dx x` and `dy y` are
    /// signed zeros, so each plane evaluates to its `a0` (a zero `a0` may change sign,
    /// which packing clamps away), and `1 / w` with a non-zero `a0` is `a0` exactly.
    #[inline]
    pub fn constant(&self) -> Option<[f32; 4]> {
        if self.inv_w.flat_value() == 0.0
            || !self.inv_w.is_flat()
            || !self.color.iter().all(Plane::is_flat)
        {
            return None;
        }
        let w = 1.0 / self.inv_w.flat_value();
        Some(self.color.map(|p| p.flat_value() * w))
    }
}

impl Affine {
    /// The colour every pixel gets when all four planes have zero gradients (equal
    /// vertex colours), `None` otherwise; exact as [`Perspective::constant`].
    #[inline]
    pub fn constant(&self) -> Option<[f32; 4]> {
        self.0
            .iter()
            .all(Plane::is_flat)
            .then(|| self.0.map(|p| p.flat_value()))
    }
}

#[inline(always)]
fn affine_span(c: &[RowPlane; 4], x0: i64, out: &mut [u32]) {
    if c.iter().all(|p| p.dx == 0.0) {
        // Colour constant along the row (equal vertex colours): `dx x` is the same zero
        // for every x >= 0.
        let x = x0 as f32;
        return out.fill(pack_color([c[0].at(x), c[1].at(x), c[2].at(x), c[3].at(x)]));
    }
    for (i, o) in out.iter_mut().enumerate() {
        let x = (x0 as i32 + i as i32) as f32;
        *o = pack_color([c[0].at(x), c[1].at(x), c[2].at(x), c[3].at(x)]);
    }
}

/// Screen-linear interpolation (allowed by `GL_PERSPECTIVE_CORRECTION_HINT` = `GL_FASTEST`).
#[derive(Clone, Copy, Debug)]
pub struct Affine(pub [Plane; 4]);
impl Shader for Affine {
    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        [
            self.0[0].at(x, y),
            self.0[1].at(x, y),
            self.0[2].at(x, y),
            self.0[3].at(x, y),
        ]
    }
    #[inline(always)]
    fn span(&self, x0: i64, y: f32, out: &mut [u32]) {
        affine_span(&self.0.map(|p| RowPlane::new(&p, y)), x0, out);
    }
}

/// A plane `a0 + dx x + dy y` in double precision (the `reference` profile).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane64 {
    /// Value at pixel (0, 0).
    pub a0: f64,
    /// Gradient in x.
    pub dx: f64,
    /// Gradient in y.
    pub dy: f64,
}

impl Plane64 {
    /// The plane through values `a` at window positions `p` (pixel centres at +0.5),
    /// `None` for a degenerate triangle.
    pub fn through(p: [[f64; 2]; 3], a: [f64; 3]) -> Option<Plane64> {
        let (x0, y0) = (p[0][0] - 0.5, p[0][1] - 0.5);
        let (dx01, dy01) = (p[0][0] - p[1][0], p[0][1] - p[1][1]);
        let (dx20, dy20) = (p[2][0] - p[0][0], p[2][1] - p[0][1]);
        let area = dx01 * dy20 - dx20 * dy01;
        if area == 0.0 || !area.is_finite() {
            return None;
        }
        let (da01, da20) = (a[0] - a[1], a[2] - a[0]);
        let dx = (da01 * dy20 - dy01 * da20) / area;
        let dy = (dx01 * da20 - da01 * dx20) / area;
        Some(Plane64 {
            a0: a[0] - (dx * x0 + dy * y0),
            dx,
            dy,
        })
    }
    #[inline(always)]
    fn at(&self, x: f64, y: f64) -> f64 {
        self.a0 + self.dx * x + self.dy * y
    }
}

/// Perspective-correct colour in double precision, rounded once (the `reference` profile).
#[derive(Clone, Copy, Debug)]
pub struct Reference {
    /// Planes of colour / w (RGBA).
    pub color: [Plane64; 4],
    /// Plane of 1 / w.
    pub inv_w: Plane64,
}

impl Shader for Reference {
    #[inline]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        let (x, y) = (f64::from(x), f64::from(y));
        let w = 1.0 / self.inv_w.at(x, y);
        self.color.map(|p| {
            let c = (p.at(x, y) * w).clamp(0.0, 1.0);
            // Rounded to the nearest 8-bit value here, so the single-precision packing
            // after it is exact.
            ((c * 255.0).round() / 255.0) as f32
        })
    }
}

/// Per-fragment lighting (`GL_PHONG_WIN`): eye position and normal interpolated
/// perspective-correctly, the lighting equation evaluated at every pixel.
#[derive(Clone, Debug)]
pub struct PhongShader<'a> {
    /// Planes of eye x, y, z divided by w.
    pub eye: [Plane; 3],
    /// Planes of the eye normal divided by w.
    pub normal: [Plane; 3],
    /// Plane of 1 / w.
    pub inv_w: Plane,
    /// The lights.
    pub lights: &'a LightSetup,
    /// Face (0 front, 1 back) and whether to negate the normal.
    pub face: usize,
}
impl Shader for PhongShader<'_> {
    #[inline]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        let w = 1.0 / self.inv_w.at(x, y);
        let eye = [
            self.eye[0].at(x, y) * w,
            self.eye[1].at(x, y) * w,
            self.eye[2].at(x, y) * w,
            1.0,
        ];
        let mut n = normalize([
            self.normal[0].at(x, y) * w,
            self.normal[1].at(x, y) * w,
            self.normal[2].at(x, y) * w,
        ]);
        if self.face == 1 {
            n = n.map(|c| -c);
        }
        self.lights.shade(eye, n, self.face, false).primary
    }
}

/// Adds a secondary colour plane set to another shader (separate specular, GL 1.5 section 3.9).
#[derive(Clone, Copy, Debug)]
pub struct WithSecondary<S> {
    /// The primary colour.
    pub primary: S,
    /// The secondary colour (RGB; alpha ignored).
    pub secondary: S,
}
impl<S: Shader> Shader for WithSecondary<S> {
    #[inline(always)]
    fn color(&self, x: f32, y: f32) -> [f32; 4] {
        // The fixed-function fragment program's `ADD` of the two interpolated inputs,
        // unclamped (the colour is clamped once, when it is written).
        let p = self.primary.color(x, y);
        let s = self.secondary.color(x, y);
        [p[0] + s[0], p[1] + s[1], p[2] + s[2], p[3]]
    }
}

/// The per-draw fragment state a rasterizer writes with.
#[derive(Clone, Copy, Debug)]
pub struct Target<B> {
    /// Blend.
    pub blend: B,
    /// Bytes of the colour to write (`glColorMask`).
    pub color_mask: u32,
    /// Write depth (`glDepthMask`, and only when the depth test is on).
    pub depth_write: bool,
    /// The polygon stipple of filled triangles, when enabled (see [`super::stipple`]).
    pub polygon_stipple: Option<[u32; 32]>,
}

/// Processes one fragment at pixel index `idx` with depth `z` and colour `color`.
#[inline(always)]
pub fn fragment<D: DepthTest, B: Blend>(
    fb: &mut Framebuffer,
    t: &Target<B>,
    idx: usize,
    z: f32,
    color: [f32; 4],
) {
    let Some(stored) = fb.depth.get_mut(idx) else {
        return;
    };
    let src = pack_color(color);
    if B::TESTS && !t.blend.keep(src) {
        return;
    }
    if D::ENABLED {
        let zf = depth_to_fixed(z);
        if !D::pass(zf, *stored) {
            return;
        }
        if t.depth_write {
            *stored = zf;
        }
    }
    let Some(px) = fb.color.get_mut(idx * 4..idx * 4 + 4) else {
        return;
    };
    let dst = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
    let out = (t.blend.apply(src, dst) & t.color_mask) | (dst & !t.color_mask);
    px.copy_from_slice(&out.to_le_bytes());
}

/// Rows of a framebuffer that one rasterizer may write: a band of whole rows
/// `y0 .. y0 + rows` (all of them for an immediate draw, one tile of
/// [`super::binned`] otherwise), colour RGBA8 and depth, row `y0` first.
pub struct Rows<'a> {
    width: usize,
    y0: usize,
    rows: usize,
    color: &'a mut [u8],
    depth: &'a mut [u32],
}

impl<'a> Rows<'a> {
    /// The band of rows from `y0` held in `color` (RGBA8) and `depth`, rows of `width`
    /// pixels (as many rows as both hold).
    pub fn new(width: usize, y0: usize, color: &'a mut [u8], depth: &'a mut [u32]) -> Rows<'a> {
        let rows = if width == 0 {
            0
        } else {
            (color.len() / (4 * width)).min(depth.len() / width)
        };
        Rows {
            width,
            y0,
            rows,
            color,
            depth,
        }
    }

    /// All of `fb`.
    pub fn whole(fb: &'a mut Framebuffer) -> Rows<'a> {
        Rows::new(fb.width as usize, 0, &mut fb.color, &mut fb.depth)
    }

    /// The band's first row and one past its last.
    pub fn band(&self) -> (i64, i64) {
        (self.y0 as i64, (self.y0 + self.rows) as i64)
    }

    /// Index of row `y` within the band.
    #[inline(always)]
    fn local(&self, y: i64) -> Option<usize> {
        let local = usize::try_from(y).ok()?.checked_sub(self.y0)?;
        (local < self.rows).then_some(local)
    }

    /// Colour (RGBA8) and depth of the `n` pixels from column `x` of row `y`, or `None`
    /// when the row is not in the band or the pixels leave it: the sub-slices of
    /// [`Rows::row`], found with one bounds check each instead of two.
    #[inline]
    pub(crate) fn span(&mut self, y: i64, x: usize, n: usize) -> Option<(&mut [u8], &mut [u32])> {
        let local = self.local(y)?;
        let w = self.width;
        if x.checked_add(n)? > w {
            return None;
        }
        let start = local * w + x;
        Some((
            self.color.get_mut(start * 4..(start + n) * 4)?,
            self.depth.get_mut(start..start + n)?,
        ))
    }

    /// Colour (RGBA8) and depth of row `y`, or `None` when it is not in the band.
    #[inline]
    pub(crate) fn row(&mut self, y: i64) -> Option<(&mut [u8], &mut [u32])> {
        let local = self.local(y)?;
        let w = self.width;
        Some((
            self.color.get_mut(local * w * 4..(local + 1) * w * 4)?,
            self.depth.get_mut(local * w..(local + 1) * w)?,
        ))
    }
}

/// Pixels per chunk of a span (the stack buffers of the staged span loops).
pub const CHUNK: usize = 64;

/// Box widths below which a row's span is found by stepping rather than dividing.
const NARROW: i64 = 6;

/// The covered pixels `x0..=x1` of a row where `edges` (values `c` at `x0`) are all >= 0.
#[inline]
pub(crate) fn row_span(
    edges: &[super::setup::Edge; 3],
    c: [i64; 3],
    x0: i64,
    x1: i64,
) -> (i64, i64) {
    if x1 - x0 < NARROW {
        // Narrow boxes: step the edge functions (the covered run of a convex triangle
        // is contiguous), cheaper than three divisions.
        let [mut c0, mut c1, mut c2] = c;
        let [s0, s1, s2] = edges.each_ref().map(|e| e.step_x);
        let mut x = x0;
        while x <= x1 && (c0 | c1 | c2) < 0 {
            (c0, c1, c2, x) = (c0 + s0, c1 + s1, c2 + s2, x + 1);
        }
        let lo = x;
        while x <= x1 && (c0 | c1 | c2) >= 0 {
            (c0, c1, c2, x) = (c0 + s0, c1 + s1, c2 + s2, x + 1);
        }
        return (lo, x - 1);
    }
    let (mut lo, mut hi) = (x0, x1);
    for (e, &c) in edges.iter().zip(c.iter()) {
        let s = e.step_x;
        if s > 0 {
            // c + s k >= 0  <=>  k >= ceil(-c / s)
            if c < 0 {
                lo = lo.max(x0 + first_inside(c, s));
            }
        } else if s < 0 {
            // c - |s| k >= 0  <=>  k <= floor(c / |s|)
            if c < 0 {
                return (1, 0);
            }
            hi = hi.min(x0 + last_inside(c, -s));
        } else if c < 0 {
            return (1, 0);
        }
    }
    (lo, hi)
}

/// The smallest `k` with `c + s k >= 0`, for `c < 0 < s`: a double-precision quotient
/// (within one of the exact value, as |c| < 2^53) corrected with exact integer tests,
/// much cheaper than a 64-bit integer division.
#[inline]
fn first_inside(c: i64, s: i64) -> i64 {
    let mut k = ((-c) as f64 / s as f64).ceil() as i64;
    while c + s * k < 0 {
        k += 1;
    }
    while k > 0 && c + s * (k - 1) >= 0 {
        k -= 1;
    }
    k
}

/// The largest `k` with `c - t k >= 0`, for `c >= 0 < t` (as [`first_inside`]).
#[inline]
fn last_inside(c: i64, t: i64) -> i64 {
    let mut k = (c as f64 / t as f64).floor() as i64;
    while k > 0 && c - t * k < 0 {
        k -= 1;
    }
    while c - t * (k + 1) >= 0 {
        k += 1;
    }
    k
}

/// Depth test, blend and writes for one chunk: `z` and `src` per pixel over the stored
/// `depth` and `color` (RGBA8 as little-endian words) of the same pixels.
#[inline(always)]
fn write_chunk<D: DepthTest, B: Blend, const DEPTH_WRITE: bool>(
    t: &Target<B>,
    z: &[u32],
    src: &[u32],
    depth: &mut [u32],
    color: &mut [u32],
) {
    let n = z.len().min(src.len()).min(depth.len()).min(color.len());
    let (z, src, depth, color) = (&z[..n], &src[..n], &mut depth[..n], &mut color[..n]);
    let mask = t.color_mask;
    for i in 0..n {
        let dst = u32::from_le(color[i]);
        let pass = (!B::TESTS || t.blend.keep(src[i])) && (!D::ENABLED || D::pass(z[i], depth[i]));
        if D::ENABLED && DEPTH_WRITE {
            depth[i] = if pass { z[i] } else { depth[i] };
        }
        let out = (t.blend.apply(src[i], dst) & mask) | (dst & !mask);
        color[i] = (if pass { out } else { dst }).to_le();
    }
}

/// [`write_chunk`] with the depth write chosen at run time.
#[inline(always)]
fn write<D: DepthTest, B: Blend>(
    t: &Target<B>,
    z: &[u32],
    src: &[u32],
    depth: &mut [u32],
    color: &mut [u32],
) {
    if t.depth_write {
        write_chunk::<D, B, true>(t, z, src, depth, color);
    } else {
        write_chunk::<D, B, false>(t, z, src, depth, color);
    }
}

/// Widest pixel box filled by [`fill_small`].
pub(crate) const SMALL: usize = 16;

/// Fills a triangle: every pixel whose centre passes the three edge functions.
///
/// The per-pixel plane evaluation is two fused multiply-adds per attribute (plane step 3
/// in `setup`). On an x86-64 CPU with FMA the loops run compiled with that feature, so
/// each is one instruction; elsewhere each is the C library's `fmaf`. The bytes are the
/// same either way (both round once).
#[inline]
pub fn fill_triangle<S: Shader, D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &S,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: `fill_triangle_fma` only requires the CPU to have the FMA instructions,
        // which was just checked; it is otherwise `fill_triangle_any`, a safe function.
        return unsafe { fill_triangle_fma::<S, D, B>(rows, target, cov, z, shader) };
    }
    fill_triangle_any::<S, D, B>(rows, target, cov, z, shader);
}

/// [`fill_triangle_any`] compiled with the FMA instructions.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn fill_triangle_fma<S: Shader, D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &S,
) {
    fill_triangle_any::<S, D, B>(rows, target, cov, z, shader);
}

/// [`fill_triangle`] for any CPU (inlined into each caller, so that it is compiled with
/// the caller's target features).
#[inline(always)]
fn fill_triangle_any<S: Shader, D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &S,
) {
    if cov.x1 - cov.x0 < SMALL as i64 {
        return fill_small::<S, D, B>(rows, target, cov, z, shader);
    }
    fill_rows::<S, D, B>(rows, target, cov, z, shader);
}

/// [`fill_triangle`] for boxes narrower than [`SMALL`] pixels: each row's span is found
/// by stepping the edge functions from the box's left column (the edge values of a row
/// are those of the previous row plus `step_y`, exact in integers), and its pixels are
/// processed one at a time ([`scalar_span`]): the rows of such triangles hold one to a
/// few pixels, for which the staged chunk loops of [`fill_rows`] cost more in setup than
/// the pixels themselves. The pixels, values and writes are those of [`fill_rows`].
#[inline(always)]
fn fill_small<S: Shader, D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &S,
) {
    let [e0, e1, e2] = &cov.edges;
    let (s0, s1, s2) = (e0.step_x, e1.step_x, e2.step_x);
    // A depth plane with zero gradients gives every pixel `depth_to_fixed(a0)` (`dx x`
    // and `dy y` are signed zeros, which only the clamp in `depth_to_fixed` can see), and
    // a uniform shader one packed colour: both are then found once per triangle.
    let z_const = (D::ENABLED && z.is_flat()).then(|| depth_to_fixed(z.flat_value()));
    let c_uniform = shader.uniform();
    let mut left = [
        e0.at(cov.x0, cov.y0),
        e1.at(cov.x0, cov.y0),
        e2.at(cov.x0, cov.y0),
    ];
    for y in cov.y0..=cov.y1 {
        let [c0, c1, c2] = left;
        left = [
            left[0] + e0.step_y,
            left[1] + e1.step_y,
            left[2] + e2.step_y,
        ];
        let (lo, x) = step_span([c0, c1, c2], [s0, s1, s2], cov.x0, cov.x1);
        if x == lo || lo < 0 {
            continue;
        }
        let fy = cov.plane_y(y);
        let zr = RowPlane::new(z, fy);
        // A loop, not a closure: a closure would be compiled without the target features
        // of `fill_triangle_fma`.
        for (lo, hi) in StippleRuns::new(target.polygon_stipple.as_ref(), y, lo, x - 1) {
            let n = (hi - lo + 1) as usize;
            if let Some((color, depth)) = rows.span(y, lo as usize, n) {
                scalar_span::<S, D, B>(
                    target, &zr, z_const, shader, c_uniform, lo, fy, depth, color,
                );
            }
        }
    }
}

/// The pixels `x0, x0 + 1, ..` of row `fy` (`depth` and RGBA8 `color` of the same
/// pixels, at most [`SMALL`]) one at a time: depth, depth test, and only for a passing
/// pixel its colour, blend and writes. Bit-identical to [`span_depth`], [`Shader::span`] and
/// [`write_words`] on the same pixels: every value is the same plane evaluation
/// `(a0 + dx x) + dy y` (a row's constant-in-x shortcuts give exactly these values,
/// see there), and a failing pixel's colour is never stored. `z_const` is the depth of
/// every pixel when the depth plane is constant, `c_uniform` the packed colour of every
/// pixel when the shader is uniform.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn scalar_span<S: Shader, D: DepthTest, B: Blend>(
    t: &Target<B>,
    zr: &RowPlane,
    z_const: Option<u32>,
    shader: &S,
    c_uniform: Option<u32>,
    x0: i64,
    fy: f32,
    depth: &mut [u32],
    color: &mut [u8],
) {
    let mask = t.color_mask;
    // A shader whose colours are stepped along the row gives each pixel its value in
    // the whole run's `span` (at most `SMALL` pixels in a small box).
    let mut run = [0u32; SMALL];
    if !S::SPAN_IS_PER_PIXEL && c_uniform.is_none() {
        let n = depth.len().min(SMALL);
        shader.span(x0, fy, &mut run[..n]);
    }
    for (i, (d, px)) in depth.iter_mut().zip(color.chunks_exact_mut(4)).enumerate() {
        let x = (x0 as i32 + i as i32) as f32;
        let src_at = || match c_uniform {
            Some(c) => c,
            None if S::SPAN_IS_PER_PIXEL => pack_color(shader.color(x, fy)),
            None => run.get(i).copied().unwrap_or_default(),
        };
        let mut tested = None;
        if B::TESTS {
            let s = src_at();
            if !t.blend.keep(s) {
                continue;
            }
            tested = Some(s);
        }
        if D::ENABLED {
            let zf = match z_const {
                Some(zf) => zf,
                None => depth_to_fixed(zr.at(x)),
            };
            if !D::pass(zf, *d) {
                continue;
            }
            if t.depth_write {
                *d = zf;
            }
        }
        let src = tested.unwrap_or_else(src_at);
        let dst = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        let out = (t.blend.apply(src, dst) & mask) | (dst & !mask);
        px.copy_from_slice(&out.to_le_bytes());
    }
}

/// The covered run `lo..end` of pixels `x0..=x1` of one row of a narrow box, from the
/// edge values `c` at `x0` and their steps `s` per pixel (the covered run of a convex
/// triangle is contiguous; an empty run has `lo == end`).
///
/// One loop with the run's start as state, rather than a loop to the start and a loop
/// to the end: LLVM vectorizes such early-exit loops for long rows, and hoists that
/// path's per-lane step multiples into every triangle's setup, which for the few pixels
/// of a small triangle cost more than the whole scan.
#[inline(always)]
fn step_span(c: [i64; 3], s: [i64; 3], x0: i64, x1: i64) -> (i64, i64) {
    let [mut c0, mut c1, mut c2] = c;
    let none = x1 + 1;
    let mut lo = none;
    let mut x = x0;
    while x <= x1 {
        if (c0 | c1 | c2) >= 0 {
            if lo == none {
                lo = x;
            }
        } else if lo != none {
            break;
        }
        (c0, c1, c2, x) = (c0 + s[0], c1 + s[1], c2 + s[2], x + 1);
    }
    (lo, x)
}

/// The fixed-point depths of the row pixels `x ..= x + zs.len() - 1` (nothing to do when
/// the depth test is off).
#[inline(always)]
pub(crate) fn span_depth<D: DepthTest>(zr: &RowPlane, x: i64, zs: &mut [u32]) {
    if !D::ENABLED {
        return;
    }
    if zr.dx == 0.0 {
        // Depth constant along the row (`dx x` is the same zero for all x >= 0).
        zs.fill(depth_to_fixed(zr.at(x as f32)));
    } else {
        for (i, o) in zs.iter_mut().enumerate() {
            *o = depth_to_fixed(zr.at((x as i32 + i as i32) as f32));
        }
    }
}

/// [`write`] to RGBA8 bytes (at most [`CHUNK`] pixels), through a word buffer (one per
/// pixel) when they are not aligned.
#[inline(always)]
pub(crate) fn write_words<D: DepthTest, B: Blend>(
    target: &Target<B>,
    zs: &[u32],
    cs: &[u32],
    depth: &mut [u32],
    color: &mut [u8],
) {
    match bytemuck::try_cast_slice_mut::<u8, u32>(color) {
        Ok(w) => write::<D, B>(target, zs, cs, depth, w),
        Err(_) => {
            // Unaligned colour storage (never for a `Framebuffer`'s own storage): through
            // a word buffer, zeroed only on this path.
            let mut buf = [0u32; CHUNK];
            let words = &mut buf[..(color.len() / 4).min(CHUNK)];
            for (w, px) in words.iter_mut().zip(color.chunks_exact(4)) {
                *w = u32::from_ne_bytes([px[0], px[1], px[2], px[3]]);
            }
            write::<D, B>(target, zs, cs, depth, words);
            for (w, px) in words.iter().zip(color.chunks_exact_mut(4)) {
                px.copy_from_slice(&w.to_ne_bytes());
            }
        }
    }
}

/// [`fill_triangle`] row by row: spans by division, processed in chunks of [`CHUNK`].
#[inline(always)]
fn fill_rows<S: Shader, D: DepthTest, B: Blend>(
    rows: &mut Rows<'_>,
    target: &Target<B>,
    cov: &Coverage,
    z: &Plane,
    shader: &S,
) {
    let edges = &cov.edges;
    let mut zbuf = [0u32; CHUNK];
    let mut cbuf = [0u32; CHUNK];
    for y in cov.y0..=cov.y1 {
        let Some((color_row, depth_row)) = rows.row(y) else {
            continue;
        };
        let c = edges.each_ref().map(|e| e.at(cov.x0, y));
        let (lo, hi) = row_span(edges, c, cov.x0, cov.x1);
        if lo > hi || lo < 0 {
            continue;
        }
        let fy = cov.plane_y(y);
        let zr = RowPlane::new(z, fy);
        // A loop, not a closure: a closure would be compiled without the target features
        // of `fill_triangle_fma`.
        for (lo, hi) in StippleRuns::new(target.polygon_stipple.as_ref(), y, lo, hi) {
            let mut x = lo;
            while x <= hi {
                let n = ((hi - x + 1) as usize).min(CHUNK);
                let xs = x as usize;
                let (Some(depth), Some(color)) = (
                    depth_row.get_mut(xs..xs + n),
                    color_row.get_mut(xs * 4..(xs + n) * 4),
                ) else {
                    break;
                };
                let zs = &mut zbuf[..n];
                span_depth::<D>(&zr, x, zs);
                let cs = &mut cbuf[..n];
                shader.span(x, fy, cs);
                write_words::<D, B>(target, zs, cs, depth, color);
                x += n as i64;
            }
        }
    }
}

#[cfg(test)]
mod span_tests {
    use super::*;
    use crate::pipeline::setup::{coverage, fixed_area, snap};

    #[test]
    fn row_spans_are_exactly_the_pixels_passing_all_edges() {
        let mut seed = 7u64;
        let mut rnd = |m: f32| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32 * m
        };
        let mut checked = 0;
        for i in 0..3000 {
            let size = if i % 3 == 0 { 200.0 } else { 12.0 };
            let (bx, by) = (rnd(40.0), rnd(40.0));
            let p = [(); 3].map(|_| (snap(bx + rnd(size)), snap(by + rnd(size))));
            let area = fixed_area(&p);
            if area == 0 {
                continue;
            }
            let Some(cov) = coverage(p, area, [0, 0, 256, 256], 255) else {
                continue;
            };
            for y in cov.y0..=cov.y1 {
                let c = cov.edges.each_ref().map(|e| e.at(cov.x0, y));
                let (lo, hi) = row_span(&cov.edges, c, cov.x0, cov.x1);
                for x in cov.x0..=cov.x1 {
                    let inside = cov.edges.iter().all(|e| e.at(x, y) >= 0);
                    assert_eq!(
                        inside,
                        lo <= x && x <= hi,
                        "triangle {p:?} pixel ({x}, {y}) span {lo}..={hi}"
                    );
                    checked += usize::from(inside);
                }
            }
        }
        assert!(checked > 100_000, "{checked} pixels checked");
    }
}
