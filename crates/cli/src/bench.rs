//! `minigl bench`: times minigl's pipeline against Mesa on fixed workloads and reports
//! each renderer's speed and its error against llvmpipe and against minigl's
//! double-precision reference profile.
//!
//! Workloads (the same GL calls on every renderer, generic over [`Gl`]):
//! - W1: the lecture cube (`examples/scenes/cube.scn`, Gouraud, GL lighting), 256².
//! - W2: a lit sphere of 19 800 small triangles (one directional light, specular), 512².
//! - W3: 32 full-screen lit quads one behind the other (`GL_LEQUAL`), 1024²: fill rate.
//! - W4: 200 000 tiny unlit triangles under `glOrtho`, 1024²: per-triangle cost.
//! - W5: the lecture pyramid in `phong` mode (per-pixel lighting, a minigl extension:
//!   minigl only), 256².
//! - W3u: W3's geometry unlit and without depth test ("model only what a scene requires").
//!
//! Each time is the median of several frames after one warm-up frame. Renderers:
//! minigl in each profile (threads 1, and 2 for `exact`), llvmpipe with
//! `LP_NUM_THREADS=0` (on the calling thread) and with its default threads (EGL), and
//! softpipe (OSMesa). Mesa is optional: without it only minigl rows are printed.

use crate::report::escape;
use minigl::gl::*;
use minigl::lecture::{render, Lighting, Mode, RenderOptions, Scene};
use minigl::{Context, Gl, Profile};
use minigl_mesa::{Backend, Driver, MesaContext, MesaOptions};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Arguments of `minigl bench`.
#[derive(clap::Args, Clone, Debug)]
pub struct BenchArgs {
    /// Print one JSON array instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Only these minigl profiles (default: all).
    #[arg(long, value_name = "exact|fast|reference")]
    pub profile: Vec<String>,
    /// Timed frames per renderer and workload (after one warm-up frame).
    #[arg(long, default_value_t = 5)]
    pub frames: usize,
    /// Only workloads whose name contains this text (W1 .. W5, W3u).
    #[arg(long, value_name = "TEXT")]
    pub filter: Option<String>,
    /// minigl only: do not run Mesa.
    #[arg(long)]
    pub no_mesa: bool,
    /// Skip softpipe (slow).
    #[arg(long)]
    pub no_softpipe: bool,
    /// Folder for a speed-versus-error report: `index.html` (the table and the plot),
    /// `bench.png` (ms/frame against max |Δ| vs llvmpipe) and `bench.csv`.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Internal: measure minigl's memory for one workload in this process and print
    /// `memory PEAK_BYTES FRAMEBUFFER_BYTES` (the bench runs it as a child process).
    #[arg(long, value_name = "WORKLOAD", hide = true)]
    pub memory_probe: Option<String>,
}

/// The fixed workloads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Workload {
    /// Lecture cube, 256².
    W1,
    /// Lit sphere, 512².
    W2,
    /// Full-screen lit quads, 1024².
    W3,
    /// W3 unlit, no depth test.
    W3u,
    /// Tiny triangles, 1024².
    W4,
    /// Lecture pyramid, phong, 256² (minigl only).
    W5,
}

impl Workload {
    /// Every workload, in report order.
    pub const ALL: [Workload; 6] = [
        Workload::W1,
        Workload::W2,
        Workload::W3,
        Workload::W3u,
        Workload::W4,
        Workload::W5,
    ];

    /// Short name.
    pub fn name(self) -> &'static str {
        match self {
            Workload::W1 => "W1",
            Workload::W2 => "W2",
            Workload::W3 => "W3",
            Workload::W3u => "W3u",
            Workload::W4 => "W4",
            Workload::W5 => "W5",
        }
    }

    /// Framebuffer size (square).
    pub fn size(self) -> u32 {
        match self {
            Workload::W1 | Workload::W5 => 256,
            Workload::W2 => 512,
            Workload::W3 | Workload::W3u | Workload::W4 => 1024,
        }
    }

    /// The throughput unit and how many of it one frame has.
    pub fn units(self) -> (&'static str, f64) {
        match self {
            Workload::W1 | Workload::W5 => ("Mpix/s", f64::from(self.size() * self.size())),
            Workload::W2 => ("Mtri/s", sphere(SPHERE_N, SPHERE_N).len() as f64 / 3.0),
            Workload::W3 | Workload::W3u => ("Mpix/s", 32.0 * f64::from(self.size() * self.size())),
            Workload::W4 => ("Mtri/s", W4_TRIANGLES as f64),
        }
    }

    /// Whether Mesa can draw it (W5 uses minigl's `GL_PHONG_WIN`).
    pub fn on_mesa(self) -> bool {
        self != Workload::W5
    }
}

const SPHERE_N: usize = 100;
const W4_TRIANGLES: usize = 200_000;

/// Pre-built geometry of the workloads.
pub struct Data {
    sphere: Vec<[f32; 3]>,
    tris: Vec<[f32; 7]>,
    cube: Option<Scene>,
    pyramid: Option<Scene>,
}

