//! Vertex arrays (GL 1.5 section 2.8): every array type and size, strides, index types,
//! the interleaved formats without texture coordinates, multi-draws, `glArrayElement`
//! between `glBegin` and `glEnd`, the client attribute stack, the current values a draw
//! leaves, and the errors and queries, each against Mesa.

use super::{Builder, GenCase, BG};
use crate::compare::Class;

/// A 64×64 stream in window coordinates (one unit a pixel).
fn window(name: &str, about: &str) -> Builder {
    let mut b = Builder::new(name, Class::Exact, about, 64, 64);
    b.clear(BG);
    b.pixel_ortho();
    b
}

/// Values as a block: `{a b c}`.
fn block<T: std::fmt::Display>(v: &[T]) -> String {
    let items: Vec<String> = v.iter().map(|x| x.to_string()).collect();
    format!("{{{}}}", items.join(" "))
}

/// Six triangles of a fan around (32, 32), as (x, y) pairs in pixels.
fn fan_positions() -> Vec<[i32; 2]> {
    let ring = [
        [32, 32],
        [58, 30],
        [50, 54],
        [30, 60],
        [8, 46],
        [6, 16],
        [34, 4],
        [58, 30],
    ];
    ring.to_vec()
}

/// Position arrays of every vertex type and size, packed and with a stride.
fn positions() -> Vec<GenCase> {
    let mut out = Vec::new();
    for (ty, elem) in [
        ("GL_SHORT", 2),
        ("GL_INT", 4),
        ("GL_FLOAT", 4),
        ("GL_DOUBLE", 8),
    ] {
        for size in 2..=4 {
            for stride in [0, 1] {
                let suffix = if stride == 0 {
                    String::new()
                } else {
                    "-stride".into()
                };
                let name = format!(
                    "arrays/vertex-{}-{size}{suffix}",
                    ty.trim_start_matches("GL_").to_lowercase()
                );
                let about = format!(
                    "glVertexPointer({size}, {ty}, {}) drawn with glDrawArrays(GL_TRIANGLE_FAN)",
                    if stride == 0 {
                        "packed".to_string()
                    } else {
                        format!("stride {}", (size + 1) * elem)
                    }
                );
                let mut b = window(&name, &about);
                let mut vals: Vec<String> = Vec::new();
                for p in fan_positions() {
                    let mut v = vec![p[0].to_string(), p[1].to_string()];
                    if size >= 3 {
                        v.push("0".into());
                    }
                    if size == 4 {
                        v.push("1".into());
                    }
                    if stride == 1 {
                        v.push("99".into());
                    }
                    vals.extend(v);
                }
                let s = if stride == 0 { 0 } else { (size + 1) * elem };
                b.color3([1.0, 0.6, 0.2]);
                b.l("glEnableClientState(GL_VERTEX_ARRAY);");
                b.l(format!(
                    "glVertexPointer({size}, {ty}, {s}, {});",
                    block(&vals)
                ));
                b.l("glDrawArrays(GL_TRIANGLE_FAN, 0, 8);");
                b.get_error();
                out.push(b.finish());
            }
        }
    }
    out
}

