//! The entry points that read client memory (GL 1.5 section 2.8): the `gl*Pointer`
//! commands, `glInterleavedArrays`, the client attribute stack, the array draws,
//! `glArrayElement` and `glCallLists`, plus `glGetPointerv`.
//!
//! A C program hands GL raw pointers that stay valid until the draw; minigl takes
//! [`ClientMemory`] blocks. So this layer keeps the program's pointers ([`Pointers`]),
//! gives minigl the array formats at once (with empty blocks: the state, its errors and
//! its queries are minigl's), and at each draw copies from each enabled array exactly
//! the elements the draw reads — `first` to `first + count - 1`, or the elements the
//! indices name — and nothing else (not the bytes between strided elements), sets the
//! arrays again over those copies, and draws with the elements renumbered in order
//! (the same vertices: GL's result does not depend on where in memory they are). The
//! calls go through the context's [`Gl`], so `MINIGL_TRACE` records every draw with
//! the arrays it reads, and the stream replays on minigl and Mesa alike.
//!
//! Nothing is read for a call GL refuses (a negative count, a bad mode or type, inside
//! `glBegin`/`glEnd`): the call goes to minigl as it is, which raises GL's error.
//!
//! Null pointers, as Mesa 22.3 treats them (measured with its OSMesa):
//! - an enabled array whose pointer is NULL reads as zeros (`glDrawArrays` with a NULL
//!   colour array draws black, with a NULL vertex array draws nothing, no error);
//! - `glCallLists` with NULL names calls nothing and raises nothing;
//! - NULL indices (`glDrawElements`, `glDrawRangeElements`, `glMultiDrawElements`) with
//!   a positive count crash Mesa; minigl draws nothing and raises
//!   `GL_INVALID_OPERATION` (its rule for a draw whose client memory is missing).
//!
//! `glArrayElement` (allowed between `glBegin` and `glEnd`, where no pointer may be set)
//! is issued as the immediate-mode calls GL defines it to be, with element `i` of each
//! enabled array converted by minigl ([`Context::array_element_calls`]) on a one-pixel
//! scratch context that holds copies of that element alone.
#![allow(clippy::missing_safety_doc)]

use crate::context::{self, CContext};
use crate::gl_exports::{after_call, read_in};
use minigl::gl::types::*;
use minigl::gl::*;
use minigl::{Context, Gl, GlError};
use std::cell::RefCell;
use std::ffi::c_void;

/// Largest block one array of one draw is copied into (bytes); a draw reading more is
/// `GL_OUT_OF_MEMORY` (minigl draws at most 2^24 vertices at once anyway).
pub const MAX_COPY_BYTES: usize = 1 << 30;

/// `glGetPointerv`'s names (GL 1.5 Table 6.6-6.8).
const GL_VERTEX_ARRAY_POINTER: GLenum = 0x808E;
const GL_NORMAL_ARRAY_POINTER: GLenum = 0x808F;
const GL_COLOR_ARRAY_POINTER: GLenum = 0x8090;
const GL_INDEX_ARRAY_POINTER: GLenum = 0x8091;
const GL_TEXTURE_COORD_ARRAY_POINTER: GLenum = 0x8092;
const GL_EDGE_FLAG_ARRAY_POINTER: GLenum = 0x8093;
const GL_FEEDBACK_BUFFER_POINTER: GLenum = 0x0DF0;
const GL_SELECTION_BUFFER_POINTER: GLenum = 0x0DF3;

/// The arrays, in the order [`Pointers`] keeps them.
pub const ARRAYS: [GLenum; 5] = [
    GL_VERTEX_ARRAY,
    GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY,
    GL_EDGE_FLAG_ARRAY,
    GL_TEXTURE_COORD_ARRAY,
];

/// One array pointer of the program: its address (0 is NULL) and, when it points into
/// memory a Rust caller declared ([`declare`]), that memory's extent.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pointer {
    /// The address the program gave.
    pub addr: usize,
    /// (start, length) of the declared memory it points into.
    pub bounds: Option<(usize, usize)>,
}

impl Pointer {
    fn new(addr: usize) -> Pointer {
        Pointer {
            addr,
            bounds: declared_at(addr),
        }
    }
}

