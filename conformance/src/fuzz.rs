//! The fuzzed entry points, shared by the fuzz targets (`fuzz/fuzz_targets/*.rs`), the
//! bounded smoke test (`tests/fuzz_smoke.rs`) and the regression tests
//! (`tests/fuzz_regressions.rs`), so that all drive exactly the same code.
//!
//! Each entry point takes arbitrary bytes and must neither panic nor run away: a parse
//! error is a normal outcome, anything that parses is replayed or rendered on a small
//! framebuffer, and the invariants that must hold for every accepted input are asserted.

use minigl::glt::{self, Arg};
use minigl::lecture::{self, Mode, RenderOptions};
use std::path::Path;

/// The largest framebuffer side a fuzzed stream is replayed on (its `@size` is clamped),
/// so that one input stays fast.
pub const MAX_SIDE: u32 = 64;

/// The largest query output (`glReadPixels` bytes) a fuzzed stream may ask for; a stream
/// asking for more is skipped after parsing (formatting a huge query line is slow, not
/// wrong).
pub const MAX_OUT: usize = 1 << 16;

/// The `.des` text every object of a fuzzed `.scn` file reads: the lecture's pyramid.
pub const PYRAMID_DES: &str = "5, 5\n(0,0,0), (150,0,0), (150,150,0), (0,150,0), (75,75,150)\n\
3,(0,1,4), 3,(1,2,4), 3,(2,3,4), 3,(0,4,3), 4,(0,3,2,1)\n0.2, 0.5, 0.9\n0.4\n20\n";

/// A `.glt` stream: parse; the canonical writer's text parses to a stream that writes
/// identically; replay on a minigl [`Context`](minigl::Context) of at most
/// [`MAX_SIDE`]² pixels, stopping at the first unmodelled call as `replay_minigl` does.
pub fn glt(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(mut stream) = glt::parse(text, "fuzz.glt") else {
        return;
    };
    let written = glt::write(&stream);
    match glt::parse(&written, "written.glt") {
        Ok(again) => assert_eq!(
            glt::write(&again),
            written,
            "the canonical text of a stream must write back identically"
        ),
        Err(e) => panic!("the canonical text of a parsed stream must parse: {e}\n{written}"),
    }
    let too_big = stream.calls.iter().any(|c| {
        c.args
            .iter()
            .any(|a| matches!(a, Arg::Out(n) if *n > MAX_OUT))
    });
    if too_big {
        return;
    }
    stream.width = stream.width.min(MAX_SIDE);
    stream.height = stream.height.min(MAX_SIDE);
    match glt::replay_minigl(&stream) {
        Ok((mut ctx, _queries)) => {
            let pixels = (stream.width * stream.height) as usize;
            assert_eq!(ctx.color_buffer().len(), pixels * 4);
        }
        Err(e) => {
            // Only an unmodelled call, or a draw reading past its client memory, may
            // stop a replay of a parsed stream; the message names the line.
            let message = e.to_string();
            assert!(
                e.line().is_some()
                    && (message.contains("outside the modelled subset")
                        || message.contains("its client memory")),
                "unexpected replay error: {message}"
            );
        }
    }
}

/// Renders a parsed scene in every display mode on a small window; errors the renderer
/// checks for (too many lights, shininess, a light without a direction) are normal.
fn render_scene(scene: &lecture::Scene) {
    for mode in [Mode::Wire, Mode::Flat, Mode::Gouraud, Mode::Phong] {
        let opts = RenderOptions {
            mode,
            width: 24,
            height: 24,
            ..RenderOptions::default()
        };
        if let Ok(img) = lecture::render_to_image(scene, &opts) {
            assert_eq!(img.width(), 24);
        }
    }
}

/// A `.scn` scene file whose every object file reads [`PYRAMID_DES`]; what parses is
/// rendered.
pub fn scn(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let parsed = lecture::parse_scene(text, Path::new("fuzz.scn"), |_| {
        Ok(PYRAMID_DES.as_bytes().to_vec())
    });
    if let Ok(scene) = parsed {
        render_scene(&scene);
    }
}

/// A `.des` object file; what parses is placed in the lecture's example view and
/// rendered.
pub fn des(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(object) = lecture::parse_des(text, Path::new("fuzz.des")) else {
        return;
    };
    let view = lecture::View {
        scrn_dist: 200.0,
        rho: 1000.0,
        theta: 45.0,
        phi: 60.0,
    };
    let light = lecture::Light {
        x: 500.0,
        y: 500.0,
        z: 500.0,
        ip: 100.0,
    };
    let scene = lecture::Scene::new(view, vec![object], vec![light], 50.0);
    render_scene(&scene);
}
