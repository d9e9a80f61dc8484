//! `impl Gl for Context`: where each call goes before it is executed.
//!
//! While a display list is under construction (GL 1.5 section 5.4) a call is compiled
//! into it as a [`Call`](crate::glt::Call), and executed too in `GL_COMPILE_AND_EXECUTE`
//! mode; the commands section 5.4 lists as executed immediately are never compiled, and
//! vertex array draws compile as the calls they stand for ([`super::array_draw`]).
//! Calls that are not vertex attributes first flush Mesa's immediate-mode buffer model
//! ([`super::immediate`]). Execution is the [`Exec`] trait, implemented in
//! [`super::gl_impl`].

use super::context::Context;
use crate::gl::types::*;
use crate::Gl;

/// How a call is treated while a list is compiled, and whether it flushes.
#[derive(Clone, Copy)]
struct Class {
    /// Compiled into the list under construction (otherwise executed at once).
    compiled: bool,
    /// Draws stored immediate-mode vertices first (Mesa's `FLUSH_VERTICES`).
    flushes: bool,
}

const fn starts_with(s: &str, prefix: &str) -> bool {
    let (s, p) = (s.as_bytes(), prefix.as_bytes());
    if s.len() < p.len() {
        return false;
    }
    let mut i = 0;
    while i < p.len() {
        if s[i] != p[i] {
            return false;
        }
        i += 1;
    }
    true
}

const fn eq(a: &str, b: &str) -> bool {
    a.len() == b.len() && starts_with(a, b)
}

const fn any_eq(name: &str, names: &[&str]) -> bool {
    let mut i = 0;
    while i < names.len() {
        if eq(name, names[i]) {
            return true;
        }
        i += 1;
    }
    false
}

/// Commands executed immediately while a list is compiled (GL 1.5 section 5.4), besides
/// every `glGet*` and `glIs*`, and the array draws, which compile as their elements.
const IMMEDIATE: &[&str] = &[
    "glNewList",
    "glEndList",
    "glGenLists",
    "glDeleteLists",
    "glReadPixels",
    "glPixelStorei",
    "glPixelStoref",
    "glFlush",
    "glFinish",
    "glVertexPointer",
    "glNormalPointer",
    "glColorPointer",
    "glEdgeFlagPointer",
    "glTexCoordPointer",
    "glInterleavedArrays",
    "glEnableClientState",
    "glDisableClientState",
    "glPushClientAttrib",
    "glPopClientAttrib",
    "glArrayElement",
    "glDrawArrays",
    "glDrawElements",
    "glDrawRangeElements",
    "glMultiDrawArrays",
    "glMultiDrawElements",
];

/// Calls that set vertex attributes or delimit primitives, and queries that need no
/// drawing: they do not flush Mesa's immediate-mode buffer.
const NO_FLUSH_PREFIXES: &[&str] = &[
    "glVertex2",
    "glVertex3",
    "glVertex4",
    "glNormal3",
    "glColor3",
    "glColor4",
    "glTexCoord2",
    "glMaterial",
    "glGet",
    "glIs",
    "glCallList",
];

const fn classify(name: &str) -> Class {
    let immediate = starts_with(name, "glGet")
        || starts_with(name, "glIs")
        || starts_with(name, "glu")
        || any_eq(name, IMMEDIATE);
    let mut attribute = any_eq(
        name,
        &[
            "glBegin",
            "glEnd",
            "glEdgeFlag",
            "glEdgeFlagv",
            "glArrayElement",
        ],
    ) || starts_with(name, "glu");
    let mut i = 0;
    while i < NO_FLUSH_PREFIXES.len() {
        if starts_with(name, NO_FLUSH_PREFIXES[i]) && !eq(name, "glVertexPointer") {
            attribute = true;
        }
        i += 1;
    }
    Class {
        compiled: !immediate,
        flushes: !attribute,
    }
}

macro_rules! define_dispatch {
    ($($method:ident $cname:literal ($($p:ident : $kind:ident $t:tt),*) $(-> $ret:ty)?;)*) => {
        /// The GL commands as minigl executes them, without display-list compilation.
        #[allow(clippy::too_many_arguments)]
        pub(crate) trait Exec {
            $(
                fn $method(&mut self $(, $p: $crate::gl_param_type!($kind $t))*) $(-> $ret)?;
            )*
        }

        #[allow(clippy::too_many_arguments)]
        impl Gl for Context {
            $(
                #[allow(unreachable_code)]
                fn $method(&mut self $(, $p: $crate::gl_param_type!($kind $t))*) $(-> $ret)? {
                    const CLASS: Class = classify($cname);
                    if CLASS.compiled && self.lists.recording() {
                        let args = vec![$($crate::glt::record_arg!($kind $t, $p)),*];
                        if let Some(call) = $crate::glt::make_call($cname, args) {
                            if !self.lists.compile(call) {
                                return Default::default();
                            }
                        }
                    }
                    if CLASS.flushes && self.begin_mode.is_none() {
                        self.draw_pending();
                        self.imm.flush();
                    }
                    <Context as Exec>::$method(self $(, $p)*)
                }
            )*

            fn utility_state(&mut self) -> &mut $crate::utility::UtilityState {
                &mut self.utility
            }

            fn unmodelled_calls(&self) -> &[$crate::Unmodelled] {
                &self.unmodelled
            }

            fn unmodelled_count(&self) -> usize {
                self.unmodelled_count
            }

            fn read_pixels_len(&mut self, width: GLsizei, height: GLsizei) -> usize {
                super::pixels::read_pixels_len(&self.state.pack, width, height)
                    .unwrap_or(usize::MAX)
            }
        }
    };
}

crate::for_each_gl_function!(define_dispatch);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calls_are_classified_by_section_5_4() {
        for name in [
            "glGetFloatv",
            "glIsEnabled",
            "glIsList",
            "glGenLists",
            "glFinish",
            "glVertexPointer",
        ] {
            assert!(!classify(name).compiled, "{name}");
        }
        for name in [
            "glVertex3f",
            "glCallList",
            "glListBase",
            "glEnable",
            "glBegin",
        ] {
            assert!(classify(name).compiled, "{name}");
        }
        for name in [
            "glVertex3f",
            "glColor4ub",
            "glEdgeFlag",
            "glBegin",
            "glGetError",
        ] {
            assert!(!classify(name).flushes, "{name}");
        }
        for name in [
            "glVertexPointer",
            "glEnable",
            "glClear",
            "glEdgeFlagPointer",
            "glEndList",
        ] {
            assert!(classify(name).flushes, "{name}");
        }
    }
}
