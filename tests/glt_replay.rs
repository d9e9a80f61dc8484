//! Replay on any `Gl` and the recorder: calls reach the trait with the right C
//! values, queries print their lines, and a recorded program round-trips
//! through text to the identical stream and the identical calls.

mod glt_support;

use glt_support::{random_call, Lcg, LogGl};
use minigl::gl::*;
use minigl::glt::{
    format_query, parse, replay, replay_call, write, Arg, QueryValue, Recorder, Stream, SIGNATURES,
};
use minigl::Gl;

fn replay_text(text: &str) -> (Vec<String>, Vec<String>) {
    let s = parse(text, "r.glt").unwrap_or_else(|e| panic!("{e}"));
    let mut gl = LogGl::default();
    let lines = replay(&s, &mut gl);
    (gl.log, lines)
}

#[test]
fn calls_reach_gl_with_c_values() {
    let (log, lines) = replay_text(
        "@size 8 8
glBegin GL_TRIANGLES
glVertex3f 0.1 2 -3
glVertex3d 0.1 2 -3
glVertex2i -7 0x10
glVertex4s -32768 0 1 32767
glNormal3b -128 0 127
glColor3ub 255 0 7
glColor4ubv {1 2 3 255}
glVertex3fv {0.5 1e-3 -0.0}
glVertex2sv 1 -2
glEnd
glClear GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT
glLightfv GL_LIGHT0 GL_POSITION {1 2 3 0}
glLightiv GL_LIGHT0 GL_SPOT_EXPONENT {9}
glDepthMask GL_FALSE
glClipPlane GL_CLIP_PLANE1 {1 0 0 0.25}
gluPerspective 45 1.5 0.1 100
glViewport 0 0 -1 8
",
    );
    let expect = [
        "glBegin(4)",
        "glVertex3f(0.1, 2.0, -3.0)",
        "glVertex3d(0.1, 2.0, -3.0)",
        "glVertex2i(-7, 16)",
        "glVertex4s(-32768, 0, 1, 32767)",
        "glNormal3b(-128, 0, 127)",
        "glColor3ub(255, 0, 7)",
        "glColor4ubv([1, 2, 3, 255])",
        "glVertex3fv([0.5, 0.001, -0.0])",
        "glVertex2sv([1, -2])",
        "glEnd()",
        "glClear(16640)",
        "glLightfv(16384, 4611, [1.0, 2.0, 3.0, 0.0])",
        "glLightiv(16384, 4613, [9])",
        "glDepthMask(0)",
        "glClipPlane(12289, [1.0, 0.0, 0.0, 0.25])",
        "gluPerspective(45.0, 1.5, 0.1, 100.0)",
        "glViewport(0, 0, -1, 8)",
    ];
    assert_eq!(log, expect);
    assert!(lines.is_empty());
    // `glVertex3f 0.1` reaches GL as the float nearest 0.1.
    let s = parse("glVertex3f 0.1 0 0", "x").unwrap();
    struct Probe(f32);
    impl Probe {
        fn run(&mut self, s: &Stream) {
            let mut gl = LogGl::default();
            replay(s, &mut gl);
            self.0 = gl.log[0]["glVertex3f(".len()..]
                .split(',')
                .next()
                .unwrap()
                .parse()
                .unwrap();
        }
    }
    let mut p = Probe(0.0);
    p.run(&s);
    assert_eq!(p.0.to_bits(), 0.1f32.to_bits());
}

