//! The generator of the conformance corpus (`minigl gen-corpus`): every stream under
//! `conformance/cases/` except the hand-written cases ([`HAND_WRITTEN`]) is
//! written by this module,
//! deterministically from a seed, so the committed files can be checked to be current.
//!
//! Each area is a module returning its [`GenCase`]s; [`generate`] collects them all.

use crate::compare::Class;
use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod arrays;
mod classic;
mod extreme;
mod glu;
mod glut;
mod lecture;
mod lighting;
mod lists;
mod long;
mod primitives;
mod programs;
mod raster;
mod state;

/// The seed the committed corpus is generated with.
pub const DEFAULT_SEED: u64 = 1;

/// Cases (paths below `conformance/cases/` without `.glt`) written by hand, not generated:
/// `diff/` holds the streams `minigl diff` found and shrank, kept once the difference
/// was resolved.
pub const HAND_WRITTEN: &[&str] = &[
    "diff/one-minus-dst-color-mul-norm",
    "diff/attenuation-zero-shininess-color-material",
    "diff/local-viewer-zero-power-zero",
    "diff/point-attenuation-color-material-specular",
    "diff/spot-exponent-llvmpipe-pow",
    "diff/spot-fan-zero-shininess",
    "diff/spot-zero-shininess-specular",
    "diff/quads-color3ub-widens-format",
    "diff/quads-flat-colour-before-begin",
    "diff/point-snapped-to-subpixel",
    "diff/point-mode-frustum-snapped",
    "diff/zero-area-quad-back-points",
    "diff/back-material-inside-begin-twoside",
    "diff/back-material-after-end-twoside",
    "diff/quads-merged-draw-pipeline-split",
    "diff/line-loop-cut-twice",
    "diff/clip-right-plane-first",
    "diff/clipper-vertices-unfused",
    "diff/clip-plane-loaded-projection",
    "diff/specular-nan-clamps-to-one",
    "diff/attenuation-distance-sqrt",
    "diff/normal-transform-dp3-order",
    "diff/normalize-dp3-order",
    "diff/clip-plane-by-mesa-inverse",
    "diff/normal-matrix-of-a-rotation",
    "diff/line-loop-cut-one-stipple",
    "diff/line-loop-two-vertices-cut",
    "diff/clip-line-parametric",
    "diff/spot-direction-normalized-twice",
    "diff/lighting-rotation-three-lights",
    "diff/lighting-object-space",
    "diff/line-secondary-color-per-fragment",
    "diff/unfilled-secondary-color-unclamped-sum",
    "diff/polygon-after-loop-format",
    "diff/rect-zero-shininess-attenuated",
];

/// One generated stream.
#[derive(Clone, Debug, PartialEq)]
pub struct GenCase {
    /// Path below `conformance/cases/` without `.glt`, `/`-separated (`depth/func-less`).
    pub name: String,
    /// The comparison class written in the header.
    pub class: Class,
    /// The complete `.glt` text.
    pub text: String,
}

/// Spec reasons for LOOSE cases (a case that is neither EXACT nor SHADED names one).
pub mod reasons {
    /// Lines.
    pub const LINES: &str = "GL 1.5 section 3.4.1 allows line rasterization to depart from the \
        diamond-exit rule by one pixel in x or y per fragment";
    /// Polygons drawn as their edges.
    pub const POLYGON_LINE: &str = "GL 1.5 section 3.5.4: polygon mode LINE draws the edges as \
        line segments, rasterized by section 3.4.1, which allows a one-pixel departure";
    /// Points.
    pub const POINTS: &str = "GL 1.5 section 3.3: a point's fragment is chosen from its window \
        coordinates, whose precision section 2.11 leaves to the implementation; a point on a \
        pixel edge may fall on either side";
    /// Polygons drawn as their vertices.
    pub const POLYGON_POINT: &str = "GL 1.5 section 3.5.4: polygon mode POINT draws the vertices \
        as points (section 3.3), whose window-coordinate precision is implementation-defined";
}

/// Builds one stream line by line.
pub(crate) struct Builder {
    name: String,
    class: Class,
    width: u32,
    height: u32,
    header: String,
    body: String,
}

impl Builder {
    /// A stream `name` of `width`×`height` compared under `class`.
    pub fn new(name: &str, class: Class, about: &str, width: u32, height: u32) -> Builder {
        let mut header = String::new();
        let _ = writeln!(header, "# class: {class}");
        let _ = writeln!(header, "# about: {about}");
        Builder {
            name: name.to_string(),
            class,
            width,
            height,
            header,
            body: String::new(),
        }
    }

    /// Changes the comparison class.
    pub fn class(mut self, class: Class) -> Builder {
        let old = format!("# class: {}\n", self.class);
        self.header = self
            .header
            .replacen(&old, &format!("# class: {class}\n"), 1);
        self.class = class;
        self
    }

    /// Makes the case SHADED (its `about` names the cause).
    pub fn shaded(self) -> Builder {
        self.class(Class::Shaded)
    }

    /// Records why the case is not EXACT or SHADED (a spec section).
    pub fn reason(mut self, why: &str) -> Builder {
        let _ = writeln!(self.header, "# reason: {why}");
        self
    }

