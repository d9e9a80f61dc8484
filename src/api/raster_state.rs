//! Rasterization and per-fragment state calls (GL 1.5 chapters 3 and 4): shade model,
//! point size, line width, culling, polygon mode and offset, hints, scissor, depth,
//! blending, masks and clears.

use super::context::Context;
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

    pub(crate) fn hint_impl(&mut self, target: GLenum, mode: GLenum) {
        self.set_state(|c| {
            if !matches!(mode, GL_DONT_CARE | GL_FASTEST | GL_NICEST) {
                return Err(GL_INVALID_ENUM);
            }
            match target {
                GL_PERSPECTIVE_CORRECTION_HINT => c.state.perspective_hint = mode,
                GL_POINT_SMOOTH_HINT
                | GL_LINE_SMOOTH_HINT
                | GL_POLYGON_SMOOTH_HINT
                | GL_FOG_HINT => {
                    c.state.other_hints[(target - GL_POINT_SMOOTH_HINT) as usize] = mode
                }
                _ => return Err(GL_INVALID_ENUM),
            }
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

    /// `glBlendFunc` with the GL 1.1 factors; Mesa also accepts `GL_SRC_ALPHA_SATURATE`
    /// as the destination factor (GL 4.x Table 17.2), and minigl follows it.
    pub(crate) fn blend_func_impl(&mut self, src: GLenum, dst: GLenum) {
        self.set_state(|c| {
            let known = |e| Factor::from_gl(e, true).is_some();
            let constant = |e| (0x8001..=0x8004).contains(&e);
            if (constant(src) || constant(dst))
                && (known(src) || constant(src))
                && (known(dst) || constant(dst))
            {
                c.set_unmodelled("glBlendFunc", "constant colour blend factors".into());
                return Ok(());
            }
            if !known(src) || !known(dst) {
                return Err(GL_INVALID_ENUM);
            }
            c.state.blend_func = [src, dst];
            Ok(())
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
        let ds = self.draw_state();
        let [x0, y0, x1, y1] = ds.rect;
        if x1 <= x0 || y1 <= y0 {
            return;
        }
        let w = self.fb.width as usize;
        if mask & GL_COLOR_BUFFER_BIT != 0 {
            let cc = self.state.clear_color.map(color_to_u8);
            let value = u32::from_le_bytes(cc);
            let cm = color_write_mask(self.state.color_mask);
            for y in y0..y1 {
                // The row's pixels in the rectangle, sliced once per row.
                let row = y as usize * w;
                let span = &mut self.fb.color[(row + x0 as usize) * 4..(row + x1 as usize) * 4];
                for px in span.chunks_exact_mut(4) {
                    let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
                    px.copy_from_slice(&((value & cm) | (old & !cm)).to_le_bytes());
                }
            }
        }
        if mask & GL_DEPTH_BUFFER_BIT != 0 && self.state.depth_mask && self.has_depth {
            let d = (self.state.clear_depth * f64::from(DEPTH_MAX)).round() as u32;
            for y in y0..y1 {
                self.fb.depth[y as usize * w + x0 as usize..y as usize * w + x1 as usize].fill(d);
            }
        }
    }
}
