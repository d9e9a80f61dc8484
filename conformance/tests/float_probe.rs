//! The float probe (`minigl diff --replay F --probe X,Y`): Mesa's float framebuffer
//! object, rendered in the frame of its RGBA8 pbuffer, quantizes to the pbuffer's bytes;
//! and where minigl and Mesa agree, the probe reports equal floats. Skipped when Mesa
//! cannot be loaded, unless `CI=true`.

use minigl::glt;
use minigl_conformance::diff::generator::{generate, SizeChoice};
use minigl_conformance::diff::probe;
use minigl_conformance::run::{mesa_available_or_skip, render_mesa};
use minigl_mesa::{Backend, Driver};

fn mesa_available() -> bool {
    mesa_available_or_skip(Backend::Egl, Driver::Llvmpipe)
}

/// Generated streams at 512x512 whose float render is comparable with the RGBA8 one
/// (no blending or logic op, which read the stored, unquantized colour back).
fn streams(count: usize) -> Vec<(u64, glt::Stream)> {
    (10_000u64..)
        .map(|seed| (seed, generate(seed, SizeChoice::Fixed(512, 512)).text()))
        .filter(|(_, text)| !text.contains("GL_BLEND") && !text.contains("GL_COLOR_LOGIC_OP"))
        .filter_map(|(seed, text)| Some((seed, glt::parse(&text, "generated").ok()?)))
        .filter(|(_, s)| probe::flippable(s).is_ok())
        .take(count)
        .collect()
}

#[test]
fn float_target_quantizes_to_the_rgba8_render_byte_for_byte() {
    if !mesa_available() {
        return;
    }
    let streams = streams(6);
    assert_eq!(streams.len(), 6);
    let mut total_colours = 0;
    for (seed, stream) in &streams {
        let rgba8 = render_mesa(stream, Backend::Egl, Driver::Llvmpipe).expect("Mesa renders");
        let float = probe::mesa_colors(stream, Backend::Egl, Driver::Llvmpipe).expect("float");
        let q = float.quantized();
        let bytes = rgba8.image.as_raw();
        assert_eq!(q.len(), bytes.len());
        let differing = q.iter().zip(bytes).filter(|(a, b)| a != b).count();
        assert_eq!(
            differing, 0,
            "seed {seed}: channels differ from the RGBA8 render"
        );
        let colours: std::collections::HashSet<&[u8]> = bytes.chunks_exact(4).collect();
        eprintln!("seed {seed}: {} colours, 0 channels differ", colours.len());
        total_colours += colours.len();
    }
    // Smooth shading across the streams: the comparison covers many rounding cases.
    assert!(total_colours > 1000, "only {total_colours} colours drawn");
}

/// Pixels spread over the frame.
fn grid(w: u32, h: u32) -> Vec<(u32, u32)> {
    (1..8)
        .flat_map(|i| (1..8).map(move |j| (w * i / 8, h * j / 8)))
        .collect()
}

#[test]
fn where_minigl_and_mesa_agree_the_probe_reports_equal_floats() {
    if !mesa_available() {
        return;
    }
    let mut compared = 0;
    for (seed, stream) in streams(6) {
        let ours = minigl_conformance::run::render_minigl(&stream).expect("minigl renders");
        let mesa = render_mesa(&stream, Backend::Egl, Driver::Llvmpipe).expect("Mesa renders");
        if ours.image != mesa.image {
            continue;
        }
        let pixels = grid(stream.width, stream.height);
        let reports =
            probe::probe_pixels(&stream, &pixels, Backend::Egl, Driver::Llvmpipe).expect("probes");
        for r in &reports {
            let (x, y) = r.pixel;
            assert_eq!(r.minigl_bytes, ours.image.get_pixel(x, y).0);
            let Some(c) = r.minigl_color() else { continue };
            assert_eq!(
                c.map(f32::to_bits),
                r.mesa.map(f32::to_bits),
                "seed {seed} pixel ({x}, {y}): minigl {c:?}, Mesa {:?}",
                r.mesa
            );
            assert!(r.rounding_differently().is_empty());
            compared += 1;
        }
    }
    eprintln!("{compared} probed pixels drawn by triangles, floats equal");
    assert!(
        compared >= 20,
        "only {compared} probed pixels were drawn by triangles"
    );
}

#[test]
fn both_listings_show_an_unclipped_triangle_at_the_same_window_positions() {
    if !mesa_available() {
        return;
    }
    let text = "@size 512 512\nglShadeModel GL_SMOOTH\nglBegin GL_TRIANGLES\n\
                glColor3f 1 0 0\nglVertex2f -0.8 -0.7\nglColor3f 0 1 0\nglVertex2f 0.9 -0.3\n\
                glColor3f 0 0 1\nglVertex2f 0.1 0.85\nglEnd\n";
    let stream = glt::parse(text, "test").expect("parses");
    let items = probe::mesa_feedback(&stream, Backend::Egl, Driver::Llvmpipe).expect("feedback");
    let (_, p) = probe::minigl_probe(&stream, &[]).expect("minigl");
    let tris = p.triangles();
    assert_eq!(items.len(), 1, "{items:?}");
    assert_eq!(tris.len(), 1);
    assert_eq!(items[0].vertices.len(), 3);
    for (v, (w, c)) in items[0]
        .vertices
        .iter()
        .zip(tris[0].window.iter().zip(&tris[0].colors))
    {
        assert_eq!(&v[..3], &w[..], "window x, y from the top, z");
        assert_eq!(&v[3..], &c[..]);
    }
}
