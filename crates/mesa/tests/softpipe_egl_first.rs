//! softpipe as the first driver of a process, on EGL (this file runs in its own process).

mod common;

use common::*;
use minigl::gl::*;
use minigl::Gl;
use minigl_mesa::{Backend, Driver};

#[test]
fn egl_softpipe_first_then_osmesa_llvmpipe() {
    let Some(mut soft) = context(opts(Backend::Egl, Driver::Softpipe, 8, 8)) else {
        return;
    };
    assert_eq!(soft.renderer(), "softpipe");
    assert!(
        soft.version().starts_with("3.3 (Compatibility Profile)"),
        "{}",
        soft.version()
    );
    soft.clear_color(0.0, 1.0, 0.0, 1.0);
    soft.clear(GL_COLOR_BUFFER_BIT);
    // OSMesa's screen is separate: its first context may pick llvmpipe.
    let Some(mut lp) = context(opts(Backend::OsMesa, Driver::Llvmpipe, 8, 8)) else {
        return;
    };
    assert!(lp.renderer().starts_with("llvmpipe"), "{}", lp.renderer());
    lp.clear_color(1.0, 0.0, 0.0, 1.0);
    lp.clear(GL_COLOR_BUFFER_BIT);
    assert_eq!(&soft.read_color()[..4], &[0, 255, 0, 255]);
    assert_eq!(&lp.read_color()[..4], &[255, 0, 0, 255]);
}
