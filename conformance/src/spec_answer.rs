//! The spec's answer from Mesa: where Mesa 22.3 departs from the GL specification in a
//! known way and minigl follows the specification, the stream is rewritten, before Mesa
//! renders it, into an equivalent stream on which Mesa's answer is the specification's.
//! Every reference render (the goldens, the live corpus, `minigl diff`) goes through
//! [`for_mesa`], so such a stream is compared with the spec's answer, never skipped.
//!
//! The departures, each with the rewrite that avoids it:
//!
//! - **Zero shininess under an attenuated light.** GL 1.5 section 2.14.1 (equation 2.5)
//!   gives the specular term `(n·ĥ)^s` with `s` the material's shininess, so with
//!   `s = 0` a lit point facing the light (`n·VP > 0`) gets the full specular product.
//!   Mesa's fixed-function vertex program (`ffvertex_prog.c`) skips the half vector
//!   when it sees every used shininess at zero, writing `n·VP` into all four components
//!   of the `LIT` operand; a light with a spot cone or distance attenuation takes the
//!   `LIT` path, whose exponent is then `n·VP` instead of 0, so the specular factor is
//!   `(n·VP)^(n·VP)`. Mesa decides "shininess is zero" from the current material unless
//!   the shininess is a per-vertex attribute, so the rewrite issues the current
//!   (zero) front shininess again right after each `glBegin`: the value is unchanged,
//!   and Mesa evaluates the general `LIT` with exponent 0, the spec's answer.

use minigl::gl::*;
use minigl::glt::{self, Arg, Call, Stream};
use std::borrow::Cow;

/// `GL_LIGHTING_BIT` of `glPushAttrib`.
const LIGHTING_BIT: i64 = 0x40;
/// Lights a context has (`GL_MAX_LIGHTS`).
const LIGHTS: usize = 8;

/// The lighting state the rewrite needs, tracked call by call.
#[derive(Clone, Copy, Debug)]
struct Tracked {
    lighting: bool,
    /// Per light: enabled, spot cutoff is not 180, attenuation is not (1, 0, 0).
    enabled: [bool; LIGHTS],
    spot: [bool; LIGHTS],
    attenuation: [[f32; 3]; LIGHTS],
    front_shininess: f32,
}

impl Tracked {
    fn new() -> Tracked {
        Tracked {
            lighting: false,
            enabled: [false; LIGHTS],
            spot: [false; LIGHTS],
            attenuation: [[1.0, 0.0, 0.0]; LIGHTS],
            front_shininess: 0.0,
        }
    }

    /// Whether Mesa would evaluate `(n·VP)^(n·VP)` for the specular factor.
    fn zero_shininess_departure(&self) -> bool {
        self.lighting
            && self.front_shininess == 0.0
            && (0..LIGHTS).any(|i| {
                self.enabled[i] && (self.spot[i] || self.attenuation[i] != [1.0, 0.0, 0.0])
            })
    }
}

fn int(c: &Call, i: usize) -> Option<i64> {
    match c.args.get(i) {
        Some(Arg::Int(v)) => Some(*v),
        _ => None,
    }
}

/// The first value of a scalar or array argument.
fn value(c: &Call, i: usize) -> Option<f32> {
    match c.args.get(i) {
        Some(Arg::Int(v)) => Some(*v as f32),
        Some(Arg::Float(v)) => Some(*v as f32),
        Some(Arg::Array(v)) => v.first().map(|v| *v as f32),
        _ => None,
    }
}

fn light_index(c: &Call) -> Option<usize> {
    let l = int(c, 0)? - GL_LIGHT0 as i64;
    usize::try_from(l).ok().filter(|l| *l < LIGHTS)
}

/// `glMaterialf GL_FRONT GL_SHININESS 0`.
fn zero_front_shininess(line: usize, col: usize) -> Option<Call> {
    Some(Call {
        func: glt::signature("glMaterialf")?,
        args: vec![
            Arg::Int(GL_FRONT as i64),
            Arg::Int(GL_SHININESS as i64),
            Arg::Float(0.0),
        ],
        line,
        col,
    })
}

