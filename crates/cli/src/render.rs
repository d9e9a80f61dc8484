//! `minigl render IN -o OUT`: a `.glt` call stream or a lecture `.scn` scene, on minigl
//! or on Mesa llvmpipe.

use crate::demos::render_scene;
use crate::output::{ImageOutput, OutputFile};
use minigl::glt;
use minigl::lecture::{LightAt, Lighting, Mode, RenderOptions, Scene};
use minigl_conformance::outln;
use minigl_conformance::run::{self, render_mesa};
use minigl_mesa::{Backend, Driver};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Options of `minigl render`.
#[derive(clap::Args, Clone, Debug)]
pub struct RenderArgs {
    /// A `.glt` call stream or a lecture `.scn` scene (other names: told apart by their text).
    pub input: PathBuf,
    /// The image to write: `.png` (RGBA) or `.ppm` (RGB).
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

/// What an input file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// A `.glt` call stream.
    Stream,
    /// A lecture scene (`.scn`).
    Scene,
    /// A lecture object file (`.des`).
    Object,
}

/// The first line of `text` that is neither blank nor only a comment, trimmed.
fn first_content_line(text: &str) -> Option<&str> {
    text.lines()
        .map(|l| {
            let l = l.split("//").next().unwrap_or("");
            l.trim()
        })
        .find(|l| !l.is_empty() && !l.starts_with('#') && !l.starts_with("/*"))
}

/// Tells a call stream, a scene and an object file apart: by extension (`.glt`, `.scn`,
/// `.des`), otherwise by the text (a stream starts with a GL call or an `@` directive;
/// an object file's second line lists points in parentheses; a scene starts with numbers).
pub fn input_kind(path: &Path, text: &str) -> Result<InputKind, String> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("glt") => return Ok(InputKind::Stream),
        Some("scn") => return Ok(InputKind::Scene),
        Some("des") => return Ok(InputKind::Object),
        _ => {}
    }
    let Some(first) = first_content_line(text) else {
        return Err(format!(
            "{}: empty; expected a .glt call stream or a .scn scene",
            path.display()
        ));
    };
    if first.starts_with("gl") || first.starts_with('@') {
        return Ok(InputKind::Stream);
    }
    if first.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.') {
        let second = text
            .lines()
            .map(|l| l.split("//").next().unwrap_or("").trim())
            .filter(|l| !l.is_empty())
            .nth(1)
            .unwrap_or("");
        return Ok(if second.starts_with('(') {
            InputKind::Object
        } else {
            InputKind::Scene
        });
    }
    Err(format!(
        "{}: cannot tell what this file is (it starts `{}`); expected a .glt call stream (GL calls, one a line) or a lecture .scn scene",
        path.display(),
        first.chars().take(24).collect::<String>()
    ))
}

/// Why an object file is not rendered, and what to do instead.
fn object_refusal(path: &Path) -> String {
    format!(
        "{}: a .des file is a lecture object file (one object's points, polygons and \
         material); it is drawn through a .scn scene that names it and places it in the \
         world. Render the scene instead: minigl render SCENE.scn -o OUT.png",
        path.display()
    )
}

/// Refusals decided from the options alone, before any file is read.
fn check_options(a: &RenderArgs, kind: InputKind) -> Result<(), String> {
    match kind {
        InputKind::Object => Err(object_refusal(&a.input)),
        InputKind::Scene => {
            if a.mesa && a.mode == Some(Mode::Phong) {
                return Err(
                    "--mode phong --mesa: Phong shading is minigl's own extension \
                     (GL_PHONG_WIN, per-fragment lighting), which Mesa does not have; \
                     render phong without --mesa, or use --mode gouraud with --mesa"
                        .to_string(),
                );
            }
            Ok(())
        }
        InputKind::Stream => {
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
            Ok(())
        }
    }
}

/// `minigl render IN -o OUT`.
pub fn run_render(a: &RenderArgs) -> Result<ExitCode, String> {
    let bytes = std::fs::read(&a.input).map_err(|e| format!("{}: {e}", a.input.display()))?;
    let text = String::from_utf8_lossy(&bytes);
    let kind = input_kind(&a.input, &text)?;
    check_options(a, kind)?;
    let output = ImageOutput::prepare(&a.output)?;
    let emit = a.emit_glt.as_deref().map(OutputFile::prepare).transpose()?;
    let (image, queries) = match kind {
        InputKind::Object => return Err(object_refusal(&a.input)),
        InputKind::Scene => {
            let scene = Scene::load(&a.input).map_err(|e| e.to_string())?;
            let (width, height) = a.size.unwrap_or((512, 512));
            let opts = RenderOptions {
                mode: a.mode.unwrap_or_default(),
                lighting: a.lighting.unwrap_or_default(),
                light_at: a.light.unwrap_or_default(),
                width,
                height,
            };
            let (mut ctx, stream) = render_scene(&scene, &opts)?;
            if let Some(f) = &emit {
                f.write(glt::write(&stream).as_bytes())?;
            }
            if a.mesa {
                let m = render_mesa(&stream, Backend::Egl, Driver::Llvmpipe)
                    .map_err(|e| e.to_string())?;
                (m.image, Vec::new())
            } else {
                (ctx.to_image(), Vec::new())
            }
        }
        InputKind::Stream => {
            let stream =
                glt::parse(&text, &a.input.display().to_string()).map_err(|e| e.to_string())?;
            let r = if a.mesa {
                render_mesa(&stream, Backend::Egl, Driver::Llvmpipe).map_err(|e| e.to_string())?
            } else {
                let (mut ctx, queries) = glt::replay_minigl(&stream)
                    .map_err(|e| e.in_file(&a.input.display().to_string()).to_string())?;
                run::Rendered {
                    image: ctx.to_image(),
                    queries,
                }
            };
            (r.image, r.queries)
        }
    };
    output.write(&image)?;
    for q in queries {
        outln!("{q}");
    }
    eprintln!(
        "{}  {}x{}",
        output.path().display(),
        image.width(),
        image.height()
    );
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_by_extension_then_by_text() {
        let k = |p: &str, t: &str| input_kind(Path::new(p), t);
        assert_eq!(k("a.glt", "anything"), Ok(InputKind::Stream));
        assert_eq!(k("a.scn", ""), Ok(InputKind::Scene));
        assert_eq!(k("a.des", ""), Ok(InputKind::Object));
        assert_eq!(
            k("a.txt", "# c\n\nglBegin(GL_POINTS);\n"),
            Ok(InputKind::Stream)
        );
        assert_eq!(k("a.txt", "@size 8 8\n"), Ok(InputKind::Stream));
        let pyramid_scn = minigl::lecture::examples::text("pyramid.scn").unwrap();
        let pyramid_des = minigl::lecture::examples::text("pyramid.des").unwrap();
        assert_eq!(k("scene", pyramid_scn), Ok(InputKind::Scene));
        assert_eq!(k("object", pyramid_des), Ok(InputKind::Object));
        assert!(k("x", "hello").unwrap_err().contains("cannot tell"));
        assert!(k("x", "\n\n").unwrap_err().contains("empty"));
    }
}
