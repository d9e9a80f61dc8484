//! PyOpenGL (from PyPI) with `PYOPENGL_PLATFORM=osmesa` renders `python/lit_scene.py` on
//! minigl, found as `libOSMesa.so` first on `LD_LIBRARY_PATH`, byte for byte as on Mesa's
//! OSMesa. The scene's sphere comes from the system's libGLU, whose GL calls resolve to
//! whichever library provides `libOSMesa.so`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn run_scene(out: &Path, lib_dir: Option<&Path>) -> String {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/lit_scene.py");
    let mut cmd = Command::new("python3");
    cmd.arg(script).arg(out).env("PYOPENGL_PLATFORM", "osmesa");
    cmd.env("MINIGL_QUIET", "1")
        .env("GALLIUM_DRIVER", "llvmpipe");
    match lib_dir {
        Some(d) => cmd.env("LD_LIBRARY_PATH", d),
        None => cmd.env_remove("LD_LIBRARY_PATH"),
    };
    let o = cmd.output().expect("python3");
    assert!(
        o.status.success(),
        "python3 lit_scene.py failed (PyOpenGL is installed with `pip install PyOpenGL`):\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).trim().to_string()
}

#[test]
fn pyopengl_renders_the_lit_scene_as_mesa_does() {
    let deps = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf();
    let dir: PathBuf = std::env::temp_dir().join(format!("minigl-pyopengl-{}", std::process::id()));
    let lib = dir.join("lib");
    std::fs::create_dir_all(&lib).unwrap();
    for name in ["libOSMesa.so", "libOSMesa.so.8"] {
        let link = lib.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(deps.join("libminigl_c.so"), &link).unwrap();
    }
    let (mesa, ours) = (dir.join("mesa.rgba"), dir.join("minigl.rgba"));
    let mesa_renderer = run_scene(&mesa, None);
    let our_renderer = run_scene(&ours, Some(&lib));
    assert!(mesa_renderer.starts_with("llvmpipe"), "{mesa_renderer}");
    assert_eq!(our_renderer, minigl_c::strings::RENDERER);
    let (a, b) = (std::fs::read(&mesa).unwrap(), std::fs::read(&ours).unwrap());
    assert_eq!(a.len(), 96 * 72 * 4);
    let lit = a.chunks(4).filter(|p| p[0] > 100 && p[1] < 100).count();
    assert!(lit > 500, "the sphere is drawn ({lit} red pixels)");
    let differing = a.chunks(4).zip(b.chunks(4)).filter(|(x, y)| x != y).count();
    assert_eq!(differing, 0, "{differing} pixels differ from Mesa's");
    std::fs::remove_dir_all(&dir).ok();
}
