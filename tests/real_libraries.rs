//! minigl's GLU and GLUT against the real libraries: the system's libGLU 9.0.2 and
//! freeglut 3.4 are linked into a small C program (`real_libraries/recorder.c`,
//! compiled here with the system `cc`) that defines the GL entry points they call
//! and prints every call with the bits of every float; minigl's `glu` and `glut`
//! functions run through a [`Recorder`] and their calls are printed the same way.
//! The two logs must be identical, call for call and bit for bit, for every shape
//! and quadric over many parameter sets (edge cases, errors, every quadric setting).
//!
//! Needs `cc`, `nm` and the libGLU and freeglut development files (Debian: `gcc`,
//! `libc6-dev`, `libglu1-mesa-dev`, `libglut-dev`). When they are missing the test is skipped
//! with a message, unless `CI=true`, where it fails.

mod real_libraries_support;

use minigl::glu::*;
use real_libraries_support::{compare, hex, Command, Recorded};

/// Every quadric setting: normals × orientation × draw style × texture.
fn quadric_settings() -> Vec<[u32; 4]> {
    let mut v = Vec::new();
    for n in [GLU_SMOOTH, GLU_FLAT, GLU_NONE] {
        for o in [GLU_OUTSIDE, GLU_INSIDE] {
            for s in [GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT] {
                for t in [0, 1] {
                    v.push([n, o, s, t]);
                }
            }
        }
    }
    v
}

/// The quadric drawing calls, each for every quadric setting.
fn quadric_commands() -> Vec<Command> {
    let spheres: &[(f64, i32, i32)] = &[
        (1.0, 24, 16),
        (0.5, 2, 1),
        (2.0, 3, 2),
        (0.75, 6, 11), // more stacks than slices: libGLU reads its pole table past the slices
        (1.3, 300, 3), // slices clamped to 239
        (0.4, 5, 250), // stacks clamped to 239
        (0.0, 5, 4),
        (-1.0, 5, 5),
        (1.0, 1, 5),
        (1.0, 5, 0),
        (1e-3, 7, 3),
        (f64::NAN, 4, 3),
    ];
    let cylinders: &[(f64, f64, f64, i32, i32)] = &[
        (1.0, 1.0, 2.0, 12, 3),
        (1.0, 0.0, 1.5, 8, 2),
        (0.0, 0.7, 1.0, 9, 1),
        (1.0, 0.5, 0.0, 8, 2),
        (1.0, 1.0, 0.0, 8, 2), // zero-length side: GLU_INVALID_VALUE
        (0.3, 0.3, 0.1, 300, 2),
        (-1.0, 1.0, 1.0, 8, 2),
        (1.0, 1.0, -1.0, 8, 2),
        (1.0, 1.0, 1.0, 1, 1),
        (1.0, 1.0, 1.0, 4, 0),
        (0.25, 1.75, 3.0, 5, 7),
        (f64::NAN, 1.0, 1.0, 5, 2),
        (1.0, 1.0, f64::INFINITY, 5, 2),
    ];
    let disks: &[(f64, f64, i32, i32)] = &[
        (0.0, 1.0, 12, 3),
        (0.5, 1.0, 8, 2),
        (1.0, 1.0, 8, 2),
        (0.2, 1.0, 250, 1),
        (0.0, 0.3, 3, 1),
        (0.7, 0.5, 8, 2),
        (0.0, 0.0, 8, 2),
        (-0.1, 1.0, 8, 2),
        (0.0, 1.0, 1, 2),
        (0.0, 1.0, 8, 0),
    ];
    let partial: &[(f64, f64, i32, i32, f64, f64)] = &[
        (0.0, 1.0, 10, 2, 0.0, 90.0),
        (0.3, 1.0, 7, 3, 30.0, -120.0),
        (0.0, 1.0, 9, 1, 0.0, 360.0),
        (0.5, 1.0, 6, 2, 10.0, 400.0),
        (0.5, 1.0, 6, 2, 10.0, -400.0), // libGLU turns this into +360
        (0.0, 1.0, 5, 2, 45.0, 0.0),
        (1.0, 1.0, 8, 3, -30.0, 200.0),
        (0.2, 0.9, 16, 4, 0.0, 359.9),
        (0.1, 0.8, 4, 2, 720.5, -33.25),
        (0.0, 1.0, 6, 2, 0.0, f64::NAN),
        (0.0, f64::NAN, 6, 2, 0.0, 90.0),
    ];
    let mut cmds = Vec::new();
    for q in quadric_settings() {
        cmds.push(Command::Quadric(q));
        for &(r, a, b) in spheres {
            cmds.push(Command::Sphere(r, a, b));
        }
        for &(b0, t, h, a, b) in cylinders {
            cmds.push(Command::Cylinder(b0, t, h, a, b));
        }
        for &(r0, r1, a, b) in disks {
            cmds.push(Command::Disk(r0, r1, a, b));
        }
        for &(r0, r1, a, b, s, w) in partial {
            cmds.push(Command::PartialDisk(r0, r1, a, b, s, w));
        }
    }
    cmds
}

