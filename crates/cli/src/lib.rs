//! The `minigl` command's library: the conformance corpus generator, the comparison
//! classes, the harness that runs every case through minigl and Mesa, the HTML report, and
//! the bench.

pub mod bench;
pub mod case;
/// `println!` that never panics: a closed standard output (`minigl ... | head`) ends the
/// output quietly instead of aborting the command.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

pub mod compare;
pub mod conformance;
pub mod corpus;
pub mod demos;
pub mod diff;
pub mod report;
