//! The conformance harness: every case of the corpus through minigl and through Mesa
//! (live, either backend and driver, or the stored goldens), compared under the case's
//! class, with the query lines compared line by line.
//!
//! Goldens live beside the cases: `conformance/golden/<case>.png` (the Mesa llvmpipe
//! image, top row first) and `conformance/golden/<case>.txt` (its query lines).

use crate::case::Case;
use crate::compare::{compare, Comparison};
use image::RgbaImage;
use minigl::gl::GL_COLOR_BUFFER_BIT;
use minigl::glt::{self, Arg, Stream};
use minigl_mesa::{Backend, Driver, MesaContext, MesaError, MesaOptions};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// An image and the query lines a stream produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// The colour buffer at the end of the stream, top row first.
    pub image: RgbaImage,
    /// One line per query call, as [`glt::format_query`] writes it.
    pub queries: Vec<String>,
}

/// An RGBA8 buffer in glReadPixels order (bottom row first) as a top-row-first image.
pub fn image_from_bottom_up(width: u32, height: u32, rgba: &[u8]) -> RgbaImage {
    let row = width as usize * 4;
    let mut top_down = Vec::with_capacity(row * height as usize);
    for y in (0..height as usize).rev() {
        match rgba.get(y * row..(y + 1) * row) {
            Some(r) => top_down.extend_from_slice(r),
            None => top_down.extend(std::iter::repeat_n(0, row)),
        }
    }
    RgbaImage::from_raw(width, height, top_down).unwrap_or_else(|| RgbaImage::new(width, height))
}

/// Parses a case's stream; errors name `file:line:col`.
pub fn parse_case(case: &Case) -> Result<Stream, String> {
    glt::parse(&case.text, &case.path.display().to_string()).map_err(|e| e.to_string())
}

/// Replays `stream` on a new minigl context.
pub fn render_minigl(stream: &Stream) -> Result<Rendered, String> {
    let (mut ctx, queries) = glt::replay_minigl(stream).map_err(|e| e.to_string())?;
    Ok(Rendered {
        image: ctx.to_image(),
        queries,
    })
}

/// Replays `stream` on a new Mesa context of the given backend and driver, rewritten
/// where Mesa departs from the spec ([`crate::spec_answer`]) so that the render is the
/// spec's answer.
pub fn render_mesa(
    stream: &Stream,
    backend: Backend,
    driver: Driver,
) -> Result<Rendered, MesaError> {
    if driver == Driver::Softpipe {
        if let Some(line) = softpipe_crash(stream) {
            return Err(MesaError::DriverCrash {
                driver,
                line,
                detail: SOFTPIPE_SMOOTH_CRASH.to_string(),
            });
        }
    }
    let mut ctx = MesaContext::new(MesaOptions::new(
        backend,
        driver,
        stream.width,
        stream.height,
    ))?;
    let queries = glt::replay(&crate::spec_answer::for_mesa(stream), &mut ctx);
    let rgba = ctx.read_color();
    ctx.status()?;
    Ok(Rendered {
        image: image_from_bottom_up(stream.width, stream.height, &rgba),
        queries,
    })
}

/// What Mesa 22.3's softpipe does with [`softpipe_crash`]'s draws.
const SOFTPIPE_SMOOTH_CRASH: &str = "smooth points (lines), or the polygon stipple, with one face \
drawn as points (lines) and the other filled: the draw module's anti-aliasing (stipple) stage binds \
its fragment shader for the whole batch, and softpipe crashes drawing with it (segmentation fault)";