impl Data {
    /// Builds the geometry; the lecture scenes are read from `examples/scenes`.
    pub fn new() -> Data {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) as f32) / (1u64 << 31) as f32
        };
        let tris = (0..W4_TRIANGLES)
            .map(|_| {
                let (x, y) = (rnd() * 1018.0, rnd() * 1018.0);
                [
                    x,
                    y,
                    2.0 + rnd() * 4.0,
                    rnd() * 2.0,
                    rnd() * 2.0,
                    2.0 + rnd() * 4.0,
                    rnd() * 0.9,
                ]
            })
            .collect();
        let scenes = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenes");
        Data {
            sphere: sphere(SPHERE_N, SPHERE_N),
            tris,
            cube: Scene::load(scenes.join("cube.scn")).ok(),
            pyramid: Scene::load(scenes.join("pyramid.scn")).ok(),
        }
    }

    /// Whether the workload's inputs are present.
    pub fn has(&self, w: Workload) -> bool {
        match w {
            Workload::W1 => self.cube.is_some(),
            Workload::W5 => self.pyramid.is_some(),
            _ => true,
        }
    }
}

impl Default for Data {
    fn default() -> Data {
        Data::new()
    }
}

/// Unit-sphere triangles (positions = normals), `stacks` × `slices`.
fn sphere(slices: usize, stacks: usize) -> Vec<[f32; 3]> {
    let p = |i: usize, j: usize| {
        let th = std::f32::consts::PI * i as f32 / stacks as f32;
        let ph = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
        [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]
    };
    let mut v = vec![];
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            if i != stacks - 1 {
                v.extend([a, b, c]);
            }
            if i != 0 {
                v.extend([a, c, d]);
            }
        }
    }
    v
}

/// Draws one frame of `w` on `gl`.
pub fn draw<G: Gl>(w: Workload, data: &Data, gl: &mut G) {
    let n = w.size() as GLsizei;
    match w {
        Workload::W1 | Workload::W5 => {
            let (scene, mode) = match w {
                Workload::W1 => (&data.cube, Mode::Gouraud),
                _ => (&data.pyramid, Mode::Phong),
            };
            if let Some(scene) = scene {
                let opts = RenderOptions {
                    mode,
                    lighting: Lighting::Gl,
                    width: w.size(),
                    height: w.size(),
                    ..Default::default()
                };
                // Validated scenes from the repository; an error would only skip the frame.
                let _ = render(scene, &opts, gl);
            }
        }
        Workload::W2 => {
            gl.viewport(0, 0, n, n);
            gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            gl.enable(GL_DEPTH_TEST);
            gl.enable(GL_LIGHTING);
            gl.enable(GL_LIGHT0);
            gl.lightfv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 1.0, 0.0]);
            gl.materialfv(GL_FRONT, GL_SPECULAR, &[1.0; 4]);
            gl.materialf(GL_FRONT, GL_SHININESS, 30.0);
            gl.matrix_mode(GL_PROJECTION);
            gl.load_identity();
            gl.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
            gl.matrix_mode(GL_MODELVIEW);
            gl.load_identity();
            gl.translatef(0.0, 0.0, -3.0);
            gl.begin(GL_TRIANGLES);
            for p in &data.sphere {
                gl.normal3f(p[0], p[1], p[2]);
                gl.vertex3f(p[0], p[1], p[2]);
            }
            gl.end();
        }
        Workload::W3 | Workload::W3u => {
            let lit = w == Workload::W3;
            gl.viewport(0, 0, n, n);
            gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            if lit {
                gl.enable(GL_DEPTH_TEST);
                gl.depth_func(GL_LEQUAL);
                gl.enable(GL_LIGHTING);
                gl.enable(GL_LIGHT0);
                gl.lightfv(GL_LIGHT0, GL_POSITION, &[0.3, 0.2, 1.0, 0.0]);
            }
            gl.matrix_mode(GL_PROJECTION);
            gl.load_identity();
            gl.matrix_mode(GL_MODELVIEW);
            gl.load_identity();
            for i in 0..32 {
                let z = 0.9 - i as f32 * 0.05;
                gl.begin(GL_QUADS);
                let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
                for (k, (x, y)) in corners.into_iter().enumerate() {
                    if lit {
                        gl.normal3f(x * 0.5, y * 0.5, 1.0);
                    } else {
                        gl.color3f(0.2 + 0.2 * k as f32, 0.5, (i % 8) as f32 / 8.0);
                    }
                    gl.vertex3f(x, y, z);
                }
                gl.end();
            }
        }
        Workload::W4 => {
            gl.viewport(0, 0, n, n);
            gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            gl.enable(GL_DEPTH_TEST);
            gl.disable(GL_LIGHTING);
            gl.matrix_mode(GL_PROJECTION);
            gl.load_identity();
            gl.ortho(0.0, 1024.0, 0.0, 1024.0, -1.0, 1.0);
            gl.matrix_mode(GL_MODELVIEW);
            gl.load_identity();
            gl.begin(GL_TRIANGLES);
            for t in &data.tris {
                gl.color3f(t[6], 1.0 - t[6], 0.5);
                gl.vertex3f(t[0], t[1], t[6]);
                gl.vertex3f(t[0] + t[2], t[1] + t[3], t[6]);
                gl.vertex3f(t[0] + t[4], t[1] + t[5], t[6]);
            }
            gl.end();
        }
    }
    gl.finish();
}

