//! The lecture's examples, built into the library so that programs (the `minigl`
//! command's demos, the bench, the conformance generators) find them from any directory:
//! the example scenes of `examples/scenes/`, and the lecture's OpenGL sample — its lit
//! cube — as call streams (`examples/lecture-cube-*.glt`, the calls of
//! `examples/lecture_cube.rs`).

use super::{parse_scene, Scene, SceneError};
use std::path::Path;

/// Every file of `examples/scenes/` by file name, with its text: the scenes (`.scn`)
/// and the object files (`.des`) they name.
pub const FILES: &[(&str, &str)] = &[
    ("cube.scn", include_str!("../../examples/scenes/cube.scn")),
    ("multi.scn", include_str!("../../examples/scenes/multi.scn")),
    (
        "pyramid.scn",
        include_str!("../../examples/scenes/pyramid.scn"),
    ),
    (
        "sphere.scn",
        include_str!("../../examples/scenes/sphere.scn"),
    ),
    ("torus.scn", include_str!("../../examples/scenes/torus.scn")),
    ("cube.des", include_str!("../../examples/scenes/cube.des")),
    ("floor.des", include_str!("../../examples/scenes/floor.des")),
    (
        "pyramid.des",
        include_str!("../../examples/scenes/pyramid.des"),
    ),
    (
        "sphere.des",
        include_str!("../../examples/scenes/sphere.des"),
    ),
    ("torus.des", include_str!("../../examples/scenes/torus.des")),
];

/// The lecture's OpenGL sample as `.glt` streams, by file name: the lit cube with
/// `glShadeModel(GL_FLAT)` and with `GL_SMOOTH`.
pub const STREAMS: &[(&str, &str)] = &[
    (
        "lecture-cube-flat.glt",
        include_str!("../../examples/lecture-cube-flat.glt"),
    ),
    (
        "lecture-cube-smooth.glt",
        include_str!("../../examples/lecture-cube-smooth.glt"),
    ),
];

/// The folder the example files are named in (in parse errors).
pub const FOLDER: &str = "examples/scenes";

/// The text of the example file `name` (`"pyramid.scn"`), if there is one.
pub fn text(name: &str) -> Option<&'static str> {
    FILES.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// The names of the example scenes (`.scn` files), in alphabetical order.
pub fn scene_names() -> impl Iterator<Item = &'static str> {
    FILES
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| n.ends_with(".scn"))
}

/// Parses the example scene `name` (`"pyramid.scn"`) and the object files it names,
/// all from the built-in copies; errors name `examples/scenes/<file>:line:col`.
pub fn scene(name: &str) -> Result<Scene, SceneError> {
    let folder = Path::new(FOLDER);
    let Some(body) = text(name) else {
        let names: Vec<&str> = scene_names().collect();
        return Err(SceneError {
            file: folder.join(name),
            line: 0,
            col: 0,
            message: format!("no such example scene (there are {})", names.join(", ")),
        });
    };
    parse_scene(body, &folder.join(name), |p| {
        let file = p.file_name().and_then(|f| f.to_str()).unwrap_or("");
        text(file).map(|t| t.as_bytes().to_vec()).ok_or_else(|| {
            std::io::Error::new(std::io::ErrorKind::NotFound, "no such example object file")
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_file_of_the_folder_is_built_in_and_identical() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(FOLDER);
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        on_disk.sort();
        let mut built_in: Vec<String> = FILES.iter().map(|(n, _)| n.to_string()).collect();
        built_in.sort();
        assert_eq!(on_disk, built_in);
        for (name, body) in FILES {
            assert_eq!(
                std::fs::read_to_string(dir.join(name)).unwrap(),
                *body,
                "{name}"
            );
        }
    }

    #[test]
    fn every_scene_parses_and_unknown_names_are_errors() {
        for name in scene_names() {
            let s = scene(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(!s.objects.is_empty(), "{name}");
        }
        let e = scene("nope.scn").unwrap_err().to_string();
        assert!(e.contains("nope.scn"), "{e}");
    }
}