    /// Appends one line (a call, written `glName arg arg ...`).
    pub fn l(&mut self, line: impl AsRef<str>) -> &mut Builder {
        self.body.push_str(line.as_ref());
        self.body.push('\n');
        self
    }

    /// Appends a comment line.
    pub fn note(&mut self, text: &str) -> &mut Builder {
        self.l(format!("# {text}"))
    }

    /// The framebuffer width.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// The framebuffer height.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// `glClearColor` + `glClear(COLOR | DEPTH)`.
    pub fn clear(&mut self, c: [f32; 4]) -> &mut Builder {
        self.l(format!(
            "glClearColor {} {} {} {}",
            f(c[0]),
            f(c[1]),
            f(c[2]),
            f(c[3])
        ));
        self.l("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT")
    }

    /// Projection `glOrtho(l, r, b, t, n, f)` and an identity modelview.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, fa: f64) -> &mut Builder {
        self.l("glMatrixMode GL_PROJECTION");
        self.l("glLoadIdentity");
        self.l(format!(
            "glOrtho {} {} {} {} {} {}",
            d(l),
            d(r),
            d(b),
            d(t),
            d(n),
            d(fa)
        ));
        self.l("glMatrixMode GL_MODELVIEW");
        self.l("glLoadIdentity")
    }

    /// Window coordinates: one unit a pixel, origin bottom left, z in [-1, 1].
    pub fn pixel_ortho(&mut self) -> &mut Builder {
        let (w, h) = (f64::from(self.width), f64::from(self.height));
        self.ortho(0.0, w, 0.0, h, -1.0, 1.0)
    }

    /// `glColor3f`.
    pub fn color3(&mut self, c: [f32; 3]) -> &mut Builder {
        self.l(format!("glColor3f {} {} {}", f(c[0]), f(c[1]), f(c[2])))
    }

    /// `glColor4f`.
    pub fn color4(&mut self, c: [f32; 4]) -> &mut Builder {
        self.l(format!(
            "glColor4f {} {} {} {}",
            f(c[0]),
            f(c[1]),
            f(c[2]),
            f(c[3])
        ))
    }

    /// `glNormal3f`.
    pub fn normal(&mut self, n: [f32; 3]) -> &mut Builder {
        self.l(format!("glNormal3f {} {} {}", f(n[0]), f(n[1]), f(n[2])))
    }

    /// `glVertex2f`.
    pub fn v2(&mut self, x: f32, y: f32) -> &mut Builder {
        self.l(format!("glVertex2f {} {}", f(x), f(y)))
    }

    /// `glVertex3f`.
    pub fn v3(&mut self, p: [f32; 3]) -> &mut Builder {
        self.l(format!("glVertex3f {} {} {}", f(p[0]), f(p[1]), f(p[2])))
    }

    /// A flat-coloured axis-aligned rectangle as one GL_QUADS quad (CCW) at depth `z`.
    pub fn rect(
        &mut self,
        x0: f32,
        y0: f32,
        x1: f32,
        y1: f32,
        z: f32,
        c: [f32; 4],
    ) -> &mut Builder {
        self.color4(c);
        self.l("glBegin GL_QUADS");
        self.v3([x0, y0, z])
            .v3([x1, y0, z])
            .v3([x1, y1, z])
            .v3([x0, y1, z]);
        self.l("glEnd")
    }

    /// `glGetError`, the usual way to close a group of calls in an error stream.
    pub fn get_error(&mut self) -> &mut Builder {
        self.l("glGetError")
    }

    /// The finished case.
    pub fn finish(self) -> GenCase {
        let mut text = self.header;
        let _ = writeln!(text, "@size {} {}", self.width, self.height);
        text.push_str(&self.body);
        GenCase {
            name: self.name,
            class: self.class,
            text,
        }
    }
}

/// A `GLfloat` as the shortest decimal that reads back as the same `f32`.
pub(crate) fn f(x: f32) -> String {
    format!("{x}")
}

/// A `GLdouble` as the shortest decimal that reads back as the same `f64`.
pub(crate) fn d(x: f64) -> String {
    format!("{x}")
}

/// A small deterministic generator (SplitMix64), so the corpus does not depend on a
/// random-number crate's algorithm choices.
#[derive(Clone, Debug)]
pub(crate) struct Rng(u64);

impl Rng {
    /// A generator for the stream `name` under the corpus seed.
    pub fn new(seed: u64, name: &str) -> Rng {
        // FNV-1a of the name, mixed with the seed.
        let mut h = 0xcbf2_9ce4_8422_2325u64;
        for b in name.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        Rng(h ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// An integer in `lo..hi` (hi > lo).
    pub fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next_u64() % (hi - lo) as u64) as i64
    }

    /// A float in `[lo, hi)`, quantised to 1/4096 so it prints briefly.
    pub fn float(&mut self, lo: f32, hi: f32) -> f32 {
        let t = (self.next_u64() % 4096) as f32 / 4096.0;
        lo + (hi - lo) * t
    }
}

