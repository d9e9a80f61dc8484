//! `primitives/`: every primitive × shade model × polygon mode × winding, with geometry
//! that crosses the view volume (x, y beyond the window and z beyond near and far), so
//! that clipping and the provoking vertex's flat colour are exercised together.

use super::{reasons, Builder, GenCase, BG, PALETTE};
use crate::compare::Class;

/// A primitive of `glBegin`, with its name in case names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Prim {
    Points,
    Lines,
    LineStrip,
    LineLoop,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Prim {
    pub const ALL: [Prim; 10] = [
        Prim::Points,
        Prim::Lines,
        Prim::LineStrip,
        Prim::LineLoop,
        Prim::Triangles,
        Prim::TriangleStrip,
        Prim::TriangleFan,
        Prim::Quads,
        Prim::QuadStrip,
        Prim::Polygon,
    ];

    pub fn gl(self) -> &'static str {
        match self {
            Prim::Points => "GL_POINTS",
            Prim::Lines => "GL_LINES",
            Prim::LineStrip => "GL_LINE_STRIP",
            Prim::LineLoop => "GL_LINE_LOOP",
            Prim::Triangles => "GL_TRIANGLES",
            Prim::TriangleStrip => "GL_TRIANGLE_STRIP",
            Prim::TriangleFan => "GL_TRIANGLE_FAN",
            Prim::Quads => "GL_QUADS",
            Prim::QuadStrip => "GL_QUAD_STRIP",
            Prim::Polygon => "GL_POLYGON",
        }
    }

    pub fn slug(self) -> String {
        self.gl()[3..].to_ascii_lowercase().replace('_', "-")
    }

    pub fn is_polygon(self) -> bool {
        !matches!(
            self,
            Prim::Points | Prim::Lines | Prim::LineStrip | Prim::LineLoop
        )
    }
}

