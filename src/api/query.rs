//! Enables and state queries (GL 1.5 chapter 6): `glEnable`/`glDisable`/`glIsEnabled`,
//! `glGet*v` with the type conversions of section 6.1.2, `glGetLightfv`,
//! `glGetMaterialfv`, `glGetClipPlane`, `glGetError`, `glReadPixels`.

use super::context::Context;
use super::lighting::light_index;
use super::transform::clip_plane_index;
use crate::gl::*;

/// Capabilities GL 1.x defines that minigl does not model. Enabling one is reported by
/// [`Context::unmodelled`]; disabling one (their initial state) is harmless.
pub(crate) const UNMODELLED_CAPS: &[GLenum] = &[
    GL_FOG,
    GL_STENCIL_TEST,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
    GL_COLOR_SUM,
    GL_AUTO_NORMAL,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
];

/// The value of a `glGet` query before conversion to the caller's type.
#[derive(Clone, Debug, PartialEq)]
pub enum GetValue {
    /// Booleans.
    Bool(Vec<bool>),
    /// Integers (enums, sizes, counts).
    Int(Vec<i64>),
    /// Floats converted to integers by rounding (GL 1.5 section 6.1.2).
    Float(Vec<f64>),
    /// Colours, normals and depth values: converted to integers linearly, 1.0 to 2^31 - 1.
    Normalized(Vec<f64>),
}

impl GetValue {
    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            GetValue::Bool(v) => v.len(),
            GetValue::Int(v) => v.len(),
            GetValue::Float(v) | GetValue::Normalized(v) => v.len(),
        }
    }
    /// Whether there are no values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// As floats.
    pub fn floats(&self) -> Vec<f64> {
        match self {
            GetValue::Bool(v) => v.iter().map(|&b| f64::from(u8::from(b))).collect(),
            GetValue::Int(v) => v.iter().map(|&i| i as f64).collect(),
            GetValue::Float(v) | GetValue::Normalized(v) => v.clone(),
        }
    }
    /// As integers.
    pub fn ints(&self) -> Vec<i64> {
        match self {
            GetValue::Bool(v) => v.iter().map(|&b| i64::from(b)).collect(),
            GetValue::Int(v) => v.clone(),
            GetValue::Float(v) => v.iter().map(|&f| round_to_int(f)).collect(),
            GetValue::Normalized(v) => v.iter().map(|&f| normalized_to_int(f)).collect(),
        }
    }
    /// As booleans.
    pub fn bools(&self) -> Vec<bool> {
        match self {
            GetValue::Bool(v) => v.clone(),
            GetValue::Int(v) => v.iter().map(|&i| i != 0).collect(),
            GetValue::Float(v) | GetValue::Normalized(v) => v.iter().map(|&f| f != 0.0).collect(),
        }
    }
}

/// The linear mapping of GL 1.5 section 6.1.2 (1.0 to 2^31 - 1), truncated toward zero
/// as Mesa converts (the section leaves the rounding of the mapping open). A value whose
/// image does not fit in 32 bits (a normal of length 2, say) or NaN gives -2^31, what
/// Mesa's conversion yields on x86-64.
fn normalized_to_int(f: f64) -> i64 {
    let scaled = f * 2147483647.0;
    if scaled.is_nan() || scaled >= 2147483648.0 || scaled <= -2147483649.0 {
        i64::from(i32::MIN)
    } else {
        scaled.trunc() as i64
    }
}

fn round_to_int(f: f64) -> i64 {
    if f.is_nan() {
        0
    } else {
        f.round().clamp(i32::MIN as f64, i32::MAX as f64) as i64
    }
}

impl Context {
    /// The state flag a capability names, or `None` for an unknown capability.
    fn cap_flag(&mut self, cap: GLenum) -> Option<&mut bool> {
        let st = &mut self.state;
        Some(match cap {
            GL_CULL_FACE => &mut st.cull_enabled,
            GL_LIGHTING => &mut st.lighting.enabled,
            GL_COLOR_MATERIAL => &mut st.lighting.color_material,
            GL_DEPTH_TEST => &mut st.depth_test,
            GL_NORMALIZE => &mut st.lighting.normalize,
            GL_RESCALE_NORMAL => &mut st.lighting.rescale_normal,
            GL_BLEND => &mut st.color_ops.blend,
            GL_ALPHA_TEST => &mut st.color_ops.alpha_test,
            GL_COLOR_LOGIC_OP => &mut st.color_ops.logic_op_enabled,
            // Colour-index mode's logic op: stored, no effect on an RGBA framebuffer.
            GL_INDEX_LOGIC_OP => &mut st.color_ops.index_logic_op,
            GL_POINT_SMOOTH => &mut st.point_smooth,
            GL_LINE_SMOOTH => &mut st.line_smooth,
            GL_LINE_STIPPLE => &mut st.stipple.line_enabled,
            GL_POLYGON_STIPPLE => &mut st.stipple.polygon_enabled,
            // Multisampling (GL 1.3): without multisample buffers (GL_SAMPLE_BUFFERS 0)
            // these change no pixel (GL 1.5 section 3.2.1); stored.
            GL_MULTISAMPLE => &mut st.multisample[0],
            GL_SAMPLE_ALPHA_TO_COVERAGE => &mut st.multisample[1],
            GL_SAMPLE_ALPHA_TO_ONE => &mut st.multisample[2],
            GL_SAMPLE_COVERAGE => &mut st.multisample[3],
            GL_SCISSOR_TEST => &mut st.scissor_enabled,
            GL_DITHER => &mut st.dither,
            GL_POLYGON_OFFSET_POINT => &mut st.offset_enabled[0],
            GL_POLYGON_OFFSET_LINE => &mut st.offset_enabled[1],
            GL_POLYGON_OFFSET_FILL => &mut st.offset_enabled[2],
            // GL_POLYGON_SMOOTH has no effect on Mesa's llvmpipe or softpipe (measured);
            // GL 1.5 section 3.5.6 lets an implementation ignore it, and so does minigl.
            GL_POLYGON_SMOOTH => &mut st.polygon_smooth,
            _ => {
                if let Some(i) = light_index(cap) {
                    &mut st.lighting.lights[i].enabled
                } else if let Some(i) = clip_plane_index(cap) {
                    &mut st.clip_enabled[i]
                } else {
                    return None;
                }
            }
        })
    }

