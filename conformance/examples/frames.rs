//! Draws `FRAMES` frames of one bench workload in one profile and prints one line saying
//! what it drew: a harness for
//! `valgrind --tool=callgrind --toggle-collect='minigl_conformance::bench::workloads::draw*'`
//! (instructions per frame = collected / FRAMES).
//!
//! With `FRAMES_DIFF=1` in the environment it also draws one `exact` frame and prints the
//! last frame's colour difference against it (largest, mean and pixels over 2, then per
//! channel). That frame is drawn by the same `draw`, so leave the variable unset while
//! counting instructions.
//!
//! Usage: `cargo run --release -p minigl-conformance --example frames -- W3|W3u|W4|W1|W2|W5 exact|fast|reference FRAMES`

use minigl::{Context, Profile};
use minigl_conformance::bench::{diff, draw, Data, Workload};

/// Bytes per RGBA8 pixel.
const CHANNELS: usize = 4;

const USAGE: &str = "usage: frames W1|W2|W3|W3u|W4|W5 exact|fast|reference FRAMES";

/// Parses the arguments, draws the frames and prints the difference against `exact`.
fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("frames: {e}\n{USAGE}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, what: &str| {
        args.get(i)
            .map(String::as_str)
            .ok_or_else(|| format!("missing {what}"))
    };
    let name = arg(1, "workload")?;
    let w = Workload::ALL
        .into_iter()
        .find(|w| w.name() == name)
        .ok_or_else(|| format!("unknown workload {name:?}"))?;
    let profile: Profile = arg(2, "profile")?.parse().map_err(|e| format!("{e}"))?;
    let frames_arg = arg(3, "frame count")?;
    let frames: usize = frames_arg
        .parse()
        .map_err(|_| format!("frame count {frames_arg:?} is not a number"))?;
    if frames == 0 {
        return Err("frame count 0: draw at least one frame".to_string());
    }
    let data = Data::new();
    let mut ctx = Context::with_profile(w.size(), w.size(), profile).map_err(|e| e.to_string())?;
    for _ in 0..frames {
        draw(w, &data, &mut ctx);
    }
    println!(
        "{}: {frames} frames in the {profile} profile, {}x{}",
        w.name(),
        w.size(),
        w.size()
    );
    if std::env::var_os("FRAMES_DIFF").is_some() {
        let mut exact =
            Context::with_profile(w.size(), w.size(), Profile::Exact).map_err(|e| e.to_string())?;
        draw(w, &data, &mut exact);
        if let Some(d) = diff(ctx.color_buffer(), exact.color_buffer()) {
            println!(
                "{} {profile} vs exact: max {} mean {:.4} px>2 {}",
                w.name(),
                d.max,
                d.mean,
                d.over2
            );
        }
        for (ch, name) in ["R", "G", "B", "A"].iter().enumerate() {
            let pairs = ctx
                .color_buffer()
                .iter()
                .zip(exact.color_buffer())
                .skip(ch)
                .step_by(CHANNELS);
            let (mut max, mut sum, mut n) = (0u8, 0u64, 0u64);
            for (a, b) in pairs {
                let d = a.abs_diff(*b);
                max = max.max(d);
                sum += u64::from(d);
                n += 1;
            }
            println!(
                "  {name}: max {max} mean {:.5}",
                sum as f64 / n.max(1) as f64
            );
        }
    }
    Ok(())
}
