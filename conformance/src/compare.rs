//! The three comparison classes of the conformance corpus, applied to a minigl image
//! and a Mesa image of the same stream.
//!
//! - `EXACT` ([`Class::Exact`]): byte-identical.
//! - `SHADED` ([`Class::Shaded`]): identical coverage, every pixel within [`SHADED_MAX_DELTA`] per
//!   channel, at most [`SHADED_MAX_AT_LIMIT`] of the covered pixels at that limit, and a
//!   mean per-pixel |Δ| of at most [`SHADED_MAX_MEAN`] over the covered pixels.
//! - `LOOSE` ([`Class::Loose`], lines and points): every pixel where the images differ has, in
//!   the other image, a fragment of the same colour (within [`LOOSE_COLOUR_DELTA`] per
//!   channel) no more than one pixel away, in both directions.
//!
//! The per-pixel |Δ| is the largest absolute difference over the four channels. A pixel
//! is *covered* when it differs from the background (the clear colour of the stream).

use image::RgbaImage;
use std::fmt;
use std::str::FromStr;

/// Largest per-channel |Δ| a SHADED case allows at any pixel.
pub const SHADED_MAX_DELTA: u8 = 2;
/// Largest fraction of covered pixels a SHADED case allows at exactly [`SHADED_MAX_DELTA`].
pub const SHADED_MAX_AT_LIMIT: f64 = 0.005;
/// Largest mean per-pixel |Δ| (over covered pixels) a SHADED case allows.
pub const SHADED_MAX_MEAN: f64 = 0.2;
/// Two fragments have "the same colour" in a LOOSE comparison when no channel differs by
/// more than this: a line's colour is interpolated along it, so the fragment one pixel
/// beside it carries the colour of a neighbouring sample, not a different colour.
pub const LOOSE_COLOUR_DELTA: u8 = 2;

/// How a case's images are compared.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Class {
    /// Byte-identical images.
    Exact,
    /// Identical coverage, small colour differences (smooth shading, lighting, blending).
    Shaded,
    /// Fragments may move by one pixel (line and point rasterization).
    Loose,
}

impl Class {
    /// Every class, strictest first.
    pub const ALL: [Class; 3] = [Class::Exact, Class::Shaded, Class::Loose];

    /// The name written in a case header (`EXACT`, `SHADED`, `LOOSE`).
    pub fn name(self) -> &'static str {
        match self {
            Class::Exact => "EXACT",
            Class::Shaded => "SHADED",
            Class::Loose => "LOOSE",
        }
    }
}

impl fmt::Display for Class {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Class {
    type Err = String;
    fn from_str(s: &str) -> Result<Class, String> {
        Class::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| format!("unknown class `{s}` (expected EXACT, SHADED or LOOSE)"))
    }
}

/// What a comparison measured.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Metrics {
    /// Pixels in the image.
    pub pixels: usize,
    /// Pixels covered (not background) in either image.
    pub covered: usize,
    /// Pixels that are not byte-identical.
    pub differing: usize,
    /// Largest per-pixel |Δ|.
    pub max_delta: u8,
    /// Mean per-pixel |Δ| over the covered pixels (0 when nothing is covered).
    pub mean_delta: f64,
    /// Pixels whose |Δ| is exactly [`SHADED_MAX_DELTA`].
    pub at_limit: usize,
    /// Pixels whose |Δ| exceeds [`SHADED_MAX_DELTA`].
    pub over_limit: usize,
    /// Pixels covered in one image and background in the other.
    pub coverage_mismatch: usize,
    /// Differing pixels without a same-colour fragment within one pixel in the other image.
    pub unmatched: usize,
}

impl fmt::Display for Metrics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "max|Δ| {} mean|Δ| {:.3} differing {} at2 {} over2 {} coverage {} unmatched {} (covered {} of {})",
            self.max_delta,
            self.mean_delta,
            self.differing,
            self.at_limit,
            self.over_limit,
            self.coverage_mismatch,
            self.unmatched,
            self.covered,
            self.pixels
        )
    }
}

/// The outcome of comparing two images under a class.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The class applied.
    pub class: Class,
    /// The measurements (all of them, whatever the class).
    pub metrics: Metrics,
    /// Why the comparison failed; empty when it passed.
    pub failures: Vec<String>,
}

impl Comparison {
    /// True when the images agree under the class.
    pub fn passed(&self) -> bool {
        self.failures.is_empty()
    }
}