/// The C program's array pointers and the client attribute stack's copies of them,
/// beside minigl's own array state.
#[derive(Clone, Debug, Default)]
pub struct Pointers {
    /// By [`ARRAYS`] order.
    pub arrays: [Pointer; 5],
    /// One entry per `glPushClientAttrib`: the pointers when it saved the arrays.
    pub stack: Vec<Option<[Pointer; 5]>>,
}

fn slot(cap: GLenum) -> usize {
    ARRAYS
        .iter()
        .position(|&a| a == cap)
        .expect("one of ARRAYS")
}

thread_local! {
    /// Memory whose extent a Rust caller declared (start, length), so that a copy from
    /// it never reads past its end (see [`declare`]).
    static DECLARED: RefCell<Vec<(usize, usize)>> = const { RefCell::new(Vec::new()) };
}

/// Declares that `len` bytes at `start` are all the memory there is, for callers that
/// know their blocks' sizes (as [`ThroughC`](crate::through_c::ThroughC) does): a copy
/// from it, or from a pointer set into it, stops at its end (minigl then refuses the
/// short draw), and after [`withdraw`] such a pointer reads nothing.
pub fn declare(start: *const u8, len: usize) {
    DECLARED.with(|d| d.borrow_mut().push((start as usize, len)));
}

/// Withdraws one [`declare`] of the same memory.
pub fn withdraw(start: *const u8, len: usize) {
    DECLARED.with(|d| {
        let mut d = d.borrow_mut();
        if let Some(i) = d.iter().position(|&e| e == (start as usize, len)) {
            d.swap_remove(i);
        }
    });
}

/// The declared memory `addr` points into (its first byte, or the start of an empty one).
fn declared_at(addr: usize) -> Option<(usize, usize)> {
    DECLARED.with(|d| {
        d.borrow()
            .iter()
            .copied()
            .find(|&(s, n)| addr == s || (addr > s && addr - s < n))
    })
}

fn still_declared(bounds: (usize, usize)) -> bool {
    DECLARED.with(|d| d.borrow().contains(&bounds))
}

/// Copies into `dst` the bytes at `offset` past `p`; returns how many it copied (fewer
/// where declared memory ends, none where it was withdrawn).
fn read_into(p: Pointer, offset: usize, dst: &mut [u8]) -> usize {
    let Some(addr) = p.addr.checked_add(offset) else {
        return 0;
    };
    let n = match p.bounds {
        Some(b) if !still_declared(b) => 0,
        Some((s, _)) if addr < s => 0,
        Some((s, n)) => dst.len().min((s + n).saturating_sub(addr)),
        None => dst.len(),
    };
    if n > 0 {
        // SAFETY: GL's contract for the entry point being served: the application's
        // pointer holds every element the draw reads, and `addr..addr + n` is exactly
        // the bytes of one of them (or of the indices or names the call reads), computed
        // from the element's number, the array's stride and element size; memory
        // declared by a Rust caller is cut at its end.
        let bytes = unsafe { std::slice::from_raw_parts(addr as *const u8, n) };
        dst[..n].copy_from_slice(bytes);
    }
    n
}

/// A copy of `len` bytes at `offset` past `p` (shorter where declared memory ends).
fn copy(p: Pointer, offset: usize, len: usize) -> ClientMemory {
    let mut v = vec![0; len];
    let n = read_into(p, offset, &mut v);
    ClientMemory::from_bytes(&v[..n])
}

/// Most draws one `glMultiDraw*` call makes here; more is `GL_OUT_OF_MEMORY`.
pub const MAX_MULTI_DRAWS: usize = 1 << 24;

/// The `n` values of a `glMultiDraw*` array; `Err` with GL's error for a NULL pointer
/// (or one into declared memory that ends first: `GL_INVALID_VALUE`, minigl's rule for
/// an array shorter than the function reads) or too many values.
fn read_values<T: Copy>(p: *const T, n: usize) -> Result<Vec<T>, GlError> {
    if n > MAX_MULTI_DRAWS {
        return Err(GlError::OutOfMemory);
    }
    if let Some((s, len)) = declared_at(p as usize) {
        if (s + len).saturating_sub(p as usize) < n * std::mem::size_of::<T>() {
            return Err(GlError::InvalidValue);
        }
    }
    read_in(p, n).ok_or(GlError::InvalidValue)
}

