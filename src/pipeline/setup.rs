//! Triangle setup (per triangle, GL 1.5 section 3.5.1): window coordinates snapped to
//! [`SUBPIXEL_BITS`] of fixed point, facing from the signed area, edge functions with the
//! fill (tie) rule, the pixel bounding box, and the attribute plane equations the
//! rasterizer evaluates per pixel. Nothing here runs per pixel.

/// Subpixel precision of window coordinates (`GL_SUBPIXEL_BITS`), as llvmpipe's.
pub const SUBPIXEL_BITS: u32 = 8;
/// One pixel in fixed point.
pub const FIXED_ONE: i64 = 1 << SUBPIXEL_BITS;
/// Pixel centres lie at +0.5 (GL 1.5 section 3.5.1 samples at the centre).
pub const PIXEL_CENTER: f32 = 0.5;

/// Which pixels on an edge through their centre belong to a triangle: GL requires only
/// that a pixel on a shared edge belong to exactly one of the two triangles (section
/// 3.5.1). minigl keeps llvmpipe's rule for GL framebuffers, in window coordinates (y up):
/// a pixel centre exactly on an edge is inside for left edges and for bottom edges.
pub const TIE_RULE_BOTTOM_LEFT: bool = true;

/// Largest window-coordinate magnitude handed to setup; the clipper keeps triangles
/// inside the viewport, so this only guards fixed point against non-finite input.
const MAX_WINDOW_COORD: f32 = (1 << 20) as f32;

/// Window position to fixed point, pixel centre at 0.
#[inline]
pub fn snap(v: f32) -> i64 {
    let v = (v - PIXEL_CENTER).clamp(-MAX_WINDOW_COORD, MAX_WINDOW_COORD);
    round_ties_even(v * FIXED_ONE as f32) as i64
}

/// 2^23: from here on every f32 is an integer.
const TWO_23: f32 = 8_388_608.0;

/// `x.round_ties_even()` without the libm call it compiles to on baseline x86-64:
/// below 2^23 in magnitude, `|x| + 2^23` lands where the spacing of floats is 1, so the
/// addition rounds half to even and subtracting 2^23 again is exact; from 2^23 on (and
/// for NaN) the value is its own rounding.
#[inline(always)]
fn round_ties_even(x: f32) -> f32 {
    let a = x.abs();
    if a < TWO_23 {
        ((a + TWO_23) - TWO_23).copysign(x)
    } else {
        x
    }
}

/// The fixed-point y (pixel centre at 0, y up) of a vertex whose window y measured down
/// from the top edge of a `height`-row framebuffer is `y_down`. llvmpipe snaps in that
/// y-down frame; the snapped value is mirrored back exactly in integers, so coverage is
/// llvmpipe's to the bit (snapping `height - y_down` in float would round differently).
#[inline]
pub fn snap_y_down(y_down: f32, height: f32) -> i64 {
    (height as i64 - 1) * FIXED_ONE - snap(y_down)
}

/// One edge function `E(x, y) = a x + b y + c` over fixed-point pixel centres, with the
/// tie rule folded into `c`: a pixel is inside when `E >= 0` for all three edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// Increment per pixel step in x.
    pub step_x: i64,
    /// Increment per pixel step in y.
    pub step_y: i64,
    /// Value at pixel (0, 0).
    pub c: i64,
}

impl Edge {
    /// The edge from `a` to `b` of a counter-clockwise triangle (fixed point): interior on the left.
    fn new(a: (i64, i64), b: (i64, i64)) -> Edge {
        let dx = b.0 - a.0;
        let dy = b.1 - a.1;
        // E(p) = dx (p.y - a.y) - dy (p.x - a.x), in units of FIXED_ONE^2.
        let included = if TIE_RULE_BOTTOM_LEFT {
            dy < 0 || (dy == 0 && dx > 0)
        } else {
            dy < 0 || (dy == 0 && dx < 0)
        };
        let c = dy * a.0 - dx * a.1 - i64::from(!included);
        Edge {
            step_x: -dy * FIXED_ONE,
            step_y: dx * FIXED_ONE,
            c,
        }
    }

    /// The value at pixel `(x, y)`.
    #[inline]
    pub fn at(&self, x: i64, y: i64) -> i64 {
        self.c + self.step_x * x + self.step_y * y
    }
}

