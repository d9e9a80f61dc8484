//! Enables and state queries (GL 1.5 chapter 6): `glEnable`/`glDisable`/`glIsEnabled`,
//! `glGet*v` with the type conversions of section 6.1.2, `glGetLightfv`,
//! `glGetMaterialfv`, `glGetClipPlane`, `glGetError`, `glReadPixels`.

use super::context::Context;
use super::lighting::light_index;
use super::state::{MAX_CLIP_PLANES, MAX_LIGHTS, MAX_STACK_DEPTH};
use super::transform::clip_plane_index;
use crate::framebuffer::MAX_VIEWPORT_DIM;
use crate::gl::*;
use crate::pipeline::setup::SUBPIXEL_BITS;

/// Capabilities GL 1.x defines that minigl does not model. Enabling one is reported by
/// [`Context::unmodelled`]; disabling one (their initial state) is harmless.
const UNMODELLED_CAPS: &[GLenum] = &[
    GL_POINT_SMOOTH,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_POLYGON_STIPPLE,
    GL_FOG,
    GL_STENCIL_TEST,
    GL_ALPHA_TEST,
    GL_LOGIC_OP,
    GL_COLOR_LOGIC_OP,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_AUTO_NORMAL,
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

/// Whether `format` names a buffer `glReadPixels` can read, as Mesa decides it: a colour
/// format (pixel formats, the legacy component counts 1-4 and internal formats), or a
/// depth or stencil format.
fn reads_a_buffer(format: GLenum) -> bool {
    matches!(format,
        1..=4
        | 0x1901..=0x190A // stencil, depth, red, green, blue, alpha, RGB, RGBA, luminance(-alpha)
        | 0x2A10 // GL_R3_G3_B2
        | 0x803B..=0x805B // sized alpha/luminance/intensity/RGB/RGBA formats, GL_INTENSITY
        | 0x80E0 | 0x80E1 // GL_BGR, GL_BGRA
        | 0x81A5..=0x81A7 // GL_DEPTH_COMPONENT16/24/32
        | 0x84F9 // GL_DEPTH_STENCIL
        | 0x8227..=0x823C // GL_RG, GL_RG_INTEGER, sized R/RG formats
        | 0x8D94..=0x8D9D) // integer colour formats
}

fn round_to_int(f: f64) -> i64 {
    if f.is_nan() {
        0
    } else {
        f.round().clamp(i32::MIN as f64, i32::MAX as f64) as i64
    }
}

fn floats(v: &[f32]) -> Vec<f64> {
    v.iter().map(|&f| f64::from(f)).collect()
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
            GL_BLEND => &mut st.blend,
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

    /// The value of `glGet*v(pname)`, or `None` (and `GL_INVALID_ENUM`) for an unknown name.
    pub(crate) fn get_impl(&mut self, pname: GLenum) -> Option<GetValue> {
        if self.inside_begin_end() {
            return None;
        }
        let st = &self.state;
        let e = |v: GLenum| GetValue::Int(vec![i64::from(v)]);
        let i = |v: i64| GetValue::Int(vec![v]);
        let v = match pname {
            GL_MODELVIEW_MATRIX => GetValue::Float(floats(st.modelview())),
            GL_PROJECTION_MATRIX => GetValue::Float(floats(st.projection())),
            GL_CURRENT_COLOR => GetValue::Normalized(floats(&st.color)),
            GL_CURRENT_NORMAL => GetValue::Normalized(floats(&st.normal)),
            GL_CURRENT_TEXTURE_COORDS => GetValue::Float(floats(&st.tex_coord)),
            GL_VIEWPORT => GetValue::Int(st.viewport.iter().map(|&v| i64::from(v)).collect()),
            GL_SCISSOR_BOX => GetValue::Int(st.scissor.iter().map(|&v| i64::from(v)).collect()),
            GL_DEPTH_RANGE => GetValue::Normalized(st.depth_range.to_vec()),
            GL_COLOR_CLEAR_VALUE => GetValue::Normalized(floats(&st.clear_color)),
            GL_DEPTH_CLEAR_VALUE => GetValue::Normalized(vec![st.clear_depth]),
            GL_COLOR_WRITEMASK => GetValue::Bool(st.color_mask.to_vec()),
            GL_DEPTH_WRITEMASK => GetValue::Bool(vec![st.depth_mask]),
            GL_LIGHT_MODEL_AMBIENT => GetValue::Normalized(floats(&st.lighting.model_ambient)),
            GL_LIGHT_MODEL_LOCAL_VIEWER => GetValue::Bool(vec![st.lighting.local_viewer]),
            GL_LIGHT_MODEL_TWO_SIDE => GetValue::Bool(vec![st.lighting.two_side]),
            GL_LIGHT_MODEL_COLOR_CONTROL => e(if st.lighting.separate_specular {
                GL_SEPARATE_SPECULAR_COLOR
            } else {
                GL_SINGLE_COLOR
            }),
            GL_POLYGON_MODE => {
                GetValue::Int(st.polygon_mode.iter().map(|&m| i64::from(m)).collect())
            }
            GL_POINT_SIZE => GetValue::Float(vec![f64::from(st.point_size)]),
            GL_LINE_WIDTH => GetValue::Float(vec![f64::from(st.line_width)]),
            GL_POLYGON_OFFSET_FACTOR => GetValue::Float(vec![f64::from(st.polygon_offset[0])]),
            GL_POLYGON_OFFSET_UNITS => GetValue::Float(vec![f64::from(st.polygon_offset[1])]),
            GL_CULL_FACE_MODE => e(st.cull_mode),
            GL_FRONT_FACE => e(st.front_face),
            GL_SHADE_MODEL => e(st.shade_model),
            GL_COLOR_MATERIAL_FACE => e(st.lighting.color_material_face),
            GL_COLOR_MATERIAL_PARAMETER => e(st.lighting.color_material_mode),
            GL_DEPTH_FUNC => e(st.depth_func),
            GL_MATRIX_MODE => e(st.matrix_mode),
            GL_BLEND_SRC => e(st.blend_func[0]),
            GL_BLEND_DST => e(st.blend_func[1]),
            GL_PERSPECTIVE_CORRECTION_HINT => e(st.perspective_hint),
            GL_MODELVIEW_STACK_DEPTH => i(st.modelview.len() as i64),
            GL_PROJECTION_STACK_DEPTH => i(st.projection.len() as i64),
            GL_MAX_LIGHTS => i(MAX_LIGHTS as i64),
            GL_MAX_CLIP_PLANES => i(MAX_CLIP_PLANES as i64),
            GL_MAX_MODELVIEW_STACK_DEPTH | GL_MAX_PROJECTION_STACK_DEPTH => {
                i(MAX_STACK_DEPTH as i64)
            }
            GL_MAX_VIEWPORT_DIMS => GetValue::Int(vec![i64::from(MAX_VIEWPORT_DIM); 2]),
            GL_SUBPIXEL_BITS => i(i64::from(SUBPIXEL_BITS)),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => i(8),
            GL_DEPTH_BITS => i(if self.has_depth { 24 } else { 0 }),
            GL_POINT_SIZE_RANGE | GL_LINE_WIDTH_RANGE => GetValue::Float(vec![1.0, 255.0]),
            GL_EDGE_FLAG => GetValue::Bool(vec![st.edge_flag]),
            _ => {
                if let Some(v) = self
                    .get_client(pname)
                    .or_else(|| self.get_list_state(pname))
                {
                    return Some(v);
                }
                // Capabilities are queryable through glGet too (GL 1.5 section 6.1.1).
                let on = self.is_enabled_query(pname);
                match on {
                    Some(b) => GetValue::Bool(vec![b]),
                    None => {
                        self.set_error(GL_INVALID_ENUM);
                        return None;
                    }
                }
            }
        };
        Some(v)
    }

    fn is_enabled_query(&mut self, cap: GLenum) -> Option<bool> {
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

    /// `glReadPixels` for `GL_RGBA`/`GL_UNSIGNED_BYTE` into `out` (rows bottom first, packed).
    /// Pixels outside the window read as zero.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn read_pixels_impl(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: GLenum,
        ty: GLenum,
        out: &mut [u8],
    ) {
        if self.inside_begin_end() {
            return;
        }
        if w < 0 || h < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        // Mesa first looks for the buffer the format reads (colour, depth or stencil):
        // a format naming none is GL_INVALID_OPERATION ("no read buffer"), where GL 1.5
        // section 4.3.2 would say GL_INVALID_ENUM. Then an invalid type, or a colour
        // format that is not a pixel format (e.g. the legacy component count 4), is
        // GL_INVALID_ENUM. minigl reports what Mesa reports.
        if !reads_a_buffer(format) {
            self.set_error(GL_INVALID_OPERATION);
            return;
        }
        let pixel_formats = [
            GL_RGBA, GL_RGB, 0x1903, 0x1904, 0x1905, 0x1906, 0x1909, 0x190A, 0x80E0, 0x80E1,
            0x1902, 0x1901, 0x84F9,
        ];
        let types = [
            GL_UNSIGNED_BYTE,
            GL_BYTE,
            GL_SHORT,
            GL_UNSIGNED_SHORT,
            GL_INT,
            GL_UNSIGNED_INT,
            GL_FLOAT,
        ];
        if !types.contains(&ty) || !pixel_formats.contains(&format) {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        if format != GL_RGBA || ty != GL_UNSIGNED_BYTE {
            self.set_unmodelled(
                "glReadPixels",
                "formats other than GL_RGBA/GL_UNSIGNED_BYTE".into(),
            );
            return;
        }
        let need = w as usize * h as usize * 4;
        if out.len() < need {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        let (fw, fh) = (i64::from(self.fb.width), i64::from(self.fb.height));
        for row in 0..h as i64 {
            for col in 0..w as i64 {
                let (sx, sy) = (i64::from(x) + col, i64::from(y) + row);
                let o = ((row * w as i64 + col) * 4) as usize;
                if (0..fw).contains(&sx) && (0..fh).contains(&sy) {
                    let s = ((sy * fw + sx) * 4) as usize;
                    out[o..o + 4].copy_from_slice(&self.fb.color[s..s + 4]);
                } else {
                    out[o..o + 4].fill(0);
                }
            }
        }
    }
}
