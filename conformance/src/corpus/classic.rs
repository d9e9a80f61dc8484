//! GL errors and state queries of the classic state calls (`errors/`, `queries/`): line
//! and polygon stipple, the alpha test, blend equations and colours, logic ops, the
//! attribute stack, draw and read buffers, pixel storage, `glGetString`, `glRect` and
//! the edge flag; every error GL defines for them, and the values they leave.

use super::programs::stipple_mask;
use super::{Builder, GenCase, BG};
use crate::compare::Class;

/// Each call followed by `glGetError`.
fn each(b: &mut Builder, calls: &[&str]) {
    for c in calls {
        b.l(*c).get_error();
    }
}

fn case(tag: &str, about: &str) -> Builder {
    let mut b = Builder::new(tag, Class::Exact, about, 16, 16);
    b.clear(BG);
    b
}

pub(crate) fn cases() -> Vec<GenCase> {
    let mut out = Vec::new();

    let mut b = case(
        "errors/begin-end-classic",
        "every classic state call between glBegin and glEnd is GL_INVALID_OPERATION and changes nothing; glEdgeFlag and glMaterial are allowed",
    );
    let illegal = [
        "glLineStipple 2 0x00FF",
        "glPolygonStipple {}",
        "glGetPolygonStipple",
        "glAlphaFunc GL_LESS 0.5",
        "glBlendFuncSeparate GL_ONE GL_ONE GL_ONE GL_ONE",
        "glBlendEquation GL_MIN",
        "glBlendColor 1 1 1 1",
        "glLogicOp GL_XOR",
        "glDrawBuffer GL_NONE",
        "glReadBuffer GL_NONE",
        "glPixelStorei GL_PACK_ALIGNMENT 1",
        "glPixelStoref GL_UNPACK_ROW_LENGTH 3",
        "glPushAttrib GL_ALL_ATTRIB_BITS",
        "glPopAttrib",
        "glGetString GL_VERSION",
        "glGetLightiv GL_LIGHT0 GL_DIFFUSE",
        "glGetMaterialiv GL_FRONT GL_DIFFUSE",
        "glRectf 0 0 1 1",
        "glRecti 0 0 1 1",
        "glHint GL_LINE_SMOOTH_HINT GL_NICEST",
    ];
    let zero_mask = stipple_mask(|_, _| false);
    b.l("glBegin GL_TRIANGLES");
    for c in illegal {
        let c = c.replace("{}", &zero_mask);
        b.l(c);
    }
    b.l("glEdgeFlag GL_FALSE").l("glEdgeFlagv {GL_TRUE}");
    b.l("glMaterialfv GL_FRONT GL_EMISSION {0.2 0 0 1}");
    b.l("glEnd").get_error();
    for q in [
        "glGetIntegerv GL_LINE_STIPPLE_REPEAT",
        "glGetIntegerv GL_ALPHA_TEST_FUNC",
        "glGetIntegerv GL_BLEND_EQUATION",
        "glGetIntegerv GL_LOGIC_OP_MODE",
        "glGetIntegerv GL_PACK_ALIGNMENT",
        "glGetIntegerv GL_ATTRIB_STACK_DEPTH",
        "glGetIntegerv GL_LINE_SMOOTH_HINT",
        "glGetPolygonStipple",
        "glGetMaterialfv GL_FRONT GL_EMISSION",
        "glGetBooleanv GL_EDGE_FLAG",
    ] {
        b.l(q);
    }
    out.push(b.finish());

    let mut b = case(
        "errors/line-stipple",
        "glLineStipple: the factor clamped to [1, 256], any pattern; no error",
    );
    for (factor, pattern) in [
        ("0", "0x1234"),
        ("-7", "0"),
        ("300", "0xFFFF"),
        ("256", "0x8001"),
        ("17", "43690"),
    ] {
        b.l(format!("glLineStipple {factor} {pattern}")).get_error();
        b.l("glGetIntegerv GL_LINE_STIPPLE_REPEAT")
            .l("glGetIntegerv GL_LINE_STIPPLE_PATTERN");
    }
    b.l("glIsEnabled GL_LINE_STIPPLE")
        .l("glEnable GL_LINE_STIPPLE")
        .l("glGetBooleanv GL_LINE_STIPPLE");
    out.push(b.finish());

    let mut b = case(
        "errors/polygon-stipple",
        "glPolygonStipple and glGetPolygonStipple round trips under the pixel-store modes",
    );
    b.l("glGetPolygonStipple");
    b.l(format!(
        "glPolygonStipple {}",
        stipple_mask(|x, y| (x * 7 + y * 3) % 5 < 2)
    ));
    b.l("glGetPolygonStipple").get_error();
    b.l("glPixelStorei GL_PACK_LSB_FIRST GL_TRUE")
        .l("glGetPolygonStipple");
    b.l("glPixelStorei GL_PACK_LSB_FIRST GL_FALSE");
    // Rows of 24 pixels at alignment 1: each 32-pixel stipple row reads 4 bytes from
    // every third byte, into the next row.
    b.l("glPixelStorei GL_UNPACK_ALIGNMENT 1")
        .l("glPixelStorei GL_UNPACK_ROW_LENGTH 24");
    b.l(format!(
        "glPolygonStipple {}",
        stipple_mask(|x, y| (x + 2 * y) % 3 == 0)
    ));
    b.l("glGetPolygonStipple");
    b.l("glPixelStorei GL_UNPACK_SKIP_ROWS 1")
        .l("glPixelStorei GL_UNPACK_SKIP_PIXELS 3");
    b.l(format!(
        "glPolygonStipple {}",
        stipple_mask(|x, y| x == y || x == 31 - y)
    ));
    b.l("glPixelStorei GL_UNPACK_SKIP_ROWS 0")
        .l("glPixelStorei GL_UNPACK_SKIP_PIXELS 0");
    b.l("glPixelStorei GL_UNPACK_ROW_LENGTH 0")
        .l("glPixelStorei GL_UNPACK_ALIGNMENT 4");
    b.l("glGetPolygonStipple").get_error();
    out.push(b.finish());

    let mut b = case(
        "errors/alpha-func",
        "glAlphaFunc: GL_INVALID_ENUM for a non-comparison; the reference reads back clamped to [0, 1]",
    );
    each(
        &mut b,
        &[
            "glAlphaFunc GL_ZERO 0.5",
            "glAlphaFunc GL_TRIANGLES 0.5",
            "glAlphaFunc 0x0208 0",
        ],
    );
    for r in ["-2", "0.25", "1.5", "nan"] {
        b.l(format!("glAlphaFunc GL_NOTEQUAL {r}")).get_error();
        b.l("glGetFloatv GL_ALPHA_TEST_REF")
            .l("glGetIntegerv GL_ALPHA_TEST_REF");
    }
    b.l("glGetIntegerv GL_ALPHA_TEST_FUNC")
        .l("glGetDoublev GL_ALPHA_TEST_REF");
    out.push(b.finish());

    let mut b = case(
        "errors/blend",
        "glBlendFunc and glBlendFuncSeparate accept the constant-colour factors (and GL_SRC_ALPHA_SATURATE as a \
         destination), GL_INVALID_ENUM for a factor in any position; glBlendEquation's five modes; glBlendColor clamps on read",
    );
    each(
        &mut b,
        &[
            "glBlendFunc GL_CONSTANT_COLOR GL_ONE_MINUS_CONSTANT_ALPHA",
            "glBlendFunc GL_ONE GL_SRC_ALPHA_SATURATE",
            "glBlendFunc GL_TRIANGLES GL_ONE",
            "glBlendFunc GL_ONE 0x8005",
            "glBlendFuncSeparate GL_CONSTANT_ALPHA GL_ZERO GL_ONE GL_ONE_MINUS_CONSTANT_COLOR",
            "glBlendFuncSeparate 0x1234 GL_ONE GL_ONE GL_ONE",
            "glBlendFuncSeparate GL_ONE 0x1234 GL_ONE GL_ONE",
            "glBlendFuncSeparate GL_ONE GL_ONE 0x1234 GL_ONE",
            "glBlendFuncSeparate GL_ONE GL_ONE GL_ONE 0x1234",
        ],
    );
    for q in [
        "GL_BLEND_SRC",
        "GL_BLEND_DST",
        "GL_BLEND_SRC_RGB",
        "GL_BLEND_DST_RGB",
        "GL_BLEND_SRC_ALPHA",
        "GL_BLEND_DST_ALPHA",
    ] {
        b.l(format!("glGetIntegerv {q}"));
    }
    each(
        &mut b,
        &[
            "glBlendEquation GL_FUNC_SUBTRACT",
            "glBlendEquation GL_FUNC_REVERSE_SUBTRACT",
            "glBlendEquation GL_MIN",
            "glBlendEquation GL_MAX",
            "glBlendEquation GL_LOGIC_OP",
            "glBlendEquation GL_ONE",
            "glBlendEquation GL_FUNC_ADD",
        ],
    );
    b.l("glGetIntegerv GL_BLEND_EQUATION");
    b.l("glBlendColor 0.25 -1 3 0.5").get_error();
    b.l("glGetFloatv GL_BLEND_COLOR")
        .l("glGetDoublev GL_BLEND_COLOR")
        .l("glGetBooleanv GL_BLEND_COLOR");
    out.push(b.finish());

    let mut b = case(
        "errors/logic-op",
        "glLogicOp: the sixteen opcodes, GL_INVALID_ENUM for others; GL_COLOR_LOGIC_OP and GL_INDEX_LOGIC_OP enables",
    );
    each(
        &mut b,
        &[
            "glLogicOp GL_NAND",
            "glLogicOp 0x1510",
            "glLogicOp GL_ONE",
            "glLogicOp 0x14FF",
        ],
    );
    b.l("glGetIntegerv GL_LOGIC_OP_MODE");
    b.l("glEnable GL_COLOR_LOGIC_OP")
        .l("glEnable GL_INDEX_LOGIC_OP")
        .get_error();
    b.l("glIsEnabled GL_COLOR_LOGIC_OP")
        .l("glIsEnabled GL_INDEX_LOGIC_OP")
        .l("glGetBooleanv GL_COLOR_LOGIC_OP");
    out.push(b.finish());

    let mut b = case(
        "errors/attrib-stack",
        "glPushAttrib/glPopAttrib: GL_STACK_OVERFLOW past 16, GL_STACK_UNDERFLOW on an empty stack; unknown bits are kept",
    );
    b.l("glPopAttrib").get_error();
    b.l("glPushAttrib 0x80000000")
        .get_error()
        .l("glGetIntegerv GL_ATTRIB_STACK_DEPTH")
        .l("glPopAttrib")
        .get_error();
    for _ in 0..16 {
        b.l("glPushAttrib GL_CURRENT_BIT");
    }
    b.get_error()
        .l("glPushAttrib GL_CURRENT_BIT")
        .get_error()
        .l("glGetIntegerv GL_ATTRIB_STACK_DEPTH");
    b.l("glGetIntegerv GL_MAX_ATTRIB_STACK_DEPTH");
    out.push(b.finish());

    let mut b = case(
        "errors/draw-read-buffer",
        "glDrawBuffer and glReadBuffer on a single-buffered window: front, back, left and both name its buffer; right, \
         auxiliary and framebuffer-object buffers are GL_INVALID_OPERATION, other values GL_INVALID_ENUM",
    );
    for f in ["glDrawBuffer", "glReadBuffer"] {
        for m in [
            "GL_FRONT",
            "GL_BACK",
            "GL_LEFT",
            "GL_FRONT_LEFT",
            "GL_BACK_LEFT",
            "GL_FRONT_AND_BACK",
            "GL_NONE",
            "GL_RIGHT",
            "GL_FRONT_RIGHT",
            "GL_BACK_RIGHT",
            "GL_AUX0",
            "GL_AUX3",
            "0x8CE0",
            "0x8CFF",
            "0x8D00",
            "GL_TRIANGLES",
            "GL_LINE",
        ] {
            b.l(format!("{f} {m}")).get_error();
        }
    }
    b.l("glDrawBuffer GL_BACK_LEFT")
        .l("glGetIntegerv GL_DRAW_BUFFER");
    b.l("glReadBuffer GL_FRONT_AND_BACK")
        .l("glGetIntegerv GL_READ_BUFFER");
    b.l("glReadBuffer GL_NONE")
        .l("glReadPixels 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE")
        .get_error();
    b.l("glReadBuffer GL_FRONT").l("glDrawBuffer GL_FRONT");
    out.push(b.finish());

    let mut b = case(
        "errors/pixel-store",
        "glPixelStorei/glPixelStoref: GL_INVALID_VALUE for a negative count or an alignment other than 1, 2, 4, 8; \
         GL_INVALID_ENUM for an unknown name; glPixelStoref rounds",
    );
    each(
        &mut b,
        &[
            "glPixelStorei GL_PACK_ALIGNMENT 3",
            "glPixelStorei GL_UNPACK_ALIGNMENT 16",
            "glPixelStorei GL_PACK_ALIGNMENT 8",
            "glPixelStorei GL_PACK_ROW_LENGTH -1",
            "glPixelStorei GL_UNPACK_SKIP_ROWS -5",
            "glPixelStorei GL_PACK_SKIP_IMAGES -1",
            "glPixelStorei GL_UNPACK_IMAGE_HEIGHT 7",
            "glPixelStorei GL_PACK_SWAP_BYTES 9",
            "glPixelStorei GL_TRIANGLES 1",
            "glPixelStorei 0x0D06 1",
            "glPixelStoref GL_PACK_ROW_LENGTH 2.5",
            "glPixelStoref GL_UNPACK_ROW_LENGTH -0.4",
            "glPixelStoref GL_UNPACK_ALIGNMENT 1.6",
            "glPixelStoref GL_PACK_SKIP_PIXELS nan",
        ],
    );
    for p in [
        "GL_PACK_SWAP_BYTES",
        "GL_PACK_LSB_FIRST",
        "GL_PACK_ROW_LENGTH",
        "GL_PACK_SKIP_ROWS",
        "GL_PACK_SKIP_PIXELS",
        "GL_PACK_ALIGNMENT",
        "GL_PACK_SKIP_IMAGES",
        "GL_PACK_IMAGE_HEIGHT",
        "GL_UNPACK_SWAP_BYTES",
        "GL_UNPACK_LSB_FIRST",
        "GL_UNPACK_ROW_LENGTH",
        "GL_UNPACK_SKIP_ROWS",
        "GL_UNPACK_SKIP_PIXELS",
        "GL_UNPACK_ALIGNMENT",
        "GL_UNPACK_SKIP_IMAGES",
        "GL_UNPACK_IMAGE_HEIGHT",
    ] {
        b.l(format!("glGetIntegerv {p}"));
    }
    b.l("glGetBooleanv GL_PACK_SWAP_BYTES");
    out.push(b.finish());

    let mut b = case(
        "errors/get-string",
        "glGetString of an invalid name is NULL and GL_INVALID_ENUM; between glBegin and glEnd NULL and GL_INVALID_OPERATION",
    );
    b.l("glGetString GL_VENDOR")
        .l("glGetString 0")
        .get_error()
        .l("glGetString GL_TRIANGLES")
        .get_error();
    b.l("glBegin GL_POINTS")
        .l("glGetString GL_RENDERER")
        .l("glEnd")
        .get_error();
    out.push(b.finish());

    let mut b = case(
        "errors/rect-edge-flag-hint",
        "glRect between Begin and End is an error; glEdgeFlag sets GL_EDGE_FLAG; glHint of every target, \
         GL_INVALID_ENUM for a bad target or mode",
    );
    b.l("glGetBooleanv GL_EDGE_FLAG")
        .l("glEdgeFlag GL_FALSE")
        .l("glGetBooleanv GL_EDGE_FLAG");
    b.l("glEdgeFlagv {GL_TRUE}").l("glGetIntegerv GL_EDGE_FLAG");
    b.l("glColor3f 1 0 0").l("glRects 2 2 6 6").get_error();
    b.l("glBegin GL_QUADS")
        .l("glRectd 8 8 12 12")
        .l("glEnd")
        .get_error();
    each(
        &mut b,
        &[
            "glHint GL_GENERATE_MIPMAP_HINT GL_NICEST",
            "glHint GL_TEXTURE_COMPRESSION_HINT GL_FASTEST",
            "glHint GL_POLYGON_SMOOTH_HINT GL_DONT_CARE",
            "glHint GL_TRIANGLES GL_NICEST",
            "glHint GL_FOG_HINT GL_TRIANGLES",
        ],
    );
    for t in [
        "GL_GENERATE_MIPMAP_HINT",
        "GL_TEXTURE_COMPRESSION_HINT",
        "GL_POLYGON_SMOOTH_HINT",
        "GL_POINT_SMOOTH_HINT",
    ] {
        b.l(format!("glGetIntegerv {t}"));
    }
    out.push(b.finish());

    let mut b = case(
        "queries/classic-defaults",
        "the initial values of the classic state: stipple, alpha test, blending, logic op, pixel store, edge flag, hints, smoothing, multisample",
    );
    for q in [
        "glGetIntegerv GL_LINE_STIPPLE_PATTERN",
        "glGetIntegerv GL_LINE_STIPPLE_REPEAT",
        "glGetBooleanv GL_LINE_STIPPLE",
        "glGetBooleanv GL_POLYGON_STIPPLE",
        "glGetBooleanv GL_LINE_SMOOTH",
        "glGetBooleanv GL_POINT_SMOOTH",
        "glGetBooleanv GL_ALPHA_TEST",
        "glGetIntegerv GL_ALPHA_TEST_FUNC",
        "glGetFloatv GL_ALPHA_TEST_REF",
        "glGetIntegerv GL_BLEND_EQUATION",
        "glGetFloatv GL_BLEND_COLOR",
        "glGetIntegerv GL_BLEND_SRC_RGB",
        "glGetIntegerv GL_BLEND_DST_ALPHA",
        "glGetIntegerv GL_LOGIC_OP_MODE",
        "glGetBooleanv GL_COLOR_LOGIC_OP",
        "glGetBooleanv GL_INDEX_LOGIC_OP",
        "glGetBooleanv GL_EDGE_FLAG",
        "glGetIntegerv GL_PACK_ALIGNMENT",
        "glGetIntegerv GL_UNPACK_ALIGNMENT",
        "glGetBooleanv GL_UNPACK_LSB_FIRST",
        "glGetIntegerv GL_ATTRIB_STACK_DEPTH",
        "glGetIntegerv GL_PERSPECTIVE_CORRECTION_HINT",
        "glGetIntegerv GL_GENERATE_MIPMAP_HINT",
        "glGetBooleanv GL_MULTISAMPLE",
        "glGetBooleanv GL_SAMPLE_ALPHA_TO_COVERAGE",
        "glGetBooleanv GL_SAMPLE_ALPHA_TO_ONE",
        "glGetBooleanv GL_SAMPLE_COVERAGE",
        "glGetDoublev GL_LINE_WIDTH_GRANULARITY",
        "glGetIntegerv GL_SAMPLES",
        "glGetIntegerv GL_INDEX_BITS",
        "glGetIntegerv GL_ACCUM_GREEN_BITS",
        "glGetIntegerv GL_ACCUM_BLUE_BITS",
        "glGetIntegerv GL_ACCUM_ALPHA_BITS",
        "glGetBooleanv GL_INDEX_MODE",
    ] {
        b.l(q);
    }
    b.l("glDisable GL_MULTISAMPLE")
        .l("glEnable GL_SAMPLE_COVERAGE")
        .l("glEnable GL_SAMPLE_ALPHA_TO_ONE");
    b.l("glEnable GL_SAMPLE_ALPHA_TO_COVERAGE").get_error();
    b.l("glIsEnabled GL_MULTISAMPLE")
        .l("glIsEnabled GL_SAMPLE_COVERAGE");
    out.push(b.finish());
    out
}
