//! `impl Exec for Context`: each GL entry point converts its arguments as GL 1.5 Table 2.9
//! and section 2.14 define and calls the context's implementation of that concept
//! ([`super::dispatch`] compiles display lists before this runs).

use super::context::Context;
use super::dispatch::Exec;
use super::immediate::{material_slot, Attr};
use super::query::GetValue;
use crate::gl::*;
use crate::glt::{pname_count, Arg};
use crate::math::Mat4;

/// GL 1.5 Table 2.9: signed byte, short and int to [-1, 1] (`(2c + 1) / (2^b - 1)`),
/// unsigned to [0, 1] (`c / (2^b - 1)`), computed as Mesa's conversion macros compute
/// them (`BYTE_TO_FLOAT`, ...: single precision, except that the int forms multiply
/// by a double reciprocal).
fn byte_to_float(b: i8) -> f32 {
    (2.0 * f32::from(b) + 1.0) * (1.0 / 255.0)
}
fn short_to_float(s: i16) -> f32 {
    (2.0 * f32::from(s) + 1.0) * (1.0 / 65535.0)
}
pub(crate) fn int_to_float(i: i32) -> f32 {
    // `(2.0F * i + 1.0F) * (1.0F / 4294967294.0)`: the sum in float, the product in double.
    (f64::from(2.0 * i as f32 + 1.0) * (1.0 / 4294967294.0)) as f32
}
fn ubyte_to_float(u: u8) -> f32 {
    f32::from(u) / 255.0
}
fn ushort_to_float(u: u16) -> f32 {
    f32::from(u) * (1.0 / 65535.0)
}
fn uint_to_float(u: u32) -> f32 {
    (f64::from(u) * (1.0 / 4294967295.0)) as f32
}

fn mat_f64(m: &[f64; 16]) -> Mat4 {
    m.map(|v| v as f32)
}

impl Context {
    /// `glColor` with `size` components given (3 or 4).
    pub(crate) fn color_attr(&mut self, c: [f32; 4], size: u32) {
        self.note_attr(Attr::Color as usize, size);
        self.state.color = c;
        if self.state.lighting.color_material {
            self.apply_color_material(false);
        }
    }

    fn color_impl(&mut self, c: [f32; 4]) {
        self.color_attr(c, 4);
    }

    fn color3_impl(&mut self, c: [f32; 3]) {
        self.color_attr([c[0], c[1], c[2], 1.0], 3);
    }

    fn normal_impl(&mut self, n: [f32; 3]) {
        self.normal_attr(n);
    }

    /// `glEdgeFlag` (GL 1.5 section 2.6.2): the current edge flag.
    pub(crate) fn edge_flag_impl(&mut self, flag: bool) {
        self.note_attr(Attr::EdgeFlag as usize, 1);
        self.state.edge_flag = flag;
    }

    /// The immediate-mode buffer sees a `glMaterial` as vertex attributes: one per face
    /// and parameter that the call sets (those `GL_COLOR_MATERIAL` tracks are skipped).
    fn material_attrs(&mut self, face: GLenum, pname: GLenum) {
        let faces: &[usize] = match face {
            GL_FRONT => &[0],
            GL_BACK => &[1],
            GL_FRONT_AND_BACK => &[0, 1],
            _ => return,
        };
        let pnames: &[GLenum] = match pname {
            GL_AMBIENT_AND_DIFFUSE => &[GL_AMBIENT, GL_DIFFUSE],
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_SHININESS
            | GL_COLOR_INDEXES => std::slice::from_ref(&pname),
            _ => return,
        };
        let mut slots = Vec::new();
        for &f in faces {
            for &p in pnames {
                if !self.color_material_tracks(p, f) {
                    slots.extend(material_slot(p, f));
                }
            }
        }
        for (slot, n) in slots {
            self.note_attr(slot, n);
        }
    }

    /// The calls a display list compiles for an array draw, executed too in
    /// `GL_COMPILE_AND_EXECUTE` mode. An invalid draw is compiled as itself, so that its
    /// error is raised when the list executes.
    fn compile_draw(&mut self, raw: crate::glt::Call, calls: Option<Vec<crate::glt::Call>>) {
        let calls = calls.unwrap_or_else(|| vec![raw]);
        let execute = self.lists.executes();
        for c in &calls {
            self.lists.compile(c.clone());
        }
        if execute {
            self.lists.depth_enter();
            for c in &calls {
                crate::glt::replay_call(c, self);
            }
            self.lists.depth_leave();
        }
    }

    /// Compiles a `glDrawElements` or `glDrawRangeElements`.
    fn compile_elements(
        &mut self,
        raw: crate::glt::Call,
        mode: GLenum,
        count: i32,
        ty: GLenum,
        indices: &ClientMemory,
    ) {
        match Self::valid_elements(mode, count, ty, indices) {
            Some(idx) => {
                let name = raw.func.name;
                if let Some(calls) = self.draw_calls(name, mode, &idx) {
                    self.compile_draw(raw, Some(calls));
                }
            }
            None => self.compile_draw(raw, None),
        }
    }

