//! The default job (`minigl` with no arguments): the lecture's demos rendered into
//! `out/`, each compared with Mesa when Mesa is available; and `minigl render`.

use crate::compare::{compare, Class};
use crate::conformance::{self, background, render_mesa, Rendered};
use image::RgbaImage;
use minigl::gl::{enum_name, GL_NO_ERROR};
use minigl::glt::{self, Recorder, Stream};
use minigl::lecture::{self, LightAt, Lighting, Mode, RenderOptions, Scene};
use minigl::{Context, Gl};
use minigl_mesa::{Backend, Driver};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The lecture's cube, flat, as a call stream (a conformance case).
pub const CUBE_FLAT: &str = include_str!("../../../conformance/cases/lecture/cube-flat.glt");
/// The lecture's cube, smooth.
pub const CUBE_SMOOTH: &str = include_str!("../../../conformance/cases/lecture/cube-smooth.glt");

/// The lecture's example scene and object files, embedded so the demos run anywhere.
const SCENE_FILES: &[(&str, &str)] = &[
    (
        "pyramid.scn",
        include_str!("../../../examples/scenes/pyramid.scn"),
    ),
    (
        "pyramid.des",
        include_str!("../../../examples/scenes/pyramid.des"),
    ),
    (
        "sphere.scn",
        include_str!("../../../examples/scenes/sphere.scn"),
    ),
    (
        "sphere.des",
        include_str!("../../../examples/scenes/sphere.des"),
    ),
];

/// Options of the default job.
#[derive(clap::Args, Clone, Debug)]
pub struct DemoArgs {
    /// Where the images go.
    #[arg(long, default_value = "out", value_name = "DIR")]
    pub out: PathBuf,
    /// Do not compare with Mesa.
    #[arg(long)]
    pub no_mesa: bool,
}

impl Default for DemoArgs {
    fn default() -> DemoArgs {
        DemoArgs {
            out: PathBuf::from("out"),
            no_mesa: false,
        }
    }
}

/// Options of `minigl render`.
#[derive(clap::Args, Clone, Debug)]
pub struct RenderArgs {
    /// A `.glt` call stream or a lecture `.scn` scene.
    pub input: PathBuf,
    /// The PNG to write.
    #[arg(short, long, value_name = "OUT.png")]
    pub output: PathBuf,
    /// Render on Mesa llvmpipe instead of minigl.
    #[arg(long)]
    pub mesa: bool,
    /// Scene display mode: wire, wire-cull, flat, gouraud, phong (`.scn` only).
    #[arg(long)]
    pub mode: Option<Mode>,
    /// Scene illumination equation: gl or lecture (`.scn` only).
    #[arg(long)]
    pub lighting: Option<Lighting>,
    /// Scene lights at infinity or local (`.scn` only).
    #[arg(long)]
    pub light: Option<LightAt>,
    /// Scene window size, WxH (`.scn` only; default 512x512).
    #[arg(long, value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Also write the GL calls the scene made as a `.glt` stream (`.scn` only).
    #[arg(long, value_name = "FILE.glt")]
    pub emit_glt: Option<PathBuf>,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("size `{s}`: expected WxH, e.g. 512x512"))?;
    let n = |v: &str| {
        v.trim()
            .parse::<u32>()
            .map_err(|e| format!("size `{s}`: {e}"))
    };
    Ok((n(w)?, n(h)?))
}

/// One demo image: how it is made and how it compares with Mesa.
struct Demo {
    file: String,
    /// minigl's image.
    image: RgbaImage,
    /// The stream, when Mesa can replay it, with its comparison class.
    mesa_stream: Option<(Stream, Class)>,
    /// Why there is no Mesa comparison, when there is none.
    note: Option<&'static str>,
}

/// Loads an embedded lecture scene.
fn embedded_scene(name: &str) -> Result<Scene, String> {
    let text = SCENE_FILES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .ok_or_else(|| format!("no embedded scene {name}"))?;
    lecture::parse_scene(text, Path::new(name), |p| {
        let file = p.file_name().and_then(|f| f.to_str()).unwrap_or("");
        SCENE_FILES
            .iter()
            .find(|(n, _)| *n == file)
            .map(|(_, t)| t.as_bytes().to_vec())
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "not embedded"))
    })
    .map_err(|e| e.to_string())
}

