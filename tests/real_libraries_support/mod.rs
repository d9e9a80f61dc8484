//! Test support for `real_libraries.rs`: the commands both sides run, the C
//! recorder built and run, minigl's calls printed as the recorder prints them, and
//! the comparison.

#![allow(dead_code)]

use std::io::Write as _;
use std::path::PathBuf;
use std::process::{Command as Process, Stdio};

use minigl::gl::types::*;
use minigl::glt::{Arg, Call, Elem, Param, Recorder};
use minigl::glu::{self, Quadric};
use minigl::{Context, Gl};

/// One GLU or GLUT call (or the quadric set-up) run by both sides.
#[derive(Clone, Debug)]
pub enum Command {
    /// normals, orientation, draw style, texture of the quadric the GLU calls use.
    Quadric([u32; 4]),
    Sphere(f64, i32, i32),
    Cylinder(f64, f64, f64, i32, i32),
    Disk(f64, f64, i32, i32),
    PartialDisk(f64, f64, i32, i32, f64, f64),
    Perspective([f64; 4]),
    LookAt([f64; 9]),
    Ortho2D([f64; 4]),
    PickMatrix([f64; 4], [i32; 4]),
    Project([f64; 3], [f64; 16], [f64; 16], [i32; 4]),
    UnProject([f64; 3], [f64; 16], [f64; 16], [i32; 4]),
    UnProject4([f64; 4], [f64; 16], [f64; 16], [i32; 4], f64, f64),
    ErrorString(u32),
    GetString(u32),
    /// A GLUT shape: its C name and its arguments (integers as `Int`, doubles as `Float`).
    Glut(&'static str, Vec<Arg>),
}

fn d(v: f64) -> String {
    format!("{:016x}", v.to_bits())
}

/// A float as the recorder prints it.
pub fn hex(v: f32) -> String {
    format!("f:{:08x}", v.to_bits())
}

fn hex64(v: f64) -> String {
    format!("d:{:016x}", v.to_bits())
}

impl Command {
    /// The command's line for the C recorder.
    fn c_line(&self) -> String {
        let ds = |v: &[f64]| v.iter().map(|&x| d(x)).collect::<Vec<_>>().join(" ");
        let is = |v: &[i32]| v.iter().map(i32::to_string).collect::<Vec<_>>().join(" ");
        match self {
            Command::Quadric(q) => format!("quadric {} {} {} {}", q[0], q[1], q[2], q[3]),
            Command::Sphere(r, a, b) => format!("gluSphere {} {a} {b}", d(*r)),
            Command::Cylinder(b0, t, h, a, b) => {
                format!("gluCylinder {} {a} {b}", ds(&[*b0, *t, *h]))
            }
            Command::Disk(r0, r1, a, b) => format!("gluDisk {} {a} {b}", ds(&[*r0, *r1])),
            Command::PartialDisk(r0, r1, a, b, s, w) => format!(
                "gluPartialDisk {} {a} {b} {}",
                ds(&[*r0, *r1]),
                ds(&[*s, *w])
            ),
            Command::Perspective(v) => format!("gluPerspective {}", ds(v)),
            Command::LookAt(v) => format!("gluLookAt {}", ds(v)),
            Command::Ortho2D(v) => format!("gluOrtho2D {}", ds(v)),
            Command::PickMatrix(v, vp) => format!("gluPickMatrix {} {}", ds(v), is(vp)),
            Command::Project(o, m, p, vp) => {
                format!("gluProject {} {} {} {}", ds(o), ds(m), ds(p), is(vp))
            }
            Command::UnProject(o, m, p, vp) => {
                format!("gluUnProject {} {} {} {}", ds(o), ds(m), ds(p), is(vp))
            }
            Command::UnProject4(o, m, p, vp, n, f) => format!(
                "gluUnProject4 {} {} {} {} {}",
                ds(o),
                ds(m),
                ds(p),
                is(vp),
                ds(&[*n, *f])
            ),
            Command::ErrorString(e) => format!("gluErrorString {e}"),
            Command::GetString(e) => format!("gluGetString {e}"),
            Command::Glut(name, args) => {
                let mut s = name.to_string();
                for a in args {
                    s.push(' ');
                    match a {
                        Arg::Int(v) => s.push_str(&v.to_string()),
                        Arg::Float(v) => s.push_str(&d(*v)),
                        Arg::Array(v) => s.push_str(&ds(v)),
                        _ => panic!("a GLUT command takes numbers and arrays"),
                    }
                }
                s
            }
        }
    }

