//! The C programs of `examples/c/`, compiled with the system compiler and run three ways:
//!
//! - **reference**: built against real Mesa and run on it (OSMesa programs on
//!   `libOSMesa`; GLUT programs on freeglut under Xvfb, their frames taken by the
//!   preloaded `tests/c/capture.c` at the points minigl's headless GLUT takes them);
//! - **preloaded**: the same binary with `LD_PRELOAD=libminigl_c.so`, no display;
//! - **linked**: built with minigl's own headers against `libminigl_c.so` alone, and
//!   again with the system's headers (both must match).
//!
//! Every frame of the two minigl runs is compared with the reference under the class
//! the program's first line names (`/* minigl-test: KIND CLASS key=value… */`, classes
//! as in the conformance corpus). Keys: `bg=R,G,B` the clear colour (for coverage),
//! `frames=N` GLUT frames, `glu=system` link the system's libGLU before minigl in the
//! linked build (libGLU's functions run, their GL calls on minigl), `stdout=same` the
//! program's output must equal the reference's, `needs=F,…` features whose functions
//! must be modelled for the program to run (it is skipped, saying so, while one of
//! them is a reporting stub).
//!
//! The table of results is printed and written to `target/c-programs.md`.

use image::RgbaImage;
use minigl_conformance::compare::{compare, Class};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Longest a reference program may run (freeglut never exits by itself).
const RUN_LIMIT: Duration = Duration::from_secs(30);

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The directory holding the `libminigl_c.so` cargo built for this test run (`deps/`
/// beside the test binary: `cargo test` does not copy it up to the profile directory).
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().to_path_buf()
}

#[derive(Debug, Clone)]
struct Program {
    name: String,
    path: PathBuf,
    glut: bool,
    class: Class,
    bg: [u8; 4],
    frames: usize,
    system_glu: bool,
    same_stdout: bool,
    needs: Vec<String>,
}

fn parse_program(path: &Path) -> Option<Program> {
    let text = std::fs::read_to_string(path).ok()?;
    let first = text.lines().next()?;
    let meta = first.strip_prefix("/* minigl-test:")?.strip_suffix("*/")?;
    let mut words = meta.split_whitespace();
    let kind = words.next()?;
    let class = match words.next()? {
        "EXACT" => Class::Exact,
        "SHADED" => Class::Shaded,
        "LOOSE" => Class::Loose,
        other => panic!("{}: unknown class {other}", path.display()),
    };
    let mut p = Program {
        name: path.file_stem()?.to_string_lossy().into_owned(),
        path: path.to_path_buf(),
        glut: kind == "glut",
        class,
        bg: [0, 0, 0, 255],
        frames: 1,
        system_glu: false,
        same_stdout: false,
        needs: Vec::new(),
    };
    for w in words {
        let (k, v) = w.split_once('=').unwrap_or((w, ""));
        match k {
            "bg" => {
                let c: Vec<u8> = v.split(',').map(|x| x.parse().unwrap()).collect();
                p.bg = [c[0], c[1], c[2], 255];
            }
            "frames" => p.frames = v.parse().unwrap(),
            "glu" => p.system_glu = v == "system",
            "stdout" => p.same_stdout = v == "same",
            "needs" => p.needs = v.split(',').map(str::to_string).collect(),
            _ => panic!("{}: unknown key {k}", path.display()),
        }
    }
    Some(p)
}

/// The function whose being modelled stands for a feature of `needs=`.
fn feature_function(feature: &str) -> (&'static str, &'static str) {
    match feature {
        "lists" => ("glNewList", "display lists"),
        "arrays" => ("glDrawArrays", "vertex arrays"),
        "quadrics" => ("gluSphere", "GLU quadrics"),
        "shapes" => ("glutSolidSphere", "GLUT shapes"),
        other => panic!("unknown feature {other}"),
    }
}

fn missing_features(p: &Program) -> Vec<&'static str> {
    p.needs
        .iter()
        .map(|f| feature_function(f))
        .filter(|(func, _)| minigl_c::unmodelled::STUBBED.contains(func))
        .map(|(_, what)| what)
        .collect()
}

