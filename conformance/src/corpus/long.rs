//! Long primitives: Mesa's immediate-mode buffer (512 KiB) cuts a primitive that does
//! not fit into several draws and carries the vertices the primitive still needs into
//! the next one (`vbo_exec_wrap_buffers`). A wide vertex (colour, normal, edge flag and
//! every material parameter set between glBegin and glEnd: 44 floats) makes the cuts
//! come every 2977 vertices, where they show: a GL_POLYGON drawn as lines gains the
//! edge from its first vertex to the last of each piece.

use super::{Builder, GenCase};
use crate::compare::Class;

/// Calls that widen the immediate-mode vertex to 44 floats, between glBegin and glEnd.
const WIDE: &[&str] = &[
    "glColor4f(1, 1, 1, 1); glNormal3f(0, 0, 1); glEdgeFlag(GL_TRUE);",
    "glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, {0.2 0.2 0.2 1}); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {0.8 0.8 0.8 1});",
    "glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {0 0 0 1}); glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, {0 0 0 1});",
    "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);",
];

fn stream(name: &str, about: &str, before: &[&str], mode: &str, verts: &[(f32, f32)]) -> GenCase {
    let mut b = Builder::new(name, Class::Exact, about, 128, 128);
    b.clear([0.0, 0.0, 0.0, 1.0]);
    b.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    for l in before {
        b.l(*l);
    }
    b.l(format!("glBegin({mode});"));
    for l in WIDE {
        b.l(*l);
    }
    for (x, y) in verts {
        b.l(format!("glVertex2f({}, {});", round(*x), round(*y)));
    }
    b.l("glEnd();");
    b.get_error();
    b.finish()
}

/// Six decimals, so the streams stay short.
fn round(v: f32) -> String {
    format!("{}", (v * 1e6).round() / 1e6)
}

fn circle(n: usize, r: f32) -> Vec<(f32, f32)> {
    (0..n)
        .map(|i| {
            let a = std::f32::consts::TAU * i as f32 / n as f32;
            (r * a.cos(), r * a.sin())
        })
        .collect()
}

/// Every long-primitive case.
pub fn cases() -> Vec<GenCase> {
    vec![
        stream(
            "long/polygon-line-cuts",
            "a GL_POLYGON of 9000 wide vertices drawn as lines: Mesa cuts it twice, and each piece is a polygon from vertex 0, so two chords appear",
            &["glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);"],
            "GL_POLYGON",
            &circle(9000, 0.9),
        ),
        stream(
            "long/fan-line-cuts",
            "a GL_TRIANGLE_FAN of 7000 wide vertices around its centre drawn as lines: each piece restarts from the centre and the last vertex",
            &["glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);"],
            "GL_TRIANGLE_FAN",
            &std::iter::once((0.0, 0.0)).chain(circle(6999, 0.8)).collect::<Vec<_>>(),
        ),
        stream(
            "long/line-loop-cuts",
            "a GL_LINE_LOOP of 8000 wide vertices: the pieces are strips and glEnd closes the loop back to vertex 0",
            &[],
            "GL_LINE_LOOP",
            &circle(8000, 0.7)
                .into_iter()
                .enumerate()
                .map(|(i, (x, y))| (x * if i % 2 == 0 { 1.0 } else { 0.6 }, y))
                .collect::<Vec<_>>(),
        ),
    ]
}