/// Renders `scene` on minigl with `opts`, recording the calls.
pub fn render_scene(scene: &Scene, opts: &RenderOptions) -> Result<(Context, Stream), String> {
    let ctx = Context::new(opts.width, opts.height).map_err(|e| e.to_string())?;
    let mut rec = Recorder::new(ctx);
    lecture::render(scene, opts, &mut rec).map_err(|e| e.to_string())?;
    let (mut ctx, stream) = rec.finish(opts.width, opts.height);
    if let Some(u) = ctx.unmodelled() {
        return Err(format!("minigl: {u}"));
    }
    let error = ctx.get_error();
    if error != GL_NO_ERROR {
        let name = enum_name(error).unwrap_or("an unknown error");
        return Err(format!(
            "minigl: GL reported {name} while rendering the scene"
        ));
    }
    Ok((ctx, stream))
}

/// The class a scene's display mode is compared under, or `None` when the stream
/// uses minigl's own extension (Phong shading), which Mesa does not have.
fn scene_class(opts: &RenderOptions) -> Option<Class> {
    match opts.mode {
        Mode::Wire | Mode::WireCull => Some(Class::Loose),
        Mode::Flat if opts.lighting == Lighting::Lecture => Some(Class::Exact),
        Mode::Flat | Mode::Gouraud => Some(Class::Shaded),
        Mode::Phong => None,
    }
}

fn stream_demo(file: &str, text: &str) -> Result<Demo, String> {
    let stream = glt::parse(text, file).map_err(|e| e.to_string())?;
    let header = crate::case::parse_header(text, file)?;
    let ours = conformance::render_minigl(&stream)?;
    Ok(Demo {
        file: file.to_string(),
        image: ours.image,
        mesa_stream: Some((stream, header.class)),
        note: None,
    })
}

fn scene_demo(file: &str, scene: &Scene, opts: &RenderOptions) -> Result<Demo, String> {
    let (ctx, stream) = render_scene(scene, opts)?;
    let class = scene_class(opts);
    Ok(Demo {
        file: file.to_string(),
        image: ctx.to_image(),
        mesa_stream: class.map(|c| (stream, c)),
        note: class
            .is_none()
            .then_some("minigl only (Phong shading is minigl's GL_PHONG_WIN extension)"),
    })
}

/// How minigl's image compares with Mesa's, in a few words.
pub fn verdict(class: Class, ours: &RgbaImage, mesa: &Rendered, bg: [u8; 4]) -> String {
    if ours == &mesa.image {
        return "identical".to_string();
    }
    let c = compare(class, ours, &mesa.image, bg);
    let m = &c.metrics;
    if c.passed() {
        format!(
            "{class} match ({} pixels differ, max |Δ| {})",
            m.differing, m.max_delta
        )
    } else {
        format!("DIFFERS under {class}: {}", c.failures.join("; "))
    }
}

/// Places images side by side with a 4-pixel gap.
fn side_by_side(images: &[RgbaImage]) -> RgbaImage {
    let gap = 4;
    let h = images.iter().map(|i| i.height()).max().unwrap_or(0);
    let w =
        images.iter().map(|i| i.width()).sum::<u32>() + gap * images.len().saturating_sub(1) as u32;
    let mut out = RgbaImage::from_pixel(w, h, image::Rgba([255, 255, 255, 255]));
    let mut x = 0;
    for img in images {
        image::imageops::overlay(&mut out, img, i64::from(x), 0);
        x += img.width() + gap;
    }
    out
}

