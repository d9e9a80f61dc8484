//! Primitive assembly (GL 1.5 section 2.6.1): the ten `glBegin` modes broken into
//! points, lines and triangles, with the provoking vertex of Table 2.12 and polygon
//! edge flags for `GL_LINE`/`GL_POINT` polygon modes.
//!
//! Section 2.6.1 leaves the triangles of a quad and of a polygon to the implementation,
//! and Table 2.12 lets a polygon's provoking vertex be any vertex. minigl emits exactly
//! the triangles Mesa 22.3 llvmpipe rasterizes, with their vertices in the order
//! llvmpipe's triangle setup receives them (that order decides the rounding of the
//! attribute planes, see `setup::PlaneBasis`). Mesa's choice depends on the path a draw
//! takes ([`Path`]):
//!
//! - **Direct**: the draw module (`draw_pt_fetch_shade_pipeline_llvm.c`,
//!   `llvm_pipeline_generic`) emits the whole primitive to llvmpipe's vertex buffer
//!   (`lp_setup_vbuf.c`, `lp_setup_draw_arrays`), which splits it itself: `GL_QUADS`
//!   p0 p1 p2 + p0 p2 p3 when no fragment input is flat (it tries the pair as a
//!   rectangle, `rect()`, which without the linear rasterizer falls back to these two
//!   triangles), but p0 p1 p3 + p1 p2 p3 when one is (`uses_constant_interp`: flat
//!   shading of a colour that varies per vertex — lit, or given per vertex; a colour
//!   that is the same uniform for every vertex is folded into the fragment shader by
//!   Mesa's varying optimization, which leaves no flat input, measured);
//!   `GL_QUAD_STRIP` v0 v1 v3 + v2 v0 v3; `GL_POLYGON` v(i) v(i+1) v0.
//! - **Pipeline**: Mesa's primitive pipeline (clipping, unfilled modes, ...) decomposes
//!   the primitive first (`draw_decompose_tmp.h`, last-vertex convention): `GL_QUADS`
//!   p0 p1 p3 + p1 p2 p3, `GL_QUAD_STRIP` v2 v0 v3 + v0 v1 v3, `GL_POLYGON` as above.
//!
//! Triangles, strips and fans are the same on both paths. Indexed draws
//! (`lp_setup_draw_elements`, e.g. Mesa's display lists, which it compiles to indexed
//! draws) split `GL_QUADS` p0 p1 p3 + p1 p2 p3 whatever the shading.

use crate::gl::*;

/// A triangle of the assembled primitive: vertex indices, the provoking vertex, and
/// which of the edges (v0v1, v1v2, v2v0) are boundary edges of the original polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tri {
    /// Vertex indices in llvmpipe's order (winding preserved).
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

/// The way a draw reaches llvmpipe's triangle setup, which decides how quads, quad
/// strips and polygons are split (module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// Straight to llvmpipe's vertex buffer; `flat` when a fragment input is
    /// constant-interpolated (flat shading).
    Direct {
        /// Flat shading.
        flat: bool,
    },
    /// Through Mesa's primitive pipeline.
    Pipeline,
}

fn tri(out: &mut Vec<Tri>, v: [usize; 3], provoking: usize, edges: [bool; 3]) {
    out.push(Tri {
        v,
        provoking,
        edges,
    });
}

impl super::DrawState {
    /// Whether Mesa's draw module sends a draw of triangles in this state through its
    /// primitive pipeline whatever the vertices (`draw_need_pipeline` in
    /// `draw_pipe_validate.c` on the rasterizer state llvmpipe gives the draw module,
    /// `llvmpipe_create_rasterizer_state`): unfilled polygon modes (after the state
    /// tracker replaces a culled face's mode by the other face's,
    /// `st_update_rasterizer`) and polygon stipple. Two-sided lighting and polygon
    /// offset are llvmpipe's own unless something else already needs the pipeline
    /// (llvmpipe's `need_pipeline`: unfilled modes, smooth points or lines, line or
    /// polygon stipple), when the draw module does them and needs the pipeline for them.
    pub fn triangles_need_pipeline(&self) -> bool {
        self.unfilled()
            || self.polygon_stipple.is_some()
            || (self.draw_offsets() && (self.two_side || self.offset.iter().any(Option::is_some)))
    }

