//! All GL state minigl models, with GL's initial values (GL 1.5 chapter 6, Tables 6.5-6.31).

use crate::gl::*;
use crate::math::Mat4;
use crate::matrix::Matrix;

/// Depth of the modelview and projection stacks (`GL_MAX_*_STACK_DEPTH`, Mesa's 32).
pub const MAX_STACK_DEPTH: usize = 32;
/// Number of lights (`GL_MAX_LIGHTS`).
pub const MAX_LIGHTS: usize = 8;
/// Number of user clip planes (`GL_MAX_CLIP_PLANES`): 8, as Mesa (GL 1.x requires at least 6;
/// planes 6 and 7 are `GL_CLIP_PLANE0 + 6` and `+ 7`).
pub const MAX_CLIP_PLANES: usize = 8;

/// One light source (GL 1.5 section 2.14.1, Table 2.10); positions and directions in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightState {
    /// `GL_LIGHTi` enabled.
    pub enabled: bool,
    /// `GL_AMBIENT`.
    pub ambient: [f32; 4],
    /// `GL_DIFFUSE`.
    pub diffuse: [f32; 4],
    /// `GL_SPECULAR`.
    pub specular: [f32; 4],
    /// `GL_POSITION`, transformed by the modelview matrix when it was set.
    pub position: [f32; 4],
    /// `GL_SPOT_DIRECTION`, transformed by the upper 3×3 of the modelview matrix.
    pub spot_direction: [f32; 3],
    /// `GL_SPOT_EXPONENT`, [0, 128].
    pub spot_exponent: f32,
    /// `GL_SPOT_CUTOFF`, [0, 90] or 180.
    pub spot_cutoff: f32,
    /// `GL_CONSTANT_ATTENUATION`, `GL_LINEAR_ATTENUATION`, `GL_QUADRATIC_ATTENUATION`.
    pub attenuation: [f32; 3],
}

