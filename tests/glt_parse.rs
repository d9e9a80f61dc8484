//! Parsing `.glt` text: the lecture's cube streams, the syntax variants, numbers, enums,
//! arrays, directives, and every error kind with its exact line and column.

use minigl::gl::*;
use minigl::glt::{parse, parse_file, Arg, Call, ParseError, ParseErrorKind as K, Stream};

const CASES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");

fn ok(text: &str) -> Stream {
    match parse(text, "t.glt") {
        Ok(s) => s,
        Err(e) => panic!("{text:?} should parse: {e}"),
    }
}

fn one(text: &str) -> Call {
    let s = ok(text);
    assert_eq!(s.calls.len(), 1, "{text:?}");
    s.calls.into_iter().next().unwrap()
}

fn err(text: &str) -> ParseError {
    match parse(text, "t.glt") {
        Ok(s) => panic!("{text:?} should not parse, got {s:?}"),
        Err(e) => e,
    }
}

/// Asserts the error's kind and `line:col`, and that the message contains `msg`.
fn check(text: &str, kind: K, line: usize, col: usize, msg: &str) {
    let e = err(text);
    assert_eq!((e.kind, e.line, e.col), (kind, line, col), "{text:?}: {e}");
    assert!(
        e.message.contains(msg),
        "{text:?}: `{}` lacks `{msg}`",
        e.message
    );
    assert_eq!(e.to_string(), format!("t.glt:{line}:{col}: {}", e.message));
}

fn floats(a: &Arg) -> Vec<f64> {
    match a {
        Arg::Array(v) => v.clone(),
        other => panic!("not an array: {other:?}"),
    }
}

