//! Scratch: prints minigl's and Mesa's query lines for a stream given in PROBE.
mod common;
use common::*;
use minigl_mesa::{replay, Backend, Driver, MesaOptions};

#[test]
fn probe() {
    let Ok(path) = std::env::var("PROBE") else { return };
    let text = std::fs::read_to_string(&path).unwrap();
    let stream = minigl::glt::parse(&text, &path).unwrap_or_else(|e| panic!("{e}"));
    let options = MesaOptions::new(Backend::Egl, Driver::Llvmpipe, 1, 1);
    let (mut mesa, ml) = match replay(&stream, options) {
        Ok(r) => r,
        Err(e) => panic!("mesa: {e}"),
    };
    let (gl, gl_lines) = match minigl::glt::replay_minigl(&stream) {
        Ok(r) => r,
        Err(e) => panic!("minigl: {e}"),
    };
    for (a, b) in gl_lines.iter().zip(&ml) {
        println!("{} {a}\n  mesa {b}", if a == b { "  " } else { "!!" });
    }
    println!("counts {} {}", gl_lines.len(), ml.len());
    let m = mesa.read_color();
    let g = gl.color_buffer();
    let diff = m.iter().zip(g).filter(|(a, b)| a != b).count();
    let w = stream.width as usize;
    for (i, (a, b)) in m.chunks(4).zip(g.chunks(4)).enumerate() {
        if a != b {
            println!("pixel ({}, {}): mesa {a:?} minigl {b:?}", i % w, i / w);
        }
    }
    let _ = pixel(&m, 1, 0, 0);
    println!("bytes differing: {diff} of {}", m.len());
}
