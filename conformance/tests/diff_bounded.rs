//! A bounded `minigl diff` run: random streams from a fixed seed through minigl and live
//! Mesa llvmpipe, each compared EXACT (the harness's spec answer where Mesa departs from
//! the spec). Skipped when Mesa cannot be loaded, unless `CI=true`.

use minigl_conformance::diff::{self, generator::SizeChoice};
use minigl_conformance::run::{default_jobs, probe_mesa};
use minigl_mesa::{Backend, Driver};

/// Streams and seed: `minigl diff --count 300 --seed 1` at 64×64.
const STREAMS: usize = 300;
const SEED: u64 = 1;

#[test]
fn random_streams_from_a_fixed_seed_match_llvmpipe_exactly() {
    if let Err(e) = probe_mesa(Backend::Egl, Driver::Llvmpipe) {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI=true and Mesa cannot be loaded: {e}"
        );
        eprintln!("skipping: Mesa is not available: {e}");
        return;
    }
    let options = diff::Options {
        count: STREAMS,
        seed: SEED,
        size: SizeChoice::Fixed(64, 64),
        driver: Driver::Llvmpipe,
        backend: Backend::Egl,
        keep: None,
        jobs: default_jobs(),
        shrink: false,
        max_kept: 0,
    };
    let tally = diff::run(&options).expect("the run completes");
    assert_eq!(tally.streams, STREAMS);
    assert_eq!(
        tally.failed,
        0,
        "{} (reproduce: minigl diff --count {STREAMS} --seed {SEED} --keep DIR)",
        tally.closing()
    );
}
