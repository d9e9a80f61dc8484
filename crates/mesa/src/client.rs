//! Client memory on Mesa. Mesa dereferences vertex array pointers when it draws, so
//! this backend (1) keeps every block Mesa's array state may point into alive, and
//! (2) checks each call that reads client memory before Mesa sees it: a call that would
//! read past the end of a block is not made; Mesa gets the same call with nothing to
//! read (a count of 0) instead, so that it still raises the error it would raise for
//! the arguments or the state, and otherwise the call sets `GL_INVALID_OPERATION` and is
//! reported by [`MesaContext::memory_error`].
//!
//! The array state is mirrored in a minigl [`Context`](minigl::Context) of one pixel
//! that receives only the client-state calls, `glBegin`/`glEnd` and the display-list
//! calls (so it knows whether a list left a `glBegin` open): minigl validates these
//! calls as Mesa 22.3 does (tested in `tests/arrays.rs`), so its arrays are Mesa's.
//! Mesa reads `glGet*` and `glGetError` between `glBegin` and `glEnd` as errors, so
//! the mirror is never queried from Mesa.

use crate::MesaContext;
use minigl::gl::types::*;
use minigl::gl::{ClientMemory, *};
use minigl::Gl;

/// Arrays minigl does not model; their enables are not passed to Mesa, which would
/// read them from a null pointer.
pub(crate) const UNMODELLED_ARRAYS: [GLenum; 3] =
    [GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY];

/// Arrays whose last block is kept alive besides the mirror's (in case Mesa took a
/// pointer the mirror refused): vertex, normal, colour, edge flag, texture coordinates,
/// interleaved.
pub(crate) const SLOTS: usize = 6;

impl MesaContext {
    /// The first call refused because it would have read past the end of its client
    /// memory, if any.
    pub fn memory_error(&self) -> Option<&str> {
        self.memory_error.as_deref()
    }

    /// Remembers `block` as the last one passed for array `slot`.
    pub(crate) fn keep(&mut self, slot: usize, block: &ClientMemory) {
        self.last_blocks[slot] = block.clone();
    }

    /// Whether every enabled array holds elements `0..=max` (`None`: no element).
    pub(crate) fn arrays_fit(&mut self, max: Option<usize>) -> bool {
        match max {
            None => true,
            Some(m) => self.mirror.client_arrays().reads_fit(m),
        }
    }

    /// Refuses a call that would read past the end of client memory: `zero` makes the
    /// same call with nothing to read, so that Mesa raises any error the arguments or
    /// the state call for; if it raises none, the call sets `GL_INVALID_OPERATION`.
    pub(crate) fn refuse(
        &mut self,
        function: &str,
        detail: String,
        zero: impl FnOnce(&mut MesaContext),
    ) {
        if self.mirror.inside_begin_end_state() {
            // Mesa rejects the call with GL_INVALID_OPERATION; glGetError would too.
            zero(self);
            return;
        }
        let before = self.get_error();
        zero(self);
        let after = self.get_error();
        if self.pending_error == 0 {
            self.pending_error = [before, after, GL_INVALID_OPERATION]
                .into_iter()
                .find(|&e| e != 0)
                .unwrap_or(GL_INVALID_OPERATION);
        }
        if after == 0 && self.memory_error.is_none() {
            self.memory_error = Some(format!(
                "{function} reads past the end of its client memory: {detail}"
            ));
        }
    }
}

/// Calls the mirror receives besides the `gl*Pointer` calls (which have their own
/// methods): those that change the client state, `glBegin`/`glEnd` and display lists.
pub(crate) const fn mirrored(name: &str) -> bool {
    const NAMES: [&str; 12] = [
        "glBegin",
        "glEnd",
        "glNewList",
        "glEndList",
        "glCallList",
        "glCallLists",
        "glListBase",
        "glGenLists",
        "glDeleteLists",
        "glDisableClientState",
        "glPushClientAttrib",
        "glPopClientAttrib",
    ];
    let mut i = 0;
    while i < NAMES.len() {
        let (a, b) = (NAMES[i].as_bytes(), name.as_bytes());
        if a.len() == b.len() {
            let mut k = 0;
            while k < a.len() && a[k] == b[k] {
                k += 1;
            }
            if k == a.len() {
                return true;
            }
        }
        i += 1;
    }
    false
}
