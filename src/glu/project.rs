//! `gluProject`, `gluUnProject` and `gluUnProject4`: object and window coordinates
//! through given matrices, in double precision with libGLU 9.0.2's operation order
//! (its matrix-vector product, its matrix product and its cofactor inverse), so
//! the results are bit for bit libGLU's. They issue no GL calls.

/// `out = matrix · in` for a column-major matrix, summed left to right.
fn mult_matrix_vec(m: &[f64; 16], v: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i])
}

/// `r = a · b` as libGLU multiplies them (row `i` of `r` from row `i` of `a`).
fn mult_matrices(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
    std::array::from_fn(|k| {
        let (i, j) = (k / 4, k % 4);
        a[i * 4] * b[j]
            + a[i * 4 + 1] * b[4 + j]
            + a[i * 4 + 2] * b[8 + j]
            + a[i * 4 + 3] * b[12 + j]
    })
}

/// The cofactor inverse libGLU uses; `None` for a zero determinant.
fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    let mut inv = [0.0f64; 16];
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15]
        + m[9] * m[7] * m[14]
        + m[13] * m[6] * m[11]
        - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15]
        - m[8] * m[7] * m[14]
        - m[12] * m[6] * m[11]
        + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15]
        + m[8] * m[7] * m[13]
        + m[12] * m[5] * m[11]
        - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14]
        - m[8] * m[6] * m[13]
        - m[12] * m[5] * m[10]
        + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15]
        - m[9] * m[3] * m[14]
        - m[13] * m[2] * m[11]
        + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15]
        + m[8] * m[3] * m[14]
        + m[12] * m[2] * m[11]
        - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15]
        - m[8] * m[3] * m[13]
        - m[12] * m[1] * m[11]
        + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14]
        + m[8] * m[2] * m[13]
        + m[12] * m[1] * m[10]
        - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15]
        + m[5] * m[3] * m[14]
        + m[13] * m[2] * m[7]
        - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15]
        - m[4] * m[3] * m[14]
        - m[12] * m[2] * m[7]
        + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15]
        + m[4] * m[3] * m[13]
        + m[12] * m[1] * m[7]
        - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14]
        - m[4] * m[2] * m[13]
        - m[12] * m[1] * m[6]
        + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11]
        - m[5] * m[3] * m[10]
        - m[9] * m[2] * m[7]
        + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11]
        + m[4] * m[3] * m[10]
        + m[8] * m[2] * m[7]
        - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11]
        - m[4] * m[3] * m[9]
        - m[8] * m[1] * m[7]
        + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10]
        + m[4] * m[2] * m[9]
        + m[8] * m[1] * m[6]
        - m[8] * m[2] * m[5];
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|v| v * det))
}

/// `gluProject`: the window coordinates of object point `obj` under `model`, `proj`
/// (column-major, as `glGetDoublev` returns them) and `viewport`; `None` (libGLU's
/// `GL_FALSE`) when the clip w is 0.
///
/// ```
/// let id = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// let win = minigl::glu::project([0.5, 0.0, 0.0], &id, &id, &[0, 0, 100, 50]);
/// assert_eq!(win, Some([75.0, 25.0, 0.5]));
/// ```
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
) -> Option<[f64; 3]> {
    let eye = mult_matrix_vec(model, &[obj[0], obj[1], obj[2], 1.0]);
    let mut v = mult_matrix_vec(proj, &eye);
    if v[3] == 0.0 {
        return None;
    }
    let w = v[3];
    for c in &mut v[..3] {
        *c /= w;
        *c = *c * 0.5 + 0.5;
    }
    Some([
        v[0] * f64::from(viewport[2]) + f64::from(viewport[0]),
        v[1] * f64::from(viewport[3]) + f64::from(viewport[1]),
        v[2],
    ])
}

/// `gluUnProject`: the object point at window coordinates `win`; `None` when
/// `model · proj` (libGLU's product order) is singular or the result's w is 0.
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
) -> Option<[f64; 3]> {
    let fin = invert(&mult_matrices(model, proj))?;
    let v = [
        (win[0] - f64::from(viewport[0])) / f64::from(viewport[2]) * 2.0 - 1.0,
        (win[1] - f64::from(viewport[1])) / f64::from(viewport[3]) * 2.0 - 1.0,
        win[2] * 2.0 - 1.0,
        1.0,
    ];
    let out = mult_matrix_vec(&fin, &v);
    if out[3] == 0.0 {
        return None;
    }
    Some([out[0] / out[3], out[1] / out[3], out[2] / out[3]])
}

/// `gluUnProject4`: like [`unproject`] for a window point with clip w `win[3]` and
/// the depth range `near`..`far`; returns the homogeneous object point (not divided).
pub fn unproject4(
    win: [f64; 4],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    let fin = invert(&mult_matrices(model, proj))?;
    let v = [
        (win[0] - f64::from(viewport[0])) / f64::from(viewport[2]) * 2.0 - 1.0,
        (win[1] - f64::from(viewport[1])) / f64::from(viewport[3]) * 2.0 - 1.0,
        (win[2] - near) / (far - near) * 2.0 - 1.0,
        win[3],
    ];
    let out = mult_matrix_vec(&fin, &v);
    if out[3] == 0.0 {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ID: [f64; 16] = [
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];

    #[test]
    fn project_and_unproject_invert_each_other() {
        let mut model = ID;
        model[12] = 0.25;
        model[0] = 2.0;
        let mut proj = ID;
        proj[11] = -1.0;
        proj[15] = 0.0;
        proj[14] = -1.0;
        let vp = [10, 20, 200, 100];
        let obj = [0.1, -0.2, -3.0];
        let win = project(obj, &model, &proj, &vp).unwrap();
        let back = unproject(win, &model, &proj, &vp).unwrap();
        for k in 0..3 {
            assert!((back[k] - obj[k]).abs() < 1e-12, "{back:?}");
        }
        let back4 = unproject4([win[0], win[1], win[2], 1.0], &model, &proj, &vp, 0.0, 1.0);
        assert!(back4.is_some());
    }

    #[test]
    fn degenerate_cases_fail_as_libglu() {
        let zero = [0.0; 16];
        assert_eq!(project([1.0, 2.0, 3.0], &ID, &zero, &[0, 0, 1, 1]), None);
        assert_eq!(unproject([1.0, 2.0, 3.0], &ID, &zero, &[0, 0, 1, 1]), None);
        assert_eq!(
            unproject4([1.0, 2.0, 3.0, 0.0], &ID, &ID, &[0, 0, 1, 1], 0.0, 1.0),
            None
        );
    }
}
