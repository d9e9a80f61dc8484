//! Contexts on several threads at once, each current on its own thread, render byte for
//! byte what they render alone: every conformance case is replayed through the C entry
//! points on OSMesa contexts, first on one thread, then split over 8 threads running
//! together, and the buffers (and query lines) are compared. Creating and destroying
//! contexts under that load leaks nothing: the resident set stays flat over 1,000
//! create/draw/destroy cycles.

use minigl_c::osmesa::*;
use minigl_c::through_c::ThroughC;
use std::path::{Path, PathBuf};

const THREADS: usize = 8;
const CYCLES: usize = 1000;
/// Largest RSS growth allowed over the measured cycles (allocator noise, no per-cycle leak:
/// one leaked 64×64 context is over 32 KiB, so 1,000 would be over 32 MiB).
const MAX_RSS_GROWTH_KIB: i64 = 2048;

fn cases() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "glt") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../conformance/cases"),
        &mut out,
    );
    out.sort();
    out
}

/// A rendered case: the buffer's bytes and the query lines.
type Rendered = Option<(Vec<u8>, Vec<String>)>;

/// Replays one case on a new OSMesa context.
fn render(path: &Path) -> Rendered {
    let stream = minigl::glt::parse_file(path).ok()?;
    let (w, h) = (stream.width, stream.height);
    let mut buf = vec![0u8; w as usize * h as usize * 4];
    let ctx = OSMesaCreateContextExt(
        minigl_c::buffer::OSMESA_RGBA,
        24,
        0,
        0,
        std::ptr::null_mut(),
    );
    assert!(!ctx.is_null());
    let made = OSMesaMakeCurrent(
        ctx,
        buf.as_mut_ptr().cast(),
        minigl::gl::GL_UNSIGNED_BYTE,
        w as i32,
        h as i32,
    );
    assert_eq!(made, 1);
    let mut gl = ThroughC::default();
    let lines = minigl::glt::replay(&stream, &mut gl);
    minigl::Gl::finish(&mut gl);
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
    Some((buf, lines))
}

fn rss_kib() -> i64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: i64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

fn cycle(i: usize) {
    let mut buf = vec![0u8; 64 * 64 * 4];
    let ctx = OSMesaCreateContextExt(
        minigl_c::buffer::OSMESA_RGBA,
        24,
        0,
        0,
        std::ptr::null_mut(),
    );
    assert_eq!(
        OSMesaMakeCurrent(
            ctx,
            buf.as_mut_ptr().cast(),
            minigl::gl::GL_UNSIGNED_BYTE,
            64,
            64
        ),
        1
    );
    let gl = &mut ThroughC::default();
    use minigl::Gl;
    gl.clear(minigl::gl::GL_COLOR_BUFFER_BIT);
    gl.begin(minigl::gl::GL_TRIANGLES);
    gl.color3f(1.0, (i % 7) as f32 / 7.0, 0.0);
    gl.vertex2f(-1.0, -1.0);
    gl.vertex2f(1.0, -1.0);
    gl.vertex2f(0.0, 1.0);
    gl.end();
    gl.finish();
    assert_eq!(buf[(32 * 64 + 32) * 4], 255);
    OSMesaDestroyContext(ctx);
    assert!(OSMesaGetCurrentContext().is_null());
}

#[test]
fn eight_threads_render_the_corpus_as_one_and_leak_nothing() {
    let cases = cases();
    assert!(cases.len() > 100, "{} cases", cases.len());
    let serial: Vec<_> = cases.iter().map(|c| render(c)).collect();
    let rendered = serial.iter().filter(|r| r.is_some()).count();
    // The corpus under 8 threads, while create/destroy cycles run on each thread too.
    let warm = rss_kib();
    for i in 0..50 {
        cycle(i);
    }
    let before = rss_kib();
    let parallel: Vec<Vec<(usize, Rendered)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let cases = &cases;
                s.spawn(move || {
                    let mut out = Vec::new();
                    for (i, c) in cases.iter().enumerate().filter(|(i, _)| i % THREADS == t) {
                        out.push((i, render(c)));
                        // One create/draw/destroy cycle between cases: contexts come and go
                        // while the other threads render.
                        cycle(i);
                    }
                    out
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut compared = 0;
    for (i, r) in parallel.into_iter().flatten() {
        assert_eq!(
            r,
            serial[i],
            "{} differs between 8 threads and one",
            cases[i].display()
        );
        compared += 1;
    }
    assert_eq!(compared, cases.len());
    // 1,000 more cycles on 8 threads; RSS must not grow with them.
    let mid = rss_kib();
    std::thread::scope(|s| {
        for t in 0..THREADS {
            s.spawn(move || {
                for i in 0..CYCLES / THREADS {
                    cycle(t * CYCLES + i);
                }
            });
        }
    });
    let after = rss_kib();
    println!(
        "{rendered} of {} cases rendered, byte-identical on {THREADS} threads; RSS KiB: warm {warm}, before {before}, after corpus {mid}, after {CYCLES} more cycles {after}",
        cases.len()
    );
    assert_eq!(
        minigl_c::context::live_contexts(),
        0,
        "every context destroyed"
    );
    assert!(
        after - mid <= MAX_RSS_GROWTH_KIB,
        "RSS grew {} KiB over {CYCLES} create/destroy cycles",
        after - mid
    );
}