// The plane arithmetic. Everything that turns vertex values into per-pixel values of a
// filled triangle is here, in llvmpipe's operations and order (Mesa 22.3), so that the
// exact profile gives llvmpipe's bytes at every window size:
//
// 1. Frame and vertex order. llvmpipe sets triangles up in its y-down framebuffer frame
//    (window y measured down from the top edge, `DrawState::tri_window`), on the three
//    vertices in the order `lp_setup_vbuf.c` emits them (`primitive::assemble`); a
//    triangle that is clockwise in GL window coordinates has its first two vertices
//    swapped (`triangle_both`/`triangle_cw` in `lp_setup_tri.c`, last-vertex
//    convention), see [`setup_order`].
// 2. Coefficients (`lp_state_setup.c`, `init_args` and `calc_coef4`, single precision,
//    no fused operations: the JIT code uses plain fmul/fsub, which LLVM does not
//    contract): with v0 relative to the pixel-centre grid `x0 = x_0 - 0.5`,
//    `y0 = y_0 - 0.5`, the differences `dx01 = x_0 - x_1`, `dy01`, `dx20 = x_2 - x_0`,
//    `dy20`, `ooa = 1 / (dx01 dy20 - dy01 dx20)` and the differences pre-multiplied by
//    it, each attribute's `da01 = a_0 - a_1`, `da20 = a_2 - a_0` give
//    `dadx = da01 (dy20 ooa) - da20 (dy01 ooa)`,
//    `dady = da20 (dx01 ooa) - da01 (dx20 ooa)` and
//    `a0 = a_0 - (dadx x0 + dady y0)`, the value at pixel (0, 0) of the frame.
// 3. Per pixel (`lp_bld_interp.c`, `attribs_update_simple`): at the integer pixel
//    indices (x, y) of the frame, `a = fma(dady, y, fma(dadx, x, a0))` — two
//    `llvm.fmuladd`, fused on every x86-64 CPU with FMA (all since 2013, and the machines
//    this is measured on) — then, for perspective-correct attributes (every smooth
//    colour: llvmpipe interpolates colours perspective-correctly), `a * (1 / w)` with
//    `w` the same evaluation of the `1/w` plane. Depth adds the polygon offset after the
//    evaluation (`Plane::bias`). The block origins of llvmpipe's 4x4 stamps do not enter:
//    the pixel index is block origin plus offset, an exact integer.

/// `a * b + c` rounded once, as llvmpipe's `llvm.fmuladd` on an FMA CPU (plane step 3).
/// `f32::mul_add` rounds once on every target: it is the FMA instruction where the code
/// is compiled with that feature (the rasterizer's per-pixel loops are, on CPUs that
/// have it: `raster::fill_triangle`), and the C library's correctly rounded `fmaf`
/// elsewhere, so both give the same bytes.
#[inline(always)]
pub fn fmadd(a: f32, b: f32, c: f32) -> f32 {
    a.mul_add(b, c)
}

/// An attribute plane over the pixel indices of llvmpipe's y-down frame (plane step 3):
/// `a(x, y) = fma(dy, y, fma(dx, x, a0)) + bias`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    /// Value at pixel (0, 0) of the frame.
    pub a0: f32,
    /// Gradient in x.
    pub dx: f32,
    /// Gradient in y (downward).
    pub dy: f32,
    /// Added after the evaluation: the polygon offset of a depth plane, 0 otherwise.
    pub bias: f32,
}

impl Plane {
    /// The value at pixel `(x, y)` (y counted down from the top row).
    #[inline(always)]
    pub fn at(&self, x: f32, y: f32) -> f32 {
        fmadd(self.dy, y, fmadd(self.dx, x, self.a0)) + self.bias
    }
    /// Whether both gradients are zero: then, for finite pixel coordinates, `at` gives
    /// [`Plane::flat_value`] everywhere (up to the sign of a zero).
    #[inline(always)]
    pub fn is_flat(&self) -> bool {
        self.dx == 0.0 && self.dy == 0.0
    }
    /// The value of a flat plane.
    #[inline(always)]
    pub fn flat_value(&self) -> f32 {
        self.a0 + self.bias
    }
    /// A constant.
    pub fn constant(v: f32) -> Plane {
        Plane {
            a0: v,
            dx: 0.0,
            dy: 0.0,
            bias: 0.0,
        }
    }
}

