//! The float probe (`minigl diff --replay F --probe X,Y`): Mesa's float framebuffer
//! object, rendered in the frame of its RGBA8 pbuffer, quantizes to the pbuffer's bytes;
//! and where minigl and Mesa agree, the probe reports equal floats. Skipped when Mesa
//! cannot be loaded, unless `CI=true`.

use minigl::glt;
use minigl_conformance::diff::generator::{generate, SizeChoice};
use minigl_conformance::diff::probe;
use minigl_conformance::run::{probe_mesa, render_mesa};
use minigl_mesa::{Backend, Driver};

fn mesa_available() -> bool {
    match probe_mesa(Backend::Egl, Driver::Llvmpipe) {
        Ok(()) => true,
        Err(e) => {
            assert!(
                std::env::var("CI").as_deref() != Ok("true"),
                "CI=true and Mesa cannot be loaded: {e}"
            );
            eprintln!("skipping: Mesa is not available: {e}");
            false
        }
    }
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
