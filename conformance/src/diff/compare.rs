//! Rendering one stream through minigl and live Mesa, and comparing by class.

use crate::compare::{compare, Class};
use crate::run::{image_from_bottom_up, Rendered};
use image::RgbaImage;
use minigl::glt;
use minigl_mesa::{Backend, Driver, MesaContext, MesaOptions};

/// What one comparison found.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Whether minigl agrees with Mesa under the class.
    pub passed: bool,
    /// Why not (class failures, query lines that differ), empty when it passed.
    pub why: Vec<String>,
    /// Differing pixels (0 when identical).
    pub differing: usize,
    /// Largest per-pixel |Δ|.
    pub max_delta: u8,
    /// Whether query results differ.
    pub queries_differ: bool,
    /// minigl's render.
    pub ours: Rendered,
    /// Mesa's render.
    pub mesa: Rendered,
}

/// The class a stream is compared under for `driver`, and why (module documentation of
/// `crate::compare`): against llvmpipe every stream is EXACT; softpipe, the second
/// opinion, differs by design (4 subpixel bits, the opposite tie rule, truncated depth,
/// quads always split p1-p3, its own line rasterizer) and is compared LOOSE.
pub fn class_for(driver: Driver) -> Class {
    match driver {
        Driver::Llvmpipe => Class::Exact,
        Driver::Softpipe => Class::Loose,
    }
}

/// Renders `text` on minigl.
pub fn render_minigl(stream: &glt::Stream) -> Result<Rendered, String> {
    crate::run::render_minigl(stream)
}

/// Renders `text` on Mesa `driver` through `backend`.
pub fn render_mesa(
    stream: &glt::Stream,
    backend: Backend,
    driver: Driver,
) -> Result<Rendered, String> {
    let mut ctx = MesaContext::new(MesaOptions::new(
        backend,
        driver,
        stream.width,
        stream.height,
    ))
    .map_err(|e| format!("Mesa: {e}"))?;
    let queries = glt::replay(stream, &mut ctx);
    let rgba = ctx.read_color();
    ctx.status().map_err(|e| format!("Mesa: {e}"))?;
    Ok(Rendered {
        image: image_from_bottom_up(stream.width, stream.height, &rgba),
        queries,
    })
}

/// Background for coverage: the clear colour of the stream's first colour clear.
fn background(stream: &glt::Stream) -> [u8; 4] {
    crate::run::background(stream)
}

/// Renders `text` through minigl and Mesa and compares under `class`.
pub fn run(text: &str, class: Class, backend: Backend, driver: Driver) -> Result<Outcome, String> {
    let stream = glt::parse(text, "generated").map_err(|e| e.to_string())?;
    let ours = render_minigl(&stream)?;
    let mesa = render_mesa(&stream, backend, driver)?;
    Ok(judge(&stream, class, ours, mesa))
}

/// Compares two renders of `stream` under `class`: images, and query lines exactly.
pub fn judge(stream: &glt::Stream, class: Class, ours: Rendered, mesa: Rendered) -> Outcome {
    let c = compare(class, &ours.image, &mesa.image, background(stream));
    let mut why = c.failures.clone();
    if ours.queries != mesa.queries {
        let n = ours
            .queries
            .iter()
            .zip(&mesa.queries)
            .filter(|(a, b)| a != b)
            .count()
            + ours.queries.len().abs_diff(mesa.queries.len());
        why.push(format!("{n} query results differ"));
    }
    Outcome {
        passed: why.is_empty(),
        why,
        differing: c.metrics.differing,
        max_delta: c.metrics.max_delta,
        queries_differ: ours.queries != mesa.queries,
        ours,
        mesa,
    }
}

impl Outcome {
    /// The kind of failure, which shrinking keeps: rounding (|Δ| up to 2), a colour
    /// difference (up to 32), a large one (coverage, wrong colour), or queries alone.
    pub fn kind(&self) -> u8 {
        match self.max_delta {
            0 if self.queries_differ => 4,
            0 => 0,
            1..=2 => 1,
            3..=32 => 2,
            _ => 3,
        }
    }
}

/// The first `n` differing pixels as `(x, y): minigl vs Mesa` (y counted from the top).
pub fn differing_pixels(a: &RgbaImage, b: &RgbaImage, n: usize) -> Vec<String> {
    a.enumerate_pixels()
        .filter(|(x, y, p)| b.get_pixel(*x, *y) != *p)
        .take(n)
        .map(|(x, y, p)| format!("({x}, {y}): {:?} vs {:?}", p.0, b.get_pixel(x, y).0))
        .collect()
}