impl LightState {
    fn initial(index: usize) -> LightState {
        let on = if index == 0 { 1.0 } else { 0.0 };
        LightState {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [on, on, on, 1.0],
            specular: [on, on, on, 1.0],
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// Material parameters of one face (GL 1.5 Table 2.8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialState {
    /// `GL_AMBIENT`.
    pub ambient: [f32; 4],
    /// `GL_DIFFUSE`.
    pub diffuse: [f32; 4],
    /// `GL_SPECULAR`.
    pub specular: [f32; 4],
    /// `GL_EMISSION`.
    pub emission: [f32; 4],
    /// `GL_SHININESS`, [0, 128].
    pub shininess: f32,
}

impl Default for MaterialState {
    fn default() -> Self {
        MaterialState {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// Which specular vector the lighting equation uses: GL's half vector (Blinn), or the
/// lecture's mirror vector `R = 2(N·L)N - L` (minigl extension, see [`GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpecularVector {
    /// `(N·H)^n`, GL 1.5 equation 2.5.
    Half,
    /// `(R·V)^n`, the lecture's Phong model.
    Reflection,
}

/// Lighting state (GL 1.5 section 2.14).
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    /// `GL_LIGHTING` enabled.
    pub enabled: bool,
    /// The eight lights.
    pub lights: [LightState; MAX_LIGHTS],
    /// Front (0) and back (1) materials.
    pub material: [MaterialState; 2],
    /// `GL_LIGHT_MODEL_AMBIENT`.
    pub model_ambient: [f32; 4],
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`.
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL` is `GL_SEPARATE_SPECULAR_COLOR`.
    pub separate_specular: bool,
    /// minigl extension: the specular vector.
    pub specular_vector: SpecularVector,
    /// `GL_COLOR_MATERIAL` enabled.
    pub color_material: bool,
    /// `glColorMaterial` face.
    pub color_material_face: GLenum,
    /// `glColorMaterial` mode.
    pub color_material_mode: GLenum,
    /// `GL_NORMALIZE` enabled.
    pub normalize: bool,
    /// `GL_RESCALE_NORMAL` enabled.
    pub rescale_normal: bool,
}

/// Depth of the attribute stack (`GL_MAX_ATTRIB_STACK_DEPTH`, Mesa's 16, GL's minimum).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// The targets of `glHint` (GL 1.5 Table 5.7), in the order of [`State::hints`].
pub const HINT_TARGETS: [GLenum; 7] = [
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT,
    GL_POLYGON_SMOOTH_HINT,
    GL_FOG_HINT,
    GL_GENERATE_MIPMAP_HINT,
    GL_TEXTURE_COMPRESSION_HINT,
];

/// Line and polygon stipple (GL 1.5 sections 3.4.2 and 3.5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StippleState {
    /// `GL_LINE_STIPPLE` enabled.
    pub line_enabled: bool,
    /// `GL_LINE_STIPPLE_REPEAT`, 1..=256.
    pub line_factor: i32,
    /// `GL_LINE_STIPPLE_PATTERN`.
    pub line_pattern: u16,
    /// `GL_POLYGON_STIPPLE` enabled.
    pub polygon_enabled: bool,
    /// The 32×32 polygon stipple, row 0 the bottom row of each 32×32 window tile; bit
    /// `x` of a row is window column `x mod 32`.
    pub polygon: [u32; 32],
}

/// Pixel storage modes of one direction, packing or unpacking (GL 1.5 Table 3.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// `*_SWAP_BYTES`.
    pub swap_bytes: bool,
    /// `*_LSB_FIRST`.
    pub lsb_first: bool,
    /// `*_ROW_LENGTH` (0: the image's width).
    pub row_length: i32,
    /// `*_SKIP_ROWS`.
    pub skip_rows: i32,
    /// `*_SKIP_PIXELS`.
    pub skip_pixels: i32,
    /// `*_ALIGNMENT`: 1, 2, 4 or 8.
    pub alignment: i32,
    /// `*_IMAGE_HEIGHT` (3D images, GL 1.2).
    pub image_height: i32,
    /// `*_SKIP_IMAGES` (3D images, GL 1.2).
    pub skip_images: i32,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
        }
    }
}

/// Blending, alpha test and logic op (GL 1.5 sections 4.1.4, 4.1.7, 4.1.10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorOpState {
    /// `GL_ALPHA_TEST` enabled.
    pub alpha_test: bool,
    /// `GL_ALPHA_TEST_FUNC`.
    pub alpha_func: GLenum,
    /// `GL_ALPHA_TEST_REF` as given (it is clamped to [0, 1] when used and read).
    pub alpha_ref: f32,
    /// `GL_BLEND` enabled.
    pub blend: bool,
    /// `GL_BLEND_SRC_RGB`, `GL_BLEND_DST_RGB`, `GL_BLEND_SRC_ALPHA`, `GL_BLEND_DST_ALPHA`.
    pub blend_func: [GLenum; 4],
    /// `GL_BLEND_EQUATION`.
    pub blend_equation: GLenum,
    /// `GL_BLEND_COLOR` as given (clamped when used and read).
    pub blend_color: [f32; 4],
    /// `GL_COLOR_LOGIC_OP` enabled.
    pub logic_op_enabled: bool,
    /// `GL_INDEX_LOGIC_OP` enabled (colour-index mode only: it changes no pixel here).
    pub index_logic_op: bool,
    /// `GL_LOGIC_OP_MODE`.
    pub logic_op: GLenum,
}

