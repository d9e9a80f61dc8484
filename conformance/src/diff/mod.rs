//! `minigl diff`: differential testing against live Mesa. Random valid call streams over
//! the modelled state space ([`generator`]) are rendered through minigl and Mesa and
//! compared by class ([`compare`]); each failure is shrunk by delta debugging
//! ([`shrink`]) to a minimal stream, saved with both renders; a per-feature table and the
//! closing line `N passed, N failed` end the run ([`report`]).
//!
//! Stream `i` of a run with seed `S` is generated from seed `S + i`, so any stream is
//! reproduced with `--seed S+i --count 1`.

pub mod compare;
pub mod features;
pub mod generator;
pub mod probe;
pub mod report;
pub mod shrink;

use crate::compare::Class;
use crate::run::par_map;
use generator::{generate, Generated, SizeChoice};
use minigl_mesa::{Backend, Driver};
use std::path::{Path, PathBuf};

/// Options of one run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Streams to run.
    pub count: usize,
    /// Seed of the first stream.
    pub seed: u64,
    /// Window size.
    pub size: SizeChoice,
    /// The Mesa driver.
    pub driver: Driver,
    /// How to reach Mesa.
    pub backend: Backend,
    /// Where failing streams (shrunk) and Mesa's renders go.
    pub keep: Option<PathBuf>,
    /// Worker threads.
    pub jobs: usize,
    /// Shrink failures (off: only report them).
    pub shrink: bool,
    /// Most failures to shrink and keep.
    pub max_kept: usize,
}

impl Options {
    /// A run of `count` streams from `seed` at `size` against `driver` through EGL that
    /// only reports: nothing shrunk or kept, a worker per core (the bounded test runs).
    pub fn report_only(count: usize, seed: u64, size: SizeChoice, driver: Driver) -> Options {
        Options {
            count,
            seed,
            size,
            driver,
            backend: Backend::Egl,
            keep: None,
            jobs: crate::run::default_jobs(),
            shrink: false,
            max_kept: 0,
        }
    }
}

/// One stream's result (the renders are not kept: a failure is rendered again when it
/// is shrunk).
struct StreamResult {
    seed: u64,
    generated: Generated,
    /// `None` when it passed, else why it failed.
    failure: Option<String>,
}

/// Runs the streams; returns the tally (the caller prints the closing line).
pub fn run(o: &Options) -> Result<report::Tally, String> {
    let class = compare::class_for(o.driver);
    let seeds: Vec<u64> = (0..o.count as u64)
        .map(|i| o.seed.wrapping_add(i))
        .collect();
    let results = par_map(
        &seeds,
        o.jobs,
        |&seed| {
            let generated = generate(seed, o.size);
            let failure = match compare::run(&generated.text(), class, o.backend, o.driver) {
                Ok(out) if out.passed => None,
                Ok(out) => Some(out.why.join("; ")),
                Err(e) => Some(e),
            };
            StreamResult {
                seed,
                generated,
                failure,
            }
        },
        |_| {},
    );
    let mut tally = report::Tally::new();
    let mut kept = 0;
    for r in &results {
        tally.add(r.generated.features, r.failure.is_none());
        let Some(why) = &r.failure else { continue };
        tally.failed_seeds.push(r.seed);
        outln!(
            "FAIL seed {} ({}x{}): {why}",
            r.seed,
            r.generated.size.0,
            r.generated.size.1
        );
        if let Some(dir) = &o.keep {
            if kept < o.max_kept {
                kept += 1;
                keep_failure(dir, r, class, o)?;
            }
        }
    }
    Ok(tally)
}