#[test]
fn queries_print_lines_with_their_line_numbers() {
    let (log, lines) = replay_text(
        "glGetError
# a comment
glIsEnabled GL_LIGHTING
glGetFloatv GL_VIEWPORT
glGetDoublev GL_DEPTH_RANGE
glGetIntegerv GL_MATRIX_MODE
glGetBooleanv GL_COLOR_WRITEMASK
glGetLightfv GL_LIGHT0 GL_SPOT_DIRECTION
glGetMaterialfv GL_BACK GL_SHININESS
glGetClipPlane GL_CLIP_PLANE0
glReadPixels 0 0 2 1 GL_RGBA GL_UNSIGNED_BYTE
glReadPixels 0 0 2 1 GL_RGB GL_UNSIGNED_BYTE
glGetFloatv GL_FOG
glGetFloatv GL_TRIANGLES
glGetError
",
    );
    assert_eq!(log.len(), 14);
    assert_eq!(log[2], "glGetFloatv(2978, out[4])");
    assert_eq!(log[8], "glGetClipPlane(12288, out[4])");
    assert_eq!(log[9], "glReadPixels(0, 0, 2, 1, 6408, 5121, out[8])");
    assert_eq!(log[10], "glReadPixels(0, 0, 2, 1, 6407, 5121, out[0])");
    // LogGl answers call n with values derived from n (see glt_support).
    let expect = [
        "1: glGetError -> GL_NO_ERROR",
        "3: glIsEnabled GL_LIGHTING -> GL_TRUE",
        "4: glGetFloatv GL_VIEWPORT -> {0.2 0.45 0.7 0.95}",
        "5: glGetDoublev GL_DEPTH_RANGE -> {1 1.125}",
        "6: glGetIntegerv GL_MATRIX_MODE -> {1}",
        "7: glGetBooleanv GL_COLOR_WRITEMASK -> {GL_TRUE GL_TRUE GL_TRUE GL_TRUE}",
        "8: glGetLightfv GL_LIGHT0 GL_SPOT_DIRECTION -> {0.6 0.85 1.1}",
        "9: glGetMaterialfv GL_BACK GL_SHININESS -> {0.7}",
        "10: glGetClipPlane GL_CLIP_PLANE0 -> {2.6666666666666665 2.7916666666666665 2.9166666666666665 3.0416666666666665}",
        "11: glReadPixels 0 0 2 1 GL_RGBA GL_UNSIGNED_BYTE -> {9 46 83 120 157 194 231 12}",
        "12: glReadPixels 0 0 2 1 GL_RGB GL_UNSIGNED_BYTE -> {}",
        // A capability has one value, modelled or not; a name that is no state none.
        "13: glGetFloatv GL_FOG -> {1.1}",
        "14: glGetFloatv GL_TRIANGLES -> {}",
        "15: glGetError -> GL_INVALID_ENUM",
    ];
    assert_eq!(lines, expect);
}

#[test]
fn replay_call_returns_none_for_non_queries() {
    let s = parse("glEnd\nglGetError", "x").unwrap();
    let mut gl = LogGl::default();
    assert_eq!(replay_call(&s.calls[0], &mut gl), None);
    assert_eq!(
        replay_call(&s.calls[1], &mut gl).as_deref(),
        Some("2: glGetError -> GL_INVALID_ENUM")
    );
}

#[test]
fn hand_built_calls_with_missing_args_do_not_panic() {
    let s = parse("glVertex3f 1 2 3\nglLoadMatrixf {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}\nglGetFloatv GL_VIEWPORT", "x").unwrap();
    let mut gl = LogGl::default();
    for c in &s.calls {
        let mut c = c.clone();
        c.args.clear();
        replay_call(&c, &mut gl);
    }
    assert_eq!(gl.log[0], "glVertex3f(0.0, 0.0, 0.0)");
    assert_eq!(gl.log[1], format!("glLoadMatrixf({:?})", [0.0f32; 16]));
    assert_eq!(gl.log[2], "glGetFloatv(0, out[0])");
}

/// A program written against the Gl trait, with queries whose answers it keeps.
fn program<G: Gl>(gl: &mut G) -> Vec<(usize, QueryValue)> {
    let mut answers = Vec::new();
    gl.viewport(0, 0, 64, 48);
    gl.clear_color(0.1, 0.2, 0.3, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.glu_perspective(60.0, 4.0 / 3.0, 0.5, 20.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.glu_look_at(0.0, 1.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 1.0, 0.0]);
    gl.materialfv(GL_FRONT, GL_SHININESS, &[20.0]);
    gl.light_modeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as i32);
    gl.blend_func(GL_ZERO, GL_ONE);
    gl.depth_mask(GL_FALSE as u8);
    gl.color_mask(1, 1, 0, 1);
    gl.rotatef(33.3, 0.0, 1.0, 0.0);
    gl.begin(GL_TRIANGLES);
    for i in 0..3 {
        let a = i as f32 * 2.1;
        gl.color4ub(255, (i * 80) as u8, 0, 255);
        gl.normal3f(0.0, 0.0, 1.0);
        gl.vertex3f(a.cos(), a.sin(), -0.1 * i as f32);
    }
    gl.vertex2d(0.1, 1.0 / 3.0);
    gl.end();
    let mut m = [0.0f32; 16];
    gl.get_floatv(GL_MODELVIEW_MATRIX, &mut m);
    answers.push((
        16,
        QueryValue::Floats(m.iter().map(|&x| f64::from(x)).collect()),
    ));
    let e = gl.get_error();
    answers.push((1, QueryValue::Error(e)));
    let b = gl.is_enabled(GL_LIGHTING);
    answers.push((1, QueryValue::Bools(vec![b != 0])));
    let mut px = vec![0u8; 2 * 2 * 4];
    gl.read_pixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, &mut px);
    answers.push((16, QueryValue::Bytes(px)));
    let mut plane = [0.0f64; 4];
    gl.get_clip_plane(GL_CLIP_PLANE0, &mut plane);
    answers.push((4, QueryValue::Floats(plane.to_vec())));
    gl.flush();
    answers
}

