//! Replaying a stream into a framebuffer object in the frame of Mesa's window-system
//! buffers.
//!
//! Mesa's state tracker stores a window-system buffer (an EGL pbuffer, an OSMesa
//! buffer) top row first and renders it in a y-down frame: it negates the viewport's y
//! scale, mirrors the viewport's and the scissor's y, and inverts the front-face
//! winding. A framebuffer object is stored bottom row first and rendered in GL's y-up
//! frame. The vertex positions are the same up to that mirror, but triangle setup and
//! the attribute planes are computed in the frame the buffer is stored in, and round
//! differently in the two: a float framebuffer object rendered as the stream says does
//! not give the colours of the RGBA8 pbuffer's render.
//!
//! [`FrameFlip`] rewrites the calls so that the object is rendered in the pbuffer's
//! frame exactly: the projection stack starts as `diag(1, -1, 1, 1)` and every load of
//! it keeps that factor on the left (row 1 of a loaded matrix negated, `glScalef(1, -1,
//! 1)` after `glLoadIdentity`), so that clip y, and so normalized device y, are negated
//! exactly (a negation rounds as its operand); the viewport and the scissor get
//! `y' = H - y - h`; the front face is inverted (and starts as `GL_CW`). Row `r` of the
//! object then holds row `r` of the pbuffer counted from the top.
//!
//! Calls whose effect depends on the frame in other ways are refused
//! ([`MesaError::Unflippable`]): the polygon stipple (anchored to window rows), and
//! matrix loads and mode changes inside display lists (the matrix mode when a list
//! runs is not known where it is compiled).

use crate::MesaError;
use minigl::gl::*;
use minigl::glt::{make_call, Arg, Call};

/// The matrix modes Mesa's fixed-function pipeline has and this rewrite tracks.
const MODES: [GLenum; 3] = [GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE];

/// Column-major indices of row 1 of a 4×4 matrix.
const ROW_1: [usize; 4] = [1, 5, 9, 13];

/// Mesa's limits that decide whether a mirrored viewport is clamped as the original.
#[derive(Clone, Copy, Debug)]
pub struct ViewportLimits {
    /// `GL_MAX_VIEWPORT_DIMS` height.
    pub max_height: i64,
    /// `GL_VIEWPORT_BOUNDS_RANGE`.
    pub bounds: [f64; 2],
}

/// The rewrite, call by call (module documentation).
#[derive(Debug)]
pub struct FrameFlip {
    height: i64,
    limits: ViewportLimits,
    mode: GLenum,
    /// Matrix modes saved by `glPushAttrib` (`None`: the mask had no transform bit).
    attrib: Vec<Option<GLenum>>,
    in_list: bool,
    in_begin: bool,
}

impl FrameFlip {
    /// The rewrite for a framebuffer `height` rows high.
    pub fn new(height: u32, limits: ViewportLimits) -> FrameFlip {
        FrameFlip {
            height: i64::from(height),
            limits,
            mode: GL_MODELVIEW,
            attrib: Vec::new(),
            in_list: false,
            in_begin: false,
        }
    }

    /// The calls that put a new context in the pbuffer's frame (before the stream).
    pub fn prologue() -> Vec<Call> {
        [
            ("glFrontFace", vec![Arg::Int(GL_CW.into())]),
            ("glMatrixMode", vec![Arg::Int(GL_PROJECTION.into())]),
            flip_scale(),
            ("glMatrixMode", vec![Arg::Int(GL_MODELVIEW.into())]),
        ]
        .into_iter()
        .filter_map(|(name, args)| make_call(name, args))
        .collect()
    }

