//! Deferred, binned rasterization (`minigl::pipeline::binned`) gives exactly the bytes
//! of drawing every call at once: random `minigl diff` streams replayed with tiles of
//! 1 to 64 rows and 1 to 3 threads against the same stream drawn at once
//! (`Context::set_deferred_rendering(false)`: every draw rasterized over the whole
//! framebuffer as it is issued, in the order of the calls). Colour, depth and every query line (`glReadPixels` in the
//! middle of a stream included) must be equal.

use minigl::{glt, Context};
use minigl_conformance::diff::generator::{generate, SizeChoice};

/// Streams per size.
const STREAMS: u64 = 60;

/// (threads, tile rows shift) of the binned replays.
const VARIANTS: [(usize, u32); 5] = [(1, 5), (1, 0), (2, 4), (3, 6), (2, 5)];

struct Frame {
    color: Vec<u8>,
    depth: Vec<u32>,
    lines: Vec<String>,
}

fn replay(text: &str, threads: usize, shift: u32, at_once: bool) -> Frame {
    let stream = glt::parse(text, "generated.glt").expect("a generated stream parses");
    let mut ctx = Context::new(stream.width, stream.height).expect("a valid size");
    ctx.set_threads(threads);
    ctx.set_tile_rows_shift(shift);
    ctx.set_deferred_rendering(!at_once);
    // Small frames too go through the threads.
    ctx.set_parallel_min_pixels(0);
    let mut lines = Vec::new();
    for call in &stream.calls {
        if let Some(line) = glt::replay_call(call, &mut ctx) {
            lines.push(line);
        }
        if at_once {
            assert!(!ctx.rendering_pending());
        }
    }
    Frame {
        color: ctx.color_buffer().to_vec(),
        depth: ctx.depth_buffer().to_vec(),
        lines,
    }
}

#[test]
fn binned_replays_give_the_bytes_of_drawing_each_call_at_once() {
    let mut drawn = 0;
    for size in [(64, 64), (97, 131), (160, 72)] {
        for i in 0..STREAMS {
            let seed = 7_000 + i + u64::from(size.0) * 1_000;
            let text = generate(seed, SizeChoice::Fixed(size.0, size.1)).text();
            let want = replay(
                &text,
                1,
                minigl::pipeline::binned::MAX_TILE_ROWS_SHIFT,
                true,
            );
            drawn += usize::from(want.color.chunks(4).any(|p| p != want.color[..4].as_ref()));
            for (threads, shift) in VARIANTS {
                let got = replay(&text, threads, shift, false);
                let what = format!(
                    "seed {seed} {size:?}, {threads} threads, tiles of {} rows\n{text}",
                    1 << shift
                );
                assert!(got.color == want.color, "colour differs: {what}");
                assert!(got.depth == want.depth, "depth differs: {what}");
                assert_eq!(got.lines, want.lines, "queries differ: {what}");
            }
        }
    }
    // The streams draw something (a test of blank frames would prove nothing).
    assert!(drawn > STREAMS as usize, "{drawn} streams drew something");
}