fn delta(a: &[u8], b: &[u8]) -> u8 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// Measures `a` against `b` (same size) with `background` deciding coverage.
pub fn measure(a: &RgbaImage, b: &RgbaImage, background: [u8; 4]) -> Metrics {
    let mut m = Metrics {
        pixels: a.pixels().len(),
        ..Metrics::default()
    };
    let mut sum = 0u64;
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        let ca = pa.0 != background;
        let cb = pb.0 != background;
        if ca || cb {
            m.covered += 1;
        }
        if ca != cb {
            m.coverage_mismatch += 1;
        }
        let d = delta(&pa.0, &pb.0);
        if d == 0 {
            continue;
        }
        m.differing += 1;
        sum += u64::from(d);
        m.max_delta = m.max_delta.max(d);
        if d == SHADED_MAX_DELTA {
            m.at_limit += 1;
        } else if d > SHADED_MAX_DELTA {
            m.over_limit += 1;
        }
    }
    if m.covered > 0 {
        m.mean_delta = sum as f64 / m.covered as f64;
    }
    m.unmatched = unmatched(a, b);
    m
}

/// True when `img` has a pixel within one pixel of (x, y) whose colour is within
/// [`LOOSE_COLOUR_DELTA`] of `colour`.
fn has_match(img: &RgbaImage, x: u32, y: u32, colour: &[u8; 4]) -> bool {
    let (w, h) = img.dimensions();
    let xs = x.saturating_sub(1)..=(x + 1).min(w - 1);
    xs.into_iter().any(|qx| {
        (y.saturating_sub(1)..=(y + 1).min(h - 1))
            .any(|qy| delta(&img.get_pixel(qx, qy).0, colour) <= LOOSE_COLOUR_DELTA)
    })
}

/// Differing pixels of `a` and `b` whose colour in either image has no match within one
/// pixel in the other.
fn unmatched(a: &RgbaImage, b: &RgbaImage) -> usize {
    a.enumerate_pixels()
        .filter(|&(x, y, pa)| {
            let pb = b.get_pixel(x, y);
            pa != pb && !(has_match(b, x, y, &pa.0) && has_match(a, x, y, &pb.0))
        })
        .count()
}

/// Compares the minigl image `ours` with the reference `reference` under `class`.
/// `background` is the stream's clear colour (coverage is "differs from it").
pub fn compare(
    class: Class,
    ours: &RgbaImage,
    reference: &RgbaImage,
    background: [u8; 4],
) -> Comparison {
    if ours.dimensions() != reference.dimensions() {
        let (w, h) = ours.dimensions();
        let (rw, rh) = reference.dimensions();
        return Comparison {
            class,
            metrics: Metrics::default(),
            failures: vec![format!("size {w}x{h} differs from the reference {rw}x{rh}")],
        };
    }
    let m = measure(ours, reference, background);
    let mut failures = Vec::new();
    match class {
        Class::Exact => {
            if m.differing > 0 {
                failures.push(format!(
                    "{} pixels differ (max |Δ| {}), EXACT allows none",
                    m.differing, m.max_delta
                ));
            }
        }
        Class::Shaded => {
            if m.coverage_mismatch > 0 {
                failures.push(format!(
                    "coverage differs at {} pixels",
                    m.coverage_mismatch
                ));
            }
            if m.max_delta > SHADED_MAX_DELTA {
                failures.push(format!(
                    "max |Δ| {} > {SHADED_MAX_DELTA} ({} pixels over)",
                    m.max_delta, m.over_limit
                ));
            }
            let allowed = SHADED_MAX_AT_LIMIT * m.covered as f64;
            if m.at_limit as f64 > allowed {
                failures.push(format!(
                    "{} pixels at |Δ| {SHADED_MAX_DELTA}, more than {:.1}% of {} covered",
                    m.at_limit,
                    SHADED_MAX_AT_LIMIT * 100.0,
                    m.covered
                ));
            }
            if m.mean_delta > SHADED_MAX_MEAN {
                failures.push(format!("mean |Δ| {:.3} > {SHADED_MAX_MEAN}", m.mean_delta));
            }
        }
        Class::Loose => {
            if m.unmatched > 0 {
                failures.push(format!(
                    "{} differing pixels have no same-colour fragment within 1 pixel",
                    m.unmatched
                ));
            }
        }
    }
    Comparison {
        class,
        metrics: m,
        failures,
    }
}

