//! `minigl bench`: times minigl's pipeline against Mesa on fixed workloads and reports
//! each renderer's speed and its error against llvmpipe and against minigl's
//! double-precision reference profile.
//!
//! Workloads (the same GL calls on every renderer, generic over [`Gl`]):
//! - W1: the lecture cube (`examples/scenes/cube.scn`, Gouraud, GL lighting), 256².
//! - W2: a lit sphere of 19 800 small triangles (one directional light, specular), 512².
//! - W3: 32 full-screen lit quads one behind the other (`GL_LEQUAL`), 1024²: fill rate.
//! - W4: 200 000 tiny unlit triangles under `glOrtho`, 1024²: per-triangle cost.
//! - W5: the lecture pyramid in `phong` mode (per-pixel lighting, a minigl extension:
//!   minigl only), 256².
//! - W3u: W3's geometry unlit and without depth test ("model only what a scene requires").
//!
//! Each time is the median of several frames after one warm-up frame. Renderers:
//! minigl in each profile (threads 1, and 2 for `exact`), llvmpipe with
//! `LP_NUM_THREADS=0` (on the calling thread) and with its default threads (EGL), and
//! softpipe (OSMesa). Mesa is optional: without it only minigl rows are printed.

mod memory;
mod report;
mod workloads;

pub use memory::{
    long_primitive_line, long_primitive_probe, memory_probe, Memory, LONG_PRIMITIVE,
    LONG_PRIMITIVE_VERTICES,
};
use memory::{memory_in_child, memory_probe_in_child};
pub use report::{
    plot_rgb, row_label, to_csv, to_html, write_report, ReportFiles, FONT_FILES, PLOT_SIZE,
};
pub use workloads::{draw, Data, Workload};

use minigl::{Context, Profile};
use minigl_mesa::{Backend, Driver, MesaContext, MesaOptions};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Arguments of `minigl bench`.
#[derive(clap::Args, Clone, Debug)]
pub struct BenchArgs {
    /// Print one JSON array instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Only these minigl profiles (repeatable; default: all).
    #[arg(long, value_enum)]
    pub profile: Vec<ProfileArg>,
    /// Timed frames per renderer and workload (after one warm-up frame), at least 1.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..))]
    pub frames: u32,
    /// Only workloads whose name contains this text (W1 .. W5, W3u).
    #[arg(long, value_name = "TEXT")]
    pub filter: Option<String>,
    /// minigl only: do not run Mesa.
    #[arg(long)]
    pub no_mesa: bool,
    /// Skip softpipe (slow).
    #[arg(long)]
    pub no_softpipe: bool,
    /// Folder for a speed-versus-error report: `index.html` (the table and the plot),
    /// `bench.png` (ms/frame against max |Δ| vs llvmpipe) and `bench.csv`.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Internal: measure minigl's memory for one workload in this process and print
    /// `memory PEAK_BYTES FRAMEBUFFER_BYTES` (the bench runs it as a child process).
    #[arg(long, value_name = "WORKLOAD", hide = true)]
    pub memory_probe: Option<String>,
}

/// A minigl profile on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ProfileArg {
    /// Byte-identical to llvmpipe (the default profile).
    Exact,
    /// The cheapest interpolation GL permits.
    Fast,
    /// Double precision, one rounding.
    Reference,
}

impl ProfileArg {
    /// The library's profile.
    pub fn profile(self) -> Profile {
        match self {
            ProfileArg::Exact => Profile::Exact,
            ProfileArg::Fast => Profile::Fast,
            ProfileArg::Reference => Profile::Reference,
        }
    }
}

/// What the bench is doing, for a progress bar: `step` of `steps` (counting from 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Progress {
    /// The step about to run.
    pub step: usize,
    /// All steps of the run.
    pub steps: usize,
    /// `W2 minigl exact ×1`, `W3 llvmpipe LP_NUM_THREADS=0`.
    pub what: String,
}