/// Median milliseconds per frame of `frames` frames after one warm-up frame.
pub fn time_frames(frames: usize, mut frame: impl FnMut()) -> f64 {
    frame();
    let mut t: Vec<f64> = (0..frames.max(1))
        .map(|_| {
            let start = Instant::now();
            frame();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// Differences between two RGBA8 images of the same size.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diff {
    /// Largest channel difference.
    pub max: u8,
    /// Mean channel difference over all RGB channels.
    pub mean: f64,
    /// Pixels with a channel differing by more than 2.
    pub over2: usize,
}

/// Compares two RGBA8 images (RGB channels; alpha is not part of the picture).
pub fn diff(a: &[u8], b: &[u8]) -> Option<Diff> {
    if a.len() != b.len() || a.is_empty() {
        return None;
    }
    let mut d = Diff::default();
    let mut sum = 0u64;
    for (p, q) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let m = (0..3).map(|i| p[i].abs_diff(q[i])).max().unwrap_or(0);
        sum += (0..3).map(|i| u64::from(p[i].abs_diff(q[i]))).sum::<u64>();
        d.max = d.max.max(m);
        d.over2 += usize::from(m > 2);
    }
    d.mean = sum as f64 / (a.len() / 4 * 3) as f64;
    Some(d)
}

/// One measured renderer on one workload.
#[derive(Clone, Debug)]
pub struct Row {
    /// Workload name.
    pub workload: &'static str,
    /// `minigl`, `llvmpipe` or `softpipe`.
    pub renderer: &'static str,
    /// minigl's profile; `-` for Mesa.
    pub profile: String,
    /// minigl threads, or llvmpipe's `LP_NUM_THREADS` (0: on the calling thread);
    /// `None` for a driver's own default (llvmpipe unset, softpipe).
    pub threads: Option<usize>,
    /// Median milliseconds per frame.
    pub ms_per_frame: f64,
    /// Throughput unit and value.
    pub rate: (&'static str, f64),
    /// Against llvmpipe with `LP_NUM_THREADS=0`.
    pub vs_llvmpipe: Option<Diff>,
    /// Against minigl's reference profile.
    pub vs_reference: Option<Diff>,
    /// Time relative to llvmpipe `LP_NUM_THREADS=0`.
    pub ratio: Option<f64>,
    /// minigl's own memory for the workload, where measured (see [`memory_probe`]).
    pub memory: Option<Memory>,
}

/// `threads` as the table shows it: the count, or `def` for a driver's default.
pub fn threads_text(threads: Option<usize>) -> String {
    threads.map_or("def".to_string(), |t| t.to_string())
}

/// Memory a minigl context needs for one workload, measured in a process of its own
/// so that neither Mesa nor the other renderers count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Memory {
    /// Peak resident memory above the process's resident size just before the
    /// context was created (bytes): the buffers, the pipeline's scratch and whatever
    /// else drawing the frames touched.
    pub peak_bytes: u64,
    /// The framebuffer's own size: RGBA8 colour and 24-bit depth in 32-bit words.
    pub framebuffer_bytes: u64,
}

impl Memory {
    /// `peak_bytes` relative to the framebuffer.
    pub fn ratio(self) -> f64 {
        self.peak_bytes as f64 / self.framebuffer_bytes as f64
    }
}

/// A `/proc/self/status` field in bytes (`VmRSS`, `VmHWM`).
fn proc_status_bytes(field: &str) -> Result<u64, String> {
    let status = std::fs::read_to_string("/proc/self/status")
        .map_err(|e| format!("/proc/self/status: {e}"))?;
    status
        .lines()
        .find_map(|l| l.strip_prefix(field)?.strip_prefix(':'))
        .and_then(|v| v.trim().strip_suffix("kB")?.trim().parse::<u64>().ok())
        .map(|kb| kb * 1024)
        .ok_or_else(|| format!("/proc/self/status has no {field} in kB"))
}

/// Measures minigl's memory for `w` in this process (exact profile, one thread, two
/// frames): the peak resident size (`VmHWM`, reset through `/proc/self/clear_refs`
/// first) above the resident size before the context exists. Linux only.
pub fn memory_probe(w: Workload) -> Result<Memory, String> {
    let data = Data::new();
    std::fs::write("/proc/self/clear_refs", "5")
        .map_err(|e| format!("/proc/self/clear_refs: {e}"))?;
    let base = proc_status_bytes("VmRSS")?;
    let mut ctx = Context::new(w.size(), w.size()).map_err(|e| e.to_string())?;
    for _ in 0..2 {
        draw(w, &data, &mut ctx);
    }
    let peak = proc_status_bytes("VmHWM")?;
    drop(ctx);
    Ok(Memory {
        peak_bytes: peak.saturating_sub(base),
        framebuffer_bytes: u64::from(w.size()) * u64::from(w.size()) * 8,
    })
}

/// The memory probe's name for one long primitive ([`long_primitive_probe`]).
pub const LONG_PRIMITIVE: &str = "long-primitive";

/// Vertices of the long primitive: one `glBegin(GL_TRIANGLES)` of them.
pub const LONG_PRIMITIVE_VERTICES: u32 = 3_000_000;

/// Measures one `glBegin(GL_TRIANGLES)` of [`LONG_PRIMITIVE_VERTICES`] small triangles
/// on a 256×256 context as [`memory_probe`] measures a workload: minigl draws a long
/// primitive in the pieces Mesa's immediate-mode buffer cuts it into, so its memory
/// does not grow with the primitive.
pub fn long_primitive_probe() -> Result<Memory, String> {
    std::fs::write("/proc/self/clear_refs", "5")
        .map_err(|e| format!("/proc/self/clear_refs: {e}"))?;
    let base = proc_status_bytes("VmRSS")?;
    let size = 256;
    let mut ctx = Context::new(size, size).map_err(|e| e.to_string())?;
    ctx.begin(minigl::gl::GL_TRIANGLES);
    for i in 0..LONG_PRIMITIVE_VERTICES {
        let x = ((i / 3) % 64) as f32 / 32.0 - 1.0;
        ctx.vertex2f(
            x + [0.0, 0.03, 0.0][i as usize % 3],
            [0.0, 0.0, 0.03][i as usize % 3],
        );
    }
    ctx.end();
    let peak = proc_status_bytes("VmHWM")?;
    drop(ctx);
    Ok(Memory {
        peak_bytes: peak.saturating_sub(base),
        framebuffer_bytes: u64::from(size) * u64::from(size) * 8,
    })
}

/// The long primitive's line under the table: peak memory above the framebuffer and
/// per million vertices.
pub fn long_primitive_line(m: Memory) -> String {
    let above = m.peak_bytes.saturating_sub(m.framebuffer_bytes) as f64 / 1048576.0;
    let millions = f64::from(LONG_PRIMITIVE_VERTICES) / 1e6;
    format!(
        "one glBegin(GL_TRIANGLES) of {millions} million vertices: {:.1} MiB peak, {above:.1} MiB \
         above the framebuffer, {:.2} MiB per million vertices\n",
        m.peak_bytes as f64 / 1048576.0,
        m.peak_bytes as f64 / 1048576.0 / millions
    )
}

/// Runs [`memory_probe`] in a child process (this executable, `bench --memory-probe W`).
fn memory_in_child(w: Workload) -> Result<Memory, String> {
    memory_probe_in_child(w.name())
}

/// Runs the memory probe `name` in a child process.
fn memory_probe_in_child(name: &str) -> Result<Memory, String> {
    let exe = std::env::current_exe().map_err(|e| format!("this executable: {e}"))?;
    let out = std::process::Command::new(exe)
        .args(["bench", "--memory-probe", name])
        .output()
        .map_err(|e| format!("memory probe: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let bytes = |v: &str| {
        v.parse::<u64>()
            .map_err(|_| format!("memory probe printed {text:?}"))
    };
    let mut it = text.split_whitespace();
    match (it.next(), it.next(), it.next()) {
        (Some("memory"), Some(peak), Some(fb)) if out.status.success() => Ok(Memory {
            peak_bytes: bytes(peak)?,
            framebuffer_bytes: bytes(fb)?,
        }),
        _ => Err(format!(
            "memory probe failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        )),
    }
}

fn minigl_frame(
    w: Workload,
    data: &Data,
    profile: Profile,
    threads: usize,
    frames: usize,
) -> (f64, Vec<u8>) {
    let Ok(mut ctx) = Context::with_profile(w.size(), w.size(), profile) else {
        return (f64::NAN, Vec::new());
    };
    ctx.set_threads(threads);
    let ms = time_frames(frames, || draw(w, data, &mut ctx));
    (ms, ctx.color_buffer().to_vec())
}

fn mesa_frame(
    w: Workload,
    data: &Data,
    opts: MesaOptions,
    frames: usize,
) -> Result<(f64, Vec<u8>), String> {
    let mut ctx = MesaContext::new(opts).map_err(|e| e.to_string())?;
    let ms = time_frames(frames, || draw(w, data, &mut ctx));
    Ok((ms, ctx.read_color()))
}

/// Runs every selected renderer on every selected workload.
pub fn measure(args: &BenchArgs, mut note: impl FnMut(String)) -> Result<Vec<Row>, String> {
    let profiles: Vec<Profile> = if args.profile.is_empty() {
        Profile::ALL.to_vec()
    } else {
        args.profile
            .iter()
            .map(|p| p.parse::<Profile>().map_err(|e| e.to_string()))
            .collect::<Result<_, _>>()?
    };
    let data = Data::new();
    let mut rows = Vec::new();
    for w in Workload::ALL {
        if args
            .filter
            .as_ref()
            .is_some_and(|f| !w.name().contains(f.as_str()))
        {
            continue;
        }
        if !data.has(w) {
            note(format!(
                "{}: scene files not found under examples/scenes; skipped",
                w.name()
            ));
            continue;
        }
        let (unit, units) = w.units();
        let rate = |ms: f64| (unit, units / (ms * 1e3));
        let (_, reference) = minigl_frame(w, &data, Profile::Reference, 1, 0);
        let mut llvm: Option<(f64, Vec<u8>)> = None;
        let mut mesa_rows = Vec::new();
        if w.on_mesa() && !args.no_mesa {
            let size = w.size();
            let mut settings = vec![
                ("llvmpipe", Backend::Egl, Driver::Llvmpipe, Some(0)),
                ("llvmpipe", Backend::Egl, Driver::Llvmpipe, None),
            ];
            if !args.no_softpipe {
                settings.push(("softpipe", Backend::OsMesa, Driver::Softpipe, None));
            }
            for (name, backend, driver, threads) in settings {
                let mut opts = MesaOptions::new(backend, driver, size, size);
                opts.lp_num_threads = threads;
                let frames = if driver == Driver::Softpipe {
                    args.frames.min(3)
                } else {
                    args.frames
                };
                match mesa_frame(w, &data, opts, frames) {
                    Ok((ms, img)) => {
                        let t = match (driver, threads) {
                            (Driver::Softpipe, _) => None,
                            (_, n) => n.map(|n| n as usize),
                        };
                        if threads == Some(0) {
                            llvm = Some((ms, img.clone()));
                        }
                        mesa_rows.push((name, t, ms, img));
                    }
                    Err(e) => note(format!("{}: {name} unavailable: {e}", w.name())),
                }
            }
        }
        let row = |renderer, profile: String, threads, ms: f64, img: &[u8]| Row {
            workload: w.name(),
            renderer,
            profile,
            threads,
            ms_per_frame: ms,
            rate: rate(ms),
            vs_llvmpipe: llvm.as_ref().and_then(|(_, l)| diff(img, l)),
            vs_reference: diff(img, &reference),
            ratio: llvm.as_ref().map(|(l, _)| ms / l),
            memory: None,
        };
        for &p in &profiles {
            let thread_counts: &[usize] = if p == Profile::Exact { &[1, 2] } else { &[1] };
            for &t in thread_counts {
                let (ms, img) = minigl_frame(w, &data, p, t, args.frames);
                let mut r = row("minigl", p.name().to_string(), Some(t), ms, &img);
                if w == Workload::W3 && p == Profile::Exact && t == 1 {
                    match memory_in_child(w) {
                        Ok(m) => r.memory = Some(m),
                        Err(e) => note(format!("{}: {e}", w.name())),
                    }
                }
                rows.push(r);
            }
        }
        for (name, t, ms, img) in &mesa_rows {
            rows.push(row(name, "-".to_string(), *t, *ms, img));
        }
    }
    Ok(rows)
}

fn json_num(v: Option<f64>) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:.4}"),
        _ => "null".to_string(),
    }
}

/// The rows as one JSON array, one object per row: `workload`, `renderer`, `profile`
/// (`null` for Mesa), `threads` (`null` for a driver's default), `ms_per_frame`,
/// `max_diff`, `mean_diff` and `over2` against llvmpipe (`LP_NUM_THREADS=0`; `null`
/// without it), the same against minigl's reference profile, the rate, the ratio to
/// llvmpipe, and for the row whose memory was measured `memory_bytes` and
/// `framebuffer_bytes`.
pub fn to_json(rows: &[Row]) -> String {
    let int = |v: Option<String>| v.unwrap_or_else(|| "null".to_string());
    let objs: Vec<String> = rows
        .iter()
        .map(|r| {
            let profile = match r.profile.as_str() {
                "-" => "null".to_string(),
                p => format!("\"{p}\""),
            };
            let mut o = format!(
                "{{\"workload\":\"{}\",\"renderer\":\"{}\",\"profile\":{profile},\"threads\":{},\
                 \"ms_per_frame\":{},\"max_diff\":{},\"mean_diff\":{},\"over2\":{},\
                 \"max_diff_reference\":{},\"mean_diff_reference\":{},\"rate\":{},\
                 \"rate_unit\":\"{}\",\"ratio_vs_llvmpipe\":{}",
                r.workload,
                r.renderer,
                int(r.threads.map(|t| t.to_string())),
                json_num(Some(r.ms_per_frame)),
                int(r.vs_llvmpipe.map(|d| d.max.to_string())),
                json_num(r.vs_llvmpipe.map(|d| d.mean)),
                int(r.vs_llvmpipe.map(|d| d.over2.to_string())),
                int(r.vs_reference.map(|d| d.max.to_string())),
                json_num(r.vs_reference.map(|d| d.mean)),
                json_num(Some(r.rate.1)),
                r.rate.0,
                json_num(r.ratio),
            );
            if let Some(m) = r.memory {
                o.push_str(&format!(
                    ",\"memory_bytes\":{},\"framebuffer_bytes\":{}",
                    m.peak_bytes, m.framebuffer_bytes
                ));
            }
            o.push('}');
            o
        })
        .collect();
    format!("[{}]", objs.join(",\n "))
}

/// The measured memory rows as lines under the table.
pub fn memory_lines(rows: &[Row]) -> String {
    rows.iter()
        .filter_map(|r| {
            let m = r.memory?;
            Some(format!(
                "{} memory: {:.1} MiB peak above the process before the context, {:.2}x the \
                 {:.1} MiB framebuffer\n",
                row_label(r),
                m.peak_bytes as f64 / 1048576.0,
                m.ratio(),
                m.framebuffer_bytes as f64 / 1048576.0
            ))
        })
        .collect()
}

/// The rows as a table.
pub fn to_table(rows: &[Row]) -> String {
    let fmt_diff = |d: Option<Diff>| {
        d.map_or("-".to_string(), |d| {
            format!("{}/{:.3}/{}", d.max, d.mean, d.over2)
        })
    };
    let mut s = format!(
        "{:<5} {:<9} {:<9} {:>3} {:>10} {:>13} {:>8} {:>18} {:>18}\n",
        "work",
        "renderer",
        "profile",
        "thr",
        "ms/frame",
        "rate",
        "×llvm0",
        "vs llvmpipe",
        "vs reference"
    );
    s.push_str(&format!("{:>80}\n", "(max/mean/px>2)"));
    for r in rows {
        s.push_str(&format!(
            "{:<5} {:<9} {:<9} {:>3} {:>10.2} {:>6.1} {:<6} {:>8} {:>18} {:>18}\n",
            r.workload,
            r.renderer,
            r.profile,
            threads_text(r.threads),
            r.ms_per_frame,
            r.rate.1,
            r.rate.0,
            r.ratio.map_or("-".to_string(), |x| format!("{x:.3}")),
            fmt_diff(r.vs_llvmpipe),
            fmt_diff(r.vs_reference),
        ));
    }
    s
}

/// `minigl bench`.
pub fn run_bench(args: &BenchArgs) -> Result<ExitCode, String> {
    if args.memory_probe.as_deref() == Some(LONG_PRIMITIVE) {
        let m = long_primitive_probe()?;
        println!("memory {} {}", m.peak_bytes, m.framebuffer_bytes);
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(name) = &args.memory_probe {
        let w = Workload::ALL
            .into_iter()
            .find(|w| w.name() == name)
            .ok_or_else(|| format!("--memory-probe: unknown workload {name:?}"))?;
        let m = memory_probe(w)?;
        println!("memory {} {}", m.peak_bytes, m.framebuffer_bytes);
        return Ok(ExitCode::SUCCESS);
    }
    let rows = measure(args, |n| eprintln!("minigl bench: {n}"))?;
    if args.json {
        println!("{}", to_json(&rows));
    } else {
        print!("{}{}", to_table(&rows), memory_lines(&rows));
        match memory_probe_in_child(LONG_PRIMITIVE) {
            Ok(m) => print!("{}", long_primitive_line(m)),
            Err(e) => eprintln!("minigl bench: {e}"),
        }
    }
    if let Some(dir) = &args.report {
        let files = write_report(dir, &rows)?;
        eprintln!(
            "minigl bench: report {} ({}, {})",
            files.html.display(),
            files.png.display(),
            files.csv.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// Largest max |Δ| the plot's y axis shows to scale; larger ones sit in a band above.
const PLOT_MAX_DIFF: f64 = 16.0;

/// Width and height of the report's plot, `bench.png`.
pub const PLOT_SIZE: (u32, u32) = (1000, 640);

/// The files [`write_report`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportFiles {
    /// `index.html`: the table and the plot.
    pub html: PathBuf,
    /// `bench.png`: speed against error.
    pub png: PathBuf,
    /// `bench.csv`: the rows.
    pub csv: PathBuf,
}

/// Font files tried for the plot's text, in order (Debian's `fonts-dejavu-core`
/// first). Without any of them the plot is drawn without text; the HTML table
/// carries the same information.
pub const FONT_FILES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/liberation/LiberationSans-Regular.ttf",
];

/// The font family name the plot registers its font under.
const PLOT_FONT: &str = "minigl-bench-sans";

/// The first of [`FONT_FILES`] that loads and parses, registered with plotters once
/// per process; `None` when there is none.
fn plot_font() -> Option<&'static str> {
    static FONT: std::sync::OnceLock<Option<Vec<u8>>> = std::sync::OnceLock::new();
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let bytes = FONT
        .get_or_init(|| FONT_FILES.iter().find_map(|p| std::fs::read(p).ok()))
        .as_deref()?;
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(PLOT_FONT, plotters::style::FontStyle::Normal, bytes).is_ok()
    });
    ok.then_some(PLOT_FONT)
}