    /// Runs the command on minigl; returns the lines of a result it prints, if any.
    fn run(&self, gl: &mut Recorder<Context>, quad: &mut Quadric) -> Vec<String> {
        let result = |ok: Option<&[f64]>, n: usize| {
            let mut s = format!("result {}", u8::from(ok.is_some()));
            let zeros = vec![0.0; n];
            for v in ok.unwrap_or(&zeros) {
                s.push(' ');
                s.push_str(&hex64(*v));
            }
            vec![s]
        };
        match self {
            Command::Quadric(q) => {
                quad.set_normals(q[0]).unwrap();
                quad.set_orientation(q[1]).unwrap();
                quad.set_draw_style(q[2]).unwrap();
                quad.set_texture(q[3] as u8);
            }
            Command::Sphere(r, a, b) => {
                let _ = glu::sphere(gl, quad, *r, *a, *b);
            }
            Command::Cylinder(b0, t, h, a, b) => {
                let _ = glu::cylinder(gl, quad, *b0, *t, *h, *a, *b);
            }
            Command::Disk(r0, r1, a, b) => {
                let _ = glu::disk(gl, quad, *r0, *r1, *a, *b);
            }
            Command::PartialDisk(r0, r1, a, b, s, w) => {
                let _ = glu::partial_disk(gl, quad, *r0, *r1, *a, *b, *s, *w);
            }
            Command::Perspective(v) => glu::perspective(gl, v[0], v[1], v[2], v[3]),
            Command::LookAt(v) => {
                glu::look_at(gl, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8])
            }
            Command::Ortho2D(v) => glu::ortho2d(gl, v[0], v[1], v[2], v[3]),
            Command::PickMatrix(v, vp) => glu::pick_matrix(gl, v[0], v[1], v[2], v[3], vp),
            Command::Project(o, m, p, vp) => {
                return result(glu::project(*o, m, p, vp).as_ref().map(|v| &v[..]), 3)
            }
            Command::UnProject(o, m, p, vp) => {
                return result(glu::unproject(*o, m, p, vp).as_ref().map(|v| &v[..]), 3)
            }
            Command::UnProject4(o, m, p, vp, n, f) => {
                return result(
                    glu::unproject4(*o, m, p, vp, *n, *f)
                        .as_ref()
                        .map(|v| &v[..]),
                    4,
                )
            }
            Command::ErrorString(e) => {
                return vec![format!(
                    "string {}",
                    glu::error_string(*e).unwrap_or("(null)")
                )]
            }
            Command::GetString(e) => {
                return vec![format!(
                    "string {}",
                    glu::get_string(*e).unwrap_or("(null)")
                )]
            }
            Command::Glut(name, args) => run_glut(gl, name, args),
        }
        Vec::new()
    }
}

/// Runs a GLUT shape as a stream call, replayed on [`Expand`] so that the recorder
/// records the GL calls the shape issues rather than the shape itself.
fn run_glut(gl: &mut Recorder<Context>, name: &'static str, args: &[Arg]) {
    let func = minigl::glt::signature(name).unwrap_or_else(|| panic!("no signature {name}"));
    let call = Call {
        func,
        args: args.to_vec(),
        line: 0,
        col: 0,
    };
    minigl::glt::replay_call(&call, &mut Expand(gl));
}

/// A `Gl` that forwards every GL call and runs GLU and GLUT calls as the trait's
/// provided methods, on itself: the GL calls they issue reach the wrapped `Gl`.
struct Expand<'a, G: Gl>(&'a mut G);