fn cc(p: &Program, out: &Path, minigl: bool) -> Result<(), String> {
    cc_with(p, out, minigl, true)
}

/// Compiles `p`: against Mesa, or (`minigl`) linked with minigl alone, with minigl's
/// headers (`own_headers`) or the system's.
fn cc_with(p: &Program, out: &Path, minigl: bool, own_headers: bool) -> Result<(), String> {
    let mut cmd = Command::new("cc");
    cmd.arg("-O1").arg("-o").arg(out).arg(&p.path);
    cmd.arg("-I").arg(repo().join("examples/c"));
    if minigl {
        let lib = lib_dir();
        if own_headers {
            cmd.arg("-I").arg(repo().join("crates/capi/include"));
        }
        cmd.arg(format!("-L{}", lib.display()));
        if p.system_glu {
            // libGLU first: its functions are the ones called, and its GL calls
            // resolve to minigl's (libGL, which libGLU needs, comes later).
            cmd.arg("-lGLU");
        }
        cmd.arg("-lminigl_c")
            .arg(format!("-Wl,-rpath,{}", lib.display()));
    } else if p.glut {
        cmd.args(["-lglut", "-lGLU", "-lGL"]);
    } else {
        cmd.args(["-lOSMesa", "-lGLU"]);
    }
    cmd.arg("-lm");
    let o = cmd.output().map_err(|e| format!("cc: {e}"))?;
    if !o.status.success() {
        return Err(format!(
            "cc failed for {}:\n{}",
            out.display(),
            String::from_utf8_lossy(&o.stderr)
        ));
    }
    if minigl && p.system_glu {
        let d = Command::new("readelf").arg("-d").arg(out).output();
        let dynamic = d.map(|d| String::from_utf8_lossy(&d.stdout).into_owned());
        if !dynamic.as_deref().unwrap_or("").contains("[libGLU.so.1]") {
            return Err(format!(
                "{} does not use the system's libGLU",
                out.display()
            ));
        }
    }
    Ok(())
}

/// Runs `cmd` to its end or for [`RUN_LIMIT`]; returns (exit status or None if it was
/// stopped, stdout).
fn run(mut cmd: Command) -> (Option<i32>, String, String) {
    let dir = std::env::temp_dir();
    let stamp = format!("{}-{:?}", std::process::id(), Instant::now());
    let out_path = dir.join(format!(
        "minigl-c-out-{}",
        stamp.replace(|c: char| !c.is_ascii_alphanumeric(), "")
    ));
    let err_path = out_path.with_extension("err");
    cmd.stdout(std::fs::File::create(&out_path).unwrap());
    cmd.stderr(std::fs::File::create(&err_path).unwrap());
    cmd.stdin(Stdio::null());
    // cargo's LD_LIBRARY_PATH names the profile directory, whose libminigl_c.so may be
    // an older build than the one in deps/ the programs are linked with.
    cmd.env_remove("LD_LIBRARY_PATH");
    let mut child: Child = cmd.spawn().expect("spawn");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        if start.elapsed() > RUN_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let out = std::fs::read_to_string(&out_path).unwrap_or_default();
    let err = std::fs::read_to_string(&err_path).unwrap_or_default();
    let _ = std::fs::remove_file(&out_path);
    let _ = std::fs::remove_file(&err_path);
    (status, out, err)
}

/// A frame as RGBA with opaque alpha (frames are compared on colour alone: a GLUT
/// window without `GLUT_ALPHA` has no alpha to compare).
fn read_image(path: &Path) -> Option<RgbaImage> {
    let rgb = image::open(path).ok()?.to_rgb8();
    let mut out = RgbaImage::new(rgb.width(), rgb.height());
    for (x, y, p) in rgb.enumerate_pixels() {
        out.put_pixel(x, y, image::Rgba([p[0], p[1], p[2], 255]));
    }
    Some(out)
}

/// An Xvfb server for the GLUT references, stopped on drop.
struct Xvfb {
    child: Child,
    display: String,
}

