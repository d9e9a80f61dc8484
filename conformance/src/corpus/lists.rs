//! Display lists (GL 1.5 section 5.4): compiling and executing, nesting up to
//! `GL_MAX_LIST_NESTING`, `glCallLists` with every type of Table 5.2 and the list base,
//! `GL_COMPILE_AND_EXECUTE`, vertex arrays read at compile time, `glBegin` and `glEnd`
//! in different lists, commands executed at once, names as Mesa allocates them, errors.

use super::{Builder, GenCase, BG};
use crate::compare::Class;

fn text_case(name: &str, about: &str, size: u32, body: &str) -> GenCase {
    let mut b = Builder::new(name, Class::Exact, about, size, size);
    b.clear(BG);
    for line in body.lines() {
        b.l(line);
    }
    b.finish()
}

/// Every display-list case.
pub fn cases() -> Vec<GenCase> {
    vec![
        text_case(
            "lists/calls",
            "lists calling lists, GL_COMPILE_AND_EXECUTE, glCallLists with every type of Table 5.2 and glListBase, glDrawArrays compiled with the arrays of compile time, glBegin and glEnd in separate lists, glCallList between glBegin and glEnd, errors raised when the list runs",
            64,
            include_str!("lists_calls.glt"),
        ),
        text_case(
            "lists/nesting",
            "a list that calls itself stops at GL_MAX_LIST_NESTING (64): 64 translations, no error",
            16,
            include_str!("lists_nesting.glt"),
        ),
        text_case(
            "lists/names-errors",
            "glGenLists names as Mesa allocates them (one above the highest ever reserved or defined), glIsList, glDeleteLists, GL_LIST_INDEX/MODE/BASE, and the errors of glNewList, glEndList, glGenLists, glDeleteLists, glCallLists",
            16,
            include_str!("lists_names_errors.glt"),
        ),
    ]
}
