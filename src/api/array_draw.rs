//! Drawing from vertex arrays (GL 1.5 section 2.8): `glArrayElement`, `glDrawArrays`,
//! `glDrawElements`, `glDrawRangeElements`, `glMultiDrawArrays`, `glMultiDrawElements`.
//!
//! GL defines each draw as the immediate-mode calls it stands for: `glArrayElement(i)`
//! is the edge flag, normal, colour and vertex of element `i`, and `glDrawArrays` is
//! `glBegin`, one `glArrayElement` per element, `glEnd`. minigl runs them that way, with
//! two differences Mesa 22.3 makes and minigl follows:
//! - `glArrayElement` converts integer components as the immediate-mode calls do
//!   (`glColor3bv`: `(2c + 1) / 255`); a real draw fetches them as llvmpipe's vertex fetch
//!   does, by the normalized-format rule of later GL (`max(c / 127, -1)` for signed bytes).
//! - A draw leaves the current colour, normal, edge flag and material as they were
//!   (GL 1.5 leaves them undefined for the enabled arrays); `glArrayElement` sets them.
//!
//! A draw is one draw for the pipeline (its per-draw decisions span all its vertices);
//! one that would read past the end of an array's block draws nothing
//! ([`Context::memory_error`]).

use super::context::{Context, MemoryError};
use super::immediate::Attr;
use super::vertex_array::ArrayPointer;
use crate::gl::*;
use crate::glt::{Arg, Call};
use crate::pipeline;

/// How integer array components become floats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Conv {
    /// As the immediate-mode calls convert (`glArrayElement`, display-list compilation).
    Immediate,
    /// As llvmpipe's vertex fetch converts (`glDrawArrays` and the other draws).
    Fetch,
}

/// A half float's value.
fn half(bits: u16) -> f32 {
    let sign = if bits & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = i32::from((bits >> 10) & 0x1F);
    let man = f32::from(bits & 0x3FF);
    match exp {
        0 => sign * man * (2f32).powi(-24),
        31 if man == 0.0 => sign * f32::INFINITY,
        31 => f32::NAN,
        _ => sign * (1.0 + man / 1024.0) * (2f32).powi(exp - 15),
    }
}

/// Component `k` of an element's bytes as a float. `normalized` components map
/// integers to [0, 1] or [-1, 1].
fn component(bytes: &[u8], ty: GLenum, k: usize, normalized: bool, conv: Conv) -> f32 {
    let b = |n: usize| &bytes[k * n..k * n + n];
    match ty {
        GL_FLOAT => f32::from_ne_bytes(b(4).try_into().expect("4 bytes")),
        GL_DOUBLE => f64::from_ne_bytes(b(8).try_into().expect("8 bytes")) as f32,
        GL_HALF_FLOAT => half(u16::from_ne_bytes(b(2).try_into().expect("2 bytes"))),
        GL_UNSIGNED_BYTE => {
            let v = b(1)[0];
            if normalized {
                match conv {
                    Conv::Immediate => f32::from(v) / 255.0,
                    Conv::Fetch => f32::from(v) * (1.0 / 255.0),
                }
            } else {
                f32::from(v)
            }
        }
        GL_BYTE => {
            let v = b(1)[0] as i8;
            match (normalized, conv) {
                (false, _) => f32::from(v),
                (true, Conv::Immediate) => (2.0 * f32::from(v) + 1.0) * (1.0 / 255.0),
                (true, Conv::Fetch) => (f32::from(v) * (1.0 / 127.0)).max(-1.0),
            }
        }
        GL_UNSIGNED_SHORT => {
            let v = u16::from_ne_bytes(b(2).try_into().expect("2 bytes"));
            if normalized {
                f32::from(v) * (1.0 / 65535.0)
            } else {
                f32::from(v)
            }
        }
        GL_SHORT => {
            let v = i16::from_ne_bytes(b(2).try_into().expect("2 bytes"));
            match (normalized, conv) {
                (false, _) => f32::from(v),
                (true, Conv::Immediate) => (2.0 * f32::from(v) + 1.0) * (1.0 / 65535.0),
                (true, Conv::Fetch) => (f32::from(v) * (1.0 / 32767.0)).max(-1.0),
            }
        }
        GL_UNSIGNED_INT => {
            let v = u32::from_ne_bytes(b(4).try_into().expect("4 bytes"));
            if normalized {
                (f64::from(v) / 4294967295.0) as f32
            } else {
                v as f32
            }
        }
        GL_INT => {
            let v = i32::from_ne_bytes(b(4).try_into().expect("4 bytes"));
            match (normalized, conv) {
                (false, _) => v as f32,
                (true, Conv::Immediate) => ((2.0 * f64::from(v) + 1.0) / 4294967295.0) as f32,
                (true, Conv::Fetch) => ((f64::from(v) / 2147483647.0) as f32).max(-1.0),
            }
        }
        _ => 0.0,
    }
}

