//! Properties: parsing never panics, errors point inside the text, and what
//! parses writes back to the identical stream.

use minigl::glt::{parse, write, Arg, Stream};
use proptest::prelude::*;

/// Words and punctuation that streams are made of, and some that they are not.
const VOCAB: &[&str] = &[
    "glBegin",
    "glEnd",
    "glVertex3f",
    "glVertex2i",
    "glColor3ub",
    "glNormal3b",
    "glLightfv",
    "glMaterialfv",
    "glLightModeliv",
    "glLoadMatrixd",
    "glClear",
    "glEnable",
    "glDepthMask",
    "glGetFloatv",
    "glGetError",
    "glIsEnabled",
    "glReadPixels",
    "glViewport",
    "glClipPlane",
    "gluLookAt",
    "glTexImage2D",
    "glFoo",
    "GL_POLYGON",
    "GL_POINTS",
    "GL_LIGHT0",
    "GL_POSITION",
    "GL_SHININESS",
    "GL_FRONT",
    "GL_COLOR_BUFFER_BIT",
    "GL_DEPTH_BUFFER_BIT",
    "GL_TRUE",
    "GL_RGBA",
    "GL_UNSIGNED_BYTE",
    "GL_MODELVIEW_MATRIX",
    "GL_NOPE",
    "0",
    "1",
    "-1",
    "255",
    "300",
    "0x10",
    "0xFFFFFFFF",
    "010",
    "1.5",
    "-0.5f",
    ".5",
    "1e39",
    "1e400",
    "nan",
    "inf",
    "-inf",
    "x",
    "é",
    "(",
    ")",
    "{",
    "}",
    "|",
    ";",
    ",",
    "#",
    "//",
    "@size",
    "64",
    "@",
    "\t",
];

fn soup() -> impl Strategy<Value = String> {
    let line =
        prop::collection::vec(prop::sample::select(VOCAB), 0..12).prop_map(|words| words.join(" "));
    prop::collection::vec(line, 0..8).prop_map(|lines| lines.join("\n"))
}

fn no_nan(s: &Stream) -> bool {
    s.calls.iter().all(|c| {
        c.args.iter().all(|a| match a {
            Arg::Float(v) => !v.is_nan(),
            Arg::Array(v) => v.iter().all(|x| !x.is_nan()),
            _ => true,
        })
    })
}

fn check_error_position(text: &str, r: &Result<Stream, minigl::glt::ParseError>) {
    if let Err(e) = r {
        let lines: Vec<&str> = text.lines().collect();
        assert!(e.line >= 1 && e.line <= lines.len().max(1), "{e}");
        let len = lines.get(e.line - 1).map_or(0, |l| l.chars().count());
        assert!(
            e.col >= 1 && e.col <= len + 1,
            "{e} in {:?}",
            lines.get(e.line - 1)
        );
        assert!(!e.message.is_empty());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC*") {
        let r = parse(&text, "p.glt");
        check_error_position(&text, &r);
    }

    #[test]
    fn arbitrary_bytes_as_text_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let text = String::from_utf8_lossy(&bytes);
        let r = parse(&text, "p.glt");
        check_error_position(&text, &r);
    }

    #[test]
    fn token_soup_never_panics_and_round_trips(text in soup()) {
        let r = parse(&text, "p.glt");
        check_error_position(&text, &r);
        if let Ok(s) = r {
            let back = parse(&write(&s), "w.glt").expect("written text parses");
            if no_nan(&s) {
                prop_assert_eq!(back.calls.len(), s.calls.len());
                for (a, b) in s.calls.iter().zip(&back.calls) {
                    prop_assert_eq!((a.func, &a.args), (b.func, &b.args));
                }
            }
        }
    }

    #[test]
    fn any_double_round_trips(a in any::<f64>(), b in any::<f64>()) {
        prop_assume!(!a.is_nan() && !b.is_nan());
        let s = parse(&format!("glVertex2d {} {}", fmt(a), fmt(b)), "p").unwrap();
        let back = parse(&write(&s), "w").unwrap();
        prop_assert_eq!(bits(&back), vec![a.to_bits(), b.to_bits()]);
    }

    #[test]
    fn any_float_round_trips(a in any::<f32>(), b in any::<f32>()) {
        prop_assume!(!a.is_nan() && !b.is_nan());
        let s = Stream {
            width: 1,
            height: 1,
            calls: vec![minigl::glt::Call {
                func: minigl::glt::signature("glVertex2f").unwrap(),
                args: vec![Arg::Float(f64::from(a)), Arg::Float(f64::from(b))],
                line: 2,
                col: 1,
            }],
        };
        let back = parse(&write(&s), "w").unwrap();
        prop_assert_eq!(&back, &s);
    }

    #[test]
    fn any_int_in_range_parses_and_out_of_range_does_not(v in any::<i64>()) {
        let r = parse(&format!("glVertex2i {v} 0"), "p");
        let fits = i32::try_from(v).is_ok();
        prop_assert_eq!(r.is_ok(), fits);
        if let Ok(s) = r {
            prop_assert_eq!(&s.calls[0].args[0], &Arg::Int(v));
        }
        let r = parse(&format!("glColor3ub 0 {v} 0"), "p");
        prop_assert_eq!(r.is_ok(), (0..=255).contains(&v));
    }
}

/// Exact text for a double: Rust's shortest round-trip `{:e}`.
fn fmt(v: f64) -> String {
    if v.is_infinite() {
        if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        format!("{v:e}")
    }
}

fn bits(s: &Stream) -> Vec<u64> {
    s.calls[0]
        .args
        .iter()
        .map(|a| match a {
            Arg::Float(v) => v.to_bits(),
            _ => 0,
        })
        .collect()
}