/// Median milliseconds per frame of `frames` frames after one warm-up frame.
pub fn time_frames(frames: usize, mut frame: impl FnMut()) -> f64 {
    frame();
    let mut t: Vec<f64> = (0..frames.max(1))
        .map(|_| {
            let start = Instant::now();
            frame();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// Differences between two RGBA8 images of the same size.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diff {
    /// Largest channel difference.
    pub max: u8,
    /// Mean channel difference over all RGB channels.
    pub mean: f64,
    /// Pixels with a channel differing by more than 2.
    pub over2: usize,
}

/// Compares two RGBA8 images (RGB channels; alpha is not part of the picture).
pub fn diff(a: &[u8], b: &[u8]) -> Option<Diff> {
    if a.len() != b.len() || a.is_empty() {
        return None;
    }
    let mut d = Diff::default();
    let mut sum = 0u64;
    for (p, q) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let m = (0..3).map(|i| p[i].abs_diff(q[i])).max().unwrap_or(0);
        sum += (0..3).map(|i| u64::from(p[i].abs_diff(q[i]))).sum::<u64>();
        d.max = d.max.max(m);
        d.over2 += usize::from(m > 2);
    }
    d.mean = sum as f64 / (a.len() / 4 * 3) as f64;
    Some(d)
}

/// One measured renderer on one workload.
#[derive(Clone, Debug)]
pub struct Row {
    /// Workload name.
    pub workload: &'static str,
    /// `minigl`, `llvmpipe` or `softpipe`.
    pub renderer: &'static str,
    /// minigl's profile; `-` for Mesa.
    pub profile: String,
    /// minigl threads, or llvmpipe's `LP_NUM_THREADS` (0: on the calling thread);
    /// `None` for a driver's own default (llvmpipe unset, softpipe).
    pub threads: Option<usize>,
    /// Median milliseconds per frame.
    pub ms_per_frame: f64,
    /// Throughput unit and value.
    pub rate: (&'static str, f64),
    /// Against llvmpipe with `LP_NUM_THREADS=0`.
    pub vs_llvmpipe: Option<Diff>,
    /// Against minigl's reference profile.
    pub vs_reference: Option<Diff>,
    /// Time relative to llvmpipe `LP_NUM_THREADS=0`.
    pub ratio: Option<f64>,
    /// minigl's own memory for the workload, where measured (see [`memory_probe`]).
    pub memory: Option<Memory>,
}

/// `threads` as the table shows it: the count, or `def` for a driver's default.
pub fn threads_text(threads: Option<usize>) -> String {
    threads.map_or("def".to_string(), |t| t.to_string())
}

fn minigl_frame(
    w: Workload,
    data: &Data,
    profile: Profile,
    threads: usize,
    frames: usize,
) -> (f64, Vec<u8>) {
    let Ok(mut ctx) = Context::with_profile(w.size(), w.size(), profile) else {
        return (f64::NAN, Vec::new());
    };
    ctx.set_threads(threads);
    let ms = time_frames(frames, || draw(w, data, &mut ctx));
    (ms, ctx.color_buffer().to_vec())
}

fn mesa_frame(
    w: Workload,
    data: &Data,
    opts: MesaOptions,
    frames: usize,
) -> Result<(f64, Vec<u8>), String> {
    let mut ctx = MesaContext::new(opts).map_err(|e| e.to_string())?;
    let ms = time_frames(frames, || draw(w, data, &mut ctx));
    Ok((ms, ctx.read_color()))
}

/// Runs every selected renderer on every selected workload.
/// The workloads `args.filter` selects; an error when it selects none.
pub fn selected_workloads(args: &BenchArgs) -> Result<Vec<Workload>, String> {
    let chosen: Vec<Workload> = Workload::ALL
        .into_iter()
        .filter(|w| {
            args.filter
                .as_ref()
                .is_none_or(|f| w.name().contains(f.as_str()))
        })
        .collect();
    if chosen.is_empty() {
        let names: Vec<&str> = Workload::ALL.iter().map(|w| w.name()).collect();
        return Err(format!(
            "no workload matched --filter `{}` (the workloads are {})",
            args.filter.as_deref().unwrap_or(""),
            names.join(", ")
        ));
    }
    Ok(chosen)
}

/// The minigl profiles `args` selects, in report order.
fn selected_profiles(args: &BenchArgs) -> Vec<Profile> {
    if args.profile.is_empty() {
        Profile::ALL.to_vec()
    } else {
        Profile::ALL
            .into_iter()
            .filter(|p| args.profile.iter().any(|a| a.profile() == *p))
            .collect()
    }
}

/// minigl's thread counts measured for `profile`.
fn thread_counts(profile: Profile) -> &'static [usize] {
    if profile == Profile::Exact {
        &[1, 2]
    } else {
        &[1]
    }
}

/// The Mesa renderers of one workload: name, backend, driver, `LP_NUM_THREADS`.
fn mesa_settings(args: &BenchArgs) -> Vec<(&'static str, Backend, Driver, Option<u32>)> {
    let mut settings = vec![
        ("llvmpipe", Backend::Egl, Driver::Llvmpipe, Some(0)),
        ("llvmpipe", Backend::Egl, Driver::Llvmpipe, None),
    ];
    if !args.no_softpipe {
        settings.push(("softpipe", Backend::OsMesa, Driver::Softpipe, None));
    }
    settings
}

/// The number of renderer runs [`measure`] makes for `workloads`.
fn count_steps(args: &BenchArgs, workloads: &[Workload]) -> usize {
    let minigl: usize = selected_profiles(args)
        .iter()
        .map(|p| thread_counts(*p).len())
        .sum();
    workloads
        .iter()
        .map(|w| {
            let mesa = if w.on_mesa() && !args.no_mesa {
                mesa_settings(args).len()
            } else {
                0
            };
            minigl + mesa
        })
        .sum()
}

/// Runs every selected renderer on every selected workload; `progress` is told of each
/// renderer run before it starts, `note` of what was skipped.
pub fn measure(
    args: &BenchArgs,
    mut progress: impl FnMut(Progress),
    mut note: impl FnMut(String),
) -> Result<Vec<Row>, String> {
    let workloads = selected_workloads(args)?;
    let profiles = selected_profiles(args);
    let frames = args.frames as usize;
    let steps = count_steps(args, &workloads);
    let mut step = 0;
    let mut tell = |what: String| {
        step += 1;
        progress(Progress { step, steps, what });
    };
    let data = Data::new();
    let mut rows = Vec::new();
    for w in workloads {
        if !data.has(w) {
            note(format!(
                "{}: its built-in lecture scene did not load; skipped",
                w.name()
            ));
            continue;
        }
        let (unit, units) = w.units();
        let rate = |ms: f64| (unit, units / (ms * 1e3));
        let (_, reference) = minigl_frame(w, &data, Profile::Reference, 1, 0);
        let mut llvm: Option<(f64, Vec<u8>)> = None;
        let mut mesa_rows = Vec::new();
        if w.on_mesa() && !args.no_mesa {
            let size = w.size();
            for (name, backend, driver, threads) in mesa_settings(args) {
                tell(match threads {
                    Some(t) => format!("{} {name} LP_NUM_THREADS={t}", w.name()),
                    None => format!("{} {name} (driver default threads)", w.name()),
                });
                let mut opts = MesaOptions::new(backend, driver, size, size);
                opts.lp_num_threads = threads;
                let frames = if driver == Driver::Softpipe {
                    frames.min(3)
                } else {
                    frames
                };
                match mesa_frame(w, &data, opts, frames) {
                    Ok((ms, img)) => {
                        let t = match (driver, threads) {
                            (Driver::Softpipe, _) => None,
                            (_, n) => n.map(|n| n as usize),
                        };
                        if threads == Some(0) {
                            llvm = Some((ms, img.clone()));
                        }
                        mesa_rows.push((name, t, ms, img));
                    }
                    Err(e) => note(format!("{}: {name} unavailable: {e}", w.name())),
                }
            }
        }
        let row = |renderer, profile: String, threads, ms: f64, img: &[u8]| Row {
            workload: w.name(),
            renderer,
            profile,
            threads,
            ms_per_frame: ms,
            rate: rate(ms),
            vs_llvmpipe: llvm.as_ref().and_then(|(_, l)| diff(img, l)),
            vs_reference: diff(img, &reference),
            ratio: llvm.as_ref().map(|(l, _)| ms / l),
            memory: None,
        };
        for &p in &profiles {
            for &t in thread_counts(p) {
                tell(format!("{} minigl {} ×{t}", w.name(), p.name()));
                let (ms, img) = minigl_frame(w, &data, p, t, frames);
                let mut r = row("minigl", p.name().to_string(), Some(t), ms, &img);
                if w == Workload::W3 && p == Profile::Exact && t == 1 {
                    match memory_in_child(w) {
                        Ok(m) => r.memory = Some(m),
                        Err(e) => note(format!("{}: {e}", w.name())),
                    }
                }
                rows.push(r);
            }
        }
        for (name, t, ms, img) in &mesa_rows {
            rows.push(row(name, "-".to_string(), *t, *ms, img));
        }
    }
    Ok(rows)
}

fn json_num(v: Option<f64>) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:.4}"),
        _ => "null".to_string(),
    }
}

