//! `minigl diff --replay F.glt --probe X,Y`: the colour of a pixel before it is
//! quantized to 8 bits, on both sides, so that a one-unit difference can be traced to
//! its arithmetic.

use minigl::glt::Stream;
use minigl_mesa::frame::{FrameFlip, ViewportLimits};
use minigl_mesa::{
    replay_float, Backend, Driver, FloatImage, FloatReadout, FloatRender, MesaOptions,
};

/// Mesa's stream: the spec answer's rewrite (as every reference render).
fn for_mesa(stream: &Stream) -> Stream {
    crate::spec_answer::for_mesa(stream).into_owned()
}

/// Whether Mesa's float render can carry `stream` over to the pbuffer's frame (the
/// frame rewrite refuses it otherwise), checked without Mesa.
pub fn flippable(stream: &Stream) -> Result<(), String> {
    let limits = ViewportLimits {
        max_height: 16384,
        bounds: [-32768.0, 32767.0],
    };
    let mut flip = FrameFlip::new(stream.height, limits);
    for call in &stream.calls {
        flip.rewrite(call).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Mesa's float colours of `stream` (top row first).
pub fn mesa_colors(
    stream: &Stream,
    backend: Backend,
    driver: Driver,
) -> Result<FloatImage, String> {
    let options = MesaOptions::new(backend, driver, stream.width, stream.height);
    match replay_float(&for_mesa(stream), options, FloatReadout::Colors) {
        Ok(FloatRender::Colors(image)) => Ok(image),
        Ok(FloatRender::Feedback(_)) => Err("Mesa: feedback where colours were asked".into()),
        Err(e) => Err(format!("Mesa: {e}")),
    }
}
