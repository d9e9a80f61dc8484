//! `extreme/`: numerical stability at the extremes and robustness against bad input,
//! compared with Mesa like the rest of the corpus.
//!
//! - `extreme/projection/`: near 1e-6 with far 1e9, near = far ± ε, degenerate
//!   `glFrustum`/`glOrtho` (`GL_INVALID_VALUE`), 24-bit depth precision from 1e-5 to 8e8.
//! - `extreme/geometry/`: coordinates ±1e30, 1e-30, subnormals, w → 0 and negative w,
//!   triangles crossing the eye plane or reaching 1e7 pixels beyond the viewport,
//!   sub-pixel and zero-area triangles, 10^6 vertices in one `glBegin`, 1×1 and
//!   8192×8192 viewports.
//! - `extreme/lighting/`: zero-length and 1e30-long normals with and without
//!   `GL_NORMALIZE`, shininess 0 and 128, spot cutoffs 0, 90 and 180 with exponents 0
//!   and 128, attenuation 1e6, lights inside the surface, N·L exactly 0.
//! - `extreme/values/`: NaN, +Inf and −Inf in every float argument of every modelled
//!   function, and out-of-range enums and sizes, each call followed by `glGetError` so
//!   that the error lines are compared with Mesa's.
//!
//! GL 1.5 section 2.1.1 leaves the result of a non-finite argument unspecified (it must
//! only not interrupt or terminate the GL). The `values/` streams therefore draw with
//! every colour and depth write masked: their images are the background on any correct
//! implementation, and they compare what is specified — the error flag — line by line.
//! What minigl itself does with such values is asserted by `tests/extreme_values.rs`.

use super::{f, Builder, GenCase, BG, PALETTE};
use crate::compare::Class;
use minigl::glt::{signature, Elem, Param, SIGNATURES};

pub(crate) fn cases() -> Vec<GenCase> {
    let mut out = Vec::new();
    out.extend(projection());
    out.extend(geometry());
    out.extend(lighting());
    out.extend(values());
    out
}

/// `[r, g, b, 1]` of palette entry `i`.
fn pal(i: usize) -> [f32; 4] {
    let c = PALETTE[i % PALETTE.len()];
    [c[0], c[1], c[2], 1.0]
}

/// A flat quad with the given corner positions (CCW).
fn quad(b: &mut Builder, c: [f32; 4], p: [[f32; 3]; 4]) {
    b.color4(c);
    b.l("glBegin GL_QUADS");
    for v in p {
        b.v3(v);
    }
    b.l("glEnd");
}

/// A flat triangle.
fn tri(b: &mut Builder, c: [f32; 4], p: [[f32; 3]; 3]) {
    b.color4(c);
    b.l("glBegin GL_TRIANGLES");
    for v in p {
        b.v3(v);
    }
    b.l("glEnd");
}

/// Projection `glFrustum(l, r, b, t, n, f)` given as text, identity modelview.
fn frustum(b: &mut Builder, args: &str) {
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l(format!("glFrustum {args}"));
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
}

// ---------------------------------------------------------------------------------
// projection/

/// An eye-space quad seen through a 90° frustum (x_ndc = x_e / −z_e): the NDC rectangle
/// `[x0, x1] × [y0, y1]` placed at distance `dist`.
fn quad_at(b: &mut Builder, c: [f32; 4], x0: f32, x1: f32, y0: f32, y1: f32, dist: f32) {
    let z = -dist;
    quad(
        b,
        c,
        [
            [x0 * dist, y0 * dist, z],
            [x1 * dist, y0 * dist, z],
            [x1 * dist, y1 * dist, z],
            [x0 * dist, y1 * dist, z],
        ],
    );
}

/// The depth 1 − n/D of a point at distance D for a frustum with far ≫ near.
fn depth_of(near: f64, dist: f64) -> f64 {
    1.0 - near / dist
}