/// The line of the first draw of `stream` on which softpipe crashes the process: a
/// polygon primitive with `GL_POINT_SMOOTH` (`GL_LINE_SMOOTH`) on, one face in
/// `GL_POINT` (`GL_LINE`) mode and the other filled, neither culled, or with
/// `GL_POLYGON_STIPPLE` on and one face filled, the other not (measured: a four-vertex
/// quad strip so drawn is enough; with both faces unfilled softpipe draws). The state is minigl's, the calls run
/// on a small minigl context alongside; display lists are followed as minigl runs them.
pub fn softpipe_crash(stream: &Stream) -> Option<usize> {
    use minigl::gl::*;
    if !stream.calls.iter().any(|c| c.func.name == "glEnable") {
        return None;
    }
    let mut ctx = minigl::Context::new(1, 1).ok()?;
    for c in &stream.calls {
        let name = c.func.name;
        let polygons = match name {
            "glBegin" => {
                matches!(c.args.first(), Some(Arg::Int(m)) if *m >= i64::from(GL_TRIANGLES))
            }
            _ => name.starts_with("glRect") || name == "glCallList" || name == "glCallLists",
        };
        if polygons && !ctx.inside_begin_end_state() {
            let st = ctx.state();
            let culled = |face: u32| {
                st.cull_enabled && (st.cull_mode == face || st.cull_mode == GL_FRONT_AND_BACK)
            };
            let modes: Vec<u32> = [(0, GL_FRONT), (1, GL_BACK)]
                .iter()
                .filter(|(_, f)| !culled(*f))
                .map(|(i, _)| st.polygon_mode[*i])
                .collect();
            let mixed = |m: u32| modes.contains(&m) && modes.contains(&GL_FILL);
            let unfilled_and_filled = mixed(GL_POINT) || mixed(GL_LINE);
            if (st.point_smooth && mixed(GL_POINT))
                || (st.line_smooth && mixed(GL_LINE))
                || (st.stipple.polygon_enabled && unfilled_and_filled)
            {
                return Some(c.line);
            }
        }
        glt::replay_call(c, &mut ctx);
    }
    None
}

/// The stream's background, deciding coverage: the clear colour in effect at its first
/// `glClear` of the colour buffer, as 8-bit values; transparent black when it never
/// clears (the framebuffer's initial contents).
pub fn background(stream: &Stream) -> [u8; 4] {
    let mut clear = [0.0f64; 4];
    for call in &stream.calls {
        match call.func.name {
            "glClearColor" => {
                for (c, a) in clear.iter_mut().zip(&call.args) {
                    *c = match a {
                        Arg::Float(v) => *v,
                        Arg::Int(v) => *v as f64,
                        _ => 0.0,
                    };
                }
            }
            "glClear" => {
                if let Some(Arg::Int(mask)) = call.args.first() {
                    if *mask as u32 & GL_COLOR_BUFFER_BIT != 0 {
                        return clear.map(|c| (c.clamp(0.0, 1.0) as f32 * 255.0).round() as u8);
                    }
                }
            }
            _ => {}
        }
    }
    [0; 4]
}

/// A query line that differs (or is missing on one side).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QueryDiff {
    /// Index of the line among the query lines.
    pub index: usize,
    /// minigl's line.
    pub ours: Option<String>,
    /// The reference's line.
    pub reference: Option<String>,
}

/// Compares query lines one by one.
pub fn compare_queries(ours: &[String], reference: &[String]) -> Vec<QueryDiff> {
    (0..ours.len().max(reference.len()))
        .filter_map(|i| {
            let (a, b) = (ours.get(i), reference.get(i));
            let agree = match (a, b) {
                (Some(a), Some(b)) => minigl::glt::queries_agree(a, b),
                _ => false,
            };
            (!agree).then(|| QueryDiff {
                index: i,
                ours: a.cloned(),
                reference: b.cloned(),
            })
        })
        .collect()
}

/// Where the stored goldens are read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Goldens {
    /// The goldens built into the library ([`crate::embedded`]).
    BuiltIn,
    /// The goldens in this folder (`<case>.png`, `<case>.txt`).
    Dir(PathBuf),
}

impl Goldens {
    /// `the built-in goldens` or the folder.
    pub fn describe(&self) -> String {
        match self {
            Goldens::BuiltIn => "the built-in goldens".to_string(),
            Goldens::Dir(d) => d.display().to_string(),
        }
    }
}

/// What minigl is compared with.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Reference {
    /// The stored goldens.
    Golden(Goldens),
    /// Mesa, live.
    Mesa {
        /// EGL or OSMesa.
        backend: Backend,
        /// llvmpipe or softpipe.
        driver: Driver,
    },
}

impl Reference {
    /// A short description: `goldens`, `Mesa llvmpipe (EGL)`.
    pub fn describe(&self) -> String {
        match self {
            Reference::Golden(g) => {
                format!("the stored goldens of Mesa llvmpipe ({})", g.describe())
            }
            Reference::Mesa { backend, driver } => {
                format!("Mesa {} ({})", driver.name(), backend_name(*backend))
            }
        }
    }
}

/// `EGL` or `OSMesa`.
pub fn backend_name(b: Backend) -> &'static str {
    match b {
        Backend::Egl => "EGL",
        Backend::OsMesa => "OSMesa",
    }
}

