//! Client memory on Mesa: blocks stay alive while Mesa points into them, and a call that
//! would make Mesa read past a block's end is never made (minigl refuses it the same way).

mod common;

use common::*;
use minigl::gl::*;
use minigl::glt::{parse, replay_minigl, ReplayError};
use minigl::Gl;
use minigl_mesa::{replay, Backend, Driver, MesaError, MesaOptions};

fn options() -> MesaOptions {
    MesaOptions::new(Backend::Egl, Driver::Llvmpipe, 16, 16)
}

#[test]
fn an_overrun_is_refused_on_mesa_and_on_minigl_at_its_line() {
    let text = "@size 16 16\nglEnableClientState(GL_VERTEX_ARRAY);\nglVertexPointer(2, GL_FLOAT, 0, {0 0 1 0});\nglDrawArrays(99, 0, 3);\nglGetError();\nglDrawArrays(GL_TRIANGLES, 0, 3);\n";
    let stream = parse(text, "overrun.glt").unwrap();
    match replay(&stream, options()) {
        Err(MesaError::ClientMemory { line, detail }) => {
            assert_eq!(line, 6);
            assert!(detail.contains("glDrawArrays"), "{detail}");
        }
        Err(e) => {
            skip_or_fail(options(), e);
        }
        Ok((_, lines)) => panic!("replayed: {lines:?}"),
    }
    match replay_minigl(&stream) {
        Err(ReplayError::ClientMemory { line: 6, .. }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn errors_mesa_raises_first_stand_and_nothing_is_read() {
    let text = "@size 16 16\nglEnableClientState(GL_VERTEX_ARRAY);\nglVertexPointer(2, GL_FLOAT, 0, {0 0});\nglDrawArrays(99, 0, 3);\nglGetError();\nglDrawElements(99, 4, GL_UNSIGNED_BYTE, {0});\nglDrawElements(GL_POINTS, 4, GL_FLOAT, {0});\nglGetError();\nglBegin(GL_POINTS);\nglDrawArrays(GL_POINTS, 0, 9);\nglEnd();\nglGetError();\n";
    let stream = parse(text, "errors.glt").unwrap();
    let (_, mesa) = match replay(&stream, options()) {
        Ok(r) => r,
        Err(e) => {
            skip_or_fail(options(), e);
            return;
        }
    };
    let (_, ours) = replay_minigl(&stream).unwrap();
    assert_eq!(
        mesa,
        [
            "5: glGetError -> GL_INVALID_ENUM",
            "8: glGetError -> GL_INVALID_ENUM",
            "12: glGetError -> GL_INVALID_OPERATION"
        ]
    );
    assert_eq!(mesa, ours);
}

#[test]
fn blocks_outlive_the_callers_copy() {
    let Some(mut gl) = context(options()) else {
        return;
    };
    window_coordinates(&mut gl, 16, 16);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl.enable_client_state(GL_VERTEX_ARRAY);
    gl.enable_client_state(GL_COLOR_ARRAY);
    {
        let positions = ClientMemory::from_slice(&[0.0f32, 0.0, 16.0, 0.0, 16.0, 16.0, 0.0, 16.0]);
        gl.vertex_pointer(2, GL_FLOAT, 0, &positions);
        gl.color_pointer(
            3,
            GL_UNSIGNED_BYTE,
            0,
            &ClientMemory::from_slice(&[0u8, 255, 0].repeat(4)),
        );
        gl.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        gl.vertex_pointer(2, GL_FLOAT, 0, &ClientMemory::from_slice(&[0.0f32; 2]));
        gl.pop_client_attrib();
    }
    // Allocations that would reuse freed blocks.
    let noise: Vec<Vec<u8>> = (0..64).map(|i| vec![i as u8; 32]).collect();
    gl.draw_arrays(GL_QUADS, 0, 4);
    assert_eq!(gl.get_error(), GL_NO_ERROR);
    assert_eq!(pixel(&gl.read_color(), 16, 8, 8), [0, 255, 0, 255]);
    assert_eq!(gl.memory_error(), None);
    drop(noise);
}
