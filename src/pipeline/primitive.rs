//! Primitive assembly (GL 1.5 section 2.6.1): the ten `glBegin` modes broken into
//! points, lines and triangles, with the provoking vertex of Table 2.12 and polygon
//! edge flags for `GL_LINE`/`GL_POINT` polygon modes.
//!
//! Where GL leaves a choice, Mesa llvmpipe's is followed (measured, see
//! `shared/spec/mesa-notes.md`): `GL_POLYGON` is a fan from v0 with v0 provoking
//! (Table 2.12 lets the polygon's provoking vertex be any vertex). Section 2.6.1 leaves
//! the split of a quad to the implementation: llvmpipe draws a quad along its p0–p2
//! diagonal when the primitive goes straight to its rasterizer, and along p1–p3 when
//! Mesa's draw module runs its primitive pipeline for it — when any vertex of the
//! primitive needs clipping, or for unfilled polygon modes, point/line polygon offset
//! and two-sided lighting (`draw_need_pipeline`). minigl chooses the same way
//! ([`QuadSplit`]); quad strips take p0–p2 on both paths.

use crate::gl::*;

/// A triangle of the assembled primitive: vertex indices, the provoking vertex, and
/// which of the edges (v0v1, v1v2, v2v0) are boundary edges of the original polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tri {
    /// Vertex indices in the order given (winding preserved).
    pub v: [usize; 3],
    /// Index of the provoking vertex (flat shading).
    pub provoking: usize,
    /// Boundary edge flags: edge i joins `v[i]` and `v[(i + 1) % 3]`.
    pub edges: [bool; 3],
}

/// Assembled primitives of one `glBegin`/`glEnd`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Assembled {
    /// Points: vertex indices.
    pub points: Vec<usize>,
    /// Lines: (a, b), provoking vertex `b` except the closing edge of a loop.
    pub lines: Vec<(usize, usize, usize)>,
    /// Triangles.
    pub tris: Vec<Tri>,
}

/// Which diagonal a `GL_QUADS` quad p0 p1 p2 p3 is split along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadSplit {
    /// Triangles p0 p1 p2 and p0 p2 p3 (llvmpipe's rasterizer path).
    P0P2,
    /// Triangles p0 p1 p3 and p1 p2 p3 (Mesa's draw pipeline).
    P1P3,
}

/// A quad p0 p1 p2 p3 (polygon order) as two triangles, with `pv` provoking.
fn quad(out: &mut Vec<Tri>, p: [usize; 4], pv: usize, split: QuadSplit) {
    let (a, b) = match split {
        QuadSplit::P0P2 => (
            ([p[0], p[1], p[2]], [true, true, false]),
            ([p[0], p[2], p[3]], [false, true, true]),
        ),
        QuadSplit::P1P3 => (
            ([p[0], p[1], p[3]], [true, false, true]),
            ([p[1], p[2], p[3]], [true, true, false]),
        ),
    };
    for (v, edges) in [a, b] {
        out.push(Tri {
            v,
            provoking: pv,
            edges,
        });
    }
}

impl super::DrawState {
    /// The quad split Mesa llvmpipe uses for a `GL_QUADS` primitive of `verts` in this state.
    pub fn quad_split(&self, mode: GLenum, verts: &[super::vertex::Vertex]) -> QuadSplit {
        if mode != GL_QUADS {
            // Only `GL_QUADS` splits by this choice.
            return QuadSplit::P0P2;
        }
        let unfilled = self.fill != [super::FillMode::Fill; 2];
        // llvmpipe hands the whole rasterizer state to the draw module when it needs the
        // draw pipeline for anything (lp_state_rasterizer.c); fill offset then sends
        // triangles through the pipeline too.
        let llvmpipe_pipeline = unfilled
            || self.point_smooth
            || self.line_smooth
            || self.line_stipple.is_some()
            || self.polygon_stipple.is_some();
        let pipeline = unfilled
            || self.offset[1].is_some()
            || self.offset[2].is_some()
            || self.two_side
            || self.polygon_stipple.is_some()
            || (llvmpipe_pipeline && self.offset[0].is_some());
        if pipeline || verts.iter().any(|v| self.planes.outcode(v) != 0) {
            QuadSplit::P1P3
        } else {
            QuadSplit::P0P2
        }
    }
}

