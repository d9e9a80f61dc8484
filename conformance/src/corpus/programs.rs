//! Small one-feature programs (`programs/`), each written as a classic GL test program
//! issues its calls: it prints the renderer's strings first, sets a window-sized
//! orthographic projection, clears, draws one feature, and flushes. Clears, points,
//! lines, line loops and strips, stippled lines and polygons, quads, strips, fans,
//! `glRect`, blending with every equation and factor, logic ops, the alpha test,
//! scissoring, clipping, polygon modes with edge flags, smooth lines and points, the
//! attribute stack, and the colour and vertex variants.

use super::{f, Builder, GenCase, PALETTE};
use crate::compare::Class;

/// Why a smooth-shaded case is SHADED rather than EXACT.
pub(crate) const PLANES: &str = "GL 1.5 section 3.5.1 (equation 3.6): colours interpolated across a \
    triangle; minigl's attribute plane arithmetic is not yet llvmpipe's to the last bit, so a colour \
    may differ by one 8-bit step";

/// The framebuffer side of most programs.
const W: u32 = 64;

/// A program: the strings a program prints first, the viewport and a window-sized
/// orthographic projection (one unit a pixel, y up), then a clear to dark grey.
fn program(tag: &str, about: &str) -> Builder {
    program_sized(tag, about, W, W)
}

fn program_sized(tag: &str, about: &str, w: u32, h: u32) -> Builder {
    let mut b = Builder::new(&format!("programs/{tag}"), Class::Exact, about, w, h);
    b.l("glGetString GL_RENDERER")
        .l("glGetString GL_VERSION")
        .l("glGetString GL_VENDOR");
    b.l(format!("glViewport 0 0 {w} {h}"));
    b.pixel_ortho();
    b.l("glClearColor 0.1 0.1 0.1 1");
    b.l("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT");
    b
}

/// Ends a program as GL test programs do: a flush and the error flag.
fn done(mut b: Builder) -> GenCase {
    b.l("glFlush").l("glGetError");
    b.finish()
}

fn color(b: &mut Builder, k: usize) {
    b.color3(PALETTE[k % PALETTE.len()]);
}

/// A 32×32 stipple as the 128 bytes of `glPolygonStipple`, bit `(x, y)` set where
/// `on(x, y)` (row 0 first, the leftmost pixel in the high bit of each byte).
pub(crate) fn stipple_mask(on: impl Fn(u32, u32) -> bool) -> String {
    let mut bytes = Vec::with_capacity(128);
    for y in 0..32 {
        for byte in 0..4 {
            let mut v = 0u32;
            for bit in 0..8 {
                if on(byte * 8 + bit, y) {
                    v |= 0x80 >> bit;
                }
            }
            bytes.push(v.to_string());
        }
    }
    format!("{{{}}}", bytes.join(" "))
}