/// The whole modelled GL state.
#[derive(Clone, Debug)]
pub struct State {
    /// `GL_MATRIX_MODE`.
    pub matrix_mode: GLenum,
    /// Modelview stack, top last.
    pub modelview: Vec<Matrix>,
    /// Projection stack, top last.
    pub projection: Vec<Matrix>,
    /// `GL_VIEWPORT` x, y, width, height.
    pub viewport: [i32; 4],
    /// `GL_DEPTH_RANGE` near, far (clamped to [0, 1]).
    pub depth_range: [f64; 2],
    /// `GL_CURRENT_COLOR`.
    pub color: [f32; 4],
    /// `GL_CURRENT_NORMAL`.
    pub normal: [f32; 3],
    /// `GL_CURRENT_TEXTURE_COORDS` (GL 1.5 section 2.7): kept as state only, since
    /// texturing is outside the modelled subset.
    pub tex_coord: [f32; 4],
    /// Current edge flag (`glEdgeFlag`, GL 1.5 section 2.6.2).
    pub edge_flag: bool,
    /// Lights, materials, light model.
    pub lighting: LightingState,
    /// `GL_SHADE_MODEL`: `GL_FLAT`, `GL_SMOOTH` or `GL_PHONG_WIN`.
    pub shade_model: GLenum,
    /// `GL_POINT_SIZE`.
    pub point_size: f32,
    /// `GL_LINE_WIDTH`.
    pub line_width: f32,
    /// `GL_CULL_FACE` enabled.
    pub cull_enabled: bool,
    /// `GL_CULL_FACE_MODE`.
    pub cull_mode: GLenum,
    /// `GL_FRONT_FACE`.
    pub front_face: GLenum,
    /// `GL_POLYGON_MODE` for front and back faces.
    pub polygon_mode: [GLenum; 2],
    /// `glPolygonOffset` factor and units.
    pub polygon_offset: [f32; 2],
    /// `GL_POLYGON_OFFSET_POINT`, `_LINE`, `_FILL` enabled.
    pub offset_enabled: [bool; 3],
    /// `glHint` modes, for the targets of [`HINT_TARGETS`] in order.
    pub hints: [GLenum; HINT_TARGETS.len()],
    /// `GL_POINT_SMOOTH` enabled.
    pub point_smooth: bool,
    /// `GL_LINE_SMOOTH` enabled.
    pub line_smooth: bool,
    /// Line and polygon stipple.
    pub stipple: StippleState,
    /// `GL_SCISSOR_TEST` enabled.
    pub scissor_enabled: bool,
    /// `GL_SCISSOR_BOX`.
    pub scissor: [i32; 4],
    /// `GL_DEPTH_TEST` enabled.
    pub depth_test: bool,
    /// `GL_DEPTH_FUNC`.
    pub depth_func: GLenum,
    /// `GL_DEPTH_WRITEMASK`.
    pub depth_mask: bool,
    /// Alpha test, blending and logic op.
    pub color_ops: ColorOpState,
    /// `GL_COLOR_WRITEMASK`.
    pub color_mask: [bool; 4],
    /// `GL_COLOR_CLEAR_VALUE` (clamped).
    pub clear_color: [f32; 4],
    /// `GL_DEPTH_CLEAR_VALUE` (clamped).
    pub clear_depth: f64,
    /// User clip planes in eye coordinates.
    pub clip_planes: [[f64; 4]; MAX_CLIP_PLANES],
    /// `GL_CLIP_PLANEi` enabled.
    pub clip_enabled: [bool; MAX_CLIP_PLANES],
    /// `GL_DITHER` (enabled initially; dithering does nothing at 8 bits a channel).
    pub dither: bool,
    /// `GL_POLYGON_SMOOTH` (stored; it changes no pixel, as on Mesa).
    pub polygon_smooth: bool,
    /// `GL_MULTISAMPLE`, `GL_SAMPLE_ALPHA_TO_COVERAGE`, `GL_SAMPLE_ALPHA_TO_ONE`,
    /// `GL_SAMPLE_COVERAGE` (stored: the framebuffer has no multisample buffer).
    pub multisample: [bool; 4],
    /// `GL_DRAW_BUFFER`.
    pub draw_buffer: GLenum,
    /// `GL_READ_BUFFER`.
    pub read_buffer: GLenum,
    /// `GL_PACK_*` (client state: `glReadPixels`, `glGetPolygonStipple`).
    pub pack: PixelStore,
    /// `GL_UNPACK_*` (client state: `glPolygonStipple`).
    pub unpack: PixelStore,
}

