//! Vertex arrays, display lists and client memory in `.glt` streams, on minigl alone
//! (the same streams against Mesa are in the conformance corpus and
//! `crates/mesa/tests/client_memory.rs`).

use minigl::gl::*;
use minigl::glt::{
    self, parse, replay_minigl, write, Arg, ParseErrorKind as K, Recorder, ReplayError,
};
use minigl::{Context, Gl, GlArrays, Primitive};

fn stream(text: &str) -> glt::Stream {
    parse(text, "t.glt").unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn blocks_round_trip_through_the_writer() {
    let text = "\
@size 256 256
glVertexPointer(3, GL_FLOAT, 0, {0 0.1 -0.0  1e-30 inf nan});
glColorPointer(4, GL_UNSIGNED_BYTE, 8, {255 0 7 255 1 2 3 4});
glNormalPointer(GL_DOUBLE, 0, {0.1 0.2 0.3});
glEdgeFlagPointer(0, {GL_TRUE 0 1});
glInterleavedArrays(GL_C4UB_V3F, 20, {255 0 0 255 1.5 2 3 9 9 9 9  0 255 0 255 4 5 6});
glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, {0 1 65535});
glDrawRangeElements(GL_POINTS, 0, 9, 2, GL_UNSIGNED_INT, {9 4294967295});
glMultiDrawElements(GL_TRIANGLES, {3 0}, GL_UNSIGNED_BYTE, {{0 1 2} {}}, 2);
glMultiDrawArrays(GL_LINES, {0 2}, {2 2}, 2);
glCallLists(2, GL_3_BYTES, {1 2 3 4 5 6});
glCallLists(2, GL_SHORT, {-1 7});
";
    let s = stream(text);
    let again = stream(&write(&s));
    assert_eq!(s, again, "{}", write(&s));
    let Arg::Memory(m) = &s.calls[0].args[3] else {
        panic!()
    };
    assert_eq!(m.len(), 24);
    assert_eq!(
        &m.bytes()[8..12],
        &(-0.0f32).to_ne_bytes(),
        "-0.0 keeps its sign"
    );
    let Arg::Memory(m) = &s.calls[4].args[2] else {
        panic!()
    };
    assert_eq!(
        m.len(),
        20 + 16,
        "a record of 4 bytes and 3 floats, then 4 bytes of stride"
    );
    assert!(write(&s).contains("{{0 1 2} {}}"));
}

#[test]
fn memory_arguments_are_checked_where_written() {
    let err = |t: &str| parse(t, "e.glt").unwrap_err();
    let e = err("glVertexPointer(3, GL_FLOAT, 0, 5);");
    assert_eq!((e.kind, e.line, e.col), (K::Syntax, 1, 33), "{e}");
    assert!(e.message.contains("client memory"), "{e}");
    let e = err("glDrawElements(GL_POINTS, 1, GL_UNSIGNED_BYTE, {256});");
    assert_eq!((e.kind, e.col), (K::OutOfRange, 49), "{e}");
    let e = err("glMultiDrawArrays(GL_POINTS, {0 1}, {1}, 2);");
    assert_eq!((e.kind, e.col), (K::WrongCount, 37), "{e}");
    let e = err("glMultiDrawElements(GL_POINTS, {1}, GL_UNSIGNED_BYTE, {0}, 1);");
    assert_eq!(e.kind, K::Syntax, "{e}");
    let e = err("glEnd();\n/* open\nstill open\n");
    assert_eq!((e.line, e.col), (2, 1), "{e}");
}

#[test]
fn comments_span_lines_and_calls_share_lines() {
    let s = stream(
        "glBegin(GL_POINTS); /* a\n comment */ glVertex2f(0, 0); glEnd() // x\n# y\nglFlush();",
    );
    let names: Vec<(&str, usize)> = s.calls.iter().map(|c| (c.func.name, c.line)).collect();
    assert_eq!(
        names,
        [
            ("glBegin", 1),
            ("glVertex2f", 2),
            ("glEnd", 2),
            ("glFlush", 4)
        ]
    );
    let e = parse("glBegin(GL_POINTS) glEnd();", "e.glt").unwrap_err();
    assert_eq!((e.line, e.col), (1, 20), "{e}");
}

#[test]
fn reading_past_a_block_is_an_error_naming_the_line() {
    let s = stream(
        "glEnableClientState(GL_VERTEX_ARRAY);\nglVertexPointer(2, GL_FLOAT, 0, {0 0 1 0});\nglDrawArrays(GL_TRIANGLES, 0, 3);\n",
    );
    match replay_minigl(&s) {
        Err(ReplayError::ClientMemory { line: 3, error }) => {
            assert_eq!(error.function, "glDrawArrays");
            assert!(error.to_string().contains("element 2"), "{error}");
        }
        other => panic!("{other:?}"),
    }
    let mut gl = Context::new(4, 4).unwrap();
    gl.enable_client_state(GL_VERTEX_ARRAY);
    gl.vertex_pointer(2, GL_FLOAT, 0, &ClientMemory::from_slice(&[0.0f32; 4]));
    gl.draw_elements(
        GL_POINTS,
        2,
        GL_UNSIGNED_BYTE,
        &ClientMemory::from_slice(&[0u8, 2]),
    );
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    gl.draw_elements(
        GL_POINTS,
        3,
        GL_UNSIGNED_BYTE,
        &ClientMemory::from_slice(&[0u8, 1]),
    );
    assert_eq!(
        gl.get_error(),
        GL_INVALID_OPERATION,
        "the indices themselves are short"
    );
    gl.draw_arrays(GL_POINTS, 0, 2);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.array_element(-1);
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    assert!(gl.memory_error().is_some());
}