/// A row's label in the plot and the table: `W2 minigl exact ×2`.
pub fn row_label(r: &Row) -> String {
    let mut s = format!("{} {}", r.workload, r.renderer);
    if r.profile != "-" {
        s.push(' ');
        s.push_str(&r.profile);
    }
    match (r.renderer, r.threads) {
        (_, Some(t)) => s.push_str(&format!(" ×{t}")),
        ("llvmpipe", None) => s.push_str(" ×def"),
        _ => {}
    }
    s
}

/// The colour of a renderer (and minigl profile) in the plot.
fn series_colour(r: &Row) -> plotters::style::RGBColor {
    use plotters::style::RGBColor;
    match (r.renderer, r.profile.as_str()) {
        ("minigl", "exact") => RGBColor(0, 114, 178),
        ("minigl", "fast") => RGBColor(213, 94, 0),
        ("minigl", _) => RGBColor(0, 158, 115),
        ("llvmpipe", _) => RGBColor(204, 121, 167),
        _ => RGBColor(86, 86, 86),
    }
}

/// The rows that can be plotted: a positive, finite time and a comparison with
/// llvmpipe.
fn plotted(rows: &[Row]) -> Vec<(&Row, f64, f64)> {
    rows.iter()
        .filter_map(|r| {
            let d = r.vs_llvmpipe?;
            (r.ms_per_frame.is_finite() && r.ms_per_frame > 0.0).then_some((
                r,
                r.ms_per_frame,
                f64::from(d.max),
            ))
        })
        .collect()
}

