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
//! The scene and object files are the library's built-in copies
//! ([`minigl::lecture::examples`]), so generation does not depend on the working
//! directory.

use super::{reasons, GenCase};
use crate::compare::Class;
use minigl::gl::GL_NO_ERROR;
use minigl::glt::{self, Recorder};
use minigl::lecture::{self, LightAt, Lighting, Mode, RenderOptions, Scene};
use minigl::{Context, Gl};
use std::fmt::Write as _;

/// The window width and height of every lecture scene case.
pub const SIZE: u32 = 160;

/// Scenes whose GL-lit Gouraud stream is at most this long also get the wire and
/// lecture-lighting cases.
pub const EXTRA_MODES_MAX_BYTES: usize = 150_000;

/// The folder the scene files are named in (in `about:` lines and parse errors).
const FOLDER: &str = lecture::examples::FOLDER;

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

/// The lecture's OpenGL sample, its lit cube, as the library's built-in streams give it
/// (`examples/lecture-cube-{flat,smooth}.glt`), with the case header in front.
fn sample_cases() -> Vec<GenCase> {
    lecture::examples::STREAMS
        .iter()
        .map(|(file, body)| {
            let stem = file.trim_start_matches("lecture-").trim_end_matches(".glt");
            let shade = if stem.ends_with("flat") {
                "GL_FLAT"
            } else {
                "GL_SMOOTH"
            };
            let text = format!(
                "# class: SHADED\n# about: the lecture's OpenGL sample: the lit cube, one normal \
                 per face, glShadeModel({shade}), as the lecture gives it (examples/{file}; lit \
                 colours, hence SHADED)\n{body}"
            );
            GenCase {
                name: format!("lecture/{stem}"),
                class: Class::Shaded,
                text,
            }
        })
        .collect()
}

/// Every lecture case: the lecture's OpenGL sample, and every example scene. A scene
/// that fails to load or render is reported on standard error and left out (the tests
/// require every scene's cases).
pub fn cases() -> Vec<GenCase> {
    let mut out = sample_cases();
    out.extend(scene_cases());
    out
}

/// The cases of every example scene.
fn scene_cases() -> Vec<GenCase> {
    let mut out = Vec::new();
    for file in lecture::examples::scene_names() {
        let stem = file.trim_end_matches(".scn");
        let scene = match lecture::examples::scene(file) {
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

    #[test]
    fn every_scene_has_its_gl_lighting_cases_and_small_scenes_every_mode() {
        let cases = cases();
        for file in lecture::examples::scene_names() {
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
    fn the_sample_cases_are_the_built_in_streams_with_a_header() {
        let cases = sample_cases();
        assert_eq!(cases.len(), 2);
        for (c, (file, body)) in cases.iter().zip(lecture::examples::STREAMS) {
            let header = crate::case::parse_header(&c.text, &c.name).unwrap();
            assert_eq!(header.class, Class::Shaded);
            assert!(header.about.contains(file), "{}", header.about);
            let rest = c.text.splitn(3, '\n').nth(2).unwrap();
            assert_eq!(rest, *body, "{}", c.name);
        }
        assert_eq!(cases[0].name, "lecture/cube-flat");
        assert_eq!(cases[1].name, "lecture/cube-smooth");
    }

    #[test]
    fn the_streams_parse_and_carry_the_scene_calls() {
        for c in scene_cases() {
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