/// Breaks `n` vertices of primitive `mode` into points, lines or triangles, quads split
/// as `split` says. Incomplete trailing primitives are dropped (GL 1.5 section 2.6.1).
pub fn assemble(mode: GLenum, n: usize, split: QuadSplit) -> Assembled {
    let mut a = Assembled::default();
    match mode {
        GL_POINTS => a.points = (0..n).collect(),
        GL_LINES => a.lines = (0..n / 2).map(|i| (2 * i, 2 * i + 1, 2 * i + 1)).collect(),
        GL_LINE_STRIP | GL_LINE_LOOP if n >= 2 => {
            a.lines = (0..n - 1).map(|i| (i, i + 1, i + 1)).collect();
            if mode == GL_LINE_LOOP {
                a.lines.push((n - 1, 0, 0));
            }
        }
        GL_TRIANGLES => {
            for i in 0..n / 3 {
                let b = 3 * i;
                a.tris.push(Tri {
                    v: [b, b + 1, b + 2],
                    provoking: b + 2,
                    edges: [true; 3],
                });
            }
        }
        GL_TRIANGLE_STRIP => {
            for i in 0..n.saturating_sub(2) {
                // Every other triangle is reversed so all keep the strip's winding.
                let v = if i % 2 == 0 {
                    [i, i + 1, i + 2]
                } else {
                    [i + 1, i, i + 2]
                };
                a.tris.push(Tri {
                    v,
                    provoking: i + 2,
                    edges: [true; 3],
                });
            }
        }
        GL_TRIANGLE_FAN => {
            for i in 1..n.saturating_sub(1) {
                a.tris.push(Tri {
                    v: [0, i, i + 1],
                    provoking: i + 1,
                    edges: [true; 3],
                });
            }
        }
        GL_QUADS => {
            for q in 0..n / 4 {
                let b = 4 * q;
                quad(&mut a.tris, [b, b + 1, b + 2, b + 3], b + 3, split);
            }
        }
        GL_QUAD_STRIP => {
            for q in 0..n.saturating_sub(2) / 2 {
                let b = 2 * q;
                quad(
                    &mut a.tris,
                    [b, b + 1, b + 3, b + 2],
                    b + 3,
                    QuadSplit::P0P2,
                );
            }
        }
        GL_POLYGON if n >= 3 => {
            for i in 1..n - 1 {
                a.tris.push(Tri {
                    v: [0, i, i + 1],
                    provoking: 0,
                    edges: [i == 1, true, i == n - 2],
                });
            }
        }
        _ => {}
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn provoking_vertices_follow_mesa() {
        let t = assemble(GL_TRIANGLES, 7, QuadSplit::P0P2);
        assert_eq!(
            t.tris.iter().map(|t| t.provoking).collect::<Vec<_>>(),
            [2, 5]
        );
        let s = assemble(GL_TRIANGLE_STRIP, 5, QuadSplit::P0P2);
        assert_eq!(
            s.tris.iter().map(|t| t.provoking).collect::<Vec<_>>(),
            [2, 3, 4]
        );
        let f = assemble(GL_TRIANGLE_FAN, 5, QuadSplit::P0P2);
        assert_eq!(
            f.tris.iter().map(|t| t.provoking).collect::<Vec<_>>(),
            [2, 3, 4]
        );
        let q = assemble(GL_QUADS, 8, QuadSplit::P0P2);
        assert_eq!(
            q.tris.iter().map(|t| t.provoking).collect::<Vec<_>>(),
            [3, 3, 7, 7]
        );
        let qs = assemble(GL_QUAD_STRIP, 6, QuadSplit::P0P2);
        assert_eq!(
            qs.tris.iter().map(|t| t.provoking).collect::<Vec<_>>(),
            [3, 3, 5, 5]
        );
        let p = assemble(GL_POLYGON, 5, QuadSplit::P0P2);
        assert!(p.tris.iter().all(|t| t.provoking == 0));
        assert_eq!(
            assemble(GL_LINE_LOOP, 3, QuadSplit::P0P2).lines,
            vec![(0, 1, 1), (1, 2, 2), (2, 0, 0)]
        );
    }

    #[test]
    fn polygon_edge_flags_mark_only_the_boundary() {
        let p = assemble(GL_POLYGON, 5, QuadSplit::P0P2);
        let boundary: usize = p
            .tris
            .iter()
            .map(|t| t.edges.iter().filter(|e| **e).count())
            .sum();
        assert_eq!(boundary, 5);
        let q = assemble(GL_QUADS, 4, QuadSplit::P0P2);
        assert_eq!(q.tris[0].v, [0, 1, 2]);
        assert_eq!(q.tris[1].v, [0, 2, 3]);
        let q = assemble(GL_QUADS, 4, QuadSplit::P1P3);
        assert_eq!(q.tris[0].v, [0, 1, 3]);
        assert_eq!(q.tris[1].v, [1, 2, 3]);
        let boundary: usize = q
            .tris
            .iter()
            .map(|t| t.edges.iter().filter(|e| **e).count())
            .sum();
        assert_eq!(boundary, 4);
        assert!(q.tris.iter().all(|t| t.provoking == 3));
    }

    #[test]
    fn strips_keep_winding_and_incomplete_primitives_drop() {
        let s = assemble(GL_TRIANGLE_STRIP, 4, QuadSplit::P0P2);
        assert_eq!(s.tris[1].v, [2, 1, 3]);
        assert!(assemble(GL_TRIANGLES, 2, QuadSplit::P0P2).tris.is_empty());
        assert!(assemble(GL_QUADS, 7, QuadSplit::P0P2).tris.len() == 2);
        assert!(assemble(GL_POLYGON, 2, QuadSplit::P0P2).tris.is_empty());
        assert!(assemble(GL_LINES, 1, QuadSplit::P0P2).lines.is_empty());
    }
}
