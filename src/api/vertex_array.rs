//! Vertex array state (GL 1.5 section 2.8): the `gl*Pointer` commands,
//! `glEnableClientState`/`glDisableClientState`, `glInterleavedArrays` and the client
//! attribute stack (`glPushClientAttrib`/`glPopClientAttrib`, section 6.1.14), with the
//! errors Mesa 22.3 raises for each (`src/mesa/main/varray.c`, `attrib.c`). Drawing from
//! the arrays is in [`super::array_draw`].
//!
//! The arrays point into [`ClientMemory`] blocks: the state keeps each block alive, so a
//! draw reads what the block held when the pointer was set (GL reads the application's
//! memory at draw time; a caller that owns C memory sets the pointers again, with fresh
//! copies, before each draw).

use super::context::Context;
use super::query::GetValue;
use crate::gl::*;

/// Depth of the client attribute stack (`GL_MAX_CLIENT_ATTRIB_STACK_DEPTH`, Mesa's 16).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// One vertex array: its format, its memory and whether it is enabled.
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayPointer {
    /// Components per element (`GL_*_ARRAY_SIZE`).
    pub size: i32,
    /// Component type (`GL_*_ARRAY_TYPE`).
    pub ty: GLenum,
    /// Bytes between elements as given (`GL_*_ARRAY_STRIDE`; 0 means packed).
    pub stride: i32,
    /// The block the array reads, and the byte offset of element 0 in it.
    pub memory: ClientMemory,
    /// Byte offset of element 0 in `memory` (non-zero for `glInterleavedArrays`).
    pub offset: usize,
    /// `glEnableClientState`.
    pub enabled: bool,
}

impl ArrayPointer {
    fn new(size: i32, ty: GLenum) -> ArrayPointer {
        ArrayPointer {
            size,
            ty,
            stride: 0,
            memory: ClientMemory::default(),
            offset: 0,
            enabled: false,
        }
    }

    /// Bytes one element takes.
    pub fn element_size(&self) -> usize {
        self.size.max(0) as usize * type_size(self.ty)
    }

    /// Bytes from one element to the next.
    pub fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.element_size()
        }
    }

    /// The bytes of element `i`, or `None` when they are not all inside the block.
    pub fn element(&self, i: usize) -> Option<&[u8]> {
        let start = i.checked_mul(self.step())?.checked_add(self.offset)?;
        self.memory.get(start, self.element_size())
    }
}

/// Bytes of one component of a vertex array type (0 for a type no array takes).
pub fn type_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_HALF_FLOAT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        GL_DOUBLE => 8,
        // Packed: the four components share 4 bytes; `size` is 4.
        GL_INT_2_10_10_10_REV | GL_UNSIGNED_INT_2_10_10_10_REV => 1,
        _ => 0,
    }
}

/// The arrays minigl draws from, with GL's initial values (GL 1.5 Table 6.6).
#[derive(Clone, Debug, PartialEq)]
pub struct ClientArrays {
    /// `GL_VERTEX_ARRAY`.
    pub vertex: ArrayPointer,
    /// `GL_NORMAL_ARRAY`.
    pub normal: ArrayPointer,
    /// `GL_COLOR_ARRAY`.
    pub color: ArrayPointer,
    /// `GL_EDGE_FLAG_ARRAY` (type `GL_UNSIGNED_BYTE`, one component: `GLboolean`).
    pub edge_flag: ArrayPointer,
    /// `GL_TEXTURE_COORD_ARRAY`: kept as state; texturing is not modelled.
    pub tex_coord: ArrayPointer,
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            tex_coord: ArrayPointer::new(4, GL_FLOAT),
        }
    }
}

impl ClientArrays {
    /// The array `cap` names, or `None`.
    pub fn get(&self, cap: GLenum) -> Option<&ArrayPointer> {
        Some(match cap {
            GL_VERTEX_ARRAY => &self.vertex,
            GL_NORMAL_ARRAY => &self.normal,
            GL_COLOR_ARRAY => &self.color,
            GL_EDGE_FLAG_ARRAY => &self.edge_flag,
            GL_TEXTURE_COORD_ARRAY => &self.tex_coord,
            _ => return None,
        })
    }

    fn get_mut(&mut self, cap: GLenum) -> Option<&mut ArrayPointer> {
        Some(match cap {
            GL_VERTEX_ARRAY => &mut self.vertex,
            GL_NORMAL_ARRAY => &mut self.normal,
            GL_COLOR_ARRAY => &mut self.color,
            GL_EDGE_FLAG_ARRAY => &mut self.edge_flag,
            GL_TEXTURE_COORD_ARRAY => &mut self.tex_coord,
            _ => return None,
        })
    }

