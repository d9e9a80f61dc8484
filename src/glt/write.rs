//! [`Stream`] to canonical `.glt` text, which [`parse`](super::parse) reads back
//! to the identical stream.
//!
//! The canonical form is the plain syntax: `@size W H` on the first line, then
//! one call per line, `glName arg arg {array}`, enums by the name that fits the
//! function, floats in the shortest text that reads back to the same value.

use std::fmt::Write as _;

use super::{Arg, Call, Elem, Param, Signature, Stream};
use crate::gl;

/// The canonical text of `stream`: `@size` on line 1, call `i` on line `i + 2`.
pub fn write(stream: &Stream) -> String {
    let mut out = format!("@size {} {}\n", stream.width, stream.height);
    for call in &stream.calls {
        out.push_str(&write_call(call));
        out.push('\n');
    }
    out
}

/// The canonical text of one call, without a newline: `glLightfv GL_LIGHT0 GL_POSITION {1.0 1.0 1.0 0.0}`.
pub fn write_call(call: &Call) -> String {
    let mut out = call.func.name.to_string();
    write_args(call, &mut out);
    out
}

/// Appends the written arguments of `call` (each preceded by a space); output
/// arrays are not written.
pub(crate) fn write_args(call: &Call, out: &mut String) {
    for (i, arg) in call.args.iter().enumerate() {
        let param = call.func.params.get(i).copied();
        if matches!(param, Some(Param::Out(..))) || matches!(arg, Arg::Out(_)) {
            continue;
        }
        out.push(' ');
        match (arg, param) {
            (Arg::Int(v), Some(p)) => out.push_str(&int_text(call.func, i, p, *v)),
            (Arg::Int(v), None) => out.push_str(&v.to_string()),
            (Arg::Float(v), _) => out.push_str(&float_text(*v)),
            (Arg::Array(vals), p) => {
                let elem = match p {
                    Some(Param::Array(e, _)) => e,
                    _ => Elem::F64,
                };
                out.push('{');
                for (k, v) in vals.iter().enumerate() {
                    if k > 0 {
                        out.push(' ');
                    }
                    let int_elem = !matches!(elem, Elem::F32 | Elem::F64);
                    if int_elem && v.fract() == 0.0 && v.abs() < 9.0e15 {
                        let _ = write!(out, "{}", *v as i64);
                    } else {
                        out.push_str(&float_text(*v));
                    }
                }
                out.push('}');
            }
            (Arg::Out(_), _) => {}
            (Arg::Memory(m), _) => {
                let record = super::memory::record(call.func, &call.args, i);
                super::memory::write_block(m.bytes(), &record, out);
            }
            (Arg::Memories(ms), _) => {
                let record = super::memory::record(call.func, &call.args, i);
                out.push('{');
                for (k, m) in ms.iter().enumerate() {
                    if k > 0 {
                        out.push(' ');
                    }
                    super::memory::write_block(m.bytes(), &record, out);
                }
                out.push('}');
            }
        }
    }
}

/// An integer argument as written for its parameter kind.
fn int_text(func: &Signature, index: usize, param: Param, v: i64) -> String {
    let as_u32 = u32::try_from(v).ok();
    match (param, as_u32) {
        (Param::Enum, Some(e)) => match enum_name_for(func.name, index, e) {
            Some(name) => name.to_string(),
            None => format!("0x{e:04X}"),
        },
        (Param::Bitfield, Some(bits)) => bitfield_text(func.name, bits),
        (Param::Bool, Some(0)) => "GL_FALSE".to_string(),
        (Param::Bool, Some(1)) => "GL_TRUE".to_string(),
        _ => v.to_string(),
    }
}

/// The single-bit names a bitfield parameter of `func` takes: attribute groups for
/// `glPushAttrib`, client groups for `glPushClientAttrib`, buffer bits otherwise.
fn bit_names(func: &str) -> impl Iterator<Item = (&'static str, u32)> + '_ {
    let keep = move |n: &str| match func {
        "glPushAttrib" => !n.starts_with("GL_CLIENT_"),
        "glPushClientAttrib" => n.starts_with("GL_CLIENT_"),
        _ => n.ends_with("_BUFFER_BIT"),
    };
    gl::all_enums()
        .filter(move |e| {
            !gl::is_alias(e)
                && e.name.ends_with("_BIT")
                && e.value.count_ones() == 1
                && keep(e.name)
        })
        .map(|e| (e.name, e.value))
}

/// `GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT` for a bitfield argument of `func`
/// (`glClear`'s buffer bits, `glPushAttrib`'s attribute groups); `GL_ALL_ATTRIB_BITS`
/// for all of them; bits without a name in hex.
pub(crate) fn bitfield_text(func: &str, bits: u32) -> String {
    if bits == 0 {
        return "0".to_string();
    }
    if bits == gl::GL_ALL_ATTRIB_BITS && matches!(func, "glPushAttrib" | "glPushClientAttrib") {
        return if func == "glPushAttrib" {
            "GL_ALL_ATTRIB_BITS"
        } else {
            "GL_CLIENT_ALL_ATTRIB_BITS"
        }
        .to_string();
    }
    let mut names: Vec<(&str, u32)> = bit_names(func).collect();
    names.sort_by_key(|e| std::cmp::Reverse(e.1));
    names.dedup_by_key(|e| e.1);
    let mut rest = bits;
    let mut parts: Vec<String> = Vec::new();
    for (n, v) in names {
        if rest & v != 0 {
            parts.push(n.to_string());
            rest &= !v;
        }
    }
    if rest != 0 {
        parts.push(format!("0x{rest:X}"));
    }
    parts.join(" | ")
}

/// What an enum parameter means, to pick among names that share a value.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Role {
    /// glBegin's mode.
    Primitive,
    /// glBlendFunc's factors.
    BlendFactor,
    /// glDepthFunc's comparison.
    DepthFunc,
    /// glGetError's result.
    Error,
    /// Any other enum.
    General,
}