/// The rows as one JSON array, one object per row: `workload`, `renderer`, `profile`
/// (`null` for Mesa), `threads` (`null` for a driver's default), `ms_per_frame`,
/// `max_diff`, `mean_diff` and `over2` against llvmpipe (`LP_NUM_THREADS=0`; `null`
/// without it), the same against minigl's reference profile, the rate, the ratio to
/// llvmpipe, and for the row whose memory was measured `memory_bytes` and
/// `framebuffer_bytes`.
pub fn to_json(rows: &[Row]) -> String {
    let int = |v: Option<String>| v.unwrap_or_else(|| "null".to_string());
    let objs: Vec<String> = rows
        .iter()
        .map(|r| {
            let profile = match r.profile.as_str() {
                "-" => "null".to_string(),
                p => format!("\"{p}\""),
            };
            let mut o = format!(
                "{{\"workload\":\"{}\",\"renderer\":\"{}\",\"profile\":{profile},\"threads\":{},\
                 \"ms_per_frame\":{},\"max_diff\":{},\"mean_diff\":{},\"over2\":{},\
                 \"max_diff_reference\":{},\"mean_diff_reference\":{},\"rate\":{},\
                 \"rate_unit\":\"{}\",\"ratio_vs_llvmpipe\":{}",
                r.workload,
                r.renderer,
                int(r.threads.map(|t| t.to_string())),
                json_num(Some(r.ms_per_frame)),
                int(r.vs_llvmpipe.map(|d| d.max.to_string())),
                json_num(r.vs_llvmpipe.map(|d| d.mean)),
                int(r.vs_llvmpipe.map(|d| d.over2.to_string())),
                int(r.vs_reference.map(|d| d.max.to_string())),
                json_num(r.vs_reference.map(|d| d.mean)),
                json_num(Some(r.rate.1)),
                r.rate.0,
                json_num(r.ratio),
            );
            if let Some(m) = r.memory {
                o.push_str(&format!(
                    ",\"memory_bytes\":{},\"framebuffer_bytes\":{}",
                    m.peak_bytes, m.framebuffer_bytes
                ));
            }
            o.push('}');
            o
        })
        .collect();
    format!("[{}]", objs.join(",\n "))
}

