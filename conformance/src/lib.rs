//! minigl's conformance harness: the corpus of call streams and the goldens Mesa
//! llvmpipe rendered for them (both built into this library, see [`embedded`]), the
//! generators that write the corpus ([`corpus`]), the comparison classes ([`compare`]),
//! the runner that renders every case through minigl and Mesa ([`run`]), the HTML report
//! ([`report`]) and the bench ([`bench`]). The `minigl` command is a thin front over it.

/// `println!` that never panics: a closed standard output (`minigl ... | head`) ends the
/// output quietly instead of aborting the command.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

pub mod bench;
pub mod case;
pub mod compare;
pub mod corpus;
pub mod diff;
pub mod embedded;
pub mod fuzz;
pub mod report;
pub mod run;