/// The vertices of each primitive's test geometry, in window units of a
/// `glOrtho(-1, 1, -1, 1, -1, 1)` projection (so z beyond ±1 is clipped by near/far).
/// Every polygon is counter-clockwise on screen.
pub(crate) fn geometry(p: Prim) -> Vec<[f32; 3]> {
    match p {
        Prim::Points => {
            let mut v = Vec::new();
            for j in 0..5 {
                for i in 0..5 {
                    let (fi, fj) = (i as f32, j as f32);
                    let x = -1.15 + 0.56 * fi + 0.013 * fj;
                    let y = -1.1 + 0.54 * fj + 0.017 * fi;
                    let z = if (i + 2 * j) % 7 == 3 {
                        1.4
                    } else {
                        ((i * j) % 3) as f32 * 0.4 - 0.4
                    };
                    v.push([x, y, z]);
                }
            }
            v
        }
        Prim::Lines => vec![
            [-1.2, -0.8, 0.0],
            [1.2, 0.9, 0.1],
            [-0.9, 1.3, 0.2],
            [0.7, -1.2, -0.3],
            [-0.5, -0.55, -1.4],
            [0.6, 0.3, 0.8],
            [0.2, 0.9, 0.0],
            [0.9, 0.1, 1.5],
            [-0.95, 0.12, 0.0],
            [-0.1, 0.17, 0.0],
            [0.31, -0.9, 0.0],
            [0.36, 0.62, 0.0],
        ],
        Prim::LineStrip => vec![
            [-1.3, -0.6, 0.0],
            [-0.7, 0.7, 0.3],
            [-0.3, -0.9, -0.5],
            [0.05, 0.8, 1.6],
            [0.4, -0.4, 0.0],
            [0.75, 0.95, -0.2],
            [1.25, -0.2, 0.1],
            [0.6, -1.3, 0.0],
        ],
        Prim::LineLoop => (0..5)
            .map(|k| {
                let a = (90.0f32 + 144.0 * k as f32).to_radians();
                let z = if k == 2 { -1.5 } else { 0.2 * k as f32 - 0.4 };
                [0.05 + 1.15 * a.cos(), -0.05 + 1.15 * a.sin(), z]
            })
            .collect(),
        Prim::Triangles => vec![
            [-1.4, -0.2, 0.0],
            [-0.3, -0.9, 0.0],
            [-0.5, 0.5, 0.0],
            [0.2, 0.3, 0.0],
            [1.5, 0.6, 0.0],
            [0.7, 1.4, 0.0],
            [-0.2, -1.0, 0.2],
            [0.9, -0.7, -0.4],
            [0.3, 0.1, 1.8],
            [-0.6, 0.6, -0.3],
            [-0.1, 0.55, -0.2],
            [-0.35, 0.95, -0.1],
        ],
        Prim::TriangleStrip => {
            let mut v = Vec::new();
            for k in 0..4 {
                let fk = k as f32;
                v.push([-1.2 + 0.85 * fk, -0.35 + 0.35 * fk, -1.5 + fk]);
                v.push([-1.3 + 0.85 * fk, -0.95 + 0.35 * fk, 0.3 * (fk - 1.5)]);
            }
            v
        }
        Prim::TriangleFan => {
            let mut v = vec![[0.1, -0.1, 0.0]];
            for k in 0..7 {
                let a = (-100.0f32 + 45.0 * k as f32).to_radians();
                let z = if k == 3 { 1.6 } else { 0.4 * (k as f32).sin() };
                v.push([0.1 + 1.3 * a.cos(), -0.1 + 1.3 * a.sin(), z]);
            }
            v
        }
        Prim::Quads => vec![
            [-1.3, -1.2, 0.0],
            [-0.2, -1.1, 0.0],
            [-0.3, -0.2, 0.0],
            [-1.2, -0.3, 0.0],
            [0.1, -0.8, -0.6],
            [1.3, -0.6, 0.0],
            [1.1, 0.3, 1.7],
            [0.2, 0.1, 0.5],
            [-0.7, 0.3, 0.0],
            [0.1, 0.35, 0.0],
            [0.05, 1.25, 0.0],
            [-0.75, 1.2, 0.0],
        ],
        Prim::QuadStrip => {
            let mut v = Vec::new();
            for k in 0..5 {
                let fk = k as f32;
                v.push([-0.9 - 0.15 * fk, -1.3 + 0.7 * fk, 0.3]);
                v.push([0.8 + 0.2 * fk, -1.2 + 0.65 * fk, -0.5 + 0.55 * fk]);
            }
            v
        }
        Prim::Polygon => (0..8)
            .map(|k| {
                let a = (10.0f32 + 45.0 * k as f32).to_radians();
                let x = 0.1 + 1.25 * a.cos();
                [x, 0.05 + 1.25 * a.sin(), 1.2 * x]
            })
            .collect(),
    }
}

/// The 120 cases.
pub(crate) fn cases() -> Vec<GenCase> {
    let mut out = Vec::new();
    for prim in Prim::ALL {
        for flat in [true, false] {
            for mode in ["FILL", "LINE", "POINT"] {
                for ccw in [true, false] {
                    out.push(case(prim, flat, mode, ccw));
                }
            }
        }
    }
    out
}

