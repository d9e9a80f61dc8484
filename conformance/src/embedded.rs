//! The corpus and its goldens as built into the library (by `build.rs`, from the
//! package's `cases/` and `golden/` folders), so that the harness runs from any
//! directory. A folder given on the command line (`--cases`, `--golden`) replaces them.

mod table {
    include!(concat!(env!("OUT_DIR"), "/embedded.rs"));
}

/// The folder the built-in cases came from, as case paths name it.
pub const CASES_FOLDER: &str = "conformance/cases";

/// The folder the built-in goldens came from.
pub const GOLDEN_FOLDER: &str = "conformance/golden";

/// Every built-in case file: its path below `cases/` (`depth/func-less.glt`) and text.
pub fn case_files() -> impl Iterator<Item = (&'static str, &'static [u8])> {
    table::CASES.iter().copied()
}

/// The built-in golden file at `rel` below `golden/` (`depth/func-less.png`).
pub fn golden_file(rel: &str) -> Option<&'static [u8]> {
    table::GOLDEN
        .binary_search_by(|(name, _)| (*name).cmp(rel))
        .ok()
        .map(|i| table::GOLDEN[i].1)
}

/// Every built-in golden file's path below `golden/`.
pub fn golden_names() -> impl Iterator<Item = &'static str> {
    table::GOLDEN.iter().map(|(name, _)| *name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_corpus_is_the_folder() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut n = 0;
        for (rel, bytes) in case_files() {
            assert_eq!(
                std::fs::read(root.join("cases").join(rel)).unwrap(),
                bytes,
                "{rel}"
            );
            n += 1;
        }
        assert!(n > 100, "{n} cases built in");
        let goldens: Vec<&str> = golden_names().collect();
        let mut sorted = goldens.clone();
        sorted.sort_unstable();
        assert_eq!(goldens, sorted, "binary search needs sorted names");
        let first = goldens[0];
        assert_eq!(
            golden_file(first).unwrap(),
            std::fs::read(root.join("golden").join(first)).unwrap()
        );
        assert!(golden_file("no/such.png").is_none());
    }
}
