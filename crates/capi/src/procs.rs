//! Function addresses by name, for `OSMesaGetProcAddress` and `glutGetProcAddress`:
//! minigl's generated GL wrappers, this crate's hand-written exports (listed by
//! `build.rs`) and the unmodelled stubs.

use std::ffi::c_void;

include!(concat!(env!("OUT_DIR"), "/hand_written.rs"));

/// The address of the exported function `name`, or `None`.
pub fn address(name: &str) -> Option<*const c_void> {
    crate::gl_exports::address(name)
        .or_else(|| hand_address(name))
        .or_else(|| crate::unmodelled::stub_address(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_of_export_is_found() {
        assert_eq!(
            address("glVertex3f"),
            Some(crate::gl_exports::vertex3f as *const c_void)
        );
        assert!(address("OSMesaMakeCurrent").is_some());
        assert!(address("glGetString").is_some());
        assert!(address("glTexImage2D").is_some());
        assert_eq!(address("glBogus"), None);
    }
}
