//! freeglut 3.4's teaset (`fg_teapot.c`): the teapot, teacup and teaspoon as bicubic
//! Bézier patches evaluated on a fixed grid (8×8 per patch solid, 10×10 wire), in
//! single precision with freeglut's operation order. Rotationally symmetric patches
//! are evaluated once and turned into the other three quadrants; the handle and
//! spout are reflected across z = 0.
//!
//! freeglut computes each shape's normals once, at its first call, from the control
//! points scaled by that call's size, and keeps them for every later call (only the
//! vertices follow a new size). Since scaling changes the normals' rounding, minigl
//! keeps the first size per shape in the `Gl`'s [`TeasetNormals`] and evaluates the
//! normals with it, so that every call issues what freeglut's would.

use super::geometry::{solid, wire, Geometry};
use super::teapot_data::*;
use crate::gl::*;

const SOLID_SUBDIVISIONS: usize = 8;
const WIRE_SUBDIVISIONS: usize = 10;

/// The three shapes of the teaset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Piece {
    Teapot,
    Teacup,
    Teaspoon,
}

impl Piece {
    fn patches(self) -> &'static [[u16; 16]] {
        match self {
            Piece::Teapot => &TEAPOT_PATCHES,
            Piece::Teacup => &TEACUP_PATCHES,
            Piece::Teaspoon => &TEASPOON_PATCHES,
        }
    }

    fn points(self) -> &'static [[f32; 3]] {
        match self {
            Piece::Teapot => &TEAPOT_POINTS,
            Piece::Teacup => &TEACUP_POINTS,
            Piece::Teaspoon => &TEASPOON_POINTS,
        }
    }

    /// How far the model is moved down z before the rotation to y-up.
    fn z_offset(self) -> f32 {
        match self {
            Piece::Teapot => 1.575,
            Piece::Teacup => 1.5121,
            Piece::Teaspoon => -0.0315,
        }
    }

    /// Copies made of patch `p`: four rotations of the first six patches of the
    /// teapot and the teacup, two reflections of the others, one of each spoon patch.
    fn copies(self, p: usize) -> usize {
        match self {
            Piece::Teaspoon => 1,
            _ if p < 6 => 4,
            _ => 2,
        }
    }

    /// The teapot's lid top (patch 3) and bottom centre (patch 5) have degenerate
    /// first rows whose normals freeglut replaces by +y and -y.
    fn normal_fix(self, p: usize) -> Option<f32> {
        match (self, p) {
            (Piece::Teapot, 3) => Some(1.0),
            (Piece::Teapot, 5) => Some(-1.0),
            _ => None,
        }
    }

    fn index(self, wire_mode: bool) -> usize {
        self as usize * 2 + usize::from(wire_mode)
    }
}

/// The size each teaset shape (solid and wire apart) was first drawn with on a `Gl`,
/// and the normals freeglut computed from it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TeasetNormals {
    first: [Option<(f32, Vec<f32>)>; 6],
}