macro_rules! forward {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        #[allow(clippy::too_many_arguments)]
        impl<G: Gl> Gl for Expand<'_, G> {
            $(
                fn $method(&mut self $(, $p: minigl::gl_param_type!($kind $t))*) $(-> $ret)? {
                    self.0.$method($($p),*)
                }
            )*
            fn utility_state(&mut self) -> &mut minigl::utility::UtilityState {
                self.0.utility_state()
            }
        }
    };
}

minigl::for_each_gl_function!(forward);

/// minigl's log: one segment of printed lines per command.
pub struct Recorded {
    pub segments: Vec<Vec<String>>,
}

impl Recorded {
    /// Runs `cmds` in order on one minigl context (freeglut's caches carry over from
    /// call to call, as in one C program).
    pub fn of(cmds: &[Command]) -> Recorded {
        let mut rec = Recorder::new(Context::new(8, 8).unwrap());
        let mut quad = Quadric::default();
        let mut segments = Vec::new();
        for c in cmds {
            let start = rec.calls().len();
            let results = c.run(&mut rec, &mut quad);
            let mut lines = Vec::new();
            let mut client = ClientArrays::default();
            for call in &rec.calls()[start..] {
                print_call(call, &mut client, &mut lines);
            }
            lines.extend(results);
            segments.push(lines);
        }
        Recorded { segments }
    }
}

/// The client arrays a recorded stream has set up, as the C recorder tracks them.
#[derive(Default)]
struct ClientArrays {
    enabled: [bool; 3],
    /// size, stride, values of the vertex, normal and texture coordinate arrays.
    arrays: [(usize, usize, Vec<f64>); 3],
}

fn array_slot(cap: i64) -> usize {
    match cap as u32 {
        0x8074 => 0, // GL_VERTEX_ARRAY
        0x8075 => 1, // GL_NORMAL_ARRAY
        _ => 2,
    }
}

impl ClientArrays {
    fn vertex(&self, i: usize) -> String {
        let mut s = format!("  {i}");
        for (slot, tag) in ["v", "n", "t"].iter().enumerate() {
            if !self.enabled[slot] {
                continue;
            }
            let (size, stride, data) = &self.arrays[slot];
            let step = if *stride == 0 { *size } else { stride / 4 };
            s.push(' ');
            s.push_str(tag);
            for k in 0..*size {
                let v = data.get(i * step + k).copied().unwrap_or(f64::NAN);
                s.push(' ');
                s.push_str(&hex(v as f32));
            }
        }
        s
    }
}

/// Prints one recorded call as the C recorder prints it.
fn print_call(call: &Call, client: &mut ClientArrays, out: &mut Vec<String>) {
    let name = call.func.name;
    let int = |i: usize| match call.args.get(i) {
        Some(Arg::Int(v)) => *v,
        _ => 0,
    };
    // A block of client memory as floats (vertex arrays) or shorts (indices).
    let floats = |i: usize| match call.args.get(i) {
        Some(Arg::Memory(m)) => m
            .bytes()
            .chunks_exact(4)
            .map(|b| f64::from(f32::from_ne_bytes([b[0], b[1], b[2], b[3]])))
            .collect(),
        _ => Vec::new(),
    };
    let shorts = |i: usize| match call.args.get(i) {
        Some(Arg::Memory(m)) => m
            .bytes()
            .chunks_exact(2)
            .map(|b| u16::from_ne_bytes([b[0], b[1]]))
            .collect::<Vec<_>>(),
        _ => Vec::new(),
    };
    match name {
        "glVertexPointer" | "glTexCoordPointer" => {
            let slot = if name == "glVertexPointer" { 0 } else { 2 };
            client.arrays[slot] = (int(0) as usize, int(2) as usize, floats(3));
            out.push(format!("{name} {} {} {}", int(0), int(1), int(2)));
            return;
        }
        "glNormalPointer" => {
            client.arrays[1] = (3, int(1) as usize, floats(2));
            out.push(format!("{name} {} {}", int(0), int(1)));
            return;
        }
        "glEnableClientState" | "glDisableClientState" => {
            client.enabled[array_slot(int(0))] = name == "glEnableClientState";
            out.push(format!("{name} {}", int(0)));
            return;
        }
        "glDrawArrays" => {
            out.push(format!("{name} {} {} {}", int(0), int(1), int(2)));
            for i in 0..int(2) {
                out.push(client.vertex((int(1) + i) as usize));
            }
            return;
        }
        "glDrawElements" => {
            out.push(format!("{name} {} {} {}", int(0), int(1), int(2)));
            for i in shorts(3) {
                out.push(client.vertex(usize::from(i)));
            }
            return;
        }
        _ => {}
    }
    let mut s = name.to_string();
    for (arg, param) in call.args.iter().zip(call.func.params) {
        match (arg, param) {
            (Arg::Int(v), _) => s.push_str(&format!(" {v}")),
            (Arg::Float(v), Param::Float) => s.push_str(&format!(" {}", hex(*v as f32))),
            (Arg::Float(v), _) => s.push_str(&format!(" {}", hex64(*v))),
            (Arg::Array(v), Param::Array(Elem::F32, _)) => {
                for x in v {
                    s.push_str(&format!(" {}", hex(*x as f32)));
                }
            }
            (Arg::Array(v), _) => {
                for x in v {
                    s.push_str(&format!(" {}", hex64(*x)));
                }
            }
            (Arg::Out(_), _) => {}
            (Arg::Memory(_) | Arg::Memories(_), _) => panic!("{name}: client memory"),
        }
    }
    out.push(s);
}