#[test]
fn recorded_program_round_trips() {
    let mut direct = LogGl::default();
    program(&mut direct);

    let mut rec = Recorder::new(LogGl::default());
    let answers = program(&mut rec);
    let stream = rec.stream(64, 48);
    assert_eq!(rec.calls().len(), stream.calls.len());
    let (inner, finished) = rec.clone().finish(64, 48);
    assert_eq!(finished, stream);
    assert_eq!(inner, rec.inner().clone());
    // The recorder forwards every call unchanged.
    assert_eq!(rec.into_inner().log, direct.log);
    assert_eq!(stream.calls.len(), direct.log.len());

    // Recorded lines are the lines of the written text.
    for (i, c) in stream.calls.iter().enumerate() {
        assert_eq!(c.line, i + 2);
    }
    let text = write(&stream);
    assert!(
        text.starts_with("@size 64 48\nglViewport 0 0 64 48\nglClearColor 0.1f 0.2f 0.3f 1.0\n"),
        "{text}"
    );
    assert!(
        text.contains("\ngluPerspective 60.0 1.3333333333333333 0.5 20.0\n"),
        "{text}"
    );
    assert!(text.contains("\nglBlendFunc GL_ZERO GL_ONE\n"), "{text}");
    assert!(text.contains("\nglDepthMask GL_FALSE\n"), "{text}");
    assert!(
        text.contains("\nglGetFloatv GL_MODELVIEW_MATRIX\n"),
        "{text}"
    );
    let parsed = parse(&text, "rec.glt").unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(parsed, stream);

    // Replaying the text makes the same calls and prints what the program saw.
    let mut again = LogGl::default();
    let lines = replay(&parsed, &mut again);
    assert_eq!(again.log, direct.log);
    let queries: Vec<_> = stream.calls.iter().filter(|c| c.func.is_query()).collect();
    assert_eq!(queries.len(), answers.len());
    let expect: Vec<String> = queries
        .iter()
        .zip(&answers)
        .map(|(c, (n, v))| {
            if c.func.ret == minigl::glt::Ret::Void {
                assert_eq!(c.args.last(), Some(&Arg::Out(*n)), "{}", c.func.name);
            }
            format_query(c, v)
        })
        .collect();
    assert_eq!(lines, expect);
    assert_eq!(replay(&stream, &mut LogGl::default()), lines);
}

#[test]
fn recorder_keeps_what_gl_reads() {
    let mut rec = Recorder::new(LogGl::default());
    // GL reads one value for GL_SPOT_CUTOFF; the stream holds one.
    rec.lightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &[45.0, 1.0, 2.0, 3.0]);
    // An invalid pname keeps all values (GL raises GL_INVALID_ENUM).
    rec.lightfv(GL_LIGHT0, GL_POINT_SIZE, &[1.0, 2.0]);
    // The output array is recorded by the length a stream gives it.
    let mut big = [0.0f32; 16];
    rec.get_floatv(GL_VIEWPORT, &mut big);
    let mut px = [0u8; 3];
    rec.read_pixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, &mut px);
    let s = rec.stream(8, 8);
    assert_eq!(s.calls[0].args[2], Arg::Array(vec![45.0]));
    assert_eq!(s.calls[1].args[2], Arg::Array(vec![1.0, 2.0]));
    assert_eq!(s.calls[2].args[1], Arg::Out(4));
    assert_eq!(s.calls[3].args[6], Arg::Out(0));
    assert_eq!(parse(&write(&s), "x").unwrap(), s);
    // The inner Gl saw the slices as passed.
    assert_eq!(
        rec.inner().log[0],
        "glLightfv(16384, 4614, [45.0, 1.0, 2.0, 3.0])"
    );
    assert_eq!(rec.inner().log[2], "glGetFloatv(2978, out[16])");
}

#[test]
fn every_function_replays_into_the_recorder_unchanged() {
    let mut r = Lcg(77);
    for round in 0..25 {
        let calls = SIGNATURES
            .iter()
            .enumerate()
            .map(|(i, sig)| random_call(&mut r, sig, i + 2, true))
            .collect();
        let stream = Stream {
            width: 32,
            height: 16,
            calls,
        };
        let mut rec = Recorder::new(LogGl::default());
        let lines = replay(&stream, &mut rec);
        let recorded = rec.stream(32, 16);
        for (a, b) in stream.calls.iter().zip(&recorded.calls) {
            assert_eq!(a, b, "round {round}");
        }
        assert_eq!(recorded, stream);
        // The same calls reach a Gl directly as through the recorder.
        let mut direct = LogGl::default();
        assert_eq!(replay(&stream, &mut direct), lines);
        assert_eq!(rec.into_inner().log, direct.log);
    }
}