/// Element `i` of `a` as up to four floats with GL's defaults (0, 0, 0, 1) for the
/// components it does not have; `None` when the element is outside its block.
fn fetch(a: &ArrayPointer, i: usize, normalized: bool, conv: Conv) -> Option<[f32; 4]> {
    let bytes = a.element(i)?;
    let mut out = [0.0, 0.0, 0.0, 1.0];
    for (k, o) in out.iter_mut().enumerate().take(a.size as usize) {
        *o = component(bytes, a.ty, k, normalized, conv);
    }
    Some(out)
}

/// The attribute values of one array element.
#[derive(Clone, Copy, Debug)]
struct Element {
    edge: Option<bool>,
    normal: Option<[f32; 3]>,
    color: Option<([f32; 4], u32)>,
    vertex: Option<([f32; 4], u32)>,
}

/// Largest number of vertices one array draw holds in memory at once.
const MAX_DRAW_VERTICES: usize = 1 << 24;

impl Context {
    /// Element `i` of the enabled arrays, or `None` when one of them does not hold it.
    fn element(&self, i: usize, conv: Conv) -> Option<Element> {
        let a = &self.client.arrays;
        let mut e = Element {
            edge: None,
            normal: None,
            color: None,
            vertex: None,
        };
        if a.edge_flag.enabled {
            e.edge = Some(a.edge_flag.element(i)?[0] != 0);
        }
        if a.tex_coord.enabled {
            a.tex_coord.element(i)?;
        }
        if a.normal.enabled {
            let n = fetch(&a.normal, i, true, conv)?;
            e.normal = Some([n[0], n[1], n[2]]);
        }
        if a.color.enabled {
            e.color = Some((fetch(&a.color, i, true, conv)?, a.color.size as u32));
        }
        if a.vertex.enabled {
            e.vertex = Some((fetch(&a.vertex, i, false, conv)?, a.vertex.size as u32));
        }
        Some(e)
    }

    /// Records that `function` would read past the end of its client memory; the call
    /// is ignored with `GL_INVALID_OPERATION`.
    fn overrun(&mut self, function: &'static str, index: usize) {
        self.set_error(GL_INVALID_OPERATION);
        if self.memory_error.is_none() {
            let ends: Vec<String> = self
                .client
                .arrays
                .enabled()
                .filter(|(_, a)| a.element(index).is_none())
                .map(|(cap, a)| {
                    format!(
                        "{} holds {} bytes",
                        enum_name(cap).unwrap_or("an array"),
                        a.memory.len()
                    )
                })
                .collect();
            self.memory_error = Some(MemoryError {
                function,
                detail: format!("element {index} is past the end ({})", ends.join(", ")),
            });
        }
    }