/// Draws the speed-against-error plot of `rows` into an RGB8 buffer of
/// [`PLOT_SIZE`]: x is ms/frame on a log scale, y the largest channel |Δ| against
/// llvmpipe (`LP_NUM_THREADS=0`), one labelled point per row that has one. With
/// `font` `None` nothing textual is drawn.
pub fn plot_rgb(rows: &[Row], font: Option<&'static str>) -> Result<Vec<u8>, String> {
    use plotters::prelude::*;
    let (w, h) = PLOT_SIZE;
    let mut buf = vec![255u8; (w * h * 3) as usize];
    let points = plotted(rows);
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        let err = |e: DrawingAreaErrorKind<_>| format!("drawing the bench plot: {e}");
        root.fill(&WHITE).map_err(err)?;
        let (mut lo, mut hi) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
        if points.is_empty() {
            (lo, hi) = (0.1, 1000.0);
        }
        // Whole decades around the times, so the log axis has labelled ticks.
        let x0 = 10f64.powf(lo.log10().floor());
        let x1 = 10f64.powf((hi.log10() + 0.35).ceil()).max(x0 * 10.0);
        let ymax = points.iter().fold(0.0f64, |m, p| m.max(p.2));
        // Errors beyond PLOT_MAX_DIFF (softpipe's other tie rule) would squash the
        // interesting range: they are drawn in a band above it, labelled with their value.
        let off_scale = ymax > PLOT_MAX_DIFF;
        let y1 = if off_scale {
            PLOT_MAX_DIFF + 2.0
        } else {
            (ymax * 1.15).max(ymax + 2.0)
        };
        let shown = |y: f64| {
            if y > PLOT_MAX_DIFF {
                PLOT_MAX_DIFF + 1.0
            } else {
                y
            }
        };
        let mut builder = ChartBuilder::on(&root);
        builder.margin(20);
        if let Some(f) = font {
            builder
                .caption(
                    "minigl bench: speed against error (one point per workload, renderer, profile)",
                    (f, 20),
                )
                .x_label_area_size(45)
                .y_label_area_size(60);
        }
        let mut chart = builder
            .build_cartesian_2d((x0..x1).log_scale(), -0.5f64..y1)
            .map_err(err)?;
        let mut mesh = chart.configure_mesh();
        mesh.light_line_style(RGBColor(235, 235, 235));
        if let Some(f) = font {
            mesh.x_desc("ms per frame (log scale)")
                .y_desc("max |Δ| against llvmpipe (8-bit channel)")
                .label_style((f, 14))
                .axis_desc_style((f, 16))
                .x_label_formatter(&|x| format!("{x}"))
                .y_label_formatter(&|y| format!("{y:.0}"));
        } else {
            mesh.x_labels(0).y_labels(0);
        }
        mesh.draw().map_err(err)?;
        for &(r, x, y) in &points {
            let c = series_colour(r);
            if y > PLOT_MAX_DIFF {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(
                        (x, shown(y)),
                        7,
                        c.filled(),
                    )))
                    .map_err(err)?;
            } else {
                chart
                    .draw_series(std::iter::once(Circle::new((x, y), 5, c.filled())))
                    .map_err(err)?;
            }
        }
        if let Some(f) = font {
            // Labels of rows on the same spot are stacked rather than drawn over
            // each other.
            let mut seen: Vec<((i32, i32), i32)> = Vec::new();
            for &(r, x, y) in &points {
                let at = chart.backend_coord(&(x, shown(y)));
                let n = match seen
                    .iter_mut()
                    .find(|(p, _)| (p.0 - at.0).abs() < 40 && (p.1 - at.1).abs() < 6)
                {
                    Some((_, n)) => {
                        *n += 1;
                        *n
                    }
                    None => {
                        seen.push((at, 0));
                        0
                    }
                };
                let pos = (at.0 + 8, at.1 - 7 - 13 * n);
                let label = if y > PLOT_MAX_DIFF {
                    format!("{} (max |Δ| {y}, off scale)", row_label(r))
                } else {
                    row_label(r)
                };
                root.draw(&Text::new(
                    label,
                    pos,
                    (f, 12).into_font().color(&series_colour(r)),
                ))
                .map_err(err)?;
            }
            let skipped = rows.len() - points.len();
            if skipped > 0 {
                root.draw(&Text::new(
                    format!("{skipped} rows without a llvmpipe comparison are in the table only"),
                    (90, h as i32 - 18),
                    (f, 13).into_font().color(&RGBColor(90, 90, 90)),
                ))
                .map_err(err)?;
            }
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// The rows as a CSV (one header line).
pub fn to_csv(rows: &[Row]) -> String {
    let mut csv =
        String::from("workload,renderer,profile,threads,ms_per_frame,max_diff,mean_diff\n");
    for r in rows {
        csv.push_str(&format!(
            "{},{},{},{},{:.4},{},{}\n",
            r.workload,
            r.renderer,
            r.profile,
            threads_text(r.threads),
            r.ms_per_frame,
            r.vs_llvmpipe.map_or(String::new(), |d| d.max.to_string()),
            r.vs_llvmpipe
                .map_or(String::new(), |d| format!("{:.4}", d.mean)),
        ));
    }
    csv
}

/// The report page: the table of `rows` and the plot `png` (a file name beside it).
pub fn to_html(rows: &[Row], png: &str) -> String {
    let diff_cells = |d: Option<Diff>| match d {
        Some(d) => format!(
            "<td>{}</td><td>{:.3}</td><td>{}</td>",
            d.max, d.mean, d.over2
        ),
        None => "<td>-</td><td>-</td><td>-</td>".to_string(),
    };
    let mut s = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>minigl bench</title>\n<style>\n\
         body { font-family: sans-serif; margin: 2em; }\n\
         table { border-collapse: collapse; }\n\
         th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }\n\
         th { background: #eee; }\n\
         td.t { text-align: left; }\n\
         </style>\n</head>\n<body>\n<h1>minigl bench</h1>\n",
    );
    s.push_str(&format!(
        "<p><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"ms per frame (log scale) \
         against max |&Delta;| against llvmpipe, one point per row\"></p>\n",
        escape(png),
        PLOT_SIZE.0,
        PLOT_SIZE.1
    ));
    s.push_str(
        "<p>Median ms per frame after a warm-up frame; |&Delta;| is the largest \
         8-bit channel difference, mean |&Delta;| the mean over the RGB channels, px&gt;2 \
         the pixels differing by more than 2, against llvmpipe with \
         <code>LP_NUM_THREADS=0</code> and against minigl's reference profile.</p>\n\
         <table>\n<tr><th>workload</th><th>renderer</th><th>profile</th><th>threads</th>\
         <th>ms/frame</th><th>rate</th><th>&times; llvmpipe</th>\
         <th>max |&Delta;| llvmpipe</th><th>mean |&Delta;| llvmpipe</th><th>px&gt;2 llvmpipe</th>\
         <th>max |&Delta;| reference</th><th>mean |&Delta;| reference</th>\
         <th>px&gt;2 reference</th></tr>\n",
    );
    for r in rows {
        s.push_str(&format!(
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td>\
             <td>{}</td><td>{:.2}</td><td>{:.1} {}</td><td>{}</td>{}{}</tr>\n",
            escape(r.workload),
            escape(r.renderer),
            escape(&r.profile),
            threads_text(r.threads),
            r.ms_per_frame,
            r.rate.1,
            escape(r.rate.0),
            r.ratio.map_or("-".to_string(), |x| format!("{x:.3}")),
            diff_cells(r.vs_llvmpipe),
            diff_cells(r.vs_reference),
        ));
    }
    s.push_str("</table>\n");
    for line in memory_lines(rows).lines() {
        s.push_str(&format!("<p>{}</p>\n", escape(line)));
    }
    s.push_str("<p>The rows as CSV: <a href=\"bench.csv\">bench.csv</a>.</p>\n</body>\n</html>\n");
    s
}

