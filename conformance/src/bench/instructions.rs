//! Instructions per frame: the stable second figure beside times on a noisy machine,
//! counted by callgrind in a child process (`valgrind` on `PATH`; the bench reports
//! why when it is not).

use super::{draw, Data, Workload};
use minigl::{Context, Profile};

/// The function whose instructions callgrind collects: every frame of every workload.
const DRAW_SYMBOL: &str = "minigl_conformance::bench::workloads::draw*";

/// Draws `frames` frames of `w` in `profile` (one thread) in this process: the child
/// process that callgrind counts.
pub fn instructions_probe(w: Workload, profile: Profile, frames: u32) -> Result<(), String> {
    let data = Data::new();
    let mut ctx = Context::with_profile(w.size(), w.size(), profile).map_err(|e| e.to_string())?;
    for _ in 0..frames {
        draw(w, &data, &mut ctx);
    }
    Ok(())
}

/// The probe's argument: `W3:exact:2`.
pub fn probe_arg(w: Workload, profile: Profile, frames: u32) -> String {
    format!("{}:{}:{frames}", w.name(), profile.name())
}

/// Parses [`probe_arg`]'s form.
pub fn parse_probe_arg(arg: &str) -> Result<(Workload, Profile, u32), String> {
    let bad = || format!("--instructions-probe: expected WORKLOAD:PROFILE:FRAMES, got {arg:?}");
    let mut it = arg.split(':');
    let (Some(w), Some(p), Some(n), None) = (it.next(), it.next(), it.next(), it.next()) else {
        return Err(bad());
    };
    let w = Workload::ALL
        .into_iter()
        .find(|x| x.name() == w)
        .ok_or_else(bad)?;
    let p = Profile::ALL
        .into_iter()
        .find(|x| x.name() == p)
        .ok_or_else(bad)?;
    let n = n.parse().map_err(|_| bad())?;
    Ok((w, p, n))
}

/// Instructions callgrind collected in the probe with `frames` frames.
fn collected(w: Workload, profile: Profile, frames: u32) -> Result<u64, String> {
    let exe = std::env::current_exe().map_err(|e| format!("this executable: {e}"))?;
    let out = std::process::Command::new("valgrind")
        .args([
            "--tool=callgrind",
            "--callgrind-out-file=/dev/null",
            "--collect-atstart=no",
            &format!("--toggle-collect={DRAW_SYMBOL}"),
        ])
        .arg(exe)
        .args([
            "bench",
            "--instructions-probe",
            &probe_arg(w, profile, frames),
        ])
        .output()
        .map_err(|e| format!("instructions: valgrind: {e}"))?;
    let err = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        return Err(format!("instructions: the probe failed: {}", err.trim()));
    }
    parse_collected(&err).ok_or_else(|| format!("instructions: no `Collected` line in {err:?}"))
}

/// The count of callgrind's `==PID== Collected : N` line.
pub fn parse_collected(stderr: &str) -> Option<u64> {
    stderr.lines().find_map(|l| {
        let rest = l.split_once("Collected :")?.1;
        rest.split_whitespace().next()?.parse().ok()
    })
}

/// Instructions per frame of `w` in `profile` on one thread: callgrind's count for three
/// frames minus its count for one, halved, so that what happens once (the first frame's
/// allocations, a display list compiled on the first frame) does not count.
pub fn instructions_per_frame(w: Workload, profile: Profile) -> Result<f64, String> {
    let one = collected(w, profile, 1)?;
    let three = collected(w, profile, 3)?;
    Ok(three.saturating_sub(one) as f64 / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn probe_arguments_round_trip() {
        let a = probe_arg(Workload::W3u, Profile::Fast, 3);
        assert_eq!(parse_probe_arg(&a), Ok((Workload::W3u, Profile::Fast, 3)));
        assert!(parse_probe_arg("W3:exact").is_err());
        assert!(parse_probe_arg("W9:exact:1").is_err());
        assert!(parse_probe_arg("W3:slow:1").is_err());
        assert!(parse_probe_arg("W3:exact:x").is_err());
    }

    #[test]
    fn the_collected_line_is_read() {
        let err = "==12== Events    : Ir\n==12== Collected : 945612345\n==12==\n";
        assert_eq!(parse_collected(err), Some(945_612_345));
        assert_eq!(parse_collected("nothing"), None);
    }
}
