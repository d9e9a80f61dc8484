//! Client memory through the C entry points: every conformance case that hands GL
//! client memory (vertex arrays, indices, list names), replayed through the C library
//! (its pointers into the stream's blocks, copied at each draw as a C program's are),
//! draws byte for byte what it draws on minigl directly, with the same query lines and
//! errors: the copies read exactly what minigl reads, renumbered draws draw the same.

use minigl_c::osmesa::*;
use minigl_c::through_c::ThroughC;
use minigl_conformance::run::{image_from_bottom_up, render_minigl};
use std::path::{Path, PathBuf};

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

/// The functions whose calls read client memory or depend on the C layer's copies.
const CLIENT_MEMORY: [&str; 8] = [
    "Pointer",
    "glInterleavedArrays",
    "glDrawArrays",
    "glDrawElements",
    "glDrawRangeElements",
    "glMultiDraw",
    "glArrayElement",
    "glCallLists",
];

#[test]
fn client_memory_cases_through_c_equal_minigl() {
    let mut compared = 0;
    for path in cases() {
        let text = std::fs::read_to_string(&path).unwrap();
        if !CLIENT_MEMORY.iter().any(|f| text.contains(f)) {
            continue;
        }
        let Ok(stream) = minigl::glt::parse(&text, &path.display().to_string()) else {
            continue;
        };
        let Ok(direct) = render_minigl(&stream) else {
            continue;
        };
        let (w, h) = (stream.width, stream.height);
        let mut buf = vec![0u8; w as usize * h as usize * 4];
        let ctx = OSMesaCreateContextExt(
            minigl_c::buffer::OSMESA_RGBA,
            24,
            0,
            0,
            std::ptr::null_mut(),
        );
        let made = OSMesaMakeCurrent(
            ctx,
            buf.as_mut_ptr().cast(),
            minigl::gl::GL_UNSIGNED_BYTE,
            w as i32,
            h as i32,
        );
        assert_eq!(made, 1);
        let lines = {
            let mut gl = ThroughC::default();
            let lines = minigl::glt::replay(&stream, &mut gl);
            minigl::Gl::finish(&mut gl);
            lines
        };
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
        OSMesaDestroyContext(ctx);
        let image = image_from_bottom_up(w, h, &buf);
        assert_eq!(lines, direct.queries, "{}: query lines", path.display());
        assert!(
            image == direct.image,
            "{}: the C library draws other pixels than minigl",
            path.display()
        );
        compared += 1;
    }
    println!("{compared} client-memory cases compared");
    assert!(compared >= 20, "{compared} client-memory cases");
    assert_eq!(minigl_c::context::live_contexts(), 0);
}