/// Writes the report of `rows` into `dir` (created if missing): `bench.csv`,
/// `bench.png` (see [`plot_rgb`]) and `index.html` (the table and the plot).
pub fn write_report(dir: &Path, rows: &[Row]) -> Result<ReportFiles, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let files = ReportFiles {
        html: dir.join("index.html"),
        png: dir.join("bench.png"),
        csv: dir.join("bench.csv"),
    };
    std::fs::write(&files.csv, to_csv(rows))
        .map_err(|e| format!("{}: {e}", files.csv.display()))?;
    let rgb = plot_rgb(rows, plot_font())?;
    let image = image::RgbImage::from_raw(PLOT_SIZE.0, PLOT_SIZE.1, rgb)
        .ok_or_else(|| "the bench plot buffer has the wrong size".to_string())?;
    image
        .save(&files.png)
        .map_err(|e| format!("{}: {e}", files.png.display()))?;
    std::fs::write(&files.html, to_html(rows, "bench.png"))
        .map_err(|e| format!("{}: {e}", files.html.display()))?;
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diff_counts_channels_and_pixels() {
        let a = [10, 20, 30, 255, 0, 0, 0, 255];
        let b = [12, 20, 30, 0, 0, 9, 0, 255];
        let d = diff(&a, &b).unwrap();
        assert_eq!(d.max, 9);
        assert_eq!(d.over2, 1);
        assert!((d.mean - 11.0 / 6.0).abs() < 1e-12);
        assert!(diff(&a, &b[..4]).is_none());
    }

    #[test]
    fn json_has_the_documented_keys() {
        let r = Row {
            workload: "W3",
            renderer: "minigl",
            profile: "exact".into(),
            threads: Some(2),
            ms_per_frame: 12.5,
            rate: ("Mpix/s", 1.0),
            vs_llvmpipe: Some(Diff {
                max: 0,
                mean: 0.0,
                over2: 0,
            }),
            vs_reference: None,
            ratio: None,
            memory: Some(Memory {
                peak_bytes: 9 << 20,
                framebuffer_bytes: 8 << 20,
            }),
        };
        let mesa = Row {
            renderer: "llvmpipe",
            profile: "-".into(),
            threads: None,
            memory: None,
            ..r.clone()
        };
        let j = to_json(&[r, mesa]);
        for key in [
            "workload",
            "renderer",
            "profile",
            "threads",
            "ms_per_frame",
            "max_diff",
            "mean_diff",
        ] {
            assert!(j.contains(&format!("\"{key}\":")), "{key} in {j}");
        }
        assert!(j.starts_with('[') && j.ends_with(']'));
        // Mesa rows: no profile, and a driver default is no thread count.
        assert!(
            j.contains("\"renderer\":\"llvmpipe\",\"profile\":null,\"threads\":null,"),
            "{j}"
        );
        assert!(j.contains("\"profile\":\"exact\",\"threads\":2,"), "{j}");
        assert!(
            j.contains("\"memory_bytes\":9437184,\"framebuffer_bytes\":8388608}"),
            "{j}"
        );
        assert_eq!(j.matches("memory_bytes").count(), 1, "{j}");
    }
}
