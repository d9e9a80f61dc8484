//! `minigl diff --replay F.glt --probe X,Y`: the colour of a pixel before it is
//! quantized to 8 bits, on both sides, so that a one-unit difference can be traced to
//! its arithmetic.

use minigl::glt::Stream;
use minigl::pipeline::probe::{ListedTriangle, Probe, Writer};
use minigl_mesa::frame::{FrameFlip, ViewportLimits};
use minigl_mesa::{
    quantize, replay_float, Backend, Driver, FeedbackItem, FloatImage, FloatReadout, FloatRender,
    MesaOptions,
};
use std::sync::Arc;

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

/// Whether `stream` enables blending or a logic op: Mesa's float buffer then combines
/// fragments with an unquantized destination (and ignores the logic op, GL 4.5
/// section 17.3.11), so its floats are not the RGBA8 render's, and minigl's probe
/// reports the fragment before blending.
pub fn combines_fragments(stream: &Stream) -> bool {
    use minigl::gl::{GL_BLEND, GL_COLOR_LOGIC_OP};
    stream.calls.iter().any(|c| {
        c.func.name == "glEnable"
            && matches!(c.args.first(), Some(minigl::glt::Arg::Int(v))
                if *v == i64::from(GL_BLEND) || *v == i64::from(GL_COLOR_LOGIC_OP))
    })
}

/// Mesa's float replay of `stream` (the spec answer's rewrite, as every reference render).
fn mesa_float(
    stream: &Stream,
    backend: Backend,
    driver: Driver,
    readout: FloatReadout,
) -> Result<FloatRender, String> {
    let options = MesaOptions::new(backend, driver, stream.width, stream.height);
    replay_float(&for_mesa(stream), options, readout).map_err(|e| format!("Mesa: {e}"))
}

/// Mesa's float colours of `stream` (top row first).
pub fn mesa_colors(
    stream: &Stream,
    backend: Backend,
    driver: Driver,
) -> Result<FloatImage, String> {
    match mesa_float(stream, backend, driver, FloatReadout::Colors)? {
        FloatRender::Colors(image) => Ok(image),
        FloatRender::Feedback(_) => Err("Mesa: feedback where colours were asked".into()),
    }
}

/// Mesa's primitives after its clipper, in feedback mode (window y counted from the
/// top, as the pbuffer's image rows).
pub fn mesa_feedback(
    stream: &Stream,
    backend: Backend,
    driver: Driver,
) -> Result<Vec<FeedbackItem>, String> {
    match mesa_float(stream, backend, driver, FloatReadout::Feedback)? {
        FloatRender::Feedback(items) => Ok(items),
        FloatRender::Colors(_) => Err("Mesa: colours where feedback was asked".into()),
    }
}

/// minigl's render of `stream` with a probe of `pixels` (`y` from the top).
pub fn minigl_probe(
    stream: &Stream,
    pixels: &[(u32, u32)],
) -> Result<(image::RgbaImage, Arc<Probe>), String> {
    let mut ctx = minigl::Context::new(stream.width, stream.height).map_err(|e| e.to_string())?;
    let probe = ctx.set_pixel_probe(pixels);
    minigl::glt::replay(stream, &mut ctx);
    Ok((ctx.to_image(), probe))
}

/// One probed pixel on both sides.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelReport {
    /// The pixel, `y` from the top.
    pub pixel: (u32, u32),
    /// What last wrote it in minigl.
    pub minigl: Option<Writer>,
    /// minigl's stored bytes.
    pub minigl_bytes: [u8; 4],
    /// Mesa's float colour.
    pub mesa: [f32; 4],
}

impl PixelReport {
    /// minigl's float colour: the writing triangle's, or `None` (a clear, nothing, or
    /// a colour the probe does not evaluate).
    pub fn minigl_color(&self) -> Option<[f32; 4]> {
        match self.minigl {
            Some(Writer::Triangle { color, .. }) => color,
            _ => None,
        }
    }

    /// The channels (0..4) whose floats quantize to different bytes, with both bytes.
    pub fn rounding_differently(&self) -> Vec<(usize, u8, u8)> {
        let Some(ours) = self.minigl_color() else {
            return Vec::new();
        };
        (0..4)
            .map(|k| (k, quantize(ours[k]), quantize(self.mesa[k])))
            .filter(|(_, a, b)| a != b)
            .collect()
    }
}

/// Probes `pixels` (`y` from the top) on minigl and Mesa.
pub fn probe_pixels(
    stream: &Stream,
    pixels: &[(u32, u32)],
    backend: Backend,
    driver: Driver,
) -> Result<Vec<PixelReport>, String> {
    for &(x, y) in pixels {
        if x >= stream.width || y >= stream.height {
            return Err(format!(
                "--probe {x},{y}: outside the {}x{} framebuffer",
                stream.width, stream.height
            ));
        }
    }
    let mesa = mesa_colors(stream, backend, driver)?;
    let (image, probe) = minigl_probe(stream, pixels)?;
    let writers = probe.writers();
    Ok(pixels
        .iter()
        .zip(writers)
        .map(|(&(x, y), w)| PixelReport {
            pixel: (x, y),
            minigl: w,
            minigl_bytes: image.get_pixel(x, y).0,
            mesa: mesa.at(x, y).unwrap_or_default(),
        })
        .collect())
}

