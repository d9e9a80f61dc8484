//! A bounded `minigl diff` run on softpipe, the second opinion: every stream is drawn
//! or refused with its reason, and the process survives (softpipe crashes on some
//! streams, which the harness does not give it: `run::softpipe_crash`). A test binary of
//! its own, since one process runs one Mesa driver. Skipped when Mesa cannot be loaded,
//! unless `CI=true`.

use minigl_conformance::diff::{self, generator::SizeChoice};
use minigl_conformance::run::mesa_available_or_skip;
use minigl_mesa::{Backend, Driver};

/// `minigl diff --count 300 --seed 1000 --driver softpipe`: its streams include the
/// smooth-point and polygon-stipple draws softpipe crashes on (seeds 1001 and 1079 among
/// them, measured).
const STREAMS: usize = 300;
const SEED: u64 = 1000;

#[test]
fn random_streams_run_through_on_softpipe() {
    if !mesa_available_or_skip(Backend::Egl, Driver::Softpipe) {
        return;
    }
    let options =
        diff::Options::report_only(STREAMS, SEED, SizeChoice::Fixed(64, 64), Driver::Softpipe);
    let tally = diff::run(&options).expect("the run completes");
    assert_eq!(tally.streams, STREAMS);
    // softpipe differs by design (LOOSE class); most streams still agree with it.
    let failed = tally.failed_seeds.len();
    assert!(
        failed < STREAMS / 2,
        "{}: more than half the streams differ from softpipe",
        tally.closing()
    );
}
