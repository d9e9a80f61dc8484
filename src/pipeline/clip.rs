//! Clipping (GL 1.5 section 2.12): primitives against the six planes of the view
//! volume `-w <= x, y, z <= w` and the enabled user planes (eye space), in homogeneous
//! clip coordinates, so that geometry crossing the eye plane (w <= 0) is handled.
//!
//! New vertices are interpolated from the vertex outside the plane toward the one inside,
//! so the two triangles sharing an edge get bit-identical new vertices (watertight).
//! Edges that lie on a view-volume plane are not boundary edges (not drawn in `GL_LINE`
//! mode), edges on a user plane are, as Mesa does.

use super::vertex::Vertex;

/// The planes a primitive is clipped against.
#[derive(Clone, Debug, Default)]
pub struct ClipPlanes {
    /// Enabled user planes (a, b, c, d): inside where `a x + b y + c z + d w >= 0`, in
    /// clip coordinates (x, y, z, w), or in eye coordinates when `eye_space`.
    pub user: Vec<[f32; 4]>,
    /// The planes are in eye coordinates (a singular projection has no inverse to take
    /// them to clip coordinates).
    pub eye_space: bool,
}

/// Number of view-volume planes.
const VIEW_PLANES: usize = 6;

// The view-volume planes in the order Mesa's draw module numbers and clips them
// (`draw->plane[0..6]` in `draw_context.c`, the clip mask bits of `draw_llvm.c`):
// right (x <= w), left, top (y <= w), bottom, near (z >= -w), far. The order decides
// where the clipped polygon starts, hence the fan of triangles it is drawn as and the
// rounding of their planes: a triangle crossing the left and the right plane has pixels
// one unit apart when the left plane is clipped first.

#[inline]
fn view_distance(v: &Vertex, plane: usize) -> f32 {
    let c = v.clip;
    match plane {
        0 => c[3] - c[0],
        1 => c[3] + c[0],
        2 => c[3] - c[1],
        3 => c[3] + c[1],
        4 => c[3] + c[2],
        _ => c[3] - c[2],
    }
}

impl ClipPlanes {
    /// Signed distance of `v` to plane `p` (view planes first, then user planes); >= 0 inside.
    #[inline]
    fn distance(&self, v: &Vertex, p: usize) -> f32 {
        if p < VIEW_PLANES {
            view_distance(v, p)
        } else {
            let u = &self.user[p - VIEW_PLANES];
            let c = if self.eye_space { v.eye } else { v.clip };
            u[0] * c[0] + u[1] * c[1] + u[2] * c[2] + u[3] * c[3]
        }
    }

    fn count(&self) -> usize {
        VIEW_PLANES + self.user.len()
    }

    /// Bit mask of the planes `v` is outside of (NaN coordinates count as outside all).
    #[inline]
    pub fn outcode(&self, v: &Vertex) -> u32 {
        let c = v.clip;
        let view = [
            c[3] - c[0],
            c[3] + c[0],
            c[3] - c[1],
            c[3] + c[1],
            c[3] + c[2],
            c[3] - c[2],
        ];
        let mut code = 0;
        let c = if self.eye_space { v.eye } else { v.clip };
        for (p, d) in view.iter().enumerate() {
            code |= u32::from(d.is_nan() || *d < 0.0) << p;
        }
        for (i, u) in self.user.iter().enumerate() {
            let d = u[0] * c[0] + u[1] * c[1] + u[2] * c[2] + u[3] * c[3];
            code |= u32::from(d.is_nan() || d < 0.0) << (VIEW_PLANES + i);
        }
        code
    }
}

/// `a + t (b - a)` for every attribute.
fn lerp(a: &Vertex, b: &Vertex, t: f32) -> Vertex {
    let l = |x: f32, y: f32| x + t * (y - x);
    let mut r = *a;
    r.clipped = true;
    for i in 0..4 {
        r.clip[i] = l(a.clip[i], b.clip[i]);
        r.eye[i] = l(a.eye[i], b.eye[i]);
        r.color[0][i] = l(a.color[0][i], b.color[0][i]);
        r.color[1][i] = l(a.color[1][i], b.color[1][i]);
    }
    for i in 0..3 {
        r.normal[i] = l(a.normal[i], b.normal[i]);
        r.spec[0][i] = l(a.spec[0][i], b.spec[0][i]);
        r.spec[1][i] = l(a.spec[1][i], b.spec[1][i]);
    }
    r
}