    /// The path a draw of `verts` as `mode` takes through Mesa (see [`Path`]): the
    /// pipeline when the state needs it or when any vertex of the draw lies outside a
    /// clip plane (`llvm_pipeline_generic` runs the pipeline for the whole draw once its
    /// clip test flags one vertex).
    pub fn path(&self, mode: GLenum, verts: &[super::vertex::Vertex]) -> Path {
        if !matches!(mode, GL_QUADS | GL_QUAD_STRIP) {
            // Only quads and quad strips are split differently on the two paths.
            return Path::Direct { flat: false };
        }
        // Only the vertices of complete primitives reach the clip test
        // (`draw_pt_trim_count`).
        let used = if mode == GL_QUADS {
            verts.len() / 4 * 4
        } else if verts.len() >= 4 {
            verts.len() / 2 * 2
        } else {
            0
        };
        let clipped = verts[..used].iter().any(|v| self.planes.outcode(v) != 0);
        if self.triangles_need_pipeline() || clipped {
            Path::Pipeline
        } else {
            Path::Direct {
                flat: self.flat_inputs,
            }
        }
    }
}

/// Breaks `n` vertices of primitive `mode` into points, lines or triangles, split as
/// Mesa splits them on `path`. Incomplete trailing primitives are dropped (GL 1.5
/// section 2.6.1).
pub fn assemble(mode: GLenum, n: usize, path: Path) -> Assembled {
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
                tri(&mut a.tris, [b, b + 1, b + 2], b + 2, [true; 3]);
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
                tri(&mut a.tris, v, i + 2, [true; 3]);
            }
        }
        GL_TRIANGLE_FAN => {
            for i in 1..n.saturating_sub(1) {
                tri(&mut a.tris, [0, i, i + 1], i + 1, [true; 3]);
            }
        }
        GL_QUADS => {
            for q in 0..n / 4 {
                let b = 4 * q;
                // The last vertex provokes (Table 2.12); the smooth direct split has no
                // flat input, so its first triangle's provoking vertex is never used.
                if path == (Path::Direct { flat: false }) {
                    tri(&mut a.tris, [b, b + 1, b + 2], b + 3, [true, true, false]);
                    tri(&mut a.tris, [b, b + 2, b + 3], b + 3, [false, true, true]);
                } else {
                    tri(&mut a.tris, [b, b + 1, b + 3], b + 3, [true, false, true]);
                    tri(
                        &mut a.tris,
                        [b + 1, b + 2, b + 3],
                        b + 3,
                        [true, true, false],
                    );
                }
            }
        }
        GL_QUAD_STRIP => {
            // Quad q is the polygon v(2q) v(2q+1) v(2q+3) v(2q+2), split along
            // v(2q)-v(2q+3) on both paths, its two triangles in the path's order.
            for q in 0..n.saturating_sub(2) / 2 {
                let b = 2 * q;
                let first = ([b, b + 1, b + 3], [true, true, false]);
                let second = ([b + 2, b, b + 3], [true, false, true]);
                let order = if path == Path::Pipeline {
                    [second, first]
                } else {
                    [first, second]
                };
                for (v, edges) in order {
                    tri(&mut a.tris, v, b + 3, edges);
                }
            }
        }
        GL_POLYGON if n >= 3 => {
            // A fan around v0, each triangle v(i) v(i+1) v0 with v0 provoking last.
            for i in 1..n - 1 {
                tri(&mut a.tris, [i, i + 1, 0], 0, [true, i == n - 2, i == 1]);
            }
        }
        _ => {}
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMOOTH: Path = Path::Direct { flat: false };
    const FLAT: Path = Path::Direct { flat: true };

    fn provoking(a: &Assembled) -> Vec<usize> {
        a.tris.iter().map(|t| t.provoking).collect()
    }

    #[test]
    fn provoking_vertices_follow_mesa() {
        assert_eq!(provoking(&assemble(GL_TRIANGLES, 7, SMOOTH)), [2, 5]);
        assert_eq!(
            provoking(&assemble(GL_TRIANGLE_STRIP, 5, SMOOTH)),
            [2, 3, 4]
        );
        assert_eq!(provoking(&assemble(GL_TRIANGLE_FAN, 5, SMOOTH)), [2, 3, 4]);
        for path in [SMOOTH, FLAT, Path::Pipeline] {
            assert_eq!(provoking(&assemble(GL_QUADS, 8, path)), [3, 3, 7, 7]);
            assert_eq!(provoking(&assemble(GL_QUAD_STRIP, 6, path)), [3, 3, 5, 5]);
        }
        // Flat shading takes the provoking vertex from the last vertex of each
        // triangle as llvmpipe receives it (`lp_setup_tri.c`, last-vertex convention).
        for path in [FLAT, Path::Pipeline] {
            for t in assemble(GL_QUADS, 8, path).tris {
                assert_eq!(t.v[2], t.provoking);
            }
        }
        let p = assemble(GL_POLYGON, 5, SMOOTH);
        assert!(p.tris.iter().all(|t| t.provoking == 0 && t.v[2] == 0));
        assert_eq!(
            assemble(GL_LINE_LOOP, 3, SMOOTH).lines,
            vec![(0, 1, 1), (1, 2, 2), (2, 0, 0)]
        );
    }

    #[test]
    fn quads_split_as_mesa_on_each_path() {
        let q = assemble(GL_QUADS, 4, SMOOTH);
        assert_eq!(q.tris[0].v, [0, 1, 2]);
        assert_eq!(q.tris[1].v, [0, 2, 3]);
        for path in [FLAT, Path::Pipeline] {
            let q = assemble(GL_QUADS, 4, path);
            assert_eq!(q.tris[0].v, [0, 1, 3]);
            assert_eq!(q.tris[1].v, [1, 2, 3]);
        }
        let s = assemble(GL_QUAD_STRIP, 4, SMOOTH);
        assert_eq!((s.tris[0].v, s.tris[1].v), ([0, 1, 3], [2, 0, 3]));
        let s = assemble(GL_QUAD_STRIP, 4, Path::Pipeline);
        assert_eq!((s.tris[0].v, s.tris[1].v), ([2, 0, 3], [0, 1, 3]));
    }

    #[test]
    fn polygon_edge_flags_mark_only_the_boundary() {
        let boundary = |a: &Assembled| -> Vec<(usize, usize)> {
            let mut e: Vec<_> = a
                .tris
                .iter()
                .flat_map(|t| {
                    (0..3)
                        .filter(|&i| t.edges[i])
                        .map(|i| {
                            let (a, b) = (t.v[i], t.v[(i + 1) % 3]);
                            (a.min(b), a.max(b))
                        })
                        .collect::<Vec<_>>()
                })
                .collect();
            e.sort();
            e
        };
        assert_eq!(
            boundary(&assemble(GL_POLYGON, 5, SMOOTH)),
            [(0, 1), (0, 4), (1, 2), (2, 3), (3, 4)]
        );
        for path in [SMOOTH, FLAT, Path::Pipeline] {
            assert_eq!(
                boundary(&assemble(GL_QUADS, 4, path)),
                [(0, 1), (0, 3), (1, 2), (2, 3)]
            );
            // The quad strip's quad is v0 v1 v3 v2.
            assert_eq!(
                boundary(&assemble(GL_QUAD_STRIP, 4, path)),
                [(0, 1), (0, 2), (1, 3), (2, 3)]
            );
        }
    }

    #[test]
    fn strips_keep_winding_and_incomplete_primitives_drop() {
        let s = assemble(GL_TRIANGLE_STRIP, 4, SMOOTH);
        assert_eq!(s.tris[1].v, [2, 1, 3]);
        assert!(assemble(GL_TRIANGLES, 2, SMOOTH).tris.is_empty());
        assert!(assemble(GL_QUADS, 7, SMOOTH).tris.len() == 2);
        assert!(assemble(GL_POLYGON, 2, SMOOTH).tris.is_empty());
        assert!(assemble(GL_LINES, 1, SMOOTH).lines.is_empty());
    }
}