/// The golden files of the case `name`: (`.png`, `.txt`).
pub fn golden_paths(golden_dir: &Path, name: &str) -> (PathBuf, PathBuf) {
    let base = golden_dir.join(name);
    (base.with_extension("png"), base.with_extension("txt"))
}

/// Reads the golden image and query lines of `name`.
pub fn read_golden(goldens: &Goldens, name: &str) -> Result<Rendered, String> {
    let hint = "(run `minigl conformance --update-golden`)";
    let (png_bytes, txt_bytes, png_name, txt_name) = match goldens {
        Goldens::BuiltIn => {
            let png = format!("{name}.png");
            let txt = format!("{name}.txt");
            let missing = |f: &str| {
                format!(
                    "{}/{f}: no such built-in golden {hint}",
                    crate::embedded::GOLDEN_FOLDER
                )
            };
            (
                crate::embedded::golden_file(&png)
                    .ok_or_else(|| missing(&png))?
                    .to_vec(),
                crate::embedded::golden_file(&txt)
                    .ok_or_else(|| missing(&txt))?
                    .to_vec(),
                png,
                txt,
            )
        }
        Goldens::Dir(dir) => {
            let (png, txt) = golden_paths(dir, name);
            let read =
                |p: &Path| std::fs::read(p).map_err(|e| format!("{}: {e} {hint}", p.display()));
            (
                read(&png)?,
                read(&txt)?,
                png.display().to_string(),
                txt.display().to_string(),
            )
        }
    };
    let image = image::load_from_memory_with_format(&png_bytes, image::ImageFormat::Png)
        .map_err(|e| format!("{png_name}: {e} {hint}"))?
        .to_rgba8();
    let text = String::from_utf8(txt_bytes).map_err(|e| format!("{txt_name}: {e}"))?;
    Ok(Rendered {
        image,
        queries: text.lines().map(str::to_string).collect(),
    })
}

/// Writes the golden image and query lines of `name`.
pub fn write_golden(golden_dir: &Path, name: &str, r: &Rendered) -> Result<(), String> {
    let (png, txt) = golden_paths(golden_dir, name);
    if let Some(dir) = png.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    r.image
        .save(&png)
        .map_err(|e| format!("{}: {e}", png.display()))?;
    let mut text = r.queries.join("\n");
    if !text.is_empty() {
        text.push('\n');
    }
    std::fs::write(&txt, text).map_err(|e| format!("{}: {e}", txt.display()))
}

/// Golden files below `golden_dir` that belong to no case.
pub fn stale_goldens(golden_dir: &Path, cases: &[Case]) -> Vec<PathBuf> {
    let mut files = crate::case::files_below(golden_dir, &["png", "txt"]).unwrap_or_default();
    let wanted: std::collections::HashSet<PathBuf> = cases
        .iter()
        .flat_map(|c| {
            let (a, b) = golden_paths(golden_dir, &c.name);
            [a, b]
        })
        .collect();
    files.retain(|f| !wanted.contains(f));
    files
}

/// The result of one case.
#[derive(Clone, Debug)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// The stream's background colour (coverage is "differs from it").
    pub background: [u8; 4],
    /// minigl's image and queries, when it ran.
    pub ours: Option<Rendered>,
    /// The reference's image and queries, when they were had.
    pub reference: Option<Rendered>,
    /// The image comparison, when both images exist.
    pub comparison: Option<Comparison>,
    /// Query lines that differ.
    pub query_diffs: Vec<QueryDiff>,
    /// What stopped the case (a parse error, an unmodelled call, Mesa failing, a missing golden).
    pub error: Option<String>,
}

impl CaseResult {
    /// True when the images agree under the class and the query lines are identical.
    pub fn passed(&self) -> bool {
        self.error.is_none()
            && self.query_diffs.is_empty()
            && self.comparison.as_ref().is_some_and(Comparison::passed)
    }

    /// One line: why the case failed (empty when it passed).
    pub fn failure_summary(&self) -> String {
        let mut parts = Vec::new();
        if let Some(e) = &self.error {
            parts.push(e.clone());
        }
        if let Some(c) = &self.comparison {
            parts.extend(c.failures.iter().cloned());
        }
        if !self.query_diffs.is_empty() {
            parts.push(format!("{} query lines differ", self.query_diffs.len()));
        }
        parts.join("; ")
    }
}

