//! The text of a query result, `LINE: name args -> value`, identical for every
//! replayer so that minigl's and Mesa's outputs compare line by line.

use super::write::{name_in_role, write_args, Role};
use super::{Call, Elem, Param, QueryValue, Ret};

/// `12: glGetError -> GL_INVALID_ENUM`, `3: glGetFloatv GL_MODELVIEW_MATRIX -> {1 0 0 0 …}`.
///
/// The call's written arguments follow its name (output arrays are not
/// written); a return value prints bare, an output array in braces. Floats
/// print as the shortest decimal that reads back to the same `f32` (for
/// `GLfloat` results) or `f64` (for `GLdouble`), so equal values print alike
/// (`-0` as `0`, every NaN as `nan`) and any difference shows; booleans print as
/// `GL_TRUE`/`GL_FALSE` and errors by name; a string in double quotes (`NULL`
/// for none); a return value with an output array as `GL_TRUE {1 2 3}`.
pub fn format_query(call: &Call, value: &QueryValue) -> String {
    let mut out = format!("{}: {}", call.line, call.func.name);
    write_args(call, &mut out);
    out.push_str(" -> ");
    let bare = call.func.ret != Ret::Void;
    push_value(call, value, bare, &mut out);
    out
}

/// Appends one value: bare when it is a single return value, else in braces.
fn push_value(call: &Call, value: &QueryValue, bare: bool, out: &mut String) {
    let double = call
        .func
        .params
        .iter()
        .any(|p| matches!(p, Param::Out(Elem::F64, _)));
    let items: Vec<String> = match value {
        QueryValue::Error(e) => {
            vec![name_in_role(Role::Error, *e).map_or_else(|| format!("0x{e:04X}"), str::to_string)]
        }
        QueryValue::Bools(b) => b
            .iter()
            .map(|&b| if b { "GL_TRUE" } else { "GL_FALSE" }.to_string())
            .collect(),
        QueryValue::Ints(v) => v.iter().map(i64::to_string).collect(),
        QueryValue::Floats(v) => v
            .iter()
            .map(|&x| {
                if double {
                    format_f64(x)
                } else {
                    format_f32(x as f32)
                }
            })
            .collect(),
        QueryValue::Bytes(v) => v.iter().map(u8::to_string).collect(),
        QueryValue::Text(t) => vec![match t {
            Some(t) => format!("{t:?}"),
            None => "NULL".to_string(),
        }],
        QueryValue::Returned(ret, written) => {
            push_value(call, ret, true, out);
            out.push(' ');
            push_value(call, written, false, out);
            return;
        }
    };
    if bare && items.len() == 1 {
        out.push_str(&items[0]);
    } else {
        out.push('{');
        out.push_str(&items.join(" "));
        out.push('}');
    }
}

/// A `GLfloat` result: the shortest decimal that reads back to the same f32,
/// without a trailing `.0` (`1`, `0.5`, `1e-7`); `-0` prints as `0`, NaN as `nan`.
pub fn format_f32(v: f32) -> String {
    if v.is_nan() {
        return "nan".to_string();
    }
    if v == 0.0 {
        return "0".to_string();
    }
    tidy(format!("{v:?}"))
}

/// A `GLdouble` result, like [`format_f32`] at double precision.
pub fn format_f64(v: f64) -> String {
    if v.is_nan() {
        return "nan".to_string();
    }
    if v == 0.0 {
        return "0".to_string();
    }
    tidy(format!("{v:?}"))
}

fn tidy(s: String) -> String {
    match s.strip_suffix(".0") {
        Some(t) => t.to_string(),
        None => s,
    }
}
