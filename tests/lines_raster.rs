//! Line rasterization (GL 1.5 section 3.4): the pixels of hand-checked segments, the
//! diamond-exit rule at segment ends, the tie rule for segments on pixel edges, wide
//! lines, and strips and loops that light each pixel of a shared vertex once.
//!
//! Expected pixel sets are derived by hand from the rules minigl follows (llvmpipe's):
//! the segment becomes a parallelogram `width` pixels tall across the major axis, with
//! ends cut across the major axis; a pixel centre on an edge is inside for left and
//! bottom edges; an end is moved half a pixel where the diamond-exit rule asks for it.

use minigl::gl::*;
use minigl::{Context, Gl};
use std::collections::BTreeSet;

const N: u32 = 16;

fn setup(gl: &mut Context) {
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, N as f64, 0.0, N as f64, -1.0, 1.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
}

/// Adds 1/255 to red per fragment, so red counts how often each pixel was hit.
fn counting(gl: &mut Context) {
    gl.enable(GL_BLEND);
    gl.blend_func(GL_ONE, GL_ONE);
    gl.color4ub(1, 0, 0, 0);
}

/// Hit count of every pixel that was hit, by (x, y) in GL window coordinates.
fn hits(gl: &mut Context) -> Vec<((u32, u32), u8)> {
    gl.color_buffer()
        .chunks(4)
        .enumerate()
        .filter(|(_, p)| p[0] != 0)
        .map(|(i, p)| ((i as u32 % N, i as u32 / N), p[0]))
        .collect()
}

fn pixels(gl: &mut Context) -> BTreeSet<(u32, u32)> {
    hits(gl).into_iter().map(|(p, _)| p).collect()
}

/// The pixels of one segment of `width` drawn with the counting colour.
fn segment(a: (f32, f32), b: (f32, f32), width: f32) -> BTreeSet<(u32, u32)> {
    let mut gl = Context::new(N, N).unwrap();
    setup(&mut gl);
    counting(&mut gl);
    gl.line_width(width);
    gl.begin(GL_LINES);
    gl.vertex2f(a.0, a.1);
    gl.vertex2f(b.0, b.1);
    gl.end();
    let h = hits(&mut gl);
    assert!(
        h.iter().all(|&(_, n)| n == 1),
        "a segment hits each pixel once: {h:?}"
    );
    pixels(&mut gl)
}

fn set(
    xs: impl IntoIterator<Item = u32>,
    ys: impl IntoIterator<Item = u32> + Clone,
) -> BTreeSet<(u32, u32)> {
    xs.into_iter()
        .flat_map(|x| ys.clone().into_iter().map(move |y| (x, y)))
        .collect()
}

#[test]
fn horizontal_segment_between_centres_leaves_out_its_last_pixel() {
    // Centres 2.5 .. 7.5 of row 3: the start pixel's diamond is left, the end's is not.
    assert_eq!(segment((2.5, 3.5), (7.5, 3.5), 1.0), set(2..=6, [3]));
    assert_eq!(segment((7.5, 3.5), (2.5, 3.5), 1.0), set(3..=7, [3]));
}

#[test]
fn vertical_segment_between_centres_leaves_out_its_last_pixel() {
    assert_eq!(segment((4.5, 1.5), (4.5, 6.5), 1.0), set([4], 1..=5));
    assert_eq!(segment((4.5, 6.5), (4.5, 1.5), 1.0), set([4], 2..=6));
}

#[test]
fn diagonal_segment_through_centres() {
    // x-major (|dx| = |dy|): one pixel per column, the one whose centre is on the line.
    let up: BTreeSet<_> = (1..=4).map(|i| (i, i)).collect();
    assert_eq!(segment((1.5, 1.5), (5.5, 5.5), 1.0), up);
    let down: BTreeSet<_> = (2..=5).map(|i| (i, i)).collect();
    assert_eq!(segment((5.5, 5.5), (1.5, 1.5), 1.0), down);
    // Falling to the right.
    let fall: BTreeSet<_> = (1..=4).map(|i| (i, 9 - i)).collect();
    assert_eq!(segment((1.5, 8.5), (5.5, 4.5), 1.0), fall);
}

#[test]
fn segment_between_pixel_edges_covers_the_pixels_it_crosses() {
    // From x = 2 to x = 6 on row 3's centre line: pixels 2..=5, four for length four.
    assert_eq!(segment((2.0, 3.5), (6.0, 3.5), 1.0), set(2..=5, [3]));
}

#[test]
fn segment_on_a_pixel_edge_lights_the_row_below_and_the_column_left() {
    // y = 4 runs between rows 3 and 4: the parallelogram spans y 3.5 .. 4.5, both row
    // centres lie on its edges, and the bottom edge is the inclusive one.
    assert_eq!(segment((2.0, 4.0), (6.0, 4.0), 1.0), set(2..=5, [3]));
    // x = 4 runs between columns 3 and 4: the left edge is the inclusive one.
    assert_eq!(segment((4.0, 2.0), (4.0, 6.0), 1.0), set([3], 2..=5));
}