/// Gets the reference rendering of a parsed case.
pub fn reference_for(
    reference: &Reference,
    case: &Case,
    stream: &Stream,
) -> Result<Rendered, String> {
    match reference {
        Reference::Golden(goldens) => read_golden(goldens, &case.name),
        Reference::Mesa { backend, driver } => {
            render_mesa(stream, *backend, *driver).map_err(|e| format!("Mesa: {e}"))
        }
    }
}

/// Runs one case against `reference`.
pub fn run_case(case: &Case, reference: &Reference) -> CaseResult {
    let mut r = CaseResult {
        case: case.clone(),
        background: [0; 4],
        ours: None,
        reference: None,
        comparison: None,
        query_diffs: Vec::new(),
        error: None,
    };
    let stream = match parse_case(case) {
        Ok(s) => s,
        Err(e) => {
            r.error = Some(e);
            return r;
        }
    };
    r.background = background(&stream);
    let mut errors = Vec::new();
    match render_minigl(&stream) {
        Ok(x) => r.ours = Some(x),
        Err(e) => errors.push(format!("minigl: {e}")),
    }
    match reference_for(reference, case, &stream) {
        Ok(x) => r.reference = Some(x),
        Err(e) => errors.push(e),
    }
    if let (Some(a), Some(b)) = (&r.ours, &r.reference) {
        r.comparison = Some(compare(case.class, &a.image, &b.image, r.background));
        r.query_diffs = compare_queries(&a.queries, &b.queries);
    }
    if !errors.is_empty() {
        r.error = Some(errors.join("; "));
    }
    r
}

/// Runs `f` over `items` on `jobs` threads (each thread keeps to itself, as Mesa contexts
/// must), calling `done` after each item; results come back in the order of `items`.
pub fn par_map<T: Sync, R: Send>(
    items: &[T],
    jobs: usize,
    f: impl Fn(&T) -> R + Sync,
    done: impl Fn(&R) + Sync,
) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<R>>> = Mutex::new((0..items.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..jobs.max(1).min(items.len().max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(item) = items.get(i) else {
                    break;
                };
                let r = f(item);
                done(&r);
                if let Ok(mut slots) = slots.lock() {
                    slots[i] = Some(r);
                }
            });
        }
    });
    slots
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .flatten()
        .collect()
}

/// The number of worker threads to use: the machine's parallelism.
pub fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Runs every case against `reference` on `jobs` threads; `done` sees each result as it
/// finishes.
pub fn run_all(
    cases: &[Case],
    reference: &Reference,
    jobs: usize,
    done: impl Fn(&CaseResult) + Sync,
) -> Vec<CaseResult> {
    par_map(cases, jobs, |c| run_case(c, reference), done)
}

/// Renders every case on Mesa llvmpipe with `backend` and writes the goldens; removes
/// golden files of cases that no longer exist. Returns the number of cases written.
pub fn update_goldens(
    cases: &[Case],
    golden_dir: &Path,
    backend: Backend,
    jobs: usize,
    done: impl Fn(&str) + Sync,
) -> Result<usize, String> {
    let results = par_map(
        cases,
        jobs,
        |case| -> Result<(), String> {
            let stream = parse_case(case)?;
            let r = render_mesa(&stream, backend, Driver::Llvmpipe)
                .map_err(|e| format!("{}: Mesa: {e}", case.name))?;
            write_golden(golden_dir, &case.name, &r)
        },
        |r| {
            if let Err(e) = r {
                done(e);
            }
        },
    );
    let errors: Vec<String> = results.into_iter().filter_map(Result::err).collect();
    if !errors.is_empty() {
        return Err(errors.join("\n"));
    }
    for stale in stale_goldens(golden_dir, cases) {
        std::fs::remove_file(&stale).map_err(|e| format!("{}: {e}", stale.display()))?;
    }
    Ok(cases.len())
}

/// Checks that a Mesa context of this backend and driver can be created.
pub fn probe_mesa(backend: Backend, driver: Driver) -> Result<(), String> {
    MesaContext::new(MesaOptions::new(backend, driver, 1, 1))
        .map(drop)
        .map_err(|e| e.to_string())
}

