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

mod guard_page {
    //! Arrays placed against an inaccessible page: a copy that read one byte past what
    //! the draw reads would fault.
    use std::ffi::c_void;

    const PAGE: usize = 4096;
    const PROT_NONE: i32 = 0;
    const PROT_READ_WRITE: i32 = 3;
    const MAP_PRIVATE_ANONYMOUS: i32 = 0x22;

    extern "C" {
        fn mmap(
            addr: *mut c_void,
            len: usize,
            prot: i32,
            flags: i32,
            fd: i32,
            off: i64,
        ) -> *mut c_void;
        fn mprotect(addr: *mut c_void, len: usize, prot: i32) -> i32;
        fn munmap(addr: *mut c_void, len: usize) -> i32;
    }

    /// `pages` new pages, those of `none` made inaccessible.
    fn map(pages: usize, none: std::ops::Range<usize>) -> *mut u8 {
        // SAFETY: an anonymous private mapping; `mprotect` only changes pages of it.
        unsafe {
            let p = mmap(
                std::ptr::null_mut(),
                pages * PAGE,
                PROT_READ_WRITE,
                MAP_PRIVATE_ANONYMOUS,
                -1,
                0,
            );
            assert_ne!(p as isize, -1, "mmap");
            let at = p.cast::<u8>().add(none.start * PAGE).cast();
            assert_eq!(mprotect(at, none.len() * PAGE, PROT_NONE), 0);
            p.cast()
        }
    }

    /// A readable page followed by an inaccessible one.
    pub struct Guarded(*mut u8);

    impl Guarded {
        pub fn new() -> Guarded {
            Guarded(map(2, 1..2))
        }

        /// Copies `bytes` so that they end exactly where the inaccessible page starts.
        pub fn place(&self, bytes: &[u8]) -> *const c_void {
            assert!(bytes.len() <= PAGE);
            // SAFETY: the destination is inside the readable page.
            unsafe {
                let at = self.0.add(PAGE - bytes.len());
                std::ptr::copy_nonoverlapping(bytes.as_ptr(), at, bytes.len());
                at.cast()
            }
        }
    }

    /// Five pages, of which only the first and the last are accessible: with a stride of
    /// two pages, elements 0 and 2 of an array are readable and element 1 is not (never
    /// unmapped: a test's few pages).
    pub fn sparse() -> *mut u8 {
        map(5, 1..4)
    }

    /// Bytes between the elements of [`sparse`]'s array.
    pub const SPARSE_STRIDE: i32 = 2 * PAGE as i32;

    impl Drop for Guarded {
        fn drop(&mut self) {
            // SAFETY: unmaps the mapping made in `new`.
            unsafe {
                munmap(self.0.cast(), 2 * PAGE);
            }
        }
    }
}

/// A new OSMesa context without depth, current over `buf` (`side` × `side` RGBA).
fn make_current(buf: &mut [u8], side: i32) -> OSMesaContext {
    let ctx = OSMesaCreateContextExt(minigl_c::buffer::OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
    let t = minigl::gl::GL_UNSIGNED_BYTE;
    assert_eq!(
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), t, side, side),
        1
    );
    ctx
}

fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