/// Colour arrays of every colour type, sizes 3 and 4, smooth-shaded.
fn colours() -> Vec<GenCase> {
    let full: [(&str, i64, i64); 8] = [
        ("GL_BYTE", 127, -128),
        ("GL_UNSIGNED_BYTE", 255, 0),
        ("GL_SHORT", 32767, -32768),
        ("GL_UNSIGNED_SHORT", 65535, 0),
        ("GL_INT", 2147483647, -2147483648),
        ("GL_UNSIGNED_INT", 4294967295, 0),
        ("GL_FLOAT", 1, 0),
        ("GL_DOUBLE", 1, 0),
    ];
    let mut out = Vec::new();
    for (ty, one, low) in full {
        for size in [3, 4] {
            let name = format!(
                "arrays/color-{}-{size}",
                ty.trim_start_matches("GL_").to_lowercase()
            );
            let about = format!(
                "glColorPointer({size}, {ty}): normalized per llvmpipe's vertex fetch, smooth over a fan, blended by alpha"
            );
            let float = ty == "GL_FLOAT" || ty == "GL_DOUBLE";
            let about = if float {
                about
            } else {
                format!("{about}; SHADED: these colours drawn with glColor in immediate mode differ from llvmpipe by 1 in the same few pixels (smooth interpolation of the pipeline, not the arrays; the float arrays are EXACT)")
            };
            let mut b = window(&name, &about);
            if !float {
                b = b.shaded();
            }
            let frac = |k: i64, n: i64| -> String {
                if float {
                    format!("{}", k as f64 / n as f64)
                } else {
                    (low + (one - low) * k / n).to_string()
                }
            };
            let mut vals = Vec::new();
            for i in 0..8i64 {
                vals.push(frac(i, 7));
                vals.push(frac(7 - i, 7));
                vals.push(frac((i * 3) % 8, 7));
                if size == 4 {
                    vals.push(frac(3 + i % 5, 7));
                }
            }
            let pos: Vec<String> = fan_positions()
                .iter()
                .flat_map(|p| [p[0].to_string(), p[1].to_string()])
                .collect();
            b.l("glEnable(GL_BLEND);");
            b.l("glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);");
            b.l("glEnableClientState(GL_VERTEX_ARRAY);");
            b.l("glEnableClientState(GL_COLOR_ARRAY);");
            b.l(format!("glVertexPointer(2, GL_INT, 0, {});", block(&pos)));
            b.l(format!(
                "glColorPointer({size}, {ty}, 0, {});",
                block(&vals)
            ));
            b.l("glDrawArrays(GL_TRIANGLE_FAN, 0, 8);");
            b.l("glGetFloatv(GL_CURRENT_COLOR);");
            b.get_error();
            out.push(b.finish());
        }
    }
    out
}

/// A stream text as a case (SHADED when `about` names why).
fn text_case(name: &str, about: &str, size: u32, body: &str) -> GenCase {
    let class = if about.contains("SHADED:") {
        Class::Shaded
    } else {
        Class::Exact
    };
    let mut b = Builder::new(name, class, about, size, size);
    b.clear(BG);
    for line in body.lines() {
        b.l(line);
    }
    b.finish()
}