fn projection() -> Vec<GenCase> {
    let mut out = Vec::new();

    // Near 1e-6, far 1e9: pairs of overlapping quads 0.1% apart at distances from 2e-6
    // to 5e8; the nearer quad (drawn second, GL_LESS) wins only where the 24-bit depths
    // differ.
    let mut b = Builder::new(
        "extreme/projection/near-1e-6-far-1e9",
        Class::Exact,
        "glFrustum with near 1e-6 and far 1e9 (90 degree field of view): pairs of quads 0.1% apart at distances 2e-6 to 5e8, the nearer drawn second with GL_LESS; it shows only where the 24-bit depths differ",
        64,
        64,
    );
    b.clear(BG);
    frustum(&mut b, "-1e-6 1e-6 -1e-6 1e-6 1e-6 1e9");
    b.l("glEnable GL_DEPTH_TEST");
    let dists = [2e-6f32, 1e-3, 1.0, 1e3, 1e6, 5e8];
    for (k, &dist) in dists.iter().enumerate() {
        let y0 = -1.0 + k as f32 / 3.0 + 0.02;
        let y1 = y0 + 1.0 / 3.0 - 0.04;
        quad_at(&mut b, pal(0), -0.95, 0.4, y0, y1, dist * 1.001);
        quad_at(&mut b, pal(1), -0.4, 0.95, y0, y1, dist);
    }
    out.push(b.finish());

    // Depth precision at 24 bits: near 1e-5, far 8e8. For each distance D, quads whose
    // depths are k/2 units of the last place (2^-24) nearer than D's, drawn over a quad
    // at D with GL_LESS (left half of the strip) and GL_LEQUAL (right half).
    let near = 1e-5f64;
    let far = 8e8f64;
    let mut b = Builder::new(
        "extreme/projection/depth-precision-24",
        Class::Exact,
        "24-bit depth precision with glFrustum near 1e-5, far 8e8: at distances 2e-5 to 8e8 (the far plane), quads 0, 1/2, 1, 3/2 and 2 depth units (2^-24) nearer than a reference quad, drawn over it with GL_LESS (left) and GL_LEQUAL (right); which ones win shows how window z is rounded to 24 bits",
        96,
        96,
    );
    b.clear(BG);
    frustum(&mut b, "-1e-5 1e-5 -1e-5 1e-5 1e-5 8e8");
    b.l("glEnable GL_DEPTH_TEST");
    let dists = [2e-5f64, 1e-3, 1.0, 1e2, 1e4, 1e6, 1e8, 8e8];
    let lsb = 1.0 / f64::from(1u32 << 24);
    let rows = dists.len() as f32;
    for (k, &dist) in dists.iter().enumerate() {
        let y0 = -1.0 + 2.0 * k as f32 / rows + 0.02;
        let y1 = y0 + 2.0 / rows - 0.04;
        for (half, func) in [(0, "GL_LESS"), (1, "GL_LEQUAL")] {
            let x_base = -1.0 + half as f32;
            b.l("glDepthFunc GL_LESS");
            quad_at(
                &mut b,
                pal(11),
                x_base + 0.02,
                x_base + 0.98,
                y0,
                y1,
                dist as f32,
            );
            b.l(format!("glDepthFunc {func}"));
            for step in 0..5 {
                let target = depth_of(near, dist) - step as f64 * 0.5 * lsb;
                let d2 = near / (1.0 - target);
                let d2 = d2.clamp(near, far) as f32;
                let xs = x_base + 0.02 + step as f32 * 0.19;
                quad_at(&mut b, pal(step), xs, xs + 0.17, y0, y1, d2);
            }
        }
    }
    out.push(b.finish());

    // Near = far ± ε.
    let mut b = Builder::new(
        "extreme/projection/near-far-epsilon",
        Class::Exact,
        "glOrtho and glFrustum with far = near + 2^-20 (a depth slab one float step thick at 1): quads one f32 step apart inside the slab with GL_LESS, and far = near - 2^-20 (reversed depth); then far = near + 1e-12, equal to near once rounded to float (GL 1.5 section 2.11.1 checks the double arguments, so no error) and the resulting projection matrix queried",
        64,
        64,
    );
    b.clear(BG);
    b.l("glEnable GL_DEPTH_TEST");
    let eps = 2f32.powi(-20);
    let step = 2f32.powi(-23);
    for (k, (proj, sign)) in [
        (format!("glOrtho -1 1 -1 0 1 {}", f(1.0 + eps)), 1.0f32),
        (format!("glFrustum -1 1 -1 0 1 {}", f(1.0 + eps)), 1.0),
        (format!("glOrtho -1 1 0 1 1 {}", f(1.0 - eps)), -1.0),
    ]
    .iter()
    .enumerate()
    {
        b.l("glMatrixMode GL_PROJECTION")
            .l("glLoadIdentity")
            .l(proj);
        b.l("glGetError");
        b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
        for s in 0..8 {
            let z = -(1.0 + sign * s as f32 * step);
            let x0 = -1.0 + s as f32 * 0.2;
            let (y0, y1) = match k {
                0 => (-0.95, -0.55),
                1 => (-0.45, -0.05),
                _ => (0.05, 0.45),
            };
            quad(
                &mut b,
                pal(s),
                [
                    [x0, y0, z],
                    [x0 + 0.55, y0, z],
                    [x0 + 0.55, y1, z],
                    [x0, y1, z],
                ],
            );
        }
    }
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("glOrtho -1 1 -1 1 1 1.000000000001").l("glGetError");
    b.l("glGetFloatv GL_PROJECTION_MATRIX");
    b.l("glLoadIdentity");
    b.l("glFrustum -1 1 -1 1 1 1.000000000001").l("glGetError");
    b.l("glGetFloatv GL_PROJECTION_MATRIX");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    quad(
        &mut b,
        pal(5),
        [
            [0.5, 0.5, -1.0],
            [0.9, 0.5, -1.0],
            [0.9, 0.9, -1.0],
            [0.5, 0.9, -1.0],
        ],
    );
    out.push(b.finish());

    // Degenerate frusta and ortho boxes.
    let mut b = Builder::new(
        "extreme/projection/degenerate-frustum-ortho",
        Class::Exact,
        "glFrustum and glOrtho with left = right, bottom = top, near = far, and glFrustum with near or far <= 0: GL_INVALID_VALUE (GL 1.5 section 2.11.2) and the matrix unchanged; between glBegin and glEnd GL_INVALID_OPERATION; glOrtho with near > far is legal",
        64,
        64,
    );
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("glOrtho -1 1 -1 1 -1 1").get_error();
    for args in [
        "0.5 0.5 -1 1 1 10",
        "-1 1 0.25 0.25 1 10",
        "-1 1 -1 1 3 3",
        "-1 1 -1 1 0 10",
        "-1 1 -1 1 -1 10",
        "-1 1 -1 1 1 0",
        "-1 1 -1 1 1 -5",
        "-1 1 -1 1 -2 -1",
        "-0 0 -1 1 1 10",
    ] {
        b.l(format!("glFrustum {args}")).get_error();
    }
    for args in [
        "0.5 0.5 -1 1 -1 1",
        "-1 1 2 2 -1 1",
        "-1 1 -1 1 4 4",
        "0 -0 -1 1 -1 1",
    ] {
        b.l(format!("glOrtho {args}")).get_error();
    }
    b.l("glGetFloatv GL_PROJECTION_MATRIX");
    b.l("glBegin GL_TRIANGLES")
        .l("glFrustum -1 1 -1 1 1 10")
        .l("glOrtho -1 1 -1 1 -1 1")
        .l("glEnd")
        .get_error();
    b.l("glOrtho -1 1 -1 1 1 -1").get_error();
    b.l("glGetFloatv GL_PROJECTION_MATRIX");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    quad(
        &mut b,
        pal(2),
        [
            [-0.8, -0.8, 0.5],
            [0.6, -0.8, 0.5],
            [0.6, 0.6, 0.5],
            [-0.8, 0.6, 0.5],
        ],
    );
    quad(
        &mut b,
        pal(3),
        [
            [-0.6, -0.6, -0.5],
            [0.8, -0.6, -0.5],
            [0.8, 0.8, -0.5],
            [-0.6, 0.8, -0.5],
        ],
    );
    out.push(b.finish());

    // Exactly on the near and far planes.
    let mut b = Builder::new(
        "extreme/projection/on-near-and-far-planes",
        Class::Exact,
        "quads exactly on the near plane (window z 0) and the far plane (window z 1) of glFrustum(.., 1, 100), and just outside each (clipped), under GL_LEQUAL and GL_LESS; glDepthRange(1, 0) reverses them",
        64,
        64,
    );
    b.clear(BG);
    frustum(&mut b, "-1 1 -1 1 1 100");
    b.l("glEnable GL_DEPTH_TEST").l("glDepthFunc GL_LEQUAL");
    let rows: [(f32, f32, f32); 4] = [
        (1.0, -0.95, -0.55),
        (0.99999, -0.45, -0.05),
        (100.0, 0.05, 0.45),
        (100.001, 0.55, 0.95),
    ];
    for (k, (dist, y0, y1)) in rows.iter().enumerate() {
        quad_at(&mut b, pal(k), -0.95, -0.05, *y0, *y1, *dist);
    }
    b.l("glDepthRange 1 0").l("glDepthFunc GL_LESS");
    for (k, (dist, y0, y1)) in rows.iter().enumerate() {
        quad_at(&mut b, pal(k + 4), 0.05, 0.95, *y0, *y1, *dist);
    }
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// geometry/

/// A float as a short C literal (`1e30`, `-5e-39`, `0.25`).
fn lit(x: f32) -> String {
    if x != 0.0 && (x.abs() >= 1e7 || x.abs() < 1e-4) {
        format!("{x:e}")
    } else {
        f(x)
    }
}

/// `glVertex3f` with short literals.
fn vx(b: &mut Builder, p: [f32; 3]) {
    b.l(format!(
        "glVertex3f {} {} {}",
        lit(p[0]),
        lit(p[1]),
        lit(p[2])
    ));
}

/// A flat triangle written with short literals.
fn tri_lit(b: &mut Builder, c: [f32; 4], p: [[f32; 3]; 3]) {
    b.color4(c);
    b.l("glBegin GL_TRIANGLES");
    for v in p {
        vx(b, v);
    }
    b.l("glEnd");
}

fn geometry() -> Vec<GenCase> {
    let mut out = Vec::new();
    let unit = |b: &mut Builder| {
        b.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    };

    // ±1e30 and ±3e38.
    {
        let (tag, big) = ("1e30", 1e30f32);
        let mut b = Builder::new(
            &format!("extreme/geometry/coords-{tag}"),
            Class::Exact,
            &format!("triangles with vertices at ±{tag} in x, y and z beside ordinary ones (glOrtho -1..1): clipping keeps the edges' directions, a vertex at (x, y) = ({tag}, {tag}/2) gives an edge of slope 1/2 through the origin. Each triangle has one far vertex: the new vertex is interpolated from the near end (as Mesa's clipper does); an edge between two vertices 1e30 apart cannot locate the window in float (an ulp there is 1e23), so no such triangle is drawn here"),
            64,
            64,
        );
        b.clear(BG);
        unit(&mut b);
        tri_lit(
            &mut b,
            pal(0),
            [[-0.5, -0.9, 0.0], [-0.1, -0.9, 0.0], [-0.3, big, 0.0]],
        );
        tri_lit(
            &mut b,
            pal(1),
            [[0.0, 0.0, 0.0], [0.3, -0.8, 0.0], [big, big / 2.0, 0.0]],
        );
        tri_lit(
            &mut b,
            pal(2),
            [[-big, -big, 0.0], [-0.6, 0.2, 0.0], [-0.9, 0.9, 0.0]],
        );
        // z beyond the depth range on one vertex: clipped against near/far.
        tri_lit(
            &mut b,
            pal(3),
            [[0.2, 0.5, 0.0], [0.9, 0.5, 0.0], [0.6, 0.95, big]],
        );
        tri_lit(
            &mut b,
            pal(4),
            [[0.2, 0.1, -big], [0.9, 0.1, 0.0], [0.6, 0.45, 0.0]],
        );
        out.push(b.finish());
    }

    // Tiny coordinates: 1e-30 scaled up by 1e30, subnormals scaled by 1e38.
    let mut b = Builder::new(
        "extreme/geometry/coords-1e-30",
        Class::Exact,
        "triangles whose coordinates are about 1e-30, drawn with glScalef(1e30, 1e30, 1) (the product is ordinary), and a triangle with all three vertices within 1e-30 of the origin without the scale (zero area in the window: nothing drawn)",
        64,
        64,
    );
    b.clear(BG);
    unit(&mut b);
    tri_lit(
        &mut b,
        pal(0),
        [
            [1e-30, 1e-30, 0.0],
            [-1e-30, 1e-30, 0.0],
            [0.0, -1e-30, 0.0],
        ],
    );
    b.l("glScalef 1e30 1e30 1");
    tri_lit(
        &mut b,
        pal(1),
        [
            [-9e-31, -9e-31, 0.0],
            [5e-31, -8e-31, 0.0],
            [-2e-31, 7e-31, 0.0],
        ],
    );
    tri_lit(
        &mut b,
        pal(2),
        [
            [2e-31, 1e-31, 0.0],
            [9e-31, 3e-31, 0.0],
            [6e-31, 9e-31, 0.0],
        ],
    );
    out.push(b.finish());

    let mut b = Builder::new(
        "extreme/geometry/subnormals",
        Class::Exact,
        "a vertex coordinate that is a subnormal float (1e-40): GL 1.5 section 2.1.1 accepts any representable value. (Scaled up by glScalef(1e38) minigl keeps it while llvmpipe flushes it to zero, which GL 3.0 section 2.1.1 allows: asserted in tests/extreme_geometry.rs.): GL 1.5 section 2.1.1 asks that any representable value be accepted; a subnormal times 1e38 is an ordinary coordinate",
        64,
        64,
    );
    b.clear(BG);
    unit(&mut b);
    // Unscaled subnormals: a triangle with one subnormal corner at the origin.
    tri_lit(
        &mut b,
        pal(4),
        [[1e-40, -1e-40, 0.0], [0.9, -0.9, 0.0], [0.9, -0.2, 0.0]],
    );
    out.push(b.finish());

    // w → 0 and negative w.
    let mut b = Builder::new(
        "extreme/geometry/w-near-zero",
        Class::Exact,
        "glVertex4f with w = 1e-30, w = 1e-38 and w = 0 (points at or near infinity): clipping against -w <= x, y, z <= w (GL 1.5 section 2.11) leaves the edges toward them",
        64,
        64,
    );
    b.clear(BG);
    unit(&mut b);
    for (k, w) in ["1e-30", "1e-38", "0"].iter().enumerate() {
        let y = -0.9 + 0.6 * k as f32;
        b.color4(pal(k));
        b.l("glBegin GL_TRIANGLES");
        b.l(format!("glVertex4f -0.9 {} 0 1", f(y)));
        b.l(format!("glVertex4f -0.5 {} 0 1", f(y)));
        b.l(format!("glVertex4f 0.2 0.05 0 {w}"));
        b.l("glEnd");
    }
    b.color4(pal(5));
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex4f 0.5 -0.5 0 1e-30")
        .l("glVertex4f 0.6 0.5 0 1e-30")
        .l("glVertex4f -0.1 0.2 0 1e-30");
    b.l("glEnd");
    out.push(b.finish());

    let mut b = Builder::new(
        "extreme/geometry/w-negative",
        Class::Exact,
        "negative w: a triangle with every w < 0 lies outside -w <= x <= w and is clipped away entirely (GL 1.5 section 2.11: the same point with w > 0 would be drawn); a triangle and a polygon with some negative w are clipped to their parts with w > 0",
        64,
        64,
    );
    b.clear(BG);
    unit(&mut b);
    b.color4(pal(0));
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex4f 0.5 0.5 0 -1")
        .l("glVertex4f -0.5 0.5 0 -1")
        .l("glVertex4f 0 -0.5 0 -1");
    b.l("glEnd");
    b.color4(pal(1));
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex4f -0.9 -0.9 0 1")
        .l("glVertex4f -0.1 -0.9 0 1")
        .l("glVertex4f -0.3 -0.2 0 -0.5");
    b.l("glEnd");
    b.color4(pal(2));
    // A GL_POLYGON, not GL_QUADS: Mesa splits a quad that needs clipping along v1-v3
    // but an unclipped one along v0-v2 (see tests/extreme_geometry.rs).
    b.l("glBegin GL_POLYGON");
    b.l("glVertex4f 0.1 0.1 0 1")
        .l("glVertex4f 0.9 0.1 0 -2")
        .l("glVertex4f 0.9 0.9 0 1")
        .l("glVertex4f 0.1 0.9 0 0.5");
    b.l("glEnd");
    out.push(b.finish());

    // Crossing the eye plane.
    for (tag, class, smooth) in [
        ("eye-plane-crossing", Class::Exact, false),
        ("eye-plane-crossing-smooth", Class::Shaded, true),
    ] {
        let mut b = Builder::new(
            &format!("extreme/geometry/{tag}"),
            class,
            &format!("glFrustum(-1, 1, -1, 1, 1, 10) with triangles that reach behind the eye (z_e > 0) and through the eye point itself: near-plane clipping keeps only the part in front{}", if smooth { "; smooth colours are interpolated at the clipped vertices" } else { "" }),
            64,
            64,
        );
        b.clear(BG);
        frustum(&mut b, "-1 1 -1 1 1 10");
        b.l("glEnable GL_DEPTH_TEST");
        if smooth {
            b.l("glShadeModel GL_SMOOTH");
        } else {
            b.l("glShadeModel GL_FLAT");
        }
        let tris: [[[f32; 3]; 3]; 4] = [
            [[-2.0, -2.0, -3.0], [0.0, -2.0, -3.0], [-1.0, 1.0, 4.0]],
            [[0.5, -1.5, -2.0], [2.5, -1.5, -2.0], [1.0, 0.5, 0.0]],
            [[-1.0, 0.5, -2.0], [1.0, 0.5, -2.0], [0.0, 2.0, 0.0]],
            [[-3.0, 1.0, 5.0], [3.0, 1.0, 5.0], [0.0, -0.2, -1.5]],
        ];
        for (k, t) in tris.iter().enumerate() {
            b.l("glBegin GL_TRIANGLES");
            for (j, v) in t.iter().enumerate() {
                if smooth || j == 2 {
                    b.color4(pal(k * 3 + j));
                }
                b.v3(*v);
            }
            b.l("glEnd");
        }
        out.push(b.finish());
    }

    // Far beyond the viewport.
    let mut b = Builder::new(
        "extreme/geometry/beyond-viewport-1e7",
        Class::Exact,
        "window-coordinate triangles (glOrtho 0..64) with vertices 1e7 and 1e9 pixels beyond the viewport: a fixed-point rasterizer must clip or widen before converting (8 subpixel bits of 1e7 overflow 32 bits); thin slivers crossing the window, a triangle covering it, and triangles entirely outside",
        64,
        64,
    );
    b.clear(BG);
    b.pixel_ortho();
    let e7 = 1e7f32;
    tri_lit(
        &mut b,
        pal(0),
        [[-e7, 5.0, 0.0], [e7, 9.0, 0.0], [32.0, 12.0, 0.0]],
    );
    tri_lit(
        &mut b,
        pal(1),
        [[10.0, -e7, 0.0], [14.0, -e7, 0.0], [30.0, e7, 0.0]],
    );
    tri_lit(
        &mut b,
        pal(2),
        [[40.0, 60.0, 0.0], [-1e9, -1e9, 0.0], [1e9, -0.9e9, 0.0]],
    );
    tri_lit(
        &mut b,
        pal(3),
        [[e7, e7, 0.0], [e7 + 50.0, e7, 0.0], [e7, e7 + 50.0, 0.0]],
    );
    tri_lit(
        &mut b,
        pal(4),
        [[-e7, 20.0, 0.0], [-e7 + 1.0, 40.0, 0.0], [-e7, 60.0, 0.0]],
    );
    tri_lit(
        &mut b,
        pal(5),
        [[50.0, 30.0, 0.0], [e7, 30.5, 0.0], [e7, 31.5, 0.0]],
    );
    out.push(b.finish());

    let mut b = Builder::new(
        "extreme/geometry/covering-1e7",
        Class::Exact,
        "one triangle whose vertices are 1e7 pixels away on every side covers the whole window; smooth colours on it are constant (the same colour at every vertex)",
        64,
        64,
    );
    b.clear(BG);
    b.pixel_ortho();
    tri_lit(
        &mut b,
        pal(6),
        [[-e7, -e7, 0.0], [e7, -e7, 0.0], [32.0, e7, 0.0]],
    );
    out.push(b.finish());

    // Sub-pixel and zero-area triangles.
    let mut b = Builder::new(
        "extreme/geometry/sub-pixel",
        Class::Exact,
        "400 triangles 0.05 to 0.9 pixels across at positions on a 1/64-pixel grid, some containing a pixel centre, some on its edge (top-left rule, GL 1.5 section 3.5.1), most covering no centre at all",
        48,
        48,
    );
    b.clear(BG);
    b.pixel_ortho();
    let mut rng = super::Rng::new(1, "extreme/geometry/sub-pixel");
    for k in 0..400 {
        let x = rng.range(0, 48 * 64) as f32 / 64.0;
        let y = rng.range(0, 48 * 64) as f32 / 64.0;
        let s = rng.range(3, 58) as f32 / 64.0;
        let shape = rng.range(0, 3);
        let p = match shape {
            0 => [[x, y, 0.0], [x + s, y, 0.0], [x, y + s, 0.0]],
            1 => [
                [x, y, 0.0],
                [x + s, y + s * 0.5, 0.0],
                [x + s * 0.25, y + s, 0.0],
            ],
            _ => [[x + s, y, 0.0], [x + s, y + s, 0.0], [x, y + s * 0.5, 0.0]],
        };
        tri(&mut b, pal(k), p);
    }
    // Tiny triangles around exact pixel centres.
    for k in 0..24 {
        let cx = 2.5 + 2.0 * k as f32;
        let cy = 45.5;
        let p = match k % 4 {
            0 => [
                [cx - 0.1, cy - 0.1, 0.0],
                [cx + 0.1, cy - 0.1, 0.0],
                [cx, cy + 0.1, 0.0],
            ],
            1 => [[cx, cy, 0.0], [cx + 0.2, cy, 0.0], [cx, cy + 0.2, 0.0]],
            2 => [[cx - 0.2, cy, 0.0], [cx, cy, 0.0], [cx, cy + 0.2, 0.0]],
            _ => [[cx, cy - 0.2, 0.0], [cx + 0.2, cy, 0.0], [cx, cy, 0.0]],
        };
        tri(&mut b, pal(k + 1), p);
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "extreme/geometry/zero-area",
        Class::Exact,
        "zero-area triangles (three collinear points, a repeated point, all three equal), in every primitive type that makes triangles, on pixel centres and off them: a polygon of zero area produces no fragments (GL 1.5 section 3.5.1); one ordinary triangle shows the stream draws",
        32,
        32,
    );
    b.clear(BG);
    b.pixel_ortho();
    for mode in [
        "GL_TRIANGLES",
        "GL_TRIANGLE_STRIP",
        "GL_TRIANGLE_FAN",
        "GL_QUADS",
        "GL_QUAD_STRIP",
        "GL_POLYGON",
    ] {
        b.color4(pal(mode.len()));
        b.l(format!("glBegin {mode}"));
        for p in [
            [4.5, 4.5],
            [10.5, 10.5],
            [16.5, 16.5],
            [20.0, 3.0],
            [20.0, 3.0],
            [28.0, 9.0],
            [7.5, 20.5],
            [7.5, 20.5],
            [7.5, 20.5],
            [3.0, 28.0],
            [3.0, 28.0],
            [3.0, 28.0],
        ] {
            b.v2(p[0], p[1]);
        }
        b.l("glEnd");
    }
    tri(
        &mut b,
        pal(0),
        [[20.0, 20.0, 0.0], [28.0, 20.0, 0.0], [24.0, 28.0, 0.0]],
    );
    out.push(b.finish());

    // 10^6 vertices in one glBegin.
    let mut b = Builder::new(
        "extreme/geometry/million-vertices",
        Class::Exact,
        "10^6 vertices in one glBegin(GL_TRIANGLE_STRIP)/glEnd: a zig-zag band swept across the window 2500 times (each sweep 400 vertices), the colour changing every sweep",
        64,
        64,
    );
    b.clear(BG);
    b.pixel_ortho();
    b.l("glShadeModel GL_FLAT");
    b.l("glBegin GL_TRIANGLE_STRIP");
    let sweep = 400;
    for k in 0..1_000_000usize {
        if k % sweep == 0 {
            let c = PALETTE[(k / sweep) % PALETTE.len()];
            b.l(format!("glColor3f {} {} {}", f(c[0]), f(c[1]), f(c[2])));
        }
        let i = (k % sweep) as i32;
        let sweep_no = (k / sweep) as i32;
        // x goes 2..62 and back, y alternates across a band that moves with the sweep.
        let x = 2 + (i / 2) * 60 / (sweep as i32 / 2);
        let y0 = 4 + (sweep_no * 7) % 48;
        let y = if i % 2 == 0 { y0 } else { y0 + 8 };
        let x = if sweep_no % 2 == 0 { x } else { 64 - x };
        b.l(format!("glVertex2s {x} {y}"));
    }
    b.l("glEnd");
    b.get_error();
    out.push(b.finish());

    // 1×1 and 8192×8192 viewports.
    let mut b = Builder::new(
        "extreme/geometry/window-1x1",
        Class::Exact,
        "a 1×1 framebuffer: a triangle covering the only pixel centre, then one that misses it, then one whose edge passes exactly through it",
        1,
        1,
    );
    b.clear(BG);
    b.pixel_ortho();
    tri(
        &mut b,
        pal(0),
        [[-1.0, -1.0, 0.0], [2.0, -1.0, 0.0], [0.5, 2.0, 0.0]],
    );
    tri(
        &mut b,
        pal(1),
        [[0.6, 0.6, 0.0], [1.0, 0.6, 0.0], [1.0, 1.0, 0.0]],
    );
    tri(
        &mut b,
        pal(2),
        [[0.5, -1.0, 0.0], [2.0, -1.0, 0.0], [0.5, 2.0, 0.0]],
    );
    b.l("glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE");
    out.push(b.finish());

    let mut b = Builder::new(
        "extreme/geometry/viewport-1x1",
        Class::Exact,
        "glViewport(20, 30, 1, 1) on a 64×64 window: a quad filling NDC covers exactly one pixel; glViewport(0, 0, 0, 0) draws nothing",
        64,
        64,
    );
    b.clear(BG);
    unit(&mut b);
    b.l("glViewport 20 30 1 1");
    b.rect(-1.0, -1.0, 1.0, 1.0, 0.0, pal(0));
    b.l("glViewport 40 10 1 1");
    b.rect(-0.2, -0.2, 1.0, 1.0, 0.0, pal(1));
    b.l("glViewport 50 50 1 1");
    b.rect(0.1, 0.1, 1.0, 1.0, 0.0, pal(2));
    b.l("glViewport 0 0 0 0");
    b.rect(-1.0, -1.0, 1.0, 1.0, 0.0, pal(3));
    b.l("glGetIntegerv GL_VIEWPORT");
    out.push(b.finish());

    let mut b = Builder::new(
        "extreme/geometry/viewport-8192",
        Class::Exact,
        "glViewport(-4064, -4064, 8192, 8192) on a 64×64 window (one NDC unit is 4096 pixels): triangles 0.01 NDC across land on pixel positions; then a viewport larger than GL_MAX_VIEWPORT_DIMS is clamped (GL 1.5 section 2.11.1) and queried",
        64,
        64,
    );
    b.clear(BG);
    unit(&mut b);
    b.l("glViewport -4064 -4064 8192 8192");
    for k in 0..6 {
        let x = -0.0075 + 0.0025 * k as f32;
        tri(
            &mut b,
            pal(k),
            [
                [x, -0.0075, 0.0],
                [x + 0.002, -0.0075, 0.0],
                [x + 0.001, 0.0075, 0.0],
            ],
        );
    }
    b.l("glGetIntegerv GL_VIEWPORT");
    b.l("glViewport 0 0 100000 100000");
    b.l("glGetIntegerv GL_VIEWPORT");
    b.l("glGetIntegerv GL_MAX_VIEWPORT_DIMS");
    b.l("glViewport 0 0 16384 16384");
    tri(
        &mut b,
        pal(7),
        [[-1.0, -1.0, 0.0], [-0.995, -1.0, 0.0], [-1.0, -0.995, 0.0]],
    );
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// lighting/

/// A lit sphere of radius 0.8 (12 stacks × 16 slices of GL_QUADS) with normals of
/// length `normal_len` (written as `normal_lit`).
fn lit_sphere(b: &mut Builder, normal_len: &str) {
    let (stacks, slices) = (12, 16);
    let point = |i: usize, j: usize| -> [f32; 3] {
        let phi = std::f32::consts::PI * i as f32 / stacks as f32;
        let theta = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
        let q = |v: f32| (v * 4096.0).round() / 4096.0;
        [
            q(phi.sin() * theta.cos()),
            q(phi.sin() * theta.sin()),
            q(phi.cos()),
        ]
    };
    b.l("glBegin GL_QUADS");
    for i in 0..stacks {
        for j in 0..slices {
            for (a, c) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let n = point(a, c);
                b.l(format!("glNormal3f {}", scale_normal(n, normal_len)));
                b.v3([n[0] * 0.8, n[1] * 0.8, n[2] * 0.8]);
            }
        }
    }
    b.l("glEnd");
}

/// The normal `n` scaled by `len` ("0", "1", "1e30"), as three literals.
fn scale_normal(n: [f32; 3], len: &str) -> String {
    match len {
        "1" => format!("{} {} {}", f(n[0]), f(n[1]), f(n[2])),
        "0" => "0 0 0".to_string(),
        _ => {
            let s: f32 = len.parse().unwrap_or(1.0);
            format!("{} {} {}", lit(n[0] * s), lit(n[1] * s), lit(n[2] * s))
        }
    }
}

/// A finely divided square in the plane z = 0 (normal +z), [-1, 1]², 16 × 16 quads.
fn lit_plane(b: &mut Builder) {
    let n = 16;
    b.l("glNormal3f 0 0 1");
    b.l("glBegin GL_QUADS");
    for i in 0..n {
        for j in 0..n {
            let x0 = -1.0 + 2.0 * i as f32 / n as f32;
            let y0 = -1.0 + 2.0 * j as f32 / n as f32;
            let d = 2.0 / n as f32;
            b.v3([x0, y0, 0.0])
                .v3([x0 + d, y0, 0.0])
                .v3([x0 + d, y0 + d, 0.0])
                .v3([x0, y0 + d, 0.0]);
        }
    }
    b.l("glEnd");
}

/// One lighting case: the sphere or the plane under `setup`.
fn lit_case(name: &str, about: &str, plane: bool, normal_len: &str, setup: &[&str]) -> GenCase {
    let mut b = Builder::new(
        &format!("extreme/lighting/{name}"),
        Class::Shaded,
        about,
        64,
        64,
    );
    b.clear(BG);
    b.ortho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glShadeModel GL_SMOOTH");
    for s in setup {
        b.l(*s);
    }
    if plane {
        lit_plane(&mut b);
    } else {
        lit_sphere(&mut b, normal_len);
    }
    b.get_error();
    b.finish()
}

const SPEC: &str = "glMaterialfv GL_FRONT GL_SPECULAR {1 1 1 1}";
const LIGHT_OBLIQUE: &str = "glLightfv GL_LIGHT0 GL_POSITION {0.5 0.6 1 0}";

fn lighting() -> Vec<GenCase> {
    let spec10 = "glMaterialf GL_FRONT GL_SHININESS 10";
    let ambient = "glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.3 0.2 0.1 1}";
    let spot_above = "glLightfv GL_LIGHT0 GL_POSITION {0 0 1 1}";
    let spot_down = "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {0 0 -1}";
    let spot_oblique = "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {0.3 0.2 -1}";
    vec![
        lit_case("normal-zero", "zero-length normals without GL_NORMALIZE: N·L = N·H = 0 everywhere, only the ambient and emission terms remain", false, "0", &[SPEC, spec10, LIGHT_OBLIQUE, ambient, "glMaterialfv GL_FRONT GL_EMISSION {0.1 0 0.2 1}"]),
        lit_case("normal-zero-normalize", "zero-length normals with GL_NORMALIZE: normalizing the zero vector (GL 1.5 section 2.11.3 divides by its length 0)", false, "0", &["glEnable GL_NORMALIZE", SPEC, spec10, LIGHT_OBLIQUE, ambient]),
        lit_case("normal-1e30", "normals 1e30 long without GL_NORMALIZE: N·L is huge, diffuse and specular saturate where N·L > 0 and vanish where it is negative", false, "1e30", &[SPEC, spec10, LIGHT_OBLIQUE, ambient]),
        lit_case("shininess-0", "shininess 0: the specular term is (N·H)^0 = 1 wherever N·L > 0, and 0 where N·L <= 0 (the factor f_i of GL 1.5 section 2.14.1)", false, "1", &[SPEC, "glMaterialf GL_FRONT GL_SHININESS 0", "glLightfv GL_LIGHT0 GL_POSITION {1 0.2 0.3 0}", "glMaterialfv GL_FRONT GL_DIFFUSE {0.2 0.2 0.6 1}"]),
        lit_case("shininess-128", "shininess 128, the largest allowed: a highlight a few pixels wide", false, "1", &[SPEC, "glMaterialf GL_FRONT GL_SHININESS 128", LIGHT_OBLIQUE]),
        lit_case("spot-cutoff-0", "spot cutoff 0: only a vertex exactly on the spot axis could be lit (v·d >= cos 0 = 1)", true, "1", &[spot_above, spot_down, "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 0"]),
        lit_case("spot-cutoff-90", "spot cutoff 90 with an oblique direction: a half-space", true, "1", &[spot_above, spot_oblique, "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 90"]),
        lit_case("spot-cutoff-180-exponent-128", "spot cutoff 180 (no spot) with exponent 128: the exponent has no effect", true, "1", &[spot_above, spot_oblique, "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 128", "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 180"]),
        lit_case("spot-exponent-0", "spot cutoff 60, exponent 0: a sharp-edged disc of constant spot factor 1", true, "1", &[spot_above, spot_oblique, "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 60", "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 0"]),
        lit_case("spot-exponent-128", "spot cutoff 60, exponent 128: (v·d)^128 fades within a few degrees of the axis", true, "1", &[spot_above, spot_down, "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 60", "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 128"]),
        lit_case("attenuation-1e6", "constant attenuation 1e6 on a local light: its contribution is 1e-6 of the unattenuated one, so only the ambient terms show", true, "1", &["glLightfv GL_LIGHT0 GL_POSITION {0.2 0.3 0.5 1}", "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION 1e6", ambient]),
        lit_case("attenuation-quadratic-1e6", "quadratic attenuation 1e6 with constant 0: 1/(1e6 d^2) is below 1/255 except within a thousandth of the light", true, "1", &["glLightfv GL_LIGHT0 GL_POSITION {0.2 0.3 0.001 1}", "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION 0", "glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION 1e6", ambient]),
        lit_case("light-inside-sphere", "a local light at the centre of the sphere: every front vertex has N·L < 0 and gets only ambient light", false, "1", &["glLightfv GL_LIGHT0 GL_POSITION {0 0 0 1}", SPEC, spec10, ambient]),
        lit_case("light-on-vertex", "a local light exactly at a vertex of the plane: the vector to the light is zero there and lights nothing", true, "1", &["glLightfv GL_LIGHT0 GL_POSITION {0 0 0 1}", SPEC, spec10]),
        lit_case("n-dot-l-zero", "a directional light perpendicular to the plane's normal (N·L exactly 0) with a white specular material and shininess 0: f_i = 0, so neither diffuse nor specular light", true, "1", &["glLightfv GL_LIGHT0 GL_POSITION {1 0 0 0}", SPEC, "glMaterialf GL_FRONT GL_SHININESS 0", ambient]),
        lit_case("n-dot-l-zero-local-viewer", "N·L exactly 0 with GL_LIGHT_MODEL_LOCAL_VIEWER and shininess 1", true, "1", &["glLightfv GL_LIGHT0 GL_POSITION {0 1 0 0}", SPEC, "glMaterialf GL_FRONT GL_SHININESS 1", "glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 1"]),
        lit_case("n-dot-l-grazing", "a directional light grazing the sphere from behind (N·L slightly positive only on a thin rim) with shininess 0", false, "1", &["glLightfv GL_LIGHT0 GL_POSITION {0 0.2 -1 0}", SPEC, "glMaterialf GL_FRONT GL_SHININESS 0"]),
    ]
}

// ---------------------------------------------------------------------------------
// values/

/// A valid call of every modelled function with a float argument; the generator puts
/// NaN, +Inf and -Inf in each float argument (or array element) in turn. Functions
/// that are legal only inside glBegin/glEnd (vertices) are marked with `true`.
const FLOAT_CALLS: &[(&str, &str, bool)] = &[
    ("vertex", "glVertex2f 0.5 0.5", true),
    ("vertex", "glVertex3f 0.5 0.5 0", true),
    ("vertex", "glVertex4f 0.5 0.5 0 1", true),
    ("vertex", "glVertex2d 0.5 0.5", true),
    ("vertex", "glVertex3d 0.5 0.5 0", true),
    ("vertex", "glVertex4d 0.5 0.5 0 1", true),
    ("vertex", "glVertex2fv {0.5 0.5}", true),
    ("vertex", "glVertex3fv {0.5 0.5 0}", true),
    ("vertex", "glVertex4fv {0.5 0.5 0 1}", true),
    ("vertex", "glVertex2dv {0.5 0.5}", true),
    ("vertex", "glVertex3dv {0.5 0.5 0}", true),
    ("vertex", "glVertex4dv {0.5 0.5 0 1}", true),
    ("attribs", "glNormal3f 0 0 1", true),
    ("attribs", "glNormal3d 0 0 1", true),
    ("attribs", "glNormal3fv {0 0 1}", true),
    ("attribs", "glNormal3dv {0 0 1}", true),
    ("attribs", "glColor3f 1 0.5 0", true),
    ("attribs", "glColor4f 1 0.5 0 1", true),
    ("attribs", "glColor3d 1 0.5 0", true),
    ("attribs", "glColor4d 1 0.5 0 1", true),
    ("attribs", "glColor3fv {1 0.5 0}", true),
    ("attribs", "glColor4fv {1 0.5 0 1}", true),
    ("attribs", "glColor3dv {1 0.5 0}", true),
    ("attribs", "glColor4dv {1 0.5 0 1}", true),
    ("attribs", "glTexCoord2f 0.5 0.5", true),
    (
        "matrix",
        "glLoadMatrixf {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}",
        false,
    ),
    (
        "matrix",
        "glLoadMatrixd {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}",
        false,
    ),
    (
        "matrix",
        "glMultMatrixf {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}",
        false,
    ),
    (
        "matrix",
        "glMultMatrixd {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}",
        false,
    ),
    ("matrix", "glTranslatef 0.1 0.1 0", false),
    ("matrix", "glTranslated 0.1 0.1 0", false),
    ("matrix", "glRotatef 10 0 0 1", false),
    ("matrix", "glRotated 10 0 0 1", false),
    ("matrix", "glScalef 1 1 1", false),
    ("matrix", "glScaled 1 1 1", false),
    ("projection", "glFrustum -1 1 -1 1 1 10", false),
    ("projection", "glOrtho -1 1 -1 1 -1 1", false),
    ("projection", "glDepthRange 0 1", false),
    ("projection", "glClipPlane GL_CLIP_PLANE0 {1 0 0 1}", false),
    ("projection", "gluPerspective 60 1 1 10", false),
    ("projection", "gluLookAt 0 0 1 0 0 0 0 1 0", false),
    ("projection", "gluOrtho2D -1 1 -1 1", false),
    ("projection", "gluPickMatrix 8 8 16 16 {0 0 16 16}", false),
    (
        "glu",
        "gluProject 0.5 0.5 0 {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1} {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1} {0 0 16 16}",
        false,
    ),
    (
        "glu",
        "gluUnProject 4 4 0.5 {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1} {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1} {0 0 16 16}",
        false,
    ),
    (
        "glu",
        "gluUnProject4 4 4 0.5 1 {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1} {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1} {0 0 16 16} 0 1",
        false,
    ),
    ("glu", "gluSphere 1 0.5 6 4", false),
    ("glu", "gluCylinder 1 0.5 0.25 0.5 6 2", false),
    ("glu", "gluDisk 1 0.1 0.5 6 2", false),
    ("glu", "gluPartialDisk 1 0.1 0.5 6 2 10 90", false),
    ("glut", "glutSolidSphere 0.5 6 4", false),
    ("glut", "glutWireSphere 0.5 6 4", false),
    ("glut", "glutSolidCone 0.5 0.5 6 2", false),
    ("glut", "glutWireCone 0.5 0.5 6 2", false),
    ("glut", "glutSolidCylinder 0.5 0.5 6 2", false),
    ("glut", "glutWireCylinder 0.5 0.5 6 2", false),
    ("glut", "glutSolidTorus 0.1 0.4 4 6", false),
    ("glut", "glutWireTorus 0.1 0.4 4 6", false),
    ("glut", "glutSolidCube 0.5", false),
    ("glut", "glutWireCube 0.5", false),
    ("glut", "glutSolidTeapot 0.3", false),
    ("glut", "glutWireTeapot 0.3", false),
    ("glut", "glutSolidTeacup 0.5", false),
    ("glut", "glutWireTeacup 0.5", false),
    ("glut", "glutSolidTeaspoon 0.5", false),
    ("glut", "glutWireTeaspoon 0.5", false),
    ("glut", "glutSolidSierpinskiSponge 1 {0 0 0} 0.5", false),
    ("glut", "glutWireSierpinskiSponge 1 {0 0 0} 0.5", false),
    ("light", "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 2", false),
    ("light", "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 45", false),
    (
        "light",
        "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION 1",
        false,
    ),
    (
        "light",
        "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 0.5",
        false,
    ),
    (
        "light",
        "glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION 0.5",
        false,
    ),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_AMBIENT {0.1 0.2 0.3 1}",
        false,
    ),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_DIFFUSE {0.1 0.2 0.3 1}",
        false,
    ),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_SPECULAR {0.1 0.2 0.3 1}",
        false,
    ),
    ("light", "glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0}", false),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_SPOT_DIRECTION {0 0 -1}",
        false,
    ),
    ("light", "glLightfv GL_LIGHT0 GL_SPOT_EXPONENT {2}", false),
    ("light", "glLightfv GL_LIGHT0 GL_SPOT_CUTOFF {45}", false),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_CONSTANT_ATTENUATION {1}",
        false,
    ),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_LINEAR_ATTENUATION {0.5}",
        false,
    ),
    (
        "light",
        "glLightfv GL_LIGHT0 GL_QUADRATIC_ATTENUATION {0.5}",
        false,
    ),
    (
        "light",
        "glLightModelf GL_LIGHT_MODEL_LOCAL_VIEWER 1",
        false,
    ),
    ("light", "glLightModelf GL_LIGHT_MODEL_TWO_SIDE 0", false),
    (
        "light",
        "glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.2 0.2 0.2 1}",
        false,
    ),
    (
        "light",
        "glLightModelfv GL_LIGHT_MODEL_LOCAL_VIEWER {0}",
        false,
    ),
    ("light", "glLightModelfv GL_LIGHT_MODEL_TWO_SIDE {0}", false),
    ("material", "glMaterialf GL_FRONT GL_SHININESS 10", true),
    ("material", "glMaterialf GL_BACK GL_SHININESS 10", true),
    (
        "material",
        "glMaterialfv GL_FRONT GL_AMBIENT {0.2 0.2 0.2 1}",
        true,
    ),
    (
        "material",
        "glMaterialfv GL_FRONT GL_DIFFUSE {0.8 0.8 0.8 1}",
        true,
    ),
    (
        "material",
        "glMaterialfv GL_FRONT GL_SPECULAR {0 0 0 1}",
        true,
    ),
    (
        "material",
        "glMaterialfv GL_FRONT GL_EMISSION {0 0 0 1}",
        true,
    ),
    (
        "material",
        "glMaterialfv GL_FRONT_AND_BACK GL_AMBIENT_AND_DIFFUSE {0.5 0.5 0.5 1}",
        true,
    ),
    (
        "material",
        "glMaterialfv GL_FRONT_AND_BACK GL_SHININESS {10}",
        true,
    ),
    ("raster", "glPointSize 2", false),
    ("raster", "glLineWidth 2", false),
    ("raster", "glPolygonOffset 1 1", false),
    ("raster", "glClearColor 0.2 0.2 0.2 1", false),
    ("raster", "glClearDepth 1", false),
    ("raster", "glAlphaFunc GL_GREATER 0.5", false),
    ("raster", "glBlendColor 0.2 0.4 0.6 0.8", false),
    ("raster", "glPixelStoref GL_PACK_SWAP_BYTES 0", false),
    ("rect", "glRectf -0.5 -0.5 0.5 0.5", false),
    ("rect", "glRectd -0.5 -0.5 0.5 0.5", false),
    ("rect", "glRectfv {-0.5 -0.5} {0.5 0.5}", false),
    ("rect", "glRectdv {-0.5 -0.5} {0.5 0.5}", false),
];