/// The draws read exactly their elements (arrays and indices end at an inaccessible
/// page), and NULL pointers behave as in Mesa (arrays read as zeros, `glCallLists` calls
/// nothing) or, where Mesa crashes (NULL indices), give `GL_INVALID_OPERATION`.
#[test]
fn draws_read_exactly_their_elements_and_null_pointers_are_safe() {
    use minigl::gl::*;
    use minigl_c::client_memory as cm;
    use minigl_c::gl_exports as gl;
    let mut buf = vec![0u8; 16 * 16 * 4];
    let ctx = make_current(&mut buf, 16);
    let page_v = guard_page::Guarded::new();
    let page_c = guard_page::Guarded::new();
    let page_i = guard_page::Guarded::new();
    // A four-vertex array whose last element ends at the guard page; the draws use
    // elements 1 to 3.
    let tri = [
        -9.0, -9.0, 0.0, -1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 0.0, 1.0, 0.0f32,
    ];
    let v = page_v.place(&floats(&tri));
    let colours = page_c.place(&[255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255]);
    let pixel = |buf: &[u8]| buf[(8 * 16 + 8) * 4..(8 * 16 + 8) * 4 + 4].to_vec();
    // SAFETY: the pointers are valid for the elements each draw reads (and no more).
    unsafe {
        gl::enable_client_state(GL_VERTEX_ARRAY);
        gl::enable_client_state(GL_COLOR_ARRAY);
        gl::vertex_pointer(3, GL_FLOAT, 0, v);
        gl::color_pointer(3, GL_UNSIGNED_BYTE, 0, colours);
        gl::draw_arrays(GL_TRIANGLES, 1, 3);
        gl::finish();
        assert_eq!(gl::get_error(), GL_NO_ERROR);
        assert_ne!(pixel(&buf), vec![0, 0, 0, 0], "drawn");
        // Indices ending at the guard page.
        let idx = page_i.place(
            &[3u16, 2, 1]
                .iter()
                .flat_map(|i| i.to_ne_bytes())
                .collect::<Vec<_>>(),
        );
        gl::clear(GL_COLOR_BUFFER_BIT);
        gl::draw_elements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx);
        gl::draw_range_elements(GL_TRIANGLES, 1, 3, 3, GL_UNSIGNED_SHORT, idx);
        gl::finish();
        assert_eq!(gl::get_error(), GL_NO_ERROR);
        assert_ne!(pixel(&buf), vec![0, 0, 0, 0], "drawn from indices");
        let mut p: *mut std::ffi::c_void = std::ptr::null_mut();
        cm::glGetPointerv(0x808E, &mut p);
        assert_eq!(
            p.cast_const(),
            v,
            "glGetPointerv answers the program's pointer"
        );
        // glArrayElement between glBegin and glEnd reads its element alone.
        gl::begin(GL_TRIANGLES);
        gl::array_element(3);
        gl::array_element(1);
        gl::array_element(2);
        gl::end();
        assert_eq!(gl::get_error(), GL_NO_ERROR);

        // A NULL colour array reads as zeros: black.
        gl::color_pointer(3, GL_FLOAT, 0, std::ptr::null());
        gl::clear(GL_COLOR_BUFFER_BIT);
        gl::draw_arrays(GL_TRIANGLES, 1, 3);
        gl::finish();
        assert_eq!(gl::get_error(), GL_NO_ERROR);
        assert_eq!(&pixel(&buf)[..3], &[0, 0, 0]);
        gl::begin(GL_POINTS);
        gl::array_element(0);
        gl::end();
        assert_eq!(gl::get_error(), GL_NO_ERROR);
        // NULL indices: refused, nothing read.
        gl::draw_elements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, std::ptr::null());
        assert_eq!(gl::get_error(), GL_INVALID_OPERATION);
        // NULL names: nothing called, no error.
        gl::call_lists(3, GL_UNSIGNED_BYTE, std::ptr::null());
        assert_eq!(gl::get_error(), GL_NO_ERROR);
        // NULL first/count arrays of glMultiDrawArrays: GL_INVALID_VALUE.
        gl::multi_draw_arrays(GL_TRIANGLES, std::ptr::null(), std::ptr::null(), 2);
        assert_eq!(gl::get_error(), GL_INVALID_VALUE);
        // Refused draws read nothing: a bad mode with a NULL array is GL_INVALID_ENUM.
        gl::draw_arrays(0x1234, 0, 3);
        assert_eq!(gl::get_error(), GL_INVALID_ENUM);
        cm::glGetPointerv(0x1234, &mut p);
        assert_eq!(gl::get_error(), GL_INVALID_ENUM);
    }
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

/// A draw reads the elements its indices name and nothing between them: with elements
/// two pages apart and the page of element 1 inaccessible, `glDrawElements` of elements
/// 0 and 2 (and `glArrayElement` of each) draws without touching element 1.
#[test]
fn indexed_draws_read_only_the_named_elements() {
    use minigl::gl::*;
    use minigl_c::gl_exports as gl;
    let mut buf = vec![0u8; 8 * 8 * 4];
    let ctx = make_current(&mut buf, 8);
    let base = guard_page::sparse();
    let stride = guard_page::SPARSE_STRIDE as usize;
    // SAFETY: elements 0 and 2 lie in the accessible pages, 8 bytes each.
    unsafe {
        std::ptr::copy_nonoverlapping(floats(&[0.1, 0.1]).as_ptr(), base, 8);
        std::ptr::copy_nonoverlapping(floats(&[-0.6, -0.6]).as_ptr(), base.add(2 * stride), 8);
    }
    let idx = [0u8, 2];
    // SAFETY: the array's named elements and the indices are valid.
    unsafe {
        gl::enable_client_state(GL_VERTEX_ARRAY);
        gl::vertex_pointer(2, GL_FLOAT, guard_page::SPARSE_STRIDE, base.cast());
        gl::draw_elements(GL_POINTS, 2, GL_UNSIGNED_BYTE, idx.as_ptr().cast());
        gl::draw_range_elements(GL_POINTS, 0, 2, 2, GL_UNSIGNED_BYTE, idx.as_ptr().cast());
        gl::begin(GL_POINTS);
        gl::array_element(0);
        gl::array_element(2);
        gl::end();
        gl::finish();
        assert_eq!(gl::get_error(), GL_NO_ERROR);
        let mut stride_now = [0];
        gl::get_integerv(GL_VERTEX_ARRAY_STRIDE, stride_now.as_mut_ptr());
        assert_eq!(
            stride_now[0],
            guard_page::SPARSE_STRIDE,
            "the stride is the program's"
        );
    }
    // Two points drawn: at (4, 4) and (1, 1) of the 8x8 buffer.
    let lit = |x: usize, y: usize| buf[(y * 8 + x) * 4] != 0;
    assert!(lit(4, 4) && lit(1, 1), "both named elements drawn");
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
}
