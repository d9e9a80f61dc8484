//! `glGet*v` (GL 1.5 section 6.1.2, Tables 6.5-6.31): the value of every state variable
//! minigl models, and minigl's own implementation limits. A GL 1.x state variable that
//! minigl does not model (the registry's `GetPName` names, e.g. `GL_MAX_TEXTURE_SIZE`)
//! is refused as outside the modelled subset; any other name is `GL_INVALID_ENUM`.

use super::context::Context;
use super::query::GetValue;
use super::resolve::{MAX_SIZE, MIN_SIZE};
use super::state::{
    PixelStore, HINT_TARGETS, MAX_ATTRIB_STACK_DEPTH, MAX_CLIP_PLANES, MAX_LIGHTS, MAX_STACK_DEPTH,
};
use crate::framebuffer::MAX_VIEWPORT_DIM;
use crate::gl::*;
use crate::pipeline::setup::SUBPIXEL_BITS;
use std::cell::RefCell;

/// Width and size steps of lines and points (`GL_LINE_WIDTH_GRANULARITY`,
/// `GL_POINT_SIZE_GRANULARITY`), as llvmpipe's, whose rasterization minigl reproduces.
pub const SIZE_GRANULARITY: f64 = 0.1;

fn floats(v: &[f32]) -> Vec<f64> {
    v.iter().map(|&f| f64::from(f)).collect()
}

fn clamp01(v: f32) -> f64 {
    f64::from(if v >= 0.0 { v.min(1.0) } else { 0.0 })
}

/// The value of a pixel-store name of `store` (pack or unpack, by the unpack name).
fn pixel_store(store: &PixelStore, unpack_name: GLenum) -> GetValue {
    let i = |v: i32| GetValue::Int(vec![i64::from(v)]);
    match unpack_name {
        GL_UNPACK_SWAP_BYTES => GetValue::Bool(vec![store.swap_bytes]),
        GL_UNPACK_LSB_FIRST => GetValue::Bool(vec![store.lsb_first]),
        GL_UNPACK_ROW_LENGTH => i(store.row_length),
        GL_UNPACK_SKIP_ROWS => i(store.skip_rows),
        GL_UNPACK_SKIP_PIXELS => i(store.skip_pixels),
        GL_UNPACK_ALIGNMENT => i(store.alignment),
        GL_UNPACK_SKIP_IMAGES => i(store.skip_images),
        _ => i(store.image_height),
    }
}

/// What `glGet` finds for a name.
pub(crate) enum Found {
    /// A value.
    Value(GetValue),
    /// A GL 1.x state variable minigl does not model.
    Unmodelled,
    /// No state variable.
    Unknown,
}

