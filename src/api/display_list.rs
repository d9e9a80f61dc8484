//! Display lists (GL 1.5 section 5.4): `glNewList`, `glEndList`, `glCallList`,
//! `glCallLists`, `glListBase`, `glGenLists`, `glDeleteLists`, `glIsList`.
//!
//! A list is a sequence of [`Call`]s, the representation of a `.glt` stream and of a
//! recording: compiling appends each call the context receives (see
//! [`super::dispatch`]), executing replays them through the same path as a stream
//! ([`crate::glt::replay_call`]). The commands section 5.4 executes immediately (queries,
//! client state, `glGenLists`, …) are never compiled; vertex array draws are compiled as
//! the calls they stand for, with the arrays read at compile time. GL errors of compiled
//! commands happen when the list executes.
//!
//! Names are allocated as Mesa 22.3 allocates them: one above the highest name ever
//! reserved or defined, never reused after deletion (`_mesa_HashFindFreeKeyBlock`).

use std::collections::HashMap;
use std::sync::Arc;

use super::context::{Context, MemoryError};
use super::query::GetValue;
use crate::gl::*;
use crate::glt::Call;

/// Deepest nesting of `glCallList` (`GL_MAX_LIST_NESTING`, Mesa's 64): a call beyond it
/// is ignored.
pub const MAX_LIST_NESTING: u32 = 64;

/// The list under construction.
#[derive(Clone, Debug)]
struct Compiling {
    name: u32,
    mode: GLenum,
    calls: Vec<Call>,
}

/// The display lists of a context.
#[derive(Clone, Debug, Default)]
pub struct DisplayLists {
    lists: HashMap<u32, Arc<Vec<Call>>>,
    /// Highest name ever reserved or defined.
    max_name: u32,
    compiling: Option<Compiling>,
    /// `glListBase`.
    base: u32,
    /// Lists being executed (nesting depth).
    depth: u32,
}

impl DisplayLists {
    /// True when calls are to be compiled: a list is under construction and no list is
    /// being executed (a called list's commands are not copied into the new list).
    pub fn recording(&self) -> bool {
        self.compiling.is_some() && self.depth == 0
    }

    /// Appends `call` to the list under construction; true when it is to be executed too
    /// (`GL_COMPILE_AND_EXECUTE`).
    pub fn compile(&mut self, call: Call) -> bool {
        match &mut self.compiling {
            Some(c) => {
                c.calls.push(call);
                c.mode == GL_COMPILE_AND_EXECUTE
            }
            None => true,
        }
    }

    /// Whether the list under construction also executes.
    pub fn executes(&self) -> bool {
        match &self.compiling {
            Some(c) => c.mode == GL_COMPILE_AND_EXECUTE,
            None => true,
        }
    }

    /// Runs calls that are not to be compiled (a compiled draw's calls executed in
    /// `GL_COMPILE_AND_EXECUTE` mode), as a list's calls are.
    pub(crate) fn depth_enter(&mut self) {
        self.depth += 1;
    }

    /// Ends [`DisplayLists::depth_enter`].
    pub(crate) fn depth_leave(&mut self) {
        self.depth -= 1;
    }

    /// The calls of list `name`, if it is defined.
    pub fn get(&self, name: u32) -> Option<&[Call]> {
        self.lists.get(&name).map(|l| l.as_slice())
    }
}

/// Bytes of one name of `glCallLists` type `ty` (GL 1.5 Table 5.2), `None` for a type
/// it does not take.
fn name_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return None,
    })
}

/// Offset `k` of `glCallLists` (Table 5.2): the value at `bytes`, as a signed offset
/// from the list base.
fn name_offset(ty: GLenum, b: &[u8]) -> i64 {
    match ty {
        GL_BYTE => i64::from(b[0] as i8),
        GL_UNSIGNED_BYTE => i64::from(b[0]),
        GL_SHORT => i64::from(i16::from_ne_bytes([b[0], b[1]])),
        GL_UNSIGNED_SHORT => i64::from(u16::from_ne_bytes([b[0], b[1]])),
        GL_INT => i64::from(i32::from_ne_bytes([b[0], b[1], b[2], b[3]])),
        GL_UNSIGNED_INT => i64::from(u32::from_ne_bytes([b[0], b[1], b[2], b[3]])),
        GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64,
        // GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian unsigned bytes.
        _ => b.iter().fold(0i64, |acc, &x| acc * 256 + i64::from(x)),
    }
}

impl Context {
    /// The display lists (read-only), for tools and tests.
    pub fn display_lists(&self) -> &DisplayLists {
        &self.lists
    }

