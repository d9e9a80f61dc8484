//! Draws are recorded and rasterized when pixels are needed (`pipeline::binned`): every
//! way of reading pixels sees every draw issued before it, in order, and glFinish and
//! glFlush complete them.

use minigl::gl::*;
use minigl::{Context, Gl};

const N: u32 = 96;

fn triangle(gl: &mut Context, color: [f32; 3], x: f32) {
    gl.color3f(color[0], color[1], color[2]);
    gl.begin(GL_TRIANGLES);
    gl.vertex2f(x - 0.9, -0.9);
    gl.vertex2f(x + 0.9, -0.9);
    gl.vertex2f(x, 0.9);
    gl.end();
}

fn context(threads: usize) -> Context {
    let mut gl = Context::new(N, N).unwrap();
    gl.set_threads(threads);
    gl.set_parallel_min_pixels(0);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl
}

fn read(gl: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let mut px = [0u8; 4];
    gl.read_pixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px);
    px
}

#[test]
fn read_pixels_in_the_middle_of_a_frame_sees_every_earlier_draw() {
    for threads in [1, 2] {
        let mut gl = context(threads);
        triangle(&mut gl, [1.0, 0.0, 0.0], 0.0);
        assert!(gl.rendering_pending(), "the draw is recorded");
        assert_eq!(read(&mut gl, 48, 30), [255, 0, 0, 255]);
        assert!(!gl.rendering_pending());
        triangle(&mut gl, [0.0, 0.0, 1.0], 0.2);
        assert_eq!(
            read(&mut gl, 50, 30),
            [0, 0, 255, 255],
            "the later draw on top"
        );
        triangle(&mut gl, [0.0, 1.0, 0.0], -0.2);
        let i = ((30 * N + 46) * 4) as usize;
        assert_eq!(gl.color_buffer()[i..i + 4], [0, 255, 0, 255]);
        triangle(&mut gl, [1.0, 1.0, 1.0], 0.0);
        let img = gl.to_image();
        assert_eq!(img.get_pixel(48, N - 1 - 30).0, [255, 255, 255, 255]);
    }
}

#[test]
fn finish_and_flush_complete_the_draws() {
    let mut gl = context(2);
    triangle(&mut gl, [1.0, 0.0, 0.0], 0.0);
    gl.finish();
    assert!(!gl.rendering_pending());
    triangle(&mut gl, [1.0, 0.0, 0.0], 0.0);
    gl.flush();
    assert!(!gl.rendering_pending());
}

#[test]
fn lines_and_triangles_keep_their_order() {
    // A line between two triangles: drawn at once after the first triangle is
    // rasterized, and under the second.
    let mut gl = context(2);
    triangle(&mut gl, [1.0, 0.0, 0.0], 0.0);
    gl.color3f(0.0, 1.0, 0.0);
    gl.begin(GL_LINES);
    gl.vertex2f(-1.0, 0.01);
    gl.vertex2f(1.0, 0.01);
    gl.end();
    let y = (0..N as i32)
        .find(|&y| read(&mut gl, 48, y) == [0, 255, 0, 255])
        .expect("the line is drawn over the first triangle");
    assert_eq!(read(&mut gl, 2, y), [0, 255, 0, 255], "the line outside it");
    triangle(&mut gl, [0.0, 0.0, 1.0], 0.0);
    assert_eq!(
        read(&mut gl, 48, y),
        [0, 0, 255, 255],
        "the second triangle over the line"
    );
    assert_eq!(read(&mut gl, 2, y), [0, 255, 0, 255]);
}

/// Forty overlapping, self-overlapping smooth strips.
fn draw_strips(gl: &mut Context) {
    for k in 0..40 {
        let t = k as f32 / 40.0;
        gl.begin(GL_TRIANGLE_STRIP);
        for j in 0..20 {
            let a = j as f32 * 0.3 + t * 6.0;
            gl.color3f(t, 1.0 - t, (j % 3) as f32 / 2.0);
            gl.vertex3f(a.cos() * 0.9, a.sin() * 0.9, (a * 0.7).sin());
        }
        gl.end();
    }
}

#[test]
fn thread_and_tile_counts_give_the_bytes_of_drawing_at_once() {
    let frame = |threads: usize, shift: u32| {
        let mut gl = context(threads);
        gl.set_tile_rows_shift(shift);
        gl.enable(GL_DEPTH_TEST);
        gl.clear(GL_DEPTH_BUFFER_BIT);
        draw_strips(&mut gl);
        (gl.color_buffer().to_vec(), gl.depth_buffer().to_vec())
    };
    let want = {
        let mut gl = context(1);
        gl.set_deferred_rendering(false);
        gl.enable(GL_DEPTH_TEST);
        gl.clear(GL_DEPTH_BUFFER_BIT);
        draw_strips(&mut gl);
        (gl.color_buffer().to_vec(), gl.depth_buffer().to_vec())
    };
    for (threads, shift) in [(1, 0), (1, 4), (2, 3), (3, 5), (2, 6)] {
        assert!(
            frame(threads, shift) == want,
            "{threads} threads, shift {shift}"
        );
    }
}

#[test]
fn a_resize_discards_what_was_drawn_into_the_old_buffer() {
    let mut gl = context(1);
    triangle(&mut gl, [1.0, 0.0, 0.0], 0.0);
    gl.resize(N + 10, N).unwrap();
    assert!(!gl.rendering_pending());
    assert!(gl.color_buffer().iter().all(|&b| b == 0));
}
