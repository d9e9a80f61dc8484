//! Geometry of the lecture: polygon and vertex normals, the object transform and
//! the viewing model (world → left-handed viewing → screen).

use super::{Polygon, Transform, View};
use glam::{DMat4, DVec2, DVec3};

/// How polygon normals are computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NormalMethod {
    /// Newell's method over all vertices: robust for collinear or repeated
    /// first vertices and the best-fit plane of a non-planar polygon (the default).
    #[default]
    Newell,
    /// The lecture's `CalcNormal`: the cross product of `p1 − p0` and `p2 − p0`,
    /// from the first three vertices only (see [`calc_normal`]).
    CrossProduct,
}

impl NormalMethod {
    /// The unit normal of the polygon with these vertices (world coordinates,
    /// counter-clockwise seen from outside), or zero if the polygon is degenerate
    /// for this method.
    pub fn normal(self, points: &[DVec3]) -> DVec3 {
        match self {
            NormalMethod::Newell => newell(points),
            NormalMethod::CrossProduct if points.len() >= 3 => {
                calc_normal(points[0], points[1], points[2])
            }
            NormalMethod::CrossProduct => DVec3::ZERO,
        }
    }
}

/// Relative size below which a normal counts as zero: `|N|` against the sum of the
/// squared edge lengths that produced it (for a triangle, a height below about
/// 2·10⁻⁹ of its base).
const DEGENERATE: f64 = 1e-9;

fn unit_or_zero(n: DVec3, scale: f64) -> DVec3 {
    let len = n.length();
    if !len.is_finite() || !scale.is_finite() || len <= DEGENERATE * scale || len == 0.0 {
        DVec3::ZERO
    } else {
        n / len
    }
}

/// The lecture's `CalcNormal`: `normalize((p1 − p0) × (p2 − p0))`. Where the
/// lecture divides by zero (the three points collinear or coincident, which gives
/// NaN) this returns the zero vector, marking the polygon degenerate.
pub fn calc_normal(p0: DVec3, p1: DVec3, p2: DVec3) -> DVec3 {
    let (a, b) = (p1 - p0, p2 - p0);
    let Some(k) = unit_exponent(a.abs().max(b.abs()).max_element()) else {
        return DVec3::ZERO;
    };
    let (a, b) = (scale_pow2(a, k), scale_pow2(b, k));
    unit_or_zero(a.cross(b), a.length_squared() + b.length_squared())
}

/// The power of two `k` that brings a largest magnitude `m` near 1 (`m·2^k` in [1, 2)
/// up to the rounding of `log2`), or `None` when `m` is zero or not finite. Scaling
/// by a power of two is exact, so a normal computed from scaled vectors has the same
/// direction bits as one computed unscaled wherever that one neither over- nor
/// underflows: the scaling only rescues coordinates near 1e±150 and beyond, whose
/// squares leave double's range.
fn unit_exponent(m: f64) -> Option<i32> {
    (m > 0.0 && m.is_finite()).then(|| -(m.log2().floor() as i32))
}

/// `v·2^k`, exactly, in steps that stay inside double's exponent range.
fn scale_pow2(mut v: DVec3, mut k: i32) -> DVec3 {
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        v *= f64::from_bits(((1023 + step) as u64) << 52);
        k -= step;
    }
    v
}

/// Newell's method: the unit normal of the plane that best fits the polygon
/// (`N_x = Σ (y_i − y_j)(z_i + z_j)`, … over the edges i → j), or the zero vector
/// if the polygon has no area. Coordinates are scaled by a power of two (exact) so
/// that neither huge nor tiny polygons leave double's range, and taken relative to
/// the centroid so that polygons far from the origin keep their precision.
pub fn newell(points: &[DVec3]) -> DVec3 {
    if points.len() < 3 {
        return DVec3::ZERO;
    }
    let Some(k) = unit_exponent(points.iter().fold(0.0, |m, p| p.abs().max_element().max(m)))
    else {
        return DVec3::ZERO;
    };
    let points: Vec<DVec3> = points.iter().map(|&p| scale_pow2(p, k)).collect();
    let centre = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    let mut n = DVec3::ZERO;
    let mut scale = 0.0;
    for (i, &p) in points.iter().enumerate() {
        let a = p - centre;
        let b = points[(i + 1) % points.len()] - centre;
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
        scale += (a - b).length_squared();
    }
    unit_or_zero(n, scale)
}

