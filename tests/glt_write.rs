//! The canonical writer: every function round-trips through text, enums are
//! named as fits the function, floats are exact.

mod glt_support;

use glt_support::{random_call, Lcg};
use minigl::gl::*;
use minigl::glt::{parse, write, write_call, Arg, Call, Stream, SIGNATURES};

fn call(name: &str, args: Vec<Arg>) -> Call {
    Call {
        func: minigl::glt::signature(name).unwrap(),
        args,
        line: 2,
        col: 1,
    }
}

fn ints(v: &[i64]) -> Vec<Arg> {
    v.iter().map(|&x| Arg::Int(x)).collect()
}

#[test]
fn every_function_round_trips_with_random_values() {
    let mut r = Lcg(0x5eed);
    for round in 0..40 {
        let calls: Vec<Call> = SIGNATURES
            .iter()
            .enumerate()
            .map(|(i, sig)| random_call(&mut r, sig, i + 2, false))
            .collect();
        let stream = Stream {
            width: 1 + r.below(16384) as u32,
            height: 1 + r.below(16384) as u32,
            calls,
        };
        let text = write(&stream);
        let back = parse(&text, "w.glt").unwrap_or_else(|e| panic!("round {round}: {e}\n{text}"));
        for (a, b) in stream.calls.iter().zip(&back.calls) {
            assert_eq!(a, b, "round {round}: `{}`", write_call(a));
        }
        assert_eq!(back, stream, "round {round}");
        assert_eq!(write(&back), text);
    }
}

#[test]
fn canonical_text() {
    let s = Stream {
        width: 64,
        height: 32,
        calls: vec![
            call("glBegin", ints(&[0])),
            call(
                "glVertex3f",
                vec![Arg::Float(-0.5), Arg::Float(0.5), Arg::Float(1.0)],
            ),
            call("glEnd", vec![]),
        ],
    };
    assert_eq!(
        write(&s),
        "@size 64 32\nglBegin GL_POINTS\nglVertex3f -0.5 0.5 1.0\nglEnd\n"
    );
    let w = |name: &str, args: Vec<Arg>| write_call(&call(name, args));
    assert_eq!(
        w(
            "glLightfv",
            vec![
                Arg::Int(GL_LIGHT0 as i64),
                Arg::Int(GL_POSITION as i64),
                Arg::Array(vec![1.0, 1.0, 1.0, 0.0])
            ]
        ),
        "glLightfv GL_LIGHT0 GL_POSITION {1.0 1.0 1.0 0.0}"
    );
    assert_eq!(
        w(
            "glGetFloatv",
            vec![Arg::Int(GL_MODELVIEW_MATRIX as i64), Arg::Out(16)]
        ),
        "glGetFloatv GL_MODELVIEW_MATRIX"
    );
    assert_eq!(
        w("glColor4ubv", vec![Arg::Array(vec![255.0, 0.0, 7.0, 1.0])]),
        "glColor4ubv {255 0 7 1}"
    );
    assert_eq!(w("glVertex2i", ints(&[-3, 4])), "glVertex2i -3 4");
}