    /// The enabled arrays, each with its `GL_*_ARRAY` name.
    pub fn enabled(&self) -> impl Iterator<Item = (GLenum, &ArrayPointer)> {
        [
            (GL_VERTEX_ARRAY, &self.vertex),
            (GL_NORMAL_ARRAY, &self.normal),
            (GL_COLOR_ARRAY, &self.color),
            (GL_EDGE_FLAG_ARRAY, &self.edge_flag),
            (GL_TEXTURE_COORD_ARRAY, &self.tex_coord),
        ]
        .into_iter()
        .filter(|(_, a)| a.enabled)
    }

    /// Whether every enabled array holds element `max_index` (and so every element up
    /// to it): the check that keeps a draw inside its client memory.
    pub fn reads_fit(&self, max_index: usize) -> bool {
        self.enabled().all(|(_, a)| a.element(max_index).is_some())
    }
}

/// Arrays GL 1.5 has that minigl does not draw from: enabling one is reported as
/// outside the modelled subset (their pointers are not modelled).
const UNMODELLED_ARRAYS: &[GLenum] =
    &[GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY];

/// The client state and its attribute stack.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClientState {
    /// The vertex arrays.
    pub arrays: ClientArrays,
    /// `glPushClientAttrib`'s saved groups: the mask and the arrays when
    /// `GL_CLIENT_VERTEX_ARRAY_BIT` was in it.
    pub stack: Vec<(GLbitfield, Option<ClientArrays>)>,
}

/// Which types and sizes a `gl*Pointer` accepts (Mesa's legal type masks for the
/// fixed-function arrays of a compatibility context).
struct Accepts {
    types: &'static [GLenum],
    sizes: std::ops::RangeInclusive<i32>,
}

const PACKED: [GLenum; 2] = [GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV];

const VERTEX: Accepts = Accepts {
    types: &[
        GL_SHORT,
        GL_INT,
        GL_FLOAT,
        GL_DOUBLE,
        GL_HALF_FLOAT,
        PACKED[0],
        PACKED[1],
    ],
    sizes: 2..=4,
};
const NORMAL: Accepts = Accepts {
    types: &[
        GL_BYTE,
        GL_SHORT,
        GL_INT,
        GL_FLOAT,
        GL_DOUBLE,
        GL_HALF_FLOAT,
        PACKED[0],
        PACKED[1],
    ],
    sizes: 3..=3,
};
const COLOR: Accepts = Accepts {
    types: &[
        GL_BYTE,
        GL_UNSIGNED_BYTE,
        GL_SHORT,
        GL_UNSIGNED_SHORT,
        GL_INT,
        GL_UNSIGNED_INT,
        GL_FLOAT,
        GL_DOUBLE,
        GL_HALF_FLOAT,
        PACKED[0],
        PACKED[1],
    ],
    sizes: 3..=4,
};
const TEX_COORD: Accepts = Accepts {
    types: &[
        GL_SHORT,
        GL_INT,
        GL_FLOAT,
        GL_DOUBLE,
        GL_HALF_FLOAT,
        PACKED[0],
        PACKED[1],
    ],
    sizes: 1..=4,
};

/// One `glInterleavedArrays` format (GL 1.5 Table 2.5): which arrays it enables, their
/// sizes, and the offsets in bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interleaved {
    /// Texture coordinates: size (0 for none).
    pub tex: i32,
    /// Colour: size and type (size 0 for none).
    pub color: (i32, GLenum),
    /// Whether it has a normal.
    pub normal: bool,
    /// Vertex size.
    pub vertex: i32,
    /// Offsets of the colour, the normal and the vertex.
    pub offsets: [usize; 3],
    /// Bytes of one record (the stride when 0 is given).
    pub size: usize,
}