/// Index types, ranges, multi-draws, interleaved formats, glArrayElement.
fn draws() -> Vec<GenCase> {
    let mut out = Vec::new();
    let setup = "glClearColor(0.2, 0.2, 0.2, 1);\nglClear(GL_COLOR_BUFFER_BIT);\nglMatrixMode(GL_PROJECTION);\nglLoadIdentity();\nglOrtho(0, 64, 0, 64, -1, 1);\nglMatrixMode(GL_MODELVIEW);\n";
    let arrays = "glEnableClientState(GL_VERTEX_ARRAY);\nglEnableClientState(GL_COLOR_ARRAY);\nglVertexPointer(2, GL_FLOAT, 0, {4 4  30 6  28 30  6 28  34 34  60 36  58 60  36 58});\nglColorPointer(3, GL_UNSIGNED_BYTE, 0, {255 0 0  0 255 0  0 0 255  255 255 0  0 255 255  255 0 255  255 255 255  128 64 32});\n";
    for (ty, n) in [
        ("GL_UNSIGNED_BYTE", "ubyte"),
        ("GL_UNSIGNED_SHORT", "ushort"),
        ("GL_UNSIGNED_INT", "uint"),
    ] {
        out.push(text_case(
            &format!("arrays/elements-{n}"),
            &format!("glDrawElements with {ty} indices: two quads, out of order, one index repeated; SHADED: 1 pixel of the smooth quads differs by 1 from llvmpipe, an interpolation difference of the pipeline"),
            64,
            &format!("{setup}{arrays}glDrawElements(GL_QUADS, 8, {ty}, {{2 3 0 1  4 5 6 7}});\nglDrawElements(GL_TRIANGLES, 3, {ty}, {{7 7 2}});\nglGetError();\n"),
        ));
    }
    out.push(text_case(
        "arrays/range-elements",
        "glDrawRangeElements over a range of the arrays, and end < start (GL_INVALID_VALUE); SHADED: 1 to 5 pixels of the smooth triangles differ by 1 from llvmpipe, an interpolation difference of the pipeline",
        64,
        &format!("{setup}{arrays}glDrawRangeElements(GL_TRIANGLE_STRIP, 4, 7, 4, GL_UNSIGNED_SHORT, {{4 5 7 6}});\nglGetError();\nglDrawRangeElements(GL_TRIANGLES, 3, 2, 3, GL_UNSIGNED_SHORT, {{0 1 2}});\nglGetError();\n"),
    ));
    out.push(text_case(
        "arrays/multi-draw",
        "glMultiDrawArrays and glMultiDrawElements: one draw per entry; a negative count is GL_INVALID_VALUE",
        64,
        &format!("{setup}{arrays}glMultiDrawArrays(GL_TRIANGLE_FAN, {{0 4}}, {{4 3}}, 2);\nglGetError();\nglMultiDrawElements(GL_LINE_LOOP, {{3 4}}, GL_UNSIGNED_BYTE, {{{{0 2 1}} {{4 6 5 7}}}}, 2);\nglGetError();\nglMultiDrawArrays(GL_POINTS, {{0}}, {{-1}}, 1);\nglGetError();\nglMultiDrawArrays(GL_POINTS, {{}}, {{}}, -1);\nglGetError();\n"),
    ));
    out.push(text_case(
        "arrays/array-element",
        "glArrayElement between glBegin and glEnd: each element's colour then vertex, with immediate calls between; the current colour it leaves",
        64,
        &format!("{setup}{arrays}glBegin(GL_TRIANGLES);\nglArrayElement(0);\nglArrayElement(1);\nglArrayElement(2);\nglArrayElement(4);\nglColor3f(1, 1, 1);\nglVertex2f(60, 10);\nglArrayElement(6);\nglEnd();\nglGetFloatv(GL_CURRENT_COLOR);\nglDisableClientState(GL_VERTEX_ARRAY);\nglArrayElement(3);\nglGetFloatv(GL_CURRENT_COLOR);\nglGetError();\n"),
    ));
    out.push(text_case(
        "arrays/current-after-draw",
        "the current colour and normal after glDrawArrays and glDrawElements are those before the draw (Mesa); glArrayElement sets them; SHADED: 1 to 5 pixels of the smooth triangles differ by 1 from llvmpipe, an interpolation difference of the pipeline",
        64,
        &format!("{setup}glColor3f(0.25, 0.5, 0.75);\nglNormal3f(0, 1, 0);\nglEnableClientState(GL_NORMAL_ARRAY);\nglNormalPointer(GL_FLOAT, 0, {{1 0 0  0 0 1  0 1 0  1 0 0  0 0 1  0 1 0  1 0 0  0 0 -1}});\n{arrays}glDrawArrays(GL_TRIANGLES, 0, 6);\nglGetFloatv(GL_CURRENT_COLOR);\nglGetFloatv(GL_CURRENT_NORMAL);\nglDrawElements(GL_POINTS, 2, GL_UNSIGNED_BYTE, {{7 6}});\nglGetFloatv(GL_CURRENT_COLOR);\nglArrayElement(7);\nglGetFloatv(GL_CURRENT_COLOR);\nglGetFloatv(GL_CURRENT_NORMAL);\n"),
    ));
    let formats: [(&str, &str); 7] = [
        ("GL_V2F", "8 8  56 8  32 56"),
        ("GL_V3F", "8 8 0  56 8 0  32 56 0"),
        (
            "GL_C4UB_V2F",
            "255 0 0 255 8 8  0 255 0 255 56 8  0 0 255 255 32 56",
        ),
        (
            "GL_C4UB_V3F",
            "255 0 0 255 8 8 0  0 255 0 255 56 8 0  0 0 255 255 32 56 0",
        ),
        ("GL_C3F_V3F", "1 0 0 8 8 0  0 1 0 56 8 0  0 0 1 32 56 0"),
        (
            "GL_N3F_V3F",
            "0 0 1 8 8 0  0 0.6 0.8 56 8 0  0.6 0 0.8 32 56 0",
        ),
        (
            "GL_C4F_N3F_V3F",
            "1 0 0 1 0 0 1 8 8 0  0 1 0 1 0 0.6 0.8 56 8 0  0 0 1 1 0.6 0 0.8 32 56 0",
        ),
    ];
    for (f, data) in formats {
        let lit = if f.contains("N3F") {
            "glEnable(GL_LIGHTING);\nglEnable(GL_LIGHT0);\nglEnable(GL_COLOR_MATERIAL);\n"
        } else {
            ""
        };
        out.push(text_case(
            &format!("arrays/interleaved-{}", f.trim_start_matches("GL_").to_lowercase()),
            &format!("glInterleavedArrays({f}, 0, …): the arrays it enables and their layout (GL 1.5 Table 2.5)"),
            64,
            &format!("{setup}glColor3f(0.9, 0.8, 0.1);\n{lit}glEnableClientState(GL_EDGE_FLAG_ARRAY);\nglInterleavedArrays({f}, 0, {{{data}}});\nglDrawArrays(GL_TRIANGLES, 0, 3);\nglIsEnabled(GL_COLOR_ARRAY);\nglIsEnabled(GL_NORMAL_ARRAY);\nglIsEnabled(GL_EDGE_FLAG_ARRAY);\nglGetIntegerv(GL_VERTEX_ARRAY_STRIDE);\nglGetIntegerv(GL_VERTEX_ARRAY_SIZE);\nglGetError();\n"),
        ));
    }
    out.push(text_case(
        "arrays/interleaved-stride",
        "glInterleavedArrays(GL_C3F_V3F) with a stride larger than the record: the bytes between records are skipped",
        64,
        &format!("{setup}glInterleavedArrays(GL_C3F_V3F, 28, {{1 0 0 8 8 0 7 7 7 7  0 1 0 56 8 0 7 7 7 7  0 0 1 32 56 0}});\nglDrawArrays(GL_TRIANGLES, 0, 3);\nglGetIntegerv(GL_COLOR_ARRAY_STRIDE);\n"),
    ));
    out
}

