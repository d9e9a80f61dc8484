//! Resolving GL state into the pipeline's per-draw inputs, once per state change
//! (vertex stage) or per `glEnd` (raster and fragment stages).

use super::context::Context;
use crate::gl::*;
use crate::math;
use crate::pipeline::clip::ClipPlanes;
use crate::pipeline::fragment::{
    blend_color_to_u8, color_to_unorm8, color_write_mask, AlphaTest, BlendEq, BlendFunc, ColorOp,
    Equation, Factor, FragmentOps, Ops,
};
use crate::pipeline::lighting::{LightSetup, LightSpace};
use crate::pipeline::vertex::VertexSetup;
use crate::pipeline::{DepthMode, DrawState, FillMode, Shading};

/// Smallest point size and line width rasterized (`GL_POINT_SIZE_RANGE`, `GL_LINE_WIDTH_RANGE`).
pub const MIN_SIZE: f32 = 1.0;
/// Largest point size and line width rasterized, as Mesa's llvmpipe (255).
pub const MAX_SIZE: f32 = 255.0;

fn fill_mode(mode: GLenum) -> FillMode {
    match mode {
        GL_POINT => FillMode::Point,
        GL_LINE => FillMode::Line,
        _ => FillMode::Fill,
    }
}

impl Context {
    /// The per-vertex stage's state: matrices, normal matrix, lights and materials.
    pub(crate) fn resolve_vertex_setup(&self) -> VertexSetup {
        let st = &self.state;
        let mv = *st.modelview();
        let mvp = math::mul(st.projection(), &mv);
        // Normals transform by the inverse transpose of the upper 3×3 (GL 1.5 section
        // 2.10.3), the inverse Mesa computes for the kind of matrix (`matrix::Matrix`).
        let inv = *st.modelview_matrix().inverse();
        // Mesa's factor (`update_modelview_scale`): exactly 1 for a matrix known to keep
        // lengths, else one over the length of the inverse's third column (1 when that
        // is below 1e-6).
        let rescale = if st.lighting.rescale_normal
            && !st.lighting.normalize
            && !st.modelview_matrix().is_length_preserving()
        {
            let f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
            let f = if f < 1e-12 { 1.0 } else { f };
            1.0 / f.sqrt()
        } else {
            1.0
        };
        let lit = st.lighting.enabled;
        let per_fragment = st.shade_model == GL_PHONG_WIN && lit;
        let object_space = lit
            && !per_fragment
            && LightSpace::object_space_for(
                &st.lighting,
                st.modelview_matrix().is_length_preserving(),
            );
        // In object space the normal is used as given (Mesa's program reads the
        // attribute, or multiplies it by a scale that is exactly 1 for such a matrix,
        // as `rescale` is then).
        let normal_matrix = (!object_space).then(|| {
            [
                [inv[0], inv[4], inv[8]],
                [inv[1], inv[5], inv[9]],
                [inv[2], inv[6], inv[10]],
            ]
        });
        let space = if object_space {
            LightSpace::Object {
                inverse: st.modelview_matrix().inverse(),
                modelview: st.modelview(),
            }
        } else {
            LightSpace::Eye
        };
        let lighting = lit.then(|| LightSetup::new_in(&st.lighting, &st.lighting.material, space));
        VertexSetup {
            modelview: mv,
            mvp,
            normal_matrix,
            rescale,
            normalize: st.lighting.normalize || per_fragment,
            lighting,
            two_side: lit && st.lighting.two_side,
            separate_specular: lit && st.lighting.separate_specular && !per_fragment,
            need_eye: lit || st.clip_enabled.iter().any(|e| *e),
            per_fragment,
        }
    }

    /// The fragment operations of a draw (GL 1.5 sections 4.1.4-4.1.10): the cheapest
    /// implementation that covers the state.
    fn resolve_ops(&self) -> Ops {
        let c = &self.state.color_ops;
        let clamp = |v: f32| if v >= 0.0 { v.min(1.0) } else { 0.0 };
        let alpha = c.alpha_test.then(|| AlphaTest {
            func: c.alpha_func,
            reference: color_to_unorm8(clamp(c.alpha_ref)),
        });
        let factor = |i: usize| Factor::from_gl(c.blend_func[i]).unwrap_or(Factor::One);
        let blend = BlendEq {
            rgb: [factor(0), factor(1)],
            alpha: [factor(2), factor(3)],
            equation: Equation::from_gl(c.blend_equation).unwrap_or(Equation::Add),
            constant: c.blend_color.map(blend_color_to_u8),
        };
        let op = if c.logic_op_enabled {
            // The logic op takes the place of blending (GL 1.5 section 4.1.10).
            ColorOp::Logic(c.logic_op)
        } else if c.blend {
            ColorOp::Blend(blend)
        } else {
            ColorOp::Replace
        };
        match (alpha, op) {
            (None, ColorOp::Replace) => Ops::Replace,
            (None, ColorOp::Blend(b))
                if b.equation == Equation::Add
                    && b.rgb == b.alpha
                    && !b.rgb.iter().any(|f| f.is_constant()) =>
            {
                Ops::Blend(BlendFunc {
                    src: b.rgb[0],
                    dst: b.rgb[1],
                })
            }
            _ => Ops::General(FragmentOps { alpha, op }),
        }
    }