/// Polygon offset's minimum resolvable difference as Mesa applies it for a 24-bit depth
/// buffer: twice `1 / (2^24 - 1)` (`util_get_depth_format_mrd` times 2 in
/// `lp_state_setup.c` and `draw_pipe_offset.c`), in double precision, then rounded to
/// single.
fn offset_units(units: f32) -> f32 {
    (f64::from(units) * (1.0 / 16_777_215.0) * 2.0) as f32
}

/// Clamps to [0, 1] (Mesa's `SATURATE`).
#[inline]
pub fn saturate(z: f32) -> f32 {
    z.clamp(0.0, 1.0)
}

/// The polygon offset (GL 1.5 section 3.5.5) llvmpipe's triangle setup adds to every
/// fragment's depth (`lp_do_offset_tri`): `p` are the window positions (x, y down, z)
/// in setup order.
pub fn setup_offset(p: &[[f32; 3]; 3], factor: f32, units: f32) -> f32 {
    let d01 = [p[0][0] - p[1][0], p[0][1] - p[1][1], p[0][2] - p[1][2]];
    let d20 = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
    let ooa = 1.0 / (d01[0] * d20[1] - d01[1] * d20[0]);
    let res1 = d20[2] * d01[1] - d20[1] * d01[2];
    let res2 = d20[0] * d01[2] - d20[2] * d01[0];
    let dzdx = (res1 * ooa).abs();
    let dzdy = (res2 * ooa).abs();
    // An unordered comparison picks dzdx.
    let max = if dzdx > dzdy || dzdx.is_nan() || dzdy.is_nan() {
        dzdx
    } else {
        dzdy
    };
    offset_units(units) + max * factor
}

/// The polygon offset Mesa's draw module adds to each vertex's depth when its pipeline
/// applies it (`do_offset_tri` in `draw_pipe_offset.c`): `p` are the window positions
/// (x, y down, z) in the order the pipeline has them.
pub fn draw_offset(p: &[[f32; 3]; 3], factor: f32, units: f32) -> f32 {
    let e = [p[0][0] - p[2][0], p[0][1] - p[2][1], p[0][2] - p[2][2]];
    let f = [p[1][0] - p[2][0], p[1][1] - p[2][1], p[1][2] - p[2][2]];
    let det = e[0] * f[1] - e[1] * f[0];
    let inv_det = 1.0 / det;
    let a = e[1] * f[2] - e[2] * f[1];
    let b = e[2] * f[0] - e[0] * f[2];
    let dzdx = (a * inv_det).abs();
    let dzdy = (b * inv_det).abs();
    let max = if dzdx > dzdy { dzdx } else { dzdy };
    offset_units(units) + max * factor
}

/// The order in which llvmpipe's setup takes the vertices of a triangle emitted as
/// 0, 1, 2 whose fixed-point doubled area in GL window coordinates (y up) is `area`
/// (plane step 1). `calc_fixed_position` computes `dx01 dy20 - dx20 dy01` in the y-down
/// frame, which is the y-up cross product `(v1 - v0) x (v2 - v0)` itself: a
/// counter-clockwise triangle (area > 0) keeps its order (`triangle_both`, positive
/// sign), a clockwise one has its first two vertices swapped (`rotate_fixed_position_01`,
/// last-vertex convention). Measured: a smooth triangle over the lower-left half of a
/// 40x30 window matches llvmpipe byte for byte in this order and has 122 pixels one off
/// in the other.
#[inline]
pub fn setup_order(area: i64) -> [usize; 3] {
    if area < 0 {
        [1, 0, 2]
    } else {
        [0, 1, 2]
    }
}

/// The float geometry shared by every plane of one triangle (plane step 2).
#[derive(Clone, Copy, Debug)]
pub struct PlaneBasis {
    /// Vertex 0 relative to the pixel-centre grid.
    x0: f32,
    y0: f32,
    dx01_ooa: f32,
    dy01_ooa: f32,
    dx20_ooa: f32,
    dy20_ooa: f32,
}

