//! Rasterization and per-fragment state calls (GL 1.5 chapters 3 and 4): shade model,
//! point size, line width, culling, polygon mode and offset, hints, scissor, depth,
//! blending, masks and clears.

use super::context::Context;
use super::state::HINT_TARGETS;
use crate::framebuffer::DEPTH_MAX;
use crate::gl::*;
use crate::pipeline::fragment::{color_to_u8, color_write_mask, Factor};

fn clamp01(v: f32) -> f32 {
    if v >= 0.0 {
        v.min(1.0)
    } else {
        0.0
    }
}

impl Context {
    /// Runs `f` on the state outside Begin/End, then marks derived state stale.
    pub(crate) fn set_state(&mut self, f: impl FnOnce(&mut Self) -> Result<(), GLenum>) {
        if self.inside_begin_end() {
            return;
        }
        match f(self) {
            Ok(()) => self.invalidate(),
            Err(e) => self.set_error(e),
        }
    }

    pub(crate) fn shade_model_impl(&mut self, mode: GLenum) {
        self.set_state(|c| match mode {
            GL_FLAT | GL_SMOOTH | GL_PHONG_WIN => {
                c.state.shade_model = mode;
                Ok(())
            }
            _ => Err(GL_INVALID_ENUM),
        });
    }

    pub(crate) fn point_size_impl(&mut self, size: f32) {
        self.set_state(|c| {
            // As Mesa: a NaN size is not <= 0 and is accepted (GL 1.5 section 2.1.1).
            if size <= 0.0 {
                return Err(GL_INVALID_VALUE);
            }
            c.state.point_size = size;
            Ok(())
        });
    }

    pub(crate) fn line_width_impl(&mut self, width: f32) {
        self.set_state(|c| {
            // As Mesa: a NaN width is not <= 0 and is accepted (GL 1.5 section 2.1.1).
            if width <= 0.0 {
                return Err(GL_INVALID_VALUE);
            }
            c.state.line_width = width;
            Ok(())
        });
    }

    pub(crate) fn cull_face_impl(&mut self, mode: GLenum) {
        self.set_state(|c| match mode {
            GL_FRONT | GL_BACK | GL_FRONT_AND_BACK => {
                c.state.cull_mode = mode;
                Ok(())
            }
            _ => Err(GL_INVALID_ENUM),
        });
    }

    pub(crate) fn front_face_impl(&mut self, mode: GLenum) {
        self.set_state(|c| match mode {
            GL_CW | GL_CCW => {
                c.state.front_face = mode;
                Ok(())
            }
            _ => Err(GL_INVALID_ENUM),
        });
    }