/// Errors, queries and the client attribute stack.
fn state() -> Vec<GenCase> {
    vec![
        text_case(
            "arrays/pointer-errors",
            "gl*Pointer errors in Mesa's order (stride, type, size), GL_INVALID_ENUM for other arrays, and the queries of each array's size, type and stride",
            16,
            include_str!("arrays_pointer_errors.glt"),
        ),
        text_case(
            "arrays/draw-errors",
            "glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDraw* and glInterleavedArrays errors in Mesa's order: Begin/End, count, mode, type",
            16,
            include_str!("arrays_draw_errors.glt"),
        ),
        text_case(
            "arrays/client-attrib-stack",
            "glPushClientAttrib/glPopClientAttrib: GL_CLIENT_VERTEX_ARRAY_BIT saves the arrays, GL_CLIENT_PIXEL_STORE_BIT does not, the depth and its limit (GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW)",
            16,
            include_str!("arrays_client_stack.glt"),
        ),
        text_case(
            "arrays/more-state",
            "state the draws do not use: texture coordinate arrays (kept, texturing off), half-float and packed array types, the index, fog and secondary colour arrays disabled, the edge flag",
            16,
            include_str!("arrays_more_state.glt"),
        ),
        text_case(
            "arrays/client-begin-end",
            "client-state calls between glBegin and glEnd are GL_INVALID_OPERATION and change nothing; glArrayElement is allowed",
            16,
            include_str!("arrays_client_begin_end.glt"),
        ),
    ]
}

/// Every vertex array case.
pub fn cases() -> Vec<GenCase> {
    let mut out = positions();
    out.extend(colours());
    out.extend(draws());
    out.extend(state());
    out
}