/// The Bernstein polynomials of degree 3 and their derivatives at `n` points
/// `s / (n - 1)` (freeglut's `bernstein3`, `pregenBernstein`).
fn bernstein(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut b0 = vec![[0.0f32; 4]; n];
    let mut b1 = vec![[0.0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        let invx = 1.0 - x;
        let (ii, xx) = (invx * invx, x * x);
        b0[s] = [invx * ii, 3.0 * x * ii, 3.0 * xx * invx, x * xx];
        b1[s] = [
            -3.0 * ii,
            3.0 * ii - 6.0 * x * invx,
            6.0 * x * invx - 3.0 * xx,
            3.0 * xx,
        ];
    }
    (b0, b1)
}

/// Fills the copies of the first `n·n` points of `vals` (`nvals` floats): three
/// rotations about y (`copies == 4`) or a reflection across z = 0 with the rows
/// reversed to keep the winding (`copies == 2`).
fn rotate_or_reflect(copies: usize, nvals: usize, n: usize, vals: &mut [f32]) {
    if copies == 4 {
        for o in (0..nvals).step_by(3) {
            let [x, y, z] = [vals[o], vals[o + 1], vals[o + 2]];
            vals[nvals + o..nvals + o + 3].copy_from_slice(&[z, y, -x]);
            vals[2 * nvals + o..2 * nvals + o + 3].copy_from_slice(&[-x, y, -z]);
            vals[3 * nvals + o..3 * nvals + o + 3].copy_from_slice(&[-z, y, x]);
        }
    } else if copies == 2 {
        for u in 0..n {
            let from = (n - u - 1) * n * 3;
            let to = nvals + u * n * 3;
            for i in (0..n * 3).step_by(3) {
                vals[to + i] = vals[from + i];
                vals[to + i + 1] = vals[from + i + 1];
                vals[to + i + 2] = -vals[from + i + 2];
            }
        }
    }
}

/// One patch's points (and, with `norms`, normals) on the n×n grid, then its copies;
/// returns the number of floats written (`evalBezierWithNorm`, `evalBezier`).
fn eval_patch(
    cp: &[[[f32; 3]; 4]; 4],
    bern: &(Vec<[f32; 4]>, Vec<[f32; 4]>),
    copies: usize,
    normal_fix: Option<f32>,
    verts: &mut [f32],
    mut norms: Option<&mut [f32]>,
) -> usize {
    let (b0, b1) = bern;
    let n = b0.len();
    let nvals = n * n * 3;
    let mut o = 0;
    for u in 0..n {
        for v in 0..n {
            let mut tan1 = [0.0f32; 3];
            let mut tan2 = [0.0f32; 3];
            for i in 0..4 {
                let mut vert0 = [0.0f32; 3];
                let mut vert1 = [0.0f32; 3];
                for j in 0..4 {
                    for c in 0..3 {
                        vert0[c] += b0[v][j] * cp[i][j][c];
                        vert1[c] += b1[v][j] * cp[i][j][c];
                    }
                }
                for c in 0..3 {
                    verts[o + c] += b0[u][i] * vert0[c];
                    tan1[c] += b0[u][i] * vert1[c];
                    tan2[c] += b1[u][i] * vert0[c];
                }
            }
            if let Some(norms) = norms.as_deref_mut() {
                let nx = tan1[1] * tan2[2] - tan1[2] * tan2[1];
                let ny = tan1[2] * tan2[0] - tan1[0] * tan2[2];
                let nz = tan1[0] * tan2[1] - tan1[1] * tan2[0];
                let len = f64::from(nx * nx + ny * ny + nz * nz).sqrt() as f32;
                norms[o..o + 3].copy_from_slice(&[nx / len, ny / len, nz / len]);
            }
            o += 3;
        }
    }
    if let Some(norms) = norms {
        if let Some(y) = normal_fix {
            for o in (0..n * 3).step_by(3) {
                norms[o..o + 3].copy_from_slice(&[0.0, y, 0.0]);
            }
        }
        rotate_or_reflect(copies, nvals, n, norms);
    }
    rotate_or_reflect(copies, nvals, n, verts);
    nvals * copies
}

/// The shape's vertices at `scale`, and its normals when `with_normals`.
fn evaluate(piece: Piece, scale: f32, n: usize, with_normals: bool) -> (Vec<f32>, Vec<f32>) {
    let bern = bernstein(n);
    let patches = piece.patches();
    let total: usize = (0..patches.len()).map(|p| piece.copies(p)).sum::<usize>() * n * n * 3;
    let mut verts = vec![0.0f32; total];
    let mut norms = vec![0.0f32; if with_normals { total } else { 0 }];
    let pts = piece.points();
    let mut o = 0;
    for (p, patch) in patches.iter().enumerate() {
        // freeglut folds the original's 270° turn about x, scale by size/2 and shift
        // along z into the control points.
        let cp: [[[f32; 3]; 4]; 4] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let c = pts[usize::from(patch[i * 4 + j])];
                [
                    c[0] * scale / 2.0,
                    (c[2] - piece.z_offset()) * scale / 2.0,
                    -c[1] * scale / 2.0,
                ]
            })
        });
        let norm_out = with_normals.then(|| &mut norms[o..]);
        o += eval_patch(
            &cp,
            &bern,
            piece.copies(p),
            piece.normal_fix(p),
            &mut verts[o..],
            norm_out,
        );
    }
    (verts, norms)
}