    pub(crate) fn polygon_mode_impl(&mut self, face: GLenum, mode: GLenum) {
        self.set_state(|c| {
            if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
                return Err(GL_INVALID_ENUM);
            }
            match face {
                GL_FRONT => c.state.polygon_mode[0] = mode,
                GL_BACK => c.state.polygon_mode[1] = mode,
                GL_FRONT_AND_BACK => c.state.polygon_mode = [mode, mode],
                _ => return Err(GL_INVALID_ENUM),
            }
            Ok(())
        });
    }

    pub(crate) fn polygon_offset_impl(&mut self, factor: f32, units: f32) {
        self.set_state(|c| {
            c.state.polygon_offset = [factor, units];
            Ok(())
        });
    }

    /// `glHint` for every GL 1.x target (GL 1.5 Table 5.7). Hints change no pixel:
    /// minigl, like Mesa's llvmpipe, renders the same way whatever they say (section 5.6).
    pub(crate) fn hint_impl(&mut self, target: GLenum, mode: GLenum) {
        self.set_state(|c| {
            if !matches!(mode, GL_DONT_CARE | GL_FASTEST | GL_NICEST) {
                return Err(GL_INVALID_ENUM);
            }
            let i = HINT_TARGETS
                .iter()
                .position(|&t| t == target)
                .ok_or(GL_INVALID_ENUM)?;
            c.state.hints[i] = mode;
            Ok(())
        });
    }

    /// `glLineStipple` (GL 1.5 section 3.4.2): the factor is clamped to [1, 256].
    pub(crate) fn line_stipple_impl(&mut self, factor: i32, pattern: u16) {
        self.set_state(|c| {
            c.state.stipple.line_factor = factor.clamp(1, 256);
            c.state.stipple.line_pattern = pattern;
            Ok(())
        });
    }

    /// `glAlphaFunc` (GL 1.5 section 4.1.4): the reference is kept as given and clamped
    /// to [0, 1] where it is used, as Mesa keeps it.
    pub(crate) fn alpha_func_impl(&mut self, func: GLenum, reference: f32) {
        self.set_state(|c| {
            if !(GL_NEVER..=GL_ALWAYS).contains(&func) {
                return Err(GL_INVALID_ENUM);
            }
            c.state.color_ops.alpha_func = func;
            c.state.color_ops.alpha_ref = reference;
            Ok(())
        });
    }

    /// `glBlendEquation` (GL 1.5 section 4.1.7): `GL_FUNC_ADD`, `GL_FUNC_SUBTRACT`,
    /// `GL_FUNC_REVERSE_SUBTRACT`, `GL_MIN`, `GL_MAX`.
    pub(crate) fn blend_equation_impl(&mut self, mode: GLenum) {
        self.set_state(|c| {
            if !matches!(
                mode,
                GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
            ) {
                return Err(GL_INVALID_ENUM);
            }
            c.state.color_ops.blend_equation = mode;
            Ok(())
        });
    }

    /// `glBlendColor` (GL 1.5 section 4.1.7): kept as given, clamped where used.
    pub(crate) fn blend_color_impl(&mut self, color: [f32; 4]) {
        self.set_state(|c| {
            c.state.color_ops.blend_color = color;
            Ok(())
        });
    }

    /// `glLogicOp` (GL 1.5 section 4.1.10, Table 4.5).
    pub(crate) fn logic_op_impl(&mut self, opcode: GLenum) {
        self.set_state(|c| {
            if !(GL_CLEAR..=GL_SET).contains(&opcode) {
                return Err(GL_INVALID_ENUM);
            }
            c.state.color_ops.logic_op = opcode;
            Ok(())
        });
    }

    pub(crate) fn scissor_impl(&mut self, x: i32, y: i32, w: i32, h: i32) {
        self.set_state(|c| {
            if w < 0 || h < 0 {
                return Err(GL_INVALID_VALUE);
            }
            c.state.scissor = [x, y, w, h];
            Ok(())
        });
    }

    pub(crate) fn depth_func_impl(&mut self, func: GLenum) {
        self.set_state(|c| {
            if !(GL_NEVER..=GL_ALWAYS).contains(&func) {
                return Err(GL_INVALID_ENUM);
            }
            c.state.depth_func = func;
            Ok(())
        });
    }

    pub(crate) fn depth_mask_impl(&mut self, flag: GLboolean) {
        self.set_state(|c| {
            c.state.depth_mask = flag != 0;
            Ok(())
        });
    }

    /// `glBlendFunc` and `glBlendFuncSeparate` (GL 1.5 section 4.1.7, Table 4.1), as
    /// source RGB, destination RGB, source alpha, destination alpha: the GL 1.4 factors,
    /// `GL_SRC_ALPHA_SATURATE` also as a destination factor (as Mesa's GL 4.5
    /// compatibility context accepts it, GL 4.x Table 17.2). The dual-source factors of
    /// GL 3.3 are outside the modelled subset.
    pub(crate) fn blend_func_impl(&mut self, factors: [GLenum; 4]) {
        let function = if factors[0] == factors[2] && factors[1] == factors[3] {
            "glBlendFunc"
        } else {
            "glBlendFuncSeparate"
        };
        self.set_state(|c| {
            let dual = |e| matches!(e, 0x88F9..=0x88FB | GL_SRC1_ALPHA);
            if factors
                .iter()
                .all(|&f| Factor::from_gl(f).is_some() || dual(f))
            {
                if factors.iter().any(|&f| dual(f)) {
                    c.set_unmodelled(function, "dual-source blend factors".into());
                    return Ok(());
                }
                c.state.color_ops.blend_func = factors;
                return Ok(());
            }
            Err(GL_INVALID_ENUM)
        });
    }

    pub(crate) fn color_mask_impl(
        &mut self,
        r: GLboolean,
        g: GLboolean,
        b: GLboolean,
        a: GLboolean,
    ) {
        self.set_state(|c| {
            c.state.color_mask = [r != 0, g != 0, b != 0, a != 0];
            Ok(())
        });
    }

    pub(crate) fn clear_color_impl(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.set_state(|c| {
            c.state.clear_color = [clamp01(r), clamp01(g), clamp01(b), clamp01(a)];
            Ok(())
        });
    }

    pub(crate) fn clear_depth_impl(&mut self, d: f64) {
        self.set_state(|c| {
            c.state.clear_depth = if d >= 0.0 { d.min(1.0) } else { 0.0 };
            Ok(())
        });
    }

    /// `glClear` (GL 1.5 section 4.2.3): honours the scissor box, colour mask and depth mask.
    /// Stencil and accumulation bits are accepted and clear nothing: this framebuffer has
    /// neither buffer.
    pub(crate) fn clear_impl(&mut self, mask: GLbitfield) {
        if self.inside_begin_end() {
            return;
        }
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        self.state.analyse_matrices();
        let ds = self.draw_state();
        let [x0, y0, x1, y1] = ds.rect;
        if x1 <= x0 || y1 <= y0 {
            return;
        }
        let color =
            (mask & GL_COLOR_BUFFER_BIT != 0 && self.state.draw_buffer != GL_NONE).then(|| {
                let cc = self.state.clear_color.map(color_to_u8);
                (
                    u32::from_le_bytes(cc),
                    color_write_mask(self.state.color_mask),
                )
            });
        let depth = (mask & GL_DEPTH_BUFFER_BIT != 0 && self.state.depth_mask && self.has_depth)
            .then(|| (self.state.clear_depth * f64::from(DEPTH_MAX)).round() as u32);
        self.fb.clear([x0, y0, x1, y1], color, depth);
    }
}
