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
//! - W6: a classic program's frame: a display list of GLUT shapes (freeglut's vertex
//!   arrays: torus, sphere, teapot) called on a 3x3 grid under three lights, 512².
//!
//! Each time is the median of several frames after one warm-up frame. Renderers:
//! minigl in each profile (threads 1, and 2 for `exact`), llvmpipe with
//! `LP_NUM_THREADS=0` (on the calling thread) and with its default threads (EGL), and
//! softpipe (OSMesa). Mesa is optional: without it only minigl rows are printed.

mod instructions;
mod memory;
mod report;
mod workloads;

pub use instructions::{instructions_per_frame, instructions_probe, parse_probe_arg};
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
    /// Also count minigl's instructions per frame with callgrind (valgrind on PATH), one
    /// thread, exact and fast profiles: the figure that does not move with the machine's
    /// load (slow: a minute or more per workload).
    #[arg(long)]
    pub instructions: bool,
    /// Internal: draw frames of one workload for callgrind (`W3:exact:3`).
    #[arg(long, value_name = "WORKLOAD:PROFILE:FRAMES", hide = true)]
    pub instructions_probe: Option<String>,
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

/// Frames timed in pairs, interleaved (`a`, then `b`, `frames` times, after one warm-up
/// frame of each), so that a slow spell of the machine falls on both renderers: the
/// medians of each, and the median and quartiles of the per-pair ratios `a / b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paired {
    /// Median milliseconds per frame of `a`.
    pub a_ms: f64,
    /// Median milliseconds per frame of `b`.
    pub b_ms: f64,
    /// Median of the ratios.
    pub ratio: f64,
    /// First and third quartiles of the ratios.
    pub spread: (f64, f64),
}

/// Times `a` and `b` in pairs; `b_times` collects every timed frame of `b`.
pub fn time_paired(
    frames: usize,
    mut a: impl FnMut(),
    mut b: impl FnMut(),
    b_times: &mut Vec<f64>,
) -> Paired {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        f();
        start.elapsed().as_secs_f64() * 1e3
    };
    a();
    b();
    let (mut ta, mut tb, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..frames.max(1) {
        let x = time(&mut a);
        let y = time(&mut b);
        ta.push(x);
        tb.push(y);
        ratios.push(x / y);
    }
    b_times.extend(&tb);
    Paired {
        a_ms: quantile(&mut ta, 0.5),
        b_ms: quantile(&mut tb, 0.5),
        ratio: quantile(&mut ratios, 0.5),
        spread: (quantile(&mut ratios, 0.25), quantile(&mut ratios, 0.75)),
    }
}