/// The measured memory rows as lines under the table.
pub fn memory_lines(rows: &[Row]) -> String {
    rows.iter()
        .filter_map(|r| {
            let m = r.memory?;
            Some(format!(
                "{} memory: {:.1} MiB peak above the process before the context, {:.2}x the \
                 {:.1} MiB framebuffer\n",
                row_label(r),
                m.peak_bytes as f64 / 1048576.0,
                m.ratio(),
                m.framebuffer_bytes as f64 / 1048576.0
            ))
        })
        .collect()
}

/// The rows as a table.
pub fn to_table(rows: &[Row]) -> String {
    let fmt_diff = |d: Option<Diff>| {
        d.map_or("-".to_string(), |d| {
            format!("{}/{:.3}/{}", d.max, d.mean, d.over2)
        })
    };
    let mut s = format!(
        "{:<5} {:<9} {:<9} {:>3} {:>10} {:>13} {:>8} {:>18} {:>18}\n",
        "work",
        "renderer",
        "profile",
        "thr",
        "ms/frame",
        "rate",
        "×llvm0",
        "vs llvmpipe",
        "vs reference"
    );
    s.push_str(&format!("{:>80}\n", "(max/mean/px>2)"));

    for r in rows {
        s.push_str(&format!(
            "{:<5} {:<9} {:<9} {:>3} {:>10.2} {:>6.1} {:<6} {:>8} {:>18} {:>18}\n",
            r.workload,
            r.renderer,
            r.profile,
            threads_text(r.threads),
            r.ms_per_frame,
            r.rate.1,
            r.rate.0,
            r.ratio.map_or("-".to_string(), |x| format!("{x:.3}")),
            fmt_diff(r.vs_llvmpipe),
            fmt_diff(r.vs_reference),
        ));
    }
    s.push_str(TABLE_LEGEND);
    s
}