#[test]
fn gen_lists_prints_like_a_query_and_names_are_never_reused() {
    let s = stream("glGenLists(3);\nglDeleteLists(1, 3);\nglGenLists(1);\nglNewList(10, GL_COMPILE);\nglEndList();\nglGenLists(2);\nglIsList(4);\nglIsList(1);\n");
    let (_, lines) = replay_minigl(&s).unwrap();
    assert_eq!(
        lines,
        [
            "1: glGenLists 3 -> 1",
            "3: glGenLists 1 -> 4",
            "6: glGenLists 2 -> 11",
            "7: glIsList 4 -> GL_TRUE",
            "8: glIsList 1 -> GL_FALSE"
        ]
    );
}

#[test]
fn lists_compile_calls_and_read_arrays_at_compile_time() {
    let mut gl = Context::new(8, 8).unwrap();
    gl.enable_client_state(GL_VERTEX_ARRAY);
    gl.vertex_pointer(
        2,
        GL_FLOAT,
        0,
        &ClientMemory::from_slice(&[-1.0f32, -1.0, 1.0, -1.0, 0.0, 1.0]),
    );
    gl.new_list(1, GL_COMPILE);
    gl.color3f(1.0, 0.0, 0.0);
    gl.draw_arrays(GL_TRIANGLES, 0, 3);
    let mut m = [0.0f32; 4];
    gl.get_floatv(GL_CURRENT_COLOR, &mut m);
    gl.end_list();
    assert_eq!(
        m, [1.0; 4],
        "glGetFloatv ran at once; glColor3f was only compiled"
    );
    assert!(
        gl.color_buffer().iter().all(|&b| b == 0),
        "GL_COMPILE draws nothing"
    );
    let names: Vec<&str> = gl
        .display_lists()
        .get(1)
        .unwrap()
        .iter()
        .map(|c| c.func.name)
        .collect();
    assert_eq!(
        names,
        [
            "glColor3f",
            "glBegin",
            "glVertex2f",
            "glVertex2f",
            "glVertex2f",
            "glEnd"
        ]
    );
    gl.vertex_pointer(2, GL_FLOAT, 0, &ClientMemory::default());
    gl.call_list(1);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    assert_eq!(
        &gl.color_buffer()[(4 * 8 + 4) * 4..][..4],
        &[255, 0, 0, 255]
    );
}

#[test]
fn the_recorder_writes_arrays_and_lists_that_replay_alike() {
    let mut rec = Recorder::new(Context::new(16, 16).unwrap());
    rec.clear(GL_COLOR_BUFFER_BIT);
    let list = rec.gen_lists(1);
    rec.new_list(list, GL_COMPILE_AND_EXECUTE);
    rec.arrays()
        .vertex(2, &[-1i16, -1, 1, -1, 0, 1])
        .color(
            4,
            &[
                1.0f32, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0,
            ],
        )
        .draw_arrays(Primitive::Triangles, 0, 3);
    rec.end_list();
    rec.translatef(0.25, 0.0, 0.0);
    rec.call_lists(1, GL_UNSIGNED_INT, &ClientMemory::from_slice(&[list]));
    let (mut direct, recorded) = rec.finish(16, 16);
    let text = write(&recorded);
    let (mut replayed, _) = replay_minigl(&stream(&text)).unwrap();
    assert_eq!(direct.color_buffer(), replayed.color_buffer(), "{text}");
    assert!(
        text.contains("glVertexPointer 2 GL_SHORT 0 {-1 -1 1 -1 0 1}"),
        "{text}"
    );
}

#[test]
fn client_attrib_stack_saves_the_arrays() {
    let mut gl = Context::new(4, 4).unwrap();
    gl.enable_client_state(GL_COLOR_ARRAY);
    gl.color_pointer(
        3,
        GL_UNSIGNED_BYTE,
        3,
        &ClientMemory::from_slice(&[1u8, 2, 3]),
    );
    gl.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    gl.color_pointer(4, GL_FLOAT, 0, &ClientMemory::default());
    gl.disable_client_state(GL_COLOR_ARRAY);
    gl.pop_client_attrib();
    assert_eq!(gl.is_enabled(GL_COLOR_ARRAY), 1);
    let mut v = [0];
    gl.get_integerv(GL_COLOR_ARRAY_SIZE, &mut v);
    assert_eq!(v, [3]);
    for _ in 0..16 {
        gl.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS);
    }
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    gl.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS);
    assert_eq!(gl.get_error(), GL_STACK_OVERFLOW);
    gl.get_integerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &mut v);
    assert_eq!(v, [16]);
}