impl Xvfb {
    fn start() -> Xvfb {
        let n = 90 + std::process::id() % 200;
        let display = format!(":{n}");
        let child = Command::new("Xvfb")
            .arg(&display)
            .args(["-screen", "0", "1024x768x24", "-nolisten", "tcp"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb (apt-get install xvfb) runs the freeglut references");
        let socket = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
        let start = Instant::now();
        while !socket.exists() && start.elapsed() < Duration::from_secs(10) {
            std::thread::sleep(Duration::from_millis(20));
        }
        assert!(socket.exists(), "Xvfb {display} did not start");
        Xvfb { child, display }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn capture_lib(dir: &Path) -> PathBuf {
    let out = dir.join("libcapture.so");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/capture.c");
    let o = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&out)
        .arg(src)
        .args(["-ldl", "-lglut", "-lGL"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// One run's frames (and stdout).
struct Frames {
    images: Vec<RgbaImage>,
    stdout: String,
}

fn frames_of(
    run: (Option<i32>, String, String),
    dir: &Path,
    prefix: &str,
    ext: &str,
    what: &str,
    want: usize,
    glut: bool,
) -> Result<Frames, String> {
    let (status, stdout, stderr) = run;
    if !glut && status != Some(0) {
        return Err(format!("{what} exited with {status:?}: {stderr}"));
    }
    if glut && status.is_some() && status != Some(0) {
        return Err(format!("{what} exited with {status:?}: {stderr}"));
    }
    let mut images = Vec::new();
    for i in 1..=want {
        let path = if glut {
            dir.join(format!("{prefix}-{i:04}.{ext}"))
        } else {
            dir.join(format!("{prefix}.{ext}"))
        };
        match read_image(&path) {
            Some(img) => images.push(img),
            None if i == 1 => {
                return Err(format!(
                    "{what} wrote no frame {}: {stderr}",
                    path.display()
                ))
            }
            None => break,
        }
        if !glut {
            break;
        }
    }
    Ok(Frames { images, stdout })
}

struct Outcome {
    name: String,
    linked: Result<Vec<usize>, String>,
    preloaded: Result<Vec<usize>, String>,
    skipped: Option<String>,
}

fn check(
    p: &Program,
    reference: &Frames,
    ours: Result<Frames, String>,
) -> Result<Vec<usize>, String> {
    let ours = ours?;
    if ours.images.len() != reference.images.len() {
        return Err(format!(
            "{} frames, the reference has {}",
            ours.images.len(),
            reference.images.len()
        ));
    }
    if p.same_stdout && ours.stdout != reference.stdout {
        return Err(format!(
            "stdout differs:\n--- minigl\n{}--- Mesa\n{}",
            ours.stdout, reference.stdout
        ));
    }
    let mut differing = Vec::new();
    for (i, (a, b)) in ours.images.iter().zip(&reference.images).enumerate() {
        let c = compare(p.class, a, b, p.bg);
        if !c.passed() {
            return Err(format!("frame {}: {}", i + 1, c.failures.join("; ")));
        }
        differing.push(c.metrics.differing);
    }
    Ok(differing)
}

fn run_program(p: &Program, work: &Path, xvfb: Option<&Xvfb>, capture: Option<&Path>) -> Outcome {
    let dir = work.join(&p.name);
    std::fs::create_dir_all(&dir).unwrap();
    let mut outcome = Outcome {
        name: p.name.clone(),
        linked: Err("not run".into()),
        preloaded: Err("not run".into()),
        skipped: None,
    };
    let missing = missing_features(p);
    if !missing.is_empty() {
        outcome.skipped = Some(format!(
            "needs {} (still reporting stubs in minigl)",
            missing.join(", ")
        ));
        return outcome;
    }
    let (mesa_bin, minigl_bin) = (dir.join("mesa"), dir.join("minigl"));
    if let Err(e) = cc(p, &mesa_bin, false) {
        outcome.linked = Err(e.clone());
        outcome.preloaded = Err(e);
        return outcome;
    }
    let lib = lib_dir().join("libminigl_c.so");
    let frames = p.frames.to_string();
    let (ref_prefix, ref_ext) = ("mesa", "ppm");
    let reference = {
        let mut cmd = Command::new(&mesa_bin);
        cmd.current_dir(&dir).env("GALLIUM_DRIVER", "llvmpipe");
        if p.glut {
            let x = xvfb.expect("Xvfb for GLUT programs");
            cmd.env("DISPLAY", &x.display)
                .env("LD_PRELOAD", capture.unwrap())
                .env("CAPTURE_OUTPUT", dir.join("mesa-%04d.ppm"))
                .env("CAPTURE_FRAMES", &frames);
        } else {
            cmd.arg(dir.join("mesa.ppm"));
        }
        frames_of(
            run(cmd),
            &dir,
            ref_prefix,
            ref_ext,
            "the Mesa build",
            p.frames,
            p.glut,
        )
    };
    let reference = match reference {
        Ok(r) => r,
        Err(e) => {
            outcome.linked = Err(format!("reference: {e}"));
            outcome.preloaded = Err(format!("reference: {e}"));
            return outcome;
        }
    };
    let minigl_run = |bin: &Path, prefix: &str, preload: bool| {
        let mut cmd = Command::new(bin);
        cmd.current_dir(&dir)
            .env_remove("DISPLAY")
            .env("MINIGL_QUIET", "1");
        if preload {
            cmd.env("LD_PRELOAD", &lib);
        }
        if p.glut {
            cmd.env("MINIGLUT_OUTPUT", dir.join(format!("{prefix}-%04d.png")))
                .env("MINIGLUT_FRAMES", &frames);
        } else {
            cmd.arg(dir.join(format!("{prefix}.png.ppm")));
        }
        let ext = if p.glut { "png" } else { "png.ppm" };
        frames_of(
            run(cmd),
            &dir,
            prefix,
            ext,
            "the minigl run",
            p.frames,
            p.glut,
        )
    };
    outcome.preloaded = check(p, &reference, minigl_run(&mesa_bin, "preloaded", true));
    outcome.linked = match cc(p, &minigl_bin, true) {
        Ok(()) => check(p, &reference, minigl_run(&minigl_bin, "linked", false)),
        Err(e) => Err(e),
    };
    // Linked again, compiled with the system's headers (Mesa's GL/gl.h, GL/glu.h,
    // freeglut's GL/glut.h): it must match as well.
    let system_bin = dir.join("minigl-system-headers");
    let system = cc_with(p, &system_bin, true, false).and_then(|()| {
        check(
            p,
            &reference,
            minigl_run(&system_bin, "system-headers", false),
        )
    });
    if let (Ok(_), Err(e)) = (&outcome.linked, system) {
        outcome.linked = Err(format!("with the system's headers: {e}"));
    }
    outcome
}

fn cell(r: &Result<Vec<usize>, String>) -> String {
    match r {
        Ok(_) => "yes".into(),
        Err(_) => "FAILS".into(),
    }
}

fn diff_cell(o: &Outcome) -> String {
    let fmt = |r: &Result<Vec<usize>, String>| match r {
        Ok(v) => v
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join("/"),
        Err(_) => "-".into(),
    };
    format!("{} / {}", fmt(&o.linked), fmt(&o.preloaded))
}

#[test]
fn c_programs_match_mesa_linked_and_preloaded() {
    let dir = repo().join("examples/c");
    let mut programs: Vec<Program> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .filter_map(|p| parse_program(&p))
        .collect();
    programs.sort_by(|a, b| a.name.cmp(&b.name));
    let filter = std::env::var("MINIGL_C_FILTER").unwrap_or_default();
    assert!(
        !filter.is_empty() || programs.len() >= 25,
        "{} C programs under examples/c",
        programs.len()
    );
    let work = std::env::temp_dir().join(format!("minigl-c-programs-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let any_glut = programs
        .iter()
        .any(|p| p.glut && missing_features(p).is_empty());
    let xvfb = any_glut.then(Xvfb::start);
    let capture = any_glut.then(|| capture_lib(&work));
    let outcomes: Vec<Outcome> = programs
        .iter()
        .filter(|p| p.name.contains(&filter))
        .map(|p| run_program(p, &work, xvfb.as_ref(), capture.as_deref()))
        .collect();
    let mut table = String::from(
        "| program | linked | preloaded | pixels differing vs Mesa (linked / preloaded, per frame) |\n|---|---|---|---|\n",
    );
    let mut failures = Vec::new();
    for o in &outcomes {
        if let Some(why) = &o.skipped {
            table.push_str(&format!("| {} | skipped | skipped | {why} |\n", o.name));
            continue;
        }
        table.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            o.name,
            cell(&o.linked),
            cell(&o.preloaded),
            diff_cell(o)
        ));
        for (how, r) in [("linked", &o.linked), ("preloaded", &o.preloaded)] {
            if let Err(e) = r {
                failures.push(format!("{} ({how}): {e}", o.name));
            }
        }
    }
    println!("{table}");
    let _ = std::fs::write(lib_dir().join("../../c-programs.md"), &table);
    if failures.is_empty() {
        let _ = std::fs::remove_dir_all(&work);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// `MINIGL_TRACE=out.glt` turns a C program into a call stream: the lecture cube's trace
/// parses, and replayed on minigl gives the program's own frame byte for byte; a GLUT
/// program's trace carries its GLUT calls as comments and parses too.
#[test]
fn minigl_trace_records_a_replayable_stream() {
    let work = std::env::temp_dir().join(format!("minigl-c-trace-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let program = parse_program(&repo().join("examples/c/osmesa_lecture_cube.c")).unwrap();
    let bin = work.join("cube");
    cc(&program, &bin, true).unwrap();
    let trace = work.join("cube.glt");
    let mut cmd = Command::new(&bin);
    cmd.arg(work.join("cube.ppm")).env("MINIGL_TRACE", &trace);
    let (status, _, err) = run(cmd);
    assert_eq!(status, Some(0), "{err}");
    let text = std::fs::read_to_string(&trace).unwrap();
    assert!(
        text.starts_with("@size 256 256\n"),
        "{}",
        &text[..text.len().min(200)]
    );
    assert!(
        text.contains("glFrustum -1.0 1.0 -1.0 1.0 2.0 7.0"),
        "{text}"
    );
    let stream = minigl::glt::parse(&text, "cube.glt").unwrap();
    let (mut ctx, _) = minigl::glt::replay_minigl(&stream).unwrap();
    let frame = read_image(&work.join("cube.ppm")).unwrap();
    let replayed = read_image_from(ctx.to_image());
    assert_eq!(
        frame, replayed,
        "the replayed trace draws the program's frame"
    );

    let program = parse_program(&repo().join("examples/c/glut_idle_animation.c")).unwrap();
    let bin = work.join("spin");
    cc(&program, &bin, true).unwrap();
    let trace = work.join("spin.glt");
    let mut cmd = Command::new(&bin);
    cmd.current_dir(&work)
        .env("MINIGL_TRACE", &trace)
        .env("MINIGLUT_FRAMES", "2")
        .env("MINIGLUT_OUTPUT", work.join("spin-%d.png"));
    let (status, _, err) = run(cmd);
    assert_eq!(status, Some(0), "{err}");
    let text = std::fs::read_to_string(&trace).unwrap();
    assert_eq!(text.matches("# glutSwapBuffers").count(), 2, "{text}");
    assert!(text.contains("glRotatef 10.0 0.0 0.0 1.0"), "{text}");
    minigl::glt::parse(&text, "spin.glt").unwrap();
    std::fs::remove_dir_all(&work).ok();
}

/// Client arrays in a trace: the programs that draw from C arrays (interleaved,
/// strided, ranged, multi-draws, `glArrayElement`, lists compiled from arrays, GLU
/// quadrics) write every draw with the arrays it reads, and the trace replays on
/// minigl to the program's own frame byte for byte, and on Mesa (OSMesa, llvmpipe)
/// within the program's class.
#[test]
fn traced_client_arrays_replay_on_minigl_and_mesa() {
    let work = std::env::temp_dir().join(format!("minigl-c-trace-arrays-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    for name in ["osmesa_array_paths", "osmesa_lists_arrays_quadrics"] {
        let program = parse_program(&repo().join(format!("examples/c/{name}.c"))).unwrap();
        let bin = work.join(name);
        cc(&program, &bin, true).unwrap();
        let trace = work.join(format!("{name}.glt"));
        let frame_path = work.join(format!("{name}.ppm"));
        let mut cmd = Command::new(&bin);
        cmd.arg(&frame_path).env("MINIGL_TRACE", &trace);
        let (status, _, err) = run(cmd);
        assert_eq!(status, Some(0), "{name}: {err}");
        let text = std::fs::read_to_string(&trace).unwrap();
        assert!(
            text.lines()
                .any(|l| l.starts_with("glVertexPointer") && l.contains('{') && !l.contains("{}")),
            "{name}: the trace carries the arrays"
        );
        let stream = minigl::glt::parse(&text, &trace.display().to_string()).unwrap();
        let (mut ctx, _) = minigl::glt::replay_minigl(&stream).unwrap();
        let frame = read_image(&frame_path).unwrap();
        assert_eq!(
            frame,
            read_image_from(ctx.to_image()),
            "{name}: the trace replays on minigl to the program's frame"
        );
        let mesa = minigl_conformance::run::render_mesa(
            &stream,
            minigl_mesa::Backend::OsMesa,
            minigl_mesa::Driver::Llvmpipe,
        )
        .unwrap();
        let c = compare(
            program.class,
            &frame,
            &read_image_from(mesa.image),
            program.bg,
        );
        assert!(c.passed(), "{name} on Mesa: {}", c.failures.join("; "));
    }
    std::fs::remove_dir_all(&work).ok();
}

/// An image with alpha made opaque, as frames are compared.
fn read_image_from(img: RgbaImage) -> RgbaImage {
    let mut img = img;
    for p in img.pixels_mut() {
        p.0[3] = 255;
    }
    img
}

/// The install layout `install.sh` writes, assembled from this build: `pkg-config
/// --cflags --libs minigl` gives the flags a C program needs (and no other GL library),
/// and `libOSMesa.so.8` is the library under OSMesa's name.
#[test]
fn pkg_config_file_builds_a_program() {
    let prefix = std::env::temp_dir().join(format!("minigl-c-prefix-{}", std::process::id()));
    let (lib, inc) = (prefix.join("lib"), prefix.join("include/GL"));
    std::fs::create_dir_all(lib.join("pkgconfig")).unwrap();
    std::fs::create_dir_all(&inc).unwrap();
    std::fs::copy(lib_dir().join("libminigl_c.so"), lib.join("libminigl_c.so")).unwrap();
    std::os::unix::fs::symlink("libminigl_c.so", lib.join("libOSMesa.so.8")).unwrap();
    let capi = Path::new(env!("CARGO_MANIFEST_DIR"));
    for h in ["gl.h", "glu.h", "glut.h", "osmesa.h"] {
        std::fs::copy(capi.join("include/GL").join(h), inc.join(h)).unwrap();
    }
    let pc = std::fs::read_to_string(capi.join("minigl.pc.in"))
        .unwrap()
        .replace("@PREFIX@", &prefix.display().to_string())
        .replace("@VERSION@", env!("CARGO_PKG_VERSION"));
    std::fs::write(lib.join("pkgconfig/minigl.pc"), pc).unwrap();
    let o = Command::new("pkg-config")
        .args(["--cflags", "--libs", "minigl"])
        .env("PKG_CONFIG_PATH", lib.join("pkgconfig"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let flags = String::from_utf8(o.stdout).unwrap();
    assert!(
        flags.contains("-lminigl_c") && !flags.contains("-lGL "),
        "{flags}"
    );
    let bin = prefix.join("triangle");
    let o = Command::new("cc")
        .arg(repo().join("examples/c/osmesa_triangle.c"))
        .arg("-I")
        .arg(repo().join("examples/c"))
        .arg("-o")
        .arg(&bin)
        .args(flags.split_whitespace())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut cmd = Command::new(&bin);
    cmd.arg(prefix.join("t.ppm"));
    let (status, _, err) = run(cmd);
    assert_eq!(status, Some(0), "{err}");
    assert!(read_image(&prefix.join("t.ppm")).is_some());
    let elf = std::fs::read(lib.join("libOSMesa.so.8")).unwrap();
    assert!(
        elf.windows(14).any(|w| w == b"libminigl_c.so"),
        "the library carries its SONAME"
    );
    std::fs::remove_dir_all(&prefix).ok();
}

/// The headless GLUT's frame rules: `MINIGLUT_FRAMES` frames then exit 0, virtual time
/// advancing by 1000/`MINIGLUT_FPS` ms a frame slot (timers fire on it), and exit 0 with
/// fewer frames when nothing could draw another.
#[test]
fn headless_glut_frames_time_and_exit() {
    let work = std::env::temp_dir().join(format!("minigl-c-glut-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let src = work.join("clock.c");
    std::fs::write(
        &src,
        r#"#include <GL/glut.h>
#include <stdio.h>
static void display(void) {
    printf("display at %d ms, window %dx%d\n", glutGet(GLUT_ELAPSED_TIME),
           glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
static void timer(int v) { printf("timer %d at %d ms\n", v, glutGet(GLUT_ELAPSED_TIME)); glutPostRedisplay(); }
static void reshape(int w, int h) { printf("reshape %d %d\n", w, h); glViewport(0, 0, w, h); }
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(40, 30);
    glutCreateWindow("clock");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(50, timer, 1);
    glutTimerFunc(120, timer, 2);
    glutMainLoop();
    return 3;
}
"#,
    )
    .unwrap();
    let p = Program {
        name: "clock".into(),
        path: src,
        glut: true,
        class: Class::Exact,
        bg: [0, 0, 0, 255],
        frames: 1,
        system_glu: false,
        same_stdout: false,
        needs: Vec::new(),
    };
    let bin = work.join("clock");
    cc(&p, &bin, true).unwrap();
    let go = |frames: &str| {
        for f in std::fs::read_dir(&work).unwrap().flatten() {
            if f.path().extension().is_some_and(|e| e == "png") {
                std::fs::remove_file(f.path()).unwrap();
            }
        }
        let mut cmd = Command::new(&bin);
        cmd.current_dir(&work)
            .env("MINIGLUT_FRAMES", frames)
            .env("MINIGLUT_FPS", "50")
            .env_remove("MINIGLUT_OUTPUT");
        let (status, out, err) = run(cmd);
        let pngs = std::fs::read_dir(&work)
            .unwrap()
            .flatten()
            .filter(|f| f.path().extension().is_some_and(|e| e == "png"))
            .count();
        (status, out, err, pngs)
    };
    // 50 fps: 20 ms a slot; the 50 ms timer fires in the slot at 60 ms, the 120 ms one at 120.
    let (status, out, err, pngs) = go("10");
    assert_eq!(status, Some(0), "{err}");
    assert_eq!(
        out,
        "reshape 40 30\ndisplay at 0 ms, window 40x30\ntimer 1 at 60 ms\ndisplay at 80 ms, window 40x30\n\
         timer 2 at 120 ms\ndisplay at 140 ms, window 40x30\n"
    );
    assert_eq!(
        pngs, 3,
        "three frames, then nothing could draw another: exit 0"
    );
    assert!(work.join("frame-0003.png").exists());
    let (status, out, _, pngs) = go("2");
    assert_eq!(status, Some(0));
    assert_eq!(pngs, 2);
    assert!(out.ends_with("display at 80 ms, window 40x30\n"), "{out}");
    std::fs::remove_dir_all(&work).ok();
}
