//! `lecture/`: every example scene of `examples/scenes/` rendered by
//! [`minigl::lecture::render`] and recorded with [`minigl::glt::Recorder`], so the
//! streams `minigl render SCENE --emit-glt FILE` writes are part of the corpus and
//! replay on Mesa.
//!
//! Every scene is recorded in `flat` and `gouraud` with GL lighting. Scenes whose
//! Gouraud stream stays under [`EXTRA_MODES_MAX_BYTES`] are also recorded in `wire`
//! and `wire-cull` and with the lecture's lighting in `flat` and `gouraud` (plain
//! `glColor` streams); the larger scenes (thousands of polygons) keep to the two GL
//! lighting cases so the corpus stays small. `phong` is left out: it uses minigl's
//! `GL_PHONG_WIN`, which Mesa does not have.
//!
//! The window is [`SIZE`]×[`SIZE`]: one screen unit is one pixel, so this is the
//! central part of the scene's 512×512 view.
//!
//! The scene and object files are compiled in, so generation does not depend on the
//! working directory; a test checks the list against `examples/scenes/*.scn`.

use super::{reasons, GenCase};
use crate::compare::Class;
use minigl::gl::GL_NO_ERROR;
use minigl::glt::{self, Recorder};
use minigl::lecture::{self, LightAt, Lighting, Mode, RenderOptions, Scene};
use minigl::{Context, Gl};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The window width and height of every lecture scene case.
pub const SIZE: u32 = 160;

/// Scenes whose GL-lit Gouraud stream is at most this long also get the wire and
/// lecture-lighting cases.
pub const EXTRA_MODES_MAX_BYTES: usize = 150_000;

/// The example scenes (`.scn`), by file name, with their text.
const SCENES: &[(&str, &str)] = &[
    (
        "cube.scn",
        include_str!("../../../../examples/scenes/cube.scn"),
    ),
    (
        "multi.scn",
        include_str!("../../../../examples/scenes/multi.scn"),
    ),
    (
        "pyramid.scn",
        include_str!("../../../../examples/scenes/pyramid.scn"),
    ),
    (
        "sphere.scn",
        include_str!("../../../../examples/scenes/sphere.scn"),
    ),
    (
        "torus.scn",
        include_str!("../../../../examples/scenes/torus.scn"),
    ),
];

/// The object files (`.des`) the scenes name, by file name, with their text.
const OBJECTS: &[(&str, &str)] = &[
    (
        "cube.des",
        include_str!("../../../../examples/scenes/cube.des"),
    ),
    (
        "floor.des",
        include_str!("../../../../examples/scenes/floor.des"),
    ),
    (
        "pyramid.des",
        include_str!("../../../../examples/scenes/pyramid.des"),
    ),
    (
        "sphere.des",
        include_str!("../../../../examples/scenes/sphere.des"),
    ),
    (
        "torus.des",
        include_str!("../../../../examples/scenes/torus.des"),
    ),
];

/// The folder the scene files are named in (in `about:` lines and parse errors).
const FOLDER: &str = "examples/scenes";

/// One recorded rendering: display mode and lighting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Variant {
    mode: Mode,
    lighting: Lighting,
}

/// The variants every scene gets: the GL-lighting path.
const REQUIRED: [Variant; 2] = [
    Variant {
        mode: Mode::Flat,
        lighting: Lighting::Gl,
    },
    Variant {
        mode: Mode::Gouraud,
        lighting: Lighting::Gl,
    },
];

/// The variants scenes under [`EXTRA_MODES_MAX_BYTES`] get as well.
const EXTRA: [Variant; 4] = [
    Variant {
        mode: Mode::Wire,
        lighting: Lighting::Gl,
    },
    Variant {
        mode: Mode::WireCull,
        lighting: Lighting::Gl,
    },
    Variant {
        mode: Mode::Flat,
        lighting: Lighting::Lecture,
    },
    Variant {
        mode: Mode::Gouraud,
        lighting: Lighting::Lecture,
    },
];