    /// The calls to issue for `call` (itself, changed, or followed by the projection's
    /// factor), or why it cannot be carried over.
    pub fn rewrite(&mut self, call: &Call) -> Result<Vec<Call>, MesaError> {
        let name = call.func.name;
        let refuse = |reason: &str| MesaError::Unflippable {
            line: call.line,
            col: call.col,
            call: name,
            reason: reason.into(),
        };
        let int = |i: usize| match call.args.get(i) {
            Some(Arg::Int(v)) => Some(*v),
            _ => None,
        };
        let mut out = call.clone();
        let mut after = Vec::new();
        match name {
            "glPolygonStipple" => {
                return Err(refuse(
                    "the polygon stipple is anchored to window rows, which the mirrored frame \
                     reverses",
                ))
            }
            "glNewList" => self.in_list = true,
            "glEndList" => self.in_list = false,
            "glBegin" if !self.in_list => self.in_begin = true,
            "glEnd" if !self.in_list => self.in_begin = false,
            "glMatrixMode" | "glLoadIdentity" | "glLoadMatrixf" | "glLoadMatrixd"
            | "glPushAttrib" | "glPopAttrib"
                if self.in_list =>
            {
                return Err(refuse(
                    "inside a display list: the matrix mode when the list runs is not known \
                     where it is compiled",
                ));
            }
            "glMatrixMode" => {
                let mode = int(0).and_then(|m| GLenum::try_from(m).ok());
                match mode {
                    Some(m) if MODES.contains(&m) => {
                        if !self.in_begin {
                            self.mode = m;
                        }
                    }
                    _ => {
                        return Err(refuse(
                            "a matrix mode other than modelview, projection or texture",
                        ))
                    }
                }
            }
            "glPushAttrib" if !self.in_begin => {
                let transform = int(0).is_some_and(|m| m & i64::from(GL_TRANSFORM_BIT) != 0);
                self.attrib.push(transform.then_some(self.mode));
            }
            "glPopAttrib" if !self.in_begin => {
                if let Some(Some(mode)) = self.attrib.pop() {
                    self.mode = mode;
                }
            }
            "glLoadIdentity" if self.mode == GL_PROJECTION => {
                after.extend(make_call(flip_scale().0, flip_scale().1));
            }
            "glLoadMatrixf" | "glLoadMatrixd" if self.mode == GL_PROJECTION => {
                if let Some(Arg::Array(m)) = out.args.get_mut(0) {
                    for k in ROW_1 {
                        if let Some(v) = m.get_mut(k) {
                            *v = -*v;
                        }
                    }
                }
            }
            "glViewport" | "glScissor" => {
                let (Some(x), Some(y), Some(w), Some(h)) = (int(0), int(1), int(2), int(3)) else {
                    return Ok(vec![out]);
                };
                if w < 0 || h < 0 {
                    // GL_INVALID_VALUE, nothing changes.
                    return Ok(vec![out]);
                }
                let mut h_used = h;
                if name == "glViewport" {
                    // Mesa clamps the height, then the origin to the bounds range
                    // (GL 4.5 section 13.6.1); the mirror must see the clamped height,
                    // and neither origin may be clamped.
                    h_used = h.min(self.limits.max_height);
                }
                let mirrored = self.height - y - h_used;
                if name == "glViewport" {
                    let [lo, hi] = self.limits.bounds;
                    let inside = |v: i64| (lo..=hi).contains(&(v as f64));
                    if !inside(y) || !inside(mirrored) {
                        return Err(refuse(&format!(
                            "the viewport's y {y} or its mirror {mirrored} is outside Mesa's \
                             bounds range {lo}..{hi}, where Mesa clamps it"
                        )));
                    }
                }
                if i32::try_from(mirrored).is_err() {
                    return Err(refuse(&format!("the mirrored y {mirrored} is not a GLint")));
                }
                out.args = vec![Arg::Int(x), Arg::Int(mirrored), Arg::Int(w), Arg::Int(h)];
            }
            "glFrontFace" => {
                let inverted = match int(0).and_then(|m| GLenum::try_from(m).ok()) {
                    Some(GL_CW) => GL_CCW,
                    Some(GL_CCW) => GL_CW,
                    _ => return Ok(vec![out]),
                };
                out.args = vec![Arg::Int(inverted.into())];
            }
            _ => {}
        }
        let mut calls = vec![out];
        for mut c in after {
            c.line = call.line;
            c.col = call.col;
            calls.push(c);
        }
        Ok(calls)
    }
}

/// `glScalef(1, -1, 1)`: the projection's factor `diag(1, -1, 1, 1)`.
fn flip_scale() -> (&'static str, Vec<Arg>) {
    (
        "glScalef",
        vec![Arg::Float(1.0), Arg::Float(-1.0), Arg::Float(1.0)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use minigl::glt::parse;

    const LIMITS: ViewportLimits = ViewportLimits {
        max_height: 16384,
        bounds: [-32768.0, 32767.0],
    };

    fn rewritten(text: &str) -> Result<Vec<String>, MesaError> {
        let stream = parse(text, "test").expect("parses");
        let mut flip = FrameFlip::new(stream.height, LIMITS);
        let mut out = Vec::new();
        for call in &stream.calls {
            for c in flip.rewrite(call)? {
                out.push(minigl::glt::write_call(&c));
            }
        }
        Ok(out)
    }

    #[test]
    fn projection_loads_keep_the_flip_and_rectangles_are_mirrored() {
        let out = rewritten(
            "@size 64 32\nglMatrixMode GL_PROJECTION\nglLoadIdentity\n\
             glLoadMatrixf 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16\n\
             glMatrixMode GL_MODELVIEW\nglLoadIdentity\n\
             glViewport 1 2 10 20\nglScissor 0 5 8 100\nglFrontFace GL_CCW\n",
        )
        .expect("flippable");
        assert_eq!(out[2], "glScalef 1.0 -1.0 1.0", "{out:?}");
        assert_eq!(
            out[3],
            "glLoadMatrixf {1.0 -2.0 3.0 4.0 5.0 -6.0 7.0 8.0 9.0 -10.0 11.0 12.0 13.0 -14.0 15.0 16.0}"
        );
        // The modelview's identity gets no factor.
        assert_eq!(out[5], "glLoadIdentity");
        assert_eq!(out[6], "glViewport 1 10 10 20");
        assert_eq!(out[7], "glScissor 0 -73 8 100");
        assert_eq!(out[8], "glFrontFace GL_CW");
        assert_eq!(out.len(), 9);
    }

    #[test]
    fn pop_attrib_restores_the_tracked_mode() {
        let out = rewritten(
            "glMatrixMode GL_PROJECTION\nglPushAttrib GL_TRANSFORM_BIT\n\
             glMatrixMode GL_MODELVIEW\nglPopAttrib\nglLoadIdentity\n",
        )
        .expect("flippable");
        assert_eq!(
            out.last().map(String::as_str),
            Some("glScalef 1.0 -1.0 1.0")
        );
    }

    #[test]
    fn frame_dependent_calls_are_refused_with_their_place() {
        let stipple = format!("glPolygonStipple{}\n", " 255".repeat(128));
        let e = rewritten(&format!("glEnable GL_POLYGON_STIPPLE\n{stipple}")).unwrap_err();
        assert!(e.to_string().starts_with("2:1: glPolygonStipple"), "{e}");
        let e = rewritten("glNewList 1 GL_COMPILE\nglLoadIdentity\nglEndList\n").unwrap_err();
        assert!(e.to_string().contains("display list"), "{e}");
        let e = rewritten("glViewport 0 40000 10 10\n").unwrap_err();
        assert!(e.to_string().contains("bounds range"), "{e}");
    }
}