/// Bytes of one index or list name of type `ty`, or `None` for a type GL refuses.
fn index_size(ty: GLenum) -> Option<usize> {
    match ty {
        GL_UNSIGNED_BYTE => Some(1),
        GL_UNSIGNED_SHORT => Some(2),
        GL_UNSIGNED_INT => Some(4),
        _ => None,
    }
}

/// Most elements one draw reads (minigl's limit for one draw: more is
/// `GL_OUT_OF_MEMORY` there too).
pub const MAX_DRAW_ELEMENTS: usize = 1 << 24;

/// Sets every enabled array of the current context over a block holding exactly its
/// elements `elems` (distinct, ascending): element `elems[k]` is the block's element
/// `k`, at `k` strides (the bytes between elements, which GL does not read, are zeros;
/// the array keeps its stride). A NULL array reads as zeros, as in Mesa. `Err` with
/// `GL_OUT_OF_MEMORY` when a block would be too large.
fn set_arrays(cc: &mut CContext, elems: &[usize]) -> Result<(), GlError> {
    let backend = cc.backend.as_mut().expect("checked by the caller");
    let arrays = backend.context().client_arrays().clone();
    let list = [
        &arrays.vertex,
        &arrays.normal,
        &arrays.color,
        &arrays.edge_flag,
        &arrays.tex_coord,
    ];
    let mut blocks = Vec::new();
    for (k, a) in list.iter().enumerate() {
        if !a.enabled || elems.is_empty() {
            continue;
        }
        let (step, size) = (a.step(), a.element_size());
        let len = (elems.len() - 1)
            .checked_mul(step)
            .and_then(|b| b.checked_add(size))
            .filter(|&b| b <= MAX_COPY_BYTES)
            .ok_or(GlError::OutOfMemory)?;
        let mut bytes = vec![0u8; len];
        let p = cc.pointers.arrays[k];
        if p.addr != 0 {
            for (j, &e) in elems.iter().enumerate() {
                let at = j * step;
                let got = match e.checked_mul(step) {
                    Some(from) => read_into(p, from, &mut bytes[at..at + size]),
                    None => 0,
                };
                if got < size {
                    // Declared memory ended: the block ends before this element, and
                    // minigl refuses the draw.
                    bytes.truncate(at + got);
                    break;
                }
            }
        }
        let block = ClientMemory::from_bytes(&bytes);
        blocks.push((ARRAYS[k], a.size, a.ty, a.stride, block));
    }
    let gl = cc.backend.as_mut().expect("checked").gl();
    for (cap, size, ty, stride, m) in &blocks {
        match *cap {
            GL_VERTEX_ARRAY => gl.vertex_pointer(*size, *ty, *stride, m),
            GL_NORMAL_ARRAY => gl.normal_pointer(*ty, *stride, m),
            GL_COLOR_ARRAY => gl.color_pointer(*size, *ty, *stride, m),
            GL_EDGE_FLAG_ARRAY => gl.edge_flag_pointer(*stride, m),
            _ => gl.tex_coord_pointer(*size, *ty, *stride, m),
        }
    }
    Ok(())
}

/// Runs `f` on the current context (made current and with minigl's context), then the
/// common after-call work; nothing without one.
fn on_current<R: Default>(name: &'static str, f: impl FnOnce(&mut CContext) -> R) -> R {
    crate::guard::guard(name, R::default(), || {
        context::with_current(|cc| {
            if cc.backend.is_none() {
                return R::default();
            }
            let r = f(cc);
            after_call(cc);
            r
        })
        .unwrap_or_default()
    })
}

fn report(cc: &mut CContext, e: GlError) {
    if let Some(b) = cc.backend.as_mut() {
        b.context_mut().report_error(e);
    }
}

fn gl(cc: &mut CContext) -> &mut dyn Gl {
    cc.backend.as_mut().expect("checked by on_current").gl()
}

fn inside_begin_end(cc: &CContext) -> bool {
    cc.backend
        .as_ref()
        .is_some_and(|b| b.context().inside_begin_end_state())
}

/// Whether the call just made raised an error (none was pending before).
fn raised(cc: &CContext, before: GLenum) -> bool {
    before == GL_NO_ERROR
        && cc
            .backend
            .as_ref()
            .is_some_and(|b| b.context().pending_error() != GL_NO_ERROR)
}