impl Variant {
    /// The class the variant's images are compared under, and the spec reason when
    /// it is LOOSE.
    fn class(self) -> (Class, Option<&'static str>) {
        match (self.mode, self.lighting) {
            // Polygon mode GL_LINE: every edge is a line segment.
            (Mode::Wire | Mode::WireCull, _) => (Class::Loose, Some(reasons::POLYGON_LINE)),
            // One colour per polygon sent with glColor3d: the colour is the same
            // 8-bit value on both sides and coverage is exact.
            (Mode::Flat, Lighting::Lecture) => (Class::Exact, None),
            // Lit colours (evaluated in floating point per vertex) and interpolated
            // colours round to 8 bits as each implementation's arithmetic gives.
            _ => (Class::Shaded, None),
        }
    }

    /// What the variant draws, for the `about:` line.
    fn describe(self) -> String {
        let (class, _) = self.class();
        match (self.mode, self.lighting) {
            (Mode::Wire, _) => "wireframe, every polygon edge, no depth test (polygon mode \
                GL_LINE: lines, GL 1.5 section 3.4.1, hence LOOSE)"
                .to_string(),
            (Mode::WireCull, _) => "wireframe with back faces culled (polygon mode GL_LINE: \
                lines, GL 1.5 section 3.4.1, hence LOOSE)"
                .to_string(),
            (mode, Lighting::Gl) => format!(
                "{mode} shading, z-buffer, back faces culled, GL lighting (GL 1.5 section \
                 2.14.1) with one GL light a scene light (lit colours, hence {class})"
            ),
            (mode, Lighting::Lecture) => format!(
                "{mode} shading, z-buffer, back faces culled, the lecture's colours sent with \
                 glColor3d, lighting off ({})",
                if class == Class::Exact {
                    "one colour a polygon, hence EXACT"
                } else {
                    "interpolated colours, hence SHADED"
                }
            ),
        }
    }
}

/// Parses the compiled-in scene `file`, resolving its object files in [`OBJECTS`].
fn load(file: &str, text: &str) -> Result<Scene, String> {
    let path = PathBuf::from(FOLDER).join(file);
    lecture::parse_scene(text, &path, |p: &Path| {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        OBJECTS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, t)| t.as_bytes().to_vec())
            .ok_or_else(|| {
                std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    format!("{} is not compiled into the corpus generator", p.display()),
                )
            })
    })
    .map_err(|e| e.to_string())
}

/// Renders `scene` on minigl through a [`Recorder`] and returns the stream text.
fn record(scene: &Scene, v: Variant) -> Result<String, String> {
    let opts = RenderOptions {
        mode: v.mode,
        lighting: v.lighting,
        light_at: LightAt::Infinity,
        width: SIZE,
        height: SIZE,
    };
    let ctx = Context::new(SIZE, SIZE).map_err(|e| e.to_string())?;
    let mut rec = Recorder::new(ctx);
    lecture::render(scene, &opts, &mut rec).map_err(|e| e.to_string())?;
    let (mut ctx, stream) = rec.finish(SIZE, SIZE);
    if let Some(u) = ctx.unmodelled() {
        return Err(u.to_string());
    }
    let error = ctx.get_error();
    if error != GL_NO_ERROR {
        return Err(format!("GL error {error:#x} while rendering"));
    }
    Ok(glt::write(&stream))
}

/// The case of scene `stem` (from `file`) in variant `v`, with the recorded `body`.
fn case(stem: &str, file: &str, v: Variant, body: &str) -> GenCase {
    let (class, reason) = v.class();
    let mut text = String::new();
    let _ = writeln!(text, "# class: {class}");
    let _ = writeln!(
        text,
        "# about: the lecture scene {FOLDER}/{file}, {}, recorded from \
         minigl::lecture::render at {SIZE}x{SIZE} (the centre of the scene's view), as \
         `minigl render {file} --mode {} --lighting {} --size {SIZE}x{SIZE} --emit-glt` writes it",
        v.describe(),
        v.mode,
        v.lighting,
    );
    if let Some(r) = reason {
        let _ = writeln!(text, "# reason: {r}");
    }
    text.push_str(body);
    GenCase {
        name: format!("lecture/{stem}-{}-{}", v.mode, v.lighting),
        class,
        text,
    }
}