#[test]
fn enum_names_fit_the_function() {
    let w = |name: &str, v: &[i64]| write_call(&call(name, ints(v)));
    assert_eq!(w("glBegin", &[0]), "glBegin GL_POINTS");
    assert_eq!(w("glBegin", &[1]), "glBegin GL_LINES");
    assert_eq!(w("glBegin", &[9]), "glBegin GL_POLYGON");
    assert_eq!(w("glBlendFunc", &[0, 1]), "glBlendFunc GL_ZERO GL_ONE");
    assert_eq!(
        w("glBlendFunc", &[0x302, 0x303]),
        "glBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA"
    );
    assert_eq!(w("glDepthMask", &[0]), "glDepthMask GL_FALSE");
    assert_eq!(w("glDepthMask", &[1]), "glDepthMask GL_TRUE");
    assert_eq!(w("glDepthMask", &[7]), "glDepthMask 7");
    assert_eq!(
        w("glColorMask", &[1, 0, 1, 0]),
        "glColorMask GL_TRUE GL_FALSE GL_TRUE GL_FALSE"
    );
    assert_eq!(w("glDepthFunc", &[0x200]), "glDepthFunc GL_NEVER");
    assert_eq!(w("glEnable", &[0x4000]), "glEnable GL_LIGHT0");
    assert_eq!(
        w("glLightf", &[0x4000, GL_SPOT_CUTOFF as i64])
            .split(' ')
            .nth(1),
        Some("GL_LIGHT0")
    );
    assert_eq!(w("glClear", &[0x4000]), "glClear GL_COLOR_BUFFER_BIT");
    assert_eq!(
        w("glClear", &[0x4100]),
        "glClear GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT"
    );
    assert_eq!(
        w("glClear", &[0x4201]),
        "glClear GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT | 0x1"
    );
    assert_eq!(w("glClear", &[0]), "glClear 0");
    assert_eq!(w("glEnable", &[0]), "glEnable GL_NONE");
    // Several names share 1 and none is an enable cap: the number is clearest.
    assert_eq!(w("glEnable", &[1]), "glEnable 0x0001");
    assert_eq!(w("glEnable", &[0x1234_5678]), "glEnable 0x12345678");
    assert_eq!(
        w("glShadeModel", &[GL_SMOOTH as i64]),
        "glShadeModel GL_SMOOTH"
    );
    // Every such text parses back to the value.
    for (name, v) in [
        ("glEnable", 1),
        ("glEnable", 0),
        ("glBlendFunc", 0),
        ("glClear", 0x4201),
    ] {
        let args = if name == "glBlendFunc" {
            ints(&[v, v])
        } else {
            ints(&[v])
        };
        let c = call(name, args);
        let back = parse(&write_call(&c), "x").unwrap();
        assert_eq!(back.calls[0].args, c.args);
    }
}

#[test]
fn floats_are_exact_and_short() {
    let t = |v: f64| write_call(&call("glVertex2d", vec![Arg::Float(v), Arg::Float(0.0)]));
    assert_eq!(t(0.1), "glVertex2d 0.1 0.0");
    assert_eq!(t(f64::from(0.1f32)), "glVertex2d 0.1f 0.0");
    assert_eq!(t(0.5), "glVertex2d 0.5 0.0");
    assert_eq!(t(-0.0), "glVertex2d -0.0 0.0");
    assert_eq!(t(1e-7), "glVertex2d 1e-7 0.0");
    assert_eq!(t(f64::from(1e-7f32)), "glVertex2d 1e-7f 0.0");
    assert_eq!(t(1e300), "glVertex2d 1e300 0.0");
    assert_eq!(t(f64::INFINITY), "glVertex2d inf 0.0");
    assert_eq!(t(f64::NEG_INFINITY), "glVertex2d -inf 0.0");
    assert_eq!(t(f64::NAN), "glVertex2d nan 0.0");
    for v in [
        0.1,
        f64::from(0.1f32),
        -0.0,
        1e-7,
        f64::from(f32::MAX),
        f64::from(f32::MIN_POSITIVE),
        5e-324,
        f64::MAX,
        1.0 / 3.0,
        f64::from(1.0f32 / 3.0),
    ] {
        let back = parse(&t(v), "x").unwrap();
        match back.calls[0].args[0] {
            Arg::Float(b) => assert_eq!(b.to_bits(), v.to_bits(), "{v:e} -> {}", t(v)),
            ref a => panic!("{a:?}"),
        }
    }
    let back = parse(&t(f64::NAN), "x").unwrap();
    assert!(matches!(back.calls[0].args[0], Arg::Float(v) if v.is_nan()));
}

#[test]
fn lecture_cube_streams_rewrite_to_the_same_calls() {
    for name in ["lecture-cube-flat", "lecture-cube-smooth"] {
        let path = format!("{}/examples/{name}.glt", env!("CARGO_MANIFEST_DIR"));
        let s = minigl::glt::parse_file(&path).unwrap();
        let text = write(&s);
        let back = parse(&text, "w").unwrap();
        assert_eq!(back.calls.len(), s.calls.len());
        for (i, (a, b)) in s.calls.iter().zip(&back.calls).enumerate() {
            assert_eq!((a.func, &a.args), (b.func, &b.args));
            assert_eq!(b.line, i + 2);
        }
        assert!(
            text.contains("\nglClear GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT\n"),
            "{text}"
        );
        assert!(
            text.contains("\nglMaterialfv GL_FRONT GL_AMBIENT_AND_DIFFUSE {0.0 0.7f 0.0 1.0}\n"),
            "{text}"
        );
        assert_eq!(write(&back), text);
    }
}