    /// The indices of `count` elements from `first`, if the draw is valid.
    fn valid_range(mode: GLenum, first: i32, count: i32) -> Option<Vec<u32>> {
        (mode <= GL_POLYGON && count >= 0 && first >= 0)
            .then(|| (first as u32..(first as u32).saturating_add(count as u32)).collect())
    }

    /// The indices a valid `glDrawElements` reads, if the draw is valid.
    fn valid_elements(
        mode: GLenum,
        count: i32,
        ty: GLenum,
        block: &ClientMemory,
    ) -> Option<Vec<u32>> {
        let size = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => return None,
        };
        if mode > GL_POLYGON || count < 0 {
            return None;
        }
        let bytes = block.get(0, count as usize * size)?;
        Some(
            bytes
                .chunks_exact(size)
                .map(|c| match size {
                    1 => u32::from(c[0]),
                    2 => u32::from(u16::from_ne_bytes([c[0], c[1]])),
                    _ => u32::from_ne_bytes([c[0], c[1], c[2], c[3]]),
                })
                .collect(),
        )
    }

    /// Checks that a `…v` array holds the values `pname` needs; `GL_INVALID_VALUE` if not
    /// (C would read past the array; Rust slices cannot). Unknown pnames pass with one
    /// value so that the call raises GL's own `GL_INVALID_ENUM`.
    fn array_ok(&mut self, func: &str, pname: GLenum, len: usize) -> bool {
        let need = pname_count(func, pname).unwrap_or(1);
        if len < need {
            self.set_error(GL_INVALID_VALUE);
            false
        } else {
            true
        }
    }

    fn write_out<T: Copy>(out: &mut [T], values: &[T]) {
        for (o, v) in out.iter_mut().zip(values) {
            *o = *v;
        }
    }

    fn get_into<T: Copy>(
        &mut self,
        function: &'static str,
        pname: GLenum,
        out: &mut [T],
        conv: impl Fn(&GetValue) -> Vec<T>,
    ) {
        if let Some(v) = self.get_impl(pname, function) {
            Self::write_out(out, &conv(&v));
        }
    }
}

/// Integer light and material colours map linearly to [-1, 1] (GL 1.5 section 2.14.2);
/// other integer parameters convert directly.
fn light_ints(pname: GLenum, p: &[i32]) -> Vec<f32> {
    let colour = matches!(
        pname,
        GL_AMBIENT
            | GL_DIFFUSE
            | GL_SPECULAR
            | GL_EMISSION
            | GL_AMBIENT_AND_DIFFUSE
            | GL_LIGHT_MODEL_AMBIENT
    );
    p.iter()
        .map(|&i| if colour { int_to_float(i) } else { i as f32 })
        .collect()
}

/// `glGetLightiv`/`glGetMaterialiv` values as Mesa converts them: colours by
/// `FLOAT_TO_INT` (`(GLint)(2147483647.0 * c)`), other values truncated toward zero; a
/// value out of `GLint`'s range gives -2^31 (what the conversion yields on x86-64).
fn light_query_ints(v: &[f32], colour: bool) -> Vec<i32> {
    v.iter()
        .map(|&f| {
            let x = if colour {
                2147483647.0 * f64::from(f)
            } else {
                f64::from(f)
            };
            if x.is_nan() || x >= 2147483648.0 || x <= -2147483649.0 {
                i32::MIN
            } else {
                x.trunc() as i32
            }
        })
        .collect()
}