impl PlaneBasis {
    /// From the positions (x, y down) of the three vertices in setup order; `None` for
    /// a zero or non-finite area.
    pub fn new(p: [[f32; 2]; 3]) -> Option<PlaneBasis> {
        let x0 = p[0][0] - PIXEL_CENTER;
        let y0 = p[0][1] - PIXEL_CENTER;
        let dx01 = p[0][0] - p[1][0];
        let dy01 = p[0][1] - p[1][1];
        let dx20 = p[2][0] - p[0][0];
        let dy20 = p[2][1] - p[0][1];
        let area = dx01 * dy20 - dy01 * dx20;
        let ooa = 1.0 / area;
        (area != 0.0 && ooa.is_finite()).then_some(PlaneBasis {
            x0,
            y0,
            dx01_ooa: dx01 * ooa,
            dy01_ooa: dy01 * ooa,
            dx20_ooa: dx20 * ooa,
            dy20_ooa: dy20 * ooa,
        })
    }

    /// The plane through values `a` at the three vertices (setup order).
    #[inline]
    pub fn plane(&self, a: [f32; 3]) -> Plane {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dx = da01 * self.dy20_ooa - da20 * self.dy01_ooa;
        let dy = da20 * self.dx01_ooa - da01 * self.dx20_ooa;
        let a0 = a[0] - (dx * self.x0 + dy * self.y0);
        Plane {
            a0,
            dx,
            dy,
            bias: 0.0,
        }
    }
}

/// Fixed-point triangle: the three edge functions and the pixel box to scan.
#[derive(Clone, Copy, Debug)]
pub struct Coverage {
    /// Edge functions of the counter-clockwise-ordered triangle.
    pub edges: [Edge; 3],
    /// Inclusive pixel box, already clipped to the raster rectangle.
    pub x0: i64,
    /// Inclusive.
    pub y0: i64,
    /// Inclusive.
    pub x1: i64,
    /// Inclusive.
    pub y1: i64,
    /// Framebuffer height - 1: row `y` (up) is row `flip - y` of llvmpipe's y-down frame,
    /// where the planes are evaluated.
    pub flip: i64,
}

impl Coverage {
    /// Row `y` (GL window coordinates) as the y of plane evaluation (down from the top).
    #[inline(always)]
    pub fn plane_y(&self, y: i64) -> f32 {
        (self.flip - y) as f32
    }
}

/// The signed doubled area in fixed point (> 0: counter-clockwise in window coordinates).
pub fn fixed_area(p: &[(i64, i64); 3]) -> i64 {
    (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1)
}