    /// `glNewList` (Mesa's order of checks: Begin/End, name, mode, a list already open).
    pub(crate) fn new_list_impl(&mut self, name: u32, mode: GLenum) {
        if self.inside_begin_end() {
            return;
        }
        if name == 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            self.set_error(GL_INVALID_ENUM);
            return;
        }
        if self.lists.compiling.is_some() {
            self.set_error(GL_INVALID_OPERATION);
            return;
        }
        self.lists.compiling = Some(Compiling {
            name,
            mode,
            calls: Vec::new(),
        });
    }

    /// `glEndList`: the list replaces any list of its name.
    pub(crate) fn end_list_impl(&mut self) {
        if self.inside_begin_end() {
            return;
        }
        let Some(c) = self.lists.compiling.take() else {
            self.set_error(GL_INVALID_OPERATION);
            return;
        };
        self.lists.max_name = self.lists.max_name.max(c.name);
        self.lists.lists.insert(c.name, Arc::new(c.calls));
    }

    /// Whether calls run straight from the application: no list is being compiled or
    /// executed.
    pub(crate) fn immediate(&self) -> bool {
        self.lists.compiling.is_none() && self.lists.depth == 0
    }

    /// Executes list `name` (nothing when it is not defined or nesting is too deep).
    pub(crate) fn call_list_impl(&mut self, name: u32) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(calls) = self.lists.lists.get(&name).cloned() else {
            return;
        };
        self.lists.depth += 1;
        for call in calls.iter() {
            crate::glt::replay_call(call, self);
        }
        self.lists.depth -= 1;
        // Mesa draws a list's primitives when it runs (`vbo_save_playback_vertex_list`):
        // they do not join the immediate-mode primitives that follow.
        if self.lists.depth == 0 && self.begin_mode.is_none() {
            self.draw_pending();
        }
    }

    /// `glCallLists`: list base + each offset in `lists`, read as `ty`.
    pub(crate) fn call_lists_impl(&mut self, n: i32, ty: GLenum, lists: &ClientMemory) {
        let Some(size) = name_size(ty) else {
            self.set_error(GL_INVALID_ENUM);
            return;
        };
        if n < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        let need = n as usize * size;
        let Some(bytes) = lists.get(0, need) else {
            self.set_error(GL_INVALID_OPERATION);
            self.memory_error.get_or_insert(MemoryError {
                function: "glCallLists",
                detail: format!(
                    "{n} names of {size} bytes need {need} bytes; the block holds {}",
                    lists.len()
                ),
            });
            return;
        };
        let base = i64::from(self.lists.base);
        for chunk in bytes.chunks_exact(size) {
            let name = (base + name_offset(ty, chunk)) as u32;
            self.call_list_impl(name);
        }
    }

    /// `glListBase`.
    pub(crate) fn list_base_impl(&mut self, base: u32) {
        if self.inside_begin_end() {
            return;
        }
        self.lists.base = base;
    }

    /// `glGenLists`: `range` consecutive unused names, reserved (as empty lists).
    pub(crate) fn gen_lists_impl(&mut self, range: i32) -> u32 {
        if self.inside_begin_end() {
            return 0;
        }
        if range < 0 {
            self.set_error(GL_INVALID_VALUE);
            return 0;
        }
        if range == 0 {
            return 0;
        }
        let Some(last) = self.lists.max_name.checked_add(range as u32) else {
            return 0;
        };
        let first = self.lists.max_name + 1;
        for name in first..=last {
            self.lists.lists.insert(name, Arc::new(Vec::new()));
        }
        self.lists.max_name = last;
        first
    }

    /// `glDeleteLists`.
    pub(crate) fn delete_lists_impl(&mut self, first: u32, range: i32) {
        if self.inside_begin_end() {
            return;
        }
        if range < 0 {
            self.set_error(GL_INVALID_VALUE);
            return;
        }
        for k in 0..range as u32 {
            if let Some(name) = first.checked_add(k) {
                self.lists.lists.remove(&name);
            }
        }
    }

    /// `glIsList`.
    pub(crate) fn is_list_impl(&mut self, name: u32) -> bool {
        if self.inside_begin_end() {
            return false;
        }
        self.lists.lists.contains_key(&name)
    }

    /// `glGet*` of display-list state (GL 1.5 Table 6.31), `None` for other names.
    pub(crate) fn get_list_state(&self, pname: GLenum) -> Option<GetValue> {
        let l = &self.lists;
        let v = match pname {
            GL_LIST_BASE => i64::from(l.base),
            GL_LIST_INDEX => l.compiling.as_ref().map_or(0, |c| i64::from(c.name)),
            GL_LIST_MODE => l.compiling.as_ref().map_or(0, |c| i64::from(c.mode)),
            GL_MAX_LIST_NESTING => i64::from(MAX_LIST_NESTING),
            _ => return None,
        };
        Some(GetValue::Int(vec![v]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn call_lists_offsets_follow_table_5_2() {
        assert_eq!(name_offset(GL_BYTE, &[0xFF]), -1);
        assert_eq!(name_offset(GL_2_BYTES, &[1, 2]), 258);
        assert_eq!(name_offset(GL_3_BYTES, &[1, 0, 2]), 65538);
        assert_eq!(name_offset(GL_4_BYTES, &[0, 0, 1, 0]), 256);
        assert_eq!(name_offset(GL_FLOAT, &2.75f32.to_ne_bytes()), 2);
        assert_eq!(name_size(GL_DOUBLE), None);
    }
}
