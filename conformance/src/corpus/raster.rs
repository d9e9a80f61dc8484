//! Rasterization and per-fragment areas: the tie rule (`tie/`), additive fans (`fans/`),
//! depth (`depth/`), scissor, masks, blending, polygon offset, culling, viewport and
//! depth range, and clipping (`clip/`).

use super::{d, f, reasons, rgba, Builder, GenCase, Rng, BG, PALETTE};
use crate::compare::Class;

pub(crate) fn cases(seed: u64) -> Vec<GenCase> {
    let mut out = Vec::new();
    out.extend(tie(seed));
    out.extend(fans(seed));
    out.extend(depth(seed));
    out.extend(scissor());
    out.extend(masks());
    out.extend(blend());
    out.extend(offset());
    out.extend(cull());
    out.extend(viewport());
    out.extend(clip());
    out
}

/// The additive colour of the counting cases: 8-bit (64, 32, 16, 1), so a pixel hit
/// twice shows 128 in red and 2 in alpha.
const COUNT_COLOR: [f32; 4] = [0.25, 0.125, 0.0625, 1.0 / 255.0];

fn additive(b: &mut Builder) {
    b.l("glEnable GL_BLEND");
    b.l("glBlendFunc GL_ONE GL_ONE");
    b.color4(COUNT_COLOR);
}

// ---------------------------------------------------------------------------------
// tie/

fn tie(seed: u64) -> Vec<GenCase> {
    let mut out = Vec::new();
    // Random triangles with vertices on pixel corners, pixel centres, or both.
    for (kind, about) in [
        ("corners", "on pixel corners (integer window coordinates)"),
        (
            "centres",
            "on pixel centres (k + 0.5), so edges pass through sample points",
        ),
        ("mixed", "on corners, centres and quarter pixels"),
    ] {
        for n in 0..4 {
            let name = format!("tie/random-{kind}-{n:02}");
            let mut r = Rng::new(seed, &name);
            let mut b = Builder::new(
                &name,
                Class::Exact,
                &format!(
                    "seeded random flat triangles (both windings, no culling) with vertices \
                     {about}: pins the tie rule of polygon rasterization (GL 1.5 section 3.5.1)"
                ),
                64,
                64,
            );
            b.clear(BG).pixel_ortho();
            b.l("glShadeModel GL_FLAT");
            // A coordinate on the lattice of this kind: integer part plus a fraction.
            let lattice = |r: &mut Rng, base: i64| -> f32 {
                let frac = match kind {
                    "corners" => 0.0,
                    "centres" => 0.5,
                    _ => [0.0, 0.25, 0.5, 0.75][r.range(0, 4) as usize],
                };
                base as f32 + frac
            };
            b.l("glBegin GL_TRIANGLES");
            for t in 0..14 {
                b.color3(PALETTE[t % PALETTE.len()]);
                let (cx, cy) = (r.range(-4, 68), r.range(-4, 68));
                for _ in 0..3 {
                    let (dx, dy) = (r.range(-20, 21), r.range(-20, 21));
                    let x = lattice(&mut r, cx + dx);
                    let y = lattice(&mut r, cy + dy);
                    b.v2(x, y);
                }
            }
            b.l("glEnd");
            out.push(b.finish());
        }
    }
    // Meshes: a partition of the plane into triangles, drawn with additive blending so
    // a pixel shared by two triangles (or by none) shows.
    for (kind, prim, jitter) in [
        ("grid-triangles", "GL_TRIANGLES", 0.0f32),
        ("jitter-corners", "GL_TRIANGLES", 1.0),
        ("jitter-centres", "GL_TRIANGLES", 0.5),
        ("jitter-subpixel", "GL_TRIANGLES", 1.0 / 256.0),
        ("strips", "GL_TRIANGLE_STRIP", 1.0),
        ("quads", "GL_QUADS", 1.0),
        ("quad-strips", "GL_QUAD_STRIP", 0.5),
        ("polygons", "GL_POLYGON", 1.0),
    ] {
        let name = format!("tie/mesh-{kind}");
        let mut r = Rng::new(seed, &name);
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!(
                "a {prim} mesh partitioning the window (and beyond it), vertices jittered on \
                 a grid of {} pixel, additive blending: every pixel must be hit exactly once",
                if jitter == 0.0 { 8.0 } else { jitter }
            ),
            64,
            64,
        );
        b.clear([0.0, 0.0, 0.0, 0.0]).pixel_ortho();
        additive(&mut b);
        // Grid vertices at multiples of 8 from -8 to 72, interior ones jittered.
        let n = 11usize;
        let mut grid = vec![[0f32; 2]; n * n];
        for j in 0..n {
            for i in 0..n {
                let mut p = [i as f32 * 8.0 - 8.0 + 0.0, j as f32 * 8.0 - 8.0];
                if i > 0 && i < n - 1 && j > 0 && j < n - 1 && jitter > 0.0 {
                    let steps = (2.0 / jitter) as i64;
                    p[0] += r.range(-steps, steps + 1) as f32 * jitter;
                    p[1] += r.range(-steps, steps + 1) as f32 * jitter;
                }
                grid[j * n + i] = p;
            }
        }
        let g = |i: usize, j: usize| grid[j * n + i];
        match prim {
            "GL_TRIANGLES" => {
                b.l("glBegin GL_TRIANGLES");
                for j in 0..n - 1 {
                    for i in 0..n - 1 {
                        let (p00, p10, p01, p11) =
                            (g(i, j), g(i + 1, j), g(i, j + 1), g(i + 1, j + 1));
                        let tris = if (i + j) % 2 == 0 {
                            [[p00, p10, p11], [p00, p11, p01]]
                        } else {
                            [[p00, p10, p01], [p10, p11, p01]]
                        };
                        for t in tris {
                            for p in t {
                                b.v2(p[0], p[1]);
                            }
                        }
                    }
                }
                b.l("glEnd");
            }
            "GL_TRIANGLE_STRIP" | "GL_QUAD_STRIP" => {
                for j in 0..n - 1 {
                    b.l(format!("glBegin {prim}"));
                    for i in 0..n {
                        let (lo, hi) = (g(i, j), g(i, j + 1));
                        if prim == "GL_TRIANGLE_STRIP" {
                            b.v2(hi[0], hi[1]).v2(lo[0], lo[1]);
                        } else {
                            b.v2(lo[0], lo[1]).v2(hi[0], hi[1]);
                        }
                    }
                    b.l("glEnd");
                }
            }
            _ => {
                let per_quad = prim == "GL_POLYGON";
                if !per_quad {
                    b.l(format!("glBegin {prim}"));
                }
                for j in 0..n - 1 {
                    for i in 0..n - 1 {
                        if per_quad {
                            b.l("glBegin GL_POLYGON");
                        }
                        for p in [g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)] {
                            b.v2(p[0], p[1]);
                        }
                        if per_quad {
                            b.l("glEnd");
                        }
                    }
                }
                if !per_quad {
                    b.l("glEnd");
                }
            }
        }
        out.push(b.finish());
    }
    out
}

