//! Client memory in a stream: a block is written inline as the values it holds, in
//! braces, typed by the call ([`Layout`]): `glVertexPointer(3, GL_FLOAT, 0, {0 0 1})`
//! holds three `GLfloat`s, `glInterleavedArrays(GL_C4UB_V3F, 0, {255 0 0 255 0 0 1})`
//! four `GLubyte`s and three `GLfloat`s per record.

use super::{Arg, Elem, Layout, Signature};
use crate::gl::*;

/// The C types of the values of client-memory parameter `index` of `func`, one record
/// (the values repeat record after record).
pub fn record(func: &Signature, args: &[Arg], index: usize) -> Vec<Elem> {
    let layout = match func.params.get(index) {
        Some(super::Param::Memory(l) | super::Param::Memories(l)) => *l,
        _ => return vec![Elem::U8],
    };
    let int = |i: usize| match args.get(i) {
        Some(Arg::Int(v)) => *v,
        _ => 0,
    };
    match layout {
        Layout::Fixed(e) => vec![e],
        Layout::TypeArg(i) => vec![Elem::of_gl_type(u32::try_from(int(i)).unwrap_or(0))],
        Layout::Interleaved(i) => {
            let format = u32::try_from(int(i)).unwrap_or(0);
            let stride = usize::try_from(int(i + 1)).unwrap_or(0);
            interleaved_record(format, stride)
        }
    }
}

/// One record of an interleaved format (GL 1.5 Table 2.5): texture coordinates, colour,
/// normal, vertex, then `GLubyte`s up to the stride. Formats GL rejects are bytes.
fn interleaved_record(format: GLenum, stride: usize) -> Vec<Elem> {
    let (t, c, n, v) = match format {
        GL_V2F => (0, "", 0, 2),
        GL_V3F => (0, "", 0, 3),
        GL_C4UB_V2F => (0, "ub", 0, 2),
        GL_C4UB_V3F => (0, "ub", 0, 3),
        GL_C3F_V3F => (0, "3f", 0, 3),
        GL_N3F_V3F => (0, "", 3, 3),
        GL_C4F_N3F_V3F => (0, "4f", 3, 3),
        GL_T2F_V3F => (2, "", 0, 3),
        GL_T4F_V4F => (4, "", 0, 4),
        GL_T2F_C4UB_V3F => (2, "ub", 0, 3),
        GL_T2F_C3F_V3F => (2, "3f", 0, 3),
        GL_T2F_N3F_V3F => (2, "", 3, 3),
        GL_T2F_C4F_N3F_V3F => (2, "4f", 3, 3),
        GL_T4F_C4F_N3F_V4F => (4, "4f", 3, 4),
        _ => return vec![Elem::U8],
    };
    let mut r = vec![Elem::F32; t];
    match c {
        "ub" => r.extend([Elem::U8; 4]),
        "3f" => r.extend([Elem::F32; 3]),
        "4f" => r.extend([Elem::F32; 4]),
        _ => {}
    }
    r.extend(vec![Elem::F32; n + v]);
    let size: usize = r.iter().map(|e| e.size()).sum();
    r.extend(vec![Elem::U8; stride.saturating_sub(size)]);
    r
}

/// Appends value `v` as C type `e` in the machine's byte order.
pub fn encode(e: Elem, v: f64, out: &mut Vec<u8>) {
    match e {
        Elem::F32 => out.extend((v as f32).to_ne_bytes()),
        Elem::F64 => out.extend(v.to_ne_bytes()),
        Elem::I32 => out.extend((v as i32).to_ne_bytes()),
        Elem::U32 => out.extend((v as u32).to_ne_bytes()),
        Elem::I16 => out.extend((v as i16).to_ne_bytes()),
        Elem::U16 => out.extend((v as u16).to_ne_bytes()),
        Elem::I8 => out.push(v as i8 as u8),
        Elem::U8 | Elem::Bool => out.push(v as u8),
    }
}

/// The text of one value of type `e` at the start of `b`.
fn value_text(e: Elem, b: &[u8]) -> String {
    let arr = |n: usize| -> [u8; 8] {
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(&b[..n]);
        a
    };
    match e {
        Elem::F32 => {
            let a = arr(4);
            float_text(
                f64::from(f32::from_ne_bytes([a[0], a[1], a[2], a[3]])),
                true,
            )
        }
        Elem::F64 => float_text(f64::from_ne_bytes(arr(8)), false),
        Elem::I32 => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]).to_string(),
        Elem::U32 => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]).to_string(),
        Elem::I16 => i16::from_ne_bytes([b[0], b[1]]).to_string(),
        Elem::U16 => u16::from_ne_bytes([b[0], b[1]]).to_string(),
        Elem::I8 => (b[0] as i8).to_string(),
        Elem::U8 | Elem::Bool => b[0].to_string(),
    }
}

/// A float of a block: the shortest decimal that reads back to the same value in its
/// type, `-0.0` for negative zero.
fn float_text(v: f64, single: bool) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf" } else { "-inf" }.into();
    }
    if v == 0.0 {
        return if v.is_sign_negative() { "-0.0" } else { "0" }.into();
    }
    let s = if single {
        format!("{:?}", v as f32)
    } else {
        format!("{v:?}")
    };
    s.strip_suffix(".0").map_or(s.clone(), str::to_string)
}

/// Appends a block as its values in braces (`{0 0 1}`). A block that ends inside a
/// value is written with that value completed by zero bytes.
pub(crate) fn write_block(bytes: &[u8], record: &[Elem], out: &mut String) {
    out.push('{');
    let mut pos = 0;
    let mut k = 0;
    while pos < bytes.len() {
        let e = record[k % record.len()];
        let n = e.size();
        let mut v = [0u8; 8];
        let have = n.min(bytes.len() - pos);
        v[..have].copy_from_slice(&bytes[pos..pos + have]);
        if k > 0 {
            out.push(' ');
        }
        out.push_str(&value_text(e, &v));
        pos += n;
        k += 1;
    }
    out.push('}');
}
