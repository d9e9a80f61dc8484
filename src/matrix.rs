//! A matrix of a GL matrix stack with what Mesa knows about it: the kind of transform
//! it is (identity, no rotation, 3D, perspective, general), kept up to date from the
//! operations applied (`glRotate` adds a rotation, `glLoadMatrix` makes it general, ...)
//! and from the values when those are unknown, and the inverse computed for that kind.
//!
//! GL 1.5 section 2.10.3 transforms normals by the inverse transpose of the modelview
//! matrix and section 2.12 clip-plane equations by its inverse, without fixing the
//! arithmetic. Mesa (`m_matrix.c`) inverts each kind with its own formula — a transpose
//! for a rotation, reciprocals for a scale, cofactors for other 3D transforms, Gaussian
//! elimination in general — in single precision, and the results differ in the last bits:
//! enough to move a lit pixel by one unit at 512×512. minigl keeps the same record and
//! inverts with the same formulas, so normals and clip planes are Mesa's to the bit.

use crate::math::{self, Mat4, IDENTITY};

// What is known of the matrix (`MAT_FLAG_*` in `m_matrix.c`).
const GENERAL: u32 = 0x1;
const ROTATION: u32 = 0x2;
const TRANSLATION: u32 = 0x4;
const UNIFORM_SCALE: u32 = 0x8;
const GENERAL_SCALE: u32 = 0x10;
const GENERAL_3D: u32 = 0x20;
const PERSPECTIVE: u32 = 0x40;
const SINGULAR: u32 = 0x80;
const DIRTY_TYPE: u32 = 0x100;
const DIRTY_FLAGS: u32 = 0x200;
const DIRTY_INVERSE: u32 = 0x400;
const DIRTY: u32 = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE;
const ANGLE_PRESERVING: u32 = ROTATION | TRANSLATION | UNIFORM_SCALE;
const LENGTH_PRESERVING: u32 = ROTATION | TRANSLATION;
const GEOMETRY: u32 = GENERAL
    | ROTATION
    | TRANSLATION
    | UNIFORM_SCALE
    | GENERAL_SCALE
    | GENERAL_3D
    | PERSPECTIVE
    | SINGULAR;
const FLAGS_3D: u32 = ROTATION | TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE | GENERAL_3D;

/// The kind of transform, which chooses the inversion formula.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    General,
    Identity,
    NoRot3d,
    Perspective,
    Affine2d,
    NoRot2d,
    Affine3d,
}

/// One matrix of a stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Matrix {
    m: Mat4,
    inv: Mat4,
    flags: u32,
    kind: Kind,
}

impl Default for Matrix {
    fn default() -> Matrix {
        Matrix::IDENTITY
    }
}

/// Whether `flags` has no geometry flag outside `allowed` (`TEST_MAT_FLAGS`).
#[inline]
fn only(flags: u32, allowed: u32) -> bool {
    GEOMETRY & !allowed & flags == 0
}

impl Matrix {
    /// The identity, as a new stack entry holds it.
    pub const IDENTITY: Matrix = Matrix {
        m: IDENTITY,
        inv: IDENTITY,
        flags: 0,
        kind: Kind::Identity,
    };

    /// The matrix.
    pub fn get(&self) -> &Mat4 {
        &self.m
    }

    /// `glLoadIdentity`: what is known of the earlier transforms stays (as in Mesa).
    pub fn load_identity(&mut self) {
        self.m = IDENTITY;
        self.inv = IDENTITY;
        self.kind = Kind::Identity;
        self.flags &= !DIRTY;
    }

    /// `glLoadMatrix`: a matrix equal to the current one bit for bit changes nothing.
    pub fn load(&mut self, m: &Mat4) {
        if bits_equal(m, &self.m) {
            return;
        }
        self.m = *m;
        self.flags = GENERAL | DIRTY;
    }