// ---------------------------------------------------------------------------------
// fans/

fn fans(seed: u64) -> Vec<GenCase> {
    let mut out = Vec::new();
    for (kind, centre, about) in [
        ("on-screen", [50.3f32, 70.6], "a centre inside the window"),
        ("off-screen", [-20.0, 150.0], "a centre outside the window"),
        ("pixel-centre", [64.5, 64.5], "the centre on a pixel centre"),
        ("pixel-corner", [64.0, 64.0], "the centre on a pixel corner"),
        ("thin", [100.25, 20.75], "many thin triangles"),
    ] {
        let name = format!("fans/walk-{kind}");
        let mut r = Rng::new(seed, &name);
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!(
                "a GL_TRIANGLE_FAN closing a full turn, rim vertices walking off screen at \
                 random radii, {about}; additive blending (glBlendFunc(GL_ONE, GL_ONE)), so \
                 every pixel inside is hit exactly once"
            ),
            128,
            128,
        );
        b.clear([0.0, 0.0, 0.0, 0.0]).pixel_ortho();
        additive(&mut b);
        let count = if kind == "thin" { 120 } else { 28 };
        let mut angles: Vec<f32> = (0..count).map(|_| r.float(0.0, 1.0)).collect();
        angles.sort_by(f32::total_cmp);
        let base = angles[0];
        b.l("glBegin GL_TRIANGLE_FAN");
        b.v2(centre[0], centre[1]);
        let rim: Vec<[f32; 2]> = angles
            .iter()
            .map(|a| {
                let t = (a - base) * std::f32::consts::TAU;
                let radius = r.float(20.0, 170.0);
                [centre[0] + radius * t.cos(), centre[1] + radius * t.sin()]
            })
            .collect();
        for p in rim.iter().chain(rim.first()) {
            b.v2(p[0], p[1]);
        }
        b.l("glEnd");
        out.push(b.finish());
    }
    // A fan under perspective that crosses the near plane.
    let name = "fans/walk-perspective-near";
    let mut r = Rng::new(seed, name);
    let mut b = Builder::new(
        name,
        Class::Exact,
        "a GL_TRIANGLE_FAN on a tilted plane under glFrustum, part of it behind the near \
         plane, additive blending: near-plane clipping must keep the fan a partition",
        128,
        128,
    );
    b.clear([0.0, 0.0, 0.0, 0.0]);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("glFrustum -0.5 0.5 -0.5 0.5 1 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glTranslatef 0.1 -0.6 -1.6").l("glRotatef -70 1 0 0");
    additive(&mut b);
    b.l("glBegin GL_TRIANGLE_FAN");
    b.v3([0.05, 0.1, 0.0]);
    let rim: Vec<[f32; 3]> = (0..24)
        .map(|k| {
            let t = k as f32 / 24.0 * std::f32::consts::TAU;
            let radius = r.float(0.8, 3.0);
            [0.05 + radius * t.cos(), 0.1 + radius * t.sin(), 0.0]
        })
        .collect();
    for p in rim.iter().chain(rim.first()) {
        b.v3(*p);
    }
    b.l("glEnd");
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// depth/

use crate::diff::generator::COMPARISONS as DEPTH_FUNCS;

/// Draws the depth scene: slanted quad, the same quad again (ties), a counter-slanted
/// triangle, and a quad at window depth 0.5 (the clear depth).
fn depth_scene(b: &mut Builder) {
    b.note("slanted quad, window depth 0.05 at the left to 0.95 at the right");
    b.color3([1.0, 0.0, 0.0]);
    let quad = [
        [-0.9, -0.9, 0.9],
        [0.3, -0.9, -0.9],
        [0.3, 0.5, -0.9],
        [-0.9, 0.5, 0.9],
    ];
    b.l("glBegin GL_QUADS");
    for p in quad {
        b.v3(p);
    }
    b.l("glEnd");
    b.note("the same quad again: every fragment ties with the first");
    b.color3([0.0, 1.0, 0.0]);
    b.l("glBegin GL_QUADS");
    for p in quad {
        b.v3(p);
    }
    b.l("glEnd");
    b.note("a triangle slanted the other way, crossing the quad");
    b.color3([0.0, 0.0, 1.0]);
    b.l("glBegin GL_TRIANGLES");
    b.v3([-0.2, -0.6, -0.8])
        .v3([0.95, -0.3, 0.9])
        .v3([0.2, 0.95, 0.0]);
    b.l("glEnd");
    b.note("a quad at window depth 0.5, the clear depth");
    b.rect(-0.6, 0.6, 0.9, 0.9, 0.0, [1.0, 1.0, 0.0, 1.0]);
}

