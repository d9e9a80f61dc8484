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
//!   (zero) front shininess again right after each `glBegin` (a `glRect` is written
//!   out as the `glBegin(GL_QUADS)` and vertices section 2.9 defines it by): the value
//!   is unchanged, and Mesa evaluates the general `LIT` with exponent 0, the spec's
//!   answer.
//! - **A back material in the immediate-mode vertex without its front twin.** GL 1.5
//!   section 2.14.3: `glMaterial` between `glBegin` and `glEnd` sets the named face's
//!   parameter for the vertices that follow. Mesa keeps such a value as a vertex
//!   attribute (outside `glBegin`/`glEnd` too, until its next flush); when the vertex carries `GL_BACK`'s ambient, diffuse or specular but not
//!   the front face's same parameter, llvmpipe lights back faces with a wrong green and
//!   blue for it (measured: a back ambient of (0.6, 0.4, 0.3) gives green and blue 255
//!   where the spec's answer is 216 and 211; with the front twin in the vertex, or set
//!   as `GL_FRONT_AND_BACK`, the answer is right). Outside `glBegin`/`glEnd` the value
//!   joins the vertex of the primitives still buffered, and the same wrong colours
//!   follow unless Mesa's buffer was flushed first (measured: green and blue 87 and 87
//!   for a back diffuse whose spec answer is 61 and 78). The rewrite issues, inside
//!   `glBegin`/`glEnd`, the front face's current value of the parameter again just
//!   before each such call (the front material is unchanged, and Mesa's vertex carries
//!   both faces), and outside, a `glFlush` before it (GL 1.5 section 5.5: it changes
//!   nothing drawn).
//! - **A line loop cut where its vertex format grows.** GL 1.5 section 2.6.1: a line
//!   loop joins every vertex to the next and the last to the first; section 3.4.2 runs
//!   one stipple pattern along it. Mesa cuts an immediate-mode primitive where its
//!   vertex format grows (the first `glColor`, `glNormal` or `glMaterial` of a batch, a
//!   `glVertex4` after `glVertex3`) and draws each piece of a loop as a strip of its own:
//!   the stipple restarts at the cut, and a loop of two vertices cut after its second
//!   draws the first piece and then the whole loop, three segments (measured: a
//!   two-vertex loop under `GL_ONE_MINUS_DST_COLOR` blending ends white, not black). A
//!   loop cut carries its first and last vertices on, but a second cut before the next
//!   vertex carries only the first (`vbo_copy_vertices` of the loop's later section),
//!   so the loop loses the segment from its last vertex before the cuts (measured: a
//!   loop of four vertices with `glColor3ub` and `glNormal3f` before the fourth draws
//!   three segments). minigl draws the whole loop once. The rewrite sets the current
//!   colour and normal again right after each `glBegin(GL_LINE_LOOP)` (unchanged values,
//!   so the format holds them from the start) and issues the loop's vertices as
//!   `glVertex4f` with w = 1 (GL 1.5 section 2.7), so
//!   the format never grows inside the loop.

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