/// Compiles the C recorder against the system libGLU and freeglut, once per test
/// process; `None` when the tools or libraries are missing (a failure when `CI=true`).
fn build_recorder() -> Option<PathBuf> {
    static BUILT: std::sync::OnceLock<Option<PathBuf>> = std::sync::OnceLock::new();
    BUILT.get_or_init(compile_recorder).clone()
}

fn compile_recorder() -> Option<PathBuf> {
    let problem = match try_compile() {
        Ok(exe) => return Some(exe),
        Err(p) => p,
    };
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    assert!(
        !ci,
        "CI=true and the real-library recorder cannot be built: {problem}"
    );
    eprintln!("skipping: the real-library recorder cannot be built (needs cc, nm, libglu1-mesa-dev, libglut-dev): {problem}");
    None
}

/// Runs a tool; its standard output, or what went wrong.
fn tool(cmd: &mut Process) -> Result<String, String> {
    match cmd.output() {
        Ok(o) if o.status.success() => Ok(String::from_utf8_lossy(&o.stdout).into_owned()),
        Ok(o) => Err(format!(
            "{cmd:?} failed: {}",
            String::from_utf8_lossy(&o.stderr)
        )),
        Err(e) => Err(format!("cannot run {cmd:?}: {e}")),
    }
}

/// The recorder, plus a stub for every other GL and GLX function libGLU and freeglut
/// import: a stub prints `unexpected NAME`, so a call the recorder does not expect
/// shows in the library's log instead of reaching the driver unseen.
fn try_compile() -> Result<PathBuf, String> {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("real_libraries");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/real_libraries/recorder.c");
    // Names of this process's own, so that test processes never run a file another
    // one is writing.
    let id = std::process::id();
    // Earlier runs' files, once they are surely done with.
    for entry in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
        let old = entry
            .metadata()
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age.as_secs() > 600);
        if old {
            let _ = std::fs::remove_file(entry.path());
        }
    }
    let (obj, stubs, exe) = (
        dir.join(format!("recorder-{id}.o")),
        dir.join(format!("stubs-{id}.c")),
        dir.join(format!("recorder-{id}")),
    );
    tool(
        Process::new("cc")
            .args(["-O0", "-std=gnu99", "-c", "-o"])
            .arg(&obj)
            .arg(&src),
    )?;
    let defined: std::collections::HashSet<String> = tool(
        Process::new("nm")
            .args(["--defined-only", "--format=just-symbols"])
            .arg(&obj),
    )?
    .lines()
    .map(str::to_string)
    .collect();
    let mut imported = std::collections::BTreeSet::new();
    for lib in ["libglut.so", "libGLU.so"] {
        let path = tool(Process::new("cc").arg(format!("-print-file-name={lib}")))?;
        let syms = tool(
            Process::new("nm")
                .args(["-D", "--undefined-only", "--format=just-symbols"])
                .arg(path.trim()),
        )?;
        imported.extend(
            syms.lines()
                .map(|l| l.split('@').next().unwrap_or("").to_string())
                .filter(|n| {
                    n.starts_with("gl") && n[2..].starts_with(|c: char| c.is_ascii_uppercase())
                }),
        );
    }
    let mut c = String::from("#include <stdio.h>\nstatic void unexpected(const char *n) { printf(\"unexpected %s\\n\", n); }\n");
    for name in imported.iter().filter(|n| !defined.contains(*n)) {
        c.push_str(&format!(
            "void {name}(void) {{ unexpected(\"{name}\"); }}\n"
        ));
    }
    std::fs::write(&stubs, c).map_err(|e| format!("{}: {e}", stubs.display()))?;
    tool(
        Process::new("cc")
            .args(["-O0", "-std=gnu99", "-rdynamic", "-o"])
            .arg(&exe)
            .arg(&obj)
            .arg(&stubs)
            .args(["-lglut", "-lGLU", "-lGL", "-lm"]),
    )?;
    Ok(exe)
}