/// Shrinks a failure (when asked) and writes it under `dir`: `seed-S.glt` (shrunk),
/// `seed-S-full.glt`, `seed-S-mesa.png`, `seed-S-minigl.png`.
fn keep_failure(dir: &Path, r: &StreamResult, class: Class, o: &Options) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let size = r.generated.size;
    let text_of = |lines: &[String]| {
        let mut t = format!("@size {} {}\n", size.0, size.1);
        for l in lines {
            t.push_str(l);
            t.push('\n');
        }
        t
    };
    // The shrunk stream must fail the same way (a different failure found on the way
    // is another difference, not this one).
    // A stream Mesa could not render (its driver crashes on it) has nothing to keep.
    let Ok(first) = compare::run(&r.generated.text(), class, o.backend, o.driver) else {
        return Ok(());
    };
    let kind = first.kind();
    let mut fails = |lines: &[String]| {
        let out = compare::run(&text_of(lines), class, o.backend, o.driver);
        matches!(out, Ok(out) if !out.passed && out.kind() == kind)
    };
    let lines = if o.shrink {
        shrink::shrink(&r.generated.lines, &mut fails)
    } else {
        r.generated.lines.clone()
    };
    let text = text_of(&lines);
    let outcome = compare::run(&text, class, o.backend, o.driver)?;
    let base = dir.join(format!("seed-{}", r.seed));
    let mut header = format!(
        "# minigl diff: seed {}, {} against Mesa {}: {}\n",
        r.seed,
        class,
        o.driver.name(),
        outcome.why.join("; ")
    );
    for p in compare::differing_pixels(&outcome.ours.image, &outcome.mesa.image, 8) {
        header.push_str(&format!("# {p}\n"));
    }
    let write = |path: PathBuf, body: &str| {
        std::fs::write(&path, body).map_err(|e| format!("{}: {e}", path.display()))
    };
    write(base.with_extension("glt"), &(header + &text))?;
    write(
        dir.join(format!("seed-{}-full.glt", r.seed)),
        &r.generated.text(),
    )?;
    let save = |img: &image::RgbaImage, name: String| {
        let p = dir.join(name);
        img.save(&p).map_err(|e| format!("{}: {e}", p.display()))
    };
    save(&outcome.mesa.image, format!("seed-{}-mesa.png", r.seed))?;
    save(&outcome.ours.image, format!("seed-{}-minigl.png", r.seed))?;
    outln!(
        "  kept {} ({} of {} calls)",
        base.with_extension("glt").display(),
        lines.len(),
        r.generated.lines.len()
    );
    Ok(())
}

/// `minigl diff` arguments.
#[derive(clap::Args, Debug)]
pub struct DiffArgs {
    /// Streams to generate and compare.
    #[arg(long, default_value_t = 1000)]
    pub count: usize,
    /// Seed of the first stream (stream i uses seed + i); random and printed when absent.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Window size, WxH, or `random` (1x1 to 2048x2048 per stream).
    #[arg(long, default_value = "64x64")]
    pub size: String,
    /// The Mesa driver to compare with.
    #[arg(long, value_parser = ["llvmpipe", "softpipe"], default_value = "llvmpipe")]
    pub driver: String,
    /// Reach Mesa through OSMesa instead of EGL.
    #[arg(long)]
    pub osmesa: bool,
    /// Shrink failing streams and keep them, with Mesa's and minigl's renders, here.
    #[arg(long, value_name = "DIR")]
    pub keep: Option<PathBuf>,
    /// Most failures to shrink and keep.
    #[arg(long, default_value_t = 20)]
    pub max_kept: usize,
    /// Keep failures without shrinking them.
    #[arg(long)]
    pub no_shrink: bool,
    /// Compare one `.glt` file instead of generated streams (prints differing pixels).
    #[arg(long, value_name = "FILE.glt")]
    pub replay: Option<PathBuf>,
    /// With --replay: a pixel `X,Y` (y from the top) whose colour before 8-bit
    /// quantization is printed for minigl and for Mesa (repeatable).
    #[arg(long, value_name = "X,Y", requires = "replay")]
    pub probe: Vec<String>,
    /// With --replay: list the triangles after clipping on both sides (minigl's setup
    /// input, Mesa's feedback mode).
    #[arg(long, requires = "replay")]
    pub feedback: bool,
    /// Worker threads (default: the number of cores).
    #[arg(long, short)]
    pub jobs: Option<usize>,
}

/// Parses `--probe X,Y`.
pub fn parse_probe(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("--probe {s}: expected X,Y (pixel indices, y from the top)");
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    ))
}