/// The stream Mesa renders for `stream` so that its answer is the spec's (module
/// documentation); `stream` itself when no departure applies. State changed inside
/// display lists or restored by `glPopAttrib` of anything but the lighting state is
/// tracked only as far as the lighting bit goes; calls compiled (`GL_COMPILE`) into a
/// list are not executed, so they are neither tracked nor rewritten, and a list's
/// effect when called is not tracked.
pub fn for_mesa(stream: &Stream) -> Cow<'_, Stream> {
    let mut t = Tracked::new();
    let mut stack: Vec<Option<Tracked>> = Vec::new();
    let mut compiling = false;
    let mut out: Vec<Call> = Vec::with_capacity(stream.calls.len());
    let mut changed = false;
    for c in &stream.calls {
        out.push(c.clone());
        let name = c.func.name;
        if compiling {
            compiling = name != "glEndList";
            continue;
        }
        match name {
            "glNewList" => compiling = int(c, 1) == Some(GL_COMPILE as i64),
            "glEnable" | "glDisable" => {
                let on = name == "glEnable";
                match int(c, 0) {
                    Some(v) if v == GL_LIGHTING as i64 => t.lighting = on,
                    Some(v) => {
                        let l = v - GL_LIGHT0 as i64;
                        if let Ok(l) = usize::try_from(l) {
                            if l < LIGHTS {
                                t.enabled[l] = on;
                            }
                        }
                    }
                    None => {}
                }
            }
            "glLightf" | "glLighti" | "glLightfv" | "glLightiv" => {
                let (Some(l), Some(pname), Some(v)) = (light_index(c), int(c, 1), value(c, 2))
                else {
                    continue;
                };
                let pname = pname as u32;
                if pname == GL_SPOT_CUTOFF && (v == 180.0 || (0.0..=90.0).contains(&v)) {
                    t.spot[l] = v != 180.0;
                } else if v >= 0.0 {
                    let k = [
                        GL_CONSTANT_ATTENUATION,
                        GL_LINEAR_ATTENUATION,
                        GL_QUADRATIC_ATTENUATION,
                    ]
                    .iter()
                    .position(|p| *p == pname);
                    if let Some(k) = k {
                        t.attenuation[l][k] = v;
                    }
                }
            }
            "glMaterialf" | "glMateriali" | "glMaterialfv" | "glMaterialiv" => {
                let (Some(face), Some(pname), Some(v)) = (int(c, 0), int(c, 1), value(c, 2)) else {
                    continue;
                };
                let front = face == GL_FRONT as i64 || face == GL_FRONT_AND_BACK as i64;
                if front && pname == GL_SHININESS as i64 && (0.0..=128.0).contains(&v) {
                    t.front_shininess = v;
                }
            }
            "glPushAttrib" => {
                let mask = int(c, 0).unwrap_or(0);
                stack.push((mask & LIGHTING_BIT != 0).then_some(t));
            }
            "glPopAttrib" => {
                if let Some(Some(saved)) = stack.pop() {
                    t = saved;
                }
            }
            "glBegin" if t.zero_shininess_departure() => {
                if let Some(m) = zero_front_shininess(c.line, c.col) {
                    out.push(m);
                    changed = true;
                }
            }
            _ => {}
        }
    }
    if changed {
        Cow::Owned(Stream {
            width: stream.width,
            height: stream.height,
            calls: out,
        })
    } else {
        Cow::Borrowed(stream)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(s: &Stream) -> Vec<&str> {
        s.calls.iter().map(|c| c.func.name).collect()
    }

    #[test]
    fn zero_shininess_under_a_spot_light_is_rewritten_after_each_begin() {
        let text = "glEnable GL_LIGHTING\nglEnable GL_LIGHT0\n\
                    glLightf GL_LIGHT0 GL_SPOT_CUTOFF 30\n\
                    glBegin GL_POINTS\nglVertex2f 0 0\nglEnd\n";
        let s = glt::parse(text, "t").unwrap();
        let r = for_mesa(&s);
        assert_eq!(
            names(&r),
            [
                "glEnable",
                "glEnable",
                "glLightf",
                "glBegin",
                "glMaterialf",
                "glVertex2f",
                "glEnd"
            ]
        );
    }

    #[test]
    fn no_rewrite_without_the_departure() {
        for text in [
            // Shininess not zero.
            "glEnable GL_LIGHTING\nglEnable GL_LIGHT0\nglLightf GL_LIGHT0 GL_SPOT_CUTOFF 30\n\
             glMaterialf GL_FRONT GL_SHININESS 5\nglBegin GL_POINTS\nglEnd\n",
            // No attenuated light.
            "glEnable GL_LIGHTING\nglEnable GL_LIGHT0\nglBegin GL_POINTS\nglEnd\n",
            // Attenuated light not enabled.
            "glEnable GL_LIGHTING\nglLightf GL_LIGHT1 GL_LINEAR_ATTENUATION 1\n\
             glBegin GL_POINTS\nglEnd\n",
            // Lighting off.
            "glEnable GL_LIGHT0\nglLightf GL_LIGHT0 GL_SPOT_CUTOFF 30\nglBegin GL_POINTS\nglEnd\n",
            // Spot cone back to 180.
            "glEnable GL_LIGHTING\nglEnable GL_LIGHT0\nglLightf GL_LIGHT0 GL_SPOT_CUTOFF 30\n\
             glLightf GL_LIGHT0 GL_SPOT_CUTOFF 180\nglBegin GL_POINTS\nglEnd\n",
            // Set only inside a display list being compiled.
            "glEnable GL_LIGHTING\nglEnable GL_LIGHT0\nglNewList 1 GL_COMPILE\n\
             glLightf GL_LIGHT0 GL_SPOT_CUTOFF 30\nglEndList\nglBegin GL_POINTS\nglEnd\n",
        ] {
            let s = glt::parse(text, "t").unwrap();
            assert!(matches!(for_mesa(&s), Cow::Borrowed(_)), "{text}");
        }
    }
}
