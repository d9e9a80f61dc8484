//! GL 1.x enumerants used by minigl, with their `GL_` names.
//!
//! One table drives both the constants and the name lookup that the call-stream
//! parser and writer use, so a name and its value cannot drift apart.

use super::types::GLenum;

macro_rules! gl_enums {
    ($($name:ident = $value:expr),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`")]
            pub const $name: GLenum = $value;
        )*
        /// Every named enumerant, as (`GL_` name, value).
        pub const ENUM_NAMES: &[(&str, GLenum)] = &[$((stringify!($name), $value)),*];
    };
}

gl_enums! {
    // Booleans and "none".
    GL_FALSE = 0,
    GL_TRUE = 1,
    GL_NONE = 0,
    // Errors (glGetError).
    GL_NO_ERROR = 0,
    GL_INVALID_ENUM = 0x0500,
    GL_INVALID_VALUE = 0x0501,
    GL_INVALID_OPERATION = 0x0502,
    GL_STACK_OVERFLOW = 0x0503,
    GL_STACK_UNDERFLOW = 0x0504,
    GL_OUT_OF_MEMORY = 0x0505,
    // Primitives (glBegin).
    GL_POINTS = 0x0000,
    GL_LINES = 0x0001,
    GL_LINE_LOOP = 0x0002,
    GL_LINE_STRIP = 0x0003,
    GL_TRIANGLES = 0x0004,
    GL_TRIANGLE_STRIP = 0x0005,
    GL_TRIANGLE_FAN = 0x0006,
    GL_QUADS = 0x0007,
    GL_QUAD_STRIP = 0x0008,
    GL_POLYGON = 0x0009,
    // Buffer bits (glClear).
    GL_DEPTH_BUFFER_BIT = 0x0000_0100,
    GL_STENCIL_BUFFER_BIT = 0x0000_0400,
    GL_COLOR_BUFFER_BIT = 0x0000_4000,
    GL_ACCUM_BUFFER_BIT = 0x0000_0200,
    // Depth and comparison functions.
    GL_NEVER = 0x0200,
    GL_LESS = 0x0201,
    GL_EQUAL = 0x0202,
    GL_LEQUAL = 0x0203,
    GL_GREATER = 0x0204,
    GL_NOTEQUAL = 0x0205,
    GL_GEQUAL = 0x0206,
    GL_ALWAYS = 0x0207,
    // Blend factors (GL 1.1).
    GL_ZERO = 0,
    GL_ONE = 1,
    GL_SRC_COLOR = 0x0300,
    GL_ONE_MINUS_SRC_COLOR = 0x0301,
    GL_SRC_ALPHA = 0x0302,
    GL_ONE_MINUS_SRC_ALPHA = 0x0303,
    GL_DST_ALPHA = 0x0304,
    GL_ONE_MINUS_DST_ALPHA = 0x0305,
    GL_DST_COLOR = 0x0306,
    GL_ONE_MINUS_DST_COLOR = 0x0307,
    GL_SRC_ALPHA_SATURATE = 0x0308,
    // Faces and winding.
    GL_FRONT = 0x0404,
    GL_BACK = 0x0405,
    GL_FRONT_AND_BACK = 0x0408,
    GL_CW = 0x0900,
    GL_CCW = 0x0901,
    // Polygon modes.
    GL_POINT = 0x1B00,
    GL_LINE = 0x1B01,
    GL_FILL = 0x1B02,
    // Shade models.
    GL_FLAT = 0x1D00,
    GL_SMOOTH = 0x1D01,
    // minigl extension (GL_WIN_phong_shading): per-fragment lighting.
    GL_PHONG_WIN = 0x80EA,
    GL_PHONG_HINT_WIN = 0x80EB,
    // minigl extension: the lecture's reflection-vector specular term (glLightModeli).
    GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL = 0x6C00,
    GL_HALF_VECTOR_MINIGL = 0x6C01,
    GL_REFLECTION_VECTOR_MINIGL = 0x6C02,
    // Matrix modes.
    GL_MODELVIEW = 0x1700,
    GL_PROJECTION = 0x1701,
    GL_TEXTURE = 0x1702,
    GL_COLOR = 0x1800,
    // Capabilities (glEnable) that minigl models.
    GL_CULL_FACE = 0x0B44,
    GL_LIGHTING = 0x0B50,
    GL_COLOR_MATERIAL = 0x0B57,
    GL_DEPTH_TEST = 0x0B71,
    GL_NORMALIZE = 0x0BA1,
    GL_BLEND = 0x0BE2,
    GL_SCISSOR_TEST = 0x0C11,
    GL_POLYGON_OFFSET_POINT = 0x2A01,
    GL_POLYGON_OFFSET_LINE = 0x2A02,
    GL_POLYGON_OFFSET_FILL = 0x8037,
    GL_RESCALE_NORMAL = 0x803A,
    GL_CLIP_PLANE0 = 0x3000,
    GL_CLIP_PLANE1 = 0x3001,
    GL_CLIP_PLANE2 = 0x3002,
    GL_CLIP_PLANE3 = 0x3003,
    GL_CLIP_PLANE4 = 0x3004,
    GL_CLIP_PLANE5 = 0x3005,
    GL_LIGHT0 = 0x4000,
    GL_LIGHT1 = 0x4001,
    GL_LIGHT2 = 0x4002,
    GL_LIGHT3 = 0x4003,
    GL_LIGHT4 = 0x4004,
    GL_LIGHT5 = 0x4005,
    GL_LIGHT6 = 0x4006,
    GL_LIGHT7 = 0x4007,
    GL_DITHER = 0x0BD0,
    // Capabilities GL 1.x has that minigl does not model.
    GL_POINT_SMOOTH = 0x0B10,
    GL_LINE_SMOOTH = 0x0B20,
    GL_LINE_STIPPLE = 0x0B24,
    GL_POLYGON_SMOOTH = 0x0B41,
    GL_POLYGON_STIPPLE = 0x0B42,
    GL_FOG = 0x0B60,
    GL_STENCIL_TEST = 0x0B90,
    GL_ALPHA_TEST = 0x0BC0,
    GL_LOGIC_OP = 0x0BF1,
    GL_COLOR_LOGIC_OP = 0x0BF2,
    GL_TEXTURE_1D = 0x0DE0,
    GL_TEXTURE_2D = 0x0DE1,
    GL_AUTO_NORMAL = 0x0D80,
    // Lights and materials.
    GL_AMBIENT = 0x1200,
    GL_DIFFUSE = 0x1201,
    GL_SPECULAR = 0x1202,
    GL_POSITION = 0x1203,
    GL_SPOT_DIRECTION = 0x1204,
    GL_SPOT_EXPONENT = 0x1205,
    GL_SPOT_CUTOFF = 0x1206,
    GL_CONSTANT_ATTENUATION = 0x1207,
    GL_LINEAR_ATTENUATION = 0x1208,
    GL_QUADRATIC_ATTENUATION = 0x1209,
    GL_EMISSION = 0x1600,
    GL_SHININESS = 0x1601,
    GL_AMBIENT_AND_DIFFUSE = 0x1602,
    GL_COLOR_INDEXES = 0x1603,
    GL_LIGHT_MODEL_LOCAL_VIEWER = 0x0B51,
    GL_LIGHT_MODEL_TWO_SIDE = 0x0B52,
    GL_LIGHT_MODEL_AMBIENT = 0x0B53,
    GL_LIGHT_MODEL_COLOR_CONTROL = 0x81F8,
    GL_SINGLE_COLOR = 0x81F9,
    GL_SEPARATE_SPECULAR_COLOR = 0x81FA,
    // Hints.
    GL_PERSPECTIVE_CORRECTION_HINT = 0x0C50,
    GL_POINT_SMOOTH_HINT = 0x0C51,
    GL_LINE_SMOOTH_HINT = 0x0C52,
    GL_POLYGON_SMOOTH_HINT = 0x0C53,
    GL_FOG_HINT = 0x0C54,
    GL_DONT_CARE = 0x1100,
    GL_FASTEST = 0x1101,
    GL_NICEST = 0x1102,
    // Pixel formats (glReadPixels).
    GL_RGBA = 0x1908,
    GL_RGB = 0x1907,
    GL_UNSIGNED_BYTE = 0x1401,
    GL_BYTE = 0x1400,
    GL_SHORT = 0x1402,
    GL_UNSIGNED_SHORT = 0x1403,
    GL_INT = 0x1404,
    GL_UNSIGNED_INT = 0x1405,
    GL_FLOAT = 0x1406,
    GL_DOUBLE = 0x140A,
    // Queries (glGet*).
    GL_CURRENT_COLOR = 0x0B00,
    GL_CURRENT_NORMAL = 0x0B02,
    GL_CURRENT_TEXTURE_COORDS = 0x0B03,
    GL_POINT_SIZE = 0x0B11,
    GL_LINE_WIDTH = 0x0B21,
    GL_POLYGON_MODE = 0x0B40,
    GL_CULL_FACE_MODE = 0x0B45,
    GL_FRONT_FACE = 0x0B46,
    GL_SHADE_MODEL = 0x0B54,
    GL_COLOR_MATERIAL_FACE = 0x0B55,
    GL_COLOR_MATERIAL_PARAMETER = 0x0B56,
    GL_DEPTH_RANGE = 0x0B70,
    GL_DEPTH_WRITEMASK = 0x0B72,
    GL_DEPTH_CLEAR_VALUE = 0x0B73,
    GL_DEPTH_FUNC = 0x0B74,
    GL_MATRIX_MODE = 0x0BA0,
    GL_VIEWPORT = 0x0BA2,
    GL_MODELVIEW_STACK_DEPTH = 0x0BA3,
    GL_PROJECTION_STACK_DEPTH = 0x0BA4,
    GL_MODELVIEW_MATRIX = 0x0BA6,
    GL_PROJECTION_MATRIX = 0x0BA7,
    GL_BLEND_DST = 0x0BE0,
    GL_BLEND_SRC = 0x0BE1,
    GL_SCISSOR_BOX = 0x0C10,
    GL_COLOR_CLEAR_VALUE = 0x0C22,
    GL_COLOR_WRITEMASK = 0x0C23,
    GL_MAX_LIGHTS = 0x0D31,
    GL_MAX_CLIP_PLANES = 0x0D32,
    GL_MAX_MODELVIEW_STACK_DEPTH = 0x0D36,
    GL_MAX_PROJECTION_STACK_DEPTH = 0x0D38,
    GL_MAX_VIEWPORT_DIMS = 0x0D3A,
    GL_SUBPIXEL_BITS = 0x0D50,
    GL_RED_BITS = 0x0D52,
    GL_GREEN_BITS = 0x0D53,
    GL_BLUE_BITS = 0x0D54,
    GL_ALPHA_BITS = 0x0D55,
    GL_DEPTH_BITS = 0x0D56,
    GL_POLYGON_OFFSET_UNITS = 0x2A00,
    GL_POLYGON_OFFSET_FACTOR = 0x8038,
    GL_POINT_SIZE_RANGE = 0x0B12,
    GL_LINE_WIDTH_RANGE = 0x0B22,
}

/// The `GL_` name of `value` in a context where `candidates` are the meaningful
/// names (several names share a value, e.g. `GL_ZERO`/`GL_POINTS`/`GL_FALSE`).
pub fn enum_name(value: GLenum) -> Option<&'static str> {
    ENUM_NAMES
        .iter()
        .find(|(_, v)| *v == value)
        .map(|(n, _)| *n)
}

/// The value of a `GL_` name.
pub fn enum_value(name: &str) -> Option<GLenum> {
    ENUM_NAMES.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
}