/// Every lecture scene case. A scene that fails to load or render is reported on
/// standard error and left out (the tests require every scene's cases).
pub fn cases() -> Vec<GenCase> {
    let mut out = Vec::new();
    for (file, text) in SCENES {
        let stem = file.trim_end_matches(".scn");
        let scene = match load(file, text) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("minigl gen-corpus: lecture scene {file}: {e}");
                continue;
            }
        };
        let mut scene_cases = Vec::new();
        let mut extras = false;
        for v in REQUIRED {
            match record(&scene, v) {
                Ok(body) => {
                    if v.mode == Mode::Gouraud {
                        extras = body.len() <= EXTRA_MODES_MAX_BYTES;
                    }
                    scene_cases.push(case(stem, file, v, &body));
                }
                Err(e) => eprintln!(
                    "minigl gen-corpus: lecture scene {file} ({} {}): {e}",
                    v.mode, v.lighting
                ),
            }
        }
        if extras {
            for v in EXTRA {
                match record(&scene, v) {
                    Ok(body) => scene_cases.push(case(stem, file, v, &body)),
                    Err(e) => eprintln!(
                        "minigl gen-corpus: lecture scene {file} ({} {}): {e}",
                        v.mode, v.lighting
                    ),
                }
            }
        }
        out.extend(scene_cases);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_dir() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenes")
    }

    fn listed(ext: &str) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(scene_dir())
            .expect("examples/scenes")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().to_string())
            .filter(|n| n.ends_with(ext))
            .collect();
        names.sort();
        names
    }

    #[test]
    fn the_compiled_in_files_are_the_example_scenes() {
        let scenes: Vec<String> = SCENES.iter().map(|(n, _)| n.to_string()).collect();
        assert_eq!(scenes, listed(".scn"));
        let objects: Vec<String> = OBJECTS.iter().map(|(n, _)| n.to_string()).collect();
        assert_eq!(objects, listed(".des"));
        for (name, text) in SCENES.iter().chain(OBJECTS) {
            let on_disk = std::fs::read_to_string(scene_dir().join(name)).unwrap();
            assert_eq!(*text, on_disk, "{name}");
        }
    }

    #[test]
    fn every_scene_has_its_gl_lighting_cases_and_small_scenes_every_mode() {
        let cases = cases();
        for (file, _) in SCENES {
            let stem = file.trim_end_matches(".scn");
            let has = |v: &str| {
                cases
                    .iter()
                    .any(|c| c.name == format!("lecture/{stem}-{v}"))
            };
            assert!(has("flat-gl"), "{stem} flat");
            assert!(has("gouraud-gl"), "{stem} gouraud");
            let gouraud = cases
                .iter()
                .find(|c| c.name == format!("lecture/{stem}-gouraud-gl"))
                .unwrap();
            let small = gouraud.text.len() < EXTRA_MODES_MAX_BYTES;
            for v in ["wire-gl", "wire-cull-gl", "flat-lecture", "gouraud-lecture"] {
                assert_eq!(has(v), small, "{stem} {v}");
            }
        }
        // The small scenes are at least the lecture's pyramid and the cube.
        assert!(cases.iter().any(|c| c.name == "lecture/pyramid-wire-gl"));
        assert!(cases.iter().any(|c| c.name == "lecture/cube-wire-cull-gl"));
    }

    #[test]
    fn classes_follow_the_primitives_drawn() {
        for c in cases() {
            let expected = if c.name.contains("-wire") {
                Class::Loose
            } else if c.name.ends_with("-flat-lecture") {
                Class::Exact
            } else {
                Class::Shaded
            };
            assert_eq!(c.class, expected, "{}", c.name);
            let header = crate::case::parse_header(&c.text, &c.name).unwrap();
            assert_eq!(header.class, expected);
            assert_eq!(
                header.reason.is_some(),
                expected == Class::Loose,
                "{}",
                c.name
            );
        }
    }

    #[test]
    fn the_streams_parse_and_carry_the_scene_calls() {
        for c in cases() {
            let stream = glt::parse(&c.text, &c.name).unwrap_or_else(|e| panic!("{}: {e}", c.name));
            assert_eq!((stream.width, stream.height), (SIZE, SIZE));
            let names: Vec<&str> = stream.calls.iter().map(|k| k.func.name).collect();
            assert!(names.contains(&"glFrustum"), "{}", c.name);
            assert!(names.contains(&"glVertex3d"), "{}", c.name);
            let lit = names.contains(&"glLightfv");
            assert_eq!(
                lit,
                c.name.ends_with("-gl") && !c.name.contains("-wire"),
                "{}",
                c.name
            );
        }
    }
}