impl State {
    /// GL's initial state for a window of `width` × `height`.
    pub fn new(width: u32, height: u32) -> State {
        State {
            matrix_mode: GL_MODELVIEW,
            modelview: vec![Matrix::IDENTITY],
            projection: vec![Matrix::IDENTITY],
            viewport: [0, 0, width as i32, height as i32],
            depth_range: [0.0, 1.0],
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            tex_coord: [0.0, 0.0, 0.0, 1.0],
            edge_flag: true,
            lighting: LightingState {
                enabled: false,
                lights: std::array::from_fn(LightState::initial),
                material: [MaterialState::default(); 2],
                model_ambient: [0.2, 0.2, 0.2, 1.0],
                local_viewer: false,
                two_side: false,
                separate_specular: false,
                specular_vector: SpecularVector::Half,
                color_material: false,
                color_material_face: GL_FRONT_AND_BACK,
                color_material_mode: GL_AMBIENT_AND_DIFFUSE,
                normalize: false,
                rescale_normal: false,
            },
            shade_model: GL_SMOOTH,
            point_size: 1.0,
            line_width: 1.0,
            cull_enabled: false,
            cull_mode: GL_BACK,
            front_face: GL_CCW,
            polygon_mode: [GL_FILL, GL_FILL],
            polygon_offset: [0.0, 0.0],
            offset_enabled: [false; 3],
            hints: [GL_DONT_CARE; HINT_TARGETS.len()],
            point_smooth: false,
            line_smooth: false,
            stipple: StippleState {
                line_enabled: false,
                line_factor: 1,
                line_pattern: 0xFFFF,
                polygon_enabled: false,
                polygon: [u32::MAX; 32],
            },
            scissor_enabled: false,
            scissor: [0, 0, width as i32, height as i32],
            depth_test: false,
            depth_func: GL_LESS,
            depth_mask: true,
            color_ops: ColorOpState {
                alpha_test: false,
                alpha_func: GL_ALWAYS,
                alpha_ref: 0.0,
                blend: false,
                blend_func: [GL_ONE, GL_ZERO, GL_ONE, GL_ZERO],
                blend_equation: GL_FUNC_ADD,
                blend_color: [0.0; 4],
                logic_op_enabled: false,
                index_logic_op: false,
                logic_op: GL_COPY,
            },
            color_mask: [true; 4],
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
            clip_enabled: [false; MAX_CLIP_PLANES],
            dither: true,
            polygon_smooth: false,
            // A single-buffered offscreen framebuffer, as OSMesa's: front is the buffer.
            multisample: [true, false, false, false],
            draw_buffer: GL_FRONT,
            read_buffer: GL_FRONT,
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
        }
    }

    /// The top of the modelview stack.
    pub fn modelview(&self) -> &Mat4 {
        self.modelview_matrix().get()
    }

    /// The top of the modelview stack with what is known about it.
    pub fn modelview_matrix(&self) -> &Matrix {
        self.modelview.last().expect("stack never empty")
    }

    /// The top of the projection stack.
    pub fn projection(&self) -> &Mat4 {
        self.projection_matrix().get()
    }

    /// The top of the projection stack with what is known about it.
    pub fn projection_matrix(&self) -> &Matrix {
        self.projection.last().expect("stack never empty")
    }

    /// Brings the kinds and inverses of the matrices a draw reads up to date, as Mesa's
    /// state validation does: the modelview always, the projection when a clip plane is
    /// enabled (its inverse takes the planes to clip coordinates).
    pub fn analyse_matrices(&mut self) {
        self.modelview
            .last_mut()
            .expect("stack never empty")
            .analyse();
        if self.clip_enabled.iter().any(|e| *e) {
            self.projection
                .last_mut()
                .expect("stack never empty")
                .analyse();
        }
    }
}