/// Sets up coverage for fixed-point vertices `p` with area `area` (non-zero), limited to
/// the pixel rectangle `rect` = [x0, y0, x1, y1) . `None` when no pixel can be covered.
pub fn coverage(p: [(i64, i64); 3], area: i64, rect: [i64; 4], flip: i64) -> Option<Coverage> {
    let p = if area > 0 { p } else { [p[0], p[2], p[1]] };
    let edges = [
        Edge::new(p[0], p[1]),
        Edge::new(p[1], p[2]),
        Edge::new(p[2], p[0]),
    ];
    let min_x = p[0].0.min(p[1].0).min(p[2].0);
    let max_x = p[0].0.max(p[1].0).max(p[2].0);
    let min_y = p[0].1.min(p[1].1).min(p[2].1);
    let max_y = p[0].1.max(p[1].1).max(p[2].1);
    // Pixel centres (integers in fixed point after the +0.5 shift) within the box.
    let ceil = |v: i64| (v + FIXED_ONE - 1).div_euclid(FIXED_ONE);
    let floor = |v: i64| v.div_euclid(FIXED_ONE);
    let x0 = ceil(min_x).max(rect[0]);
    let y0 = ceil(min_y).max(rect[1]);
    let x1 = floor(max_x).min(rect[2] - 1);
    let y1 = floor(max_y).min(rect[3] - 1);
    (x0 <= x1 && y0 <= y1).then_some(Coverage {
        edges,
        x0,
        y0,
        x1,
        y1,
        flip,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covered(p: [(f32, f32); 3]) -> Vec<(i64, i64)> {
        let f = p.map(|(x, y)| (snap(x), snap(y)));
        let a = fixed_area(&f);
        let mut out = vec![];
        if a == 0 {
            return out;
        }
        if let Some(c) = coverage(f, a, [0, 0, 16, 16], 15) {
            for y in c.y0..=c.y1 {
                for x in c.x0..=c.x1 {
                    if c.edges.iter().all(|e| e.at(x, y) >= 0) {
                        out.push((x, y));
                    }
                }
            }
        }
        out
    }

    #[test]
    fn two_triangles_of_a_square_cover_each_pixel_once() {
        // Square 2..6 with edges through pixel centres on every side.
        let a = covered([(2.5, 2.5), (6.5, 2.5), (6.5, 6.5)]);
        let b = covered([(2.5, 2.5), (6.5, 6.5), (2.5, 6.5)]);
        for p in &a {
            assert!(!b.contains(p), "{p:?} in both");
        }
        let mut all = a.clone();
        all.extend(&b);
        all.sort();
        // Bottom-left rule: x 2..=5, y 2..=5.
        let want: Vec<_> = (2..6).flat_map(|y| (2..6).map(move |x| (x, y))).collect();
        let mut want = want;
        want.sort();
        assert_eq!(all, want);
    }

    #[test]
    fn winding_does_not_change_coverage() {
        let a = covered([(1.2, 1.7), (9.3, 3.1), (4.4, 8.8)]);
        let b = covered([(1.2, 1.7), (4.4, 8.8), (9.3, 3.1)]);
        assert_eq!(a, b);
        assert!(!a.is_empty());
    }

    #[test]
    fn inline_rounding_is_round_ties_even() {
        let mut seed = 3u64;
        let mut vals = vec![
            0.5,
            1.5,
            2.5,
            -0.5,
            -1.5,
            -2.5,
            8_388_607.5,
            4_194_304.5,
            -0.0,
        ];
        vals.extend([
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            16_777_216.0,
            1e30,
        ]);
        for _ in 0..100_000 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let bits = (seed >> 32) as u32;
            vals.push(f32::from_bits(bits));
            vals.push((bits >> 4) as f32 / 16.0 - 1e7 * 0.5);
        }
        for v in vals {
            let (got, want) = (round_ties_even(v), v.round_ties_even());
            assert!(
                got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()) || got == want,
                "{v}: {got} vs {want}"
            );
            assert_eq!(got as i64, want as i64, "{v}");
        }
    }

    #[test]
    fn fmadd_rounds_once() {
        // (1 + 2^-23)^2 = 1 + 2^-22 + 2^-46: unfused, the product loses the 2^-46.
        let a = 1.0 + f32::EPSILON;
        assert_eq!(a * a - (1.0 + 2.0 * f32::EPSILON), 0.0);
        assert_eq!(fmadd(a, a, -(1.0 + 2.0 * f32::EPSILON)), 2f32.powi(-46));
        // Against the correctly rounded library fma on values that stress double
        // rounding: sums landing near halfway points of single precision, cancellation,
        // tiny addends.
        let mut seed = 11u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            seed
        };
        for i in 0..300_000 {
            let r = next();
            let f = |k: u32| f32::from_bits(((r >> k) as u32 & 0x03ff_ffff) | 0x3c00_0000);
            let (a, b) = (f(0), f(20));
            let p = a * b;
            let c = match i % 4 {
                0 => -p,
                1 => f32::from_bits(((r >> 40) as u32 & 0x007f_ffff) | 0x2000_0000),
                2 => -p + p * f32::EPSILON * 0.5,
                _ => f(38) * if r & 1 == 0 { 1.0 } else { -1.0 },
            };
            assert_eq!(
                fmadd(a, b, c).to_bits(),
                a.mul_add(b, c).to_bits(),
                "{a} {b} {c}"
            );
        }
        assert!(fmadd(f32::INFINITY, 1.0, 0.0).is_infinite());
        assert!(fmadd(f32::NAN, 1.0, 0.0).is_nan());
    }

    #[test]
    fn plane_reproduces_vertex_values() {
        let b = PlaneBasis::new([[1.0, 1.0], [5.0, 1.0], [1.0, 9.0]]).unwrap();
        let p = b.plane([0.0, 4.0, 8.0]);
        assert!((p.at(0.5, 0.5) - 0.0).abs() < 1e-6);
        assert!((p.at(4.5, 0.5) - 4.0).abs() < 1e-6);
        assert!((p.at(0.5, 8.5) - 8.0).abs() < 1e-6);
        assert!(PlaneBasis::new([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]).is_none());
    }
}
