//! Probes of the Mesa replayer with the default driver (llvmpipe): contexts, clears,
//! drawing, errors, queries, and several contexts on one thread.

mod common;

use common::*;
use minigl::gl::*;
use minigl::Gl;
use minigl_mesa::{Backend, Driver, MesaContext, MesaError, MesaOptions};

const BACKENDS: [Backend; 2] = [Backend::Egl, Backend::OsMesa];

#[test]
fn cleared_framebuffer_has_the_clear_colour() {
    for backend in BACKENDS {
        let Some(mut gl) = context(opts(backend, Driver::Llvmpipe, 7, 5)) else {
            return;
        };
        gl.clear_color(0.2, 0.4, 0.6, 0.8);
        gl.clear(GL_COLOR_BUFFER_BIT);
        let rgba = gl.read_color();
        assert_eq!(rgba.len(), 7 * 5 * 4);
        // round(255 * c): 51, 102, 153, 204.
        for p in rgba.chunks_exact(4) {
            assert_eq!(p, [51, 102, 153, 204], "{backend:?}");
        }
        assert_eq!(gl.get_error(), GL_NO_ERROR);
    }
}

/// The `.glt` format's initial buffers (colour 0, depth 1.0) without any glClear, on
/// both backends and (through EGL, as OSMesa has one driver per process) both drivers:
/// a stream that depth-tests without clearing draws.
#[test]
fn new_contexts_start_from_colour_zero_and_depth_one() {
    for backend in BACKENDS {
        let drivers: &[Driver] = match backend {
            Backend::Egl => &[Driver::Llvmpipe, Driver::Softpipe],
            Backend::OsMesa => &[Driver::Llvmpipe],
        };
        for &driver in drivers {
            let Some(mut gl) = context(opts(backend, driver, 9, 6)) else {
                return;
            };
            assert!(
                gl.read_color().iter().all(|b| *b == 0),
                "{backend:?} {driver:?}"
            );
            assert!(
                gl.read_depth().iter().all(|d| *d == 0xFF_FFFF),
                "{backend:?} {driver:?}"
            );
            gl.enable(GL_DEPTH_TEST);
            gl.color3f(1.0, 0.0, 0.0);
            gl.begin(GL_TRIANGLES);
            gl.vertex3f(-1.0, -1.0, 0.5);
            gl.vertex3f(3.0, -1.0, 0.5);
            gl.vertex3f(-1.0, 3.0, 0.5);
            gl.end();
            assert!(
                gl.read_color().chunks(4).all(|p| p == [255, 0, 0, 255]),
                "{backend:?} {driver:?}: a depth-tested triangle over depth 1.0 draws"
            );
            assert_eq!(gl.get_error(), GL_NO_ERROR);
        }
    }
}

#[test]
fn version_and_renderer_name_a_compatibility_llvmpipe_context() {
    for backend in BACKENDS {
        let Some(gl) = context(opts(backend, Driver::Llvmpipe, 4, 4)) else {
            return;
        };
        assert!(gl.renderer().starts_with("llvmpipe"), "{}", gl.renderer());
        assert!(
            gl.version().contains("Compatibility Profile"),
            "{backend:?}: {}",
            gl.version()
        );
        println!(
            "{backend:?} on {}: {} / {}",
            gl.platform(),
            gl.renderer(),
            gl.version()
        );
    }
}

#[test]
fn a_triangle_renders_inside_and_not_outside() {
    for backend in BACKENDS {
        let (w, h) = (16, 16);
        let Some(mut gl) = context(opts(backend, Driver::Llvmpipe, w, h)) else {
            return;
        };
        gl.clear_color(0.0, 0.0, 0.0, 1.0);
        gl.clear(GL_COLOR_BUFFER_BIT);
        window_coordinates(&mut gl, w, h);
        gl.color3ub(255, 128, 0);
        gl.begin(GL_TRIANGLES);
        gl.vertex2f(2.0, 2.0);
        gl.vertex2f(14.0, 2.0);
        gl.vertex2f(2.0, 14.0);
        gl.end();
        let rgba = gl.read_color();
        assert_eq!(
            pixel(&rgba, w, 3, 3),
            [255, 128, 0, 255],
            "{backend:?} inside"
        );
        assert_eq!(
            pixel(&rgba, w, 13, 13),
            [0, 0, 0, 255],
            "{backend:?} beyond the hypotenuse"
        );
        assert_eq!(pixel(&rgba, w, 0, 0), [0, 0, 0, 255], "{backend:?} corner");
        let lit = rgba.chunks_exact(4).filter(|p| p[0] == 255).count();
        // Area 72; top-left-style rules give between 66 and 78 pixels.
        assert!((60..=84).contains(&lit), "{backend:?}: {lit} pixels");
    }
}