/// The spellings of the three non-finite values.
const NON_FINITE: [&str; 3] = ["nan", "inf", "-inf"];

/// The tokens of a call line (`{` and `}` as their own tokens).
fn tokens(line: &str) -> Vec<String> {
    line.replace('{', " { ")
        .replace('}', " } ")
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

/// The indices of the tokens of `line` that hold a float argument or a float array
/// element, by the function's signature.
fn float_slots(line: &str) -> Vec<usize> {
    let toks = tokens(line);
    let Some(sig) = signature(&toks[0]) else {
        return Vec::new();
    };
    let mut slots = Vec::new();
    let mut i = 1;
    for p in sig.params {
        match p {
            Param::Out(..) => {}
            Param::Array(e, _) => {
                // `{ v v v }`
                i += 1;
                while i < toks.len() && toks[i] != "}" {
                    if matches!(e, Elem::F32 | Elem::F64) {
                        slots.push(i);
                    }
                    i += 1;
                }
                i += 1;
            }
            Param::Float | Param::Double => {
                slots.push(i);
                i += 1;
            }
            _ => i += 1,
        }
    }
    slots
}

#[cfg(test)]
/// True when a signature takes a float by value or in an input array.
fn has_float_input(params: &[Param]) -> bool {
    params.iter().any(|p| {
        matches!(p, Param::Float | Param::Double)
            || matches!(p, Param::Array(Elem::F32 | Elem::F64, _))
    })
}

#[cfg(test)]
/// Every modelled function with a float input that [`FLOAT_CALLS`] does not cover
/// (empty: checked by a test).
pub(crate) fn uncovered_float_functions() -> Vec<&'static str> {
    SIGNATURES
        .iter()
        .filter(|s| has_float_input(s.params))
        .filter(|s| !FLOAT_CALLS.iter().any(|(_, l, _)| tokens(l)[0] == s.name))
        .map(|s| s.name)
        .collect()
}