/// Distinct saturated colours whose 8-bit values are exact (multiples of 0.2 and 1).
pub(crate) const PALETTE: [[f32; 3]; 12] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.6, 0.2],
    [0.4, 0.2, 1.0],
    [0.2, 0.8, 0.4],
    [0.8, 0.4, 0.6],
    [0.6, 0.6, 0.2],
    [1.0, 1.0, 1.0],
];

/// An opaque RGBA colour.
pub(crate) fn rgba(c: [f32; 3]) -> [f32; 4] {
    [c[0], c[1], c[2], 1.0]
}

/// The background most streams clear to (8-bit value 51).
pub(crate) const BG: [f32; 4] = [0.2, 0.2, 0.2, 1.0];

/// Every generated case of the corpus, in a stable order.
pub fn generate(seed: u64) -> Vec<GenCase> {
    let mut all = Vec::new();
    all.extend(primitives::cases());
    all.extend(raster::cases(seed));
    all.extend(lighting::cases());
    all.extend(state::cases());
    all.extend(extreme::cases());
    all.extend(lecture::cases());
    all.extend(glu::cases());
    all.extend(glut::cases());
    all.extend(arrays::cases());
    all.extend(lists::cases());
    all.extend(long::cases());
    all.extend(programs::cases());
    all.extend(classic::cases());
    all
}

/// The path of a generated case below the cases folder.
fn case_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!("{name}.glt"))
}

/// Generated-area `.glt` files below `dir` that the generator no longer writes.
fn stale(dir: &Path, cases: &[GenCase]) -> Vec<PathBuf> {
    let wanted: HashSet<PathBuf> = cases.iter().map(|c| case_path(dir, &c.name)).collect();
    let hand: HashSet<PathBuf> = HAND_WRITTEN.iter().map(|n| case_path(dir, n)).collect();
    let mut files = crate::case::files_below(dir, &["glt"]).unwrap_or_default();
    files.retain(|p| {
        let in_area = p.strip_prefix(dir).unwrap_or(p).components().count() > 1;
        in_area && !hand.contains(p) && !wanted.contains(p)
    });
    files
}

/// Writes every generated case below `dir` (files whose text is unchanged are left
/// alone) and removes generated-area streams it no longer makes. Returns
/// (cases, files written, files removed).
pub fn write_corpus(dir: &Path, seed: u64) -> Result<(usize, usize, usize), String> {
    let cases = generate(seed);
    let mut written = 0;
    for c in &cases {
        let path = case_path(dir, &c.name);
        if std::fs::read_to_string(&path).is_ok_and(|t| t == c.text) {
            continue;
        }
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        std::fs::write(&path, &c.text).map_err(|e| format!("{}: {e}", path.display()))?;
        written += 1;
    }
    let old = stale(dir, &cases);
    for p in &old {
        std::fs::remove_file(p).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    Ok((cases.len(), written, old.len()))
}

/// Differences between the generated corpus and the files below `dir`: one line per
/// missing, changed or stale file (empty when the committed corpus is current).
pub fn check_corpus(dir: &Path, seed: u64) -> Vec<String> {
    let cases = generate(seed);
    let mut problems = Vec::new();
    for c in &cases {
        let path = case_path(dir, &c.name);
        match std::fs::read_to_string(&path) {
            Ok(t) if t == c.text => {}
            Ok(_) => problems.push(format!("{}: differs from the generator", path.display())),
            Err(_) => problems.push(format!("{}: missing", path.display())),
        }
    }
    for p in stale(dir, &cases) {
        problems.push(format!("{}: no longer generated", p.display()));
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generation_is_deterministic_and_names_are_unique() {
        let a = generate(DEFAULT_SEED);
        let b = generate(DEFAULT_SEED);
        assert_eq!(a, b);
        let names: HashSet<_> = a.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names.len(), a.len(), "duplicate case names");
        for c in &a {
            assert!(
                !HAND_WRITTEN.contains(&c.name.as_str()),
                "{} is a hand-written case",
                c.name
            );
        }
    }

    #[test]
    fn a_different_seed_changes_the_random_cases() {
        let a = generate(DEFAULT_SEED);
        let b = generate(DEFAULT_SEED + 1);
        assert_eq!(a.len(), b.len());
        assert!(a.iter().zip(&b).any(|(x, y)| x.text != y.text));
    }

    #[test]
    fn every_case_has_a_header_and_loose_ones_a_reason() {
        for c in generate(DEFAULT_SEED) {
            let mut lines = c.text.lines();
            assert_eq!(lines.next(), Some(format!("# class: {}", c.class).as_str()));
            assert!(lines.next().is_some_and(|l| l.starts_with("# about: ")));
            if c.class == Class::Loose {
                assert!(c.text.contains("# reason: GL 1.5 section"), "{}", c.name);
            }
        }
    }

    #[test]
    fn floats_print_exactly() {
        for x in [0.1f32, 1.0 / 3.0, -0.0, 1e-7, 123.456] {
            assert_eq!(f(x).parse::<f32>().unwrap().to_bits(), x.to_bits());
        }
        assert_eq!(f(1.0), "1");
    }
}