fn pending(cc: &CContext) -> GLenum {
    cc.backend
        .as_ref()
        .map_or(GL_NO_ERROR, |b| b.context().pending_error())
}

/// A `gl*Pointer`: minigl takes the format (and raises its errors) with an empty block;
/// the pointer is kept for the draws when it took it.
fn set_pointer(cc: &mut CContext, cap: GLenum, ptr: *const c_void, call: impl FnOnce(&mut dyn Gl)) {
    let before = pending(cc);
    let inside = inside_begin_end(cc);
    call(gl(cc));
    if !inside && !raised(cc, before) {
        cc.pointers.arrays[slot(cap)] = Pointer::new(ptr as usize);
    }
}

/// `glVertexPointer`.
#[export_name = "glVertexPointer"]
pub unsafe extern "C" fn vertex_pointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const c_void,
) {
    on_current("glVertexPointer", |cc| {
        set_pointer(cc, GL_VERTEX_ARRAY, ptr, |gl| {
            gl.vertex_pointer(size, ty, stride, &ClientMemory::default())
        })
    })
}

/// `glNormalPointer`.
#[export_name = "glNormalPointer"]
pub unsafe extern "C" fn normal_pointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    on_current("glNormalPointer", |cc| {
        set_pointer(cc, GL_NORMAL_ARRAY, ptr, |gl| {
            gl.normal_pointer(ty, stride, &ClientMemory::default())
        })
    })
}

/// `glColorPointer`.
#[export_name = "glColorPointer"]
pub unsafe extern "C" fn color_pointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const c_void,
) {
    on_current("glColorPointer", |cc| {
        set_pointer(cc, GL_COLOR_ARRAY, ptr, |gl| {
            gl.color_pointer(size, ty, stride, &ClientMemory::default())
        })
    })
}

/// `glEdgeFlagPointer`.
#[export_name = "glEdgeFlagPointer"]
pub unsafe extern "C" fn edge_flag_pointer(stride: GLsizei, ptr: *const c_void) {
    on_current("glEdgeFlagPointer", |cc| {
        set_pointer(cc, GL_EDGE_FLAG_ARRAY, ptr, |gl| {
            gl.edge_flag_pointer(stride, &ClientMemory::default())
        })
    })
}

/// `glTexCoordPointer`.
#[export_name = "glTexCoordPointer"]
pub unsafe extern "C" fn tex_coord_pointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    ptr: *const c_void,
) {
    on_current("glTexCoordPointer", |cc| {
        set_pointer(cc, GL_TEXTURE_COORD_ARRAY, ptr, |gl| {
            gl.tex_coord_pointer(size, ty, stride, &ClientMemory::default())
        })
    })
}

/// `glInterleavedArrays`: minigl sets the formats and enables; each array it set points
/// at its offset in the record (GL 1.5 Table 2.5).
#[export_name = "glInterleavedArrays"]
pub unsafe extern "C" fn interleaved_arrays(format: GLenum, stride: GLsizei, ptr: *const c_void) {
    on_current("glInterleavedArrays", |cc| {
        let before = pending(cc);
        let inside = inside_begin_end(cc);
        let old = cc
            .backend
            .as_ref()
            .map(|b| b.context().client_arrays().clone());
        gl(cc).interleaved_arrays(format, stride, &ClientMemory::default());
        if inside || raised(cc, before) {
            return;
        }
        let now = cc
            .backend
            .as_ref()
            .expect("checked")
            .context()
            .client_arrays()
            .clone();
        if old.as_ref() == Some(&now) {
            return; // not taken (an unmodelled format)
        }
        let set = [(0, &now.vertex), (1, &now.normal), (2, &now.color)];
        for (k, a) in set {
            if a.enabled {
                let base = Pointer::new(ptr as usize);
                cc.pointers.arrays[k] = Pointer {
                    addr: base.addr.wrapping_add(a.offset),
                    ..base
                };
            }
        }
    })
}

/// `glPushClientAttrib`: the pointers are saved with the arrays.
#[export_name = "glPushClientAttrib"]
pub unsafe extern "C" fn push_client_attrib(mask: GLbitfield) {
    on_current("glPushClientAttrib", |cc| {
        let before = pending(cc);
        let inside = inside_begin_end(cc);
        gl(cc).push_client_attrib(mask);
        if !inside && !raised(cc, before) {
            let saved = (mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0).then_some(cc.pointers.arrays);
            cc.pointers.stack.push(saved);
        }
    })
}