#[test]
fn wide_lines_are_whole_pixels_across_the_major_axis() {
    // Width 3 about row 4: rows 3, 4 and 5.
    assert_eq!(segment((2.5, 4.5), (6.5, 4.5), 3.0), set(2..=5, 3..=5));
    // Width 2 about row 4's centre: y 3.5 .. 5.5, row 3 on the inclusive bottom edge,
    // row 5 on the exclusive top edge.
    assert_eq!(segment((2.5, 4.5), (6.5, 4.5), 2.0), set(2..=5, 3..=4));
    // Width 2.5 rounds to 3 (halfway cases up), 0.2 counts as 1.
    assert_eq!(segment((2.5, 4.5), (6.5, 4.5), 2.5), set(2..=5, 3..=5));
    assert_eq!(segment((2.5, 4.5), (6.5, 4.5), 0.2), set(2..=5, [4]));
    // A y-major wide line widens in x.
    assert_eq!(segment((6.5, 2.5), (6.5, 8.5), 3.0), set(5..=7, 2..=7));
}

#[test]
fn line_loop_at_centres_lights_its_outline_once() {
    let mut gl = Context::new(N, N).unwrap();
    setup(&mut gl);
    counting(&mut gl);
    gl.begin(GL_LINE_LOOP);
    for (x, y) in [(2.5, 2.5), (8.5, 2.5), (8.5, 8.5), (2.5, 8.5)] {
        gl.vertex2f(x, y);
    }
    gl.end();
    let h = hits(&mut gl);
    assert!(h.iter().all(|&(_, n)| n == 1), "{h:?}");
    // Each side lights the pixels from its first corner up to, not including, the next.
    let mut want = set(2..=7, [2]);
    want.extend(set([8], 2..=7));
    want.extend(set(3..=8, [8]));
    want.extend(set([2], 3..=8));
    assert_eq!(want.len(), 24);
    assert_eq!(pixels(&mut gl), want);
}

/// Draws `strip` as a `GL_LINE_STRIP` with the counting colour.
fn strip_hits(strip: &[(f32, f32)]) -> Vec<((u32, u32), u8)> {
    let mut gl = Context::new(N, N).unwrap();
    setup(&mut gl);
    counting(&mut gl);
    gl.begin(GL_LINE_STRIP);
    for &(x, y) in strip {
        gl.vertex2f(x, y);
    }
    gl.end();
    hits(&mut gl)
}

#[test]
fn line_strips_light_a_shared_vertex_pixel_once() {
    // Every vertex lies inside the diamond |x - xc| + |y - yc| < 1/2 of its pixel: the
    // segment ending there leaves that pixel out, the one starting there draws it. The
    // strips turn by at most a right angle, so no other pixel is shared either.
    let diamond = |px: u32, py: u32, ox: f32, oy: f32| {
        assert!(ox.abs() + oy.abs() < 0.5);
        (px as f32 + 0.5 + ox, py as f32 + 0.5 + oy)
    };
    let strips: [Vec<(f32, f32)>; 4] = [
        vec![
            (2.5, 2.5),
            (10.5, 2.5),
            (10.5, 9.5),
            (3.5, 12.5),
            (1.5, 7.5),
        ],
        vec![
            diamond(1, 1, 0.2, 0.1),
            diamond(5, 3, -0.3, 0.15),
            diamond(9, 3, 0.1, -0.35),
            diamond(12, 7, -0.2, -0.2),
            diamond(13, 12, 0.4, 0.05),
            diamond(9, 14, -0.05, 0.3),
        ],
        vec![
            diamond(14, 1, -0.25, 0.2),
            diamond(11, 5, 0.3, -0.1),
            diamond(8, 5, -0.1, 0.3),
            diamond(7, 9, 0.2, 0.2),
            diamond(3, 10, -0.3, -0.15),
            diamond(2, 14, 0.0, 0.45),
        ],
        vec![
            diamond(1, 8, 0.12, -0.21),
            diamond(4, 4, 0.33, 0.1),
            diamond(8, 2, -0.2, 0.25),
            diamond(12, 4, 0.05, -0.4),
            diamond(14, 9, -0.3, 0.1),
            diamond(10, 13, 0.2, -0.2),
            diamond(6, 13, -0.1, -0.3),
        ],
    ];
    for strip in &strips {
        let h = strip_hits(strip);
        assert!(h.len() > 15, "{strip:?}");
        assert!(h.iter().all(|&(_, n)| n == 1), "{strip:?}: {h:?}");
        // Every vertex pixel but the last is lit (by the segment leaving it).
        for &(x, y) in &strip[..strip.len() - 1] {
            let p = (x.floor() as u32, y.floor() as u32);
            assert!(
                h.iter().any(|&(q, _)| q == p),
                "{strip:?}: vertex pixel {p:?}"
            );
        }
        let (x, y) = strip[strip.len() - 1];
        let last = (x.floor() as u32, y.floor() as u32);
        assert!(
            h.iter().all(|&(q, _)| q != last),
            "{strip:?}: end pixel {last:?}"
        );
    }
}