/// Vertices of a star: `n` points around (cx, cy), alternating radii.
fn star(cx: f32, cy: f32, r0: f32, r1: f32, n: usize) -> Vec<(f32, f32)> {
    (0..2 * n)
        .map(|i| {
            let a = i as f32 * std::f32::consts::PI / n as f32 + 0.3;
            let r = if i % 2 == 0 { r0 } else { r1 };
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

/// A fan of lines from the centre at angles that cover every octant.
fn line_fan(b: &mut Builder, cx: f32, cy: f32, r: f32, n: usize) {
    b.l("glBegin GL_LINES");
    for i in 0..n {
        let a = i as f32 * 2.0 * std::f32::consts::PI / n as f32 + 0.1;
        color(b, i);
        b.v2(cx, cy).v2(cx + r * a.cos(), cy + r * a.sin());
    }
    b.l("glEnd");
}

pub(crate) fn cases() -> Vec<GenCase> {
    let mut out = Vec::new();
    out.extend(clears_and_points());
    out.extend(lines());
    out.extend(polygons());
    out.extend(fragment_ops());
    out.extend(modes_and_state());
    out
}

fn clears_and_points() -> Vec<GenCase> {
    let mut out = Vec::new();
    let b = program("clear", "glClearColor and glClear, nothing drawn");
    out.push(done(b));

    let mut b = program(
        "clear-scissor",
        "glClear inside a scissor box and with a colour mask",
    );
    b.l("glEnable GL_SCISSOR_TEST").l("glScissor 10 12 30 20");
    b.l("glClearColor 1 0.5 0 1")
        .l("glClear GL_COLOR_BUFFER_BIT");
    b.l("glColorMask GL_FALSE GL_TRUE GL_FALSE GL_TRUE")
        .l("glScissor 20 5 10 50");
    b.l("glClearColor 0.3 0.3 1 1")
        .l("glClear GL_COLOR_BUFFER_BIT");
    out.push(done(b));

    let mut b = program("points", "glPointSize 1 to 8 on pixel centres and corners");
    for (k, size) in [1.0f32, 2.0, 3.0, 4.0, 5.5, 8.0].iter().enumerate() {
        b.l(format!("glPointSize {}", f(*size)));
        color(&mut b, k);
        b.l("glBegin GL_POINTS");
        let x = 6.0 + k as f32 * 10.0;
        b.v2(x + 0.5, 10.5).v2(x, 25.0).v2(x + 0.3, 40.7);
        b.l("glEnd");
    }
    out.push(done(b));

    let mut b = program(
        "points-smooth",
        "GL_POINT_SMOOTH with blending: points of size 1 to 12",
    );
    b.l("glEnable GL_BLEND")
        .l("glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
    b.l("glEnable GL_POINT_SMOOTH")
        .l("glHint GL_POINT_SMOOTH_HINT GL_NICEST");
    for (k, size) in [1.0f32, 2.0, 3.0, 4.5, 7.0, 12.0].iter().enumerate() {
        b.l(format!("glPointSize {}", f(*size)));
        color(&mut b, k + 3);
        b.l("glBegin GL_POINTS");
        let x = 6.0 + k as f32 * 10.3;
        b.v2(x + 0.5, 12.5).v2(x + 0.25, 32.0).v2(x + 0.13, 50.37);
        b.l("glEnd");
    }
    out.push(done(b));

    let mut b = program(
        "points-smooth-depth",
        "GL_POINT_SMOOTH without blending, depth tested, colours with alpha",
    );
    b.l("glEnable GL_DEPTH_TEST")
        .l("glEnable GL_POINT_SMOOTH")
        .l("glPointSize 9");
    b.l("glBegin GL_POINTS");
    for k in 0..5 {
        b.color4([1.0, 0.2 * k as f32, 0.5, 0.5 + 0.1 * k as f32]);
        b.v3([
            10.0 + 10.0 * k as f32,
            30.0 + (k % 2) as f32 * 3.0,
            0.5 - 0.2 * k as f32,
        ]);
    }
    b.l("glEnd");
    out.push(done(b));
    out
}

fn lines() -> Vec<GenCase> {
    let mut out = Vec::new();
    let mut b = program("lines", "GL_LINES in every direction from the centre");
    line_fan(&mut b, 32.0, 32.0, 28.0, 16);
    out.push(done(b));

    let mut b = program("line-strip", "a GL_LINE_STRIP zigzag, smooth shaded");
    b.l("glBegin GL_LINE_STRIP");
    for i in 0..9 {
        color(&mut b, i);
        b.v2(4.0 + i as f32 * 7.0, if i % 2 == 0 { 8.0 } else { 56.0 });
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program("line-loop", "a GL_LINE_LOOP star, flat shaded");
    b.l("glShadeModel GL_FLAT").l("glBegin GL_LINE_LOOP");
    for (i, (x, y)) in star(32.0, 32.0, 28.0, 11.0, 5).into_iter().enumerate() {
        color(&mut b, i);
        b.v2(x, y);
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "lines-wide",
        "glLineWidth 1 to 6 on horizontal, vertical and oblique lines",
    );
    for (k, w) in [1.0f32, 2.0, 3.0, 4.5, 6.0].iter().enumerate() {
        b.l(format!("glLineWidth {}", f(*w)));
        color(&mut b, k);
        b.l("glBegin GL_LINES");
        let y = 6.0 + k as f32 * 11.0;
        b.v2(3.0, y).v2(30.0, y + 0.5);
        b.v2(34.0 + k as f32 * 6.0, 4.0)
            .v2(36.0 + k as f32 * 6.0, 60.0);
        b.l("glEnd");
    }
    out.push(done(b));

    let mut b = program("lines-smooth", "GL_LINE_SMOOTH with blending, width 1");
    b.l("glEnable GL_LINE_SMOOTH")
        .l("glHint GL_LINE_SMOOTH_HINT GL_NICEST");
    b.l("glEnable GL_BLEND")
        .l("glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
    line_fan(&mut b, 32.0, 32.0, 29.0, 12);
    out.push(done(b));

    let mut b = program(
        "lines-smooth-wide",
        "GL_LINE_SMOOTH lines of width 0.5 to 7.5, short and long",
    );
    b.l("glEnable GL_LINE_SMOOTH");
    b.l("glEnable GL_BLEND")
        .l("glBlendFunc GL_SRC_ALPHA GL_ONE");
    for (k, w) in [0.5f32, 1.5, 2.5, 4.0, 7.5].iter().enumerate() {
        b.l(format!("glLineWidth {}", f(*w)));
        color(&mut b, k + 2);
        b.l("glBegin GL_LINES");
        let y = 7.0 + k as f32 * 12.0;
        b.v2(4.0, y).v2(44.0, y + 5.0);
        b.v2(52.0, y).v2(52.3, y + 0.4);
        b.l("glEnd");
    }
    out.push(done(b));

    let stippled: [(&str, &str, u32, &str, &str); 6] = [
        (
            "line-stipple",
            "glLineStipple(1, 0x0F0F) on GL_LINES in every direction",
            1,
            "0x0F0F",
            "fan",
        ),
        (
            "line-stipple-factor",
            "glLineStipple with repeat factors 1, 2, 3 and 7",
            0,
            "0x00FF",
            "factors",
        ),
        (
            "line-stipple-strip",
            "a stippled GL_LINE_STRIP: the pattern continues from segment to segment",
            2,
            "0x1C47",
            "strip",
        ),
        (
            "line-stipple-loop",
            "a stippled GL_LINE_LOOP star, the pattern continuing round the closing edge",
            1,
            "0x3F07",
            "loop",
        ),
        (
            "line-stipple-wide",
            "stippled lines of width 3 and 5",
            3,
            "0xAAAA",
            "wide",
        ),
        (
            "line-stipple-smooth",
            "stipple and GL_LINE_SMOOTH together (the pattern counted along the line's length)",
            2,
            "0xF0F0",
            "smooth",
        ),
    ];
    for (tag, about, factor, pattern, shape) in stippled {
        let mut b = program(tag, about);
        b.l("glEnable GL_LINE_STIPPLE");
        b.l(format!("glLineStipple {factor} {pattern}"));
        match shape {
            "fan" => line_fan(&mut b, 32.0, 32.0, 30.0, 16),
            "factors" => {
                for (k, fac) in [1, 2, 3, 7].iter().enumerate() {
                    b.l(format!("glLineStipple {fac} {pattern}"));
                    color(&mut b, k);
                    b.l("glBegin GL_LINES");
                    let y = 8.5 + k as f32 * 14.0;
                    b.v2(2.5, y).v2(61.5, y);
                    b.v2(3.0, y + 3.0).v2(60.0, y + 11.0);
                    b.l("glEnd");
                }
            }
            "strip" => {
                b.l("glBegin GL_LINE_STRIP");
                for i in 0..8 {
                    color(&mut b, i);
                    b.v2(4.0 + i as f32 * 8.0, if i % 2 == 0 { 10.0 } else { 54.0 });
                }
                b.l("glEnd");
            }
            "loop" => {
                b.l("glBegin GL_LINE_LOOP");
                for (x, y) in star(32.0, 32.0, 29.0, 12.0, 6) {
                    b.v2(x, y);
                }
                b.l("glEnd");
            }
            "wide" => {
                for (k, w) in [3.0f32, 5.0].iter().enumerate() {
                    b.l(format!("glLineWidth {}", f(*w)));
                    color(&mut b, k + 4);
                    b.l("glBegin GL_LINES");
                    b.v2(4.0, 10.0 + 30.0 * k as f32)
                        .v2(60.0, 25.0 + 30.0 * k as f32);
                    b.v2(50.0 - 30.0 * k as f32, 4.0)
                        .v2(45.0 - 30.0 * k as f32, 60.0);
                    b.l("glEnd");
                }
            }
            _ => {
                b.l("glEnable GL_LINE_SMOOTH");
                b.l("glEnable GL_BLEND")
                    .l("glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
                line_fan(&mut b, 32.0, 32.0, 30.0, 10);
            }
        }
        out.push(done(b));
    }

    let mut b = program(
        "line-stipple-clipped",
        "stippled lines crossing the window edges and a clip plane: the pattern starts where the clipped line starts",
    );
    b.l("glEnable GL_LINE_STIPPLE").l("glLineStipple 2 0x0F0F");
    b.l("glClipPlane GL_CLIP_PLANE0 {1 0 0 -10}")
        .l("glEnable GL_CLIP_PLANE0");
    b.l("glBegin GL_LINE_STRIP");
    for (i, (x, y)) in [(-20.0, 5.0), (80.0, 30.0), (30.0, 80.0), (5.0, -10.0)]
        .iter()
        .enumerate()
    {
        color(&mut b, i);
        b.v2(*x, *y);
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "line-stipple-all-ones",
        "glLineStipple(1, 0xFFFF) enabled draws the solid lines (Mesa leaves stipple off for it)",
    );
    b.l("glEnable GL_LINE_STIPPLE").l("glLineStipple 1 0xFFFF");
    line_fan(&mut b, 32.0, 32.0, 28.0, 8);
    out.push(done(b));
    out
}

fn polygons() -> Vec<GenCase> {
    let mut out = Vec::new();
    // Smooth-shaded strips blend vertex colours across a triangle: minigl's attribute
    // planes are not yet llvmpipe's to the last bit there.
    let shapes: [(&str, &str, &str, usize); 5] = [
        (
            "quads",
            "GL_QUADS of four colours, smooth shaded",
            "GL_QUADS",
            8,
        ),
        ("quad-strip", "a GL_QUAD_STRIP band", "GL_QUAD_STRIP", 10),
        (
            "triangle-strip",
            "a GL_TRIANGLE_STRIP band",
            "GL_TRIANGLE_STRIP",
            10,
        ),
        (
            "triangle-fan",
            "a GL_TRIANGLE_FAN disc",
            "GL_TRIANGLE_FAN",
            10,
        ),
        (
            "polygon",
            "a convex GL_POLYGON of seven corners, flat shaded",
            "GL_POLYGON",
            7,
        ),
    ];
    for (tag, about, mode, n) in shapes {
        let mut b = program(tag, about);
        if matches!(
            mode,
            "GL_QUAD_STRIP" | "GL_TRIANGLE_STRIP" | "GL_TRIANGLE_FAN" | "GL_QUADS"
        ) {
            b = b.class(Class::Shaded).reason(PLANES);
        }
        if mode == "GL_POLYGON" {
            b.l("glShadeModel GL_FLAT");
        }
        b.l(format!("glBegin {mode}"));
        for i in 0..n {
            color(&mut b, i);
            let t = i as f32;
            let (x, y) = match mode {
                "GL_QUADS" => {
                    let q = (i / 4) as f32;
                    let c = [(0.0, 0.0), (24.0, 2.0), (26.0, 25.0), (1.0, 22.0)][i % 4];
                    (6.0 + q * 29.0 + c.0, 8.0 + q * 12.0 + c.1)
                }
                "GL_QUAD_STRIP" | "GL_TRIANGLE_STRIP" => (
                    4.0 + (i / 2) as f32 * 13.5,
                    if i % 2 == 0 { 10.0 } else { 50.0 + t },
                ),
                "GL_TRIANGLE_FAN" if i == 0 => (32.0, 32.0),
                _ => {
                    let a = t * 2.0 * std::f32::consts::PI
                        / (n as f32 - if mode == "GL_TRIANGLE_FAN" { 2.0 } else { 0.0 });
                    (32.0 + 27.0 * a.cos(), 32.0 + 27.0 * a.sin())
                }
            };
            b.v2(x, y);
        }
        b.l("glEnd");
        out.push(done(b));
    }

    let mut b = program("rect", "glRectf bars of a bar chart and a glRecti frame");
    for (k, h) in [20.0f32, 35.0, 12.0, 50.0, 28.0].iter().enumerate() {
        color(&mut b, k);
        let x = 6.0 + k as f32 * 11.0;
        b.l(format!("glRectf {} 6 {} {}", f(x), f(x + 8.0), f(6.0 + h)));
    }
    b.l("glColor3f 1 1 1").l("glRecti 2 2 4 62");
    out.push(done(b));

    let mut b = program(
        "rect-variants",
        "glRects, glRecti, glRectd and the vector forms, with reversed corners (winding flips)",
    );
    b.l("glEnable GL_CULL_FACE").l("glCullFace GL_BACK");
    let calls = [
        "glRects 2 2 20 20",
        "glRecti 22 2 40 20",
        "glRectd 42.5 2.5 60.5 20.5",
        "glRectsv {2 42} {20 60}",
        "glRectiv {40 60} {22 42}",
        "glRectfv {42.25 42.25} {60.75 60.75}",
        "glRectdv {20 40} {2 22}",
    ];
    for (k, c) in calls.iter().enumerate() {
        color(&mut b, k);
        b.l(*c);
    }
    out.push(done(b));

    let checker = stipple_mask(|x, y| (x / 4 + y / 4) % 2 == 0);
    let diagonal = stipple_mask(|x, y| (x + y) % 8 < 3);
    let mut b = program(
        "polygon-stipple",
        "GL_POLYGON_STIPPLE with a checkerboard on a triangle and a glRect",
    );
    b.l("glEnable GL_POLYGON_STIPPLE")
        .l(format!("glPolygonStipple {checker}"));
    b.l("glColor3f 0 1 0.5").l("glBegin GL_TRIANGLES");
    b.v2(3.0, 3.0).v2(61.0, 10.0).v2(20.0, 60.0);
    b.l("glEnd");
    b.l("glColor3f 1 0.4 0").l("glRectf 30 30 62 62");
    out.push(done(b));

    let mut b = program(
        "polygon-stipple-shaded",
        "a stippled, smooth-shaded, depth-tested pair of overlapping quads with different patterns",
    );
    b.l("glEnable GL_DEPTH_TEST")
        .l("glEnable GL_POLYGON_STIPPLE");
    b.l(format!("glPolygonStipple {diagonal}"));
    b.l("glBegin GL_QUADS");
    for (k, (x, y, z)) in [
        (4.0, 4.0, 0.2),
        (50.0, 6.0, 0.2),
        (52.0, 50.0, -0.4),
        (6.0, 54.0, -0.4),
    ]
    .iter()
    .enumerate()
    {
        color(&mut b, k);
        b.v3([*x, *y, *z]);
    }
    b.l("glEnd");
    b.l(format!("glPolygonStipple {checker}"));
    b.l("glColor3f 1 1 1").l("glBegin GL_QUADS");
    b.v3([20.0, 20.0, 0.0])
        .v3([60.0, 20.0, 0.0])
        .v3([60.0, 60.0, 0.0])
        .v3([20.0, 60.0, 0.0]);
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "polygon-stipple-unpack",
        "glPolygonStipple read with GL_UNPACK_LSB_FIRST and GL_UNPACK_ALIGNMENT 1; a stipple of \
         window-tiled stripes",
    );
    b.l("glPixelStorei GL_UNPACK_LSB_FIRST GL_TRUE")
        .l("glPixelStorei GL_UNPACK_ALIGNMENT 1");
    b.l("glEnable GL_POLYGON_STIPPLE");
    b.l(format!(
        "glPolygonStipple {}",
        stipple_mask(|x, y| x % 5 == 0 || y == 3)
    ));
    b.l("glColor3f 1 1 0").l("glRecti 0 0 64 64");
    b.l("glGetPolygonStipple");
    out.push(done(b));

    let mut b = program(
        "polygon-mode-edge-flags",
        "GL_LINE polygon mode with glEdgeFlag: interior edges of a polygon split into pieces hidden",
    );
    b.l("glPolygonMode GL_FRONT_AND_BACK GL_LINE");
    b.l("glBegin GL_POLYGON");
    for (i, (x, y)) in [(6.0, 6.0), (58.0, 6.0), (58.0, 58.0), (6.0, 58.0)]
        .iter()
        .enumerate()
    {
        color(&mut b, i);
        b.l(if i == 1 {
            "glEdgeFlag GL_FALSE"
        } else {
            "glEdgeFlag GL_TRUE"
        });
        b.v2(*x, *y);
    }
    b.l("glEnd");
    b.l("glBegin GL_TRIANGLES");
    for (i, (x, y)) in [
        (16.0, 16.0),
        (48.0, 16.0),
        (32.0, 30.0),
        (16.0, 34.0),
        (32.0, 30.0),
        (48.0, 48.0),
    ]
    .iter()
    .enumerate()
    {
        b.l(if i % 3 == 2 {
            "glEdgeFlagv {GL_FALSE}"
        } else {
            "glEdgeFlagv {GL_TRUE}"
        });
        color(&mut b, i + 4);
        b.v2(*x, *y);
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "polygon-mode-point-edge-flags",
        "GL_POINT polygon mode: a vertex whose edge flag is off is not drawn",
    );
    b.l("glPolygonMode GL_FRONT_AND_BACK GL_POINT")
        .l("glPointSize 4");
    b.l("glBegin GL_QUADS");
    for (i, (x, y)) in [(10.0, 10.0), (54.0, 10.0), (54.0, 54.0), (10.0, 54.0)]
        .iter()
        .enumerate()
    {
        b.l(if i == 2 {
            "glEdgeFlag GL_FALSE"
        } else {
            "glEdgeFlag GL_TRUE"
        });
        color(&mut b, i);
        b.v2(*x, *y);
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "polygon-mode-edge-flags-clipped",
        "GL_LINE mode with edge flags on a polygon crossing the window edge and a clip plane",
    );
    b.l("glPolygonMode GL_FRONT_AND_BACK GL_LINE");
    b.l("glClipPlane GL_CLIP_PLANE1 {-1 0 0 50}")
        .l("glEnable GL_CLIP_PLANE1");
    b.l("glBegin GL_POLYGON");
    for (i, (x, y)) in [
        (-10.0, 8.0),
        (70.0, 4.0),
        (60.0, 40.0),
        (30.0, 75.0),
        (4.0, 50.0),
    ]
    .iter()
    .enumerate()
    {
        b.l(if i == 3 {
            "glEdgeFlag GL_FALSE"
        } else {
            "glEdgeFlag GL_TRUE"
        });
        color(&mut b, i);
        b.v2(*x, *y);
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "polygon-mode-stippled-outline",
        "GL_LINE polygon mode with line stipple: the pattern runs round each quad and restarts at the next",
    );
    b.l("glPolygonMode GL_FRONT_AND_BACK GL_LINE");
    b.l("glEnable GL_LINE_STIPPLE").l("glLineStipple 1 0x33FF");
    b.l("glBegin GL_QUADS");
    for q in 0..2 {
        let o = q as f32 * 30.0;
        color(&mut b, q);
        b.v2(4.0 + o, 4.0)
            .v2(28.0 + o, 6.0)
            .v2(26.0 + o, 40.0)
            .v2(6.0 + o, 36.0);
    }
    b.l("glEnd");
    b.l("glBegin GL_POLYGON");
    color(&mut b, 5);
    for (x, y) in star(32.0, 52.0, 10.0, 9.0, 4) {
        b.v2(x, y);
    }
    b.l("glEnd");
    out.push(done(b));
    out
}

fn fragment_ops() -> Vec<GenCase> {
    let mut out = Vec::new();
    let equations = [
        ("add", "GL_FUNC_ADD"),
        ("subtract", "GL_FUNC_SUBTRACT"),
        ("reverse-subtract", "GL_FUNC_REVERSE_SUBTRACT"),
        ("min", "GL_MIN"),
        ("max", "GL_MAX"),
    ];
    for (tag, eq) in equations {
        let mut b = program(
            &format!("blend-equation-{tag}"),
            &format!(
                "glBlendEquation({eq}) with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over colour bars"
            ),
        );
        for k in 0..4 {
            color(&mut b, k + 6);
            b.l(format!("glRecti {} 0 {} 64", k * 16, k * 16 + 16));
        }
        b.l("glEnable GL_BLEND").l(format!("glBlendEquation {eq}"));
        b.l("glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
        for k in 0..4 {
            b.color4([0.9, 0.3 + 0.2 * k as f32, 0.1, 0.25 * (k + 1) as f32]);
            b.l(format!("glRecti 0 {} 64 {}", k * 16 + 2, k * 16 + 14));
        }
        b.l("glGetIntegerv GL_BLEND_EQUATION");
        out.push(done(b));
    }

    // Every factor as the source and as the destination, against a fixed partner.
    let factors = [
        "GL_ZERO",
        "GL_ONE",
        "GL_SRC_COLOR",
        "GL_ONE_MINUS_SRC_COLOR",
        "GL_DST_COLOR",
        "GL_ONE_MINUS_DST_COLOR",
        "GL_SRC_ALPHA",
        "GL_ONE_MINUS_SRC_ALPHA",
        "GL_DST_ALPHA",
        "GL_ONE_MINUS_DST_ALPHA",
        "GL_SRC_ALPHA_SATURATE",
        "GL_CONSTANT_COLOR",
        "GL_ONE_MINUS_CONSTANT_COLOR",
        "GL_CONSTANT_ALPHA",
        "GL_ONE_MINUS_CONSTANT_ALPHA",
    ];
    for (tag, partner, src) in [
        ("source", "GL_ONE_MINUS_SRC_ALPHA", true),
        ("destination", "GL_SRC_ALPHA", false),
    ] {
        let mut b = program_sized(
            &format!("blend-factors-{tag}"),
            &format!("every blend factor as the {tag} factor (the other {partner}), a glBlendColor of 0.2 0.5 0.8 0.4"),
            60,
            64,
        );
        b.l("glClearColor 0.3 0.6 0.2 0.7")
            .l("glClear GL_COLOR_BUFFER_BIT");
        b.l("glEnable GL_BLEND").l("glBlendColor 0.2 0.5 0.8 0.4");
        for (k, fac) in factors.iter().enumerate() {
            if src {
                b.l(format!("glBlendFunc {fac} {partner}"));
            } else {
                b.l(format!("glBlendFunc {partner} {fac}"));
            }
            b.color4([0.8, 0.4, 0.1 + 0.05 * k as f32, 0.35 + 0.04 * k as f32]);
            b.l(format!("glRecti {} 0 {} 64", k * 4, k * 4 + 4));
        }
        out.push(done(b));
    }

    let mut b = program(
        "blend-separate",
        "glBlendFuncSeparate with different colour and alpha factors, read back through glReadPixels",
    );
    b.l("glClearColor 0.5 0.25 0.75 0.5")
        .l("glClear GL_COLOR_BUFFER_BIT");
    b.l("glEnable GL_BLEND");
    b.l("glBlendFuncSeparate GL_SRC_ALPHA GL_ONE GL_ZERO GL_ONE_MINUS_SRC_ALPHA");
    b.l("glColor4f 0.2 0.9 0.4 0.6").l("glRecti 8 8 40 40");
    b.l("glBlendFuncSeparate GL_ONE_MINUS_DST_COLOR GL_CONSTANT_COLOR GL_CONSTANT_ALPHA GL_DST_ALPHA");
    b.l("glBlendColor 0.9 0.1 0.5 0.3")
        .l("glColor4f 0.7 0.7 0.2 0.8")
        .l("glRecti 24 24 56 56");
    b.l("glReadPixels 30 30 1 1 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glGetIntegerv GL_BLEND_SRC_RGB")
        .l("glGetIntegerv GL_BLEND_DST_RGB");
    b.l("glGetIntegerv GL_BLEND_SRC_ALPHA")
        .l("glGetIntegerv GL_BLEND_DST_ALPHA");
    b.l("glGetFloatv GL_BLEND_COLOR");
    out.push(done(b));

    let mut b = program(
        "blend-color-clamped",
        "glBlendColor outside [0, 1] blends with its clamped value, and reads back clamped",
    );
    b.l("glEnable GL_BLEND").l("glBlendColor 1.5 -0.5 0.5 2");
    b.l("glBlendFunc GL_CONSTANT_COLOR GL_ONE_MINUS_CONSTANT_ALPHA");
    b.l("glColor3f 0.6 0.8 1").l("glRecti 4 4 60 60");
    b.l("glGetFloatv GL_BLEND_COLOR")
        .l("glGetIntegerv GL_BLEND_COLOR");
    out.push(done(b));

    let ops = crate::diff::generator::LOGIC_OPS;
    let mut b = program(
        "logic-ops",
        "all sixteen glLogicOp opcodes over colour bars, GL_COLOR_LOGIC_OP",
    );
    for k in 0..4 {
        color(&mut b, k + 2);
        b.l(format!("glRecti 0 {} 64 {}", k * 16, k * 16 + 16));
    }
    b.l("glEnable GL_COLOR_LOGIC_OP");
    b.color4([0.9, 0.55, 0.3, 0.6]);
    for (k, op) in ops.iter().enumerate() {
        b.l(format!("glLogicOp {op}"));
        b.l(format!("glRecti {} 4 {} 60", k * 4, k * 4 + 3));
    }
    b.l("glGetIntegerv GL_LOGIC_OP_MODE");
    out.push(done(b));

    let mut b = program(
        "logic-op-xor",
        "GL_XOR drawing twice erases (the classic rubber band), and the logic op takes the place of blending",
    );
    b.l("glEnable GL_BLEND").l("glBlendFunc GL_ONE GL_ONE");
    b.l("glEnable GL_COLOR_LOGIC_OP")
        .l("glLogicOp GL_XOR")
        .l("glColor3f 1 1 1");
    for _ in 0..2 {
        b.l("glBegin GL_LINE_LOOP")
            .v2(8.0, 8.0)
            .v2(56.0, 8.0)
            .v2(56.0, 56.0)
            .v2(8.0, 56.0)
            .l("glEnd");
    }
    b.l("glColor3f 0.5 1 0").l("glRecti 20 20 44 44");
    b.l("glEnable GL_LOGIC_OP").l("glIsEnabled GL_LOGIC_OP");
    out.push(done(b));

    let funcs = [
        "GL_NEVER",
        "GL_LESS",
        "GL_EQUAL",
        "GL_LEQUAL",
        "GL_GREATER",
        "GL_NOTEQUAL",
        "GL_GEQUAL",
        "GL_ALWAYS",
    ];
    let mut b = program(
        "alpha-test",
        "GL_ALPHA_TEST with each glAlphaFunc over an alpha ramp, reference 0.5",
    );
    b.l("glEnable GL_ALPHA_TEST");
    for (k, func) in funcs.iter().enumerate() {
        b.l(format!("glAlphaFunc {func} 0.5"));
        let x = (k * 8) as f32;
        b.l("glBegin GL_QUADS");
        b.color4([1.0, 0.3, 0.1 * k as f32, 0.0])
            .v2(x, 0.0)
            .v2(x + 7.0, 0.0);
        b.color4([1.0, 0.3, 0.1 * k as f32, 1.0])
            .v2(x + 7.0, 64.0)
            .v2(x, 64.0);
        b.l("glEnd");
    }
    b.l("glGetIntegerv GL_ALPHA_TEST_FUNC")
        .l("glGetFloatv GL_ALPHA_TEST_REF");
    out.push(done(b));

    let mut b = program(
        "alpha-test-depth",
        "a fragment the alpha test rejects writes no depth: a transparent-cutout quad in front of another",
    );
    b.l("glEnable GL_DEPTH_TEST")
        .l("glEnable GL_ALPHA_TEST")
        .l("glAlphaFunc GL_GEQUAL 0.4");
    b.l("glBegin GL_QUADS");
    b.color4([0.0, 1.0, 0.0, 0.0])
        .v3([4.0, 4.0, 0.5])
        .v3([60.0, 4.0, 0.5]);
    b.color4([0.0, 1.0, 0.0, 1.0])
        .v3([60.0, 60.0, 0.5])
        .v3([4.0, 60.0, 0.5]);
    b.l("glEnd");
    b.l("glDisable GL_ALPHA_TEST").l("glColor3f 1 0 0");
    b.l("glBegin GL_QUADS")
        .v3([10.0, 10.0, -0.5])
        .v3([54.0, 10.0, -0.5])
        .v3([54.0, 54.0, -0.5])
        .v3([10.0, 54.0, -0.5])
        .l("glEnd");
    b.l("glAlphaFunc GL_LESS 7")
        .l("glGetFloatv GL_ALPHA_TEST_REF");
    out.push(done(b));

    let mut b = program("scissor", "GL_SCISSOR_TEST on triangles, lines and points");
    b.l("glEnable GL_SCISSOR_TEST").l("glScissor 8 12 40 30");
    b.l("glColor3f 0 0.7 1")
        .l("glBegin GL_TRIANGLES")
        .v2(0.0, 0.0)
        .v2(64.0, 10.0)
        .v2(20.0, 64.0)
        .l("glEnd");
    line_fan(&mut b, 30.0, 30.0, 30.0, 8);
    b.l("glPointSize 5")
        .l("glColor3f 1 1 1")
        .l("glBegin GL_POINTS")
        .v2(8.0, 12.0)
        .v2(47.5, 41.5)
        .l("glEnd");
    out.push(done(b));

    let mut b = program(
        "clip-planes",
        "two user clip planes cut a smooth-shaded fan, its lines and its points",
    );
    b.l("glClipPlane GL_CLIP_PLANE0 {1 1 0 -30}")
        .l("glEnable GL_CLIP_PLANE0");
    b.l("glClipPlane GL_CLIP_PLANE2 {0 -1 0 50}")
        .l("glEnable GL_CLIP_PLANE2");
    b.l("glBegin GL_TRIANGLE_FAN");
    color(&mut b, 0);
    b.v2(32.0, 32.0);
    for (i, (x, y)) in star(32.0, 32.0, 30.0, 30.0, 6).into_iter().enumerate() {
        color(&mut b, i + 1);
        b.v2(x, y);
    }
    b.l("glEnd");
    b.l("glColor3f 1 1 1")
        .l("glBegin GL_LINES")
        .v2(0.0, 60.0)
        .v2(64.0, 0.0)
        .l("glEnd");
    out.push(done(b));
    out
}

fn modes_and_state() -> Vec<GenCase> {
    let mut out = Vec::new();
    let mut b = program(
        "strings",
        "glGetString of every name a program prints, and an invalid one",
    );
    // 0x8B8C is GL 2.0's GL_SHADING_LANGUAGE_VERSION: not a GL 1.5 name, and Mesa's GL
    // 4.5 context answers it, so only its error is compared here.
    b.l("glGetString GL_EXTENSIONS").l("glGetError");
    b.l("glGetString 0x1F04").l("glGetError");
    out.push(done(b));

    let mut b = program("limits", "the implementation limits a program prints");
    for q in [
        "glGetIntegerv GL_MAX_LIGHTS",
        "glGetIntegerv GL_MAX_CLIP_PLANES",
        "glGetIntegerv GL_MAX_MODELVIEW_STACK_DEPTH",
        "glGetIntegerv GL_MAX_PROJECTION_STACK_DEPTH",
        "glGetIntegerv GL_MAX_ATTRIB_STACK_DEPTH",
        "glGetIntegerv GL_MAX_VIEWPORT_DIMS",
        "glGetIntegerv GL_SUBPIXEL_BITS",
        "glGetFloatv GL_ALIASED_LINE_WIDTH_RANGE",
        "glGetFloatv GL_SMOOTH_LINE_WIDTH_RANGE",
        "glGetFloatv GL_LINE_WIDTH_GRANULARITY",
        "glGetFloatv GL_ALIASED_POINT_SIZE_RANGE",
        "glGetFloatv GL_SMOOTH_POINT_SIZE_RANGE",
        "glGetFloatv GL_POINT_SIZE_GRANULARITY",
        "glGetIntegerv GL_RED_BITS",
        "glGetIntegerv GL_DEPTH_BITS",
        "glGetIntegerv GL_STENCIL_BITS",
        "glGetIntegerv GL_ACCUM_RED_BITS",
        "glGetIntegerv GL_AUX_BUFFERS",
        "glGetBooleanv GL_DOUBLEBUFFER",
        "glGetBooleanv GL_RGBA_MODE",
        "glGetBooleanv GL_STEREO",
        "glGetIntegerv GL_SAMPLE_BUFFERS",
    ] {
        b.l(q);
    }
    out.push(done(b));

    let mut b = program(
        "push-attrib-enable",
        "glPushAttrib(GL_ENABLE_BIT) around enabling depth test, blending, stipple and smoothing; glPopAttrib restores them",
    );
    b.l("glPushAttrib GL_ENABLE_BIT");
    for cap in [
        "GL_BLEND",
        "GL_LINE_STIPPLE",
        "GL_LINE_SMOOTH",
        "GL_POLYGON_STIPPLE",
        "GL_ALPHA_TEST",
        "GL_CULL_FACE",
    ] {
        b.l(format!("glEnable {cap}"));
    }
    b.l("glGetIntegerv GL_ATTRIB_STACK_DEPTH");
    b.l("glPopAttrib");
    for cap in [
        "GL_BLEND",
        "GL_LINE_STIPPLE",
        "GL_LINE_SMOOTH",
        "GL_POLYGON_STIPPLE",
        "GL_ALPHA_TEST",
        "GL_CULL_FACE",
    ] {
        b.l(format!("glIsEnabled {cap}"));
    }
    line_fan(&mut b, 32.0, 32.0, 26.0, 8);
    out.push(done(b));

    // The current colour's group is pushed and popped on its own: Mesa 22.3 forgets to
    // restore it across a nested push (see tests/mesa_divergences.rs).
    let mut b = program(
        "push-attrib-groups",
        "glPushAttrib of the current, colour, line, point, polygon, depth, scissor, viewport, transform and hint groups, nested; each glPopAttrib restores its own",
    );
    b.l("glPushAttrib GL_CURRENT_BIT")
        .l("glColor3f 1 0 1")
        .l("glEdgeFlag GL_FALSE");
    b.l("glRecti 2 2 10 10").l("glPopAttrib");
    b.l("glGetFloatv GL_CURRENT_COLOR")
        .l("glGetBooleanv GL_EDGE_FLAG");
    b.l("glPushAttrib GL_COLOR_BUFFER_BIT");
    b.l("glEnable GL_BLEND")
        .l("glBlendFunc GL_ONE GL_ONE")
        .l("glLogicOp GL_XOR");
    b.l("glPushAttrib GL_LINE_BIT|GL_POINT_BIT|GL_POLYGON_BIT");
    b.l("glLineWidth 5")
        .l("glLineStipple 3 0xF0F0")
        .l("glPointSize 7")
        .l("glPolygonMode GL_FRONT GL_LINE");
    b.l("glBegin GL_LINES")
        .v2(4.0, 4.0)
        .v2(60.0, 20.0)
        .l("glEnd");
    b.l("glPopAttrib");
    b.l("glGetFloatv GL_LINE_WIDTH")
        .l("glGetIntegerv GL_LINE_STIPPLE_REPEAT")
        .l("glGetIntegerv GL_POLYGON_MODE");
    b.l("glBegin GL_LINES")
        .v2(4.0, 30.0)
        .v2(60.0, 40.0)
        .l("glEnd");
    b.l("glPopAttrib");
    b.l("glIsEnabled GL_BLEND")
        .l("glGetIntegerv GL_LOGIC_OP_MODE");
    b.l("glRecti 20 44 44 60");
    b.l("glPushAttrib GL_DEPTH_BUFFER_BIT|GL_SCISSOR_BIT|GL_VIEWPORT_BIT|GL_TRANSFORM_BIT|GL_HINT_BIT");
    b.l("glDepthFunc GL_ALWAYS")
        .l("glScissor 1 2 3 4")
        .l("glViewport 0 0 10 10")
        .l("glMatrixMode GL_PROJECTION");
    b.l("glHint GL_FOG_HINT GL_NICEST");
    b.l("glPopAttrib");
    b.l("glGetIntegerv GL_DEPTH_FUNC")
        .l("glGetIntegerv GL_SCISSOR_BOX")
        .l("glGetIntegerv GL_VIEWPORT");
    b.l("glGetIntegerv GL_MATRIX_MODE")
        .l("glGetIntegerv GL_FOG_HINT");
    // The groups whose state is unmodelled or has no other case here push and pop too.
    b.l("glPushAttrib GL_POLYGON_STIPPLE_BIT|GL_PIXEL_MODE_BIT|GL_MULTISAMPLE_BIT|GL_FOG_BIT|GL_EVAL_BIT|GL_TEXTURE_BIT");
    b.l("glGetIntegerv GL_ATTRIB_STACK_DEPTH")
        .l("glPopAttrib")
        .get_error();
    out.push(done(b));

    let mut b = program(
        "push-attrib-lighting",
        "glPushAttrib(GL_LIGHTING_BIT) around a lit, colour-material sphere of quads; the material comes back as it was",
    );
    b.l("glPushAttrib GL_LIGHTING_BIT");
    b.l("glEnable GL_LIGHTING")
        .l("glEnable GL_LIGHT0")
        .l("glEnable GL_COLOR_MATERIAL");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {0.3 0.5 1 0}");
    b.l("glColor3f 0.9 0.5 0.1");
    b.l("glBegin GL_QUADS").normal([0.0, 0.0, 1.0]);
    b.v2(8.0, 8.0)
        .v2(56.0, 8.0)
        .v2(56.0, 56.0)
        .v2(8.0, 56.0)
        .l("glEnd");
    b.l("glPopAttrib");
    b.l("glIsEnabled GL_LIGHTING")
        .l("glGetMaterialfv GL_FRONT GL_DIFFUSE")
        .l("glGetLightfv GL_LIGHT0 GL_POSITION");
    b.l("glColor3f 0 0 1").l("glRecti 24 24 40 40");
    out.push(done(b));

    let mut b = program(
        "push-attrib-stack",
        "GL_STACK_OVERFLOW on the 17th glPushAttrib, GL_STACK_UNDERFLOW after the 16th glPopAttrib, GL_ALL_ATTRIB_BITS",
    );
    for _ in 0..17 {
        b.l("glPushAttrib GL_ALL_ATTRIB_BITS");
    }
    b.l("glGetError").l("glGetIntegerv GL_ATTRIB_STACK_DEPTH");
    for _ in 0..17 {
        b.l("glPopAttrib");
    }
    b.l("glGetError").l("glGetIntegerv GL_ATTRIB_STACK_DEPTH");
    out.push(done(b));

    let mut b = program(
        "color-variants",
        "glColor in every type: bytes, shorts, ints, unsigned and float forms map to [0, 1] as GL 1.5 Table 2.9",
    );
    let calls = [
        "glColor3b 127 64 -128",
        "glColor4b 100 -50 0 127",
        "glColor3s 32767 16000 -20000",
        "glColor4s 8000 32767 -1 20000",
        "glColor3i 2147483647 1073741824 -2147483648",
        "glColor4i 536870912 2147483647 0 1610612736",
        "glColor3us 65535 32768 1000",
        "glColor4us 12345 65535 40000 50000",
        "glColor3ui 4294967295 2147483648 100000000",
        "glColor4ui 3000000000 1000000000 4294967295 2000000000",
        "glColor3bv {10 20 30}",
        "glColor4bv {127 127 0 64}",
        "glColor3sv {30000 10000 5000}",
        "glColor4sv {1000 2000 3000 32767}",
        "glColor3iv {2000000000 1000000000 500000000}",
        "glColor4iv {100 200 300 2147483647}",
        "glColor3usv {65535 0 32768}",
        "glColor4usv {1 2 65535 65535}",
        "glColor3uiv {4294967295 0 2147483648}",
        "glColor4uiv {1 4294967295 3000000000 4294967295}",
    ];
    for (k, c) in calls.iter().enumerate() {
        b.l(*c).l("glGetFloatv GL_CURRENT_COLOR");
        let x = (k % 10) as f32 * 6.4;
        let y = (k / 10) as f32 * 32.0;
        b.l(format!(
            "glRectf {} {} {} {}",
            f(x),
            f(y),
            f(x + 6.0),
            f(y + 30.0)
        ));
    }
    out.push(done(b));

    let mut b = program(
        "material-in-begin-end",
        "glMaterialfv and glColor between glBegin and glEnd, per vertex, on a lit smooth-shaded strip",
    );
    b.l("glEnable GL_LIGHTING")
        .l("glEnable GL_LIGHT0")
        .l("glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.4 0.4 0.4 1}");
    b.l("glBegin GL_TRIANGLE_STRIP").normal([0.0, 0.0, 1.0]);
    for i in 0..8 {
        let c = PALETTE[i % PALETTE.len()];
        b.l(format!(
            "glMaterialfv GL_FRONT_AND_BACK GL_AMBIENT_AND_DIFFUSE {{{} {} {} 1}}",
            f(c[0]),
            f(c[1]),
            f(c[2])
        ));
        b.v2(
            4.0 + (i / 2) as f32 * 18.0,
            if i % 2 == 0 { 8.0 } else { 56.0 },
        );
    }
    b.l("glEnd");
    b.l("glGetMaterialfv GL_FRONT GL_AMBIENT")
        .l("glGetMaterialiv GL_BACK GL_DIFFUSE");
    out.push(done(b));

    let mut b = program(
        "draw-buffer",
        "glDrawBuffer(GL_NONE) draws no colour (depth still written); GL_BACK names the one buffer of a single-buffered window",
    );
    b.l("glEnable GL_DEPTH_TEST")
        .l("glDrawBuffer GL_NONE")
        .l("glColor3f 1 0 0");
    b.l("glBegin GL_QUADS")
        .v3([8.0, 8.0, -0.5])
        .v3([40.0, 8.0, -0.5])
        .v3([40.0, 40.0, -0.5])
        .v3([8.0, 40.0, -0.5])
        .l("glEnd");
    b.l("glClear GL_COLOR_BUFFER_BIT");
    b.l("glDrawBuffer GL_BACK")
        .l("glGetError")
        .l("glGetIntegerv GL_DRAW_BUFFER");
    b.l("glColor3f 0 1 0").l("glRecti 20 20 56 56");
    b.l("glDrawBuffer GL_FRONT_AND_BACK")
        .l("glColor3f 0 0 1")
        .l("glRecti 44 0 64 10");
    b.l("glReadBuffer GL_BACK")
        .l("glGetIntegerv GL_READ_BUFFER");
    b.l("glReadPixels 30 30 1 1 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glReadBuffer GL_FRONT").l("glDrawBuffer GL_FRONT");
    out.push(done(b));

    let mut b = program(
        "read-pixels-pack",
        "glReadPixels of a 3×2 block with GL_PACK_ALIGNMENT 8, row length 5, skipped pixels and rows",
    );
    for k in 0..4 {
        color(&mut b, k);
        b.l(format!("glRecti {} 0 {} 64", k * 2, k * 2 + 2));
    }
    b.l("glReadPixels 0 0 3 2 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glPixelStorei GL_PACK_ALIGNMENT 8")
        .l("glPixelStorei GL_PACK_ROW_LENGTH 5");
    b.l("glReadPixels 0 0 3 2 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glPixelStorei GL_PACK_SKIP_PIXELS 1")
        .l("glPixelStoref GL_PACK_SKIP_ROWS 1.4");
    b.l("glReadPixels 1 0 3 2 GL_RGBA GL_UNSIGNED_BYTE");
    b.l("glGetIntegerv GL_PACK_SKIP_ROWS")
        .l("glGetIntegerv GL_PACK_ROW_LENGTH");
    out.push(done(b));

    let mut b = program(
        "vertex-variants",
        "glVertex in every form: 2, 3 and 4 components of shorts, ints, floats and doubles, and the vector forms",
    );
    b.l("glBegin GL_POINTS");
    let verts = [
        "glVertex2s 3 3",
        "glVertex2i 6 3",
        "glVertex2f 9.5 3.5",
        "glVertex2d 12.25 3.75",
        "glVertex3s 3 6 0",
        "glVertex3i 6 6 0",
        "glVertex3f 9.5 6.5 0.5",
        "glVertex3d 12.25 6.75 -0.5",
        "glVertex4s 6 18 0 2",
        "glVertex4i 12 18 0 2",
        "glVertex4f 19 13 0 1",
        "glVertex4d 44.5 9.5 0 2",
        "glVertex2sv {3 9}",
        "glVertex2iv {6 9}",
        "glVertex2fv {9.5 9.5}",
        "glVertex2dv {12.25 9.75}",
        "glVertex3sv {3 12 0}",
        "glVertex3iv {6 12 0}",
        "glVertex3fv {9.5 12.5 0}",
        "glVertex3dv {12.25 12.75 0}",
        "glVertex4sv {6 30 0 2}",
        "glVertex4iv {12 30 0 2}",
        "glVertex4fv {19 15 0 1}",
        "glVertex4dv {44.5 15.5 0 2}",
    ];
    for (k, v) in verts.iter().enumerate() {
        color(&mut b, k);
        b.l(*v);
    }
    b.l("glEnd");
    out.push(done(b));

    let mut b = program(
        "normal-variants",
        "glNormal in every type on lit rectangles: byte, short and int normals map to [-1, 1]",
    );
    b.l("glEnable GL_LIGHTING")
        .l("glEnable GL_LIGHT0")
        .l("glEnable GL_NORMALIZE");
    b.l("glLightfv GL_LIGHT0 GL_POSITION {0.2 0.3 1 0}");
    let normals = [
        "glNormal3b 20 -40 100",
        "glNormal3s 5000 3000 30000",
        "glNormal3i 100000000 -900000000 2000000000",
        "glNormal3f 0.3 0.3 0.9",
        "glNormal3d -0.2 0.5 0.8",
        "glNormal3bv {-60 30 90}",
        "glNormal3sv {-9000 -9000 30000}",
        "glNormal3iv {0 1000000000 2000000000}",
        "glNormal3fv {0.7 0 0.7}",
        "glNormal3dv {0 -0.6 0.8}",
    ];
    for (k, n) in normals.iter().enumerate() {
        b.l(*n).l("glGetFloatv GL_CURRENT_NORMAL");
        let x = (k % 5) as f32 * 12.8;
        let y = (k / 5) as f32 * 32.0;
        b.l(format!(
            "glRectf {} {} {} {}",
            f(x),
            f(y),
            f(x + 12.0),
            f(y + 30.0)
        ));
    }
    out.push(done(b));

    let mut b = program(
        "light-model",
        "glLightModelfv and glLightModeliv: ambient, two-sided lighting and a local viewer on a lit, turned quad",
    );
    b.l("glEnable GL_LIGHTING").l("glEnable GL_LIGHT0");
    b.l("glLightModelfv GL_LIGHT_MODEL_AMBIENT {0.5 0.1 0.1 1}");
    b.l("glLightModeliv GL_LIGHT_MODEL_TWO_SIDE {1}")
        .l("glLightModelfv GL_LIGHT_MODEL_LOCAL_VIEWER {1}");
    b.l("glMaterialfv GL_BACK GL_DIFFUSE {0 0.8 0.2 1}");
    b.l("glBegin GL_QUADS").normal([0.0, 0.0, 1.0]);
    b.v2(8.0, 8.0)
        .v2(8.0, 56.0)
        .v2(56.0, 56.0)
        .v2(56.0, 8.0)
        .l("glEnd");
    b.l("glGetFloatv GL_LIGHT_MODEL_AMBIENT")
        .l("glGetIntegerv GL_LIGHT_MODEL_TWO_SIDE");
    out.push(done(b));

    let mut b = program(
        "light-material-integers",
        "glGetLightiv and glGetMaterialiv of every parameter: colours map to integers linearly, the rest truncate",
    );
    b.l("glLightfv GL_LIGHT1 GL_AMBIENT {0.25 0.5 -0.75 1}")
        .l("glLightfv GL_LIGHT1 GL_POSITION {1.7 -2.2 3.9 1}");
    b.l("glLightf GL_LIGHT1 GL_SPOT_CUTOFF 45.5")
        .l("glLightf GL_LIGHT1 GL_SPOT_EXPONENT 12.9");
    b.l("glLightfv GL_LIGHT1 GL_SPOT_DIRECTION {0.5 -0.5 -2.5}")
        .l("glLightf GL_LIGHT1 GL_LINEAR_ATTENUATION 2.5");
    for p in [
        "GL_AMBIENT",
        "GL_DIFFUSE",
        "GL_SPECULAR",
        "GL_POSITION",
        "GL_SPOT_DIRECTION",
        "GL_SPOT_EXPONENT",
        "GL_SPOT_CUTOFF",
        "GL_CONSTANT_ATTENUATION",
        "GL_LINEAR_ATTENUATION",
        "GL_QUADRATIC_ATTENUATION",
    ] {
        b.l(format!("glGetLightiv GL_LIGHT1 {p}"));
    }
    b.l("glMaterialfv GL_FRONT GL_EMISSION {0.1 0.2 0.3 0.4}")
        .l("glMaterialf GL_FRONT GL_SHININESS 17.5");
    for p in [
        "GL_AMBIENT",
        "GL_DIFFUSE",
        "GL_SPECULAR",
        "GL_EMISSION",
        "GL_SHININESS",
        "GL_COLOR_INDEXES",
    ] {
        b.l(format!("glGetMaterialiv GL_FRONT {p}"));
    }
    b.l("glGetLightiv GL_LIGHT1 GL_SHININESS").l("glGetError");
    b.l("glGetMaterialiv GL_FRONT_AND_BACK GL_AMBIENT")
        .l("glGetError");
    out.push(done(b));

    let mut b = program(
        "hints",
        "glHint of every GL 1.x target: the picture does not change",
    );
    for t in [
        "GL_PERSPECTIVE_CORRECTION_HINT",
        "GL_POINT_SMOOTH_HINT",
        "GL_LINE_SMOOTH_HINT",
        "GL_POLYGON_SMOOTH_HINT",
        "GL_FOG_HINT",
        "GL_GENERATE_MIPMAP_HINT",
        "GL_TEXTURE_COMPRESSION_HINT",
    ] {
        b.l(format!("glHint {t} GL_FASTEST"))
            .l(format!("glGetIntegerv {t}"));
    }
    b.l("glBegin GL_TRIANGLES");
    for (i, (x, y)) in [(4.0, 4.0), (60.0, 14.0), (24.0, 60.0)].iter().enumerate() {
        color(&mut b, i);
        b.v2(*x, *y);
    }
    b.l("glEnd");
    out.push(done(b));
    out
}