/// `glPopClientAttrib`.
#[export_name = "glPopClientAttrib"]
pub unsafe extern "C" fn pop_client_attrib() {
    on_current("glPopClientAttrib", |cc| {
        let before = pending(cc);
        let inside = inside_begin_end(cc);
        gl(cc).pop_client_attrib();
        if !inside && !raised(cc, before) {
            if let Some(Some(saved)) = cc.pointers.stack.pop() {
                cc.pointers.arrays = saved;
            }
        }
    })
}

/// Whether minigl refuses a draw of `mode` and `count` before reading anything.
fn refused(cc: &CContext, mode: GLenum, count: GLsizei) -> bool {
    inside_begin_end(cc) || count <= 0 || mode > GL_POLYGON
}

/// `glDrawArrays(mode, first, count)` on the copies of elements `first..first + count`.
fn draw_arrays_on(cc: &mut CContext, mode: GLenum, first: GLint, count: GLsizei) {
    if refused(cc, mode, count) || first < 0 {
        gl(cc).draw_arrays(mode, first, count);
        return;
    }
    if count as usize > MAX_DRAW_ELEMENTS {
        return report(cc, GlError::OutOfMemory);
    }
    let elems: Vec<usize> = (first as usize..first as usize + count as usize).collect();
    match set_arrays(cc, &elems) {
        Ok(()) => gl(cc).draw_arrays(mode, 0, count),
        Err(e) => report(cc, e),
    }
}

/// `glDrawArrays`.
#[export_name = "glDrawArrays"]
pub unsafe extern "C" fn draw_arrays(mode: GLenum, first: GLint, count: GLsizei) {
    on_current("glDrawArrays", |cc| draw_arrays_on(cc, mode, first, count))
}

/// `glMultiDrawArrays`: one `glDrawArrays` per entry, as GL defines it (after minigl's
/// checks of the whole call).
#[export_name = "glMultiDrawArrays"]
pub unsafe extern "C" fn multi_draw_arrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    drawcount: GLsizei,
) {
    on_current("glMultiDrawArrays", |cc| {
        let n = drawcount.max(0) as usize;
        let (first, count) = match (read_values(first, n), read_values(count, n)) {
            (Ok(f), Ok(c)) => (f, c),
            (Err(e), _) | (_, Err(e)) => return report(cc, e),
        };
        if drawcount < 0 || count.iter().any(|&c| c < 0) || inside_begin_end(cc) {
            return gl(cc).multi_draw_arrays(mode, &first, &count, drawcount);
        }
        for k in 0..n {
            draw_arrays_on(cc, mode, first[k], count[k]);
        }
    })
}

/// The indices of a draw, copied from C (`None`: a NULL pointer).
fn indices_of(count: GLsizei, ty: GLenum, ptr: *const c_void) -> Option<(ClientMemory, Vec<u32>)> {
    let size = index_size(ty)?;
    if ptr.is_null() {
        return None;
    }
    let block = copy(
        Pointer::new(ptr as usize),
        0,
        (count as usize * size).min(MAX_COPY_BYTES),
    );
    let values = block
        .bytes()
        .chunks_exact(size)
        .map(|c| match size {
            1 => u32::from(c[0]),
            2 => u32::from(u16::from_ne_bytes([c[0], c[1]])),
            _ => u32::from_ne_bytes([c[0], c[1], c[2], c[3]]),
        })
        .collect();
    Some((block, values))
}

/// Each of `values` as its position in `elems`, laid out as indices of type `ty`.
fn renumbered(values: &[u32], elems: &[usize], ty: GLenum) -> ClientMemory {
    let v = values.iter().map(|&i| {
        elems
            .binary_search(&(i as usize))
            .expect("every index is an element") as u32
    });
    match ty {
        GL_UNSIGNED_BYTE => ClientMemory::from_slice(&v.map(|i| i as u8).collect::<Vec<_>>()),
        GL_UNSIGNED_SHORT => ClientMemory::from_slice(&v.map(|i| i as u16).collect::<Vec<_>>()),
        _ => ClientMemory::from_slice(&v.collect::<Vec<_>>()),
    }
}