    /// The raster and fragment stages' state for one draw.
    pub(crate) fn draw_state(&self) -> DrawState {
        let st = &self.state;
        let [vx, vy, vw, vh] = st.viewport;
        let (n, f) = (st.depth_range[0] as f32, st.depth_range[1] as f32);
        let vp_scale = [vw as f32 / 2.0, vh as f32 / 2.0, (f - n) / 2.0];
        let vp_translate = [
            vx as f32 + vw as f32 / 2.0,
            vy as f32 + vh as f32 / 2.0,
            (n + f) / 2.0,
        ];
        let mut rect = [
            0,
            0,
            i64::from(self.fb.width()),
            i64::from(self.fb.height()),
        ];
        if st.scissor_enabled {
            let [sx, sy, sw, sh] = st.scissor.map(i64::from);
            rect = [
                rect[0].max(sx),
                rect[1].max(sy),
                rect[2].min(sx + sw),
                rect[3].min(sy + sh),
            ];
        }
        // The eye-space planes in clip coordinates, by the projection's inverse as Mesa
        // computes them (`_mesa_update_clip_plane`: the row vector times the inverse),
        // so that vertices are tested in clip coordinates (GL 1.5 section 2.12: the
        // planes are equivalent). A singular projection has no inverse (Mesa then uses
        // the identity, README "Where minigl deliberately differs"): the planes stay in
        // eye coordinates.
        let proj = st.projection_matrix();
        let eye_space = proj.is_singular();
        let user = st
            .clip_planes
            .iter()
            .zip(st.clip_enabled.iter())
            .filter(|(_, e)| **e)
            .map(|(p, _)| {
                let p = p.map(|c| c as f32);
                if eye_space {
                    p
                } else {
                    math::row_times(p, proj.inverse())
                }
            })
            .collect();
        let cull = if st.cull_enabled {
            match st.cull_mode {
                GL_FRONT => [true, false],
                GL_BACK => [false, true],
                _ => [true, true],
            }
        } else {
            [false, false]
        };
        let lit = st.lighting.enabled;
        let shading = match st.shade_model {
            GL_FLAT => Shading::Flat,
            GL_PHONG_WIN if lit => Shading::Phong,
            _ => Shading::Smooth,
        };
        let offset =
            |i: usize| st.offset_enabled[i].then_some((st.polygon_offset[0], st.polygon_offset[1]));
        let ops = self.resolve_ops();
        let stipple = &st.stipple;
        // Mesa leaves stippling off for an all-ones pattern (st_atom_rasterizer.c),
        // which draws the same pixels.
        let line_stipple = (stipple.line_enabled && stipple.line_pattern != 0xFFFF)
            .then_some((stipple.line_factor as u32, stipple.line_pattern));
        DrawState {
            vp_scale,
            vp_translate,
            fb_height: self.fb.height() as f32,
            rect,
            planes: ClipPlanes { user, eye_space },
            cull,
            front_ccw: st.front_face == GL_CCW,
            fill: [fill_mode(st.polygon_mode[0]), fill_mode(st.polygon_mode[1])],
            offset: [offset(2), offset(1), offset(0)],
            shading,
            two_side: lit && st.lighting.two_side,
            // The colour varies per vertex when lighting computes it or the vertices carry
            // a colour attribute (Mesa's vertex format holds the colour: a glColor since
            // the last flush that `glBegin` did not set apart as an attribute given
            // outside Begin/End, `Immediate::begin`); otherwise Mesa's linker folds the
            // uniform colour into the fragment shader, which then has no flat input.
            flat_inputs: shading == Shading::Flat
                && (lit || self.imm.in_format(super::immediate::Attr::Color as usize)),
            // llvmpipe hands smooth points and lines and the line stipple to Mesa's draw
            // module (`llvmpipe_create_rasterizer_state`).
            pipeline_features: line_stipple.is_some() || st.line_smooth || st.point_smooth,
            separate_specular: lit && st.lighting.separate_specular && shading != Shading::Phong,
            // Mesa interpolates perspective-correctly whatever the hint (GL 1.5 section 5.6: hints
            // may be ignored); the `fast` profile takes GL_FASTEST's screen-linear interpolation.
            perspective: self.profile != crate::profile::Profile::Fast,
            depth: if st.depth_test && self.has_depth {
                DepthMode::Test(st.depth_func)
            } else {
                DepthMode::Off
            },
            depth_write: st.depth_mask && self.has_depth,
            ops,
            // GL_NONE as the draw buffer writes no colour (GL 1.5 section 4.2.1).
            color_mask: if st.draw_buffer == GL_NONE {
                0
            } else {
                color_write_mask(st.color_mask)
            },
            // Sizes are clamped to the implementation's range (GL 1.5 sections 3.3, 3.4;
            // `GL_POINT_SIZE_RANGE`, `GL_LINE_WIDTH_RANGE`).
            point_size: st.point_size.clamp(MIN_SIZE, MAX_SIZE),
            line_width: st.line_width.clamp(MIN_SIZE, MAX_SIZE),
            line_stipple,
            polygon_stipple: stipple.polygon_enabled.then_some(stipple.polygon),
            line_smooth: st.line_smooth,
            point_smooth: st.point_smooth,
            lights: (shading == Shading::Phong)
                .then(|| LightSetup::new(&st.lighting, &st.lighting.material)),
            profile: self.profile,
        }
    }
}
