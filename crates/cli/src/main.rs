//! `minigl`: render call streams and the lecture's demos, and check minigl against Mesa.

use minigl_cli::bench;

use clap::{Parser, Subcommand, ValueEnum};
use minigl_cli::conformance::{self, CaseResult, Reference};
use minigl_cli::{case, corpus, demos, outln, report};
use minigl_mesa::{Backend, Driver};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "minigl",
    version,
    about = "OpenGL 1.x fixed function on a software rasterizer, checked against Mesa"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render a `.glt` call stream (or a lecture `.scn` scene) to a PNG; query lines go to stdout.
    Render(demos::RenderArgs),
    /// Run the conformance corpus through minigl and Mesa and compare.
    Conformance(ConformanceArgs),
    /// Write the generated streams of the conformance corpus.
    GenCorpus(GenCorpusArgs),
    /// Render the lecture demos into `out/` (the default when no command is given).
    Demos(demos::DemoArgs),
    /// Time minigl against Mesa on fixed workloads; speed and error per renderer.
    Bench(bench::BenchArgs),
    /// Differential testing: random call streams through minigl and Mesa, failures shrunk.
    Diff(minigl_cli::diff::DiffArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum DriverArg {
    Llvmpipe,
    Softpipe,
}

#[derive(Clone, Copy, ValueEnum)]
enum BackendArg {
    Egl,
    Osmesa,
}

#[derive(clap::Args)]
struct ConformanceArgs {
    /// Write an HTML report (index.html and images) into this folder.
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
    /// The Mesa driver to compare with.
    #[arg(long, value_enum, default_value = "llvmpipe")]
    driver: DriverArg,
    /// How to reach Mesa.
    #[arg(long, value_enum, default_value = "egl")]
    backend: BackendArg,
    /// Re-render the goldens (Mesa llvmpipe) before comparing.
    #[arg(long)]
    update_golden: bool,
    /// Compare with the stored goldens even when Mesa is available.
    #[arg(long)]
    golden_only: bool,
    /// Only the cases whose name contains this text.
    #[arg(long, value_name = "TEXT")]
    filter: Option<String>,
    /// The cases folder.
    #[arg(long, default_value = "conformance/cases", value_name = "DIR")]
    cases: PathBuf,
    /// The goldens folder.
    #[arg(long, default_value = "conformance/golden", value_name = "DIR")]
    golden: PathBuf,
    /// Worker threads (default: the number of cores).
    #[arg(long, short)]
    jobs: Option<usize>,
}

#[derive(clap::Args)]
struct GenCorpusArgs {
    /// The cases folder to write into.
    #[arg(long, default_value = "conformance/cases", value_name = "DIR")]
    out: PathBuf,
    /// The seed of the random cases.
    #[arg(long, default_value_t = corpus::DEFAULT_SEED)]
    seed: u64,
    /// Write nothing; report files that differ from the generator and fail if any do.
    #[arg(long)]
    check: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => demos::run_demos(&demos::DemoArgs::default()),
        Some(Command::Demos(a)) => demos::run_demos(&a),
        Some(Command::Render(a)) => demos::run_render(&a),
        Some(Command::Conformance(a)) => run_conformance(&a),
        Some(Command::GenCorpus(a)) => run_gen_corpus(&a),
        Some(Command::Bench(a)) => bench::run_bench(&a),
        Some(Command::Diff(a)) => minigl_cli::diff::run_command(&a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("minigl: {e}");
            ExitCode::from(2)
        }
    }
}

fn run_gen_corpus(a: &GenCorpusArgs) -> Result<ExitCode, String> {
    if a.check {
        let problems = corpus::check_corpus(&a.out, a.seed);
        for p in &problems {
            outln!("{p}");
        }
        if problems.is_empty() {
            outln!("{}: the generated corpus is current", a.out.display());
            return Ok(ExitCode::SUCCESS);
        }
        return Ok(ExitCode::FAILURE);
    }
    let (n, written, removed) = corpus::write_corpus(&a.out, a.seed)?;
    outln!(
        "{}: {n} generated cases ({written} written, {removed} removed)",
        a.out.display()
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

fn run_conformance(a: &ConformanceArgs) -> Result<ExitCode, String> {
    let mut cases = case::discover(&a.cases)?;
    if let Some(f) = &a.filter {
        cases.retain(|c| c.name.contains(f.as_str()));
    }
    if cases.is_empty() {
        return Err(format!("no cases under {}", a.cases.display()));
    }
    let jobs = a.jobs.unwrap_or_else(conformance::default_jobs);
    let backend = match a.backend {
        BackendArg::Egl => Backend::Egl,
        BackendArg::Osmesa => Backend::OsMesa,
    };
    let driver = match a.driver {
        DriverArg::Llvmpipe => Driver::Llvmpipe,
        DriverArg::Softpipe => Driver::Softpipe,
    };
    if a.update_golden {
        if a.filter.is_some() {
            return Err("--update-golden rewrites every golden; drop --filter".into());
        }
        let n =
            conformance::update_goldens(&cases, &a.golden, backend, jobs, |e| eprintln!("{e}"))?;
        outln!(
            "{}: {n} goldens written (Mesa llvmpipe, {})",
            a.golden.display(),
            conformance::backend_name(backend)
        );
    }
    let reference = if a.golden_only {
        Reference::Golden(a.golden.clone())
    } else {
        match conformance::probe_mesa(backend, driver) {
            Ok(()) => Reference::Mesa { backend, driver },
            Err(e) => {
                eprintln!("minigl: Mesa is not available ({e}); comparing with the stored goldens");
                Reference::Golden(a.golden.clone())
            }
        }
    };
    outln!(
        "{} cases: minigl against {}",
        cases.len(),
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
    let results = conformance::run_all(&cases, &reference, jobs, |r| match &bar {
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
        let stale = conformance::stale_against_goldens(&results, &a.golden);
        if !stale.is_empty() {
            outln!(
                "warning: {} goldens differ from live Mesa llvmpipe (run `minigl conformance --update-golden`): {}",
                stale.len(),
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
