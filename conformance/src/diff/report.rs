//! The per-feature table and the closing line of a `minigl diff` run.

use super::features::{Feature, Features};
use std::fmt::Write as _;

/// Streams and failures per feature.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    /// Streams run.
    pub streams: usize,
    /// Streams that failed.
    pub failed: usize,
    /// Per feature (index = `Feature as usize`): streams using it, failing streams using it.
    pub per_feature: Vec<(usize, usize)>,
    /// The seeds of the failing streams, in order.
    pub failed_seeds: Vec<u64>,
}

impl Tally {
    /// An empty tally.
    pub fn new() -> Tally {
        Tally {
            per_feature: vec![(0, 0); Feature::ALL.len()],
            ..Tally::default()
        }
    }

    /// Counts one stream.
    pub fn add(&mut self, features: Features, passed: bool) {
        self.streams += 1;
        if !passed {
            self.failed += 1;
        }
        for f in features.iter() {
            let e = &mut self.per_feature[f as usize];
            e.0 += 1;
            if !passed {
                e.1 += 1;
            }
        }
    }

    /// Features used by fewer than `fraction` of the streams.
    pub fn rare(&self, fraction: f64) -> Vec<Feature> {
        Feature::ALL
            .into_iter()
            .filter(|f| (self.per_feature[*f as usize].0 as f64) < fraction * self.streams as f64)
            .collect()
    }

    /// The table: feature, streams using it (and share), failing streams using it.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:<38} {:>8} {:>7} {:>8}",
            "feature", "streams", "share", "failing"
        );
        for f in Feature::ALL {
            let (n, bad) = self.per_feature[f as usize];
            let share = if self.streams == 0 {
                0.0
            } else {
                100.0 * n as f64 / self.streams as f64
            };
            let _ = writeln!(s, "{:<38} {n:>8} {share:>6.1}% {bad:>8}", f.name());
        }
        s
    }

    /// The closing line.
    pub fn closing(&self) -> String {
        format!(
            "{} passed, {} failed",
            self.streams - self.failed,
            self.failed
        )
    }
}