impl Exec for Context {
    fn begin(&mut self, mode: GLenum) {
        self.begin_impl(mode);
    }
    fn end(&mut self) {
        self.end_impl();
    }
    fn vertex2f(&mut self, x: f32, y: f32) {
        self.vertex_impl(x, y, 0.0, 1.0, 2);
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.vertex_impl(x, y, z, 1.0, 3);
    }
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.vertex_impl(x, y, z, w, 4);
    }
    fn vertex2d(&mut self, x: f64, y: f64) {
        self.vertex_impl(x as f32, y as f32, 0.0, 1.0, 2);
    }
    fn vertex3d(&mut self, x: f64, y: f64, z: f64) {
        self.vertex_impl(x as f32, y as f32, z as f32, 1.0, 3);
    }
    fn vertex4d(&mut self, x: f64, y: f64, z: f64, w: f64) {
        self.vertex_impl(x as f32, y as f32, z as f32, w as f32, 4);
    }
    fn vertex2i(&mut self, x: i32, y: i32) {
        self.vertex_impl(x as f32, y as f32, 0.0, 1.0, 2);
    }
    fn vertex3i(&mut self, x: i32, y: i32, z: i32) {
        self.vertex_impl(x as f32, y as f32, z as f32, 1.0, 3);
    }
    fn vertex4i(&mut self, x: i32, y: i32, z: i32, w: i32) {
        self.vertex_impl(x as f32, y as f32, z as f32, w as f32, 4);
    }
    fn vertex2s(&mut self, x: i16, y: i16) {
        self.vertex_impl(f32::from(x), f32::from(y), 0.0, 1.0, 2);
    }
    fn vertex3s(&mut self, x: i16, y: i16, z: i16) {
        self.vertex_impl(f32::from(x), f32::from(y), f32::from(z), 1.0, 3);
    }
    fn vertex4s(&mut self, x: i16, y: i16, z: i16, w: i16) {
        self.vertex_impl(f32::from(x), f32::from(y), f32::from(z), f32::from(w), 4);
    }
    fn vertex2fv(&mut self, v: &[f32; 2]) {
        self.vertex2f(v[0], v[1]);
    }
    fn vertex3fv(&mut self, v: &[f32; 3]) {
        self.vertex3f(v[0], v[1], v[2]);
    }
    fn vertex4fv(&mut self, v: &[f32; 4]) {
        self.vertex4f(v[0], v[1], v[2], v[3]);
    }
    fn vertex2dv(&mut self, v: &[f64; 2]) {
        self.vertex2d(v[0], v[1]);
    }
    fn vertex3dv(&mut self, v: &[f64; 3]) {
        self.vertex3d(v[0], v[1], v[2]);
    }
    fn vertex4dv(&mut self, v: &[f64; 4]) {
        self.vertex4d(v[0], v[1], v[2], v[3]);
    }
    fn vertex2iv(&mut self, v: &[i32; 2]) {
        self.vertex2i(v[0], v[1]);
    }
    fn vertex3iv(&mut self, v: &[i32; 3]) {
        self.vertex3i(v[0], v[1], v[2]);
    }
    fn vertex4iv(&mut self, v: &[i32; 4]) {
        self.vertex4i(v[0], v[1], v[2], v[3]);
    }
    fn vertex2sv(&mut self, v: &[i16; 2]) {
        self.vertex2s(v[0], v[1]);
    }
    fn vertex3sv(&mut self, v: &[i16; 3]) {
        self.vertex3s(v[0], v[1], v[2]);
    }
    fn vertex4sv(&mut self, v: &[i16; 4]) {
        self.vertex4s(v[0], v[1], v[2], v[3]);
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.normal_impl([x, y, z]);
    }
    fn normal3d(&mut self, x: f64, y: f64, z: f64) {
        self.normal_impl([x as f32, y as f32, z as f32]);
    }
    fn normal3b(&mut self, x: i8, y: i8, z: i8) {
        self.normal_impl([byte_to_float(x), byte_to_float(y), byte_to_float(z)]);
    }
    fn normal3s(&mut self, x: i16, y: i16, z: i16) {
        self.normal_impl([short_to_float(x), short_to_float(y), short_to_float(z)]);
    }
    fn normal3i(&mut self, x: i32, y: i32, z: i32) {
        self.normal_impl([int_to_float(x), int_to_float(y), int_to_float(z)]);
    }
    fn normal3fv(&mut self, v: &[f32; 3]) {
        self.normal3f(v[0], v[1], v[2]);
    }
    fn normal3dv(&mut self, v: &[f64; 3]) {
        self.normal3d(v[0], v[1], v[2]);
    }
    fn normal3bv(&mut self, v: &[i8; 3]) {
        self.normal3b(v[0], v[1], v[2]);
    }
    fn normal3sv(&mut self, v: &[i16; 3]) {
        self.normal3s(v[0], v[1], v[2]);
    }
    fn normal3iv(&mut self, v: &[i32; 3]) {
        self.normal3i(v[0], v[1], v[2]);
    }
    fn color3f(&mut self, r: f32, g: f32, b: f32) {
        self.color3_impl([r, g, b]);
    }
    fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.color_impl([r, g, b, a]);
    }
    fn color3d(&mut self, r: f64, g: f64, b: f64) {
        // Mesa stores every glColor3 but glColor3f(v) as four components (ATTR4F with
        // alpha 1, `vbo_attrib_tmp.h`): a vertex-format size that decides its cuts.
        self.color_impl([r as f32, g as f32, b as f32, 1.0]);
    }
    fn color4d(&mut self, r: f64, g: f64, b: f64, a: f64) {
        self.color_impl([r as f32, g as f32, b as f32, a as f32]);
    }
    fn color3ub(&mut self, r: u8, g: u8, b: u8) {
        // Four components, as `color3d`.
        self.color_impl([ubyte_to_float(r), ubyte_to_float(g), ubyte_to_float(b), 1.0]);
    }
    fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8) {
        self.color_impl([
            ubyte_to_float(r),
            ubyte_to_float(g),
            ubyte_to_float(b),
            ubyte_to_float(a),
        ]);
    }
    fn color3fv(&mut self, v: &[f32; 3]) {
        self.color3f(v[0], v[1], v[2]);
    }
    fn color4fv(&mut self, v: &[f32; 4]) {
        self.color4f(v[0], v[1], v[2], v[3]);
    }
    fn color3dv(&mut self, v: &[f64; 3]) {
        self.color3d(v[0], v[1], v[2]);
    }
    fn color4dv(&mut self, v: &[f64; 4]) {
        self.color4d(v[0], v[1], v[2], v[3]);
    }
    fn color3ubv(&mut self, v: &[u8; 3]) {
        self.color3ub(v[0], v[1], v[2]);
    }
    fn color4ubv(&mut self, v: &[u8; 4]) {
        self.color4ub(v[0], v[1], v[2], v[3]);
    }
    fn color3b(&mut self, r: i8, g: i8, b: i8) {
        self.color3_impl([byte_to_float(r), byte_to_float(g), byte_to_float(b)]);
    }
    fn color4b(&mut self, r: i8, g: i8, b: i8, a: i8) {
        self.color_impl([r, g, b, a].map(byte_to_float));
    }
    fn color3s(&mut self, r: i16, g: i16, b: i16) {
        self.color3_impl([short_to_float(r), short_to_float(g), short_to_float(b)]);
    }
    fn color4s(&mut self, r: i16, g: i16, b: i16, a: i16) {
        self.color_impl([r, g, b, a].map(short_to_float));
    }
    fn color3i(&mut self, r: i32, g: i32, b: i32) {
        self.color3_impl([int_to_float(r), int_to_float(g), int_to_float(b)]);
    }
    fn color4i(&mut self, r: i32, g: i32, b: i32, a: i32) {
        self.color_impl([r, g, b, a].map(int_to_float));
    }
    fn color3us(&mut self, r: u16, g: u16, b: u16) {
        self.color3_impl([ushort_to_float(r), ushort_to_float(g), ushort_to_float(b)]);
    }
    fn color4us(&mut self, r: u16, g: u16, b: u16, a: u16) {
        self.color_impl([r, g, b, a].map(ushort_to_float));
    }
    fn color3ui(&mut self, r: u32, g: u32, b: u32) {
        self.color3_impl([uint_to_float(r), uint_to_float(g), uint_to_float(b)]);
    }
    fn color4ui(&mut self, r: u32, g: u32, b: u32, a: u32) {
        self.color_impl([r, g, b, a].map(uint_to_float));
    }
    fn color3bv(&mut self, v: &[i8; 3]) {
        self.color3b(v[0], v[1], v[2]);
    }
    fn color4bv(&mut self, v: &[i8; 4]) {
        self.color4b(v[0], v[1], v[2], v[3]);
    }
    fn color3sv(&mut self, v: &[i16; 3]) {
        self.color3s(v[0], v[1], v[2]);
    }
    fn color4sv(&mut self, v: &[i16; 4]) {
        self.color4s(v[0], v[1], v[2], v[3]);
    }
    fn color3iv(&mut self, v: &[i32; 3]) {
        self.color3i(v[0], v[1], v[2]);
    }
    fn color4iv(&mut self, v: &[i32; 4]) {
        self.color4i(v[0], v[1], v[2], v[3]);
    }
    fn color3usv(&mut self, v: &[u16; 3]) {
        self.color3us(v[0], v[1], v[2]);
    }
    fn color4usv(&mut self, v: &[u16; 4]) {
        self.color4us(v[0], v[1], v[2], v[3]);
    }
    fn color3uiv(&mut self, v: &[u32; 3]) {
        self.color3ui(v[0], v[1], v[2]);
    }
    fn color4uiv(&mut self, v: &[u32; 4]) {
        self.color4ui(v[0], v[1], v[2], v[3]);
    }
    fn rects(&mut self, x1: i16, y1: i16, x2: i16, y2: i16) {
        self.rect_impl([x1, y1, x2, y2].map(f32::from));
    }
    fn recti(&mut self, x1: i32, y1: i32, x2: i32, y2: i32) {
        self.rect_impl([x1, y1, x2, y2].map(|v| v as f32));
    }
    fn rectf(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        self.rect_impl([x1, y1, x2, y2]);
    }
    fn rectd(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) {
        self.rect_impl([x1, y1, x2, y2].map(|v| v as f32));
    }
    fn rectsv(&mut self, v1: &[i16; 2], v2: &[i16; 2]) {
        self.rects(v1[0], v1[1], v2[0], v2[1]);
    }
    fn rectiv(&mut self, v1: &[i32; 2], v2: &[i32; 2]) {
        self.recti(v1[0], v1[1], v2[0], v2[1]);
    }
    fn rectfv(&mut self, v1: &[f32; 2], v2: &[f32; 2]) {
        self.rectf(v1[0], v1[1], v2[0], v2[1]);
    }
    fn rectdv(&mut self, v1: &[f64; 2], v2: &[f64; 2]) {
        self.rectd(v1[0], v1[1], v2[0], v2[1]);
    }
    fn matrix_mode(&mut self, mode: GLenum) {
        self.matrix_mode_impl(mode);
    }
    fn load_identity(&mut self) {
        self.load_identity_impl();
    }
    fn load_matrixf(&mut self, m: &[f32; 16]) {
        self.load_matrix_impl(*m);
    }
    fn load_matrixd(&mut self, m: &[f64; 16]) {
        self.load_matrix_impl(mat_f64(m));
    }
    fn mult_matrixf(&mut self, m: &[f32; 16]) {
        self.mult_matrix_impl(*m);
    }
    fn mult_matrixd(&mut self, m: &[f64; 16]) {
        self.mult_matrix_impl(mat_f64(m));
    }
    fn push_matrix(&mut self) {
        self.push_matrix_impl();
    }
    fn pop_matrix(&mut self) {
        self.pop_matrix_impl();
    }
    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        self.with_matrix(|m| m.translate(x, y, z));
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.translatef(x as f32, y as f32, z as f32);
    }
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.rotate_impl(angle, x, y, z);
    }
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        self.rotate_impl(angle as f32, x as f32, y as f32, z as f32);
    }
    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        self.with_matrix(|m| m.scale(x, y, z));
    }
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        self.scalef(x as f32, y as f32, z as f32);
    }
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        self.frustum_impl(left, right, bottom, top, near, far);
    }
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        self.ortho_impl(left, right, bottom, top, near, far);
    }
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.viewport_impl(x, y, width, height);
    }
    fn depth_range(&mut self, near: f64, far: f64) {
        self.depth_range_impl(near, far);
    }
    fn clip_plane(&mut self, plane: GLenum, equation: &[f64; 4]) {
        self.clip_plane_impl(plane, *equation);
    }
    fn lightf(&mut self, light: GLenum, pname: GLenum, param: f32) {
        if pname_count("glLightf", pname).is_some_and(|n| n > 1) {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        self.light_impl(light, pname, &[param]);
    }
    fn lighti(&mut self, light: GLenum, pname: GLenum, param: i32) {
        self.lightf(light, pname, param as f32);
    }
    fn lightfv(&mut self, light: GLenum, pname: GLenum, params: &[f32]) {
        if self.array_ok("glLightfv", pname, params.len()) {
            self.light_impl(light, pname, params);
        }
    }
    fn lightiv(&mut self, light: GLenum, pname: GLenum, params: &[i32]) {
        if self.array_ok("glLightiv", pname, params.len()) {
            self.light_impl(light, pname, &light_ints(pname, params));
        }
    }
    fn light_modelf(&mut self, pname: GLenum, param: f32) {
        if pname == GL_LIGHT_MODEL_AMBIENT {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        self.light_model_impl(pname, &[param]);
    }
    fn light_modeli(&mut self, pname: GLenum, param: i32) {
        self.light_modelf(pname, param as f32);
    }
    fn light_modelfv(&mut self, pname: GLenum, params: &[f32]) {
        if self.array_ok("glLightModelfv", pname, params.len()) {
            self.light_model_impl(pname, params);
        }
    }
    fn light_modeliv(&mut self, pname: GLenum, params: &[i32]) {
        if self.array_ok("glLightModeliv", pname, params.len()) {
            self.light_model_impl(pname, &light_ints(pname, params));
        }
    }
    fn materialf(&mut self, face: GLenum, pname: GLenum, param: f32) {
        if pname != GL_SHININESS {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        self.material_attrs(face, pname);
        self.material_impl(face, pname, &[param]);
    }
    fn materiali(&mut self, face: GLenum, pname: GLenum, param: i32) {
        self.materialf(face, pname, param as f32);
    }
    fn materialfv(&mut self, face: GLenum, pname: GLenum, params: &[f32]) {
        if self.array_ok("glMaterialfv", pname, params.len()) {
            self.material_attrs(face, pname);
            self.material_impl(face, pname, params);
        }
    }
    fn materialiv(&mut self, face: GLenum, pname: GLenum, params: &[i32]) {
        if self.array_ok("glMaterialiv", pname, params.len()) {
            self.material_attrs(face, pname);
            self.material_impl(face, pname, &light_ints(pname, params));
        }
    }
    fn color_material(&mut self, face: GLenum, mode: GLenum) {
        self.color_material_impl(face, mode);
    }
    fn shade_model(&mut self, mode: GLenum) {
        self.shade_model_impl(mode);
    }
    fn point_size(&mut self, size: f32) {
        self.point_size_impl(size);
    }
    fn line_width(&mut self, width: f32) {
        self.line_width_impl(width);
    }
    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        self.line_stipple_impl(factor, pattern);
    }
    fn polygon_stipple(&mut self, mask: &[u8; 128]) {
        self.polygon_stipple_impl(mask);
    }
    fn get_polygon_stipple(&mut self, mask: &mut [u8; 128]) {
        self.get_polygon_stipple_impl(mask);
    }
    fn cull_face(&mut self, mode: GLenum) {
        self.cull_face_impl(mode);
    }
    fn front_face(&mut self, mode: GLenum) {
        self.front_face_impl(mode);
    }
    fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        self.polygon_mode_impl(face, mode);
    }
    fn polygon_offset(&mut self, factor: f32, units: f32) {
        self.polygon_offset_impl(factor, units);
    }
    fn hint(&mut self, target: GLenum, mode: GLenum) {
        self.hint_impl(target, mode);
    }
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.scissor_impl(x, y, width, height);
    }
    fn depth_func(&mut self, func: GLenum) {
        self.depth_func_impl(func);
    }
    fn depth_mask(&mut self, flag: GLboolean) {
        self.depth_mask_impl(flag);
    }
    fn alpha_func(&mut self, func: GLenum, reference: f32) {
        self.alpha_func_impl(func, reference);
    }
    fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum) {
        self.blend_func_impl([sfactor, dfactor, sfactor, dfactor]);
    }
    fn blend_func_separate(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_a: GLenum,
        dst_a: GLenum,
    ) {
        self.blend_func_impl([src_rgb, dst_rgb, src_a, dst_a]);
    }
    fn blend_equation(&mut self, mode: GLenum) {
        self.blend_equation_impl(mode);
    }
    fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.blend_color_impl([r, g, b, a]);
    }
    fn logic_op(&mut self, opcode: GLenum) {
        self.logic_op_impl(opcode);
    }
    fn draw_buffer(&mut self, mode: GLenum) {
        self.draw_buffer_impl(mode);
    }
    fn read_buffer(&mut self, mode: GLenum) {
        self.read_buffer_impl(mode);
    }
    fn color_mask(&mut self, r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
        self.color_mask_impl(r, g, b, a);
    }
    fn clear(&mut self, mask: GLbitfield) {
        self.clear_impl(mask);
    }
    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.clear_color_impl(r, g, b, a);
    }
    fn clear_depth(&mut self, depth: f64) {
        self.clear_depth_impl(depth);
    }
    fn pixel_storei(&mut self, pname: GLenum, param: i32) {
        self.pixel_store_impl(pname, param);
    }
    fn pixel_storef(&mut self, pname: GLenum, param: f32) {
        // Mesa: glPixelStorei(pname, lroundf(param)), the long truncated to a GLint.
        let rounded = if param.is_nan() || param.abs() >= 9.2e18 {
            i64::MIN
        } else {
            param.round() as i64
        };
        self.pixel_store_impl(pname, rounded as i32);
    }
    fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &mut [u8],
    ) {
        self.read_pixels_impl(x, y, width, height, format, ty, pixels);
    }
    fn flush(&mut self) {
        // GL 1.5 section 5.5: glFlush and glFinish complete the commands issued so far.
        if !self.inside_begin_end() {
            self.fb.flush();
        }
    }
    fn finish(&mut self) {
        if !self.inside_begin_end() {
            self.fb.flush();
        }
    }
    fn push_attrib(&mut self, mask: GLbitfield) {
        self.push_attrib_impl(mask);
    }
    fn pop_attrib(&mut self) {
        self.pop_attrib_impl();
    }
    fn enable(&mut self, cap: GLenum) {
        self.set_enabled(cap, true);
    }
    fn disable(&mut self, cap: GLenum) {
        self.set_enabled(cap, false);
    }
    fn is_enabled(&mut self, cap: GLenum) -> GLboolean {
        GLboolean::from(self.is_enabled_impl(cap))
    }
    fn get_error(&mut self) -> GLenum {
        self.get_error_impl()
    }
    fn get_string(&mut self, name: GLenum) -> Option<String> {
        self.get_string_impl(name).map(str::to_string)
    }
    fn get_floatv(&mut self, pname: GLenum, params: &mut [f32]) {
        self.get_into("glGetFloatv", pname, params, |v| {
            v.floats().iter().map(|&f| f as f32).collect()
        });
    }
    fn get_doublev(&mut self, pname: GLenum, params: &mut [f64]) {
        self.get_into("glGetDoublev", pname, params, |v| v.floats());
    }
    fn get_integerv(&mut self, pname: GLenum, params: &mut [i32]) {
        self.get_into("glGetIntegerv", pname, params, |v| {
            v.ints().iter().map(|&i| i as i32).collect()
        });
    }
    fn get_booleanv(&mut self, pname: GLenum, params: &mut [GLboolean]) {
        self.get_into("glGetBooleanv", pname, params, |v| {
            v.bools().iter().map(|&b| GLboolean::from(b)).collect()
        });
    }
    fn get_lightfv(&mut self, light: GLenum, pname: GLenum, params: &mut [f32]) {
        if let Some(v) = self.get_light_impl(light, pname) {
            Self::write_out(params, &v);
        }
    }
    fn get_materialfv(&mut self, face: GLenum, pname: GLenum, params: &mut [f32]) {
        if let Some(v) = self.get_material_impl(face, pname) {
            Self::write_out(params, &v);
        }
    }
    fn get_lightiv(&mut self, light: GLenum, pname: GLenum, params: &mut [i32]) {
        if let Some(v) = self.get_light_impl(light, pname) {
            let colour = matches!(pname, GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR);
            Self::write_out(params, &light_query_ints(&v, colour));
        }
    }
    fn get_materialiv(&mut self, face: GLenum, pname: GLenum, params: &mut [i32]) {
        if let Some(v) = self.get_material_impl(face, pname) {
            let ints: Vec<i32> = if matches!(pname, GL_SHININESS | GL_COLOR_INDEXES) {
                // Mesa: lroundf, the long truncated to a GLint.
                v.iter().map(|&f| f.round() as i64 as i32).collect()
            } else {
                light_query_ints(&v, true)
            };
            Self::write_out(params, &ints);
        }
    }
    fn get_clip_plane(&mut self, plane: GLenum, equation: &mut [f64; 4]) {
        if let Some(v) = self.get_clip_plane_impl(plane) {
            *equation = v;
        }
    }
    fn tex_coord2f(&mut self, s: f32, t: f32) {
        // GL 1.5 section 2.7: glTexCoord2 sets r = 0 and q = 1. Allowed between
        // Begin and End; without texturing the coordinates do not reach a fragment.
        self.state.tex_coord = [s, t, 0.0, 1.0];
    }
    fn edge_flag(&mut self, flag: GLboolean) {
        self.edge_flag_impl(flag != 0);
    }
    fn edge_flagv(&mut self, flag: &[GLboolean; 1]) {
        self.edge_flag_impl(flag[0] != 0);
    }
    fn vertex_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
        self.vertex_pointer_impl(size, ty, stride, pointer);
    }
    fn normal_pointer(&mut self, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
        self.normal_pointer_impl(ty, stride, pointer);
    }
    fn color_pointer(&mut self, size: GLint, ty: GLenum, stride: GLsizei, pointer: &ClientMemory) {
        self.color_pointer_impl(size, ty, stride, pointer);
    }
    fn edge_flag_pointer(&mut self, stride: GLsizei, pointer: &ClientMemory) {
        self.edge_flag_pointer_impl(stride, pointer);
    }
    fn tex_coord_pointer(
        &mut self,
        size: GLint,
        ty: GLenum,
        stride: GLsizei,
        pointer: &ClientMemory,
    ) {
        self.tex_coord_pointer_impl(size, ty, stride, pointer);
    }
    fn enable_client_state(&mut self, array: GLenum) {
        self.client_state_impl(array, true);
    }
    fn disable_client_state(&mut self, array: GLenum) {
        self.client_state_impl(array, false);
    }
    fn array_element(&mut self, i: GLint) {
        if self.lists.recording() {
            let raw = crate::glt::make_call("glArrayElement", vec![Arg::Int(i64::from(i))]);
            let mut calls = Vec::new();
            let ok = i >= 0 && self.element_calls("glArrayElement", i as usize, &mut calls);
            if ok || i < 0 {
                self.compile_draw(raw.expect("modelled"), ok.then_some(calls));
            }
            return;
        }
        self.array_element_impl(i);
    }
    fn draw_arrays(&mut self, mode: GLenum, first: GLint, count: GLsizei) {
        if self.lists.recording() {
            let args = vec![
                Arg::Int(i64::from(mode)),
                Arg::Int(i64::from(first)),
                Arg::Int(i64::from(count)),
            ];
            let raw = crate::glt::make_call("glDrawArrays", args).expect("modelled");
            match Self::valid_range(mode, first, count) {
                Some(idx) => {
                    if let Some(calls) = self.draw_calls("glDrawArrays", mode, &idx) {
                        self.compile_draw(raw, Some(calls));
                    }
                }
                None => self.compile_draw(raw, None),
            }
            return;
        }
        self.draw_arrays_impl(mode, first, count);
    }
    fn draw_elements(&mut self, mode: GLenum, count: GLsizei, ty: GLenum, indices: &ClientMemory) {
        if self.lists.recording() {
            let args = vec![
                Arg::Int(i64::from(mode)),
                Arg::Int(i64::from(count)),
                Arg::Int(i64::from(ty)),
                Arg::Memory(indices.clone()),
            ];
            let raw = crate::glt::make_call("glDrawElements", args).expect("modelled");
            self.compile_elements(raw, mode, count, ty, indices);
            return;
        }
        self.draw_elements_impl("glDrawElements", mode, count, ty, indices, None);
    }
    fn draw_range_elements(
        &mut self,
        mode: GLenum,
        start: GLuint,
        end: GLuint,
        count: GLsizei,
        ty: GLenum,
        indices: &ClientMemory,
    ) {
        if self.lists.recording() {
            let args = vec![
                Arg::Int(i64::from(mode)),
                Arg::Int(i64::from(start)),
                Arg::Int(i64::from(end)),
                Arg::Int(i64::from(count)),
                Arg::Int(i64::from(ty)),
                Arg::Memory(indices.clone()),
            ];
            let raw = crate::glt::make_call("glDrawRangeElements", args).expect("modelled");
            if end < start {
                self.compile_draw(raw, None);
            } else {
                self.compile_elements(raw, mode, count, ty, indices);
            }
            return;
        }
        self.draw_range_elements_impl(mode, start, end, count, ty, indices);
    }
    fn multi_draw_arrays(
        &mut self,
        mode: GLenum,
        first: &[GLint],
        count: &[GLsizei],
        drawcount: GLsizei,
    ) {
        if self.lists.recording() && drawcount >= 0 {
            let n = drawcount as usize;
            if first.len() >= n && count.len() >= n && count[..n].iter().all(|&c| c >= 0) {
                for k in 0..n {
                    self.draw_arrays(mode, first[k], count[k]);
                }
                return;
            }
        }
        if self.lists.recording() {
            let args = vec![
                Arg::Int(i64::from(mode)),
                Arg::Array(first.iter().map(|&v| f64::from(v)).collect()),
                Arg::Array(count.iter().map(|&v| f64::from(v)).collect()),
                Arg::Int(i64::from(drawcount)),
            ];
            let raw = crate::glt::make_call("glMultiDrawArrays", args).expect("modelled");
            self.compile_draw(raw, None);
            return;
        }
        self.multi_draw_arrays_impl(mode, first, count, drawcount);
    }
    fn multi_draw_elements(
        &mut self,
        mode: GLenum,
        count: &[GLsizei],
        ty: GLenum,
        indices: &[ClientMemory],
        drawcount: GLsizei,
    ) {
        if self.lists.recording() && drawcount >= 0 {
            let n = drawcount as usize;
            if count.len() >= n && indices.len() >= n && count[..n].iter().all(|&c| c >= 0) {
                for k in 0..n {
                    self.draw_elements(mode, count[k], ty, &indices[k]);
                }
                return;
            }
        }
        if self.lists.recording() {
            let args = vec![
                Arg::Int(i64::from(mode)),
                Arg::Array(count.iter().map(|&v| f64::from(v)).collect()),
                Arg::Int(i64::from(ty)),
                Arg::Memories(indices.to_vec()),
                Arg::Int(i64::from(drawcount)),
            ];
            let raw = crate::glt::make_call("glMultiDrawElements", args).expect("modelled");
            self.compile_draw(raw, None);
            return;
        }
        self.multi_draw_elements_impl(mode, count, ty, indices, drawcount);
    }
    fn interleaved_arrays(&mut self, format: GLenum, stride: GLsizei, pointer: &ClientMemory) {
        self.interleaved_arrays_impl(format, stride, pointer);
    }
    fn push_client_attrib(&mut self, mask: GLbitfield) {
        self.push_client_attrib_impl(mask);
    }
    fn pop_client_attrib(&mut self) {
        self.pop_client_attrib_impl();
    }
    fn new_list(&mut self, list: GLuint, mode: GLenum) {
        self.new_list_impl(list, mode);
    }
    fn end_list(&mut self) {
        self.end_list_impl();
    }
    fn call_list(&mut self, list: GLuint) {
        self.call_list_impl(list);
    }
    fn call_lists(&mut self, n: GLsizei, ty: GLenum, lists: &ClientMemory) {
        self.call_lists_impl(n, ty, lists);
    }
    fn list_base(&mut self, base: GLuint) {
        self.list_base_impl(base);
    }
    fn gen_lists(&mut self, range: GLsizei) -> GLuint {
        self.gen_lists_impl(range)
    }
    fn delete_lists(&mut self, list: GLuint, range: GLsizei) {
        self.delete_lists_impl(list, range);
    }
    fn is_list(&mut self, list: GLuint) -> GLboolean {
        GLboolean::from(self.is_list_impl(list))
    }
}