/// A `glDrawElements` (with `range`: a `glDrawRangeElements`' `start`, `end`).
fn draw_elements_on(
    cc: &mut CContext,
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    ptr: *const c_void,
    range: Option<(u32, u32)>,
) {
    let pass = |cc: &mut CContext, m: &ClientMemory| match range {
        Some((s, e)) => gl(cc).draw_range_elements(mode, s, e, count, ty, m),
        None => gl(cc).draw_elements(mode, count, ty, m),
    };
    let bad_range = range.is_some_and(|(s, e)| e < s);
    if refused(cc, mode, count) || bad_range || index_size(ty).is_none() {
        return pass(cc, &ClientMemory::default());
    }
    let Some((block, values)) = indices_of(count, ty, ptr) else {
        // NULL indices: minigl refuses the draw (GL_INVALID_OPERATION), reading nothing.
        return pass(cc, &ClientMemory::default());
    };
    if values.len() < count as usize {
        return pass(cc, &block); // declared memory ended: minigl refuses it
    }
    if count as usize > MAX_DRAW_ELEMENTS {
        return report(cc, GlError::OutOfMemory);
    }
    // The elements the indices name, each once (for glDrawRangeElements GL may read
    // `start` to `end`, but needs no more than the indexed elements).
    let mut elems: Vec<usize> = values.iter().map(|&i| i as usize).collect();
    elems.sort_unstable();
    elems.dedup();
    if let Err(e) = set_arrays(cc, &elems) {
        return report(cc, e);
    }
    let idx = renumbered(&values, &elems, ty);
    match range {
        Some(_) => {
            let last = (elems.len() - 1) as u32;
            gl(cc).draw_range_elements(mode, 0, last, count, ty, &idx)
        }
        None => gl(cc).draw_elements(mode, count, ty, &idx),
    }
}

/// `glDrawElements`.
#[export_name = "glDrawElements"]
pub unsafe extern "C" fn draw_elements(
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    on_current("glDrawElements", |cc| {
        draw_elements_on(cc, mode, count, ty, indices, None)
    })
}

/// `glDrawRangeElements`.
#[export_name = "glDrawRangeElements"]
pub unsafe extern "C" fn draw_range_elements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    on_current("glDrawRangeElements", |cc| {
        draw_elements_on(cc, mode, count, ty, indices, Some((start, end)))
    })
}

/// `glMultiDrawElements`: one `glDrawElements` per entry.
#[export_name = "glMultiDrawElements"]
pub unsafe extern "C" fn multi_draw_elements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    drawcount: GLsizei,
) {
    on_current("glMultiDrawElements", |cc| {
        let n = drawcount.max(0) as usize;
        let (count, ptrs) = match (read_values(count, n), read_values(indices, n)) {
            (Ok(c), Ok(p)) => (c, p),
            (Err(e), _) | (_, Err(e)) => return report(cc, e),
        };
        if drawcount < 0 || count.iter().any(|&c| c < 0) || inside_begin_end(cc) {
            let empty = vec![ClientMemory::default(); n];
            return gl(cc).multi_draw_elements(mode, &count, ty, &empty, drawcount);
        }
        for k in 0..n {
            draw_elements_on(cc, mode, count[k], ty, ptrs[k], None);
        }
    })
}

/// `glArrayElement(i)`: the immediate-mode calls of element `i`.
#[export_name = "glArrayElement"]
pub unsafe extern "C" fn array_element(i: GLint) {
    on_current("glArrayElement", |cc| {
        if i < 0 {
            return gl(cc).array_element(i);
        }
        match element_calls(cc, i as usize) {
            Ok(calls) => {
                let gl = gl(cc);
                for c in &calls {
                    minigl::glt::replay_call(c, gl);
                }
            }
            Err(e) => report(cc, e),
        }
    })
}