const CHANNELS: [char; 4] = ['r', 'g', 'b', 'a'];

/// A colour as `×255` values and hex floats.
fn show(c: [f32; 4]) -> String {
    let scaled: Vec<String> = c.iter().map(|v| format!("{:.6}", v * 255.0)).collect();
    let hex: Vec<String> = c.iter().map(|v| hex_f32(*v)).collect();
    format!("x255 [{}]  hex [{}]", scaled.join(" "), hex.join(" "))
}

/// A float in C's `%a` notation (exact).
pub fn hex_f32(v: f32) -> String {
    if v == 0.0 {
        return if v.is_sign_negative() {
            "-0x0p+0"
        } else {
            "0x0p+0"
        }
        .into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let bits = v.to_bits();
    let sign = if bits >> 31 != 0 { "-" } else { "" };
    let exp = ((bits >> 23) & 0xff) as i32;
    let frac = bits & 0x7f_ffff;
    let (lead, exp) = if exp == 0 { (0, -126) } else { (1, exp - 127) };
    // 23 fraction bits as 6 hex digits (shifted left by one), trailing zeros dropped.
    let digits = format!("{:06x}", frac << 1);
    let digits = digits.trim_end_matches('0');
    if digits.is_empty() {
        format!("{sign}0x{lead}p{exp:+}")
    } else {
        format!("{sign}0x{lead}.{digits}p{exp:+}")
    }
}

/// The report lines of [`probe_pixels`].
pub fn report_lines(reports: &[PixelReport], triangles: &[ListedTriangle]) -> Vec<String> {
    let mut out = Vec::new();
    for r in reports {
        let (x, y) = r.pixel;
        out.push(format!("probe ({x}, {y}):"));
        match (r.minigl, r.minigl_color()) {
            (Some(Writer::Triangle { index, depth, .. }), Some(c)) => {
                let face = triangles.get(index).and_then(|t| t.face).unwrap_or(0);
                out.push(format!("  minigl {}", show(c)));
                out.push(format!(
                    "         triangle #{index} ({} face), depth {depth:#08x}, stored {:?}",
                    if face == 0 { "front" } else { "back" },
                    r.minigl_bytes
                ));
            }
            (Some(Writer::Triangle { index, .. }), None) => out.push(format!(
                "  minigl triangle #{index}: colours stepped along the span (fast profile), \
                 not evaluated per pixel; stored {:?}",
                r.minigl_bytes
            )),
            (Some(Writer::Clear), _) => {
                out.push(format!("  minigl cleared, stored {:?}", r.minigl_bytes))
            }
            (None, _) => out.push(format!(
                "  minigl no filled triangle or clear wrote it, stored {:?}",
                r.minigl_bytes
            )),
        }
        out.push(format!("  Mesa   {}", show(r.mesa)));
        out.push(format!("         quantized {:?}", r.mesa.map(quantize)));
        let differ = r.rounding_differently();
        if r.minigl_color().is_some() {
            if differ.is_empty() {
                out.push("  every channel rounds to the same byte".into());
            } else {
                let list: Vec<String> = differ
                    .iter()
                    .map(|(k, a, b)| format!("{} (minigl {a}, Mesa {b})", CHANNELS[*k]))
                    .collect();
                out.push(format!("  rounds differently: {}", list.join(", ")));
            }
        }
    }
    out
}

/// One vertex of a listing: window x, y (from the top), z in hex, then all in decimal.
fn vertex_line(pos: [f32; 3], color: [f32; 4]) -> String {
    let hex: Vec<String> = pos.iter().map(|v| hex_f32(*v)).collect();
    let dec: Vec<String> = pos
        .iter()
        .chain(&color)
        .map(|v| format!("{v:.9}"))
        .collect();
    format!("    {}  {}", hex.join(" "), dec.join(" "))
}

/// minigl's triangles after clipping, in setup order (vertices as emitted).
pub fn minigl_listing(triangles: &[ListedTriangle]) -> Vec<String> {
    let mut out = Vec::new();
    for (i, t) in triangles.iter().enumerate() {
        out.push(match t.face {
            Some(0) => format!("TRIANGLE #{i} front"),
            Some(_) => format!("TRIANGLE #{i} back"),
            None => format!("TRIANGLE #{i} dropped (culled or no area after snapping)"),
        });
        for (p, c) in t.window.iter().zip(&t.colors) {
            out.push(vertex_line(*p, *c));
        }
    }
    out
}

/// Mesa's feedback items, in order.
pub fn mesa_listing(items: &[FeedbackItem]) -> Vec<String> {
    let mut out = Vec::new();
    for (i, item) in items.iter().enumerate() {
        out.push(format!("{:?} #{i}", item.kind).to_uppercase());
        for v in &item.vertices {
            out.push(vertex_line([v[0], v[1], v[2]], [v[3], v[4], v[5], v[6]]));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_floats_are_exact_as_c_prints_them() {
        assert_eq!(hex_f32(1.0), "0x1p+0");
        assert_eq!(hex_f32(0.5), "0x1p-1");
        assert_eq!(hex_f32(-1.5), "-0x1.8p+0");
        assert_eq!(hex_f32(0.1), "0x1.99999ap-4");
        assert_eq!(hex_f32(0.0), "0x0p+0");
        assert_eq!(hex_f32(f32::from_bits(1)), "0x0.000002p-126");
    }
}
