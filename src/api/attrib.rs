//! The attribute stack (GL 1.5 section 6.1.14, Table 6.3): `glPushAttrib` saves the
//! groups of state its mask names, `glPopAttrib` restores them, group by group in the
//! order Mesa 22.3 restores them (`attrib.c`), with the one side effect that order
//! shows: turning `GL_COLOR_MATERIAL` back on copies the current colour into the
//! tracked material, as `glEnable` does.

use super::context::Context;
use super::state::{State, MAX_ATTRIB_STACK_DEPTH};
use crate::gl::*;

/// One `glPushAttrib`: the mask and the state as it was.
#[derive(Clone, Debug)]
pub(crate) struct AttribEntry {
    mask: GLbitfield,
    state: Box<State>,
    unmodelled_caps: Vec<GLenum>,
}

/// Which attribute group each capability minigl does not model belongs to, besides
/// `GL_ENABLE_BIT` (GL 1.5 Tables 6.6-6.31).
fn unmodelled_cap_group(cap: GLenum) -> GLbitfield {
    match cap {
        GL_FOG => GL_FOG_BIT,
        GL_STENCIL_TEST => GL_STENCIL_BUFFER_BIT,
        GL_TEXTURE_1D | GL_TEXTURE_2D => GL_TEXTURE_BIT,
        GL_AUTO_NORMAL => GL_EVAL_BIT,
        _ => 0,
    }
}