/// The layout of interleaved format `format` (GL 1.5 Table 2.5), or `None`.
pub fn interleaved_layout(format: GLenum) -> Option<Interleaved> {
    let f = 4;
    let c4ub = 4; // four unsigned bytes: one float's room
    let l = |tex: i32, color: (i32, GLenum), normal: bool, vertex: i32| {
        let pc = tex as usize * f;
        let color_bytes = match color {
            (0, _) => 0,
            (4, GL_UNSIGNED_BYTE) => c4ub,
            (n, _) => n as usize * f,
        };
        let pn = pc + color_bytes;
        let pv = pn + if normal { 3 * f } else { 0 };
        Interleaved {
            tex,
            color,
            normal,
            vertex,
            offsets: [pc, pn, pv],
            size: pv + vertex as usize * f,
        }
    };
    let none = (0, GL_FLOAT);
    Some(match format {
        GL_V2F => l(0, none, false, 2),
        GL_V3F => l(0, none, false, 3),
        GL_C4UB_V2F => l(0, (4, GL_UNSIGNED_BYTE), false, 2),
        GL_C4UB_V3F => l(0, (4, GL_UNSIGNED_BYTE), false, 3),
        GL_C3F_V3F => l(0, (3, GL_FLOAT), false, 3),
        GL_N3F_V3F => l(0, none, true, 3),
        GL_C4F_N3F_V3F => l(0, (4, GL_FLOAT), true, 3),
        GL_T2F_V3F => l(2, none, false, 3),
        GL_T4F_V4F => l(4, none, false, 4),
        GL_T2F_C4UB_V3F => l(2, (4, GL_UNSIGNED_BYTE), false, 3),
        GL_T2F_C3F_V3F => l(2, (3, GL_FLOAT), false, 3),
        GL_T2F_N3F_V3F => l(2, none, true, 3),
        GL_T2F_C4F_N3F_V3F => l(2, (4, GL_FLOAT), true, 3),
        GL_T4F_C4F_N3F_V4F => l(4, (4, GL_FLOAT), true, 4),
        _ => return None,
    })
}

impl Context {
    /// The vertex arrays (read-only), for tools and tests.
    pub fn client_arrays(&self) -> &ClientArrays {
        &self.client.arrays
    }

