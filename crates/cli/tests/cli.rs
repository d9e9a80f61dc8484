//! The `minigl` binary: exit codes, the closing line of `conformance`, error messages.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn minigl(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_minigl"))
        .args(args)
        .current_dir(dir)
        .env_remove("CI")
        .output()
        .expect("the minigl binary runs")
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("minigl-cli-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const FLAT_CASE: &str = "# class: EXACT\n# about: a flat quad\n@size 8 8\n\
    glClearColor 0.2 0.2 0.2 1\nglClear GL_COLOR_BUFFER_BIT\n\
    glColor3f 1 0 0\nglBegin GL_QUADS\nglVertex2f -0.5 -0.5\nglVertex2f 0.5 -0.5\n\
    glVertex2f 0.5 0.5\nglVertex2f -0.5 0.5\nglEnd\nglGetError\n";

/// A one-case corpus with goldens written by minigl itself (`render`), then one golden
/// pixel changed: the first run passes, the second fails with exit code 1.
#[test]
fn conformance_closing_line_and_exit_code() {
    let dir = scratch("closing");
    std::fs::create_dir_all(dir.join("cases/a")).unwrap();
    std::fs::create_dir_all(dir.join("golden/a")).unwrap();
    std::fs::write(dir.join("cases/a/quad.glt"), FLAT_CASE).unwrap();
    let r = minigl(
        &["render", "cases/a/quad.glt", "-o", "golden/a/quad.png"],
        &dir,
    );
    assert!(r.status.success(), "{}", stderr(&r));
    std::fs::write(dir.join("golden/a/quad.txt"), stdout(&r)).unwrap();
    assert_eq!(stdout(&r), "13: glGetError -> GL_NO_ERROR\n");

    let ok = minigl(
        &[
            "conformance",
            "--golden-only",
            "--cases",
            "cases",
            "--golden",
            "golden",
        ],
        &dir,
    );
    let out = stdout(&ok);
    assert_eq!(out.lines().last(), Some("1 passed, 0 failed"), "{out}");
    assert!(ok.status.success());

    let mut img = image::open(dir.join("golden/a/quad.png"))
        .unwrap()
        .to_rgba8();
    img.put_pixel(4, 4, image::Rgba([254, 0, 0, 255]));
    img.save(dir.join("golden/a/quad.png")).unwrap();
    let bad = minigl(
        &[
            "conformance",
            "--golden-only",
            "--cases",
            "cases",
            "--golden",
            "golden",
            "--report",
            "rep",
        ],
        &dir,
    );
    let out = stdout(&bad);
    assert_eq!(out.lines().last(), Some("0 passed, 1 failed"), "{out}");
    assert!(out.contains("FAIL  EXACT  a/quad"), "{out}");
    assert_eq!(bad.status.code(), Some(1));
    let html = std::fs::read_to_string(dir.join("rep/index.html")).unwrap();
    assert!(html.contains("a/quad") && html.contains("FAIL"));
    for suffix in ["minigl", "mesa", "diff"] {
        assert!(dir.join(format!("rep/img/a__quad.{suffix}.png")).exists());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn conformance_without_goldens_fails_and_names_the_file() {
    let dir = scratch("nogolden");
    std::fs::create_dir_all(dir.join("cases")).unwrap();
    std::fs::write(dir.join("cases/q.glt"), FLAT_CASE).unwrap();
    let r = minigl(
        &[
            "conformance",
            "--golden-only",
            "--cases",
            "cases",
            "--golden",
            "golden",
        ],
        &dir,
    );
    let out = stdout(&r);
    assert_eq!(out.lines().last(), Some("0 passed, 1 failed"), "{out}");
    assert!(out.contains("golden/q.png"), "{out}");
    assert_eq!(r.status.code(), Some(1));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_case_without_a_class_is_an_error_naming_the_file() {
    let dir = scratch("noclass");
    std::fs::create_dir_all(dir.join("cases")).unwrap();
    std::fs::write(dir.join("cases/x.glt"), "# about: nothing\nglFlush\n").unwrap();
    let r = minigl(
        &[
            "conformance",
            "--golden-only",
            "--cases",
            "cases",
            "--golden",
            "golden",
        ],
        &dir,
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(
        stderr(&r).contains("x.glt:1:1: missing `# class"),
        "{}",
        stderr(&r)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn render_reports_parse_errors_with_file_line_and_column() {
    let dir = scratch("render");
    std::fs::write(
        dir.join("bad.glt"),
        "glBegin GL_TRIANGLES\nglVertex3f 1 2\n",
    )
    .unwrap();
    let r = minigl(&["render", "bad.glt", "-o", "bad.png"], &dir);
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("bad.glt:2:"), "{}", stderr(&r));
    assert!(!dir.join("bad.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn render_a_scene_and_emit_its_stream() {
    let dir = scratch("scene");
    let scn = repo().join("examples/scenes/pyramid.scn");
    let r = minigl(
        &[
            "render",
            scn.to_str().unwrap(),
            "--mode",
            "flat",
            "--size",
            "64x48",
            "--emit-glt",
            "p.glt",
            "-o",
            "p.png",
        ],
        &dir,
    );
    assert!(r.status.success(), "{}", stderr(&r));
    let img = image::open(dir.join("p.png")).unwrap();
    assert_eq!((img.width(), img.height()), (64, 48));
    // The emitted stream replays to the same image.
    let again = minigl(&["render", "p.glt", "-o", "q.png"], &dir);
    assert!(again.status.success(), "{}", stderr(&again));
    let a = image::open(dir.join("p.png")).unwrap().to_rgba8();
    let b = image::open(dir.join("q.png")).unwrap().to_rgba8();
    assert_eq!(a, b);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn demos_write_every_image() {
    let dir = scratch("demos");
    let r = minigl(&["demos", "--out", "o", "--no-mesa"], &dir);
    assert!(r.status.success(), "{}", stderr(&r));
    let out = stdout(&r);
    for name in [
        "cube-flat.png",
        "cube-smooth.png",
        "pyramid-wire.png",
        "pyramid-wire-cull.png",
        "pyramid-flat.png",
        "pyramid-gouraud.png",
        "pyramid-phong.png",
        "sphere-flat-gouraud-phong.png",
    ] {
        assert!(dir.join("o").join(name).exists(), "{name}");
        assert!(out.contains(name), "{out}");
    }
    assert!(out.contains("o/cube-flat.png  256x256"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn gen_corpus_check_sees_a_changed_file() {
    let dir = scratch("gen");
    let w = minigl(&["gen-corpus", "--out", "c"], &dir);
    assert!(w.status.success(), "{}", stderr(&w));
    let ok = minigl(&["gen-corpus", "--out", "c", "--check"], &dir);
    assert!(ok.status.success(), "{}", stdout(&ok));
    std::fs::write(dir.join("c/depth/func-less.glt"), "# changed\n").unwrap();
    std::fs::write(dir.join("c/depth/extra.glt"), "# stale\n").unwrap();
    let bad = minigl(&["gen-corpus", "--out", "c", "--check"], &dir);
    assert_eq!(bad.status.code(), Some(1));
    let out = stdout(&bad);
    assert!(out.contains("func-less.glt: differs"), "{out}");
    assert!(out.contains("extra.glt: no longer generated"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_memory_probe_measures_the_framebuffer_in_a_process_of_its_own() {
    let o = minigl(&["bench", "--memory-probe", "W3"], &repo());
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let fields: Vec<&str> = out.split_whitespace().collect();
    assert_eq!(fields.len(), 3, "{out}");
    assert_eq!(fields[0], "memory", "{out}");
    let peak: u64 = fields[1].parse().unwrap();
    let fb: u64 = fields[2].parse().unwrap();
    // W3's 1024² context: RGBA8 colour and 32-bit depth words, every page touched.
    assert_eq!(fb, 1024 * 1024 * 8);
    assert!(peak >= fb * 9 / 10, "{out}");
    let bad = minigl(&["bench", "--memory-probe", "W9"], &repo());
    assert!(!bad.status.success());
    assert!(
        stderr(&bad).contains("unknown workload \"W9\""),
        "{}",
        stderr(&bad)
    );
}

/// A refused stream reads like a parse error (one `minigl:` prefix, `file:line:col`)
/// and lists every unmodelled call at once, with a count.
#[test]
fn replay_refusals_list_every_unmodelled_call_once_prefixed() {
    let dir = scratch("refusal");
    std::fs::write(
        dir.join("t.glt"),
        "glClear GL_COLOR_BUFFER_BIT\nglEnable GL_TEXTURE_2D\nglEnable GL_FOG\n",
    )
    .unwrap();
    let r = minigl(&["render", "t.glt", "-o", "t.png"], &dir);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        stderr(&r),
        "minigl: t.glt: 2 calls are outside the modelled subset:\n  \
         t.glt:2:1: glEnable(GL_TEXTURE_2D)\n  t.glt:3:1: glEnable(GL_FOG)\n"
    );
    std::fs::write(
        dir.join("u.glt"),
        "glClear GL_COLOR_BUFFER_BIT\n glTexImage2D 1 2\n",
    )
    .unwrap();
    let r = minigl(&["render", "u.glt", "-o", "u.png"], &dir);
    assert_eq!(
        stderr(&r),
        "minigl: u.glt:2:2: glTexImage2D is outside the modelled subset\n"
    );
}
