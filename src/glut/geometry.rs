//! What a freeglut shape hands to its draw routine, and those routines: freeglut 3.4
//! draws every shape from client arrays, `fghDrawGeometrySolid11` and
//! `fghDrawGeometryWire11` when no shader program is in use (the fixed-function
//! path, which is minigl's). [`Geometry`] is the arrays and draw calls; [`issue`]
//! sends them as those routines do.

use crate::gl::*;

/// One draw call of a shape.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Draw {
    /// `glDrawArrays(mode, first, count)`.
    Arrays {
        mode: GLenum,
        first: i32,
        count: i32,
    },
    /// `glDrawElements(mode, indices.len(), GL_UNSIGNED_SHORT, indices)`.
    Elements { mode: GLenum, indices: Vec<u16> },
}

/// The client arrays of one shape and the draws that read them.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Geometry {
    /// x, y, z per vertex.
    pub vertices: Vec<f32>,
    /// x, y, z per vertex.
    pub normals: Vec<f32>,
    /// s, t per vertex (the solid teaset only).
    pub tex_coords: Option<Vec<f32>>,
    /// The draw calls, in order.
    pub draws: Vec<Draw>,
}

/// `count` indices of `idx` from part `part` of `per_part` each.
fn part(idx: &[u16], part: usize, per_part: usize) -> Vec<u16> {
    idx[part * per_part..(part + 1) * per_part].to_vec()
}

/// `fghDrawGeometryWire11`: without indices, one `glDrawArrays(mode, i·n, n)` per
/// part; with them, one `glDrawElements` per part; then the second index set's
/// parts as `GL_LINE_LOOP`s.
#[allow(clippy::too_many_arguments)]
pub(crate) fn wire(
    vertices: Vec<f32>,
    normals: Vec<f32>,
    indices: Option<&[u16]>,
    parts: usize,
    per_part: usize,
    mode: GLenum,
    second: Option<(&[u16], usize, usize)>,
) -> Geometry {
    let mut draws = Vec::new();
    for i in 0..parts {
        draws.push(match indices {
            None => Draw::Arrays {
                mode,
                first: (i * per_part) as i32,
                count: per_part as i32,
            },
            Some(idx) => Draw::Elements {
                mode,
                indices: part(idx, i, per_part),
            },
        });
    }
    if let Some((idx, parts2, per2)) = second {
        for i in 0..parts2 {
            draws.push(Draw::Elements {
                mode: GL_LINE_LOOP,
                indices: part(idx, i, per2),
            });
        }
    }
    Geometry {
        vertices,
        normals,
        tex_coords: None,
        draws,
    }
}

/// `fghDrawGeometrySolid11`: without indices one `glDrawArrays(GL_TRIANGLES)` of
/// every vertex; with more than one part a `GL_TRIANGLE_STRIP` per part; else one
/// `glDrawElements(GL_TRIANGLES)`.
pub(crate) fn solid(
    vertices: Vec<f32>,
    normals: Vec<f32>,
    tex_coords: Option<Vec<f32>>,
    indices: Option<&[u16]>,
    parts: usize,
    per_part: usize,
) -> Geometry {
    let draws = match indices {
        None => vec![Draw::Arrays {
            mode: GL_TRIANGLES,
            first: 0,
            count: (vertices.len() / 3) as i32,
        }],
        Some(idx) if parts > 1 => (0..parts)
            .map(|i| Draw::Elements {
                mode: GL_TRIANGLE_STRIP,
                indices: part(idx, i, per_part),
            })
            .collect(),
        Some(idx) => vec![Draw::Elements {
            mode: GL_TRIANGLES,
            indices: idx[..per_part].to_vec(),
        }],
    };
    Geometry {
        vertices,
        normals,
        tex_coords,
        draws,
    }
}

/// `fghCircleTable`: sines and cosines of `|n|` + 1 samples around a circle (half a
/// circle when `half`), the angle step `(1 or 2)·π / n` in single precision and each
/// sample `sin(step · i)` in double; the last sample repeats the first (or is
/// exactly (0, -1) for a half circle). A negative `n` walks the circle backwards.
pub(crate) fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turn = if half { 1.0f32 } else { 2.0 };
    let angle = turn * std::f64::consts::PI as f32 / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![0.0f32; size + 1];
    cos[0] = 1.0;
    for i in 1..size {
        let a = f64::from(angle * i as f32);
        sin[i] = a.sin() as f32;
        cos[i] = a.cos() as f32;
    }
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_tables_close_and_turn() {
        let (s, c) = circle_table(4, false);
        assert_eq!((s.len(), s[4], c[4]), (5, 0.0, 1.0));
        assert!((s[1] - 1.0).abs() < 1e-7 && c[1].abs() < 1e-7);
        let (s, _) = circle_table(-4, false);
        assert!((s[1] + 1.0).abs() < 1e-7);
        let (s, c) = circle_table(3, true);
        assert_eq!((s[3], c[3]), (0.0, -1.0));
        let (s, c) = circle_table(0, false);
        assert_eq!((s, c), (vec![0.0], vec![1.0]));
    }

    #[test]
    fn draw_routines_split_parts_as_freeglut() {
        let idx: Vec<u16> = (0..12).collect();
        let g = wire(
            vec![],
            vec![],
            Some(&idx),
            2,
            4,
            GL_LINE_STRIP,
            Some((&idx[8..], 2, 2)),
        );
        assert_eq!(g.draws.len(), 4);
        assert_eq!(
            g.draws[3],
            Draw::Elements {
                mode: GL_LINE_LOOP,
                indices: vec![10, 11]
            }
        );
        let g = wire(vec![0.0; 9], vec![0.0; 9], None, 3, 1, GL_LINE_LOOP, None);
        assert_eq!(
            g.draws[2],
            Draw::Arrays {
                mode: GL_LINE_LOOP,
                first: 2,
                count: 1
            }
        );
        let g = solid(vec![0.0; 9], vec![0.0; 9], None, None, 1, 0);
        assert_eq!(
            g.draws,
            vec![Draw::Arrays {
                mode: GL_TRIANGLES,
                first: 0,
                count: 3
            }]
        );
        let g = solid(vec![], vec![], None, Some(&idx), 1, 6);
        assert_eq!(
            g.draws,
            vec![Draw::Elements {
                mode: GL_TRIANGLES,
                indices: (0..6).collect()
            }]
        );
    }
}