#[test]
fn lecture_cube_streams_parse() {
    for (name, shade) in [
        ("lecture-cube-flat", GL_FLAT),
        ("lecture-cube-smooth", GL_SMOOTH),
    ] {
        let path = format!("{CASES}/{name}.glt");
        let s = parse_file(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((s.width, s.height), (256, 256));
        assert_eq!(s.calls.len(), 64, "{name}");
        let first = &s.calls[0];
        assert_eq!(first.func.name, "glShadeModel");
        assert_eq!(first.args, vec![Arg::Int(shade as i64)]);
        assert_eq!(first.line, 3);
        let clear = &s.calls[3];
        assert_eq!(clear.func.name, "glClear");
        assert_eq!(
            clear.args,
            vec![Arg::Int((GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) as i64)]
        );
        let mat = &s.calls[9];
        assert_eq!(mat.func.name, "glMaterialfv");
        assert_eq!(mat.args[0], Arg::Int(GL_FRONT as i64));
        assert_eq!(mat.args[1], Arg::Int(GL_AMBIENT_AND_DIFFUSE as i64));
        // `0.7f` is the float nearest 0.7, as C makes it.
        assert_eq!(floats(&mat.args[2]), vec![0.0, f64::from(0.7f32), 0.0, 1.0]);
        let frustum = &s.calls[6];
        assert_eq!(frustum.func.name, "glFrustum");
        assert_eq!(
            frustum.args,
            [-1.0, 1.0, -1.0, 1.0, 2.0, 7.0].map(Arg::Float).to_vec()
        );
        // `glNormal3f(0, -0, -1)`: integer literals, so -0 is +0.0 as in C.
        let n = s.calls.iter().find(|c| c.line == 33).unwrap();
        assert_eq!(n.func.name, "glNormal3f");
        match n.args[1] {
            Arg::Float(v) => assert!(v == 0.0 && v.is_sign_positive()),
            ref a => panic!("{a:?}"),
        }
        assert_eq!(s.calls.last().unwrap().func.name, "glFlush");
        assert_eq!(s.calls.last().unwrap().line, 67);
    }
}

#[test]
fn c_syntax_and_plain_syntax_are_the_same_call() {
    let pairs = [
        ("glVertex3f -0.5 0.5 0.5", "glVertex3f(-0.5f, 0.5f, 0.5f);"),
        ("glVertex3f -0.5 0.5 0.5", "glVertex3f(-0.5, 0.5, 0.5)"),
        ("glVertex3f -0.5 0.5 0.5", "glVertex3f -0.5, 0.5, 0.5;"),
        (
            "glVertex3f -0.5 0.5 0.5",
            "  glVertex3f\t( -0.5 ,0.5,0.5 ) ;  ",
        ),
        (
            "glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT",
            "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);",
        ),
        (
            "glLightfv GL_LIGHT0 GL_POSITION 1 1 1 0",
            "glLightfv(GL_LIGHT0, GL_POSITION, {1.0f, 1.0f, 1.0f, 0.0f});",
        ),
        (
            "glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0}",
            "glLightfv(GL_LIGHT0,GL_POSITION,{1,1,1,0})",
        ),
        ("glEnd", "glEnd();"),
        ("glEnd", "glEnd()"),
        ("glEnd", "glEnd;"),
        ("glBegin 9", "glBegin(GL_POLYGON);"),
        ("glBegin 0x9", "glBegin(GL_POLYGON)"),
        ("glDepthMask 1", "glDepthMask(GL_TRUE);"),
        ("glColor3ub 255 0 0x7f", "glColor3ub(255u, 0, 127);"),
        (
            "glViewport 0 0 256 256",
            "glViewport(0, 0, 256, 256); // the whole window",
        ),
        (
            "glFrustum -1 1 -1 1 2 7",
            "glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 7.0); # as in the lecture",
        ),
        (
            "glGetFloatv GL_MODELVIEW_MATRIX",
            "glGetFloatv(GL_MODELVIEW_MATRIX);",
        ),
    ];
    for (plain, c) in pairs {
        let a = one(plain);
        let b = one(c);
        assert_eq!((a.func, &a.args), (b.func, &b.args), "{plain:?} vs {c:?}");
    }
}

#[test]
fn comments_blank_lines_and_line_numbers() {
    let s = ok("# header\n\n   // note\nglBegin GL_POINTS # trailing\r\n\t\nglEnd // done\n");
    let lines: Vec<usize> = s.calls.iter().map(|c| c.line).collect();
    assert_eq!(lines, vec![4, 6]);
    assert_eq!((s.width, s.height), (256, 256));
    assert!(ok("").calls.is_empty());
    assert!(ok("\u{feff}glEnd\n").calls.len() == 1);
}

#[test]
fn numbers() {
    let v = |text: &str| match one(&format!("glVertex2d {text} 0")).args[0] {
        Arg::Float(v) => v,
        ref a => panic!("{a:?}"),
    };
    assert_eq!(v("1"), 1.0);
    assert_eq!(v("-3"), -3.0);
    assert_eq!(v("+3"), 3.0);
    assert_eq!(v("0x10"), 16.0);
    assert_eq!(v("1."), 1.0);
    assert_eq!(v(".25"), 0.25);
    assert_eq!(v("-2.5e-1"), -0.25);
    assert_eq!(v("1E3"), 1000.0);
    assert_eq!(v("1e+3"), 1000.0);
    assert_eq!(v("0.1"), 0.1);
    assert_eq!(v("0.1f"), f64::from(0.1f32));
    assert_eq!(v("0.1F"), f64::from(0.1f32));
    assert_eq!(v("1f"), 1.0);
    assert_eq!(v("inf"), f64::INFINITY);
    assert_eq!(v("-inf"), f64::NEG_INFINITY);
    assert!(v("nan").is_nan());
    assert!(v("-0.0").is_sign_negative());
    assert_eq!(v("1e-400"), 0.0);
    // Ints to the C type's range.
    let i = |text: &str| one(text).args;
    assert_eq!(
        i("glVertex2i -2147483648 2147483647"),
        vec![Arg::Int(i32::MIN as i64), Arg::Int(i32::MAX as i64)]
    );
    assert_eq!(
        i("glVertex2s -32768 0x7fff"),
        vec![Arg::Int(-32768), Arg::Int(32767)]
    );
    assert_eq!(
        i("glNormal3b -128 127 0"),
        vec![Arg::Int(-128), Arg::Int(127), Arg::Int(0)]
    );
    assert_eq!(
        i("glColor3ub 0 255 0xFF"),
        vec![Arg::Int(0), Arg::Int(255), Arg::Int(255)]
    );
    assert_eq!(
        i("glViewport 0 0 -1 -5"),
        vec![Arg::Int(0), Arg::Int(0), Arg::Int(-1), Arg::Int(-5)]
    );
    assert_eq!(i("glEnable 0xFFFFFFFF"), vec![Arg::Int(u32::MAX as i64)]);
    // Enum names are integer constants, usable for int and float parameters.
    assert_eq!(
        i("glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR"),
        vec![
            Arg::Int(GL_LIGHT_MODEL_COLOR_CONTROL as i64),
            Arg::Int(GL_SEPARATE_SPECULAR_COLOR as i64)
        ]
    );
    assert_eq!(
        i("glLightModelf GL_LIGHT_MODEL_TWO_SIDE GL_TRUE"),
        vec![Arg::Int(GL_LIGHT_MODEL_TWO_SIDE as i64), Arg::Float(1.0)]
    );
    // A float param keeps the literal's double value; the replayer rounds to f32.
    assert_eq!(
        i("glVertex2f 0.1 1e38"),
        vec![Arg::Float(0.1), Arg::Float(1e38)]
    );
}

#[test]
fn arrays_and_out_params() {
    let c = one("glLoadMatrixf {1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1}");
    assert_eq!(floats(&c.args[0]).len(), 16);
    let c = one("glLoadMatrixd 1 0 0 0 0 1 0 0 0 0 1 0 0.5 0 0 1");
    assert_eq!(floats(&c.args[0])[12], 0.5);
    assert_eq!(
        floats(&one("glMaterialfv GL_FRONT GL_SHININESS {20}").args[2]),
        vec![20.0]
    );
    assert_eq!(
        floats(&one("glMaterialfv GL_FRONT GL_SHININESS 20").args[2]),
        vec![20.0]
    );
    assert_eq!(
        floats(&one("glLightfv GL_LIGHT1 GL_SPOT_DIRECTION {0 0 -1}").args[2]),
        vec![0.0, 0.0, -1.0]
    );
    assert_eq!(
        floats(&one("glLightiv GL_LIGHT1 GL_DIFFUSE {1 2 3 0x7fffffff}").args[2]),
        vec![1.0, 2.0, 3.0, 2147483647.0]
    );
    assert_eq!(
        floats(&one("glLightModeliv GL_LIGHT_MODEL_TWO_SIDE {GL_TRUE}").args[1]),
        vec![1.0]
    );
    assert_eq!(
        floats(&one("glColor4ubv {255 128 0 1}").args[0]),
        vec![255.0, 128.0, 0.0, 1.0]
    );
    // A pname invalid for the function: any count >= 1; GL raises GL_INVALID_ENUM on replay.
    assert_eq!(
        floats(&one("glLightfv GL_LIGHT0 GL_SHININESS {1 2 3 4 5}").args[2]).len(),
        5
    );
    assert_eq!(
        floats(&one("glMaterialfv GL_FRONT 0x1234 7").args[2]),
        vec![7.0]
    );
    // Out params are not written; their length comes from the signature.
    assert_eq!(one("glGetFloatv GL_MODELVIEW_MATRIX").args[1], Arg::Out(16));
    assert_eq!(one("glGetIntegerv GL_VIEWPORT").args[1], Arg::Out(4));
    assert_eq!(one("glGetBooleanv GL_DEPTH_WRITEMASK").args[1], Arg::Out(1));
    assert_eq!(one("glGetDoublev GL_DEPTH_RANGE").args[1], Arg::Out(2));
    assert_eq!(one("glGetFloatv GL_POINTS").args[1], Arg::Out(0));
    assert_eq!(
        one("glGetLightfv GL_LIGHT0 GL_POSITION").args[2],
        Arg::Out(4)
    );
    assert_eq!(
        one("glGetLightfv GL_LIGHT0 GL_SPOT_CUTOFF").args[2],
        Arg::Out(1)
    );
    assert_eq!(
        one("glGetMaterialfv GL_FRONT GL_SHININESS").args[2],
        Arg::Out(1)
    );
    assert_eq!(one("glGetClipPlane GL_CLIP_PLANE0").args[1], Arg::Out(4));
    assert_eq!(
        one("glReadPixels 0 0 3 2 GL_RGBA GL_UNSIGNED_BYTE").args[6],
        Arg::Out(24)
    );
    assert_eq!(
        one("glReadPixels 0 0 3 2 GL_RGB GL_UNSIGNED_BYTE").args[6],
        Arg::Out(0)
    );
    assert_eq!(
        one("glReadPixels 0 0 -3 2 GL_RGBA GL_UNSIGNED_BYTE").args[6],
        Arg::Out(0)
    );
    let q = one("glIsEnabled GL_LIGHTING");
    assert_eq!(q.args, vec![Arg::Int(GL_LIGHTING as i64)]);
    assert!(one("glGetError").args.is_empty());
}

#[test]
fn size_directive() {
    let s = ok("# comment first\n@size 64 32\nglEnd\n");
    assert_eq!((s.width, s.height), (64, 32));
    assert_eq!(s.calls[0].line, 3);
    let s = ok("@size 1 16384 # tall");
    assert_eq!((s.width, s.height, s.calls.len()), (1, 16384, 0));
    assert_eq!((ok("@size 0x10 8").width), 16);
}

#[test]
fn unknown_function() {
    check(
        "glEnd\n  glVertex5f 1 2 3 4 5",
        K::UnknownFunction,
        2,
        3,
        "unknown function `glVertex5f`",
    );
    check(
        "glVertx3f 1 2 3",
        K::UnknownFunction,
        1,
        1,
        "did you mean `glVertex3f`?",
    );
    check(
        "\n\nfoo(1)",
        K::UnknownFunction,
        3,
        1,
        "expected a GL function name",
    );
    check("glend()", K::UnknownFunction, 1, 1, "did you mean `glEnd`?");
    check(
        "1.0 2.0",
        K::UnknownFunction,
        1,
        1,
        "unknown function `1.0`",
    );
}

#[test]
fn unmodelled_function() {
    check(
        "glEnd\nglTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);",
        K::Unmodelled,
        2,
        1,
        "glTexImage2D is outside the modelled subset",
    );
    let e = err("  glFogf GL_FOG_DENSITY 1");
    assert_eq!(
        e.to_string(),
        "t.glt:1:3: glFogf is outside the modelled subset"
    );
    check(
        "gluNewTess",
        K::Unmodelled,
        1,
        1,
        "gluNewTess is outside the modelled subset",
    );
}

#[test]
fn unknown_enum() {
    check(
        "glBegin(GL_POLYGONS);",
        K::UnknownEnum,
        1,
        9,
        "unknown enum `GL_POLYGONS`",
    );
    check(
        "glBegin(GL_POLYGONS);",
        K::UnknownEnum,
        1,
        9,
        "did you mean `GL_POLYGON`?",
    );
    check(
        "glClear GL_COLOR_BUFFER_BIT | GL_DEPTH_BIT",
        K::UnknownEnum,
        1,
        31,
        "`GL_DEPTH_BIT`",
    );
    check(
        "glEnable LIGHTING",
        K::UnknownEnum,
        1,
        10,
        "expected a GL_ name or a number for a GLenum",
    );
    check(
        "glEnable LIGHTING",
        K::UnknownEnum,
        1,
        10,
        "did you mean `GL_LIGHTING`?",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION {1 GL_FOO 1 0}",
        K::UnknownEnum,
        1,
        36,
        "`GL_FOO`",
    );
    check("glDepthMask yes", K::UnknownEnum, 1, 13, "GLboolean");
}

#[test]
fn bad_number() {
    check(
        "glVertex3f 1 2 x",
        K::BadNumber,
        1,
        16,
        "expected a number for a GLfloat, found `x`",
    );
    check(
        "glVertex3f 1 2.0.0 3",
        K::BadNumber,
        1,
        14,
        "malformed number `2.0.0`",
    );
    check("glVertex3f 1 2e 3", K::BadNumber, 1, 14, "malformed number");
    check("glVertex3f 1 0x 3", K::BadNumber, 1, 14, "malformed number");
    check("glVertex3f 1 - 3", K::BadNumber, 1, 14, "malformed number");
    check(
        "glVertex2i 1 2.5",
        K::BadNumber,
        1,
        14,
        "`2.5` is a floating-point value; a GLint takes an integer",
    );
    check("glVertex2i 1 2f", K::BadNumber, 1, 14, "floating-point");
    check("glVertex2i 1 nan", K::BadNumber, 1, 14, "floating-point");
    check(
        "glBegin 1.0",
        K::BadNumber,
        1,
        9,
        "a GLenum takes an integer or a GL_ name",
    );
    check("glVertex2i 010 1", K::BadNumber, 1, 12, "octal");
    check(
        "glColor4ubv {1 2 3 4.5}",
        K::BadNumber,
        1,
        20,
        "GLubyte takes an integer",
    );
    check(
        "glVertex2d 1 2.0ff",
        K::BadNumber,
        1,
        14,
        "malformed number",
    );
}

#[test]
fn out_of_range() {
    check(
        "glColor3ub 300 0 0",
        K::OutOfRange,
        1,
        12,
        "`300` is out of range for a GLubyte (0 to 255)",
    );
    check("glColor3ub 0 -1 0", K::OutOfRange, 1, 14, "GLubyte");
    check(
        "glNormal3b 0 0 128",
        K::OutOfRange,
        1,
        16,
        "GLbyte (-128 to 127)",
    );
    check("glVertex2s 32768 0", K::OutOfRange, 1, 12, "GLshort");
    check("glVertex2i 2147483648 0", K::OutOfRange, 1, 12, "GLint");
    check(
        "glViewport 0 0 0x80000000 1",
        K::OutOfRange,
        1,
        16,
        "GLsizei",
    );
    check("glEnable -1", K::OutOfRange, 1, 10, "GLenum");
    check("glEnable 0x100000000", K::OutOfRange, 1, 10, "GLenum");
    check("glDepthMask 256", K::OutOfRange, 1, 13, "GLboolean");
    check("glVertex2f 1e39 0", K::OutOfRange, 1, 12, "GLfloat");
    check("glVertex2d 1e400 0", K::OutOfRange, 1, 12, "GLdouble");
    check("glVertex2d 1e39f 0", K::OutOfRange, 1, 12, "overflows");
    check(
        "glVertex2d 99999999999999999999 0",
        K::OutOfRange,
        1,
        12,
        "out of range",
    );
    check("glColor4ubv {1 2 3 256}", K::OutOfRange, 1, 20, "GLubyte");
    check(
        "glReadPixels 0 0 100000 100000 GL_RGBA GL_UNSIGNED_BYTE",
        K::OutOfRange,
        1,
        18,
        "too large",
    );
}

#[test]
fn wrong_count() {
    check(
        "glVertex3f(1, 2);",
        K::WrongCount,
        1,
        16,
        "glVertex3f takes 3 arguments: GLfloat GLfloat GLfloat, found 2",
    );
    check("glVertex3f 1 2", K::WrongCount, 1, 15, "found 2");
    check("glVertex3f 1 2 3 4", K::WrongCount, 1, 18, "found 4");
    check(
        "glEnd(1)",
        K::WrongCount,
        1,
        7,
        "glEnd takes 0 arguments, found 1",
    );
    check(
        "glGetFloatv(GL_MODELVIEW_MATRIX, m);",
        K::WrongCount,
        1,
        34,
        "its output array is not written",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION {1 1 1}",
        K::WrongCount,
        1,
        33,
        "glLightfv with GL_POSITION takes 4 values (GLfloat), found 3",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION 1 1 1 0 1",
        K::WrongCount,
        1,
        41,
        "takes 4 values",
    );
    check(
        "glMaterialfv GL_FRONT GL_SHININESS {1 2}",
        K::WrongCount,
        1,
        39,
        "GL_SHININESS takes 1 value (GLfloat), found 2",
    );
    check(
        "glLoadMatrixf {1 0 0 0}",
        K::WrongCount,
        1,
        15,
        "glLoadMatrixf takes 16 values in its array (GLfloat), found 4",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION",
        K::WrongCount,
        1,
        32,
        "found 0",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION {}",
        K::WrongCount,
        1,
        33,
        "found 0",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POINTS {}",
        K::WrongCount,
        1,
        31,
        "takes at least 1 value",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0} 2",
        K::WrongCount,
        1,
        43,
        "glLightfv takes 3 arguments",
    );
    check("glColor3fv 1 2 3 {4}", K::Syntax, 1, 18, "unexpected `{`");
}

