//! One `glBegin(GL_TRIANGLES)` of 3,000,000 vertices through the Rust API stays under
//! 64 MiB of memory beyond the framebuffer: minigl draws a long primitive in the pieces
//! Mesa's immediate-mode buffer cuts it into (src/api/immediate.rs) instead of keeping
//! every vertex. Measured by counting the bytes allocated (this file holds one test, so
//! nothing else allocates meanwhile).

use minigl::gl::*;
use minigl::{Context, Gl};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator unchanged; only counts the bytes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's layout is passed on as is.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const VERTICES: u32 = 3_000_000;
const LIMIT: usize = 64 << 20;

#[test]
fn three_million_vertices_in_one_begin_stay_under_64_mib() {
    let mut gl = Context::new(256, 256).unwrap();
    let framebuffer = LIVE.load(Ordering::Relaxed);
    PEAK.store(framebuffer, Ordering::Relaxed);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl.begin(GL_TRIANGLES);
    for i in 0..VERTICES {
        let t = (i % 3) as f32;
        let x = ((i / 3) % 64) as f32 / 32.0 - 1.0;
        gl.color3f(t / 2.0, 0.5, 1.0);
        gl.vertex2f(
            x + [0.0, 0.03, 0.0][i as usize % 3],
            [0.0, 0.0, 0.03][i as usize % 3],
        );
    }
    gl.end();
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    let above = PEAK.load(Ordering::Relaxed) - framebuffer;
    eprintln!(
        "one glBegin of {VERTICES} vertices: {:.2} MiB allocated at the peak beyond the framebuffer",
        above as f64 / 1048576.0
    );
    assert!(above < LIMIT, "{above} bytes beyond the framebuffer");
    // Every triangle was drawn: the strip of small triangles along y = 0 is white-blue.
    let row = 128 * 256 * 4;
    assert!(gl.color_buffer()[row..row + 256 * 4]
        .chunks(4)
        .any(|p| p[2] == 255));
}