/// The `--probe` and `--feedback` output of `minigl diff --replay`.
fn probe_output(
    a: &DiffArgs,
    text: &str,
    file: &Path,
    backend: Backend,
    driver: Driver,
) -> Result<(), String> {
    let stream =
        minigl::glt::parse(text, &file.display().to_string()).map_err(|e| e.to_string())?;
    let pixels = a
        .probe
        .iter()
        .map(|p| parse_probe(p))
        .collect::<Result<Vec<_>, _>>()?;
    probe::flippable(&stream).map_err(|e| format!("{}:{e}", file.display()))?;
    let (_, minigl_probe) = probe::minigl_probe(&stream, &pixels)?;
    let triangles = minigl_probe.triangles();
    if !pixels.is_empty() {
        if probe::combines_fragments(&stream) {
            outln!(
                "note: the stream enables blending or a logic op: Mesa's float buffer blends \
                 with unquantized colours and has no logic op, and minigl's colour is the \
                 fragment before blending; the two compare only where neither applies"
            );
        }
        for line in probe::report_lines(
            &probe::probe_pixels(&stream, &pixels, backend, driver)?,
            &triangles,
        ) {
            outln!("{line}");
        }
        if minigl_probe.other_primitives() > 0 {
            outln!(
                "  note: minigl drew {} lines or points, which the probe does not evaluate",
                minigl_probe.other_primitives()
            );
        }
    }
    if a.feedback {
        outln!(
            "minigl: {} triangles after clipping, in setup order",
            triangles.len()
        );
        for line in probe::minigl_listing(&triangles) {
            outln!("{line}");
        }
        let items = probe::mesa_feedback(&stream, backend, driver)?;
        outln!(
            "Mesa: {} primitives in feedback mode, in order",
            items.len()
        );
        for line in probe::mesa_listing(&items) {
            outln!("{line}");
        }
    }
    Ok(())
}

/// Parses `WxH` or `random`.
pub fn parse_size(s: &str) -> Result<SizeChoice, String> {
    if s == "random" {
        return Ok(SizeChoice::Random);
    }
    let (w, h) = s
        .split_once('x')
        .ok_or_else(|| format!("--size {s}: expected WxH or random"))?;
    let parse = |v: &str| -> Result<u32, String> {
        v.parse::<u32>()
            .ok()
            .filter(|v| (1..=16384).contains(v))
            .ok_or_else(|| format!("--size {s}: {v} is not a size in 1..=16384"))
    };
    Ok(SizeChoice::Fixed(parse(w)?, parse(h)?))
}

/// Runs `minigl diff`.
pub fn run_command(a: &DiffArgs) -> Result<std::process::ExitCode, String> {
    let driver = if a.driver == "softpipe" {
        Driver::Softpipe
    } else {
        Driver::Llvmpipe
    };
    let backend = if a.osmesa {
        Backend::OsMesa
    } else {
        Backend::Egl
    };
    crate::run::probe_mesa(backend, driver)?;
    if let Some(file) = &a.replay {
        let text = std::fs::read_to_string(file).map_err(|e| format!("{}: {e}", file.display()))?;
        let out = compare::run(&text, compare::class_for(driver), backend, driver)?;
        outln!(
            "{}: {} ({} pixels differ)",
            file.display(),
            if out.passed { "PASS" } else { "FAIL" },
            out.differing
        );
        for w in &out.why {
            outln!("  {w}");
        }
        for p in compare::differing_pixels(&out.ours.image, &out.mesa.image, 40) {
            outln!("  {p}");
        }
        for (a, b) in out.ours.queries.iter().zip(&out.mesa.queries) {
            if a != b {
                outln!("  query: minigl {a} | Mesa {b}");
            }
        }
        if !a.probe.is_empty() || a.feedback {
            probe_output(a, &text, file, backend, driver)?;
        }
        return Ok(if out.passed {
            std::process::ExitCode::SUCCESS
        } else {
            std::process::ExitCode::FAILURE
        });
    }
    let seed = a.seed.unwrap_or_else(|| {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos() as u64)
            .unwrap_or(1)
    });
    let size = parse_size(&a.size)?;
    outln!(
        "minigl diff: {} streams from seed {seed}, size {}, against Mesa {} ({})",
        a.count,
        a.size,
        driver.name(),
        if a.osmesa { "OSMesa" } else { "EGL" }
    );
    let o = Options {
        count: a.count,
        seed,
        size,
        driver,
        backend,
        keep: a.keep.clone(),
        jobs: a.jobs.unwrap_or_else(crate::run::default_jobs),
        shrink: !a.no_shrink,
        max_kept: a.max_kept,
    };
    let tally = run(&o)?;
    outln!("{}", tally.table());
    let rare = tally.rare(0.03);
    if !rare.is_empty() && tally.streams >= 100 {
        let names: Vec<&str> = rare.iter().map(|f| f.name()).collect();
        outln!(
            "features in fewer than 3% of the streams: {}",
            names.join(", ")
        );
    }
    outln!("{}", tally.closing());
    Ok(if tally.failed == 0 {
        std::process::ExitCode::SUCCESS
    } else {
        std::process::ExitCode::FAILURE
    })
}