const PRIMITIVES: &[&str] = &[
    "GL_POINTS",
    "GL_LINES",
    "GL_LINE_LOOP",
    "GL_LINE_STRIP",
    "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_POLYGON",
];

const BLEND_FACTORS: &[&str] = &[
    "GL_ZERO",
    "GL_ONE",
    "GL_SRC_COLOR",
    "GL_ONE_MINUS_SRC_COLOR",
    "GL_SRC_ALPHA",
    "GL_ONE_MINUS_SRC_ALPHA",
    "GL_DST_ALPHA",
    "GL_ONE_MINUS_DST_ALPHA",
    "GL_DST_COLOR",
    "GL_ONE_MINUS_DST_COLOR",
    "GL_SRC_ALPHA_SATURATE",
];

const DEPTH_FUNCS: &[&str] = &[
    "GL_NEVER",
    "GL_LESS",
    "GL_EQUAL",
    "GL_LEQUAL",
    "GL_GREATER",
    "GL_NOTEQUAL",
    "GL_GEQUAL",
    "GL_ALWAYS",
];

const ERRORS: &[&str] = &[
    "GL_NO_ERROR",
    "GL_INVALID_ENUM",
    "GL_INVALID_VALUE",
    "GL_INVALID_OPERATION",
    "GL_STACK_OVERFLOW",
    "GL_STACK_UNDERFLOW",
    "GL_OUT_OF_MEMORY",
];

/// Names that only make sense in their own role, never for a general enum.
fn role_only(name: &str) -> bool {
    name.ends_with("_BIT")
        || matches!(
            name,
            "GL_TRUE"
                | "GL_FALSE"
                | "GL_ALL_ATTRIB_BITS"
                | "GL_CLIENT_ALL_ATTRIB_BITS"
                | "GL_NO_ERROR"
                | "GL_POINTS"
                | "GL_LINES"
                | "GL_ZERO"
                | "GL_ONE"
        )
}

fn role_of(func: &str, index: usize) -> Role {
    match (func, index) {
        ("glBegin", 0) => Role::Primitive,
        ("glBlendFunc", _) => Role::BlendFactor,
        ("glDepthFunc", 0) => Role::DepthFunc,
        _ => Role::General,
    }
}

/// The name of enum `value` as parameter `index` of `func`: among the names
/// that share the value, the one that fits the function (`glBegin(0)` is
/// `GL_POINTS`, `glBlendFunc(0, …)` `GL_ZERO`); `None` when no name fits.
pub(crate) fn enum_name_for(func: &str, index: usize, value: u32) -> Option<&'static str> {
    if func.starts_with("glu") {
        let glu = crate::glu::glu_enum_name(value);
        // gluErrorString takes GL's errors as well as GLU's.
        return match func {
            "gluErrorString" => glu.or_else(|| name_in_role(Role::Error, value)),
            _ => glu,
        };
    }
    name_in_role(role_of(func, index), value)
}

/// The name of `value` in `role`; see [`enum_name_for`].
pub(crate) fn name_in_role(role: Role, value: u32) -> Option<&'static str> {
    let mut cands: Vec<&'static str> = gl::names_of(value).collect();
    cands.dedup();
    if cands.len() <= 1 {
        return cands.first().copied();
    }
    let set: &[&str] = match role {
        Role::Primitive => PRIMITIVES,
        Role::BlendFactor => BLEND_FACTORS,
        Role::DepthFunc => DEPTH_FUNCS,
        Role::Error => ERRORS,
        Role::General => &[],
    };
    if let Some(n) = cands.iter().find(|n| set.contains(n)) {
        return Some(n);
    }
    let general: Vec<&'static str> = cands.into_iter().filter(|n| !role_only(n)).collect();
    match general.as_slice() {
        [one] => Some(one),
        [] => None,
        // Several GL 1.x names for one value (GL_POINT_SIZE_RANGE and
        // GL_SMOOTH_POINT_SIZE_RANGE): the registry's primary name.
        _ => gl::enum_name(value).filter(|p| general.contains(p)),
    }
}

/// A float as text that [`parse`](super::parse) reads back to the same f64:
/// the shortest decimal, with an `f` suffix when the value is a `float` whose
/// shortest decimal as a double is longer (`0.1f` for the float nearest 0.1).
pub(crate) fn float_text(v: f64) -> String {
    if v.is_nan() {
        return "nan".to_string();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf" } else { "-inf" }.to_string();
    }
    let s64 = format!("{v:?}");
    let f = v as f32;
    if f64::from(f) == v && f.is_finite() {
        let s32 = format!("{f:?}");
        if s32 != s64 {
            return s32 + "f";
        }
    }
    s64
}