impl Context {
    /// `glPushAttrib`: `GL_STACK_OVERFLOW` beyond [`MAX_ATTRIB_STACK_DEPTH`] entries.
    /// Bits of groups minigl has no state for are kept and popped like the others.
    pub(crate) fn push_attrib_impl(&mut self, mask: GLbitfield) {
        if self.inside_begin_end() {
            return;
        }
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            self.set_error(GL_STACK_OVERFLOW);
            return;
        }
        self.attrib_stack.push(AttribEntry {
            mask,
            state: Box::new(self.state.clone()),
            unmodelled_caps: self.unmodelled_caps.clone(),
        });
    }

    /// `glPopAttrib`: `GL_STACK_UNDERFLOW` on an empty stack.
    pub(crate) fn pop_attrib_impl(&mut self) {
        if self.inside_begin_end() {
            return;
        }
        let Some(entry) = self.attrib_stack.pop() else {
            self.set_error(GL_STACK_UNDERFLOW);
            return;
        };
        let m = entry.mask;
        let s = &*entry.state;
        let has = |bit: GLbitfield| m & bit != 0;
        let st = &mut self.state;
        if has(GL_COLOR_BUFFER_BIT) {
            st.clear_color = s.clear_color;
            st.color_mask = s.color_mask;
            st.draw_buffer = s.draw_buffer;
            st.color_ops = s.color_ops;
            st.dither = s.dither;
        }
        if has(GL_CURRENT_BIT) {
            st.color = s.color;
            st.normal = s.normal;
            st.edge_flag = s.edge_flag;
        }
        if has(GL_DEPTH_BUFFER_BIT) {
            st.depth_func = s.depth_func;
            st.clear_depth = s.clear_depth;
            st.depth_test = s.depth_test;
            st.depth_mask = s.depth_mask;
        }
        let mut material_on = false;
        if has(GL_ENABLE_BIT) {
            st.color_ops.alpha_test = s.color_ops.alpha_test;
            st.color_ops.blend = s.color_ops.blend;
            st.clip_enabled = s.clip_enabled;
            material_on = !st.lighting.color_material && s.lighting.color_material;
            st.lighting.color_material = s.lighting.color_material;
            st.cull_enabled = s.cull_enabled;
            st.depth_test = s.depth_test;
            st.dither = s.dither;
            st.lighting.enabled = s.lighting.enabled;
            st.line_smooth = s.line_smooth;
            st.stipple.line_enabled = s.stipple.line_enabled;
            st.color_ops.index_logic_op = s.color_ops.index_logic_op;
            st.color_ops.logic_op_enabled = s.color_ops.logic_op_enabled;
            st.lighting.normalize = s.lighting.normalize;
            st.lighting.rescale_normal = s.lighting.rescale_normal;
            st.point_smooth = s.point_smooth;
            st.offset_enabled = s.offset_enabled;
            st.polygon_smooth = s.polygon_smooth;
            st.stipple.polygon_enabled = s.stipple.polygon_enabled;
            st.scissor_enabled = s.scissor_enabled;
            st.multisample = s.multisample;
            for (l, saved) in st.lighting.lights.iter_mut().zip(&s.lighting.lights) {
                l.enabled = saved.enabled;
            }
        }
        if material_on {
            // Mesa's pop calls glEnable(GL_COLOR_MATERIAL), which tracks the current
            // colour at once (GL 1.5 section 2.14.3).
            self.apply_color_material(true);
        }
        let st = &mut self.state;
        if has(GL_HINT_BIT) {
            st.hints = s.hints;
        }
        if has(GL_LIGHTING_BIT) {
            // Every lighting value, the materials included, as saved (Mesa copies them
            // last, over what restoring the colour-material state did to them).
            let lights = st.lighting.clone();
            st.lighting = s.lighting.clone();
            st.lighting.normalize = lights.normalize;
            st.lighting.rescale_normal = lights.rescale_normal;
            st.shade_model = s.shade_model;
        }
        if has(GL_LINE_BIT) {
            st.line_smooth = s.line_smooth;
            st.stipple.line_enabled = s.stipple.line_enabled;
            st.stipple.line_factor = s.stipple.line_factor;
            st.stipple.line_pattern = s.stipple.line_pattern;
            st.line_width = s.line_width;
        }
        if has(GL_PIXEL_MODE_BIT) {
            st.read_buffer = s.read_buffer;
        }
        if has(GL_POINT_BIT) {
            st.point_size = s.point_size;
            st.point_smooth = s.point_smooth;
        }
        if has(GL_POLYGON_BIT) {
            st.cull_mode = s.cull_mode;
            st.front_face = s.front_face;
            st.polygon_mode = s.polygon_mode;
            st.polygon_offset = s.polygon_offset;
            st.polygon_smooth = s.polygon_smooth;
            st.stipple.polygon_enabled = s.stipple.polygon_enabled;
            st.cull_enabled = s.cull_enabled;
            st.offset_enabled = s.offset_enabled;
        }
        if has(GL_POLYGON_STIPPLE_BIT) {
            st.stipple.polygon = s.stipple.polygon;
        }
        if has(GL_SCISSOR_BIT) {
            st.scissor = s.scissor;
            st.scissor_enabled = s.scissor_enabled;
        }
        if has(GL_TRANSFORM_BIT) {
            st.matrix_mode = s.matrix_mode;
            st.clip_planes = s.clip_planes;
            st.clip_enabled = s.clip_enabled;
            st.lighting.normalize = s.lighting.normalize;
            st.lighting.rescale_normal = s.lighting.rescale_normal;
        }
        if has(GL_VIEWPORT_BIT) {
            st.viewport = s.viewport;
            st.depth_range = s.depth_range;
        }
        if has(GL_MULTISAMPLE_BIT) {
            st.multisample = s.multisample;
        }
        // Capabilities minigl does not model: restored with their group or GL_ENABLE_BIT.
        for cap in [
            GL_FOG,
            GL_STENCIL_TEST,
            GL_TEXTURE_1D,
            GL_TEXTURE_2D,
            GL_AUTO_NORMAL,
        ] {
            if has(GL_ENABLE_BIT | unmodelled_cap_group(cap)) {
                self.unmodelled_caps.retain(|&c| c != cap);
                if entry.unmodelled_caps.contains(&cap) {
                    self.unmodelled_caps.push(cap);
                }
            }
        }
        self.invalidate();
    }
}