/// Runs `cmds` through the C recorder; one segment of printed lines per command.
fn run_recorder(exe: &PathBuf, cmds: &[Command]) -> Vec<Vec<String>> {
    let mut child = Process::new(exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("run the recorder");
    let mut input = String::new();
    for c in cmds {
        input.push_str(&c.c_line());
        input.push('\n');
    }
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child.wait_with_output().expect("recorder output");
    writer.join().unwrap().expect("write commands");
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(
        out.status.success(),
        "recorder failed: {:?}\n{}",
        out.status,
        &text[text.len().saturating_sub(2000)..]
    );
    let mut segments: Vec<Vec<String>> = Vec::new();
    for line in text.lines() {
        if line.starts_with("== ") {
            segments.push(Vec::new());
        } else if let Some(seg) = segments.last_mut() {
            seg.push(line.to_string());
        } else {
            panic!("recorder printed before the first command: {line}");
        }
    }
    assert_eq!(segments.len(), cmds.len(), "one segment per command");
    segments
}

/// The outcome of a comparison.
pub struct Report {
    pub commands: usize,
    /// GL calls compared (draw calls' vertex lines not counted).
    pub calls: usize,
    /// Vertices read by draws from client arrays, compared.
    pub array_vertices: usize,
    pub mismatches: Vec<String>,
}

impl Report {
    pub fn summary(&self) -> String {
        format!(
            "{} commands, {} GL calls and {} array vertices compared, {} mismatching commands",
            self.commands,
            self.calls,
            self.array_vertices,
            self.mismatches.len()
        )
    }

    pub fn assert_identical(&self) {
        assert!(
            self.mismatches.is_empty(),
            "{}\n{}",
            self.summary(),
            self.mismatches
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}

/// Runs `cmds` on both sides and compares; `None` when the recorder cannot be built.
pub fn compare(cmds: &[Command]) -> Option<Report> {
    let exe = build_recorder()?;
    let real = run_recorder(&exe, cmds);
    let ours = Recorded::of(cmds).segments;
    let mut report = Report {
        commands: cmds.len(),
        calls: 0,
        array_vertices: 0,
        mismatches: Vec::new(),
    };
    for (i, (r, o)) in real.iter().zip(&ours).enumerate() {
        report.calls += r.iter().filter(|l| !l.starts_with("  ")).count();
        report.array_vertices += r.iter().filter(|l| l.starts_with("  ")).count();
        if r != o {
            let k = r
                .iter()
                .zip(o)
                .position(|(a, b)| a != b)
                .unwrap_or(r.len().min(o.len()));
            report.mismatches.push(format!(
                "command {} `{}`: {} lines from the library, {} from minigl; first difference at line {}:\n  library: {}\n  minigl:  {}",
                i + 1,
                cmds[i].c_line().chars().take(120).collect::<String>(),
                r.len(),
                o.len(),
                k,
                r.get(k).map_or("(end)", String::as_str),
                o.get(k).map_or("(end)", String::as_str),
            ));
        }
    }
    Some(report)
}
