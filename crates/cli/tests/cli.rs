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
        assert!(dir.join(format!("rep/img/a~2Fquad.{suffix}.png")).exists());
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
    // Two unmodelled functions (and an unmodelled capability) are listed together,
    // each at its file:line:col, under one count.
    std::fs::write(
        dir.join("v.glt"),
        "glClear GL_COLOR_BUFFER_BIT\nglFogf GL_FOG_DENSITY 0.5\nglEnable GL_FOG\n  glTexImage2D 1 2\n",
    )
    .unwrap();
    let r = minigl(&["render", "v.glt", "-o", "v.png"], &dir);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        stderr(&r),
        "minigl: v.glt: 3 calls are outside the modelled subset:\n  \
         v.glt:2:1: glFogf\n  v.glt:3:1: glEnable(GL_FOG)\n  v.glt:4:3: glTexImage2D\n"
    );
    assert!(!dir.join("v.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Writes the pyramid scene and its object file into `dir`.
fn pyramid_files(dir: &Path) -> PathBuf {
    for f in ["pyramid.scn", "pyramid.des"] {
        std::fs::copy(repo().join("examples/scenes").join(f), dir.join(f)).unwrap();
    }
    dir.join("pyramid.scn")
}

#[test]
fn phong_on_mesa_is_refused_before_any_work() {
    let dir = scratch("phong-mesa");
    pyramid_files(&dir);
    let r = minigl(
        &[
            "render",
            "pyramid.scn",
            "--mode",
            "phong",
            "--mesa",
            "-o",
            "p.png",
        ],
        &dir,
    );
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    let e = stderr(&r);
    assert!(e.contains("Phong shading is minigl's own extension"), "{e}");
    assert!(!dir.join("p.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_output_format_is_decided_first_and_nothing_is_written_on_error() {
    let dir = scratch("formats");
    std::fs::write(dir.join("q.glt"), FLAT_CASE).unwrap();
    for (out, want) in [
        ("out.jpg", "cannot write `.jpg` images"),
        ("out", "no file extension"),
        ("missing/out.png", "does not exist"),
    ] {
        let r = minigl(&["render", "q.glt", "-o", out], &dir);
        assert_eq!(r.status.code(), Some(2), "{out}");
        assert!(stderr(&r).contains(want), "{out}: {}", stderr(&r));
        assert!(!dir.join(out).exists(), "{out} was written");
        assert!(
            stdout(&r).is_empty(),
            "{out}: work was done: {}",
            stdout(&r)
        );
    }
    // PNG and PPM both work, with the same pixels.
    let png = minigl(&["render", "q.glt", "-o", "q.png"], &dir);
    assert!(png.status.success(), "{}", stderr(&png));
    let ppm = minigl(&["render", "q.glt", "-o", "q.ppm"], &dir);
    assert!(ppm.status.success(), "{}", stderr(&ppm));
    let bytes = std::fs::read(dir.join("q.ppm")).unwrap();
    assert!(bytes.starts_with(b"P6\n8 8\n255\n"));
    let rgb = &bytes[b"P6\n8 8\n255\n".len()..];
    let img = image::open(dir.join("q.png")).unwrap().to_rgba8();
    let want: Vec<u8> = img.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect();
    assert_eq!(rgb, want.as_slice());
    // An unwritable folder is found before the work.
    let ro = dir.join("ro");
    std::fs::create_dir_all(&ro).unwrap();
    let mut perm = std::fs::metadata(&ro).unwrap().permissions();
    perm.set_readonly(true);
    std::fs::set_permissions(&ro, perm).unwrap();
    let probe = std::fs::File::create(ro.join("probe"));
    if probe.is_err() {
        // Not running as a user who ignores permissions.
        let r = minigl(&["render", "q.glt", "-o", "ro/q.png"], &dir);
        assert_eq!(r.status.code(), Some(2));
        assert!(stderr(&r).contains("cannot write here"), "{}", stderr(&r));
        assert!(stdout(&r).is_empty(), "the stream ran: {}", stdout(&r));
    }
    let mut perm = std::fs::metadata(&ro).unwrap().permissions();
    #[allow(clippy::permissions_set_readonly_false)]
    perm.set_readonly(false);
    std::fs::set_permissions(&ro, perm).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_object_file_is_not_parsed_as_a_stream() {
    let dir = scratch("des");
    pyramid_files(&dir);
    let r = minigl(&["render", "pyramid.des", "-o", "p.png"], &dir);
    assert_eq!(r.status.code(), Some(2));
    let e = stderr(&r);
    assert!(
        e.contains("lecture object file") && e.contains(".scn"),
        "{e}"
    );
    assert!(!e.contains("unknown function"), "{e}");
    // Content decides for other names: a scene called `view.txt` renders as a scene.
    std::fs::copy(dir.join("pyramid.scn"), dir.join("view.txt")).unwrap();
    let r = minigl(
        &["render", "view.txt", "--size", "32x32", "-o", "v.png"],
        &dir,
    );
    assert!(r.status.success(), "{}", stderr(&r));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_filter_that_matches_nothing_says_so() {
    let dir = scratch("filter");
    let r = minigl(
        &["conformance", "--golden-only", "--filter", "no-such-case"],
        &dir,
    );
    assert_eq!(r.status.code(), Some(2));
    let e = stderr(&r);
    assert!(e.contains("no case matched --filter `no-such-case`"), "{e}");
    assert!(e.contains("built-in corpus"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unwritable_report_is_found_before_the_run() {
    let dir = scratch("report");
    std::fs::write(dir.join("file"), "not a folder").unwrap();
    let r = minigl(
        &["conformance", "--golden-only", "--report", "file/sub"],
        &dir,
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("--report file/sub"), "{}", stderr(&r));
    assert!(
        !stdout(&r).contains("passed"),
        "the corpus ran: {}",
        stdout(&r)
    );
    let b = minigl(
        &[
            "bench",
            "--no-mesa",
            "--frames",
            "1",
            "--filter",
            "W1",
            "--report",
            "file/sub",
        ],
        &dir,
    );
    assert_eq!(b.status.code(), Some(2));
    assert!(stderr(&b).contains("--report file/sub"), "{}", stderr(&b));
    assert!(!stderr(&b).contains("[1/"), "the bench ran: {}", stderr(&b));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_options_are_checked_and_progress_is_shown() {
    let dir = scratch("bench");
    let zero = minigl(&["bench", "--frames", "0"], &dir);
    assert_eq!(zero.status.code(), Some(2));
    assert!(stderr(&zero).contains("--frames"), "{}", stderr(&zero));
    let slow = minigl(&["bench", "--profile", "slow"], &dir);
    assert_eq!(slow.status.code(), Some(2));
    let e = stderr(&slow);
    assert!(
        e.contains("invalid value 'slow'") && e.contains("exact"),
        "{e}"
    );
    let none = minigl(&["bench", "--filter", "W9"], &dir);
    assert_eq!(none.status.code(), Some(2));
    assert!(
        stderr(&none).contains("no workload matched --filter `W9`"),
        "{}",
        stderr(&none)
    );
    // W1 on minigl only: one progress line per renderer run (stderr is not a terminal
    // here), then the table with its legend.
    let ok = minigl(
        &[
            "bench",
            "--no-mesa",
            "--frames",
            "1",
            "--filter",
            "W1",
            "--profile",
            "fast",
        ],
        &dir,
    );
    assert!(ok.status.success(), "{}", stderr(&ok));
    let e = stderr(&ok);
    assert!(e.contains("minigl bench: [1/1] W1 minigl fast ×1"), "{e}");
    let out = stdout(&ok);
    assert!(out.contains("thr: threads"), "{out}");
    assert!(out.contains("×llvm0: time relative to llvmpipe"), "{out}");
    assert!(out.contains("def = the driver's default"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn one_prefix_on_errors() {
    let dir = scratch("prefix");
    std::fs::write(dir.join("u.glt"), "glBegin GL_TRIANGLES\nglTexImage2D\n").unwrap();
    let r = minigl(&["render", "u.glt", "-o", "u.png"], &dir);
    assert_eq!(r.status.code(), Some(2));
    let e = stderr(&r);
    assert!(e.starts_with("minigl: "), "{e}");
    assert!(!e.contains("minigl: minigl:"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn outside_a_checkout_the_bare_command_writes_nothing() {
    let dir = scratch("bare");
    let r = minigl(&[], &dir);
    assert_eq!(r.status.code(), Some(2));
    assert!(
        !dir.join("out").exists(),
        "the demos were written outside a checkout"
    );
    let e = stderr(&r);
    assert!(e.contains("minigl demos --out DIR"), "{e}");
    let help = minigl(&["--help"], &dir);
    assert!(stdout(&help).contains("With no command, inside a minigl checkout"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_built_in_corpus_runs_from_any_folder() {
    // From a folder with nothing in it, against the goldens built into the binary.
    let dir = scratch("anywhere");
    let r = minigl(
        &["conformance", "--golden-only", "--filter", "depth/func-"],
        &dir,
    );
    let out = stdout(&r);
    assert!(r.status.success(), "{out}{}", stderr(&r));
    let last = out.lines().last().unwrap_or("");
    assert!(
        last.ends_with(" passed, 0 failed") && !last.starts_with("0 "),
        "{out}"
    );
    assert!(out.contains("from the built-in corpus"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}
