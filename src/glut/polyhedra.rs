//! freeglut 3.4's polyhedra (`fg_geometry.c`): the five platonic solids, the rhombic
//! dodecahedron and the Sierpiński sponge. Every face gets its own copies of its
//! vertices with the face's normal; triangular faces are drawn with
//! `glDrawArrays`, square and pentagonal ones split into triangles through an index
//! array. Wire shapes draw each face as a `GL_LINE_LOOP`.

use super::geometry::{solid, wire, Geometry};
use super::polyhedra_data::*;
use super::GlutError;
use crate::gl::*;

/// A quad as two triangles, a pentagon as three (freeglut's `vert4Decomp`,
/// `vert5Decomp`), keeping the winding.
const QUAD_SPLIT: [u8; 6] = [0, 1, 2, 0, 2, 3];
const PENTAGON_SPLIT: [u8; 9] = [0, 1, 2, 0, 2, 4, 4, 2, 3];

/// A solid with `E` vertices a face.
pub(super) struct Polyhedron<const E: usize> {
    vertices: &'static [[f32; 3]],
    normals: &'static [[f32; 3]],
    faces: &'static [[u8; E]],
}

/// The tetrahedron (circumradius 1).
pub(super) const TETRAHEDRON: Polyhedron<3> = Polyhedron {
    vertices: &TETRAHEDRON_VERTICES,
    normals: &TETRAHEDRON_NORMALS,
    faces: &TETRAHEDRON_FACES,
};
/// The octahedron (circumradius 1).
pub(super) const OCTAHEDRON: Polyhedron<3> = Polyhedron {
    vertices: &OCTAHEDRON_VERTICES,
    normals: &OCTAHEDRON_NORMALS,
    faces: &OCTAHEDRON_FACES,
};
/// The icosahedron (circumradius 1).
pub(super) const ICOSAHEDRON: Polyhedron<3> = Polyhedron {
    vertices: &ICOSAHEDRON_VERTICES,
    normals: &ICOSAHEDRON_NORMALS,
    faces: &ICOSAHEDRON_FACES,
};
/// The cube (edge 1).
pub(super) const CUBE: Polyhedron<4> = Polyhedron {
    vertices: &CUBE_VERTICES,
    normals: &CUBE_NORMALS,
    faces: &CUBE_FACES,
};
/// The rhombic dodecahedron.
pub(super) const RHOMBIC_DODECAHEDRON: Polyhedron<4> = Polyhedron {
    vertices: &RHOMBIC_DODECAHEDRON_VERTICES,
    normals: &RHOMBIC_DODECAHEDRON_NORMALS,
    faces: &RHOMBIC_DODECAHEDRON_FACES,
};
/// The dodecahedron (circumradius √3).
pub(super) const DODECAHEDRON: Polyhedron<5> = Polyhedron {
    vertices: &DODECAHEDRON_VERTICES,
    normals: &DODECAHEDRON_NORMALS,
    faces: &DODECAHEDRON_FACES,
};

impl<const E: usize> Polyhedron<E> {
    /// `fghGenerateGeometryWithIndexArray`: every face's vertices with its normal, and
    /// (for squares and pentagons) the triangles' indices into them.
    fn arrays(&self) -> (Vec<f32>, Vec<f32>, Vec<u16>) {
        let split: &[u8] = match E {
            4 => &QUAD_SPLIT,
            5 => &PENTAGON_SPLIT,
            _ => &[],
        };
        let mut v = Vec::with_capacity(self.faces.len() * E * 3);
        let mut n = Vec::with_capacity(v.capacity());
        let mut idx = Vec::new();
        for (i, face) in self.faces.iter().enumerate() {
            for &k in face {
                v.extend_from_slice(&self.vertices[usize::from(k)]);
                n.extend_from_slice(&self.normals[i]);
            }
            idx.extend(split.iter().map(|&s| (i * E) as u16 + u16::from(s)));
        }
        (v, n, idx)
    }

    /// The shape drawn solid or wire, its vertices scaled by `scale` when it is not 1
    /// (only the cube is scaled, by `glutSolidCube`'s size).
    pub(super) fn geometry(&self, scale: f32, wire_mode: bool) -> Geometry {
        let (mut v, n, idx) = self.arrays();
        if scale != 1.0 {
            for c in &mut v {
                *c *= scale;
            }
        }
        let count = self.faces.len() * E;
        if wire_mode {
            wire(v, n, None, self.faces.len(), E, GL_LINE_LOOP, None)
        } else if E == 3 {
            solid(v, n, None, None, 1, count)
        } else {
            let per = idx.len();
            solid(v, n, None, Some(&idx), 1, per)
        }
    }
}

