//! The lecture's OpenGL sample (`examples/lecture_cube.rs`) makes exactly the
//! calls of the lecture's streams `examples/lecture-cube-*.glt` and draws the same
//! image.

#[path = "../examples/lecture_cube.rs"]
mod lecture_cube;

use minigl::gl::*;
use minigl::glt::{self, Arg, Recorder, Stream};
use minigl::Context;
use std::path::PathBuf;

fn case(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name)
}

/// A call's arguments at the precision the C function receives them: GLfloat
/// parameters and arrays compared as f32 values. `-0` and `0` compare equal: the
/// stream's `glNormal3f(0, -0, -1)` is, as C reads it, the integer expression
/// `-0`, i.e. +0.0, while CalcNormal's float arithmetic gives -0.0.
fn f32_bits(v: f64) -> u64 {
    u64::from(((v as f32) + 0.0).to_bits())
}

fn canonical(stream: &Stream) -> Vec<(String, Vec<u64>)> {
    stream
        .calls
        .iter()
        .map(|c| {
            let mut bits = Vec::new();
            for a in &c.args {
                match a {
                    Arg::Int(i) => bits.push(*i as u64),
                    Arg::Float(v) => bits.push(f32_bits(*v)),
                    Arg::Array(vs) => bits.extend(vs.iter().map(|v| f32_bits(*v))),
                    Arg::Out(n) => bits.push(*n as u64),
                    Arg::Memory(m) => bits.extend(m.bytes().iter().map(|&b| u64::from(b))),
                    Arg::Memories(ms) => {
                        for m in ms {
                            bits.extend(m.bytes().iter().map(|&b| u64::from(b)));
                        }
                    }
                }
            }
            (c.func.name.to_string(), bits)
        })
        .collect()
}

fn check(variant: &str, shade_model: GLenum) {
    let path = case(&format!("lecture-cube-{variant}.glt"));
    let expected = glt::parse_file(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        (expected.width, expected.height),
        (lecture_cube::SIZE, lecture_cube::SIZE)
    );

    let mut rec = Recorder::new(Context::new(lecture_cube::SIZE, lecture_cube::SIZE).unwrap());
    lecture_cube::on_draw(&mut rec, shade_model);
    let (mut ported, recorded) = rec.finish(lecture_cube::SIZE, lecture_cube::SIZE);

    // The same calls with the same arguments, -0 normals included.
    let (want, got) = (canonical(&expected), canonical(&recorded));
    for (i, (w, g)) in want.iter().zip(&got).enumerate() {
        assert_eq!(w, g, "call {i} of {}", path.display());
    }
    assert_eq!(want.len(), got.len(), "number of calls");

    // The same image as replaying the stream.
    let mut replayed = Context::new(expected.width, expected.height).unwrap();
    let queries = glt::replay(&expected, &mut replayed);
    assert!(queries.is_empty());
    assert_eq!(replayed.color_buffer(), ported.color_buffer());
    assert!(ported.unmodelled().is_none());

    // And it drew a lit green cube on white: the front face's colour is the
    // lecture's ambient + diffuse, round(255 * (0.2*0.7 + 0.3*0.7 + 0.5*0.7*(n.L))).
    let img = ported.to_image();
    let centre = img.get_pixel(128, 140).0;
    assert_eq!(centre[0], 0);
    assert_eq!(centre[2], 0);
    assert!(centre[1] > 100, "{centre:?}");
    assert_eq!(img.get_pixel(2, 2).0, [255, 255, 255, 255]);
}

#[test]
fn lecture_cube_smooth_matches_its_stream() {
    check("smooth", GL_SMOOTH);
}

#[test]
fn lecture_cube_flat_matches_its_stream() {
    check("flat", GL_FLAT);
}

#[test]
fn calc_normal_keeps_the_sign_of_zero() {
    // The back face: (p1 - p0) x (p2 - p0) has y = 0*(-1) - 0*0 = -0.
    let mut n = [9.0f32; 3];
    lecture_cube::calc_normal(
        [[0.5, 0.5, -0.5], [0.5, -0.5, -0.5], [-0.5, -0.5, -0.5]],
        &mut n,
    );
    assert_eq!(n, [0.0, 0.0, -1.0]);
    assert!(n[1].is_sign_negative() && n[0].is_sign_positive());
    // Collinear points: no NaN.
    lecture_cube::calc_normal([[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], &mut n);
    assert!(n.iter().all(|v| v.is_finite()));
}