/// What the table's columns mean, printed under it.
pub const TABLE_LEGEND: &str = "\
work: workload (W1 lecture cube, W2 lit sphere, W3 lit full-screen quads, W3u W3 unlit, W4 tiny triangles, W5 Phong pyramid)
thr: threads (minigl's rasterizer threads; llvmpipe's LP_NUM_THREADS, 0 = on the calling thread; def = the driver's default)
rate: throughput (Mpix/s filled or Mtri/s drawn)
×llvm0: time relative to llvmpipe with LP_NUM_THREADS=0 in this run (below 1: faster)
vs llvmpipe, vs reference: colour difference from llvmpipe (LP_NUM_THREADS=0) and from minigl's reference profile: largest channel difference / mean over RGB / pixels differing by more than 2
";

/// `minigl bench`.
pub fn run_bench(args: &BenchArgs) -> Result<ExitCode, String> {
    if args.memory_probe.as_deref() == Some(LONG_PRIMITIVE) {
        let m = long_primitive_probe()?;
        println!("memory {} {}", m.peak_bytes, m.framebuffer_bytes);
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(name) = &args.memory_probe {
        let w = Workload::ALL
            .into_iter()
            .find(|w| w.name() == name)
            .ok_or_else(|| format!("--memory-probe: unknown workload {name:?}"))?;
        let m = memory_probe(w)?;
        println!("memory {} {}", m.peak_bytes, m.framebuffer_bytes);
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(dir) = &args.report {
        std::fs::create_dir_all(dir).map_err(|e| format!("--report {}: {e}", dir.display()))?;
        let probe = dir.join(format!(".minigl-write-probe-{}", std::process::id()));
        std::fs::File::create(&probe)
            .map_err(|e| format!("--report {}: cannot write here: {e}", dir.display()))?;
        let _ = std::fs::remove_file(&probe);
    }
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(0);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let rows = measure(
        args,
        |p| match &bar {
            Some(b) => {
                b.set_length(p.steps as u64);
                b.set_position(p.step as u64 - 1);
                b.set_message(p.what);
            }
            None => eprintln!("minigl bench: [{}/{}] {}", p.step, p.steps, p.what),
        },
        |n| match &bar {
            Some(b) => b.println(format!("minigl bench: {n}")),
            None => eprintln!("minigl bench: {n}"),
        },
    )?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if args.json {
        println!("{}", to_json(&rows));
    } else {
        print!("{}{}", to_table(&rows), memory_lines(&rows));
        match memory_probe_in_child(LONG_PRIMITIVE) {
            Ok(m) => print!("{}", long_primitive_line(m)),
            Err(e) => eprintln!("minigl bench: {e}"),
        }
    }
    if let Some(dir) = &args.report {
        let files = write_report(dir, &rows)?;
        eprintln!(
            "minigl bench: report {} ({}, {})",
            files.html.display(),
            files.png.display(),
            files.csv.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diff_counts_channels_and_pixels() {
        let a = [10, 20, 30, 255, 0, 0, 0, 255];
        let b = [12, 20, 30, 0, 0, 9, 0, 255];
        let d = diff(&a, &b).unwrap();
        assert_eq!(d.max, 9);
        assert_eq!(d.over2, 1);
        assert!((d.mean - 11.0 / 6.0).abs() < 1e-12);
        assert!(diff(&a, &b[..4]).is_none());
    }

    #[test]
    fn json_has_the_documented_keys() {
        let r = Row {
            workload: "W3",
            renderer: "minigl",
            profile: "exact".into(),
            threads: Some(2),
            ms_per_frame: 12.5,
            rate: ("Mpix/s", 1.0),
            vs_llvmpipe: Some(Diff {
                max: 0,
                mean: 0.0,
                over2: 0,
            }),
            vs_reference: None,
            ratio: None,
            memory: Some(Memory {
                peak_bytes: 9 << 20,
                framebuffer_bytes: 8 << 20,
            }),
        };
        let mesa = Row {
            renderer: "llvmpipe",
            profile: "-".into(),
            threads: None,
            memory: None,
            ..r.clone()
        };
        let j = to_json(&[r, mesa]);
        for key in [
            "workload",
            "renderer",
            "profile",
            "threads",
            "ms_per_frame",
            "max_diff",
            "mean_diff",
        ] {
            assert!(j.contains(&format!("\"{key}\":")), "{key} in {j}");
        }
        assert!(j.starts_with('[') && j.ends_with(']'));
        // Mesa rows: no profile, and a driver default is no thread count.
        assert!(
            j.contains("\"renderer\":\"llvmpipe\",\"profile\":null,\"threads\":null,"),
            "{j}"
        );
        assert!(j.contains("\"profile\":\"exact\",\"threads\":2,"), "{j}");
        assert!(
            j.contains("\"memory_bytes\":9437184,\"framebuffer_bytes\":8388608}"),
            "{j}"
        );
        assert_eq!(j.matches("memory_bytes").count(), 1, "{j}");
    }
}