    /// Packed or half-float arrays are accepted as state; drawing from packed ones is
    /// outside the modelled subset.
    fn arrays_modelled(&mut self, function: &'static str) -> bool {
        let packed =
            self.client.arrays.enabled().find(|(_, a)| {
                matches!(a.ty, GL_INT_2_10_10_10_REV | GL_UNSIGNED_INT_2_10_10_10_REV)
            });
        if let Some((cap, _)) = packed {
            let what = format!("{} of a packed type", enum_name(cap).unwrap_or("?"));
            self.set_unmodelled(function, what);
            return false;
        }
        true
    }

    /// `glArrayElement(i)`: the immediate-mode calls of element `i`.
    pub(crate) fn array_element_impl(&mut self, i: i32) {
        if i < 0 {
            // GL defines no error: element -1 is before every array's first byte.
            self.set_error(GL_INVALID_OPERATION);
            self.memory_error.get_or_insert(MemoryError {
                function: "glArrayElement",
                detail: format!("element {i} is before the start of the arrays"),
            });
            return;
        }
        if !self.arrays_modelled("glArrayElement") {
            return;
        }
        let Some(e) = self.element(i as usize, Conv::Immediate) else {
            self.overrun("glArrayElement", i as usize);
            return;
        };
        if let Some(f) = e.edge {
            self.edge_flag_impl(f);
        }
        if let Some(n) = e.normal {
            self.normal_attr(n);
        }
        if let Some((c, size)) = e.color {
            self.color_attr(c, size);
        }
        if let Some((v, size)) = e.vertex {
            self.vertex_impl(v[0], v[1], v[2], v[3], size);
        }
    }

    /// The checks every array draw makes first, in Mesa's order
    /// (`validate_draw_arrays`, `_mesa_valid_prim_mode`).
    fn draw_ok(&mut self, mode: GLenum, count: i32) -> bool {
        if self.inside_begin_end() {
            return false;
        }
        if count < 0 {
            self.set_error(GL_INVALID_VALUE);
            return false;
        }
        if mode > GL_POLYGON {
            self.set_error(GL_INVALID_ENUM);
            return false;
        }
        true
    }

    /// Draws elements `indices` of the enabled arrays as one primitive `mode`.
    fn draw_indices(
        &mut self,
        function: &'static str,
        mode: GLenum,
        indices: &[u32],
        indexed: bool,
    ) {
        let Some(max) = indices.iter().copied().max() else {
            return;
        };
        if !self.client.arrays.reads_fit(max as usize) {
            self.overrun(function, max as usize);
            return;
        }
        if !self.client.arrays.vertex.enabled || !self.arrays_modelled(function) {
            // Without a vertex array nothing is drawn (section 2.8: no glVertex call).
            return;
        }
        if indices.len() > MAX_DRAW_VERTICES {
            self.set_error(GL_OUT_OF_MEMORY);
            return;
        }
        let (color, normal, edge) = (self.state.color, self.state.normal, self.state.edge_flag);
        let material = self.state.lighting.material;
        let mut verts = Vec::with_capacity(indices.len());
        for &i in indices {
            let e = self
                .element(i as usize, Conv::Fetch)
                .expect("every element up to the largest index fits");
            if let Some(n) = e.normal {
                self.state.normal = n;
            }
            if let Some((c, _)) = e.color {
                self.state.color = c;
                if self.state.lighting.color_material {
                    self.apply_color_material(false);
                }
            }
            if let Some((v, _)) = e.vertex {
                verts.push(self.process_vertex(v));
            }
        }
        self.state.analyse_matrices();
        let ds = self.draw_state();
        if indexed && mode == GL_QUADS && ds.fill == [pipeline::FillMode::Fill; 2] {
            // Mesa draws indexed quads as the triangles p0 p1 p3 and p1 p2 p3 (measured:
            // glDrawElements splits every quad along p1-p3, glDrawArrays as immediate
            // mode does); the last vertex stays provoking.
            let tris: Vec<_> = verts
                .chunks_exact(4)
                .flat_map(|q| [q[0], q[1], q[3], q[1], q[2], q[3]])
                .collect();
            pipeline::draw(&mut self.fb, &ds, GL_TRIANGLES, &tris);
        } else {
            pipeline::draw(&mut self.fb, &ds, mode, &verts);
        }
        self.state.color = color;
        self.state.normal = normal;
        self.state.edge_flag = edge;
        if self.state.lighting.material != material {
            self.state.lighting.material = material;
            self.invalidate();
        }
    }