/// freeglut's `ipow` on `int` and `unsigned`: `x^y` wrapping as C's arithmetic does
/// (4^16 and up are 0).
fn ipow(x: i32, y: u32) -> u32 {
    match y {
        0 => 1,
        1 => x as u32,
        _ => (if y % 2 == 1 { x as u32 } else { 1 }).wrapping_mul(ipow(x.wrapping_mul(x), y / 2)),
    }
}

/// `fghSierpinskiSpongeGenerate`: at level 0 the tetrahedron scaled by `scale` and
/// moved by `offset` (the float offset plus the float product); at level n four
/// sponges of level n - 1 at half the scale, centred on the tetrahedron's corners
/// (offsets summed in double).
fn sponge(levels: u32, offset: [f64; 3], scale: f32, v: &mut [f32], n: &mut [f32]) {
    if levels == 0 {
        for (i, face) in TETRAHEDRON_FACES.iter().enumerate() {
            for (j, &k) in face.iter().enumerate() {
                let out = i * 9 + j * 3;
                for c in 0..3 {
                    v[out + c] = offset[c] as f32 + scale * TETRAHEDRON_VERTICES[usize::from(k)][c];
                    n[out + c] = TETRAHEDRON_NORMALS[i][c];
                }
            }
        }
        return;
    }
    let stride = ipow(4, levels - 1) as usize * 36;
    let scale = (f64::from(scale) / 2.0) as f32;
    for i in 0..4 {
        let local: [f64; 3] =
            std::array::from_fn(|c| offset[c] + f64::from(scale * TETRAHEDRON_VERTICES[i][c]));
        let (vs, ns) = (&mut v[i * stride..], &mut n[i * stride..]);
        sponge(levels - 1, local, scale, vs, ns);
    }
}

/// The sponge's vertex count: 12 for each of 4^levels tetrahedra; `None` for a
/// negative level, and from level 16 on, where freeglut's `ipow` wraps to 0.
pub(super) fn sponge_size(levels: i32) -> Result<Option<usize>, GlutError> {
    let tetrahedra = if levels < 0 {
        0
    } else {
        ipow(4, levels as u32)
    };
    if tetrahedra == 0 {
        return Ok(None);
    }
    super::vertex_count("levels", levels, |_| i64::from(tetrahedra) * 12).map(Some)
}

/// `fghSierpinskiSponge`.
pub(super) fn sierpinski_sponge(
    levels: i32,
    offset: [f64; 3],
    scale: f32,
    wire_mode: bool,
) -> Result<Option<Geometry>, GlutError> {
    let Some(n_vert) = sponge_size(levels)? else {
        return Ok(None);
    };
    let mut v = vec![0.0f32; n_vert * 3];
    let mut n = vec![0.0f32; n_vert * 3];
    sponge(levels as u32, offset, scale, &mut v, &mut n);
    Ok(Some(if wire_mode {
        wire(v, n, None, n_vert / 3, 3, GL_LINE_LOOP, None)
    } else {
        solid(v, n, None, None, 1, 0)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glut::geometry::Draw;

    #[test]
    fn faces_split_and_draw_as_freeglut() {
        let g = CUBE.geometry(1.0, false);
        assert_eq!(g.vertices.len(), 24 * 3);
        match &g.draws[..] {
            [Draw::Elements { mode, indices }] => {
                assert_eq!(*mode, GL_TRIANGLES);
                assert_eq!(indices.len(), 36);
                assert_eq!(&indices[6..12], &[4, 5, 6, 4, 6, 7]);
            }
            d => panic!("{d:?}"),
        }
        let g = DODECAHEDRON.geometry(1.0, false);
        assert!(matches!(&g.draws[..], [Draw::Elements { indices, .. }] if indices.len() == 108));
        let g = ICOSAHEDRON.geometry(1.0, true);
        assert_eq!(g.draws.len(), 20);
        let g = CUBE.geometry(2.0, false);
        assert_eq!(&g.vertices[..3], &[1.0, 1.0, 1.0]);
    }

    #[test]
    fn sponge_levels_and_wrapping() {
        assert_eq!(ipow(4, 3), 64);
        assert_eq!(ipow(4, 15), 1 << 30);
        assert_eq!(ipow(4, 16), 0);
        assert_eq!(ipow(4, 17), 0);
        assert_eq!(sierpinski_sponge(-1, [0.0; 3], 1.0, false), Ok(None));
        assert_eq!(sierpinski_sponge(16, [0.0; 3], 1.0, false), Ok(None));
        let g = sierpinski_sponge(2, [0.5, 0.0, 0.0], 1.0, true)
            .unwrap()
            .unwrap();
        assert_eq!(g.vertices.len(), 16 * 12 * 3);
        assert_eq!(g.draws.len(), 64);
        assert!(sierpinski_sponge(12, [0.0; 3], 1.0, false).is_err());
    }
}