/// The call `name(args)` at `at`'s line and column (a rewrite's call stands where the
/// call that needs it stands).
fn call_at(name: &str, args: Vec<Arg>, at: &Call) -> Option<Call> {
    let mut call = glt::make_call(name, args)?;
    call.line = at.line;
    call.col = at.col;
    Some(call)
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
    let mut inside = false;
    for c in &stream.calls {
        out.push(c.clone());
        let name = c.func.name;
        if compiling {
            compiling = name != "glEndList";
            continue;
        }
        match name {
            "glBegin" => inside = true,
            "glEnd" => inside = false,
            _ => {}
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
            name if name.starts_with("glRect") && !inside && t.zero_shininess_departure() => {
                // GL 1.5 section 2.9: glRect is glBegin(GL_QUADS), four glVertex2f, glEnd;
                // expanded, it takes the per-vertex shininess like any glBegin.
                if let Some(expanded) = rect_as_quad(c) {
                    out.pop();
                    out.extend(expanded);
                    changed = true;
                }
            }
            "glBegin" if t.zero_shininess_departure() => {
                if let Some(m) = zero_front_shininess(c) {
                    out.push(m);
                    changed = true;
                }
            }
            _ => {}
        }
    }
    if stream
        .calls
        .iter()
        .any(|c| c.func.name == "glBegin" && int(c, 0) == Some(GL_LINE_LOOP as i64))
    {
        let source = if changed { &out } else { &stream.calls };
        out = loops_without_cuts(source);
        changed = true;
    }
    if stream.calls.iter().any(back_colour_material) {
        let source = if changed { &out } else { &stream.calls };
        out = with_front_twins(source);
        changed = true;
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

/// `glMaterialf(GL_FRONT, GL_SHININESS, 0)` at `at`: the zero front shininess again, as
/// a per-vertex material right after `glBegin` (module documentation).
fn zero_front_shininess(at: &Call) -> Option<Call> {
    let args = vec![
        Arg::Int(i64::from(GL_FRONT)),
        Arg::Int(i64::from(GL_SHININESS)),
        Arg::Float(0.0),
    ];
    call_at("glMaterialf", args, at)
}

/// `glRect*(x1, y1, x2, y2)` at `c` as the calls GL 1.5 section 2.9 defines it by, with
/// the zero front shininess right after `glBegin` (the corners as `GLfloat`, as Mesa
/// converts them); `None` when the arguments are not four numbers or two pairs.
fn rect_as_quad(c: &Call) -> Option<Vec<Call>> {
    let num = |a: &Arg| match a {
        Arg::Int(v) => Some(*v as f32),
        Arg::Float(v) => Some(*v as f32),
        _ => None,
    };
    let v: Vec<f32> = match c.args.as_slice() {
        [Arg::Array(a), Arg::Array(b)] if a.len() == 2 && b.len() == 2 => {
            vec![a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32]
        }
        args if args.len() == 4 => args.iter().map(num).collect::<Option<_>>()?,
        _ => return None,
    };
    let f = |x: f32| Arg::Float(f64::from(x));
    let mut out = vec![call_at("glBegin", vec![Arg::Int(i64::from(GL_QUADS))], c)?];
    out.push(zero_front_shininess(c)?);
    for (x, y) in [(v[0], v[1]), (v[2], v[1]), (v[2], v[3]), (v[0], v[3])] {
        out.push(call_at("glVertex2f", vec![f(x), f(y)], c)?);
    }
    out.push(call_at("glEnd", vec![], c)?);
    Some(out)
}

fn is_material(name: &str) -> bool {
    matches!(
        name,
        "glMaterialf" | "glMateriali" | "glMaterialfv" | "glMaterialiv"
    )
}

/// The colour parameters a `glMaterial` `pname` names (ambient, diffuse, specular,
/// emission: 0 to 3).
fn material_params(pname: i64) -> &'static [usize] {
    match u32::try_from(pname).unwrap_or(0) {
        GL_AMBIENT => &[0],
        GL_DIFFUSE => &[1],
        GL_SPECULAR => &[2],
        GL_EMISSION => &[3],
        GL_AMBIENT_AND_DIFFUSE => &[0, 1],
        _ => &[],
    }
}

/// Whether `c` is a `glMaterial(GL_BACK, …)` of a colour.
fn back_colour_material(c: &Call) -> bool {
    is_material(c.func.name)
        && int(c, 0) == Some(GL_BACK as i64)
        && int(c, 1).is_some_and(|p| !material_params(p).is_empty())
}

/// `calls` with a `glMaterialfv(GL_FRONT, p, current)` before every
/// `glMaterial(GL_BACK, p, …)` inside `glBegin`/`glEnd`, and a `glFlush` before every
/// one outside (module documentation), outside display lists. The front value is
/// minigl's current front material (the calls run on a small minigl context alongside;
/// minigl applies `glMaterial` at once, inside `glBegin`/`glEnd` too). A list's calls
/// are left alone: the front value when the list runs is not known when it is compiled.
fn with_front_twins(calls: &[Call]) -> Vec<Call> {
    let mut out = Vec::with_capacity(calls.len() + 8);
    let Ok(mut ctx) = minigl::Context::new(1, 1) else {
        return calls.to_vec();
    };
    let mut compiling = false;
    let mut inside = false;
    for c in calls {
        match c.func.name {
            "glNewList" => compiling = true,
            "glEndList" => compiling = false,
            "glBegin" => inside = true,
            "glEnd" => inside = false,
            _ if !compiling && !inside && back_colour_material(c) => {
                out.extend(call_at("glFlush", vec![], c));
            }
            _ if !compiling && back_colour_material(c) => {
                let m = ctx.state().lighting.material[0];
                let front = [m.ambient, m.diffuse, m.specular, m.emission];
                for &k in material_params(int(c, 1).unwrap_or(0)) {
                    if let Some(twin) = front_material(k, front[k], c) {
                        out.push(twin);
                    }
                }
            }
            _ => {}
        }
        minigl::glt::replay_call(c, &mut ctx);
        out.push(c.clone());
    }
    out
}

/// `calls` with every `glBegin(GL_LINE_LOOP)` followed by the current colour and normal
/// again, and the loop's two- and three-component vertices as `glVertex4f` (module
/// documentation). The current values are minigl's (the calls run on a small minigl
/// context alongside). Calls inside display lists are left alone.
fn loops_without_cuts(calls: &[Call]) -> Vec<Call> {
    let mut out = Vec::with_capacity(calls.len() + 8);
    let Ok(mut ctx) = minigl::Context::new(1, 1) else {
        return calls.to_vec();
    };
    let mut compiling = false;
    let mut in_loop = false;
    for c in calls {
        minigl::glt::replay_call(c, &mut ctx);
        match c.func.name {
            "glNewList" => compiling = true,
            "glEndList" => compiling = false,
            "glBegin" if !compiling && int(c, 0) == Some(GL_LINE_LOOP as i64) => {
                in_loop = true;
                out.push(c.clone());
                let st = ctx.state();
                let color = st.color.iter().map(|v| Arg::Float(f64::from(*v))).collect();
                let normal = st
                    .normal
                    .iter()
                    .map(|v| Arg::Float(f64::from(*v)))
                    .collect();
                out.extend(call_at("glColor4f", color, c));
                out.extend(call_at("glNormal3f", normal, c));
                continue;
            }
            "glEnd" => in_loop = false,
            name if in_loop
                && matches!(
                    name,
                    "glVertex2f"
                        | "glVertex3f"
                        | "glVertex2d"
                        | "glVertex3d"
                        | "glVertex2i"
                        | "glVertex3i"
                        | "glVertex2s"
                        | "glVertex3s"
                ) =>
            {
                let mut xyz = [0.0f64, 0.0, 0.0];
                let mut ok = true;
                for (k, v) in xyz.iter_mut().enumerate().take(c.args.len().min(3)) {
                    match c.args.get(k) {
                        Some(Arg::Float(f)) => *v = *f,
                        Some(Arg::Int(i)) => *v = *i as f64,
                        _ => ok = false,
                    }
                }
                // The value each component has as a GLfloat (a double rounds once).
                let f = |v: f64| Arg::Float(f64::from(v as f32));
                if let (true, Some(v4)) = (
                    ok,
                    call_at(
                        "glVertex4f",
                        vec![f(xyz[0]), f(xyz[1]), f(xyz[2]), Arg::Float(1.0)],
                        c,
                    ),
                ) {
                    out.push(v4);
                    continue;
                }
            }
            _ => {}
        }
        out.push(c.clone());
    }
    out
}

/// `glMaterialfv GL_FRONT <param k> v` at `at`'s place.
fn front_material(k: usize, v: [f32; 4], at: &Call) -> Option<Call> {
    let pname = [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION][k];
    let args = vec![
        Arg::Int(GL_FRONT as i64),
        Arg::Int(pname as i64),
        Arg::Array(v.iter().map(|x| f64::from(*x)).collect()),
    ];
    call_at("glMaterialfv", args, at)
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
    fn a_rect_under_the_zero_shininess_departure_is_written_out_with_the_shininess() {
        let text = "glEnable GL_LIGHTING\nglEnable GL_LIGHT0\n\
                    glLightf GL_LIGHT0 GL_QUADRATIC_ATTENUATION 0.2\n\
                    glRecti 1 2 3 4\nglBegin GL_POINTS\nglRectf 0 0 1 1\nglEnd\n";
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
                "glVertex2f",
                "glVertex2f",
                "glVertex2f",
                "glEnd",
                "glBegin",
                "glMaterialf",
                // Inside glBegin a glRect is an error, and stays as it is.
                "glRectf",
                "glEnd"
            ]
        );
        let corners: Vec<String> = r.calls[5..9]
            .iter()
            .map(|c| format!("{:?}", c.args))
            .collect();
        assert_eq!(
            corners[0],
            format!("{:?}", vec![Arg::Float(1.0), Arg::Float(2.0)])
        );
        assert_eq!(
            corners[2],
            format!("{:?}", vec![Arg::Float(3.0), Arg::Float(4.0)])
        );
    }

    #[test]
    fn a_back_material_gets_its_front_twin_inside_begin_and_a_flush_outside() {
        let text = "glMaterialfv GL_FRONT GL_DIFFUSE 0.5 0.25 0.125 1\n\
                    glBegin GL_TRIANGLES\n\
                    glMaterialfv GL_BACK GL_AMBIENT_AND_DIFFUSE 0.6 0.4 0.3 0\n\
                    glVertex2f 0 0\nglEnd\n\
                    glMaterialfv GL_BACK GL_SPECULAR 1 1 1 1\n\
                    glNewList 1 GL_COMPILE\nglMaterialfv GL_BACK GL_AMBIENT 1 1 1 1\nglEndList\n";
        let s = glt::parse(text, "t").unwrap();
        let r = for_mesa(&s);
        assert_eq!(
            names(&r),
            [
                "glMaterialfv",
                "glBegin",
                "glMaterialfv",
                "glMaterialfv",
                "glMaterialfv",
                "glVertex2f",
                "glEnd",
                "glFlush",
                "glMaterialfv",
                "glNewList",
                "glMaterialfv",
                "glEndList"
            ]
        );
        // The twins carry the front face's current values: the default ambient and the
        // diffuse set before glBegin.
        let args = |i: usize| r.calls[i].args.clone();
        assert_eq!(args(2)[0], Arg::Int(GL_FRONT as i64));
        assert_eq!(args(2)[1], Arg::Int(GL_AMBIENT as i64));
        assert_eq!(
            args(2)[2],
            Arg::Array(
                [0.2f32, 0.2, 0.2, 1.0]
                    .iter()
                    .map(|v| f64::from(*v))
                    .collect()
            )
        );
        assert_eq!(args(3)[1], Arg::Int(GL_DIFFUSE as i64));
        assert_eq!(args(3)[2], Arg::Array(vec![0.5, 0.25, 0.125, 1.0]));
    }

    #[test]
    fn a_line_loop_gets_its_attributes_first_and_four_component_vertices() {
        let text = "glColor3f 0.5 0.25 1\nglBegin GL_LINE_LOOP\nglVertex2f 1 2\n\
                    glColor3ub 255 0 0\nglNormal3f 0 1 0\nglVertex3i 3 4 5\nglEnd\n\
                    glBegin GL_LINE_STRIP\nglVertex2f 1 2\nglEnd\n";
        let s = glt::parse(text, "t").unwrap();
        let r = for_mesa(&s);
        assert_eq!(
            names(&r),
            [
                "glColor3f",
                "glBegin",
                "glColor4f",
                "glNormal3f",
                "glVertex4f",
                "glColor3ub",
                "glNormal3f",
                "glVertex4f",
                "glEnd",
                "glBegin",
                "glVertex2f",
                "glEnd"
            ]
        );
        let f = |v: &[f64]| v.iter().map(|x| Arg::Float(*x)).collect::<Vec<_>>();
        assert_eq!(r.calls[2].args, f(&[0.5, 0.25, 1.0, 1.0]));
        assert_eq!(r.calls[3].args, f(&[0.0, 0.0, 1.0]));
        assert_eq!(r.calls[4].args, f(&[1.0, 2.0, 0.0, 1.0]));
        assert_eq!(r.calls[7].args, f(&[3.0, 4.0, 5.0, 1.0]));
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
            // Front and both-face materials, and a back shininess, inside glBegin.
            "glBegin GL_POINTS\nglMaterialfv GL_FRONT GL_AMBIENT 1 1 1 1\n\
             glMaterialfv GL_FRONT_AND_BACK GL_DIFFUSE 1 1 1 1\n\
             glMaterialf GL_BACK GL_SHININESS 3\nglEnd\n",
        ] {
            let s = glt::parse(text, "t").unwrap();
            assert!(matches!(for_mesa(&s), Cow::Borrowed(_)), "{text}");
        }
    }
}