/// For tests that need live Mesa: true when it can be loaded; false (the test skips,
/// saying why) when it cannot, unless `CI=true`, where that is a failure.
pub fn mesa_available_or_skip(backend: Backend, driver: Driver) -> bool {
    match probe_mesa(backend, driver) {
        Ok(()) => true,
        Err(e) => {
            assert!(
                std::env::var("CI").as_deref() != Ok("true"),
                "CI=true and Mesa cannot be loaded: {e}"
            );
            eprintln!("skipping: Mesa is not available: {e}");
            false
        }
    }
}

/// Cases whose live reference (Mesa llvmpipe) differs from the stored golden, or has none.
pub fn stale_against_goldens(results: &[CaseResult], goldens: &Goldens) -> Vec<String> {
    results
        .iter()
        .filter(|r| match &r.reference {
            Some(live) => read_golden(goldens, &r.case.name).map_or(true, |g| &g != live),
            None => false,
        })
        .map(|r| r.case.name.clone())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn softpipe_crash_finds_smoothing_with_a_filled_and_an_unfilled_face() {
        let quad = "glBegin GL_QUAD_STRIP\nglVertex2f 0 0\nglVertex2f 1 0\nglVertex2f 0 1\nglVertex2f 1 1\nglEnd\n";
        let at = |prefix: &str| {
            let text = format!("{prefix}{quad}");
            softpipe_crash(&glt::parse(&text, "t").unwrap())
        };
        assert_eq!(
            at("glPolygonMode GL_FRONT GL_POINT\nglEnable GL_POINT_SMOOTH\n"),
            Some(3)
        );
        assert_eq!(
            at("glPolygonMode GL_BACK GL_LINE\nglEnable GL_LINE_SMOOTH\n"),
            Some(3)
        );
        // Both faces unfilled, the filled face culled, or the other smoothing: no crash.
        assert_eq!(
            at("glPolygonMode GL_FRONT_AND_BACK GL_POINT\nglEnable GL_POINT_SMOOTH\n"),
            None
        );
        assert_eq!(
            at("glPolygonMode GL_FRONT GL_POINT\nglEnable GL_POINT_SMOOTH\nglEnable GL_CULL_FACE\n"),
            None
        );
        assert_eq!(
            at("glPolygonMode GL_FRONT GL_POINT\nglEnable GL_LINE_SMOOTH\n"),
            None
        );
        assert_eq!(
            at("glPolygonMode GL_BACK GL_LINE\nglEnable GL_POLYGON_STIPPLE\n"),
            Some(3)
        );
        assert_eq!(
            at("glPolygonMode GL_FRONT_AND_BACK GL_LINE\nglEnable GL_POLYGON_STIPPLE\n"),
            None
        );
    }

    #[test]
    fn bottom_up_buffers_flip() {
        // 1×2: bottom pixel red, top pixel blue.
        let img = image_from_bottom_up(1, 2, &[255, 0, 0, 255, 0, 0, 255, 255]);
        assert_eq!(img.get_pixel(0, 0).0, [0, 0, 255, 255]);
        assert_eq!(img.get_pixel(0, 1).0, [255, 0, 0, 255]);
    }

    #[test]
    fn background_is_the_first_colour_clear() {
        let s = glt::parse(
            "glClearColor 0.2 0.4 2 -1\nglClear GL_DEPTH_BUFFER_BIT\nglClear GL_COLOR_BUFFER_BIT\nglClearColor 1 1 1 1\nglClear GL_COLOR_BUFFER_BIT\n",
            "t.glt",
        )
        .unwrap();
        assert_eq!(background(&s), [51, 102, 255, 0]);
        let s = glt::parse("glFlush\n", "t.glt").unwrap();
        assert_eq!(background(&s), [0, 0, 0, 0]);
    }

    #[test]
    fn query_lines_compare_one_by_one() {
        let a = vec![
            "1: glGetError -> GL_NO_ERROR".to_string(),
            "2: x".to_string(),
        ];
        let b = vec![
            "1: glGetError -> GL_NO_ERROR".to_string(),
            "2: y".to_string(),
            "3: z".to_string(),
        ];
        let d = compare_queries(&a, &b);
        assert_eq!(d.len(), 2);
        assert_eq!(d[0].index, 1);
        assert_eq!(d[1].ours, None);
        assert!(compare_queries(&a, &a).is_empty());
    }

    #[test]
    fn par_map_keeps_order() {
        let items: Vec<u32> = (0..50).collect();
        let out = par_map(&items, 3, |x| x * 2, |_| {});
        assert_eq!(out, items.iter().map(|x| x * 2).collect::<Vec<_>>());
    }
}