#[test]
fn a_shared_vertex_outside_every_diamond_may_be_crossed_by_both_segments() {
    // (8.33, 4.1) is 0.17 + 0.4 = 0.57 from the centre of pixel (8, 4): outside its
    // diamond. The segment arriving from (6.05, 11.9) crosses that diamond (at y = 4.5,
    // x = 8.21) and leaves it before its end; the segment leaving towards (11.6, 6.66)
    // enters it (at t = 0.05, (8.49, 4.23)) and leaves it. By the diamond-exit rule both
    // produce the pixel, and llvmpipe does the same.
    let h = strip_hits(&[(6.05, 11.9), (8.33, 4.1), (11.6, 6.66)]);
    assert!(h.contains(&((8, 4), 2)), "{h:?}");
    assert_eq!(h.iter().filter(|&&(_, n)| n != 1).count(), 1, "{h:?}");
}

#[test]
fn smooth_colour_runs_along_the_major_axis() {
    // Red from 0 to 1 along a wide 45-degree line from (0.5, 2.5) to (8.5, 10.5): the
    // gradient is along x only (d red / dx = 1/8, exact here), so each column of three
    // pixels has one colour, round(255 x / 8) with x the column.
    let mut gl = Context::new(N, N).unwrap();
    setup(&mut gl);
    gl.line_width(3.0);
    gl.begin(GL_LINES);
    gl.color3f(0.0, 0.0, 1.0);
    gl.vertex2f(0.5, 2.5);
    gl.color3f(1.0, 0.0, 1.0);
    gl.vertex2f(8.5, 10.5);
    gl.end();
    let buf = gl.color_buffer();
    for x in 0..N {
        let want = (255.0 * x as f32 / 8.0).round_ties_even() as u8;
        let column: Vec<(u32, u8)> = (0..N)
            .map(|y| (y, &buf[((y * N + x) * 4) as usize..][..4]))
            .filter(|(_, p)| p[2] != 0)
            .map(|(y, p)| (y, p[0]))
            .collect();
        if x >= 8 {
            assert!(column.is_empty(), "column {x}: {column:?}");
            continue;
        }
        // Rows whose centres are within 1.5 of the line's y = x + 3 at the column centre.
        let rows: Vec<u32> = column.iter().map(|c| c.0).collect();
        assert_eq!(rows, [x + 1, x + 2, x + 3], "column {x}");
        assert!(
            column.iter().all(|&(_, r)| r == want),
            "column {x}: {column:?} want {want}"
        );
    }
}

#[test]
fn lines_are_depth_tested_with_their_interpolated_depth() {
    // glOrtho(.., -1, 1) maps object z = 1 to depth 0 and z = -1 to depth 1. A vertical
    // line whose depth runs from 0 at the bottom to 1 at the top crosses two lines at
    // depth 0.5: below the middle it is nearer and wins, above it is farther and loses.
    let mut gl = Context::new(N, N).unwrap();
    setup(&mut gl);
    gl.enable(GL_DEPTH_TEST);
    gl.depth_func(GL_LESS);
    gl.color3f(1.0, 0.0, 0.0);
    gl.begin(GL_LINES);
    // Horizontal red lines at depth 0.5 on rows 4 and 10.
    gl.vertex3f(0.5, 4.5, 0.0);
    gl.vertex3f(15.5, 4.5, 0.0);
    gl.vertex3f(0.5, 10.5, 0.0);
    gl.vertex3f(15.5, 10.5, 0.0);
    gl.end();
    gl.color3f(0.0, 1.0, 0.0);
    gl.begin(GL_LINES);
    // Green vertical line from near (z = 1 -> depth 0) at the bottom to far at the top.
    gl.vertex3f(7.5, 0.5, 1.0);
    gl.vertex3f(7.5, 15.5, -1.0);
    gl.end();
    let buf = gl.color_buffer().to_vec();
    let px = |x: u32, y: u32| buf[((y * N + x) * 4) as usize..][..3].to_vec();
    assert_eq!(px(7, 4), [0, 255, 0], "near half in front");
    assert_eq!(px(7, 10), [255, 0, 0], "far half behind");
    assert_eq!(px(7, 2), [0, 255, 0]);
    assert_eq!(px(7, 13), [0, 255, 0]);
}