/// Starts a values/ stream: cleared, then every colour and depth write masked.
fn masked(name: &str, about: &str) -> Builder {
    let mut b = Builder::new(name, Class::Exact, about, 16, 16);
    b.clear(BG);
    b.l("glColorMask GL_FALSE GL_FALSE GL_FALSE GL_FALSE");
    b.l("glDepthMask GL_FALSE");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.get_error();
    b
}

/// Draws a small lit triangle (writes masked), with `inside` among its vertices.
fn draw_with(b: &mut Builder, inside: &str) {
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex2f -0.5 -0.5").l("glVertex2f 0.5 -0.5");
    b.l(inside);
    b.l("glVertex2f 0 0.5");
    b.l("glEnd");
}

fn values() -> Vec<GenCase> {
    let mut out = Vec::new();
    let mut groups: Vec<&str> = FLOAT_CALLS.iter().map(|(g, _, _)| *g).collect();
    groups.dedup();
    for group in groups {
        let mut b = masked(
            &format!("extreme/values/nonfinite-{group}"),
            &format!("NaN, +Inf and -Inf in each float argument of the {group} functions in turn, each call followed by glGetError; drawing with every write masked. GL 1.5 section 2.1.1: a non-finite argument has an unspecified result but must not interrupt the GL, so only the error flag is compared"),
        );
        if group == "glu" {
            // The quadric the GLU drawing calls use.
            b.l("gluNewQuadric");
        }
        for (_, line, in_begin) in FLOAT_CALLS.iter().filter(|(g, _, _)| *g == group) {
            let toks = tokens(line);
            for slot in float_slots(line) {
                for bad in NON_FINITE {
                    let mut t = toks.clone();
                    t[slot] = bad.to_string();
                    let call = t.join(" ").replace("{ ", "{").replace(" }", "}");
                    if *in_begin {
                        draw_with(&mut b, &call);
                    } else {
                        b.l(&call);
                        b.get_error();
                        // Draw with the state it left, then restore the defaults.
                        draw_with(&mut b, "glVertex2f 0.2 0.2");
                        b.l(*line);
                    }
                    b.get_error();
                }
            }
            if !*in_begin {
                b.l(*line).get_error();
            }
        }
        // The projection group leaves matrices non-finite: reset before the next call.
        b.l("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT")
            .get_error();
        out.push(b.finish());
    }

    // Out-of-range enums: every enum parameter of every modelled function in turn.
    let mut b = masked(
        "extreme/values/enums-out-of-range",
        "every enum parameter of every modelled function given an unassigned value (0x1234), the largest value (0xFFFFFFFF) and a valid enum of the wrong kind (GL_TRIANGLES = 4, GL_LIGHT0 + 8), each call followed by glGetError: GL_INVALID_ENUM exactly where Mesa reports it.",
    );
    for sig in SIGNATURES {
        if sig.is_glu() || sig.name == "glGetError" {
            continue;
        }
        let Some(template) = valid_call(sig.name) else {
            continue;
        };
        let toks = tokens(&template);
        let enum_slots = enum_slots(&template);
        for slot in enum_slots {
            for bad in ["0x1234", "0xFFFFFFFF", "GL_TRIANGLES", "0x4008"] {
                let mut t = toks.clone();
                t[slot] = bad.to_string();
                let call = t.join(" ").replace("{ ", "{").replace(" }", "}");
                b.l(&call);
                b.get_error();
                if sig.name == "glBegin" {
                    b.l("glEnd").get_error();
                }
            }
            b.l(&template).get_error();
            if sig.name == "glBegin" {
                b.l("glEnd").get_error();
            }
        }
    }
    out.push(b.finish());

    // Sizes and counts out of range.
    let mut b = masked(
        "extreme/values/sizes-out-of-range",
        "sizes and integer arguments at their extremes: negative, zero and 2^31-1 viewport and scissor sizes, glReadPixels of negative or zero size or outside the window, glPointSize and glLineWidth of 1e-30 and 1e30, shininess, spot and attenuation values just beyond their ranges, each followed by glGetError and the state queried",
    );
    for line in [
        "glViewport 0 0 -1 -1",
        "glViewport 0 0 0 0",
        "glGetIntegerv GL_VIEWPORT",
        "glViewport 0 0 2147483647 2147483647",
        "glGetIntegerv GL_VIEWPORT",
        "glViewport 0 0 16 16",
        "glScissor 0 0 -2147483648 1",
        "glScissor -2147483648 -2147483648 2147483647 2147483647",
        "glGetIntegerv GL_SCISSOR_BOX",
        "glScissor 0 0 0 0",
        "glGetIntegerv GL_SCISSOR_BOX",
        "glReadPixels 0 0 -1 1 GL_RGBA GL_UNSIGNED_BYTE",
        "glReadPixels 0 0 1 -1 GL_RGBA GL_UNSIGNED_BYTE",
        "glReadPixels 0 0 0 0 GL_RGBA GL_UNSIGNED_BYTE",
        "glReadPixels 14 14 4 4 GL_RGBA GL_UNSIGNED_BYTE",
        "glReadPixels -2 -2 3 3 GL_RGBA GL_UNSIGNED_BYTE",
        "glPointSize 1e-30",
        "glGetFloatv GL_POINT_SIZE",
        "glPointSize 1e30",
        "glGetFloatv GL_POINT_SIZE",
        "glPointSize 1",
        "glLineWidth 1e-30",
        "glGetFloatv GL_LINE_WIDTH",
        "glLineWidth 1e30",
        "glGetFloatv GL_LINE_WIDTH",
        "glLineWidth 1",
        "glMaterialf GL_FRONT GL_SHININESS 128.00001",
        "glMaterialf GL_FRONT GL_SHININESS -0.00001",
        "glMaterialf GL_FRONT GL_SHININESS 1e30",
        "glGetMaterialfv GL_FRONT GL_SHININESS",
        "glLightf GL_LIGHT0 GL_SPOT_EXPONENT 128.00001",
        "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 90.00001",
        "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 179.99999",
        "glLightf GL_LIGHT0 GL_SPOT_CUTOFF -0",
        "glGetLightfv GL_LIGHT0 GL_SPOT_CUTOFF",
        "glLightf GL_LIGHT0 GL_SPOT_CUTOFF 180",
        "glLightf GL_LIGHT0 GL_CONSTANT_ATTENUATION -1e-30",
        "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 1e30",
        "glGetLightfv GL_LIGHT0 GL_LINEAR_ATTENUATION",
        "glLightf GL_LIGHT0 GL_LINEAR_ATTENUATION 0",
        "glLightModelf GL_LIGHT_MODEL_COLOR_CONTROL 1",
        "glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL 0",
        "glLighti GL_LIGHT0 GL_SPOT_CUTOFF 2147483647",
        "glLighti GL_LIGHT0 GL_SPOT_EXPONENT -2147483648",
        "glMateriali GL_FRONT GL_SHININESS 2147483647",
        "glLightiv GL_LIGHT0 GL_DIFFUSE {2147483647 -2147483648 0 1}",
        "glGetLightfv GL_LIGHT0 GL_DIFFUSE",
        "glMaterialiv GL_FRONT GL_AMBIENT {2147483647 -2147483648 0 1}",
        "glGetMaterialfv GL_FRONT GL_AMBIENT",
        "glLightModeliv GL_LIGHT_MODEL_AMBIENT {2147483647 -2147483648 0 1}",
        "glGetFloatv GL_LIGHT_MODEL_AMBIENT",
        "glClear 0xFFFFFFFF",
        "glClear 0",
        "glClearColor 1e30 -1e30 2 -2",
        "glGetFloatv GL_COLOR_CLEAR_VALUE",
        "glClearDepth 1e30",
        "glGetFloatv GL_DEPTH_CLEAR_VALUE",
        "glClearDepth -1e30",
        "glGetFloatv GL_DEPTH_CLEAR_VALUE",
        "glDepthRange -1e30 1e30",
        "glGetFloatv GL_DEPTH_RANGE",
        "glPolygonOffset 1e30 -1e30",
        "glGetFloatv GL_POLYGON_OFFSET_FACTOR",
        "glColor4ub 255 0 255 0",
        "glColor4f 1e30 -1e30 2 -2",
        "glGetFloatv GL_CURRENT_COLOR",
        "glNormal3b -128 127 0",
        "glGetFloatv GL_CURRENT_NORMAL",
        "glNormal3s -32768 32767 0",
        "glGetFloatv GL_CURRENT_NORMAL",
        "glNormal3i -2147483648 2147483647 0",
        "glGetFloatv GL_CURRENT_NORMAL",
        "glRotatef 1e30 0 0 1",
        "glRotatef 45 0 0 0",
        "glGetFloatv GL_MODELVIEW_MATRIX",
        "glLoadIdentity",
        "glEnable GL_CLIP_PLANE0",
        "glClipPlane GL_CLIP_PLANE0 {1e300 0 0 1e300}",
        "glGetClipPlane GL_CLIP_PLANE0",
        "glDisable GL_CLIP_PLANE0",
    ] {
        b.l(line);
        b.get_error();
    }
    draw_with(&mut b, "glVertex2f 0.1 0.1");
    b.get_error();
    out.push(b.finish());
    out
}

