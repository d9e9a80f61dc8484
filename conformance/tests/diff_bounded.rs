//! Bounded `minigl diff` runs: random streams from fixed seeds through minigl and live
//! Mesa llvmpipe, at 64×64 and at 512×512, each compared EXACT (the harness's spec answer
//! where Mesa departs from the spec). Skipped when Mesa cannot be loaded, unless `CI=true`.

use minigl_conformance::diff::{self, generator::SizeChoice};
use minigl_conformance::run::mesa_available_or_skip;
use minigl_mesa::{Backend, Driver};

/// Streams and seed: `minigl diff --count 400 --seed 1` at 64×64.
const STREAMS: usize = 400;
const SEED: u64 = 1;

/// The streams of this run that still differ from llvmpipe: open differences, each
/// reproduced by `minigl diff --seed S --count 1 --keep DIR`. The test fails when any
/// other stream fails (a regression) and when one of these passes (then it leaves the
/// list, and its shrunk stream becomes a corpus case). Changing the generator changes
/// the streams: the list is then measured again.
const KNOWN_DIFFERENCES: &[(u64, &str)] = &[
    (160, "a flat quad strip then a smooth polygon with GL_LINE_SMOOTH on (Mesa's draw pipeline with its aaline and flatshade stages): Mesa fills part of the polygon flat"),
    (223, "two-sided lighting, glFrontFace(GL_CW): glMaterial(GL_FRONT_AND_BACK) then glMaterial(GL_FRONT) of the ambient inside glBegin, then glRectf: llvmpipe lights the back face with a wrong green and blue (its per-vertex back material again; no spec answer yet)"),
    (321, "two-sided lighting under a degenerate glScalef (z = 0), glMaterial(GL_BACK) of the ambient inside glBegin: llvmpipe lights the back faces with another colour (the per-vertex back material, as 223; no spec answer yet)"),
    (386, "GL_POLYGON_STIPPLE with back faces in GL_POINT mode: Mesa's stipple stage discards the points by the pattern (README: departures minigl diff still reports)"),
];

/// The large-window run: `minigl diff --count 200 --seed 10000 --size 512x512`, where
/// single-precision differences of one unit in the last place become visible.
const LARGE_STREAMS: usize = 200;
const LARGE_SEED: u64 = 10_000;
const LARGE_KNOWN_DIFFERENCES: &[(u64, &str)] = &[
    (10061, "GL_LINE_SMOOTH with a quad strip drawn GL_LINE in front and filled behind: Mesa's draw pipeline runs its aaline stage and its filled triangles get the anti-aliasing shader's alpha (0)"),
];

/// Runs `count` streams from `seed` at `size` and checks that exactly `known` fail.
fn run_and_check(count: usize, seed: u64, size: (u32, u32), known: &[(u64, &str)]) {
    if !mesa_available_or_skip(Backend::Egl, Driver::Llvmpipe) {
        return;
    }
    let options = diff::Options::report_only(
        count,
        seed,
        SizeChoice::Fixed(size.0, size.1),
        Driver::Llvmpipe,
    );
    let tally = diff::run(&options).expect("the run completes");
    assert_eq!(tally.streams, count);
    let known: Vec<u64> = known.iter().map(|k| k.0).collect();
    assert_eq!(
        tally.failed_seeds,
        known,
        "{}: the failing seeds differ from the known differences (reproduce: minigl diff \
         --count {count} --seed {seed} --size {}x{} --keep DIR)",
        tally.closing(),
        size.0,
        size.1
    );
}

#[test]
fn random_streams_at_512_match_llvmpipe_exactly() {
    run_and_check(
        LARGE_STREAMS,
        LARGE_SEED,
        (512, 512),
        LARGE_KNOWN_DIFFERENCES,
    );
}

#[test]
fn random_streams_from_a_fixed_seed_match_llvmpipe_exactly() {
    run_and_check(STREAMS, SEED, (64, 64), KNOWN_DIFFERENCES);
}