/// An image of where `a` and `b` differ, for eyes: black where identical, grey levels
/// for the |Δ| amplified 32 times (|Δ| 1 is clearly visible), magenta where coverage
/// differs, on a dim copy of `b` so the picture stays recognisable.
pub fn difference_image(a: &RgbaImage, b: &RgbaImage, background: [u8; 4]) -> RgbaImage {
    let (w, h) = a.dimensions();
    let mut out = RgbaImage::new(w, h);
    if b.dimensions() != (w, h) {
        for p in out.pixels_mut() {
            p.0 = [255, 0, 255, 255];
        }
        return out;
    }
    for (x, y, p) in out.enumerate_pixels_mut() {
        let pa = a.get_pixel(x, y).0;
        let pb = b.get_pixel(x, y).0;
        let d = delta(&pa, &pb);
        p.0 = if (pa != background) != (pb != background) {
            [255, 0, 255, 255]
        } else if d > 0 {
            let v = (u32::from(d) * 32).min(255) as u8;
            [v.max(64), v.max(64), v, 255]
        } else {
            let dim = |c: u8| c / 5;
            [dim(pb[0]), dim(pb[1]), dim(pb[2]), 255]
        };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    const BG: [u8; 4] = [0, 0, 0, 255];

    fn canvas(w: u32, h: u32) -> RgbaImage {
        RgbaImage::from_pixel(w, h, Rgba(BG))
    }

    /// A 10×10 square of `colour` at (x0, y0) in a 32×32 image.
    fn square(x0: u32, y0: u32, colour: [u8; 4]) -> RgbaImage {
        let mut img = canvas(32, 32);
        for y in y0..y0 + 10 {
            for x in x0..x0 + 10 {
                img.put_pixel(x, y, Rgba(colour));
            }
        }
        img
    }

    #[test]
    fn class_names_round_trip() {
        for c in Class::ALL {
            assert_eq!(c.name().parse::<Class>(), Ok(c));
        }
        assert!("exact".parse::<Class>().is_err());
    }

    #[test]
    fn exact_passes_identical_and_fails_one_step() {
        let a = square(5, 5, [200, 10, 10, 255]);
        assert!(compare(Class::Exact, &a, &a.clone(), BG).passed());
        let mut b = a.clone();
        b.put_pixel(7, 7, Rgba([201, 10, 10, 255]));
        let c = compare(Class::Exact, &a, &b, BG);
        assert!(!c.passed());
        assert_eq!(c.metrics.differing, 1);
        assert_eq!(c.metrics.max_delta, 1);
    }

    #[test]
    fn size_mismatch_fails_every_class() {
        let a = canvas(8, 8);
        let b = canvas(8, 9);
        for class in Class::ALL {
            assert!(!compare(class, &a, &b, BG).passed());
        }
    }

    #[test]
    fn shaded_allows_small_deltas() {
        // 100 covered pixels; a few at Δ1 and none at Δ2.
        let a = square(5, 5, [100, 100, 100, 255]);
        let mut b = a.clone();
        for x in 5..15 {
            b.put_pixel(x, 5, Rgba([101, 99, 100, 255]));
        }
        let c = compare(Class::Shaded, &a, &b, BG);
        assert!(c.passed(), "{:?}", c.failures);
        assert_eq!(c.metrics.max_delta, 1);
        assert!((c.metrics.mean_delta - 0.1).abs() < 1e-9);
        // The same pair is not EXACT.
        assert!(!compare(Class::Exact, &a, &b, BG).passed());
    }

    #[test]
    fn shaded_fails_on_delta_three() {
        let a = square(5, 5, [100, 100, 100, 255]);
        let mut b = a.clone();
        b.put_pixel(9, 9, Rgba([100, 103, 100, 255]));
        let c = compare(Class::Shaded, &a, &b, BG);
        assert!(!c.passed());
        assert_eq!(c.metrics.over_limit, 1);
    }

    #[test]
    fn shaded_limits_pixels_at_two() {
        // 100 covered pixels: 0.5% allows none at Δ2 … but 200 covered pixels allow one.
        let a = square(5, 5, [100, 100, 100, 255]);
        let mut b = a.clone();
        b.put_pixel(9, 9, Rgba([102, 100, 100, 255]));
        let c = compare(Class::Shaded, &a, &b, BG);
        assert!(!c.passed());
        assert_eq!(c.metrics.at_limit, 1);

        let mut a2 = a.clone();
        for y in 15..25 {
            for x in 5..15 {
                a2.put_pixel(x, y, Rgba([50, 50, 50, 255]));
            }
        }
        let mut b2 = a2.clone();
        b2.put_pixel(9, 9, Rgba([102, 100, 100, 255]));
        let c2 = compare(Class::Shaded, &a2, &b2, BG);
        assert_eq!(c2.metrics.covered, 200);
        assert!(c2.passed(), "{:?}", c2.failures);
    }

    #[test]
    fn shaded_fails_on_mean() {
        // Every covered pixel off by one: mean 1.0 > 0.2 though max is 1.
        let a = square(5, 5, [100, 100, 100, 255]);
        let b = square(5, 5, [101, 100, 100, 255]);
        let c = compare(Class::Shaded, &a, &b, BG);
        assert!(!c.passed());
        assert_eq!(c.metrics.max_delta, 1);
        assert!(c.metrics.mean_delta > SHADED_MAX_MEAN);
    }

    #[test]
    fn shaded_fails_on_coverage() {
        // One pixel missing from the square, even if the colour is near the background.
        let a = square(5, 5, [1, 0, 0, 255]);
        let mut b = a.clone();
        b.put_pixel(5, 5, Rgba(BG));
        let c = compare(Class::Shaded, &a, &b, BG);
        assert_eq!(c.metrics.max_delta, 1);
        assert_eq!(c.metrics.coverage_mismatch, 1);
        assert!(!c.passed());
    }

    #[test]
    fn loose_accepts_a_line_moved_by_one_pixel() {
        let mut a = canvas(32, 32);
        let mut b = canvas(32, 32);
        for x in 2..30 {
            a.put_pixel(x, 10, Rgba([255, 255, 0, 255]));
            b.put_pixel(
                x,
                if x % 3 == 0 { 11 } else { 10 },
                Rgba([255, 255, 0, 255]),
            );
        }
        let c = compare(Class::Loose, &a, &b, BG);
        assert!(c.passed(), "{:?}", c.failures);
        assert!(c.metrics.differing > 0);
        assert!(!compare(Class::Exact, &a, &b, BG).passed());
        assert!(!compare(Class::Shaded, &a, &b, BG).passed());
    }

    #[test]
    fn loose_rejects_a_line_moved_by_two_pixels() {
        let mut a = canvas(32, 32);
        let mut b = canvas(32, 32);
        for x in 2..30 {
            a.put_pixel(x, 10, Rgba([255, 255, 0, 255]));
            b.put_pixel(x, 12, Rgba([255, 255, 0, 255]));
        }
        let c = compare(Class::Loose, &a, &b, BG);
        assert!(!c.passed());
        assert_eq!(c.metrics.unmatched, 2 * 28);
    }

    #[test]
    fn loose_rejects_a_wrong_colour_in_place() {
        let mut a = canvas(32, 32);
        let mut b = canvas(32, 32);
        for x in 2..30 {
            a.put_pixel(x, 10, Rgba([255, 255, 0, 255]));
            b.put_pixel(x, 10, Rgba([255, 255, 0, 255]));
        }
        b.put_pixel(15, 10, Rgba([0, 255, 0, 255]));
        let c = compare(Class::Loose, &a, &b, BG);
        assert!(!c.passed());
        assert_eq!(c.metrics.unmatched, 1);
    }

    #[test]
    fn loose_rejects_an_extra_point() {
        let a = canvas(16, 16);
        let mut b = canvas(16, 16);
        b.put_pixel(8, 8, Rgba([255, 255, 255, 255]));
        let c = compare(Class::Loose, &a, &b, BG);
        assert!(!c.passed());
    }

    #[test]
    fn difference_image_marks_coverage_and_amplifies() {
        let a = square(5, 5, [100, 100, 100, 255]);
        let mut b = a.clone();
        b.put_pixel(6, 6, Rgba([101, 100, 100, 255]));
        b.put_pixel(20, 20, Rgba([9, 9, 9, 255]));
        let d = difference_image(&a, &b, BG);
        assert_eq!(d.get_pixel(20, 20).0, [255, 0, 255, 255]);
        assert_eq!(d.get_pixel(6, 6).0, [64, 64, 32, 255]);
        assert_eq!(d.get_pixel(7, 7).0, [20, 20, 20, 255]);
    }
}