/// A valid call of the function `name`, or `None` for functions the enum sweep skips.
fn valid_call(name: &str) -> Option<String> {
    let from_floats = FLOAT_CALLS
        .iter()
        .find(|(_, l, _)| tokens(l)[0] == name)
        .map(|(_, l, _)| l.to_string());
    let line = match name {
        "glBegin" => "glBegin GL_TRIANGLES",
        "glMatrixMode" => "glMatrixMode GL_MODELVIEW",
        "glLighti" => "glLighti GL_LIGHT0 GL_SPOT_EXPONENT 2",
        "glLightiv" => "glLightiv GL_LIGHT0 GL_DIFFUSE {1 1 1 1}",
        "glLightModeli" => "glLightModeli GL_LIGHT_MODEL_TWO_SIDE 0",
        "glLightModeliv" => "glLightModeliv GL_LIGHT_MODEL_TWO_SIDE {0}",
        "glMateriali" => "glMateriali GL_FRONT GL_SHININESS 10",
        "glMaterialiv" => "glMaterialiv GL_FRONT GL_DIFFUSE {1 1 1 1}",
        "glColorMaterial" => "glColorMaterial GL_FRONT_AND_BACK GL_AMBIENT_AND_DIFFUSE",
        "glShadeModel" => "glShadeModel GL_SMOOTH",
        "glCullFace" => "glCullFace GL_BACK",
        "glFrontFace" => "glFrontFace GL_CCW",
        "glPolygonMode" => "glPolygonMode GL_FRONT_AND_BACK GL_FILL",
        "glHint" => "glHint GL_PERSPECTIVE_CORRECTION_HINT GL_DONT_CARE",
        "glDepthFunc" => "glDepthFunc GL_LESS",
        "glBlendFunc" => "glBlendFunc GL_ONE GL_ZERO",
        "glReadPixels" => "glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE",
        "glEnable" => "glEnable GL_DEPTH_TEST",
        "glDisable" => "glDisable GL_BLEND",
        "glIsEnabled" => "glIsEnabled GL_DEPTH_TEST",
        "glGetFloatv" => "glGetFloatv GL_CURRENT_COLOR",
        "glGetDoublev" => "glGetDoublev GL_CURRENT_COLOR",
        "glGetIntegerv" => "glGetIntegerv GL_VIEWPORT",
        "glGetBooleanv" => "glGetBooleanv GL_DEPTH_TEST",
        "glGetLightfv" => "glGetLightfv GL_LIGHT0 GL_DIFFUSE",
        "glGetMaterialfv" => "glGetMaterialfv GL_FRONT GL_DIFFUSE",
        "glGetClipPlane" => "glGetClipPlane GL_CLIP_PLANE0",
        _ => return from_floats,
    };
    Some(line.to_string())
}

