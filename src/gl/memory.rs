//! [`ClientMemory`]: a block of client memory that a GL command reads (GL 1.5 section
//! 2.8's vertex arrays, `glDrawElements`' indices, `glCallLists`' names).
//!
//! In C these commands take a pointer that GL dereferences when it draws. minigl's
//! [`Gl`](crate::Gl) trait takes the memory itself instead: an immutable, reference-counted
//! byte block, cheap to clone, that the context keeps alive for as long as its state points
//! at it. The same block is what a `.glt` stream writes inline (`{0 0 1  1 0 0}`), what the
//! recorder keeps, what a display list holds and what the Mesa backend hands to Mesa.
//!
//! # The contract
//! - A block is built by copying ([`ClientMemory::from_slice`], [`ClientMemory::from_bytes`]);
//!   after that nobody can change it. A caller holding C pointers (a C library) copies the
//!   bytes a draw reads at each draw and passes the copy.
//! - Values are in the machine's byte order, laid out as the C type the command names
//!   (`GL_FLOAT`: 4 bytes each); strides are in bytes over the block.
//! - A draw that would read past the end of a block reads nothing: it is refused with
//!   `GL_INVALID_OPERATION` and reported (never a read of other memory).

use std::sync::Arc;

/// An immutable block of client memory; clones share the bytes.
#[derive(Clone, Default, PartialEq, Eq, Hash)]
pub struct ClientMemory(Arc<[u8]>);

/// A value that can be laid out in client memory: the C scalar types.
pub trait MemoryValue: Copy {
    /// The value's bytes in the machine's order.
    fn put(self, out: &mut Vec<u8>);
}

macro_rules! memory_value {
    ($($t:ty),*) => {$(
        impl MemoryValue for $t {
            fn put(self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_ne_bytes());
            }
        }
    )*};
}
memory_value!(f32, f64, i8, u8, i16, u16, i32, u32);

impl ClientMemory {
    /// A copy of `bytes`.
    pub fn from_bytes(bytes: &[u8]) -> ClientMemory {
        ClientMemory(Arc::from(bytes))
    }

    /// A copy of `values`, laid out as C lays out the array.
    pub fn from_slice<T: MemoryValue>(values: &[T]) -> ClientMemory {
        let mut bytes = Vec::with_capacity(std::mem::size_of_val(values));
        for &v in values {
            v.put(&mut bytes);
        }
        ClientMemory(Arc::from(bytes))
    }

    /// The bytes.
    pub fn bytes(&self) -> &[u8] {
        &self.0
    }

    /// Length in bytes.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True for a block of no bytes (also the initial, unset pointer).
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The address of the first byte, for backends that hand the block to C. It stays
    /// valid while any clone of this block lives.
    pub fn as_ptr(&self) -> *const u8 {
        self.0.as_ptr()
    }

    /// `n` bytes at `offset`, or `None` when they are not all inside the block.
    pub fn get(&self, offset: usize, n: usize) -> Option<&[u8]> {
        self.0.get(offset..offset.checked_add(n)?)
    }
}

impl std::fmt::Debug for ClientMemory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ClientMemory({} bytes)", self.0.len())
    }
}

impl<T: MemoryValue> From<&[T]> for ClientMemory {
    fn from(values: &[T]) -> ClientMemory {
        ClientMemory::from_slice(values)
    }
}

impl<T: MemoryValue, const N: usize> From<&[T; N]> for ClientMemory {
    fn from(values: &[T; N]) -> ClientMemory {
        ClientMemory::from_slice(values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_copy_and_share() {
        let m = ClientMemory::from_slice(&[1.0f32, 2.0]);
        assert_eq!(m.len(), 8);
        assert_eq!(m.get(4, 4), Some(&2.0f32.to_ne_bytes()[..]));
        assert_eq!(m.get(5, 4), None);
        assert_eq!(m.get(usize::MAX, 2), None);
        let c = m.clone();
        assert_eq!(c.as_ptr(), m.as_ptr());
        assert_eq!(ClientMemory::from(&[1u16, 2]).bytes(), &[1, 0, 2, 0]);
        assert!(ClientMemory::default().is_empty());
    }
}