/// The matrix helpers, the projections and the strings.
fn glu_helper_commands() -> Vec<Command> {
    let mut cmds = vec![
        Command::Perspective([45.0, 1.5, 0.1, 100.0]),
        Command::Perspective([60.0, 1.0, 1.0, 1.0]),
        Command::Perspective([0.0, 1.0, 1.0, 10.0]),
        Command::Perspective([33.3, 0.7, 0.25, 7.5]),
        Command::LookAt([0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]),
        Command::LookAt([1.0, 2.0, 3.0, -0.3, 0.1, 0.7, 0.2, 1.0, 0.1]),
        Command::LookAt([1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0]),
        Command::Ortho2D([-1.0, 1.0, -0.5, 2.5]),
        Command::PickMatrix([128.0, 96.0, 5.0, 5.0], [0, 0, 256, 192]),
        Command::PickMatrix([10.3, 20.7, 3.5, 1.25], [4, 8, 100, 60]),
        Command::PickMatrix([10.0, 20.0, 0.0, 3.0], [0, 0, 100, 100]),
    ];
    let id: [f64; 16] = std::array::from_fn(|i| if i % 5 == 0 { 1.0 } else { 0.0 });
    let mut model = id;
    model[0] = 0.8;
    model[5] = 1.3;
    model[12] = 0.25;
    model[13] = -0.5;
    model[14] = -4.0;
    model[1] = 0.3;
    let mut proj = [0.0; 16];
    proj[0] = 1.7;
    proj[5] = 2.1;
    proj[10] = -1.2;
    proj[11] = -1.0;
    proj[14] = -0.9;
    let vp = [3, 5, 320, 240];
    for obj in [[0.1, 0.2, -0.3], [1.5, -2.0, 0.7], [0.0, 0.0, 4.0]] {
        cmds.push(Command::Project(obj, model, proj, vp));
    }
    cmds.push(Command::Project([1.0, 1.0, 1.0], id, [0.0; 16], vp));
    for win in [[100.0, 50.0, 0.25], [3.0, 5.0, 0.0], [322.5, 244.5, 1.0]] {
        cmds.push(Command::UnProject(win, model, proj, vp));
        cmds.push(Command::UnProject4(
            [win[0], win[1], win[2], 0.75],
            model,
            proj,
            vp,
            0.1,
            0.9,
        ));
    }
    cmds.push(Command::UnProject([1.0, 2.0, 0.5], [0.0; 16], proj, vp));
    for code in (0x0500..=0x0507)
        .chain([0x8031, 0x1234])
        .chain(100899..=100905)
        .chain(100150..=100157)
        .chain(100250..=100288)
    {
        cmds.push(Command::ErrorString(code));
    }
    cmds.push(Command::GetString(GLU_VERSION));
    cmds.push(Command::GetString(0));
    cmds
}

#[test]
fn glu_issues_the_calls_libglu_issues() {
    let mut cmds = glu_helper_commands();
    cmds.extend(quadric_commands());
    let Some(report) = compare(&cmds) else {
        return;
    };
    eprintln!("{}", report.summary());
    assert!(
        report.calls > 200_000,
        "too few calls compared: {}",
        report.calls
    );
    report.assert_identical();
}