fn case(prim: Prim, flat: bool, mode: &str, ccw: bool) -> GenCase {
    let shade = if flat { "flat" } else { "smooth" };
    let winding = if ccw { "ccw" } else { "cw" };
    let name = format!(
        "primitives/{}-{shade}-{}-{winding}",
        prim.slug(),
        mode.to_ascii_lowercase()
    );
    let (class, reason) = if !prim.is_polygon() {
        match prim {
            Prim::Points => (Class::Loose, Some(reasons::POINTS)),
            _ => (Class::Loose, Some(reasons::LINES)),
        }
    } else {
        match (mode, flat) {
            ("FILL", true) => (Class::Exact, None),
            ("FILL", false) => (Class::Shaded, None),
            ("LINE", _) => (Class::Loose, Some(reasons::POLYGON_LINE)),
            _ => (Class::Loose, Some(reasons::POLYGON_POINT)),
        }
    };
    let about = format!(
        "{} with one colour per vertex, glShadeModel(GL_{}), glPolygonMode(GL_FRONT_AND_BACK, \
         GL_{mode}), {} winding with glFrontFace(GL_{}) and back faces culled; the geometry \
         crosses the window edges and the near and far planes{}",
        prim.gl(),
        shade.to_ascii_uppercase(),
        if ccw {
            "counter-clockwise"
        } else {
            "clockwise (mirrored)"
        },
        if ccw { "CCW" } else { "CW" },
        if flat {
            ", and the provoking vertex's colour must survive clipping"
        } else {
            ""
        }
    );
    let mut b = Builder::new(&name, class, &about, 64, 64);
    if let Some(r) = reason {
        b = b.reason(r);
    }
    b.clear(BG);
    b.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l(format!("glShadeModel GL_{}", shade.to_ascii_uppercase()));
    b.l(format!("glPolygonMode GL_FRONT_AND_BACK GL_{mode}"));
    b.l(format!("glFrontFace GL_{}", if ccw { "CCW" } else { "CW" }));
    b.l("glEnable GL_CULL_FACE");
    let mirror = |p: [f32; 3]| if ccw { p } else { [-p[0], p[1], p[2]] };
    b.l(format!("glBegin {}", prim.gl()));
    for (i, p) in geometry(prim).into_iter().enumerate() {
        b.color3(PALETTE[i % (PALETTE.len() - 1)]);
        b.v3(mirror(p));
    }
    b.l("glEnd");
    b.note("a back-facing white triangle: culled, never visible");
    b.color3([1.0, 1.0, 1.0]);
    b.l("glBegin GL_TRIANGLES");
    for p in [[-0.2, -0.2, 0.0], [0.0, 0.2, 0.0], [0.2, -0.2, 0.0]] {
        b.v3(mirror(p));
    }
    b.l("glEnd");
    b.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The triangles GL makes of `n` vertices of a polygon primitive, in the vertex order
    /// that decides their facing.
    fn triangles(p: Prim, n: usize) -> Vec<[usize; 3]> {
        match p {
            Prim::Triangles => (0..n / 3).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect(),
            Prim::TriangleStrip => (0..n.saturating_sub(2))
                .map(|k| {
                    if k % 2 == 0 {
                        [k, k + 1, k + 2]
                    } else {
                        [k + 1, k, k + 2]
                    }
                })
                .collect(),
            Prim::TriangleFan | Prim::Polygon => {
                (1..n.saturating_sub(1)).map(|k| [0, k, k + 1]).collect()
            }
            Prim::Quads => (0..n / 4)
                .flat_map(|q| [[4 * q, 4 * q + 1, 4 * q + 2], [4 * q, 4 * q + 2, 4 * q + 3]])
                .collect(),
            Prim::QuadStrip => (0..(n.saturating_sub(2)) / 2)
                .flat_map(|q| {
                    let (a, b, c, d) = (2 * q, 2 * q + 1, 2 * q + 3, 2 * q + 2);
                    [[a, b, c], [a, c, d]]
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// Twice the signed area of a triangle on screen (positive: counter-clockwise).
    fn area2(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> f32 {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    }

    #[test]
    fn polygon_geometry_is_counter_clockwise() {
        for p in Prim::ALL.into_iter().filter(|p| p.is_polygon()) {
            let v = geometry(p);
            let tris = triangles(p, v.len());
            assert!(!tris.is_empty(), "{p:?}");
            for [a, b, c] in tris {
                assert!(area2(v[a], v[b], v[c]) > 0.0, "{p:?} triangle {a} {b} {c}");
            }
        }
        // The culled triangle is clockwise.
        assert!(area2([-0.2, -0.2, 0.0], [0.0, 0.2, 0.0], [0.2, -0.2, 0.0]) < 0.0);
    }

    #[test]
    fn geometry_crosses_the_view_volume() {
        for p in Prim::ALL {
            let v = geometry(p);
            assert!(
                v.iter().any(|q| q[0].abs() > 1.0 || q[1].abs() > 1.0),
                "{p:?} x/y"
            );
            assert!(v.iter().any(|q| q[2].abs() > 1.0), "{p:?} z");
        }
    }

    #[test]
    fn the_cross_product_is_complete() {
        let c = cases();
        assert_eq!(c.len(), 120);
        let exact = c.iter().filter(|c| c.class == Class::Exact).count();
        assert_eq!(
            exact,
            6 * 2,
            "FILL+FLAT of the six polygon primitives, both windings"
        );
    }
}