impl Context {
    /// The value of `glGet*v(pname)` from the current state, with no error raised.
    pub(crate) fn get_value(&mut self, pname: GLenum) -> Found {
        let st = &self.state;
        let e = |v: GLenum| GetValue::Int(vec![i64::from(v)]);
        let i = |v: i64| GetValue::Int(vec![v]);
        let b = |v: bool| GetValue::Bool(vec![v]);
        let f = |v: f64| GetValue::Float(vec![v]);
        let ops = &st.color_ops;
        let v =
            match pname {
                GL_MODELVIEW_MATRIX => GetValue::Float(floats(st.modelview())),
                GL_PROJECTION_MATRIX => GetValue::Float(floats(st.projection())),
                GL_CURRENT_COLOR => GetValue::Normalized(floats(&st.color)),
                GL_CURRENT_NORMAL => GetValue::Normalized(floats(&st.normal)),
                GL_CURRENT_TEXTURE_COORDS => GetValue::Float(floats(&st.tex_coord)),
                GL_EDGE_FLAG => b(st.edge_flag),
                GL_VIEWPORT => GetValue::Int(st.viewport.iter().map(|&v| i64::from(v)).collect()),
                GL_SCISSOR_BOX => GetValue::Int(st.scissor.iter().map(|&v| i64::from(v)).collect()),
                GL_DEPTH_RANGE => GetValue::Normalized(st.depth_range.to_vec()),
                GL_COLOR_CLEAR_VALUE => GetValue::Normalized(floats(&st.clear_color)),
                GL_DEPTH_CLEAR_VALUE => GetValue::Normalized(vec![st.clear_depth]),
                GL_COLOR_WRITEMASK => GetValue::Bool(st.color_mask.to_vec()),
                GL_DEPTH_WRITEMASK => b(st.depth_mask),
                GL_LIGHT_MODEL_AMBIENT => GetValue::Normalized(floats(&st.lighting.model_ambient)),
                GL_LIGHT_MODEL_LOCAL_VIEWER => b(st.lighting.local_viewer),
                GL_LIGHT_MODEL_TWO_SIDE => b(st.lighting.two_side),
                GL_LIGHT_MODEL_COLOR_CONTROL => e(if st.lighting.separate_specular {
                    GL_SEPARATE_SPECULAR_COLOR
                } else {
                    GL_SINGLE_COLOR
                }),
                GL_POLYGON_MODE => {
                    GetValue::Int(st.polygon_mode.iter().map(|&m| i64::from(m)).collect())
                }
                GL_POINT_SIZE => f(f64::from(st.point_size)),
                GL_LINE_WIDTH => f(f64::from(st.line_width)),
                GL_LINE_STIPPLE_PATTERN => i(i64::from(st.stipple.line_pattern)),
                GL_LINE_STIPPLE_REPEAT => i(i64::from(st.stipple.line_factor)),
                GL_POLYGON_OFFSET_FACTOR => f(f64::from(st.polygon_offset[0])),
                GL_POLYGON_OFFSET_UNITS => f(f64::from(st.polygon_offset[1])),
                GL_CULL_FACE_MODE => e(st.cull_mode),
                GL_FRONT_FACE => e(st.front_face),
                GL_SHADE_MODEL => e(st.shade_model),
                GL_COLOR_MATERIAL_FACE => e(st.lighting.color_material_face),
                GL_COLOR_MATERIAL_PARAMETER => e(st.lighting.color_material_mode),
                GL_DEPTH_FUNC => e(st.depth_func),
                GL_MATRIX_MODE => e(st.matrix_mode),
                GL_ALPHA_TEST_FUNC => e(ops.alpha_func),
                GL_ALPHA_TEST_REF => GetValue::Normalized(vec![clamp01(ops.alpha_ref)]),
                GL_BLEND_SRC | GL_BLEND_SRC_RGB => e(ops.blend_func[0]),
                GL_BLEND_DST | GL_BLEND_DST_RGB => e(ops.blend_func[1]),
                GL_BLEND_SRC_ALPHA => e(ops.blend_func[2]),
                GL_BLEND_DST_ALPHA => e(ops.blend_func[3]),
                GL_BLEND_EQUATION => e(ops.blend_equation),
                GL_BLEND_COLOR => GetValue::Normalized(ops.blend_color.map(clamp01).to_vec()),
                GL_LOGIC_OP_MODE => e(ops.logic_op),
                GL_DRAW_BUFFER => e(st.draw_buffer),
                GL_READ_BUFFER => e(st.read_buffer),
                GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT => {
                    pixel_store(&st.pack, pname - GL_PACK_SWAP_BYTES + GL_UNPACK_SWAP_BYTES)
                }
                GL_PACK_SKIP_IMAGES => pixel_store(&st.pack, GL_UNPACK_SKIP_IMAGES),
                GL_PACK_IMAGE_HEIGHT => pixel_store(&st.pack, GL_UNPACK_IMAGE_HEIGHT),
                GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT
                | GL_UNPACK_SKIP_IMAGES
                | GL_UNPACK_IMAGE_HEIGHT => pixel_store(&st.unpack, pname),
                GL_MODELVIEW_STACK_DEPTH => i(st.modelview.len() as i64),
                GL_PROJECTION_STACK_DEPTH => i(st.projection.len() as i64),
                GL_ATTRIB_STACK_DEPTH => i(self.attrib_stack.len() as i64),
                // The framebuffer: RGBA8 and a 24-bit depth buffer (or none), single-buffered, no
                // stencil, accumulation, auxiliary or multisample buffers.
                GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => i(8),
                GL_DEPTH_BITS => i(if self.has_depth { 24 } else { 0 }),
                GL_STENCIL_BITS | GL_INDEX_BITS | GL_AUX_BUFFERS | GL_SAMPLE_BUFFERS
                | GL_SAMPLES => i(0),
                GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS
                | GL_ACCUM_ALPHA_BITS => i(0),
                GL_RGBA_MODE => b(true),
                GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => b(false),
                // minigl's implementation limits.
                GL_MAX_LIGHTS => i(MAX_LIGHTS as i64),
                GL_MAX_CLIP_PLANES => i(MAX_CLIP_PLANES as i64),
                GL_MAX_MODELVIEW_STACK_DEPTH | GL_MAX_PROJECTION_STACK_DEPTH => {
                    i(MAX_STACK_DEPTH as i64)
                }
                GL_MAX_ATTRIB_STACK_DEPTH => i(MAX_ATTRIB_STACK_DEPTH as i64),
                GL_MAX_VIEWPORT_DIMS => GetValue::Int(vec![i64::from(MAX_VIEWPORT_DIM); 2]),
                GL_SUBPIXEL_BITS => i(i64::from(SUBPIXEL_BITS)),
                // Aliased and smooth sizes share the range: both are rasterized up to 255.
                GL_POINT_SIZE_RANGE
                | GL_LINE_WIDTH_RANGE
                | GL_ALIASED_POINT_SIZE_RANGE
                | GL_ALIASED_LINE_WIDTH_RANGE => {
                    GetValue::Float(vec![f64::from(MIN_SIZE), f64::from(MAX_SIZE)])
                }
                GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => f(SIZE_GRANULARITY),
                _ => {
                    if let Some(v) = self
                        .get_client(pname)
                        .or_else(|| self.get_list_state(pname))
                    {
                        v
                    } else if let Some(h) = HINT_TARGETS.iter().position(|&t| t == pname) {
                        e(st.hints[h])
                    } else if let Some(on) = self.is_enabled_query(pname) {
                        // Capabilities are queryable through glGet too (GL 1.5 section 6.1.1).
                        b(on)
                    } else if is_get_pname(pname) {
                        return Found::Unmodelled;
                    } else {
                        return Found::Unknown;
                    }
                }
            };
        Found::Value(v)
    }