/// The only deliberate difference: minigl's GLU names no extensions.
#[test]
fn glu_extension_string_is_minigls_own() {
    let r = Recorded::of(&[Command::GetString(GLU_EXTENSIONS)]);
    assert_eq!(r.segments[0], vec!["string ".to_string()]);
    assert_eq!(hex(1.0f32), "f:3f800000");
}

/// Every freeglut shape, solid and wire, with edge cases: nothing to draw, zero and
/// negative sizes, NaN, more than 65535 vertices (the 16-bit indices wrap), and the
/// teaset at several sizes (freeglut keeps the normals of each shape's first call).
fn glut_commands() -> Vec<Command> {
    use minigl::glt::Arg::{Array as A, Float as F, Int as I};
    let mut cmds = Vec::new();
    let mut both = |name: &'static str, args: Vec<minigl::glt::Arg>| {
        for kind in ["glutSolid", "glutWire"] {
            let full: &'static str = Box::leak(format!("{kind}{name}").into_boxed_str());
            cmds.push(Command::Glut(full, args.clone()));
        }
    };
    for (r, a, b) in [
        (1.0, 20, 16),
        (0.5, 3, 2),
        (1.0, 1, 2),
        (1.0, 0, 5),
        (1.0, 5, 1),
        (2.0, 7, 30),
        (0.7, 300, 230),
        (-1.0, 6, 4),
        (f64::NAN, 4, 3),
    ] {
        both("Sphere", vec![F(r), I(a), I(b)]);
    }
    for (b0, h, a, b) in [
        (1.0, 2.0, 12, 4),
        (0.5, 1.0, 3, 1),
        (1.0, 0.0, 8, 2),
        (0.0, 1.0, 8, 2),
        (1.0, 1.0, 0, 3),
        (1.0, 1.0, 5, 0),
        (1.0, -1.0, 6, 2),
        (0.3, 0.9, 300, 220),
    ] {
        both("Cone", vec![F(b0), F(h), I(a), I(b)]);
        both("Cylinder", vec![F(b0), F(h), I(a), I(b)]);
    }
    for (r0, r1, a, b) in [
        (0.3, 1.0, 12, 24),
        (0.5, 1.0, 2, 2),
        (0.2, 0.8, 1, 5),
        (0.1, 1.0, 300, 250),
        (-0.2, 1.0, 6, 8),
    ] {
        both("Torus", vec![F(r0), F(r1), I(a), I(b)]);
    }
    for s in [1.0, 0.5, 2.0, -1.0, 0.0, f64::NAN] {
        both("Cube", vec![F(s)]);
    }
    for shape in [
        "Tetrahedron",
        "Octahedron",
        "Dodecahedron",
        "Icosahedron",
        "RhombicDodecahedron",
    ] {
        both(shape, vec![]);
    }
    for (l, o, s) in [
        (0, [0.0, 0.0, 0.0], 1.0),
        (1, [0.25, -0.5, 1.0], 0.7),
        (3, [0.1, 0.2, 0.3], 1.3),
        (-1, [0.0; 3], 1.0),
        (16, [0.0; 3], 1.0),
    ] {
        both("SierpinskiSponge", vec![I(l), A(o.to_vec()), F(s)]);
    }
    // The teaset last: each shape's first size fixes its normals for the calls after.
    for shape in ["Teapot", "Teacup", "Teaspoon"] {
        for size in [0.3, 1.0, 0.3, 2.5, -1.0] {
            both(shape, vec![F(size)]);
        }
    }
    cmds
}

#[test]
fn glut_issues_the_calls_freeglut_issues() {
    let cmds = glut_commands();
    let Some(report) = compare(&cmds) else {
        return;
    };
    eprintln!("{}", report.summary());
    assert!(
        report.calls > 5_000,
        "too few calls compared: {}",
        report.calls
    );
    assert!(
        report.array_vertices > 1_000_000,
        "too few array vertices compared: {}",
        report.array_vertices
    );
    report.assert_identical();
}