/// The default job.
pub fn run_demos(args: &DemoArgs) -> Result<ExitCode, String> {
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let mesa = if args.no_mesa {
        Err("not asked for".to_string())
    } else {
        conformance::probe_mesa(Backend::Egl, Driver::Llvmpipe)
    };
    if let Err(e) = &mesa {
        if !args.no_mesa {
            outln!("(Mesa is not available: {e}; images are not compared)");
        }
    }
    let mut demos = vec![
        stream_demo("cube-flat.png", CUBE_FLAT)?,
        stream_demo("cube-smooth.png", CUBE_SMOOTH)?,
    ];
    let pyramid = embedded_scene("pyramid.scn")?;
    for mode in Mode::ALL {
        let opts = RenderOptions {
            mode,
            ..RenderOptions::default()
        };
        demos.push(scene_demo(&format!("pyramid-{mode}.png"), &pyramid, &opts)?);
    }
    // The lecture's comparison of flat, Gouraud and Phong shading on one figure.
    let sphere = embedded_scene("sphere.scn")?;
    let mut panels = Vec::new();
    for mode in [Mode::Flat, Mode::Gouraud, Mode::Phong] {
        let opts = RenderOptions {
            mode,
            width: 320,
            height: 320,
            ..RenderOptions::default()
        };
        panels.push(scene_demo(&format!("sphere-{mode}.png"), &sphere, &opts)?);
    }
    let figure = side_by_side(&panels.iter().map(|d| d.image.clone()).collect::<Vec<_>>());
    let mut failed = false;
    for d in demos.iter().chain(&panels) {
        let path = args.out.join(&d.file);
        d.image
            .save(&path)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let mut line = format!(
            "{}  {}x{}",
            path.display(),
            d.image.width(),
            d.image.height()
        );
        match (&mesa, &d.mesa_stream) {
            (Ok(()), Some((stream, class))) => {
                match render_mesa(stream, Backend::Egl, Driver::Llvmpipe) {
                    Ok(m) => {
                        let v = verdict(*class, &d.image, &m, background(stream));
                        failed |= v.starts_with("DIFFERS");
                        line.push_str(&format!("  vs Mesa llvmpipe: {v}"));
                    }
                    Err(e) => line.push_str(&format!("  vs Mesa llvmpipe: Mesa failed: {e}")),
                }
            }
            (Ok(()), None) => line.push_str(&format!("  {}", d.note.unwrap_or(""))),
            _ => {}
        }
        outln!("{line}");
    }
    let path = args.out.join("sphere-flat-gouraud-phong.png");
    figure
        .save(&path)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    outln!(
        "{}  {}x{}  flat | Gouraud | Phong",
        path.display(),
        figure.width(),
        figure.height()
    );
    Ok(if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// `minigl render IN -o OUT.png`.
pub fn run_render(a: &RenderArgs) -> Result<ExitCode, String> {
    let is_scene = a.input.extension().is_some_and(|e| e == "scn");
    let (image, queries) = if is_scene {
        let scene = Scene::load(&a.input).map_err(|e| e.to_string())?;
        let (width, height) = a.size.unwrap_or((512, 512));
        let opts = RenderOptions {
            mode: a.mode.unwrap_or_default(),
            lighting: a.lighting.unwrap_or_default(),
            light_at: a.light.unwrap_or_default(),
            width,
            height,
        };
        let (ctx, stream) = render_scene(&scene, &opts)?;
        if let Some(p) = &a.emit_glt {
            std::fs::write(p, glt::write(&stream)).map_err(|e| format!("{}: {e}", p.display()))?;
        }
        if a.mesa {
            let m =
                render_mesa(&stream, Backend::Egl, Driver::Llvmpipe).map_err(|e| e.to_string())?;
            (m.image, Vec::new())
        } else {
            (ctx.to_image(), Vec::new())
        }
    } else {
        if a.mode.is_some()
            || a.lighting.is_some()
            || a.light.is_some()
            || a.size.is_some()
            || a.emit_glt.is_some()
        {
            return Err(format!(
                "{}: --mode, --lighting, --light, --size and --emit-glt apply to .scn scenes only",
                a.input.display()
            ));
        }
        let stream = glt::parse_file(&a.input).map_err(|e| e.to_string())?;
        let r = if a.mesa {
            render_mesa(&stream, Backend::Egl, Driver::Llvmpipe).map_err(|e| e.to_string())?
        } else {
            let (ctx, queries) = glt::replay_minigl(&stream)
                .map_err(|e| e.in_file(&a.input.display().to_string()).to_string())?;
            conformance::Rendered {
                image: ctx.to_image(),
                queries,
            }
        };
        (r.image, r.queries)
    };
    image
        .save(&a.output)
        .map_err(|e| format!("{}: {e}", a.output.display()))?;
    for q in queries {
        outln!("{q}");
    }
    eprintln!(
        "{}  {}x{}",
        a.output.display(),
        image.width(),
        image.height()
    );
    Ok(ExitCode::SUCCESS)
}