    /// A `gl*Pointer`: Mesa checks the stride, then the type, then the size
    /// (`validate_array`, `validate_array_format`).
    #[allow(clippy::too_many_arguments)]
    fn set_pointer(
        &mut self,
        func: &'static str,
        cap: GLenum,
        accepts: &Accepts,
        size: i32,
        ty: GLenum,
        stride: i32,
        memory: &ClientMemory,
    ) {
        if self.inside_begin_end() {
            return;
        }
        if stride < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        if !accepts.types.contains(&ty) {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        if cap == GL_COLOR_ARRAY && size == GL_BGRA as i32 {
            self.set_unmodelled(func, "GL_BGRA component order".into());
            return;
        }
        if !accepts.sizes.contains(&size) {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        if PACKED.contains(&ty) && size != 4 {
            self.set_error(GL_INVALID_OPERATION);
            return;
        }
        let a = self.client.arrays.get_mut(cap).expect("a modelled array");
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.memory = memory.clone();
        a.offset = 0;
    }

    pub(crate) fn vertex_pointer_impl(
        &mut self,
        size: i32,
        ty: GLenum,
        stride: i32,
        m: &ClientMemory,
    ) {
        self.set_pointer(
            "glVertexPointer",
            GL_VERTEX_ARRAY,
            &VERTEX,
            size,
            ty,
            stride,
            m,
        );
    }

    pub(crate) fn normal_pointer_impl(&mut self, ty: GLenum, stride: i32, m: &ClientMemory) {
        self.set_pointer(
            "glNormalPointer",
            GL_NORMAL_ARRAY,
            &NORMAL,
            3,
            ty,
            stride,
            m,
        );
    }

    pub(crate) fn color_pointer_impl(
        &mut self,
        size: i32,
        ty: GLenum,
        stride: i32,
        m: &ClientMemory,
    ) {
        self.set_pointer(
            "glColorPointer",
            GL_COLOR_ARRAY,
            &COLOR,
            size,
            ty,
            stride,
            m,
        );
    }

    pub(crate) fn tex_coord_pointer_impl(
        &mut self,
        size: i32,
        ty: GLenum,
        stride: i32,
        m: &ClientMemory,
    ) {
        self.set_pointer(
            "glTexCoordPointer",
            GL_TEXTURE_COORD_ARRAY,
            &TEX_COORD,
            size,
            ty,
            stride,
            m,
        );
    }

    pub(crate) fn edge_flag_pointer_impl(&mut self, stride: i32, m: &ClientMemory) {
        let accepts = Accepts {
            types: &[GL_UNSIGNED_BYTE],
            sizes: 1..=1,
        };
        self.set_pointer(
            "glEdgeFlagPointer",
            GL_EDGE_FLAG_ARRAY,
            &accepts,
            1,
            GL_UNSIGNED_BYTE,
            stride,
            m,
        );
    }

    /// `glEnableClientState` / `glDisableClientState`.
    pub(crate) fn client_state_impl(&mut self, cap: GLenum, on: bool) {
        if self.inside_begin_end() {
            return;
        }
        if UNMODELLED_ARRAYS.contains(&cap) {
            if on {
                let f = "glEnableClientState";
                self.set_unmodelled(f, enum_name(cap).unwrap_or("?").to_string());
            }
            return;
        }
        match self.client.arrays.get_mut(cap) {
            Some(a) => a.enabled = on,
            None => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// `glInterleavedArrays` (GL 1.5 section 2.8): sets the arrays of `format` over one
    /// block and enables exactly them.
    pub(crate) fn interleaved_arrays_impl(
        &mut self,
        format: GLenum,
        stride: i32,
        m: &ClientMemory,
    ) {
        if self.inside_begin_end() {
            return;
        }
        if stride < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        let Some(l) = interleaved_layout(format) else {
            self.set_error(GL_INVALID_ENUM);
            return;
        };
        if l.tex > 0 {
            let name = enum_name(format).unwrap_or("?");
            self.set_unmodelled(
                "glInterleavedArrays",
                format!("{name} (texture coordinates)"),
            );
            return;
        }
        let stride = if stride == 0 { l.size as i32 } else { stride };
        let arrays = &mut self.client.arrays;
        let set = |a: &mut ArrayPointer, on: bool, size: i32, ty: GLenum, offset: usize| {
            a.enabled = on;
            if on {
                a.size = size;
                a.ty = ty;
                a.stride = stride;
                a.memory = m.clone();
                a.offset = offset;
            }
        };
        arrays.edge_flag.enabled = false;
        arrays.tex_coord.enabled = false;
        set(
            &mut arrays.color,
            l.color.0 > 0,
            l.color.0,
            l.color.1,
            l.offsets[0],
        );
        set(&mut arrays.normal, l.normal, 3, GL_FLOAT, l.offsets[1]);
        set(&mut arrays.vertex, true, l.vertex, GL_FLOAT, l.offsets[2]);
    }

    /// `glPushClientAttrib` (GL 1.5 section 6.1.14).
    pub(crate) fn push_client_attrib_impl(&mut self, mask: GLbitfield) {
        if self.inside_begin_end() {
            return;
        }
        if self.client.stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            self.set_error(GL_STACK_OVERFLOW);
            return;
        }
        let arrays = (mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0).then(|| self.client.arrays.clone());
        self.client.stack.push((mask, arrays));
    }

    /// `glPopClientAttrib`.
    pub(crate) fn pop_client_attrib_impl(&mut self) {
        if self.inside_begin_end() {
            return;
        }
        let Some((_, arrays)) = self.client.stack.pop() else {
            self.set_error(GL_STACK_UNDERFLOW);
            return;
        };
        if let Some(a) = arrays {
            self.client.arrays = a;
        }
    }

    /// `glIsEnabled` of a client array, `None` when `cap` is not one.
    pub(crate) fn client_enabled(&self, cap: GLenum) -> Option<bool> {
        if UNMODELLED_ARRAYS.contains(&cap) {
            return Some(false);
        }
        self.client.arrays.get(cap).map(|a| a.enabled)
    }

    /// `glGet*` of client state (GL 1.5 Tables 6.6 and 6.7), `None` when `pname` is not
    /// client state.
    pub(crate) fn get_client(&self, pname: GLenum) -> Option<GetValue> {
        let a = &self.client.arrays;
        let i = |v: i64| Some(GetValue::Int(vec![v]));
        let e = |v: GLenum| i(i64::from(v));
        match pname {
            GL_VERTEX_ARRAY_SIZE => i(i64::from(a.vertex.size)),
            GL_VERTEX_ARRAY_TYPE => e(a.vertex.ty),
            GL_VERTEX_ARRAY_STRIDE => i(i64::from(a.vertex.stride)),
            GL_NORMAL_ARRAY_TYPE => e(a.normal.ty),
            GL_NORMAL_ARRAY_STRIDE => i(i64::from(a.normal.stride)),
            GL_COLOR_ARRAY_SIZE => i(i64::from(a.color.size)),
            GL_COLOR_ARRAY_TYPE => e(a.color.ty),
            GL_COLOR_ARRAY_STRIDE => i(i64::from(a.color.stride)),
            GL_TEXTURE_COORD_ARRAY_SIZE => i(i64::from(a.tex_coord.size)),
            GL_TEXTURE_COORD_ARRAY_TYPE => e(a.tex_coord.ty),
            GL_TEXTURE_COORD_ARRAY_STRIDE => i(i64::from(a.tex_coord.stride)),
            GL_EDGE_FLAG_ARRAY_STRIDE => i(i64::from(a.edge_flag.stride)),
            GL_CLIENT_ATTRIB_STACK_DEPTH => i(self.client.stack.len() as i64),
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => i(MAX_CLIENT_ATTRIB_STACK_DEPTH as i64),
            _ => self.client_enabled(pname).map(|b| GetValue::Bool(vec![b])),
        }
    }
}