    /// `glDrawArrays`.
    pub(crate) fn draw_arrays_impl(&mut self, mode: GLenum, first: i32, count: i32) {
        if !self.draw_ok(mode, count) {
            return;
        }
        if first < 0 && count > 0 {
            // GL 1.5 defines no error (Mesa 22.3 raises none): the elements before
            // element 0 are before every array's first byte.
            self.set_error(GL_INVALID_OPERATION);
            self.memory_error.get_or_insert(MemoryError {
                function: "glDrawArrays",
                detail: format!("element {first} is before the start of the arrays"),
            });
            return;
        }
        let first = first.max(0);
        let Some(end) = (first as u32).checked_add(count as u32) else {
            self.overrun("glDrawArrays", u32::MAX as usize);
            return;
        };
        let indices: Vec<u32> = (first as u32..end).collect();
        self.draw_indices("glDrawArrays", mode, &indices, false);
    }

    /// `glDrawElements`, and `glDrawRangeElements` with its `end`: GL may read the
    /// arrays up to `end` (clamped to the index type's range, as Mesa clamps it), so the
    /// arrays must hold element `end` too.
    pub(crate) fn draw_elements_impl(
        &mut self,
        function: &'static str,
        mode: GLenum,
        count: i32,
        ty: GLenum,
        indices: &ClientMemory,
        end: Option<u32>,
    ) {
        if !self.draw_ok(mode, count) {
            return;
        }
        let Some(idx) = self.read_indices(function, count, ty, indices) else {
            return;
        };
        if let (Some(end), false) = (end, idx.is_empty()) {
            let end = match ty {
                GL_UNSIGNED_BYTE => end.min(0xFF),
                GL_UNSIGNED_SHORT => end.min(0xFFFF),
                _ => end,
            } as usize;
            if !self.client.arrays.reads_fit(end) {
                self.overrun(function, end);
                return;
            }
        }
        self.draw_indices(function, mode, &idx, true);
    }

    /// The `count` indices of type `ty` in `block`; `None` after an error.
    fn read_indices(
        &mut self,
        function: &'static str,
        count: i32,
        ty: GLenum,
        block: &ClientMemory,
    ) -> Option<Vec<u32>> {
        let size = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        };
        let n = count as usize;
        let Some(bytes) = block.get(0, n * size) else {
            self.set_error(GL_INVALID_OPERATION);
            self.memory_error.get_or_insert(MemoryError {
                function,
                detail: format!(
                    "{n} indices of {size} bytes need {} bytes; the block holds {}",
                    n * size,
                    block.len()
                ),
            });
            return None;
        };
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