/// The calls of element `i`: converted by minigl on the scratch context from copies of
/// that element.
fn element_calls(cc: &mut CContext, i: usize) -> Result<Vec<minigl::glt::Call>, GlError> {
    let arrays = cc
        .backend
        .as_ref()
        .expect("checked")
        .context()
        .client_arrays()
        .clone();
    let list = [
        &arrays.vertex,
        &arrays.normal,
        &arrays.color,
        &arrays.edge_flag,
        &arrays.tex_coord,
    ];
    if cc.scratch.is_none() {
        cc.scratch = Some(Box::new(
            Context::new(1, 1).map_err(|_| GlError::OutOfMemory)?,
        ));
    }
    let mut blocks = Vec::new();
    for (k, a) in list.iter().enumerate() {
        let p = cc.pointers.arrays[k];
        let len = a.element_size();
        let block = if !a.enabled {
            ClientMemory::default()
        } else if p.addr == 0 {
            ClientMemory::from_bytes(&vec![0; len])
        } else {
            let from = i.checked_mul(a.step()).ok_or(GlError::OutOfMemory)?;
            copy(p, from, len)
        };
        blocks.push((ARRAYS[k], a.enabled, a.size, a.ty, block));
    }
    let s = cc.scratch.as_mut().expect("made above");
    for (cap, on, size, ty, m) in &blocks {
        if *on {
            s.enable_client_state(*cap);
        } else {
            s.disable_client_state(*cap);
        }
        match *cap {
            GL_VERTEX_ARRAY => s.vertex_pointer(*size, *ty, 0, m),
            GL_NORMAL_ARRAY => s.normal_pointer(*ty, 0, m),
            GL_COLOR_ARRAY => s.color_pointer(*size, *ty, 0, m),
            GL_EDGE_FLAG_ARRAY => s.edge_flag_pointer(0, m),
            _ => s.tex_coord_pointer(*size, *ty, 0, m),
        }
    }
    let calls = s.array_element_calls(0);
    s.get_error();
    calls.ok_or(GlError::InvalidOperation)
}

/// Bytes of one name of `glCallLists`' type `ty`, or `None` for a type GL refuses.
fn name_size(ty: GLenum) -> Option<usize> {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE | GL_2_BYTES | GL_3_BYTES | GL_4_BYTES => Some(match ty {
            GL_2_BYTES => 2,
            GL_3_BYTES => 3,
            GL_4_BYTES => 4,
            _ => 1,
        }),
        GL_SHORT | GL_UNSIGNED_SHORT => Some(2),
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => Some(4),
        _ => None,
    }
}

/// `glCallLists`: the `n` names are copied; NULL names call nothing (as in Mesa).
#[export_name = "glCallLists"]
pub unsafe extern "C" fn call_lists(n: GLsizei, ty: GLenum, lists: *const c_void) {
    on_current("glCallLists", |cc| {
        let block = match name_size(ty) {
            Some(size) if n > 0 => {
                if lists.is_null() {
                    return;
                }
                copy(
                    Pointer::new(lists as usize),
                    0,
                    (n as usize * size).min(MAX_COPY_BYTES),
                )
            }
            _ => ClientMemory::default(),
        };
        gl(cc).call_lists(n, ty, &block)
    })
}

/// `glGetPointerv(pname, params)`: the program's own pointers. The pointers of what
/// minigl does not model (the colour-index array, feedback and selection buffers) are
/// NULL; another pname is `GL_INVALID_ENUM`, as in Mesa.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    on_current("glGetPointerv", |cc| {
        let value = match pname {
            GL_VERTEX_ARRAY_POINTER => cc.pointers.arrays[0].addr,
            GL_NORMAL_ARRAY_POINTER => cc.pointers.arrays[1].addr,
            GL_COLOR_ARRAY_POINTER => cc.pointers.arrays[2].addr,
            GL_EDGE_FLAG_ARRAY_POINTER => cc.pointers.arrays[3].addr,
            GL_TEXTURE_COORD_ARRAY_POINTER => cc.pointers.arrays[4].addr,
            GL_INDEX_ARRAY_POINTER | GL_FEEDBACK_BUFFER_POINTER | GL_SELECTION_BUFFER_POINTER => 0,
            _ => return report(cc, GlError::InvalidEnum),
        };
        if params.is_null() {
            return report(cc, GlError::InvalidValue);
        }
        crate::trace::comment(&format!("glGetPointerv {pname:#x} -> {value:#x}"));
        // SAFETY: GL's contract: `params` has room for one pointer (checked non-null).
        unsafe { params.write_unaligned(value as *mut c_void) }
    })
}