/// The point where the segment `out`–`inn` meets plane `p`, interpolated from the
/// endpoint nearer the plane (from `inn` on a tie), as Mesa's clipper does: from a
/// vertex 1e30 away, `t` rounds to 1 and the new vertex would land on the other
/// endpoint. The choice depends only on the edge and the plane, never on the
/// direction the edge is walked, so shared edges still get identical new vertices.
fn intersect(planes: &ClipPlanes, p: usize, out: &Vertex, inn: &Vertex) -> Vertex {
    let d_out = planes.distance(out, p);
    let d_in = planes.distance(inn, p);
    if -d_out < d_in {
        lerp(out, inn, d_out / (d_out - d_in))
    } else {
        lerp(inn, out, d_in / (d_in - d_out))
    }
}

/// Clips a convex polygon (with per-edge boundary flags; edge i joins vertex i and i+1)
/// against `planes`. `mask` is the union of the vertices' outcodes. The result may be
/// empty.
pub fn clip_polygon(planes: &ClipPlanes, mask: u32, poly: &mut Vec<Vertex>, edges: &mut Vec<bool>) {
    let mut out = Vec::with_capacity(poly.len() + 4);
    let mut out_edges = Vec::with_capacity(poly.len() + 4);
    for p in 0..planes.count() {
        if mask & (1 << p) == 0 {
            continue;
        }
        out.clear();
        out_edges.clear();
        let n = poly.len();
        for i in 0..n {
            let a = &poly[i];
            let b = &poly[(i + 1) % n];
            let da = planes.distance(a, p);
            let db = planes.distance(b, p);
            let a_in = da >= 0.0;
            let b_in = db >= 0.0;
            if a_in {
                out.push(*a);
                out_edges.push(edges[i]);
            }
            if a_in != b_in {
                let v = if a_in {
                    intersect(planes, p, b, a)
                } else {
                    intersect(planes, p, a, b)
                };
                out.push(v);
                // Entering the inside: the edge from v continues the original edge.
                // Leaving: the edge from v runs along the plane.
                out_edges.push(if a_in { p >= VIEW_PLANES } else { edges[i] });
            }
        }
        std::mem::swap(poly, &mut out);
        std::mem::swap(edges, &mut out_edges);
        if poly.len() < 3 {
            poly.clear();
            edges.clear();
            return;
        }
    }
}

/// `MAX2(a, b)` of C: `a` when it is greater, else `b` (so a NaN `b` wins).
#[inline]
fn c_max(a: f32, b: f32) -> f32 {
    if a > b {
        a
    } else {
        b
    }
}

