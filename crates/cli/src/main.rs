//! `minigl`: render call streams and the lecture's scenes, and check minigl against Mesa.
//! A thin front over the library crates: `minigl` (the renderer), `minigl-mesa` (Mesa)
//! and `minigl-conformance` (corpus, runner, report, bench).

mod conformance;
mod demos;
mod output;
mod render;

use clap::{CommandFactory, Parser, Subcommand};
use minigl_conformance::bench;
use std::process::ExitCode;

const ABOUT: &str = "OpenGL 1.x fixed function on a software rasterizer, checked against Mesa";

const LONG_ABOUT: &str = "OpenGL 1.x fixed function on a software rasterizer, checked against Mesa.

With no command, inside a minigl checkout (a folder holding minigl's Cargo.toml and \
conformance/cases), minigl runs `minigl demos`: it renders the lecture's demos into ./out and \
compares each with Mesa llvmpipe when Mesa is installed. Anywhere else it writes nothing and \
prints this help; run `minigl demos --out DIR` to render the demos there.";

#[derive(Parser)]
#[command(name = "minigl", version, about = ABOUT, long_about = LONG_ABOUT)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render a `.glt` call stream or a lecture `.scn` scene to an image; query results go to stdout.
    Render(render::RenderArgs),
    /// Run the conformance corpus (built in, or --cases DIR) through minigl and Mesa and compare.
    Conformance(conformance::ConformanceArgs),
    /// Write the generated streams of the conformance corpus into a folder.
    GenCorpus(conformance::GenCorpusArgs),
    /// Render the lecture's demos into a folder (default ./out), compared with Mesa when present.
    Demos(demos::DemoArgs),
    /// Time minigl against Mesa on fixed workloads; speed and error per renderer.
    Bench(bench::BenchArgs),
    /// Differential testing: random call streams through minigl and Mesa, failures shrunk.
    Diff(minigl_conformance::diff::DiffArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => default_job(),
        Some(Command::Demos(a)) => demos::run_demos(&a),
        Some(Command::Render(a)) => render::run_render(&a),
        Some(Command::Conformance(a)) => conformance::run_conformance(&a),
        Some(Command::GenCorpus(a)) => conformance::run_gen_corpus(&a),
        Some(Command::Bench(a)) => bench::run_bench(&a),
        Some(Command::Diff(a)) => minigl_conformance::diff::run_command(&a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("minigl: {e}");
            ExitCode::from(2)
        }
    }
}

/// Whether the working directory is a minigl checkout: its `Cargo.toml` names the
/// `minigl` package and it holds the corpus folder.
pub fn in_checkout() -> bool {
    let manifest = std::fs::read_to_string("Cargo.toml").unwrap_or_default();
    manifest.contains("name = \"minigl\"") && std::path::Path::new("conformance/cases").is_dir()
}

/// `minigl` with no command: the demos into `./out` inside a checkout; elsewhere the
/// help, and nothing written.
fn default_job() -> Result<ExitCode, String> {
    if in_checkout() {
        return demos::run_demos(&demos::DemoArgs::default());
    }
    let mut help = Cli::command();
    let _ = help.print_long_help();
    eprintln!(
        "\nminigl: not in a minigl checkout, so the default job (the demos into ./out) did not run; \
         `minigl demos --out DIR` renders them anywhere"
    );
    Ok(ExitCode::from(2))
}
