//! Lighting state calls (GL 1.5 section 2.14): `glLight`, `glLightModel`, `glMaterial`,
//! `glColorMaterial`, with GL's validation.

use super::context::Context;
use super::immediate::material_slot;
use super::state::{SpecularVector, MAX_LIGHTS};
use crate::gl::*;
use crate::math;

/// `GL_LIGHTi` to its index.
pub(crate) fn light_index(light: GLenum) -> Option<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    (i < MAX_LIGHTS).then_some(i)
}

/// Faces a material call names: front, back or both.
pub(crate) fn material_faces(face: GLenum) -> Option<&'static [usize]> {
    match face {
        GL_FRONT => Some(&[0]),
        GL_BACK => Some(&[1]),
        GL_FRONT_AND_BACK => Some(&[0, 1]),
        _ => None,
    }
}

fn rgba(p: &[f32]) -> [f32; 4] {
    [p[0], p[1], p[2], p[3]]
}

impl Context {
    /// `glLightfv`; `params` holds as many values as `pname` takes (checked by the caller).
    pub(crate) fn light_impl(&mut self, light: GLenum, pname: GLenum, p: &[f32]) {
        if self.inside_begin_end() {
            return;
        }
        let Some(i) = light_index(light) else {
            self.set_error(GL_INVALID_ENUM);
            return;
        };
        if pname == GL_SPOT_DIRECTION {
            // Mesa analyses the modelview matrix here (`_mesa_light`).
            self.state
                .modelview
                .last_mut()
                .expect("stack never empty")
                .analyse();
        }
        let mv = *self.state.modelview();
        let l = &mut self.state.lighting.lights[i];
        match pname {
            GL_AMBIENT => l.ambient = rgba(p),
            GL_DIFFUSE => l.diffuse = rgba(p),
            GL_SPECULAR => l.specular = rgba(p),
            // GL 1.5 section 2.14.2: transformed by the modelview matrix when specified.
            GL_POSITION => l.position = math::transform(&mv, rgba(p)),
            GL_SPOT_DIRECTION => {
                let d = math::transform(&mv, [p[0], p[1], p[2], 0.0]);
                l.spot_direction = [d[0], d[1], d[2]];
            }
            GL_SPOT_EXPONENT => {
                // Mesa's comparisons: a NaN is accepted (GL 1.5 section 2.1.1 leaves it
                // unspecified), as it is by the checks below.
                if p[0] < 0.0 || p[0] > 128.0 {
                    self.set_error(GL_INVALID_VALUE);
                    return;
                }
                l.spot_exponent = p[0];
            }
            GL_SPOT_CUTOFF => {
                if (p[0] < 0.0 || p[0] > 90.0) && p[0] != 180.0 {
                    self.set_error(GL_INVALID_VALUE);
                    return;
                }
                l.spot_cutoff = p[0];
            }
            GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => {
                if p[0] < 0.0 {
                    self.set_error(GL_INVALID_VALUE);
                    return;
                }
                l.attenuation[(pname - GL_CONSTANT_ATTENUATION) as usize] = p[0];
            }
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return;
            }
        }
        self.invalidate();
    }

    /// `glLightModelfv`.
    pub(crate) fn light_model_impl(&mut self, pname: GLenum, p: &[f32]) {
        if self.inside_begin_end() {
            return;
        }
        let lm = &mut self.state.lighting;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => lm.model_ambient = rgba(p),
            GL_LIGHT_MODEL_LOCAL_VIEWER => lm.local_viewer = p[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => lm.two_side = p[0] != 0.0,
            GL_LIGHT_MODEL_COLOR_CONTROL => match p[0] as GLenum {
                GL_SINGLE_COLOR if p[0] == GL_SINGLE_COLOR as f32 => lm.separate_specular = false,
                GL_SEPARATE_SPECULAR_COLOR if p[0] == GL_SEPARATE_SPECULAR_COLOR as f32 => {
                    lm.separate_specular = true
                }
                _ => {
                    self.set_error(GL_INVALID_ENUM);
                    return;
                }
            },
            GL_LIGHT_MODEL_SPECULAR_VECTOR_MINIGL => match p[0] as GLenum {
                GL_HALF_VECTOR_MINIGL => lm.specular_vector = SpecularVector::Half,
                GL_REFLECTION_VECTOR_MINIGL => lm.specular_vector = SpecularVector::Reflection,
                _ => {
                    self.set_error(GL_INVALID_ENUM);
                    return;
                }
            },
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return;
            }
        }
        self.invalidate();
    }

    /// `glMaterialfv` (allowed between Begin and End, GL 1.5 section 2.6.3).
    pub(crate) fn material_impl(&mut self, face: GLenum, pname: GLenum, p: &[f32]) {
        let Some(faces) = material_faces(face) else {
            self.set_error(GL_INVALID_ENUM);
            return;
        };
        if pname == GL_SHININESS && (p[0] < 0.0 || p[0] > 128.0) {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        // A parameter colour material tracks keeps the colour: the glMaterial value is
        // dropped, as Mesa 22.3 drops it (`vbo_exec_Materialfv` masks out
        // `_ColorMaterialBitmask`; measured).
        for &f in faces {
            let keep = |q: GLenum| !self.color_material_tracks(q, f);
            let (amb, dif, spec, emi) = (
                keep(GL_AMBIENT),
                keep(GL_DIFFUSE),
                keep(GL_SPECULAR),
                keep(GL_EMISSION),
            );
            let m = &mut self.state.lighting.material[f];
            match pname {
                GL_AMBIENT if amb => m.ambient = rgba(p),
                GL_DIFFUSE if dif => m.diffuse = rgba(p),
                GL_SPECULAR if spec => m.specular = rgba(p),
                GL_EMISSION if emi => m.emission = rgba(p),
                GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION => {}
                GL_AMBIENT_AND_DIFFUSE => {
                    if amb {
                        m.ambient = rgba(p);
                    }
                    if dif {
                        m.diffuse = rgba(p);
                    }
                }
                GL_SHININESS => m.shininess = p[0],
                // Colour indexes only matter in colour-index mode, which minigl (RGBA) has not.
                GL_COLOR_INDEXES => {}
                _ => {
                    self.set_error(GL_INVALID_ENUM);
                    return;
                }
            }
        }
        self.invalidate();
    }

    /// Whether `GL_COLOR_MATERIAL` is on and tracks parameter `pname` of face `f` (0 front,
    /// 1 back).
    pub(crate) fn color_material_tracks(&self, pname: GLenum, f: usize) -> bool {
        let lm = &self.state.lighting;
        lm.color_material
            && (lm.color_material_mode == pname
                || (lm.color_material_mode == GL_AMBIENT_AND_DIFFUSE
                    && (pname == GL_AMBIENT || pname == GL_DIFFUSE)))
            && match lm.color_material_face {
                GL_FRONT => f == 0,
                GL_BACK => f == 1,
                _ => true,
            }
    }

    /// `glColorMaterial`.
    pub(crate) fn color_material_impl(&mut self, face: GLenum, mode: GLenum) {
        if self.inside_begin_end() {
            return;
        }
        let valid_mode = matches!(
            mode,
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE
        );
        if material_faces(face).is_none() || !valid_mode {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        self.state.lighting.color_material_face = face;
        self.state.lighting.color_material_mode = mode;
        self.apply_color_material(true);
    }

    /// With `GL_COLOR_MATERIAL` on, the current colour is copied into the tracked
    /// material parameters (GL 1.5 section 2.14.3). With `keep_pending`, a parameter
    /// whose glMaterial value is still pending in the immediate-mode vertex format keeps
    /// it, as on Mesa (see `set_enabled`); a colour change always wins (Mesa copies the
    /// pending values first and then applies colour material).
    pub(crate) fn apply_color_material(&mut self, keep_pending: bool) {
        let lm = &self.state.lighting;
        if !lm.color_material {
            return;
        }
        let faces = material_faces(lm.color_material_face).unwrap_or(&[0, 1]);
        let mode = lm.color_material_mode;
        let c = self.state.color;
        let pnames: &[GLenum] = match mode {
            GL_AMBIENT_AND_DIFFUSE => &[GL_AMBIENT, GL_DIFFUSE],
            _ => std::slice::from_ref(&mode),
        };
        for &f in faces {
            for &p in pnames {
                let pending = material_slot(p, f).is_some_and(|(s, _)| self.imm.in_format(s));
                if keep_pending && pending {
                    continue;
                }
                let m = &mut self.state.lighting.material[f];
                match p {
                    GL_AMBIENT => m.ambient = c,
                    GL_DIFFUSE => m.diffuse = c,
                    GL_SPECULAR => m.specular = c,
                    _ => m.emission = c,
                }
            }
        }
        self.invalidate();
    }
}