fn depth(seed: u64) -> Vec<GenCase> {
    let mut out = Vec::new();
    for func in DEPTH_FUNCS {
        let name = format!("depth/func-{}", func[3..].to_ascii_lowercase());
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!(
                "glDepthFunc({func}) over a depth buffer cleared to 0.5: a slanted quad, \
                 the same quad again (ties), a crossing triangle and a quad at depth 0.5"
            ),
            64,
            64,
        );
        b.l("glClearDepth 0.5");
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glEnable GL_DEPTH_TEST");
        b.l(format!("glDepthFunc {func}"));
        depth_scene(&mut b);
        out.push(b.finish());
    }
    let mut b = Builder::new(
        "depth/test-disabled",
        Class::Exact,
        "glDepthFunc(GL_NEVER) with GL_DEPTH_TEST disabled: everything is drawn in order",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glDepthFunc GL_NEVER");
    depth_scene(&mut b);
    out.push(b.finish());

    for (clear, tag) in [(0.0, "0"), (0.25, "0.25"), (1.0, "1")] {
        let name = format!("depth/clear-depth-{}", tag.replace('.', "_"));
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!("glClearDepth({tag}) then GL_LESS and GL_GREATER draws against it"),
            64,
            64,
        );
        b.l(format!("glClearDepth {}", d(clear)));
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glEnable GL_DEPTH_TEST");
        depth_scene(&mut b);
        b.l("glDepthFunc GL_GREATER");
        b.rect(-1.0, -1.0, -0.5, 1.0, -0.5, [0.0, 1.0, 1.0, 1.0]);
        b.rect(0.5, -1.0, 1.0, 1.0, 0.5, [1.0, 0.0, 1.0, 1.0]);
        out.push(b.finish());
    }

    let name = "depth/stairs";
    let mut r = Rng::new(seed, name);
    let mut b = Builder::new(
        name,
        Class::Exact,
        "seeded random overlapping slanted quads under GL_LEQUAL, drawn in random depth order",
        96,
        96,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glEnable GL_DEPTH_TEST").l("glDepthFunc GL_LEQUAL");
    for k in 0..16 {
        let (x0, y0) = (r.float(-1.2, 0.6), r.float(-1.2, 0.6));
        let (w, h) = (r.float(0.3, 1.0), r.float(0.3, 1.0));
        let (za, zb) = (r.float(-0.95, 0.95), r.float(-0.95, 0.95));
        b.color3(PALETTE[k % PALETTE.len()]);
        b.l("glBegin GL_QUADS");
        b.v3([x0, y0, za])
            .v3([x0 + w, y0, zb])
            .v3([x0 + w, y0 + h, zb])
            .v3([x0, y0 + h, za]);
        b.l("glEnd");
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "depth/perspective-intersect",
        Class::Exact,
        "two flat quads intersecting under gluPerspective with GL_LESS: the intersection line \
         decided by perspective-correct depth",
        96,
        96,
    );
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION").l("glLoadIdentity");
    b.l("gluPerspective 50 1 0.5 20");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glTranslatef 0 0 -4").l("glRotatef 30 0 1 0");
    b.color3([1.0, 0.6, 0.2]);
    b.l("glBegin GL_QUADS");
    b.v3([-1.5, -1.0, 0.0])
        .v3([1.5, -1.0, 0.0])
        .v3([1.5, 1.0, 0.0])
        .v3([-1.5, 1.0, 0.0]);
    b.l("glEnd");
    b.l("glRotatef 70 0 1 0");
    b.color3([0.4, 0.2, 1.0]);
    b.l("glBegin GL_QUADS");
    b.v3([-1.5, -0.8, 0.0])
        .v3([1.5, -0.8, 0.0])
        .v3([1.5, 0.8, 0.0])
        .v3([-1.5, 0.8, 0.0]);
    b.l("glEnd");
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// scissor/

fn scissor() -> Vec<GenCase> {
    let mut out = Vec::new();
    let full = |b: &mut Builder, c: [f32; 3]| {
        let (w, h) = (b.width() as f32, b.height() as f32);
        b.rect(-5.0, -5.0, w + 5.0, h + 5.0, 0.0, rgba(c));
    };
    let mut b = Builder::new(
        "scissor/draw",
        Class::Exact,
        "glScissor(10, 12, 30, 20) with GL_SCISSOR_TEST: a window-filling quad lands only in the box",
        64,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glScissor 10 12 30 20").l("glEnable GL_SCISSOR_TEST");
    full(&mut b, PALETTE[0]);
    out.push(b.finish());

    let mut b = Builder::new(
        "scissor/clear",
        Class::Exact,
        "glClear obeys the scissor box: two scissored clears in different colours, then an \
         unscissored quad",
        64,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glEnable GL_SCISSOR_TEST");
    b.l("glScissor 5 40 50 10");
    b.l("glClearColor 0 0.6 1 1")
        .l("glClear GL_COLOR_BUFFER_BIT");
    b.l("glScissor 30 3 20 50");
    b.l("glClearColor 1 0.4 0 1")
        .l("glClear GL_COLOR_BUFFER_BIT");
    b.l("glDisable GL_SCISSOR_TEST");
    b.rect(2.0, 2.0, 12.0, 30.0, 0.0, rgba(PALETTE[3]));
    out.push(b.finish());

    let mut b = Builder::new(
        "scissor/off-window",
        Class::Exact,
        "scissor boxes reaching past every window edge",
        64,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glEnable GL_SCISSOR_TEST");
    for (i, (x, y, w, h)) in [(-10, -5, 30, 30), (50, 40, 100, 100), (-3, 50, 200, 5)]
        .into_iter()
        .enumerate()
    {
        b.l(format!("glScissor {x} {y} {w} {h}"));
        full(&mut b, PALETTE[i + 1]);
    }
    out.push(b.finish());

    let mut b = Builder::new(
        "scissor/empty",
        Class::Exact,
        "zero-width and zero-height scissor boxes draw and clear nothing",
        64,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glEnable GL_SCISSOR_TEST");
    b.l("glScissor 10 10 0 30");
    full(&mut b, PALETTE[4]);
    b.l("glScissor 10 10 30 0");
    b.l("glClearColor 1 1 1 1").l("glClear GL_COLOR_BUFFER_BIT");
    full(&mut b, PALETTE[5]);
    out.push(b.finish());

    let mut b = Builder::new(
        "scissor/disabled",
        Class::Exact,
        "a scissor box set but GL_SCISSOR_TEST disabled (then enabled, then disabled again)",
        64,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glScissor 20 20 10 10");
    full(&mut b, PALETTE[6]);
    b.l("glEnable GL_SCISSOR_TEST");
    b.rect(0.0, 0.0, 64.0, 25.0, 0.0, rgba(PALETTE[7]));
    b.l("glDisable GL_SCISSOR_TEST");
    b.rect(0.0, 50.0, 64.0, 64.0, 0.0, rgba(PALETTE[8]));
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// mask/

fn masks() -> Vec<GenCase> {
    let mut out = Vec::new();
    for (tag, m) in [
        ("r", [1, 0, 0, 0]),
        ("g", [0, 1, 0, 0]),
        ("b", [0, 0, 1, 0]),
        ("a", [0, 0, 0, 1]),
        ("rgb", [1, 1, 1, 0]),
        ("none", [0, 0, 0, 0]),
        ("rb-ga", [1, 0, 1, 0]),
    ] {
        let mask = m
            .map(|v| if v == 1 { "GL_TRUE" } else { "GL_FALSE" })
            .join(" ");
        let name = format!("mask/color-{tag}");
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!(
                "glColorMask({mask}) on quads of several colours and alphas, and on a scissored clear"
            ),
            64,
            64,
        );
        b.clear([0.2, 0.4, 0.6, 0.8]).pixel_ortho();
        b.l(format!("glColorMask {mask}"));
        b.rect(4.0, 4.0, 40.0, 40.0, 0.0, [1.0, 1.0, 1.0, 1.0]);
        b.rect(20.0, 20.0, 60.0, 60.0, 0.0, [0.0, 0.0, 0.0, 0.0]);
        b.rect(10.0, 44.0, 30.0, 62.0, 0.0, [0.8, 0.2, 0.6, 0.4]);
        b.l("glEnable GL_SCISSOR_TEST").l("glScissor 44 2 18 16");
        b.l("glClearColor 1 0.6 0 0.2")
            .l("glClear GL_COLOR_BUFFER_BIT");
        out.push(b.finish());
    }

    let mut b = Builder::new(
        "mask/depth-false",
        Class::Exact,
        "glDepthMask(GL_FALSE): a near quad is drawn but does not write depth, so a far quad \
         drawn later still covers it; then the mask is restored",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glEnable GL_DEPTH_TEST");
    b.l("glDepthMask GL_FALSE");
    b.rect(-0.8, -0.8, 0.2, 0.2, 0.5, [1.0, 0.0, 0.0, 1.0]);
    b.rect(-0.5, -0.5, 0.5, 0.5, -0.5, [0.0, 1.0, 0.0, 1.0]);
    b.l("glDepthMask GL_TRUE");
    b.rect(0.0, 0.0, 0.9, 0.9, 0.5, [0.0, 0.0, 1.0, 1.0]);
    b.rect(0.3, 0.3, 1.0, 1.0, -0.5, [1.0, 1.0, 0.0, 1.0]);
    out.push(b.finish());

    let mut b = Builder::new(
        "mask/depth-clear",
        Class::Exact,
        "glClear(GL_DEPTH_BUFFER_BIT) with glDepthMask(GL_FALSE) leaves the depth buffer as it was",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glEnable GL_DEPTH_TEST");
    b.rect(-0.9, -0.9, 0.4, 0.4, 0.6, [1.0, 0.0, 0.0, 1.0]);
    b.l("glDepthMask GL_FALSE")
        .l("glClear GL_DEPTH_BUFFER_BIT")
        .l("glDepthMask GL_TRUE");
    b.rect(-0.5, -0.5, 0.9, 0.9, 0.0, [0.0, 1.0, 0.0, 1.0]);
    b.l("glClear GL_DEPTH_BUFFER_BIT");
    b.rect(0.2, -0.95, 0.95, 0.1, -0.8, [0.0, 0.0, 1.0, 1.0]);
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// blend/

const SRC_FACTORS: [&str; 9] = [
    "GL_ZERO",
    "GL_ONE",
    "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR",
    "GL_SRC_ALPHA",
    "GL_ONE_MINUS_SRC_ALPHA",
    "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA",
    "GL_SRC_ALPHA_SATURATE",
];

const DST_FACTORS: [&str; 8] = [
    "GL_ZERO",
    "GL_ONE",
    "GL_SRC_COLOR",
    "GL_ONE_MINUS_SRC_COLOR",
    "GL_SRC_ALPHA",
    "GL_ONE_MINUS_SRC_ALPHA",
    "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA",
];

fn blend() -> Vec<GenCase> {
    let mut out = Vec::new();
    for src in SRC_FACTORS {
        let name = format!(
            "blend/src-{}",
            src[3..].to_ascii_lowercase().replace('_', "-")
        );
        let mut b = Builder::new(
            &name,
            Class::Shaded,
            &format!(
                "glBlendFunc({src}, each of the 8 destination factors in its own column): two \
                 source colours over four background rows of different colours and alphas; \
                 blending arithmetic is fixed-point, hence SHADED"
            ),
            128,
            64,
        );
        b.clear([0.0, 0.0, 0.0, 0.0]).pixel_ortho();
        for (row, c) in [
            [0.2, 0.6, 1.0, 1.0],
            [1.0, 0.4, 0.2, 0.4],
            [0.6, 0.8, 0.0, 0.0],
            [0.4, 0.2, 0.8, 0.8],
        ]
        .into_iter()
        .enumerate()
        {
            let y = row as f32 * 16.0;
            b.rect(0.0, y, 128.0, y + 16.0, 0.0, c);
        }
        b.l("glEnable GL_BLEND");
        for (col, dst) in DST_FACTORS.into_iter().enumerate() {
            b.l(format!("glBlendFunc {src} {dst}"));
            let x = col as f32 * 16.0;
            b.rect(x, 0.0, x + 16.0, 40.0, 0.0, [0.8, 0.2, 0.6, 0.6]);
            b.rect(x, 40.0, x + 16.0, 64.0, 0.0, [0.4, 1.0, 0.2, 0.2]);
            b.rect(x + 4.0, 8.0, x + 12.0, 56.0, 0.0, [1.0, 1.0, 1.0, 1.0]);
        }
        out.push(b.finish());
    }

    let mut b = Builder::new(
        "blend/one-one-counts",
        Class::Exact,
        "glBlendFunc(GL_ONE, GL_ONE) of overlapping flat quads of small colours: integer sums, \
         saturating at 255",
        64,
        64,
    );
    b.clear([0.0, 0.0, 0.0, 0.0]).pixel_ortho();
    additive(&mut b);
    for k in 0..6 {
        let o = k as f32 * 6.0;
        b.rect(o, o, o + 30.0, o + 30.0, 0.0, COUNT_COLOR);
    }
    b.rect(30.0, 0.0, 64.0, 20.0, 0.0, [0.8, 0.8, 0.8, 0.8]);
    b.rect(40.0, 5.0, 60.0, 30.0, 0.0, [0.8, 0.8, 0.8, 0.8]);
    out.push(b.finish());

    let mut b = Builder::new(
        "blend/disabled",
        Class::Exact,
        "glBlendFunc(GL_ZERO, GL_ONE) set while GL_BLEND is disabled: no effect, then enabled \
         (the quad disappears), then disabled again",
        64,
        64,
    );
    b.clear(BG).pixel_ortho();
    b.l("glBlendFunc GL_ZERO GL_ONE");
    b.rect(5.0, 5.0, 40.0, 40.0, 0.0, rgba(PALETTE[0]));
    b.l("glEnable GL_BLEND");
    b.rect(20.0, 20.0, 60.0, 60.0, 0.0, rgba(PALETTE[1]));
    b.l("glDisable GL_BLEND");
    b.rect(30.0, 2.0, 62.0, 15.0, 0.0, rgba(PALETTE[2]));
    out.push(b.finish());

    let mut b = Builder::new(
        "blend/smooth-alpha-over",
        Class::Shaded,
        "glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) with alpha interpolated across \
         smooth-shaded triangles over flat stripes",
        96,
        96,
    );
    b.clear(BG).pixel_ortho();
    for (k, c) in PALETTE.iter().take(6).enumerate() {
        let x = k as f32 * 16.0;
        b.rect(x, 0.0, x + 8.0, 96.0, 0.0, rgba(*c));
    }
    b.l("glEnable GL_BLEND")
        .l("glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
    b.l("glShadeModel GL_SMOOTH");
    b.l("glBegin GL_TRIANGLES");
    b.color4([1.0, 1.0, 1.0, 0.0]).v2(4.0, 4.0);
    b.color4([1.0, 0.0, 0.0, 1.0]).v2(92.0, 10.0);
    b.color4([0.0, 0.0, 1.0, 0.6]).v2(40.0, 90.0);
    b.color4([0.0, 0.0, 0.0, 1.0]).v2(60.0, 50.0);
    b.color4([0.0, 1.0, 0.0, 0.2]).v2(94.0, 94.0);
    b.color4([1.0, 1.0, 0.0, 0.8]).v2(10.0, 80.0);
    b.l("glEnd");
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// offset/

fn offset() -> Vec<GenCase> {
    let mut out = Vec::new();
    let slanted = |b: &mut Builder, c: [f32; 3], mode: &str| {
        b.l(format!("glPolygonMode GL_FRONT_AND_BACK {mode}"));
        b.color3(c);
        b.l("glBegin GL_QUADS");
        b.v3([-0.8, -0.8, 0.7])
            .v3([0.8, -0.8, -0.3])
            .v3([0.8, 0.8, -0.7])
            .v3([-0.8, 0.8, 0.3]);
        b.l("glEnd");
    };
    for (tag, enable, factor, units, about, class, reason) in [
        (
            "fill-units",
            "GL_POLYGON_OFFSET_FILL",
            0.0,
            -2.0,
            "glPolygonOffset(0, -2) on a coplanar second quad at constant depth: units alone bring it forward",
            Class::Exact,
            None,
        ),
        (
            "fill-factor",
            "GL_POLYGON_OFFSET_FILL",
            -1.0,
            0.0,
            "glPolygonOffset(-1, 0) on a coplanar slanted quad: the slope factor brings it forward",
            Class::Exact,
            None,
        ),
        (
            "fill-positive",
            "GL_POLYGON_OFFSET_FILL",
            1.0,
            1.0,
            "glPolygonOffset(1, 1) pushes the coplanar second quad behind the first",
            Class::Exact,
            None,
        ),
        (
            "fill-disabled",
            "",
            -1.0,
            -1.0,
            "glPolygonOffset(-1, -1) without GL_POLYGON_OFFSET_FILL: the coplanar second quad fails GL_LESS",
            Class::Exact,
            None,
        ),
        (
            "line",
            "GL_POLYGON_OFFSET_LINE",
            -1.0,
            -1.0,
            "hidden-line: a filled quad, then its edges in GL_LINE mode with GL_POLYGON_OFFSET_LINE",
            Class::Loose,
            Some(reasons::POLYGON_LINE),
        ),
        (
            "point",
            "GL_POLYGON_OFFSET_POINT",
            -1.0,
            -1.0,
            "a filled quad, then its vertices in GL_POINT mode with GL_POLYGON_OFFSET_POINT",
            Class::Loose,
            Some(reasons::POLYGON_POINT),
        ),
    ] {
        let name = format!("offset/{tag}");
        let mut b = Builder::new(&name, class, about, 64, 64);
        if let Some(r) = reason {
            b = b.reason(r);
        }
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glEnable GL_DEPTH_TEST");
        if tag == "fill-units" {
            b.rect(-0.8, -0.8, 0.8, 0.8, 0.2, [1.0, 0.0, 0.0, 1.0]);
        } else {
            slanted(&mut b, [1.0, 0.0, 0.0], "GL_FILL");
        }
        b.l(format!("glPolygonOffset {} {}", f(factor), f(units)));
        if !enable.is_empty() {
            b.l(format!("glEnable {enable}"));
        }
        let mode = match tag {
            "line" => "GL_LINE",
            "point" => "GL_POINT",
            _ => "GL_FILL",
        };
        if tag == "fill-units" {
            b.rect(-0.8, -0.8, 0.8, 0.8, 0.2, [0.0, 1.0, 0.0, 1.0]);
        } else {
            if mode == "GL_POINT" {
                b.l("glPointSize 3");
            }
            slanted(&mut b, [0.0, 1.0, 0.0], mode);
        }
        out.push(b.finish());
    }
    out
}

// ---------------------------------------------------------------------------------
// cull/

/// Six triangles, three counter-clockwise (odd colours) and three clockwise.
fn mixed_triangles(b: &mut Builder) {
    b.l("glBegin GL_TRIANGLES");
    for (k, c) in PALETTE.iter().take(6).enumerate() {
        let x = -0.95 + (k % 3) as f32 * 0.65;
        let y = if k < 3 { -0.9 } else { 0.1 };
        b.color3(*c);
        let (p, q, r) = (
            [x, y, 0.0],
            [x + 0.55, y + 0.1, 0.0],
            [x + 0.2, y + 0.75, 0.0],
        );
        if k % 2 == 0 {
            b.v3(p).v3(q).v3(r);
        } else {
            b.v3(p).v3(r).v3(q);
        }
    }
    b.l("glEnd");
}

fn cull() -> Vec<GenCase> {
    let mut out = Vec::new();
    for (tag, setup, about) in [
        (
            "disabled",
            vec!["glCullFace GL_FRONT_AND_BACK"],
            "glCullFace set but GL_CULL_FACE disabled: all six triangles drawn",
        ),
        (
            "back",
            vec!["glEnable GL_CULL_FACE"],
            "GL_CULL_FACE with the default glCullFace(GL_BACK): clockwise triangles culled",
        ),
        (
            "front",
            vec!["glEnable GL_CULL_FACE", "glCullFace GL_FRONT"],
            "glCullFace(GL_FRONT): counter-clockwise triangles culled",
        ),
        (
            "front-and-back",
            vec!["glEnable GL_CULL_FACE", "glCullFace GL_FRONT_AND_BACK"],
            "glCullFace(GL_FRONT_AND_BACK): every triangle culled",
        ),
        (
            "frontface-cw",
            vec!["glEnable GL_CULL_FACE", "glFrontFace GL_CW"],
            "glFrontFace(GL_CW) with back faces culled: counter-clockwise triangles culled",
        ),
        (
            "frontface-cw-front",
            vec![
                "glEnable GL_CULL_FACE",
                "glFrontFace GL_CW",
                "glCullFace GL_FRONT",
            ],
            "glFrontFace(GL_CW), glCullFace(GL_FRONT): clockwise triangles culled",
        ),
    ] {
        let name = format!("cull/{tag}");
        let mut b = Builder::new(&name, Class::Exact, about, 64, 64);
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glShadeModel GL_FLAT");
        for s in setup {
            b.l(s);
        }
        mixed_triangles(&mut b);
        out.push(b.finish());
    }
    for (tag, front, back, reason) in [
        (
            "mode-front-line-back-fill",
            "GL_LINE",
            "GL_FILL",
            reasons::POLYGON_LINE,
        ),
        (
            "mode-front-fill-back-point",
            "GL_FILL",
            "GL_POINT",
            reasons::POLYGON_POINT,
        ),
        (
            "mode-front-point-back-line",
            "GL_POINT",
            "GL_LINE",
            reasons::POLYGON_LINE,
        ),
    ] {
        let name = format!("cull/{tag}");
        let mut b = Builder::new(
            &name,
            Class::Loose,
            &format!(
                "glPolygonMode(GL_FRONT, {front}) and glPolygonMode(GL_BACK, {back}) on triangles of both windings"
            ),
            64,
            64,
        )
        .reason(reason);
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glShadeModel GL_FLAT").l("glPointSize 2");
        b.l(format!("glPolygonMode GL_FRONT {front}"));
        b.l(format!("glPolygonMode GL_BACK {back}"));
        mixed_triangles(&mut b);
        out.push(b.finish());
    }
    let mut b = Builder::new(
        "cull/lines-and-points-survive",
        Class::Loose,
        "glCullFace(GL_FRONT_AND_BACK) culls polygons but not lines and points",
        64,
        64,
    )
    .reason(reasons::LINES);
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glEnable GL_CULL_FACE")
        .l("glCullFace GL_FRONT_AND_BACK");
    mixed_triangles(&mut b);
    b.color3(PALETTE[6]);
    b.l("glBegin GL_LINE_LOOP");
    b.v3([-0.9, -0.95, 0.0])
        .v3([0.9, -0.9, 0.0])
        .v3([0.85, 0.92, 0.0])
        .v3([-0.88, 0.9, 0.0]);
    b.l("glEnd");
    b.color3(PALETTE[7]);
    b.l("glPointSize 3").l("glBegin GL_POINTS");
    b.v3([0.0, 0.0, 0.0])
        .v3([0.5, -0.05, 0.0])
        .v3([-0.5, 0.05, 0.0]);
    b.l("glEnd");
    out.push(b.finish());
    out
}

// ---------------------------------------------------------------------------------
// viewport/

/// A small flat scene in [-1, 1]²: a quad, a triangle touching the corners, a strip.
fn viewport_scene(b: &mut Builder) {
    b.rect(-0.9, -0.9, 0.1, 0.1, 0.0, rgba(PALETTE[0]));
    b.color3(PALETTE[1]);
    b.l("glBegin GL_TRIANGLES");
    b.v3([-1.0, 1.0, 0.0])
        .v3([-0.2, 0.2, 0.0])
        .v3([1.0, 1.0, 0.0]);
    b.l("glEnd");
    b.color3(PALETTE[2]);
    b.l("glBegin GL_TRIANGLES");
    b.v3([0.2, -1.0, 0.0])
        .v3([1.0, -1.0, 0.0])
        .v3([1.0, 0.6, 0.0]);
    b.l("glEnd");
}

fn viewport() -> Vec<GenCase> {
    let mut out = Vec::new();
    for (tag, viewports, about) in [
        (
            "quadrants",
            vec![
                (0, 0, 32, 32),
                (32, 0, 32, 32),
                (0, 32, 32, 32),
                (32, 32, 32, 32),
            ],
            "the same scene in four glViewport quadrants",
        ),
        (
            "off-window",
            vec![(-20, -10, 48, 48), (40, 30, 48, 48)],
            "viewports that reach past the window edges",
        ),
        (
            "tiny",
            vec![(10, 10, 3, 2), (40, 50, 1, 1)],
            "3×2 and 1×1 viewports",
        ),
        (
            "large",
            vec![(-64, -40, 200, 150)],
            "a viewport larger than the window",
        ),
        (
            "non-square",
            vec![(0, 0, 64, 20), (5, 24, 20, 40)],
            "wide and tall viewports stretch the scene",
        ),
        (
            "odd-offsets",
            vec![(3, 7, 37, 29), (41, 33, 23, 31)],
            "odd origins and sizes: window coordinates at half-pixel scales",
        ),
    ] {
        let name = format!("viewport/{tag}");
        let mut b = Builder::new(&name, Class::Exact, about, 64, 64);
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        for (x, y, w, h) in viewports {
            b.l(format!("glViewport {x} {y} {w} {h}"));
            viewport_scene(&mut b);
        }
        out.push(b.finish());
    }
    for (tag, n, fa, about) in [
        (
            "depth-range-reversed",
            1.0,
            0.0,
            "glDepthRange(1, 0) with GL_LESS: the far quad wins",
        ),
        (
            "depth-range-narrow",
            0.4,
            0.6,
            "glDepthRange(0.4, 0.6) for one quad, the full range for the next",
        ),
        (
            "depth-range-equal",
            0.5,
            0.5,
            "glDepthRange(0.5, 0.5): every fragment at 0.5, GL_LESS keeps the first",
        ),
    ] {
        let name = format!("viewport/{tag}");
        let mut b = Builder::new(&name, Class::Exact, about, 64, 64);
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l("glEnable GL_DEPTH_TEST");
        b.l(format!("glDepthRange {} {}", d(n), d(fa)));
        b.rect(-0.9, -0.9, 0.3, 0.3, -0.6, rgba(PALETTE[0]));
        b.rect(-0.3, -0.3, 0.9, 0.9, 0.6, rgba(PALETTE[1]));
        b.l("glDepthRange 0 1");
        b.rect(-0.6, 0.1, 0.6, 0.95, 0.1, rgba(PALETTE[2]));
        out.push(b.finish());
    }
    out
}

// ---------------------------------------------------------------------------------
// clip/

/// A big flat octagon and a triangle, for clip planes to cut.
fn clip_scene(b: &mut Builder) {
    b.color3(PALETTE[0]);
    b.l("glBegin GL_POLYGON");
    for k in 0..8 {
        let a = (22.5f32 + 45.0 * k as f32).to_radians();
        b.v3([0.9 * a.cos(), 0.9 * a.sin(), 0.0]);
    }
    b.l("glEnd");
    b.color3(PALETTE[1]);
    b.l("glBegin GL_TRIANGLES");
    b.v3([-0.95, -0.95, 0.5])
        .v3([0.95, -0.8, -0.5])
        .v3([0.0, 0.3, 0.0]);
    b.l("glEnd");
}

const PLANES: [[f64; 4]; 6] = [
    [1.0, 0.0, 0.0, 0.2],
    [-1.0, 0.3, 0.0, 0.5],
    [0.0, 1.0, 0.0, 0.1],
    [0.5, -1.0, 0.0, 0.6],
    [1.0, 1.0, 0.0, 0.7],
    [0.0, 0.2, 1.0, 0.1],
];

fn plane_line(i: usize, p: [f64; 4]) -> String {
    format!(
        "glClipPlane GL_CLIP_PLANE{i} {{{} {} {} {}}}",
        d(p[0]),
        d(p[1]),
        d(p[2]),
        d(p[3])
    )
}

fn clip() -> Vec<GenCase> {
    let mut out = Vec::new();
    for (i, p) in PLANES.into_iter().enumerate() {
        let name = format!("clip/plane{i}");
        let mut b = Builder::new(
            &name,
            Class::Exact,
            &format!(
                "user clip plane GL_CLIP_PLANE{i} ({} {} {} {}) alone on a flat octagon and triangle",
                p[0], p[1], p[2], p[3]
            ),
            64,
            64,
        );
        b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        b.l(plane_line(i, p))
            .l(format!("glEnable GL_CLIP_PLANE{i}"));
        clip_scene(&mut b);
        out.push(b.finish());
    }
    let mut b = Builder::new(
        "clip/all-planes",
        Class::Exact,
        "all six user clip planes enabled together",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    for (i, p) in PLANES.into_iter().enumerate() {
        b.l(plane_line(i, p))
            .l(format!("glEnable GL_CLIP_PLANE{i}"));
    }
    clip_scene(&mut b);
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/plane-eye-space",
        Class::Exact,
        "clip planes are transformed by the modelview at glClipPlane time (GL 1.5 section \
         2.12): planes given under a rotation and a translation, drawn under another modelview, \
         and a projection change that does not move them",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l("glRotatef 30 0 0 1");
    b.l(plane_line(0, PLANES[0])).l("glEnable GL_CLIP_PLANE0");
    b.l("glLoadIdentity").l("glTranslatef 0.2 -0.3 0");
    b.l(plane_line(2, PLANES[2])).l("glEnable GL_CLIP_PLANE2");
    b.l("glLoadIdentity").l("glScalef 0.8 0.8 1");
    b.l("glMatrixMode GL_PROJECTION")
        .l("glLoadIdentity")
        .l("glOrtho -1.2 1 -1 1.1 -1 1");
    b.l("glMatrixMode GL_MODELVIEW");
    clip_scene(&mut b);
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/enable-disable",
        Class::Exact,
        "planes defined for 0..5 with only 1 and 4 enabled, one enabled then disabled again",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    for (i, p) in PLANES.into_iter().enumerate() {
        b.l(plane_line(i, p));
    }
    b.l("glEnable GL_CLIP_PLANE1")
        .l("glEnable GL_CLIP_PLANE4")
        .l("glEnable GL_CLIP_PLANE3");
    b.l("glDisable GL_CLIP_PLANE3");
    clip_scene(&mut b);
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/smooth",
        Class::Shaded,
        "a smooth-shaded triangle cut by two clip planes: colours at the new vertices are interpolated",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l(plane_line(0, PLANES[1])).l("glEnable GL_CLIP_PLANE0");
    b.l(plane_line(1, PLANES[3])).l("glEnable GL_CLIP_PLANE1");
    b.l("glBegin GL_TRIANGLES");
    b.color3([1.0, 0.0, 0.0]).v3([-0.95, -0.95, 0.0]);
    b.color3([0.0, 1.0, 0.0]).v3([0.95, -0.6, 0.0]);
    b.color3([0.0, 0.0, 1.0]).v3([-0.2, 0.95, 0.0]);
    b.l("glEnd");
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/lines-and-points",
        Class::Loose,
        "lines and points against two user clip planes",
        64,
        64,
    )
    .reason(reasons::LINES);
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    b.l(plane_line(0, PLANES[0])).l("glEnable GL_CLIP_PLANE0");
    b.l(plane_line(1, PLANES[4])).l("glEnable GL_CLIP_PLANE1");
    b.l("glBegin GL_LINES");
    for (k, c) in PALETTE.iter().take(8).enumerate() {
        let t = k as f32 / 8.0;
        b.color3(*c);
        b.v3([-0.95, -0.9 + 1.8 * t, 0.0])
            .v3([0.93, 0.85 - 1.7 * t, 0.0]);
    }
    b.l("glEnd");
    b.l("glPointSize 2").l("glBegin GL_POINTS");
    for k in 0..25 {
        b.color3(PALETTE[k % 12]);
        b.v3([-0.9 + 0.075 * k as f32, 0.6 - 0.05 * k as f32, 0.0]);
    }
    b.l("glEnd");
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/near-far",
        Class::Exact,
        "flat polygons crossing the near and far planes of an ortho volume (view-volume clipping, GL 1.5 section 2.11)",
        64,
        64,
    );
    b.clear(BG).ortho(-1.0, 1.0, -1.0, 1.0, -0.5, 0.5);
    b.l("glShadeModel GL_FLAT");
    b.l("glBegin GL_TRIANGLES");
    b.color3(PALETTE[0]).v3([-0.9, -0.9, 2.0]);
    b.color3(PALETTE[1]).v3([0.9, -0.7, -2.0]);
    b.color3(PALETTE[2]).v3([0.0, 0.9, 0.0]);
    b.l("glEnd");
    b.l("glBegin GL_QUADS");
    b.color3(PALETTE[3]).v3([-0.9, 0.2, -0.3]);
    b.color3(PALETTE[4]).v3([-0.2, 0.2, 1.3]);
    b.color3(PALETTE[5]).v3([-0.2, 0.9, 1.3]);
    b.color3(PALETTE[6]).v3([-0.9, 0.9, -0.3]);
    b.l("glEnd");
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/w-negative",
        Class::Exact,
        "glVertex4f with negative and mixed w: GL clips in homogeneous coordinates \
         (-w <= x, y, z <= w), so only the part with w > 0 remains",
        64,
        64,
    );
    b.clear(BG);
    b.l("glShadeModel GL_FLAT");
    b.color3(PALETTE[7]);
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex4f -0.9 -0.9 0 1")
        .l("glVertex4f 0.9 -0.9 0 1")
        .l("glVertex4f 0 0.5 0 -1");
    b.l("glEnd");
    b.color3(PALETTE[8]);
    b.l("glBegin GL_TRIANGLES");
    b.l("glVertex4f -0.5 0.5 0 -1")
        .l("glVertex4f 0.5 0.5 0 -1")
        .l("glVertex4f 0 0.9 0 -1");
    b.l("glEnd");
    b.color3(PALETTE[9]);
    b.l("glBegin GL_QUADS");
    b.l("glVertex4f 0.2 0.2 0 2")
        .l("glVertex4f 1.8 0.2 0 2")
        .l("glVertex4f 0.9 0.9 0 1")
        .l("glVertex4f 0.2 0.9 0 1");
    b.l("glEnd");
    out.push(b.finish());

    let mut b = Builder::new(
        "clip/perspective-near",
        Class::Exact,
        "flat quads under glFrustum reaching behind the eye: near-plane clipping, no division by w <= 0",
        64,
        64,
    );
    b.clear(BG);
    b.l("glMatrixMode GL_PROJECTION")
        .l("glLoadIdentity")
        .l("glFrustum -1 1 -1 1 1 10");
    b.l("glMatrixMode GL_MODELVIEW").l("glLoadIdentity");
    b.l("glShadeModel GL_FLAT");
    b.l("glBegin GL_QUADS");
    b.color3(PALETTE[0]).v3([-2.0, -1.0, 2.0]);
    b.color3(PALETTE[1]).v3([2.0, -1.0, 2.0]);
    b.color3(PALETTE[2]).v3([2.0, -1.0, -8.0]);
    b.color3(PALETTE[3]).v3([-2.0, -1.0, -8.0]);
    b.l("glEnd");
    b.l("glBegin GL_TRIANGLES");
    b.color3(PALETTE[4]).v3([-0.5, 0.2, -3.0]);
    b.color3(PALETTE[5]).v3([1.5, 0.0, 1.0]);
    b.color3(PALETTE[6]).v3([0.0, 1.5, -2.0]);
    b.l("glEnd");
    out.push(b.finish());
    out
}