#[test]
fn syntax() {
    check(
        "glVertex3f(1, 2, 3",
        K::Syntax,
        1,
        19,
        "expected `)` to close the `(` at column 11",
    );
    check("glVertex3f(1, 2, 3;", K::Syntax, 1, 19, "expected `)`");
    check("glVertex3f 1, 2, 3)", K::Syntax, 1, 19, "unmatched `)`");
    check(
        "glVertex3f((1, 2, 3))",
        K::Syntax,
        1,
        12,
        "only one pair of parentheses",
    );
    check(
        "glVertex3f 1 (2) 3",
        K::Syntax,
        1,
        14,
        "parentheses go right after the function name",
    );
    assert_eq!(
        ok("glEnd(); glEnd();").calls.len(),
        2,
        "calls ended by `;` share a line"
    );
    check(
        "glEnd();;",
        K::Syntax,
        1,
        9,
        "expected a GL function name, found `;`",
    );
    check(
        "glEnd() x",
        K::Syntax,
        1,
        9,
        "calls that share a line each end with `;`",
    );
    check(
        "glClear GL_COLOR_BUFFER_BIT |",
        K::Syntax,
        1,
        30,
        "expected a value after `|`",
    );
    check(
        "glClear | GL_COLOR_BUFFER_BIT",
        K::Syntax,
        1,
        9,
        "expected a value",
    );
    check(
        "glEnable GL_LIGHTING | GL_LIGHT0",
        K::Syntax,
        1,
        22,
        "`|` joins the bits of a GLbitfield",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION {1 1 1 0",
        K::Syntax,
        1,
        41,
        "expected `}` to close the `{` at column 33",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION {1 {1} 1 0}",
        K::Syntax,
        1,
        36,
        "do not nest",
    );
    check(
        "glLightfv GL_LIGHT0 GL_POSITION 1 1 1 0}",
        K::Syntax,
        1,
        40,
        "unmatched `}`",
    );
    check(
        "glBegin {GL_POINTS}",
        K::Syntax,
        1,
        9,
        "argument 1 of glBegin is a single GLenum",
    );
    check(
        "(glEnd)",
        K::Syntax,
        1,
        1,
        "expected a GL function name, found `(`",
    );
}

#[test]
fn directives() {
    check(
        "glEnd\n@size 64 64",
        K::MisplacedDirective,
        2,
        1,
        "`@size` must come before the first call (the first call is on line 1)",
    );
    check(
        "@size 64 64\n  @size 32 32",
        K::MisplacedDirective,
        2,
        3,
        "`@size` given twice (first on line 1)",
    );
    check(
        "@size 0 64",
        K::OutOfRange,
        1,
        7,
        "width and height are 1 to 16384",
    );
    check("@size 64 16385", K::OutOfRange, 1, 10, "out of range");
    check("@size 64 -1", K::OutOfRange, 1, 10, "out of range");
    check("@size 64 6.5", K::BadNumber, 1, 10, "whole number");
    check("@size 64", K::WrongCount, 1, 9, "`@size` takes 2 numbers");
    check("@size 64 64 64", K::WrongCount, 1, 13, "takes 2 numbers");
    check("@size (64 64)", K::Syntax, 1, 7, "expected `@size W H`");
    check(
        "@fps 60",
        K::UnknownDirective,
        1,
        1,
        "unknown directive `@fps`",
    );
}

#[test]
fn first_error_wins_and_nothing_is_returned() {
    let e = err("glBegin GL_POINTS\nglVertex2f 0 0\nglVertex2f 0 x\nglFoo\n");
    assert_eq!((e.kind, e.line, e.col), (K::BadNumber, 3, 14));
}

#[test]
fn columns_count_characters_not_bytes() {
    // `é` is two bytes in UTF-8 but one column.
    check("glVertex2f é 0", K::BadNumber, 1, 12, "found `é`");
    check(
        "# é\nglVertex2f 0 0 # é\nglVertex2f 1 é",
        K::BadNumber,
        3,
        14,
        "`é`",
    );
}

#[test]
fn parse_file_errors() {
    let e = parse_file("/nonexistent/dir/x.glt").unwrap_err();
    assert_eq!(e.kind, K::Io);
    assert_eq!((e.line, e.col), (0, 0));
    assert!(
        e.to_string()
            .starts_with("/nonexistent/dir/x.glt: cannot read the stream"),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("glt-parse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.glt");
    std::fs::write(&bad, b"glEnd\nglBegin \xff\n").unwrap();
    let e = parse_file(&bad).unwrap_err();
    assert_eq!((e.kind, e.line, e.col), (K::Io, 2, 9), "{e}");
    let good = dir.join("good.glt");
    std::fs::write(
        &good,
        "@size 8 8\nglBegin GL_POINTS\nglVertex2f 0 0\nglFoo\n",
    )
    .unwrap();
    let e = parse_file(&good).unwrap_err();
    assert_eq!(e.file, good.display().to_string());
    assert_eq!((e.kind, e.line, e.col), (K::UnknownFunction, 4, 1));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn glu_quadrics_are_named_by_the_numbers_glunewquadric_returned() {
    let ok = parse(
        "gluNewQuadric\ngluNewQuadric()\ngluQuadricDrawStyle(2, GLU_LINE); gluSphere 1 1 8 8\ngluDeleteQuadric 1\ngluNewQuadric\ngluDisk 3 0 1 8 1",
        "t.glt",
    )
    .unwrap();
    assert_eq!(ok.calls.len(), 7);
    assert_eq!(
        ok.calls[2].args[1],
        Arg::Int(i64::from(minigl::glu::GLU_LINE))
    );
    check(
        "gluSphere 1 1 8 8",
        K::UnknownName,
        1,
        11,
        "quadric 1 was not created by gluNewQuadric (the stream has called gluNewQuadric no time yet)",
    );
    check(
        "gluNewQuadric\ngluNewQuadric\n  gluCylinder(3, 1, 1, 1, 8, 1)",
        K::UnknownName,
        3,
        15,
        "gluNewQuadric has returned 1 to 2 so far",
    );
    check(
        "gluNewQuadric\ngluDeleteQuadric 1\ngluQuadricNormals 1 GLU_FLAT",
        K::UnknownName,
        3,
        19,
        "quadric 1 was deleted on line 2",
    );
    check(
        "gluNewQuadric; gluCylinder 1 1 1 1 8 10001",
        K::OutOfRange,
        1,
        38,
        "gluCylinder with 10001 stacks is too large for a stream (at most 10000)",
    );
    check(
        "gluQuadricDrawStyle 1 GLU_FIL",
        K::UnknownEnum,
        1,
        23,
        "unknown enum `GLU_FIL`; expected a GLU_ name or a number; did you mean `GLU_FILL`?",
    );
}