/// `fghTeaset`: the shape at `scale`, with the normals of its first call on this `Gl`.
pub(super) fn teaset(
    piece: Piece,
    scale: f32,
    wire_mode: bool,
    cache: &mut TeasetNormals,
) -> Geometry {
    let n = if wire_mode {
        WIRE_SUBDIVISIONS
    } else {
        SOLID_SUBDIVISIONS
    };
    let slot = &mut cache.first[piece.index(wire_mode)];
    let (verts, norms) = match slot {
        Some((_, norms)) => (evaluate(piece, scale, n, false).0, norms.clone()),
        None => {
            let (v, norms) = evaluate(piece, scale, n, true);
            *slot = Some((scale, norms.clone()));
            (v, norms)
        }
    };
    let n_patches = verts.len() / (n * n * 3);
    if wire_mode {
        // Lines along u (constant v) for every patch, then along v.
        let mut idx = Vec::with_capacity(n_patches * n * n * 2);
        for p in 0..n_patches {
            for c in 0..n {
                idx.extend((0..n).map(|r| (n * n * p + r * n + c) as u16));
            }
        }
        for p in 0..n_patches {
            idx.extend((0..n * n).map(|k| (n * n * p + k) as u16));
        }
        return wire(
            verts,
            norms,
            Some(&idx),
            n_patches * n * 2,
            n,
            GL_LINE_STRIP,
            None,
        );
    }
    let mut tex = Vec::with_capacity(n_patches * n * n * 2);
    for _ in 0..n_patches {
        for r in 0..n {
            let u = r as f32 / (n as f32 - 1.0);
            for c in 0..n {
                tex.extend([u, c as f32 / (n as f32 - 1.0)]);
            }
        }
    }
    let mut idx = Vec::with_capacity(n_patches * (n - 1) * (n - 1) * 6);
    for p in 0..n_patches {
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let row1 = (n * n * p + r * n + c) as u16;
                let row2 = row1 + n as u16;
                idx.extend([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]);
            }
        }
    }
    let per = idx.len();
    solid(verts, norms, Some(tex), Some(&idx), 1, per)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn teaset_sizes_follow_the_patch_counts() {
        let mut cache = TeasetNormals::default();
        let g = teaset(Piece::Teapot, 1.0, false, &mut cache);
        assert_eq!(g.vertices.len(), 32 * 64 * 3);
        assert_eq!(g.tex_coords.as_ref().map(Vec::len), Some(32 * 64 * 2));
        let g = teaset(Piece::Teacup, 1.0, true, &mut cache);
        assert_eq!(g.vertices.len(), 26 * 100 * 3);
        assert_eq!(g.draws.len(), 26 * 20);
        let g = teaset(Piece::Teaspoon, 1.0, false, &mut cache);
        assert_eq!(g.vertices.len(), 16 * 64 * 3);
    }

    #[test]
    fn normals_keep_the_first_size() {
        let mut cache = TeasetNormals::default();
        let first = teaset(Piece::Teapot, 0.3, false, &mut cache);
        let second = teaset(Piece::Teapot, 1.7, false, &mut cache);
        assert_eq!(first.normals, second.normals);
        assert_ne!(first.vertices, second.vertices);
        let fresh = teaset(Piece::Teapot, 1.7, false, &mut TeasetNormals::default());
        assert_eq!(fresh.vertices, second.vertices);
        // The lid's first row points straight up.
        let lid = 3 * 4 * 64 * 3;
        assert_eq!(&first.normals[lid..lid + 3], &[0.0, 1.0, 0.0]);
    }
}