/// The token indices of `line` that hold an enum argument.
fn enum_slots(line: &str) -> Vec<usize> {
    let toks = tokens(line);
    let Some(sig) = signature(&toks[0]) else {
        return Vec::new();
    };
    let mut slots = Vec::new();
    let mut i = 1;
    for p in sig.params {
        match p {
            Param::Out(..) => {}
            Param::Array(..) => {
                i += 1;
                while i < toks.len() && toks[i] != "}" {
                    i += 1;
                }
                i += 1;
            }
            Param::Enum => {
                slots.push(i);
                i += 1;
            }
            _ => i += 1,
        }
    }
    slots
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_with_a_float_argument_is_swept() {
        assert_eq!(uncovered_float_functions(), Vec::<&str>::new());
    }

    #[test]
    fn float_slots_follow_the_signature() {
        assert_eq!(float_slots("glVertex3f 1 2 3"), vec![1, 2, 3]);
        assert_eq!(
            float_slots("glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0}"),
            vec![4, 5, 6, 7]
        );
        assert_eq!(
            float_slots("glClipPlane GL_CLIP_PLANE0 {1 0 0 1}"),
            vec![3, 4, 5, 6]
        );
        assert_eq!(
            enum_slots("glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0}"),
            vec![1, 2]
        );
        assert_eq!(
            enum_slots("glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE"),
            vec![5, 6]
        );
    }

    #[test]
    fn every_case_parses_and_names_its_class() {
        for c in cases() {
            assert!(c.name.starts_with("extreme/"), "{}", c.name);
            minigl::glt::parse(&c.text, &c.name).unwrap_or_else(|e| panic!("{e}"));
        }
    }

    #[test]
    fn the_million_vertex_case_has_a_million_vertices() {
        let c = cases()
            .into_iter()
            .find(|c| c.name == "extreme/geometry/million-vertices")
            .expect("the case exists");
        let n = c.text.lines().filter(|l| l.starts_with("glVertex")).count();
        assert_eq!(n, 1_000_000);
    }
}
