//! `minigl demos` (the default job inside a checkout): the lecture's demos rendered into
//! a folder, each compared with Mesa when Mesa is available.

use crate::output::{check_writable_dir, ImageOutput};
use image::RgbaImage;
use minigl::gl::{enum_name, GL_NO_ERROR};
use minigl::glt::{self, Recorder, Stream};
use minigl::lecture::{self, Lighting, Mode, RenderOptions, Scene};
use minigl::{Context, Gl};
use minigl_conformance::compare::{compare, Class};
use minigl_conformance::outln;
use minigl_conformance::run::{self, background, render_mesa, Rendered};
use minigl_mesa::{Backend, Driver};
use std::path::PathBuf;
use std::process::ExitCode;

/// The lecture's cube, flat, as a call stream (a conformance case).
const CUBE_FLAT: &str = "lecture/cube-flat";
/// The lecture's cube, smooth.
const CUBE_SMOOTH: &str = "lecture/cube-smooth";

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

/// Loads one of the library's built-in lecture scenes.
fn embedded_scene(name: &str) -> Result<Scene, String> {
    lecture::examples::scene(name).map_err(|e| e.to_string())
}

/// The text of a built-in corpus case (`lecture/cube-flat`).
fn built_in_case(name: &str) -> Result<(String, &'static str), String> {
    let file = format!("{name}.glt");
    minigl_conformance::embedded::case_files()
        .find(|(rel, _)| *rel == file)
        .and_then(|(_, bytes)| std::str::from_utf8(bytes).ok())
        .map(|text| {
            (
                format!("{}/{file}", minigl_conformance::embedded::CASES_FOLDER),
                text,
            )
        })
        .ok_or_else(|| format!("the built-in corpus has no case {name}"))
}

/// Renders `scene` on minigl with `opts`, recording the calls.
pub fn render_scene(scene: &Scene, opts: &RenderOptions) -> Result<(Context, Stream), String> {
    let ctx = Context::new(opts.width, opts.height).map_err(|e| e.to_string())?;
    let mut rec = Recorder::new(ctx);
    lecture::render(scene, opts, &mut rec).map_err(|e| e.to_string())?;
    let (mut ctx, stream) = rec.finish(opts.width, opts.height);
    if let Some(u) = ctx.unmodelled() {
        return Err(u.to_string());
    }
    let error = ctx.get_error();
    if error != GL_NO_ERROR {
        let name = enum_name(error).unwrap_or("an unknown error");
        return Err(format!("GL reported {name} while rendering the scene"));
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

fn stream_demo(file: &str, case: &str) -> Result<Demo, String> {
    let (path, text) = built_in_case(case)?;
    let stream = glt::parse(text, &path).map_err(|e| e.to_string())?;
    let header = minigl_conformance::case::parse_header(text, &path)?;
    let ours = run::render_minigl(&stream)?;
    Ok(Demo {
        file: file.to_string(),
        image: ours.image,
        mesa_stream: Some((stream, header.class)),
        note: None,
    })
}

fn scene_demo(file: &str, scene: &Scene, opts: &RenderOptions) -> Result<Demo, String> {
    let (mut ctx, stream) = render_scene(scene, opts)?;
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

/// `1 pixel differs`, `3 pixels differ`.
pub fn pixels_differ(n: usize) -> String {
    if n == 1 {
        "1 pixel differs".to_string()
    } else {
        format!("{n} pixels differ")
    }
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
            "{class} match ({}, max |Δ| {})",
            pixels_differ(m.differing),
            m.max_delta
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
    check_writable_dir(&args.out)?;
    let mesa = if args.no_mesa {
        Err("not asked for".to_string())
    } else {
        run::probe_mesa(Backend::Egl, Driver::Llvmpipe)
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
        ImageOutput::prepare(&path)?.write(&d.image)?;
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
    ImageOutput::prepare(&path)?.write(&figure)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_pixel_differs_and_two_pixels_differ() {
        assert_eq!(pixels_differ(1), "1 pixel differs");
        assert_eq!(pixels_differ(2), "2 pixels differ");
        assert_eq!(pixels_differ(0), "0 pixels differ");
        let ours = RgbaImage::from_pixel(4, 4, image::Rgba([100, 100, 100, 255]));
        let mut theirs = ours.clone();
        theirs.put_pixel(2, 2, image::Rgba([101, 100, 100, 255]));
        let mesa = Rendered {
            image: theirs,
            queries: Vec::new(),
        };
        let v = verdict(Class::Shaded, &ours, &mesa, [0, 0, 0, 0]);
        assert_eq!(v, "SHADED match (1 pixel differs, max |Δ| 1)");
    }
}