    /// `glGet*v(pname)`: the value, or `None` with `GL_INVALID_ENUM` for an unknown name
    /// (and `GL_INVALID_OPERATION` between Begin and End). An unmodelled state variable
    /// is reported ([`Context::unmodelled`]) and reads as nothing.
    pub(crate) fn get_impl(&mut self, pname: GLenum, function: &'static str) -> Option<GetValue> {
        if self.inside_begin_end() {
            return None;
        }
        match self.get_value(pname) {
            Found::Value(v) => Some(v),
            Found::Unmodelled => {
                let name = enum_name(pname).unwrap_or("?").to_string();
                self.set_unmodelled(function, name);
                None
            }
            Found::Unknown => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }
}

thread_local! {
    /// A context in GL's initial state, for [`get_count`] (every value's count is fixed).
    static INITIAL: RefCell<Option<Context>> = const { RefCell::new(None) };
}

/// Number of values `glGet*v(pname)` returns, `None` for a name minigl does not answer.
pub fn get_count(pname: GLenum) -> Option<usize> {
    INITIAL.with(|c| {
        let mut c = c.borrow_mut();
        let ctx = c.get_or_insert_with(|| Context::new(1, 1).expect("1x1 is a valid size"));
        match ctx.get_value(pname) {
            Found::Value(v) => Some(v.len()),
            _ => None,
        }
    })
}