/// Vertex normals: for each of `num_points` points, the normalized sum of the
/// normals of the non-degenerate polygons that use it (each polygon once); zero
/// where there is none or they cancel.
pub fn vertex_normals(num_points: usize, polygons: &[Polygon]) -> Vec<DVec3> {
    let mut sums = vec![DVec3::ZERO; num_points];
    let mut counts = vec![0usize; num_points];
    let mut seen: Vec<usize> = Vec::new();
    for polygon in polygons.iter().filter(|p| !p.is_degenerate()) {
        seen.clear();
        for &i in &polygon.indices {
            if !seen.contains(&i) {
                seen.push(i);
                sums[i] += polygon.normal;
                counts[i] += 1;
            }
        }
    }
    sums.iter()
        .zip(&counts)
        .map(|(&s, &c)| unit_or_zero(s, c as f64))
        .collect()
}

/// The object transform as a matrix: `T · Rz · Ry · Rx · S` (points are scaled,
/// rotated about x, then y, then z, then translated).
pub fn object_matrix(t: &Transform) -> DMat4 {
    DMat4::from_translation(DVec3::from_array(t.translate))
        * DMat4::from_rotation_z(t.rotate[2].to_radians())
        * DMat4::from_rotation_y(t.rotate[1].to_radians())
        * DMat4::from_rotation_x(t.rotate[0].to_radians())
        * DMat4::from_scale(DVec3::from_array(t.scale))
}

/// Whether the transform mirrors (the product of its scale factors is negative).
pub fn mirrors(t: &Transform) -> bool {
    t.scale[0] * t.scale[1] * t.scale[2] < 0.0
}

/// The eye in world coordinates: `ρ·(sinφ·cosθ, sinφ·sinθ, cosφ)`.
pub fn eye_position(view: &View) -> DVec3 {
    let (st, ct) = view.theta.to_radians().sin_cos();
    let (sp, cp) = view.phi.to_radians().sin_cos();
    view.rho * DVec3::new(sp * ct, sp * st, cp)
}

/// World → the lecture's left-handed viewing coordinates:
///
/// ```text
/// x_v = −x·sinθ + y·cosθ
/// y_v = −x·cosθ·cosφ − y·sinθ·cosφ + z·sinφ
/// z_v = −x·sinφ·cosθ − y·sinφ·sinθ − z·cosφ + ρ
/// ```
pub fn to_viewing(view: &View, p: DVec3) -> DVec3 {
    let (st, ct) = view.theta.to_radians().sin_cos();
    let (sp, cp) = view.phi.to_radians().sin_cos();
    DVec3::new(
        -p.x * st + p.y * ct,
        -p.x * ct * cp - p.y * st * cp + p.z * sp,
        -p.x * sp * ct - p.y * sp * st - p.z * cp + view.rho,
    )
}

/// Viewing → screen: `(d·x_v/z_v, d·y_v/z_v)`, or `None` for `z_v ≤ 0` (behind
/// the eye, clipped rather than divided).
pub fn to_screen(view: &View, v: DVec3) -> Option<DVec2> {
    if v.z > 0.0 {
        Some(DVec2::new(
            view.scrn_dist * v.x / v.z,
            view.scrn_dist * v.y / v.z,
        ))
    } else {
        None
    }
}

/// The lecture's back-face test: the polygon with unit normal `normal` through
/// `point` faces the eye, `N·(E − P) > 0`. False for a zero normal.
pub fn faces_eye(normal: DVec3, point: DVec3, eye: DVec3) -> bool {
    normal != DVec3::ZERO && normal.dot(eye - point) > 0.0
}