#[test]
fn gl_errors_are_reported_as_gl_does() {
    for backend in BACKENDS {
        let Some(mut gl) = context(opts(backend, Driver::Llvmpipe, 4, 4)) else {
            return;
        };
        assert_eq!(gl.get_error(), GL_NO_ERROR);
        gl.begin(GL_POINTS + 100);
        assert_eq!(gl.get_error(), GL_INVALID_ENUM, "{backend:?}");
        assert_eq!(
            gl.get_error(),
            GL_NO_ERROR,
            "the flag is cleared by reading it"
        );
        gl.begin(GL_TRIANGLES);
        gl.matrix_mode(GL_MODELVIEW);
        gl.end();
        assert_eq!(
            gl.get_error(),
            GL_INVALID_OPERATION,
            "glMatrixMode inside glBegin"
        );
        gl.line_width(-1.0);
        assert_eq!(gl.get_error(), GL_INVALID_VALUE);
        gl.pop_matrix();
        assert_eq!(gl.get_error(), GL_STACK_UNDERFLOW);
        assert_eq!(gl.is_enabled(GL_DEPTH_TEST), 0);
        gl.enable(GL_DEPTH_TEST);
        assert_eq!(gl.is_enabled(GL_DEPTH_TEST), 1);
    }
}

#[test]
fn queries_fill_their_slices_and_glu_builds_libglu_matrices() {
    let Some(mut gl) = context(opts(Backend::Egl, Driver::Llvmpipe, 8, 8)) else {
        return;
    };
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.translatef(1.0, 2.0, 3.0);
    let mut m = [0.0f32; 16];
    gl.get_floatv(GL_MODELVIEW_MATRIX, &mut m);
    assert_eq!(&m[12..], &[1.0, 2.0, 3.0, 1.0]);
    // A short out slice gets the first values only and nothing is overrun.
    let mut short = [9.0f64; 2];
    gl.get_doublev(GL_MODELVIEW_MATRIX, &mut short);
    assert_eq!(short, [1.0, 0.0]);
    let mut viewport = [0i32; 4];
    gl.get_integerv(GL_VIEWPORT, &mut viewport);
    assert_eq!(viewport, [0, 0, 8, 8]);
    // Variable-length results longer than 16 values are written in full into the
    // buffer Mesa sees, and the slice gets its share.
    let mut count = [0];
    gl.get_integerv(0x86A2, &mut count); // GL_NUM_COMPRESSED_TEXTURE_FORMATS
    let count = count[0] as usize;
    println!("GL_NUM_COMPRESSED_TEXTURE_FORMATS = {count}");
    let mut all = vec![0i32; count];
    gl.get_integerv(0x86A3, &mut all); // GL_COMPRESSED_TEXTURE_FORMATS
    assert!(all.iter().all(|&f| f != 0), "{all:?}");
    let mut first = [0i32; 1];
    gl.get_integerv(0x86A3, &mut first);
    assert_eq!(first[0], all.first().copied().unwrap_or(0));
    assert_eq!(gl.get_error(), GL_NO_ERROR);

    gl.load_identity();
    gl.glu_perspective(60.0, 1.5, 1.0, 10.0);
    let mut mesa = [0.0f64; 16];
    gl.get_doublev(GL_MODELVIEW_MATRIX, &mut mesa);
    let f = 1.0 / (30.0f64.to_radians()).tan();
    let expected = [f / 1.5, f, -11.0 / 9.0, -1.0, -20.0 / 9.0];
    let got = [mesa[0], mesa[5], mesa[10], mesa[11], mesa[14]];
    for (g, e) in got.iter().zip(expected) {
        assert!(
            (g - e).abs() < 1e-6,
            "gluPerspective: {got:?} vs {expected:?}"
        );
    }
    gl.load_identity();
    gl.glu_look_at(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.get_doublev(GL_MODELVIEW_MATRIX, &mut mesa);
    assert_eq!(mesa[14], -5.0, "gluLookAt translates by -eye");
    gl.load_identity();
    gl.glu_ortho2d(0.0, 4.0, 0.0, 2.0);
    gl.get_doublev(GL_MODELVIEW_MATRIX, &mut mesa);
    assert_eq!(
        [mesa[0], mesa[5], mesa[10], mesa[12]],
        [0.5, 1.0, -1.0, -1.0]
    );
}

#[test]
fn short_arrays_are_padded_and_short_read_pixels_does_not_overflow() {
    let Some(mut gl) = context(opts(Backend::OsMesa, Driver::Llvmpipe, 8, 8)) else {
        return;
    };
    // GL_POSITION reads 4 values; a 1-value slice is zero-padded (0, 0, 0 for the rest).
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[3.0]);
    let mut p = [7.0f32; 4];
    gl.get_lightfv(GL_LIGHT0, GL_POSITION, &mut p);
    assert_eq!(p, [3.0, 0.0, 0.0, 0.0]);

    gl.clear_color(1.0, 0.0, 0.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT);
    let mut small = [0u8; 10];
    gl.read_pixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &mut small);
    assert_eq!(small, [255, 0, 0, 255, 255, 0, 0, 255, 255, 0]);
    let mut empty: [u8; 0] = [];
    gl.read_pixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &mut empty);
    // A rectangle far larger than the window: only the window's pixels are read.
    let mut row = [0u8; 12];
    gl.read_pixels(5, 7, 1 << 29, 1 << 29, GL_RGB, GL_UNSIGNED_BYTE, &mut row);
    assert_eq!(&row[..9], &[255, 0, 0, 255, 0, 0, 255, 0, 0]);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.read_pixels(0, 0, 1, 1, GL_POINTS, GL_UNSIGNED_BYTE, &mut row);
    let e = gl.get_error();
    assert!(
        e == GL_INVALID_ENUM || e == GL_INVALID_OPERATION,
        "bad format: {e:#x}"
    );
    gl.read_pixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut row);
    assert_eq!(gl.get_error(), GL_INVALID_VALUE);
    assert!(gl.status().is_ok());
}

