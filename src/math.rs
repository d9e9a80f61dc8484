//! Matrix arithmetic in single precision, in the order Mesa's `m_matrix.c`
//! performs it, so that minigl and Mesa transform vertices identically
//! (GL 1.5 section 2.10.2 leaves the precision to the implementation).

/// A column-major 4×4 matrix, as GL stores it (`m[col * 4 + row]`).
pub type Mat4 = [f32; 16];

/// The identity matrix.
pub const IDENTITY: Mat4 = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// `a * b`.
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut p = [0.0f32; 16];
    for i in 0..4 {
        let (ai0, ai1, ai2, ai3) = (a[i], a[4 + i], a[8 + i], a[12 + i]);
        for j in 0..4 {
            p[j * 4 + i] =
                ai0 * b[j * 4] + ai1 * b[j * 4 + 1] + ai2 * b[j * 4 + 2] + ai3 * b[j * 4 + 3];
        }
    }
    p
}

/// `m * v` for a column vector.
pub fn transform(m: &Mat4, v: [f32; 4]) -> [f32; 4] {
    let mut r = [0.0f32; 4];
    for (i, out) in r.iter_mut().enumerate() {
        *out = m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * v[3];
    }
    r
}

/// The row vector `v` times `m` (`_mesa_transform_vector`): how plane equations
/// transform by an inverse.
pub fn row_times(v: [f32; 4], m: &Mat4) -> [f32; 4] {
    std::array::from_fn(|c| {
        v[0] * m[c * 4] + v[1] * m[c * 4 + 1] + v[2] * m[c * 4 + 2] + v[3] * m[c * 4 + 3]
    })
}

/// The matrix of `glTranslate`, applied in place to `m` (`m * T`).
pub fn translate(m: &mut Mat4, x: f32, y: f32, z: f32) {
    for i in 0..4 {
        m[12 + i] += m[i] * x + m[4 + i] * y + m[8 + i] * z;
    }
}

/// `m * S` for `glScale`.
pub fn scale(m: &mut Mat4, x: f32, y: f32, z: f32) {
    for i in 0..4 {
        m[i] *= x;
        m[4 + i] *= y;
        m[8 + i] *= z;
    }
}

/// The rotation matrix of `glRotate` (GL 1.5 section 2.10.2), with Mesa's exact
/// axis-aligned special cases; `None` when the axis is shorter than 1e-4 (no rotation).
pub fn rotation(angle: f32, x: f32, y: f32, z: f32) -> Option<Mat4> {
    // As Mesa: the angle in radians is rounded to float before sinf/cosf, which
    // decides the result for large angles (1e30 degrees).
    let rad = (angle as f64 * std::f64::consts::PI / 180.0) as f32;
    let s = rad.sin();
    let c = rad.cos();
    let mut m = IDENTITY;
    let at = |row: usize, col: usize| col * 4 + row;
    let mut optimized = false;
    if x == 0.0 {
        if y == 0.0 {
            if z != 0.0 {
                optimized = true;
                m[at(0, 0)] = c;
                m[at(1, 1)] = c;
                let sz = if z < 0.0 { s } else { -s };
                m[at(0, 1)] = sz;
                m[at(1, 0)] = -sz;
            }
        } else if z == 0.0 {
            optimized = true;
            m[at(0, 0)] = c;
            m[at(2, 2)] = c;
            let sy = if y < 0.0 { -s } else { s };
            m[at(0, 2)] = sy;
            m[at(2, 0)] = -sy;
        }
    } else if y == 0.0 && z == 0.0 {
        optimized = true;
        m[at(1, 1)] = c;
        m[at(2, 2)] = c;
        let sx = if x < 0.0 { s } else { -s };
        m[at(1, 2)] = sx;
        m[at(2, 1)] = -sx;
    }
    if !optimized {
        let mag = (x * x + y * y + z * z).sqrt();
        if mag <= 1.0e-4 || mag.is_nan() {
            return None;
        }
        let (x, y, z) = (x / mag, y / mag, z / mag);
        let (xx, yy, zz, xy, yz, zx) = (x * x, y * y, z * z, x * y, y * z, z * x);
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let one_c = 1.0 - c;
        m[at(0, 0)] = one_c * xx + c;
        m[at(0, 1)] = one_c * xy - zs;
        m[at(0, 2)] = one_c * zx + ys;
        m[at(1, 0)] = one_c * xy + zs;
        m[at(1, 1)] = one_c * yy + c;
        m[at(1, 2)] = one_c * yz - xs;
        m[at(2, 0)] = one_c * zx - ys;
        m[at(2, 1)] = one_c * yz + xs;
        m[at(2, 2)] = one_c * zz + c;
    }
    Some(m)
}

/// The matrix of `glFrustum` (GL 1.5 equation 2.7), computed in single precision.
pub fn frustum(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    let x = (2.0 * n) / (r - l);
    let y = (2.0 * n) / (t - b);
    let a = (r + l) / (r - l);
    let bb = (t + b) / (t - b);
    let c = -(f + n) / (f - n);
    let d = -(2.0 * f * n) / (f - n);
    let mut m = [0.0f32; 16];
    m[0] = x;
    m[8] = a;
    m[5] = y;
    m[9] = bb;
    m[10] = c;
    m[14] = d;
    m[11] = -1.0;
    m
}

/// The matrix of `glOrtho` (GL 1.5 equation 2.8), computed in single precision.
pub fn ortho(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    let mut m = IDENTITY;
    m[0] = 2.0 / (r - l);
    m[12] = -(r + l) / (r - l);
    m[5] = 2.0 / (t - b);
    m[13] = -(t + b) / (t - b);
    m[10] = -2.0 / (f - n);
    m[14] = -(f + n) / (f - n);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_about_z_by_90_is_exact_axis_swap() {
        let m = rotation(90.0, 0.0, 0.0, 1.0).unwrap();
        let v = transform(&m, [1.0, 0.0, 0.0, 1.0]);
        assert!((v[0]).abs() < 1e-7 && (v[1] - 1.0).abs() < 1e-7, "{v:?}");
    }

    #[test]
    fn frustum_matches_hand_computed_values() {
        let m = frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 7.0);
        assert_eq!(m[0], 2.0);
        assert_eq!(m[5], 2.0);
        assert_eq!(m[10], -9.0 / 5.0);
        assert_eq!(m[14], -28.0 / 5.0);
        assert_eq!(m[11], -1.0);
    }

    #[test]
    fn ortho_maps_box_to_unit_cube() {
        let m = ortho(0.0, 10.0, 0.0, 20.0, -1.0, 1.0);
        assert_eq!(transform(&m, [10.0, 20.0, -1.0, 1.0]), [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(transform(&m, [0.0, 0.0, 1.0, 1.0]), [-1.0, -1.0, -1.0, 1.0]);
    }

    #[test]
    fn translate_then_scale_compose_in_gl_order() {
        let mut m = IDENTITY;
        translate(&mut m, 1.0, 2.0, 3.0);
        scale(&mut m, 2.0, 2.0, 2.0);
        assert_eq!(transform(&m, [1.0, 1.0, 1.0, 1.0]), [3.0, 4.0, 5.0, 1.0]);
    }
}