    /// `glMultMatrix`: the identity (bit for bit) changes nothing.
    pub fn mult(&mut self, m: &Mat4) {
        if bits_equal(m, &IDENTITY) {
            return;
        }
        self.flags |= GENERAL | DIRTY;
        self.m = math::mul(&self.m, m);
    }

    /// Post-multiplies a transform of known kind (`matrix_multf`).
    fn mult_known(&mut self, m: &Mat4, flags: u32) {
        self.flags |= flags | DIRTY_TYPE | DIRTY_INVERSE;
        self.m = if only(self.flags, FLAGS_3D) {
            mul34(&self.m, m)
        } else {
            math::mul(&self.m, m)
        };
    }

    /// `glRotate`: an angle of 0, or an axis shorter than 1e-4, changes nothing.
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        if angle == 0.0 {
            return;
        }
        if let Some(r) = math::rotation(angle, x, y, z) {
            self.mult_known(&r, ROTATION);
        }
    }

    /// `glFrustum` (arguments already checked).
    pub fn frustum(&mut self, m: &Mat4) {
        self.mult_known(m, PERSPECTIVE);
    }

    /// `glOrtho` (arguments already checked).
    pub fn ortho(&mut self, m: &Mat4) {
        self.mult_known(m, GENERAL_SCALE | TRANSLATION);
    }

    /// `glScale`, in place.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        math::scale(&mut self.m, x, y, z);
        self.flags |= if (x - y).abs() < 1e-8 && (x - z).abs() < 1e-8 {
            UNIFORM_SCALE
        } else {
            GENERAL_SCALE
        };
        self.flags |= DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// `glTranslate`, in place.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        math::translate(&mut self.m, x, y, z);
        self.flags |= TRANSLATION | DIRTY_TYPE | DIRTY_INVERSE;
    }

    /// Whether a change awaits [`Matrix::analyse`].
    pub fn is_dirty(&self) -> bool {
        self.flags & DIRTY != 0
    }

    /// Brings the kind and the inverse up to date (`_math_matrix_analyse`), as Mesa does
    /// at each state validation (a draw), before a push, and where a clip plane or spot
    /// direction is given.
    pub fn analyse(&mut self) {
        if self.flags & DIRTY_TYPE != 0 {
            if self.flags & DIRTY_FLAGS != 0 {
                self.analyse_values();
            } else {
                self.analyse_flags();
            }
        }
        if self.flags & DIRTY_INVERSE != 0 {
            if self.invert() {
                self.flags &= !SINGULAR;
            } else {
                self.flags |= SINGULAR;
                self.inv = IDENTITY;
            }
            self.flags &= !DIRTY_INVERSE;
        }
        self.flags &= !(DIRTY_FLAGS | DIRTY_TYPE);
    }

    /// The inverse as of the last [`Matrix::analyse`] (the identity for a singular matrix).
    pub fn inverse(&self) -> &Mat4 {
        &self.inv
    }

    /// Whether the last [`Matrix::analyse`] found no inverse.
    pub fn is_singular(&self) -> bool {
        self.flags & SINGULAR != 0
    }

    /// Whether the matrix is known to keep lengths (rotations and translations only):
    /// then Mesa's normal rescale factor is exactly 1.
    pub fn is_length_preserving(&self) -> bool {
        only(self.flags, LENGTH_PRESERVING)
    }

    /// The kind from the operations applied (`analyse_from_flags`).
    fn analyse_flags(&mut self) {
        let m = &self.m;
        self.kind = if only(self.flags, 0) {
            Kind::Identity
        } else if only(self.flags, TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE) {
            if m[10] == 1.0 && m[14] == 0.0 {
                Kind::NoRot2d
            } else {
                Kind::NoRot3d
            }
        } else if only(self.flags, FLAGS_3D) {
            if m[8] == 0.0
                && m[9] == 0.0
                && m[2] == 0.0
                && m[6] == 0.0
                && m[10] == 1.0
                && m[14] == 0.0
            {
                Kind::Affine2d
            } else {
                Kind::Affine3d
            }
        } else if m[4] == 0.0
            && m[12] == 0.0
            && m[1] == 0.0
            && m[13] == 0.0
            && m[2] == 0.0
            && m[6] == 0.0
            && m[3] == 0.0
            && m[7] == 0.0
            && m[11] == -1.0
            && m[15] == 0.0
        {
            Kind::Perspective
        } else {
            Kind::General
        };
    }

    /// The kind and the flags from the values (`analyse_from_scratch`).
    fn analyse_values(&mut self) {
        const fn zero(i: u32) -> u32 {
            1 << i
        }
        const fn one(i: u32) -> u32 {
            1 << (i + 16)
        }
        const NO_TRX: u32 = zero(12) | zero(13) | zero(14);
        const NO_2D_SCALE: u32 = one(0) | one(5);
        const IDENTITY_MASK: u32 = one(0)
            | zero(4)
            | zero(8)
            | zero(12)
            | zero(1)
            | one(5)
            | zero(9)
            | zero(13)
            | zero(2)
            | zero(6)
            | one(10)
            | zero(14)
            | zero(3)
            | zero(7)
            | zero(11)
            | one(15);
        const NO_ROT_2D: u32 = zero(4)
            | zero(8)
            | zero(1)
            | zero(9)
            | zero(2)
            | zero(6)
            | one(10)
            | zero(14)
            | zero(3)
            | zero(7)
            | zero(11)
            | one(15);
        const AFFINE_2D: u32 = zero(8)
            | zero(9)
            | zero(2)
            | zero(6)
            | one(10)
            | zero(14)
            | zero(3)
            | zero(7)
            | zero(11)
            | one(15);
        const NO_ROT_3D: u32 = zero(4)
            | zero(8)
            | zero(1)
            | zero(9)
            | zero(2)
            | zero(6)
            | zero(3)
            | zero(7)
            | zero(11)
            | one(15);
        const AFFINE_3D: u32 = zero(3) | zero(7) | zero(11) | one(15);
        const PERSPECTIVE_MASK: u32 = zero(4)
            | zero(12)
            | zero(1)
            | zero(13)
            | zero(2)
            | zero(6)
            | zero(3)
            | zero(7)
            | zero(15);
        let sq = |x: f32| x * x;
        let eps2 = sq(1e-6);
        let m = self.m;
        let mut mask = 0u32;
        for (i, v) in m.iter().enumerate() {
            if *v == 0.0 {
                mask |= 1 << i;
            }
        }
        for i in [0, 5, 10, 15] {
            if m[i] == 1.0 {
                mask |= one(i as u32);
            }
        }
        let mut flags = self.flags & !GEOMETRY;
        if mask & NO_TRX != NO_TRX {
            flags |= TRANSLATION;
        }
        let dot2 = |a: usize, b: usize| m[a] * m[b] + m[a + 1] * m[b + 1];
        let dot3 = |a: [f32; 3], b: [f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let col = |c: usize| [m[c], m[c + 1], m[c + 2]];
        self.kind = if mask == IDENTITY_MASK {
            Kind::Identity
        } else if mask & NO_ROT_2D == NO_ROT_2D {
            if mask & NO_2D_SCALE != NO_2D_SCALE {
                flags |= GENERAL_SCALE;
            }
            Kind::NoRot2d
        } else if mask & AFFINE_2D == AFFINE_2D {
            let (mm, m4m4, mm4) = (dot2(0, 0), dot2(4, 4), dot2(0, 4));
            if sq(mm - 1.0) > eps2 || sq(m4m4 - 1.0) > eps2 {
                flags |= GENERAL_SCALE;
            }
            flags |= if sq(mm4) > eps2 { GENERAL_3D } else { ROTATION };
            Kind::Affine2d
        } else if mask & NO_ROT_3D == NO_ROT_3D {
            if sq(m[0] - m[5]) < eps2 && sq(m[0] - m[10]) < eps2 {
                if sq(m[0] - 1.0) > eps2 {
                    flags |= UNIFORM_SCALE;
                }
            } else {
                flags |= GENERAL_SCALE;
            }
            Kind::NoRot3d
        } else if mask & AFFINE_3D == AFFINE_3D {
            let (c0, c1, c2) = (col(0), col(4), col(8));
            let (l1, l2, l3, d1) = (dot3(c0, c0), dot3(c1, c1), dot3(c2, c2), dot3(c0, c1));
            if sq(l1 - l2) < eps2 && sq(l1 - l3) < eps2 {
                if sq(l1 - 1.0) > eps2 {
                    flags |= UNIFORM_SCALE;
                }
            } else {
                flags |= GENERAL_SCALE;
            }
            if sq(d1) < eps2 {
                let cp = [
                    c0[1] * c1[2] - c0[2] * c1[1] - c2[0],
                    c0[2] * c1[0] - c0[0] * c1[2] - c2[1],
                    c0[0] * c1[1] - c0[1] * c1[0] - c2[2],
                ];
                flags |= if dot3(cp, cp) < eps2 {
                    ROTATION
                } else {
                    GENERAL_3D
                };
            } else {
                flags |= GENERAL_3D;
            }
            Kind::Affine3d
        } else if mask & PERSPECTIVE_MASK == PERSPECTIVE_MASK && m[11] == -1.0 {
            flags |= GENERAL;
            Kind::Perspective
        } else {
            flags |= GENERAL;
            Kind::General
        };
        self.flags = flags;
    }

    /// Inverts for the kind (`inv_mat_tab`); false when singular.
    fn invert(&mut self) -> bool {
        match self.kind {
            Kind::General | Kind::Perspective => match invert_general(&self.m) {
                Some(inv) => {
                    self.inv = inv;
                    true
                }
                None => false,
            },
            Kind::Identity => {
                self.inv = IDENTITY;
                true
            }
            Kind::NoRot3d => self.invert_no_rot(3),
            Kind::NoRot2d => self.invert_no_rot(2),
            Kind::Affine2d | Kind::Affine3d => self.invert_3d(),
        }
    }

    /// `invert_matrix_3d_no_rot` (n = 3) and `invert_matrix_2d_no_rot` (n = 2).
    fn invert_no_rot(&mut self, n: usize) -> bool {
        let m = &self.m;
        if (0..n).any(|i| m[i * 5] == 0.0) {
            return false;
        }
        let mut out = IDENTITY;
        for i in 0..n {
            out[i * 5] = 1.0 / m[i * 5];
        }
        if self.flags & TRANSLATION != 0 {
            for i in 0..n {
                out[12 + i] = -(m[12 + i] * out[i * 5]);
            }
        }
        self.inv = out;
        true
    }

    /// `invert_matrix_3d`: a transpose for rotations (scaled for a uniform scale), the
    /// negated translation for a pure translation, cofactors otherwise. Row 3 of the
    /// inverse keeps what it held (Mesa writes only the upper three rows).
    fn invert_3d(&mut self) -> bool {
        if !only(self.flags, ANGLE_PRESERVING) {
            return self.invert_3d_general();
        }
        let (m, out) = (&self.m, &mut self.inv);
        let at = |r: usize, c: usize| m[c * 4 + r];
        if self.flags & UNIFORM_SCALE != 0 {
            let scale = at(0, 0) * at(0, 0) + at(0, 1) * at(0, 1) + at(0, 2) * at(0, 2);
            if scale == 0.0 {
                return false;
            }
            let scale = 1.0 / scale;
            for r in 0..3 {
                for c in 0..3 {
                    out[c * 4 + r] = scale * at(c, r);
                }
            }
        } else if self.flags & ROTATION != 0 {
            for r in 0..3 {
                for c in 0..3 {
                    out[c * 4 + r] = at(c, r);
                }
            }
        } else {
            *out = IDENTITY;
            for r in 0..3 {
                out[12 + r] = -at(r, 3);
            }
            return true;
        }
        if self.flags & TRANSLATION != 0 {
            translation_part(m, out);
        } else {
            for r in 0..3 {
                out[12 + r] = 0.0;
            }
        }
        true
    }

    /// `invert_matrix_3d_general`: the upper 3×3 by cofactors over its determinant (summed
    /// by sign), then the translation.
    fn invert_3d_general(&mut self) -> bool {
        let (m, out) = (&self.m, &mut self.inv);
        let at = |r: usize, c: usize| m[c * 4 + r];
        let (mut pos, mut neg) = (0.0f32, 0.0f32);
        for t in [
            at(0, 0) * at(1, 1) * at(2, 2),
            at(1, 0) * at(2, 1) * at(0, 2),
            at(2, 0) * at(0, 1) * at(1, 2),
            -at(2, 0) * at(1, 1) * at(0, 2),
            -at(1, 0) * at(0, 1) * at(2, 2),
            -at(0, 0) * at(2, 1) * at(1, 2),
        ] {
            if t >= 0.0 {
                pos += t;
            } else {
                neg += t;
            }
        }
        let det = pos + neg;
        if det.abs() < 1e-25 {
            return false;
        }
        let det = 1.0 / det;
        let mut set = |r: usize, c: usize, v: f32| out[c * 4 + r] = v;
        set(0, 0, (at(1, 1) * at(2, 2) - at(2, 1) * at(1, 2)) * det);
        set(0, 1, -(at(0, 1) * at(2, 2) - at(2, 1) * at(0, 2)) * det);
        set(0, 2, (at(0, 1) * at(1, 2) - at(1, 1) * at(0, 2)) * det);
        set(1, 0, -(at(1, 0) * at(2, 2) - at(2, 0) * at(1, 2)) * det);
        set(1, 1, (at(0, 0) * at(2, 2) - at(2, 0) * at(0, 2)) * det);
        set(1, 2, -(at(0, 0) * at(1, 2) - at(1, 0) * at(0, 2)) * det);
        set(2, 0, (at(1, 0) * at(2, 1) - at(2, 0) * at(1, 1)) * det);
        set(2, 1, -(at(0, 0) * at(2, 1) - at(2, 0) * at(0, 1)) * det);
        set(2, 2, (at(0, 0) * at(1, 1) - at(1, 0) * at(0, 1)) * det);
        translation_part(m, out);
        true
    }
}

