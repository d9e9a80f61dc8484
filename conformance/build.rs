//! Builds the corpus into the library: every file of `cases/` (`.glt`) and `golden/`
//! (`.png`, `.txt`) becomes an entry of a generated table, so the `minigl` command runs
//! the conformance corpus from any directory (`cargo install` installs no data files).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn files_below(dir: &Path, exts: &[&str], out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            files_below(&path, exts, out);
        } else if path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| exts.contains(&e))
        {
            out.push(path);
        }
    }
}

/// `("area/name.ext", include_bytes!("/abs/path"))` entries for the files below `dir`.
fn table(root: &Path, dir: &str, exts: &[&str]) -> String {
    let base = root.join(dir);
    let mut files = Vec::new();
    files_below(&base, exts, &mut files);
    files.sort();
    let mut s = String::new();
    for f in files {
        let rel = f
            .strip_prefix(&base)
            .expect("below the folder")
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join("/");
        let _ = writeln!(
            s,
            "    ({rel:?}, include_bytes!({:?})),",
            f.display().to_string()
        );
    }
    s
}

fn main() {
    let root = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    println!("cargo:rerun-if-changed=cases");
    println!("cargo:rerun-if-changed=golden");
    let code = format!(
        "/// Every case file: path below `cases/`, bytes.\n\
         pub static CASES: &[(&str, &[u8])] = &[\n{}];\n\
         /// Every golden file: path below `golden/`, bytes.\n\
         pub static GOLDEN: &[(&str, &[u8])] = &[\n{}];\n",
        table(&root, "cases", &["glt"]),
        table(&root, "golden", &["png", "txt"]),
    );
    let out =
        PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets it")).join("embedded.rs");
    std::fs::write(out, code).expect("OUT_DIR is writable");
}