    /// `glEnable` / `glDisable`.
    pub(crate) fn set_enabled(&mut self, cap: GLenum, on: bool) {
        if self.inside_begin_end() {
            return;
        }
        if UNMODELLED_CAPS.contains(&cap) {
            self.unmodelled_caps.retain(|&c| c != cap);
            if on {
                self.unmodelled_caps.push(cap);
                let name = enum_name(cap).unwrap_or("?").to_string();
                self.set_unmodelled(if on { "glEnable" } else { "glDisable" }, name);
            }
            return;
        }
        let was_on = match self.cap_flag(cap) {
            Some(flag) => std::mem::replace(flag, on),
            None => {
                self.set_error(GL_INVALID_ENUM);
                return;
            }
        };
        // Enabling GL_COLOR_MATERIAL makes the tracked parameters "track the current
        // color at all times" (GL 1.5 section 2.14.3): the current colour is copied into
        // them. A parameter set by glMaterial since Mesa last flushed its immediate-mode
        // vertex keeps the glMaterial value: Mesa 22.3 holds that value as a pending
        // vertex attribute and copies it into the material at its next flush, after the
        // enable's copy (`vbo_exec_copy_to_current`; measured: a grey diffuse material
        // set just before the enable stays grey, while the untouched ambient takes the
        // colour). Classic programs that set a material, enable colour material and never
        // call glColor rely on that. See docs/mesa-divergences.md.
        if cap == GL_COLOR_MATERIAL && on && !was_on {
            self.apply_color_material(true);
        }
        self.invalidate();
    }

    /// `glIsEnabled`.
    pub(crate) fn is_enabled_impl(&mut self, cap: GLenum) -> bool {
        if self.inside_begin_end() {
            return false;
        }
        if UNMODELLED_CAPS.contains(&cap) {
            return self.unmodelled_caps.contains(&cap);
        }
        if let Some(on) = self.client_enabled(cap) {
            return on;
        }
        match self.cap_flag(cap) {
            Some(flag) => *flag,
            None => {
                self.set_error(GL_INVALID_ENUM);
                false
            }
        }
    }

    /// `glGetError`: returns and clears the error flag.
    pub(crate) fn get_error_impl(&mut self) -> GLenum {
        if self.inside_begin_end() {
            return GL_NO_ERROR;
        }
        std::mem::replace(&mut self.error, GL_NO_ERROR)
    }

    /// Whether capability `cap` is enabled, `None` for a name that is no capability.
    pub(crate) fn is_enabled_query(&mut self, cap: GLenum) -> Option<bool> {
        if UNMODELLED_CAPS.contains(&cap) {
            return Some(self.unmodelled_caps.contains(&cap));
        }
        self.cap_flag(cap).map(|f| *f)
    }

    /// `glGetLightfv`.
    pub(crate) fn get_light_impl(&mut self, light: GLenum, pname: GLenum) -> Option<Vec<f32>> {
        if self.inside_begin_end() {
            return None;
        }
        let Some(i) = light_index(light) else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        let l = &self.state.lighting.lights[i];
        Some(match pname {
            GL_AMBIENT => l.ambient.to_vec(),
            GL_DIFFUSE => l.diffuse.to_vec(),
            GL_SPECULAR => l.specular.to_vec(),
            GL_POSITION => l.position.to_vec(),
            GL_SPOT_DIRECTION => l.spot_direction.to_vec(),
            GL_SPOT_EXPONENT => vec![l.spot_exponent],
            GL_SPOT_CUTOFF => vec![l.spot_cutoff],
            GL_CONSTANT_ATTENUATION => vec![l.attenuation[0]],
            GL_LINEAR_ATTENUATION => vec![l.attenuation[1]],
            GL_QUADRATIC_ATTENUATION => vec![l.attenuation[2]],
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// `glGetMaterialfv`: face `GL_FRONT` or `GL_BACK`.
    pub(crate) fn get_material_impl(&mut self, face: GLenum, pname: GLenum) -> Option<Vec<f32>> {
        if self.inside_begin_end() {
            return None;
        }
        let f = match face {
            GL_FRONT => 0,
            GL_BACK => 1,
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        };
        let m = &self.state.lighting.material[f];
        Some(match pname {
            GL_AMBIENT => m.ambient.to_vec(),
            GL_DIFFUSE => m.diffuse.to_vec(),
            GL_SPECULAR => m.specular.to_vec(),
            GL_EMISSION => m.emission.to_vec(),
            GL_SHININESS => vec![m.shininess],
            GL_COLOR_INDEXES => vec![0.0, 1.0, 1.0],
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// `glGetClipPlane`: the plane in eye coordinates.
    pub(crate) fn get_clip_plane_impl(&mut self, plane: GLenum) -> Option<[f64; 4]> {
        if self.inside_begin_end() {
            return None;
        }
        match clip_plane_index(plane) {
            Some(i) => Some(self.state.clip_planes[i]),
            None => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }
}
