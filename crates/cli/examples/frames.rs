//! Draws `FRAMES` frames of one bench workload in one profile and nothing else, and
//! prints the colour difference of the last frame against the `exact` profile: a
//! harness for `valgrind --tool=callgrind --toggle-collect='minigl_cli::bench::draw*'`
//! (instructions per frame = collected / FRAMES).
//!
//! Usage: `frames W3|W3u|W4|W1|W2|W5 exact|fast|reference FRAMES`

use minigl::{Context, Profile};
use minigl_cli::bench::{diff, draw, Data, Workload};

/// Bytes per RGBA8 pixel.
const CHANNELS: usize = 4;

/// Parses the arguments, draws the frames and prints the difference against `exact`.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let w = match args.get(1).map(String::as_str) {
        Some("W1") => Workload::W1,
        Some("W2") => Workload::W2,
        Some("W3u") => Workload::W3u,
        Some("W4") => Workload::W4,
        Some("W5") => Workload::W5,
        _ => Workload::W3,
    };
    let profile: Profile = args.get(2).and_then(|p| p.parse().ok()).unwrap_or_default();
    let frames: usize = args.get(3).and_then(|n| n.parse().ok()).unwrap_or(1);
    let data = Data::new();
    let mut ctx = Context::with_profile(w.size(), w.size(), profile).expect("context");
    for _ in 0..frames {
        draw(w, &data, &mut ctx);
    }
    if std::env::var_os("FRAMES_DIFF").is_some() {
        let mut exact = Context::with_profile(w.size(), w.size(), Profile::Exact).expect("context");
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
}
