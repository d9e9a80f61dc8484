//! `minigl conformance` and `minigl gen-corpus`.

use crate::output::check_writable_dir;
use clap::ValueEnum;
use minigl_conformance::case::Cases;
use minigl_conformance::run::{self, CaseResult, Goldens, Reference};
use minigl_conformance::{corpus, outln, report};
use minigl_mesa::{Backend, Driver};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The Mesa driver to compare with.
#[derive(Clone, Copy, ValueEnum)]
pub enum DriverArg {
    /// llvmpipe, the reference.
    Llvmpipe,
    /// softpipe, the second opinion.
    Softpipe,
}

impl DriverArg {
    /// The Mesa crate's driver.
    pub fn driver(self) -> Driver {
        match self {
            DriverArg::Llvmpipe => Driver::Llvmpipe,
            DriverArg::Softpipe => Driver::Softpipe,
        }
    }
}

/// How to reach Mesa.
#[derive(Clone, Copy, ValueEnum)]
pub enum BackendArg {
    /// EGL surfaceless.
    Egl,
    /// OSMesa (libosmesa6).
    Osmesa,
}

impl BackendArg {
    /// The Mesa crate's backend.
    pub fn backend(self) -> Backend {
        match self {
            BackendArg::Egl => Backend::Egl,
            BackendArg::Osmesa => Backend::OsMesa,
        }
    }
}

/// Options of `minigl conformance`.
#[derive(clap::Args)]
pub struct ConformanceArgs {
    /// Write an HTML report (index.html and images) into this folder (checked before the run).
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
    /// The Mesa driver to compare with.
    #[arg(long, value_enum, default_value = "llvmpipe")]
    driver: DriverArg,
    /// How to reach Mesa.
    #[arg(long, value_enum, default_value = "egl")]
    backend: BackendArg,
    /// Re-render the goldens (Mesa llvmpipe) into the goldens folder before comparing
    /// (--golden DIR, or conformance/golden inside a minigl checkout).
    #[arg(long)]
    update_golden: bool,
    /// Compare with the stored goldens even when Mesa is available.
    #[arg(long)]
    golden_only: bool,
    /// Only the cases whose name contains this text.
    #[arg(long, value_name = "TEXT")]
    filter: Option<String>,
    /// Read the cases from this folder instead of the corpus built into minigl.
    #[arg(long, value_name = "DIR")]
    cases: Option<PathBuf>,
    /// Read (and with --update-golden write) the goldens in this folder instead of the built-in ones.
    #[arg(long, value_name = "DIR")]
    golden: Option<PathBuf>,
    /// Worker threads (default: the number of cores).
    #[arg(long, short, value_parser = clap::value_parser!(u32).range(1..))]
    jobs: Option<u32>,
}

/// Options of `minigl gen-corpus`.
#[derive(clap::Args)]
pub struct GenCorpusArgs {
    /// The cases folder to write into (default: conformance/cases inside a minigl checkout).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// The seed of the random cases.
    #[arg(long, default_value_t = corpus::DEFAULT_SEED)]
    seed: u64,
    /// Write nothing; report files that differ from the generator and fail if any do.
    #[arg(long)]
    check: bool,
}

/// `dir`, or the checkout's `default` folder when minigl runs inside a checkout.
fn folder_or_checkout(
    dir: &Option<PathBuf>,
    default: &str,
    option: &str,
) -> Result<PathBuf, String> {
    match dir {
        Some(d) => Ok(d.clone()),
        None if crate::in_checkout() => Ok(PathBuf::from(default)),
        None => Err(format!(
            "not in a minigl checkout: say which folder with {option} DIR"
        )),
    }
}