#[test]
fn depth_is_read_as_24_bit_values() {
    let Some(mut gl) = context(opts(Backend::Egl, Driver::Llvmpipe, 4, 4)) else {
        return;
    };
    gl.clear_depth(1.0);
    gl.clear(GL_DEPTH_BUFFER_BIT);
    assert!(gl.read_depth().iter().all(|&z| z == 0xFF_FFFF));
    gl.clear_depth(0.0);
    gl.clear(GL_DEPTH_BUFFER_BIT);
    assert!(gl.read_depth().iter().all(|&z| z == 0));
}

#[test]
fn egl_and_osmesa_give_identical_images_of_a_lit_scene() {
    let (w, h) = (96, 72);
    let mut images = Vec::new();
    for backend in BACKENDS {
        let Some(mut gl) = context(opts(backend, Driver::Llvmpipe, w, h)) else {
            return;
        };
        lit_scene(&mut gl, w, h);
        assert_eq!(gl.get_error(), GL_NO_ERROR, "{backend:?}");
        images.push(gl.read_color());
    }
    let colours = distinct_colours(&images[0]);
    assert!(colours > 100, "the scene is shaded ({colours} colours)");
    let differing = images[0]
        .chunks_exact(4)
        .zip(images[1].chunks_exact(4))
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "EGL and OSMesa differ in {differing} pixels");
}

#[test]
fn several_contexts_on_one_thread_keep_their_own_state() {
    let mut contexts: Vec<(MesaContext, [u8; 4])> = Vec::new();
    let colours = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 0, 255],
    ];
    let backends = [Backend::Egl, Backend::OsMesa, Backend::Egl, Backend::OsMesa];
    for (backend, colour) in backends.into_iter().zip(colours) {
        let Some(gl) = context(opts(backend, Driver::Llvmpipe, 6, 6)) else {
            return;
        };
        contexts.push((gl, colour));
    }
    // Interleave: set each clear colour, then clear all, then translate each by its
    // index, and read everything back in another order.
    for (gl, c) in contexts.iter_mut() {
        let f = c.map(|v| f32::from(v) / 255.0);
        gl.clear_color(f[0], f[1], f[2], f[3]);
    }
    for (i, (gl, _)) in contexts.iter_mut().enumerate() {
        gl.clear(GL_COLOR_BUFFER_BIT);
        gl.matrix_mode(GL_MODELVIEW);
        gl.load_identity();
        gl.translatef(i as f32, 0.0, 0.0);
    }
    for (i, (gl, c)) in contexts.iter_mut().enumerate().rev() {
        let rgba = gl.read_color();
        assert!(
            rgba.chunks_exact(4).all(|p| p == *c),
            "context {i}: {:?}",
            &rgba[..4]
        );
        let mut m = [0.0f32; 16];
        gl.get_floatv(GL_MODELVIEW_MATRIX, &mut m);
        assert_eq!(m[12], i as f32, "context {i} kept its matrix");
    }
    // Dropping the context that is current leaves the others working.
    let (last, _) = contexts.remove(0);
    drop(last);
    for (gl, c) in contexts.iter_mut() {
        gl.clear(GL_COLOR_BUFFER_BIT);
        assert_eq!(&gl.read_color()[..4], c);
        assert!(gl.status().is_ok());
    }
}

#[test]
fn bad_sizes_are_errors_not_crashes() {
    for (w, h) in [(0, 4), (4, 0), (minigl_mesa::MAX_SIZE + 1, 4)] {
        let e = MesaContext::new(MesaOptions::new(Backend::Egl, Driver::Llvmpipe, w, h));
        assert!(
            matches!(e, Err(MesaError::InvalidSize { .. })),
            "{w}x{h}: {e:?}"
        );
    }
}

#[test]
fn contexts_on_other_threads_work() {
    let handles: Vec<_> = (0..2)
        .map(|i| {
            std::thread::spawn(move || {
                let backend = BACKENDS[i % 2];
                let mut gl = context(opts(backend, Driver::Llvmpipe, 5, 5))?;
                let v = 0.25 * (i + 1) as f32;
                gl.clear_color(v, v, v, 1.0);
                gl.clear(GL_COLOR_BUFFER_BIT);
                Some(gl.read_color()[0])
            })
        })
        .collect();
    let got: Vec<_> = handles
        .into_iter()
        .map(|h| h.join().expect("thread"))
        .collect();
    if got.iter().all(Option::is_some) {
        assert_eq!(got, [Some(64), Some(128)]);
    }
}