    /// `glDrawRangeElements`: `end < start` is `GL_INVALID_VALUE`.
    pub(crate) fn draw_range_elements_impl(
        &mut self,
        mode: GLenum,
        start: u32,
        end: u32,
        count: i32,
        ty: GLenum,
        indices: &ClientMemory,
    ) {
        if end < start {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        self.draw_elements_impl("glDrawRangeElements", mode, count, ty, indices, Some(end));
    }

    /// `glMultiDrawArrays`: one `glDrawArrays` per entry.
    pub(crate) fn multi_draw_arrays_impl(
        &mut self,
        mode: GLenum,
        first: &[i32],
        count: &[i32],
        n: i32,
    ) {
        if n < 0 || first.len() < n as usize || count.len() < n as usize {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        if count[..n as usize].iter().any(|&c| c < 0) {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        for k in 0..n as usize {
            self.draw_arrays_impl(mode, first[k], count[k]);
        }
    }

    /// `glMultiDrawElements`: one `glDrawElements` per entry.
    pub(crate) fn multi_draw_elements_impl(
        &mut self,
        mode: GLenum,
        count: &[i32],
        ty: GLenum,
        indices: &[ClientMemory],
        n: i32,
    ) {
        if n < 0 || count.len() < n as usize || indices.len() < n as usize {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        if count[..n as usize].iter().any(|&c| c < 0) {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        for k in 0..n as usize {
            self.draw_elements_impl("glMultiDrawElements", mode, count[k], ty, &indices[k], None);
        }
    }

    /// The calls a display list compiles for array element `i` (GL 1.5 section 5.4:
    /// arrays are dereferenced when the list is compiled); `None` (and the error
    /// recorded) when an array does not hold it.
    pub(crate) fn element_calls(
        &mut self,
        function: &'static str,
        i: usize,
        out: &mut Vec<Call>,
    ) -> bool {
        let Some(e) = self.element(i, Conv::Immediate) else {
            self.overrun(function, i);
            return false;
        };
        let f = |v: f32| Arg::Float(f64::from(v));
        let mut push = |name: &str, args: Vec<Arg>| {
            if let Some(c) = crate::glt::make_call(name, args) {
                out.push(c);
            }
        };
        if let Some(flag) = e.edge {
            push("glEdgeFlag", vec![Arg::Int(i64::from(flag))]);
        }
        if let Some(n) = e.normal {
            push("glNormal3f", n.iter().map(|&v| f(v)).collect());
        }
        if let Some((c, size)) = e.color {
            let name = if size == 3 { "glColor3f" } else { "glColor4f" };
            push(name, c[..size as usize].iter().map(|&v| f(v)).collect());
        }
        if let Some((v, size)) = e.vertex {
            let name = match size {
                2 => "glVertex2f",
                3 => "glVertex3f",
                _ => "glVertex4f",
            };
            push(name, v[..size as usize].iter().map(|&x| f(x)).collect());
        }
        true
    }

    /// The immediate-mode calls `glArrayElement(i)` stands for (GL 1.5 section 2.8),
    /// converted as `glArrayElement` converts; `None` (and the error recorded) when an
    /// enabled array does not hold element `i`. For callers that issue the element as
    /// those calls themselves, such as a C library whose arrays live in C memory and
    /// whose `glArrayElement` may come between `glBegin` and `glEnd`.
    pub fn array_element_calls(&mut self, i: usize) -> Option<Vec<Call>> {
        let mut out = Vec::new();
        self.element_calls("glArrayElement", i, &mut out)
            .then_some(out)
    }

    /// The calls a display list compiles for a draw of `indices` as `mode`:
    /// `glBegin`, the elements, `glEnd`.
    pub(crate) fn draw_calls(
        &mut self,
        function: &'static str,
        mode: GLenum,
        indices: &[u32],
    ) -> Option<Vec<Call>> {
        let mut calls = Vec::new();
        if !self.client.arrays.vertex.enabled {
            return Some(calls);
        }
        let begin = crate::glt::make_call("glBegin", vec![Arg::Int(i64::from(mode))]);
        calls.extend(begin);
        for &i in indices {
            if !self.element_calls(function, i as usize, &mut calls) {
                return None;
            }
        }
        calls.extend(crate::glt::make_call("glEnd", vec![]));
        Some(calls)
    }

    /// The vertex attribute hooks shared by the immediate-mode calls and
    /// `glArrayElement` (they also drive the immediate-mode buffer model).
    pub(crate) fn normal_attr(&mut self, n: [f32; 3]) {
        self.note_attr(Attr::Normal as usize, 3);
        self.state.normal = n;
    }
}