/// `minigl gen-corpus`.
pub fn run_gen_corpus(a: &GenCorpusArgs) -> Result<ExitCode, String> {
    let out = folder_or_checkout(&a.out, "conformance/cases", "--out")?;
    if a.check {
        let problems = corpus::check_corpus(&out, a.seed);
        for p in &problems {
            outln!("{p}");
        }
        if problems.is_empty() {
            outln!("{}: the generated corpus is current", out.display());
            return Ok(ExitCode::SUCCESS);
        }
        return Ok(ExitCode::FAILURE);
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    check_writable_dir(&out)?;
    let (n, written, removed) = corpus::write_corpus(&out, a.seed)?;
    outln!(
        "{}: {n} generated cases ({written} written, {removed} removed)",
        out.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn status_line(r: &CaseResult) -> String {
    let verdict = if r.passed() { "PASS" } else { "FAIL" };
    let metrics = r
        .comparison
        .as_ref()
        .map(|c| c.metrics.to_string())
        .unwrap_or_default();
    let mut line = format!(
        "{verdict}  {:<6} {}  {metrics}",
        r.case.class.name(),
        r.case.name
    );
    if !r.passed() {
        line.push_str("  -- ");
        line.push_str(&r.failure_summary());
    }
    line
}

/// The first `n` names joined, with a count of the rest.
fn abbreviate(names: &[String], n: usize) -> String {
    let mut s = names.iter().take(n).cloned().collect::<Vec<_>>().join(", ");
    if names.len() > n {
        s.push_str(&format!(" and {} more", names.len() - n));
    }
    s
}

/// Creates the report folder and proves it writable, before any case runs.
fn prepare_report_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("--report {}: {e}", dir.display()))?;
    check_writable_dir(dir).map_err(|e| format!("--report {e}"))
}

/// `minigl conformance`.
pub fn run_conformance(a: &ConformanceArgs) -> Result<ExitCode, String> {
    if let Some(dir) = &a.report {
        prepare_report_dir(dir)?;
    }
    let source = match &a.cases {
        Some(d) => Cases::Dir(d.clone()),
        None => Cases::BuiltIn,
    };
    let mut cases = source.load()?;
    let total = cases.len();
    if let Some(f) = &a.filter {
        cases.retain(|c| c.name.contains(f.as_str()));
        if cases.is_empty() {
            return Err(format!(
                "no case matched --filter `{f}` (of {total} cases in {})",
                source.describe()
            ));
        }
    }
    if cases.is_empty() {
        return Err(format!("no cases in {}", source.describe()));
    }
    let jobs = a.jobs.map_or_else(run::default_jobs, |j| j as usize);
    let backend = a.backend.backend();
    let driver = a.driver.driver();
    let goldens = if a.update_golden {
        if a.filter.is_some() {
            return Err("--update-golden rewrites every golden; drop --filter".into());
        }
        let dir = folder_or_checkout(&a.golden, "conformance/golden", "--golden")?;
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        check_writable_dir(&dir)?;
        let n = run::update_goldens(&cases, &dir, backend, jobs, |e| eprintln!("{e}"))?;
        outln!(
            "{}: {n} goldens written (Mesa llvmpipe, {})",
            dir.display(),
            run::backend_name(backend)
        );
        Goldens::Dir(dir)
    } else {
        match &a.golden {
            Some(d) => Goldens::Dir(d.clone()),
            None => Goldens::BuiltIn,
        }
    };
    let reference = if a.golden_only {
        Reference::Golden(goldens.clone())
    } else {
        match run::probe_mesa(backend, driver) {
            Ok(()) => Reference::Mesa { backend, driver },
            Err(e) => {
                eprintln!("minigl: Mesa is not available ({e}); comparing with the stored goldens");
                Reference::Golden(goldens.clone())
            }
        }
    };
    outln!(
        "{} cases from {}: minigl against {}",
        cases.len(),
        source.describe(),
        reference.describe()
    );
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(cases.len() as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let results = run::run_all(&cases, &reference, jobs, |r| match &bar {
        Some(b) => {
            b.set_message(r.case.name.clone());
            b.inc(1);
        }
        None => outln!("{}", status_line(r)),
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
        for r in results.iter().filter(|r| !r.passed()) {
            outln!("{}", status_line(r));
        }
    }
    if let Reference::Mesa {
        driver: Driver::Llvmpipe,
        ..
    } = reference
    {
        let stale = run::stale_against_goldens(&results, &goldens);
        if !stale.is_empty() {
            outln!(
                "warning: {} goldens in {} differ from live Mesa llvmpipe (run `minigl conformance --update-golden`): {}",
                stale.len(),
                goldens.describe(),
                abbreviate(&stale, 8)
            );
        }
    }
    if let Some(dir) = &a.report {
        let index = report::write_report(dir, &results, &reference.describe())?;
        outln!("report: {}", index.display());
    }
    let failed = results.iter().filter(|r| !r.passed()).count();
    outln!("{} passed, {failed} failed", results.len() - failed);
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