/// The `q` quantile of `v` (nearest rank on the sorted values; NaN when empty).
pub fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let i = ((v.len() - 1) as f64 * q).round() as usize;
    v[i.min(v.len() - 1)]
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
    /// Time relative to llvmpipe `LP_NUM_THREADS=0`: for minigl rows the median of the
    /// ratios of frames timed in pairs (a minigl frame, then an llvmpipe frame, …), for
    /// the other Mesa rows the ratio of the medians.
    pub ratio: Option<f64>,
    /// The paired ratios' first and third quartiles (minigl rows timed in pairs).
    pub ratio_spread: Option<(f64, f64)>,
    /// minigl's own memory for the workload, where measured (see [`memory_probe`]).
    pub memory: Option<Memory>,
    /// Instructions per frame, where counted (`--instructions`).
    pub instructions: Option<f64>,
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
        let mut llvm_img: Option<Vec<u8>> = None;
        let mut mesa_rows = Vec::new();
        let mut paired_with: Option<MesaContext> = None;
        if w.on_mesa() && !args.no_mesa {
            let size = w.size();
            // llvmpipe's default threads and softpipe first, each on its own; then the
            // LP_NUM_THREADS=0 context stays alive and is timed in pairs with minigl.
            let mut settings = mesa_settings(args);
            settings.rotate_left(1);
            for (name, backend, driver, threads) in settings {
                let paired = threads == Some(0);
                tell(match threads {
                    Some(t) => format!("{} {name} LP_NUM_THREADS={t}", w.name()),
                    None => format!("{} {name} (driver default threads)", w.name()),
                });
                let mut opts = MesaOptions::new(backend, driver, size, size);
                opts.lp_num_threads = threads;
                if paired {
                    match MesaContext::new(opts) {
                        Ok(mut ctx) => {
                            draw(w, &data, &mut ctx);
                            llvm_img = Some(ctx.read_color());
                            paired_with = Some(ctx);
                        }
                        Err(e) => note(format!("{}: {name} unavailable: {e}", w.name())),
                    }
                    continue;
                }
                let frames = if driver == Driver::Softpipe {
                    frames.min(3)
                } else {
                    frames
                };
                match mesa_frame(w, &data, opts, frames) {
                    Ok((ms, img)) => {
                        let t = match driver {
                            Driver::Softpipe => None,
                            _ => threads.map(|n| n as usize),
                        };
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
            vs_llvmpipe: llvm_img.as_ref().and_then(|l| diff(img, l)),
            vs_reference: diff(img, &reference),
            ratio: None,
            ratio_spread: None,
            memory: None,
            instructions: None,
        };
        let mut llvm_times = Vec::new();
        let mut minigl_rows = Vec::new();
        for &p in &profiles {
            for &t in thread_counts(p) {
                tell(format!("{} minigl {} ×{t}", w.name(), p.name()));
                let Ok(mut ctx) = Context::with_profile(w.size(), w.size(), p) else {
                    note(format!("{}: no minigl context", w.name()));
                    continue;
                };
                ctx.set_threads(t);
                let (ms, paired) = match paired_with.as_mut() {
                    Some(l) => {
                        let pr = time_paired(
                            frames,
                            || draw(w, &data, &mut ctx),
                            || draw(w, &data, l),
                            &mut llvm_times,
                        );
                        (pr.a_ms, Some(pr))
                    }
                    None => (time_frames(frames, || draw(w, &data, &mut ctx)), None),
                };
                let mut r = row(
                    "minigl",
                    p.name().to_string(),
                    Some(t),
                    ms,
                    ctx.color_buffer(),
                );
                r.ratio = paired.map(|pr| pr.ratio);
                r.ratio_spread = paired.map(|pr| pr.spread);
                if w == Workload::W3 && p == Profile::Exact && t == 1 {
                    match memory_in_child(w) {
                        Ok(m) => r.memory = Some(m),
                        Err(e) => note(format!("{}: {e}", w.name())),
                    }
                }
                if args.instructions && t == 1 && p != Profile::Reference {
                    match instructions_per_frame(w, p) {
                        Ok(n) => r.instructions = Some(n),
                        Err(e) => note(format!("{}: {e}", w.name())),
                    }
                }
                minigl_rows.push(r);
            }
        }
        // llvmpipe LP_NUM_THREADS=0: every frame it drew in the pairs (or, with no minigl
        // row, frames of its own).
        let llvm_ms = match paired_with.as_mut() {
            Some(l) if llvm_times.is_empty() => Some(time_frames(frames, || draw(w, &data, l))),
            Some(_) => Some(quantile(&mut llvm_times, 0.5)),
            None => None,
        };
        rows.extend(minigl_rows);
        if let (Some(ms), Some(img)) = (llvm_ms, &llvm_img) {
            mesa_rows.insert(0, ("llvmpipe", Some(0), ms, img.clone()));
        }
        for (name, t, ms, img) in &mesa_rows {
            let mut r = row(name, "-".to_string(), *t, *ms, img);
            r.ratio = llvm_ms.map(|l| ms / l);
            rows.push(r);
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
/// llvmpipe with, for minigl rows, the paired ratios' quartiles `ratio_q1`/`ratio_q3`
/// (`null` otherwise), `instructions_per_frame` where counted, and for the row whose memory was measured `memory_bytes` and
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
                 \"rate_unit\":\"{}\",\"ratio_vs_llvmpipe\":{},\"ratio_q1\":{},\"ratio_q3\":{}",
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
                json_num(r.ratio_spread.map(|q| q.0)),
                json_num(r.ratio_spread.map(|q| q.1)),
            );
            if let Some(m) = r.memory {
                o.push_str(&format!(
                    ",\"memory_bytes\":{},\"framebuffer_bytes\":{}",
                    m.peak_bytes, m.framebuffer_bytes
                ));
            }
            if let Some(n) = r.instructions {
                o.push_str(&format!(",\"instructions_per_frame\":{n:.0}"));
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

/// The counted instructions as lines under the table.
pub fn instruction_lines(rows: &[Row]) -> String {
    rows.iter()
        .filter_map(|r| {
            let n = r.instructions?;
            Some(format!(
                "{} instructions: {:.1} M per frame (callgrind)\n",
                row_label(r),
                n / 1e6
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
        "{:<5} {:<9} {:<9} {:>3} {:>10} {:>13} {:>19} {:>18} {:>18}\n",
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
    s.push_str(&format!("{:>91}\n", "(max/mean/px>2)"));

    for r in rows {
        s.push_str(&format!(
            "{:<5} {:<9} {:<9} {:>3} {:>10.2} {:>6.1} {:<6} {:>19} {:>18} {:>18}\n",
            r.workload,
            r.renderer,
            r.profile,
            threads_text(r.threads),
            r.ms_per_frame,
            r.rate.1,
            r.rate.0,
            ratio_text(r),
            fmt_diff(r.vs_llvmpipe),
            fmt_diff(r.vs_reference),
        ));
    }
    s.push_str(TABLE_LEGEND);
    s
}

/// The ratio column: `0.912 [0.884-0.951]` (median of the paired ratios and their
/// quartiles) for minigl rows, the ratio of medians for Mesa rows.
fn ratio_text(r: &Row) -> String {
    match (r.ratio, r.ratio_spread) {
        (Some(x), Some((a, b))) => format!("{x:.3} [{a:.3}-{b:.3}]"),
        (Some(x), None) => format!("{x:.3}"),
        _ => "-".to_string(),
    }
}

/// What the table's columns mean, printed under it.
pub const TABLE_LEGEND: &str = "\
work: workload (W1 lecture cube, W2 lit sphere, W3 lit full-screen quads, W3u W3 unlit, W4 tiny triangles, W5 Phong pyramid, W6 a classic program's frame: display list of GLUT shapes, three lights)
thr: threads (minigl's rasterizer threads; llvmpipe's LP_NUM_THREADS, 0 = on the calling thread; def = the driver's default)
rate: throughput (Mpix/s filled or Mtri/s drawn)
×llvm0: time relative to llvmpipe with LP_NUM_THREADS=0 in this run (below 1: faster); minigl rows: median of per-frame ratios, the frames timed in pairs (minigl, llvmpipe, minigl, ...), [first-third quartile]
vs llvmpipe, vs reference: colour difference from llvmpipe (LP_NUM_THREADS=0) and from minigl's reference profile: largest channel difference / mean over RGB / pixels differing by more than 2
";

/// `minigl bench`.
pub fn run_bench(args: &BenchArgs) -> Result<ExitCode, String> {
    if args.memory_probe.as_deref() == Some(LONG_PRIMITIVE) {
        let m = long_primitive_probe()?;
        println!("memory {} {}", m.peak_bytes, m.framebuffer_bytes);
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(arg) = &args.instructions_probe {
        let (w, p, frames) = parse_probe_arg(arg)?;
        instructions_probe(w, p, frames)?;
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
        print!(
            "{}{}{}",
            to_table(&rows),
            memory_lines(&rows),
            instruction_lines(&rows)
        );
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
    fn quantiles_are_nearest_rank() {
        let mut v = vec![5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(quantile(&mut v, 0.5), 3.0);
        assert_eq!(quantile(&mut v, 0.25), 2.0);
        assert_eq!(quantile(&mut v, 0.75), 4.0);
        assert!(quantile(&mut [], 0.5).is_nan());
    }

    #[test]
    fn paired_timing_interleaves_and_keeps_every_b_frame() {
        let order = std::cell::RefCell::new(Vec::new());
        let mut b_times = Vec::new();
        let p = time_paired(
            3,
            || order.borrow_mut().push('a'),
            || order.borrow_mut().push('b'),
            &mut b_times,
        );
        assert_eq!(order.borrow().iter().collect::<String>(), "abababab");
        assert_eq!(b_times.len(), 3);
        assert!(p.spread.0 <= p.ratio && p.ratio <= p.spread.1, "{p:?}");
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
            ratio: Some(0.5),
            ratio_spread: Some((0.25, 0.75)),
            instructions: Some(1.5e6),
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
            ratio_spread: None,
            instructions: None,
            ..r.clone()
        };
        let j = to_json(&[r, mesa]);
        assert!(
            j.contains("\"ratio_vs_llvmpipe\":0.5000,\"ratio_q1\":0.2500,\"ratio_q3\":0.7500"),
            "{j}"
        );
        assert!(j.contains("\"ratio_q1\":null,\"ratio_q3\":null"), "{j}");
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
            j.contains("\"memory_bytes\":9437184,\"framebuffer_bytes\":8388608,"),
            "{j}"
        );
        assert_eq!(j.matches("memory_bytes").count(), 1, "{j}");
        assert!(j.contains(",\"instructions_per_frame\":1500000"), "{j}");
        assert_eq!(j.matches("instructions_per_frame").count(), 1, "{j}");
    }
}