/// Clips the segment `a`–`b`; `None` when nothing is left. As Mesa's clipper does it
/// (`do_clip_line` in `draw_pipe_clip.c`): a segment whose endpoints are both outside
/// one plane is dropped; otherwise, for each plane of `mask` in order, the parameters
/// `t0` (from `a`) and `t1` (from `b`) where the segment leaves the inside grow to the
/// largest seen, the segment is dropped once `t0 + t1 >= 1` or a distance is not
/// finite, and each endpoint outside some plane is interpolated once, from itself
/// toward the other original endpoint.
pub fn clip_line(
    planes: &ClipPlanes,
    mask: u32,
    a: &Vertex,
    b: &Vertex,
) -> Option<(Vertex, Vertex)> {
    let (code_a, code_b) = (planes.outcode(a), planes.outcode(b));
    if code_a & code_b != 0 {
        return None;
    }
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    for p in 0..planes.count() {
        if mask & (1 << p) == 0 {
            continue;
        }
        let da = planes.distance(a, p);
        let db = planes.distance(b, p);
        if !da.is_finite() || !db.is_finite() {
            return None;
        }
        if db < 0.0 {
            t1 = c_max(t1, db / (db - da));
        }
        if da < 0.0 {
            t0 = c_max(t0, da / (da - db));
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let a2 = if code_a != 0 { lerp(a, b, t0) } else { *a };
    let b2 = if code_b != 0 { lerp(b, a, t1) } else { *b };
    Some((a2, b2))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> Vertex {
        Vertex {
            clip: [x, y, z, w],
            ..Vertex::default()
        }
    }

    #[test]
    fn triangle_crossing_the_right_plane_becomes_a_quad_on_it() {
        let planes = ClipPlanes::default();
        let mut poly = vec![
            v(0.0, 0.0, 0.0, 1.0),
            v(3.0, 0.0, 0.0, 1.0),
            v(0.0, 1.0, 0.0, 1.0),
        ];
        let mask = poly.iter().fold(0, |m, x| m | planes.outcode(x));
        // Bit 0 is the right plane, as in Mesa's draw module.
        assert_eq!(mask, 1 << 0);
        let mut edges = vec![true; 3];
        clip_polygon(&planes, mask, &mut poly, &mut edges);
        assert_eq!(poly.len(), 4);
        assert!(poly.iter().all(|p| p.clip[0] <= 1.0 + 1e-6));
        // The two vertices on x = w are the clipper's (their window positions are then
        // computed unfused), the two kept ones are not.
        let made: Vec<bool> = poly.iter().map(|p| p.clipped).collect();
        assert_eq!(made.iter().filter(|m| **m).count(), 2);
        assert!(poly.iter().all(|p| p.clipped == (p.clip[0] == 1.0)));
        // The edge along x = w is not a boundary edge.
        assert_eq!(edges.iter().filter(|e| !**e).count(), 1);
    }

    #[test]
    fn triangle_behind_the_eye_is_removed_and_crossing_one_is_cut() {
        let planes = ClipPlanes::default();
        let mut poly = vec![
            v(0.0, 0.0, 2.0, -1.0),
            v(1.0, 0.0, 2.0, -1.0),
            v(0.0, 1.0, 2.0, -1.0),
        ];
        let mut edges = vec![true; 3];
        let mask = poly.iter().fold(0, |m, x| m | planes.outcode(x));
        clip_polygon(&planes, mask, &mut poly, &mut edges);
        assert!(poly.is_empty());
        let mut poly = vec![
            v(0.0, 0.0, 0.0, 1.0),
            v(0.5, 0.0, 0.0, 1.0),
            v(0.0, 0.0, 3.0, -2.0),
        ];
        let mut edges = vec![true; 3];
        let mask = poly.iter().fold(0, |m, x| m | planes.outcode(x));
        clip_polygon(&planes, mask, &mut poly, &mut edges);
        assert!(poly.len() >= 3);
        assert!(poly
            .iter()
            .all(|p| p.clip[3] > 0.0 && p.clip[2] <= p.clip[3] + 1e-6));
    }

    #[test]
    fn shared_edge_gets_identical_new_vertices_from_both_sides() {
        let planes = ClipPlanes::default();
        let a = v(-0.5, -0.5, 0.0, 1.0);
        let b = v(2.0, 0.7, 0.0, 1.0);
        let c = v(0.0, 0.9, 0.0, 1.0);
        let d = v(0.3, -0.9, 0.0, 1.0);
        let mut t1 = vec![a, b, c];
        let mut t2 = vec![b, a, d];
        for t in [&mut t1, &mut t2] {
            let mask = t.iter().fold(0, |m, x| m | planes.outcode(x));
            let mut e = vec![true; 3];
            clip_polygon(&planes, mask, t, &mut e);
        }
        let on_plane = |t: &Vec<Vertex>| {
            t.iter()
                .filter(|p| (p.clip[0] - 1.0).abs() < 1e-6 && p.clip[1] > 0.0)
                .map(|p| p.clip)
                .collect::<Vec<_>>()
        };
        let s1 = on_plane(&t1);
        let s2 = on_plane(&t2);
        assert!(s1.iter().any(|p| s2.contains(p)), "{s1:?} {s2:?}");
    }

    #[test]
    fn user_plane_clips_lines() {
        let planes = ClipPlanes {
            user: vec![[1.0, 0.0, 0.0, 0.0]],
            eye_space: true,
        };
        let mut a = v(-0.5, 0.0, 0.0, 1.0);
        a.eye = [-0.5, 0.0, 0.0, 1.0];
        let mut b = v(0.5, 0.0, 0.0, 1.0);
        b.eye = [0.5, 0.0, 0.0, 1.0];
        let mask = planes.outcode(&a) | planes.outcode(&b);
        let (a2, b2) = clip_line(&planes, mask, &a, &b).unwrap();
        assert_eq!(a2.eye[0], 0.0);
        assert_eq!(b2.eye[0], 0.5);
    }
}