/// The inverse's translation column from its upper 3×3 (`invert_matrix_3d`).
fn translation_part(m: &Mat4, out: &mut Mat4) {
    for r in 0..3 {
        out[12 + r] = -(m[12] * out[r] + m[13] * out[4 + r] + m[14] * out[8 + r]);
    }
}

/// Bitwise equality (`memcmp`): 0 and -0 differ, a NaN equals itself.
fn bits_equal(a: &Mat4, b: &Mat4) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// `a * b` for affine matrices (`matmul34`): row 3 is taken as (0, 0, 0, 1).
fn mul34(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut p = [0.0f32; 16];
    for i in 0..3 {
        let (ai0, ai1, ai2, ai3) = (a[i], a[4 + i], a[8 + i], a[12 + i]);
        for j in 0..3 {
            p[j * 4 + i] = ai0 * b[j * 4] + ai1 * b[j * 4 + 1] + ai2 * b[j * 4 + 2];
        }
        p[12 + i] = ai0 * b[12] + ai1 * b[13] + ai2 * b[14] + ai3;
    }
    p[15] = 1.0;
    p
}

/// Gaussian elimination with partial pivoting in single precision, the loops unrolled
/// as in Mesa's `util_invert_mat4x4`; `None` for a zero pivot. (Index loops: each
/// step reads one row while it writes another, as the elimination is written.)
#[allow(clippy::needless_range_loop)]
fn invert_general(m: &Mat4) -> Option<Mat4> {
    let at = |r: usize, c: usize| m[c * 4 + r];
    // Rows [a0 a1 a2 a3 | e0 e1 e2 e3] of the augmented matrix.
    let mut rows: [[f32; 8]; 4] = std::array::from_fn(|r| {
        let mut row = [0.0; 8];
        for (c, v) in row.iter_mut().take(4).enumerate() {
            *v = at(r, c);
        }
        row[4 + r] = 1.0;
        row
    });
    let mut order = [0usize, 1, 2, 3];
    // Pivot choice: the row with the larger magnitude moves up, pairwise from the bottom.
    let pivot = |rows: &[[f32; 8]; 4], order: &mut [usize; 4], col: usize, from: usize| {
        for k in (from..3).rev() {
            if rows[order[k + 1]][col].abs() > rows[order[k]][col].abs() {
                order.swap(k, k + 1);
            }
        }
    };
    // Eliminates column `col` from the rows below `from` using row `from` as pivot;
    // augmented entries whose pivot-row value is zero are skipped (as in Mesa).
    let eliminate = |rows: &mut [[f32; 8]; 4], order: &[usize; 4], col: usize| {
        let p = order[col];
        let factors: Vec<(usize, f32)> = order[col + 1..]
            .iter()
            .map(|&r| (r, rows[r][col] / rows[p][col]))
            .collect();
        for c in col + 1..8 {
            let s = rows[p][c];
            if c >= 4 && s == 0.0 {
                continue;
            }
            for &(r, f) in &factors {
                rows[r][c] -= f * s;
            }
        }
    };
    pivot(&rows, &mut order, 0, 0);
    if rows[order[0]][0] == 0.0 {
        return None;
    }
    eliminate(&mut rows, &order, 0);
    pivot(&rows, &mut order, 1, 1);
    if rows[order[1]][1] == 0.0 {
        return None;
    }
    eliminate(&mut rows, &order, 1);
    pivot(&rows, &mut order, 2, 2);
    if rows[order[2]][2] == 0.0 {
        return None;
    }
    {
        // The third elimination subtracts every entry, zero or not.
        let (p, r) = (order[2], order[3]);
        let f = rows[r][2] / rows[p][2];
        for c in 3..8 {
            let s = rows[p][c];
            rows[r][c] -= f * s;
        }
    }
    let [r0, r1, r2, r3] = order;
    if rows[r3][3] == 0.0 {
        return None;
    }
    let s = 1.0 / rows[r3][3];
    for c in 4..8 {
        rows[r3][c] *= s;
    }
    // Back substitution, pivot rows 2, 1, 0 (`k`): row `k` loses the part of the
    // finished row below it and is scaled by one over its pivot; the rows above lose
    // that part too.
    let lose = |rows: &mut [[f32; 8]; 4], dst: usize, src: usize, col: usize| {
        let m = rows[dst][col];
        for c in 4..8 {
            rows[dst][c] -= rows[src][c] * m;
        }
    };
    let finish = |rows: &mut [[f32; 8]; 4], dst: usize, src: usize, col: usize| {
        let (m, s) = (rows[dst][col + 1], 1.0 / rows[dst][col]);
        for c in 4..8 {
            rows[dst][c] = s * (rows[dst][c] - rows[src][c] * m);
        }
    };
    finish(&mut rows, r2, r3, 2);
    lose(&mut rows, r1, r3, 3);
    lose(&mut rows, r0, r3, 3);
    finish(&mut rows, r1, r2, 1);
    lose(&mut rows, r0, r2, 2);
    finish(&mut rows, r0, r1, 0);
    let mut out = [0.0f32; 16];
    for (i, &r) in order.iter().enumerate() {
        for c in 0..4 {
            out[c * 4 + i] = rows[r][4 + c];
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close_to_identity(a: &Mat4, b: &Mat4, tol: f32) -> bool {
        let p = math::mul(a, b);
        p.iter()
            .zip(IDENTITY.iter())
            .all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn a_rotation_inverts_to_its_exact_transpose() {
        let mut m = Matrix::IDENTITY;
        m.rotate(37.0, 0.3, -0.5, 0.8);
        m.analyse();
        let (a, inv) = (m.get(), m.inverse());
        for r in 0..3 {
            for c in 0..3 {
                assert_eq!(inv[c * 4 + r].to_bits(), a[r * 4 + c].to_bits());
            }
        }
    }

    #[test]
    fn a_loaded_rotation_is_recognised_from_its_values() {
        let mut r = Matrix::IDENTITY;
        r.rotate(90.0, 0.0, 0.0, 1.0);
        let mut m = Matrix::IDENTITY;
        m.load(r.get());
        m.analyse();
        assert_eq!(m.kind, Kind::Affine2d);
        assert!(m.is_length_preserving());
        assert_eq!(m.inverse()[1].to_bits(), m.get()[4].to_bits());
    }

    #[test]
    fn scales_invert_by_reciprocals() {
        let mut m = Matrix::IDENTITY;
        m.scale(2.0, 4.0, 1.0);
        m.translate(1.0, 1.0, 0.0);
        m.analyse();
        assert_eq!(m.kind, Kind::NoRot2d);
        let inv = m.inverse();
        assert_eq!((inv[0], inv[5], inv[12], inv[13]), (0.5, 0.25, -1.0, -1.0));
        assert!(!m.is_length_preserving());
    }

    #[test]
    fn load_identity_keeps_what_was_known() {
        // After a rotation, glLoadIdentity and a non-uniform scale, Mesa still takes the
        // matrix for a 3D transform and inverts it by cofactors, not by reciprocals.
        let mut m = Matrix::IDENTITY;
        m.rotate(30.0, 1.0, 1.0, 0.0);
        m.load_identity();
        m.scale(3.0, 5.0, 7.0);
        m.analyse();
        assert_eq!(m.kind, Kind::Affine3d);
        assert!(close_to_identity(m.get(), m.inverse(), 1e-6));
    }

    #[test]
    fn general_matrices_invert_with_pivoting() {
        let mut seed = 7u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
        };
        for _ in 0..200 {
            let mut a: Mat4 = std::array::from_fn(|_| rnd());
            // A zero leading entry needs a row exchange.
            a[0] = 0.0;
            let mut m = Matrix::IDENTITY;
            m.load(&a);
            m.analyse();
            assert_eq!(m.kind, Kind::General);
            let det_ok = invert_general(&a).is_some();
            assert!(det_ok);
            assert!(close_to_identity(&a, m.inverse(), 2e-3), "{a:?}");
        }
    }

    #[test]
    fn a_singular_matrix_has_the_identity_for_inverse() {
        let mut m = Matrix::IDENTITY;
        m.load(&[
            1.0, 2.0, 3.0, 4.0, 2.0, 4.0, 6.0, 8.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0,
        ]);
        m.analyse();
        assert_eq!(m.inverse(), &IDENTITY);
        assert_ne!(m.flags & SINGULAR, 0);
    }

    #[test]
    fn unchanged_loads_and_identity_products_change_nothing() {
        let mut m = Matrix::IDENTITY;
        m.rotate(10.0, 0.0, 1.0, 0.0);
        m.analyse();
        let before = m;
        let same = *m.get();
        m.load(&same);
        m.mult(&IDENTITY);
        m.rotate(0.0, 1.0, 0.0, 0.0);
        assert_eq!(m, before);
        assert!(!m.is_dirty());
    }
}
