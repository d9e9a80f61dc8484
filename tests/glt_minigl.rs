//! Streams on minigl's own Context: the lecture's cube streams render, GL errors are
//! GL's, unmodelled GL stops the replay at its line, and a recorded program
//! replays to the identical image and query text.

use minigl::gl::*;
use minigl::glt::{
    format_query, parse, parse_file, replay_minigl, write, QueryValue, Recorder, ReplayError,
    Stream,
};
use minigl::{Context, Gl};

fn run(text: &str) -> Result<(Context, Vec<String>), ReplayError> {
    replay_minigl(&parse(text, "m.glt").unwrap_or_else(|e| panic!("{e}")))
}

#[test]
fn lecture_cube_streams_render() {
    for name in ["lecture-cube-flat", "lecture-cube-smooth"] {
        let s = parse_file(format!(
            "{}/examples/{name}.glt",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let (mut ctx, lines) = replay_minigl(&s).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(lines.is_empty());
        assert_eq!((ctx.width(), ctx.height()), (256, 256));
        let buf = ctx.color_buffer().to_vec();
        let px = |x: usize, y: usize| &buf[(y * 256 + x) * 4..][..4];
        // Cleared to white; the lit green cube covers the centre.
        assert_eq!(px(0, 0), &[255, 255, 255, 255]);
        let c = px(128, 128);
        assert!(c[1] > c[0] && c[1] > c[2], "{name}: centre {c:?}");
    }
}

#[test]
fn queries_on_a_fresh_context() {
    let (_, lines) = run("@size 4 2\nglGetFloatv GL_MODELVIEW_MATRIX\nglGetIntegerv GL_VIEWPORT\nglIsEnabled GL_LIGHTING\nglGetError").unwrap();
    assert_eq!(
        lines,
        [
            "2: glGetFloatv GL_MODELVIEW_MATRIX -> {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}",
            "3: glGetIntegerv GL_VIEWPORT -> {0 0 4 2}",
            "4: glIsEnabled GL_LIGHTING -> GL_FALSE",
            "5: glGetError -> GL_NO_ERROR",
        ]
    );
}

#[test]
fn gl_errors_are_not_replay_errors() {
    let (_, lines) = run("glBegin GL_POINTS\nglMatrixMode GL_MODELVIEW\nglEnd\nglGetError\nglEnable 0x1234\nglGetError\nglGetError").unwrap();
    assert_eq!(
        lines,
        [
            "4: glGetError -> GL_INVALID_OPERATION",
            "6: glGetError -> GL_INVALID_ENUM",
            "7: glGetError -> GL_NO_ERROR"
        ]
    );
}

#[test]
fn unmodelled_gl_is_refused_with_its_position() {
    let e = run("glClear GL_COLOR_BUFFER_BIT\n# textures\n  glEnable GL_TEXTURE_2D\nglGetError\n")
        .unwrap_err();
    assert_eq!(e.line(), Some(3));
    let ReplayError::Unmodelled { calls, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!((calls[0].line, calls[0].col), (3, 3));
    assert_eq!(
        e.to_string(),
        "3:3: glEnable(GL_TEXTURE_2D) is outside the modelled subset"
    );
    assert_eq!(
        e.in_file("m.glt").to_string(),
        "m.glt:3:3: glEnable(GL_TEXTURE_2D) is outside the modelled subset"
    );
}

#[test]
fn every_unmodelled_call_is_listed_with_a_count() {
    let text = "glEnable GL_TEXTURE_2D\nglMatrixMode GL_TEXTURE\nglClear GL_COLOR_BUFFER_BIT\nglEnable GL_FOG\n";
    let e = run(text).unwrap_err().in_file("p.glt");
    assert_eq!(
        e.to_string(),
        "p.glt: 3 calls are outside the modelled subset:\n  \
         p.glt:1:1: glEnable(GL_TEXTURE_2D)\n  \
         p.glt:2:1: glMatrixMode(GL_TEXTURE)\n  \
         p.glt:4:1: glEnable(GL_FOG)"
    );
    // Unmodelled functions are found when parsing, together with the modelled calls'
    // refusals, in stream order.
    let text = "glEnable GL_TEXTURE_2D\nglTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);\nglFlush\n glFogf GL_FOG_DENSITY 1\n";
    let e = parse(text, "q.glt").unwrap_err();
    assert_eq!(e.kind, minigl::glt::ParseErrorKind::Unmodelled);
    assert_eq!((e.line, e.col), (1, 1));
    assert_eq!(
        e.to_string(),
        "q.glt: 3 calls are outside the modelled subset:\n  \
         q.glt:1:1: glEnable(GL_TEXTURE_2D)\n  \
         q.glt:2:1: glTexImage2D\n  \
         q.glt:4:2: glFogf"
    );
    // A malformed line is still the error, whatever the unmodelled calls.
    let e = parse("glTexImage2D 1\nglBegin(\n", "r.glt").unwrap_err();
    assert_eq!(e.kind, minigl::glt::ParseErrorKind::Syntax);
}

#[test]
fn refused_size_is_an_error() {
    let s = Stream {
        width: 0,
        height: 5,
        calls: vec![],
    };
    let e = replay_minigl(&s).unwrap_err();
    assert!(matches!(e, ReplayError::Context(_)), "{e}");
    assert_eq!(e.line(), None);
    assert!(
        e.to_string().starts_with("cannot create the context: "),
        "{e}"
    );
}

#[test]
fn read_pixels_prints_the_colour_buffer() {
    let (mut ctx, lines) = run(
        "@size 2 2\nglClearColor 1 0.5 0 1\nglClear GL_COLOR_BUFFER_BIT\nglReadPixels 0 0 2 2 GL_RGBA GL_UNSIGNED_BYTE",
    )
    .unwrap();
    let bytes: Vec<String> = ctx.color_buffer().iter().map(u8::to_string).collect();
    assert_eq!(
        lines,
        [format!(
            "4: glReadPixels 0 0 2 2 GL_RGBA GL_UNSIGNED_BYTE -> {{{}}}",
            bytes.join(" ")
        )]
    );
    assert_eq!(&ctx.color_buffer()[..4], &[255, 128, 0, 255]);
}

/// A small lit, blended, clipped scene, with queries along the way.
fn scene<G: Gl>(gl: &mut G) -> Vec<QueryValue> {
    let mut q = Vec::new();
    gl.clear_color(0.2, 0.2, 0.25, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.enable(GL_DEPTH_TEST);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.glu_perspective(50.0, 1.25, 1.0, 10.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(1.0, 1.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[1.0, 2.0, 3.0, 1.0]);
    gl.materialfv(
        GL_FRONT_AND_BACK,
        GL_AMBIENT_AND_DIFFUSE,
        &[0.8, 0.3, 0.1, 1.0],
    );
    gl.materialf(GL_FRONT, GL_SHININESS, 30.0);
    gl.clip_plane(GL_CLIP_PLANE0, &[1.0, 0.0, 0.0, 0.6]);
    gl.enable(GL_CLIP_PLANE0);
    gl.rotatef(27.5, 0.3, 1.0, 0.0);
    gl.begin(GL_QUADS);
    let faces: [([f32; 3], [[f32; 3]; 4]); 3] = [
        (
            [0.0, 0.0, 1.0],
            [
                [-1.0, -1.0, 1.0],
                [1.0, -1.0, 1.0],
                [1.0, 1.0, 1.0],
                [-1.0, 1.0, 1.0],
            ],
        ),
        (
            [1.0, 0.0, 0.0],
            [
                [1.0, -1.0, 1.0],
                [1.0, -1.0, -1.0],
                [1.0, 1.0, -1.0],
                [1.0, 1.0, 1.0],
            ],
        ),
        (
            [0.0, 1.0, 0.0],
            [
                [-1.0, 1.0, 1.0],
                [1.0, 1.0, 1.0],
                [1.0, 1.0, -1.0],
                [-1.0, 1.0, -1.0],
            ],
        ),
    ];
    for (n, vs) in faces {
        gl.normal3fv(&n);
        for v in vs {
            gl.vertex3fv(&v);
        }
    }
    gl.end();
    gl.disable(GL_LIGHTING);
    gl.enable(GL_BLEND);
    gl.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.color4f(0.1, 0.9, 0.2, 0.5);
    gl.begin(GL_TRIANGLES);
    gl.vertex3d(-1.5, -1.0, 0.3);
    gl.vertex3d(1.5, -0.5, 0.1);
    gl.vertex3d(0.0, 1.7, 0.2);
    gl.end();
    let mut m = [0.0f32; 16];
    gl.get_floatv(GL_MODELVIEW_MATRIX, &mut m);
    q.push(QueryValue::Floats(
        m.iter().map(|&x| f64::from(x)).collect(),
    ));
    let mut l = [0.0f32; 4];
    gl.get_lightfv(GL_LIGHT0, GL_POSITION, &mut l);
    q.push(QueryValue::Floats(
        l.iter().map(|&x| f64::from(x)).collect(),
    ));
    q.push(QueryValue::Error(gl.get_error()));
    gl.matrix_mode(0x1234);
    q.push(QueryValue::Error(gl.get_error()));
    q
}

#[test]
fn recorded_program_replays_to_identical_image_and_queries() {
    let mut rec = Recorder::new(Context::new(40, 32).unwrap());
    let answers = scene(&mut rec);
    let stream = rec.stream(40, 32);
    let mut live = rec.into_inner();
    assert!(live.unmodelled().is_none());

    let text = write(&stream);
    let parsed = parse(&text, "scene.glt").unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(parsed, stream);
    let (mut ctx, lines) = replay_minigl(&parsed).unwrap();
    assert_eq!(ctx.color_buffer(), live.color_buffer());
    assert_ne!(ctx.color_buffer().iter().filter(|&&b| b != 0).count(), 0);

    let queries: Vec<_> = stream.calls.iter().filter(|c| c.func.is_query()).collect();
    let expect: Vec<String> = queries
        .iter()
        .zip(&answers)
        .map(|(c, v)| format_query(c, v))
        .collect();
    assert_eq!(lines, expect);
    assert!(
        lines[3].ends_with("glGetError -> GL_INVALID_ENUM"),
        "{lines:?}"
    );
    // Replaying the text directly on a Context gives the same again.
    let mut fresh = Context::new(40, 32).unwrap();
    assert_eq!(minigl::glt::replay(&parsed, &mut fresh), lines);
    assert_eq!(fresh.color_buffer(), live.color_buffer());
}
