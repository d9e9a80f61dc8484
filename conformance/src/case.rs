//! Conformance cases: `conformance/cases/**/*.glt` (built into the library, or read
//! from a folder), each with a header of
//! `# class: EXACT|SHADED|LOOSE`, `# about: ...` and, for a LOOSE case, `# reason: ...`
//! naming the spec section that allows the looser comparison.

use crate::compare::Class;
use std::path::{Path, PathBuf};

/// One case of the corpus.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Path below the cases folder without `.glt`, `/`-separated (`depth/func-less`).
    pub name: String,
    /// The file.
    pub path: PathBuf,
    /// How its images are compared.
    pub class: Class,
    /// What it tests.
    pub about: String,
    /// Why it is not EXACT or SHADED (required for LOOSE).
    pub reason: Option<String>,
    /// The stream text.
    pub text: String,
}

/// The header of a case: the leading `#` comment lines.
#[derive(Clone, Debug, PartialEq)]
pub struct Header {
    /// `# class:`
    pub class: Class,
    /// `# about:`
    pub about: String,
    /// `# reason:`
    pub reason: Option<String>,
}

/// Reads the header of the stream `text` (named `file` in errors). The keys `class`,
/// `about` and `reason` are read from the comment lines before the first other line;
/// `class` and `about` are required, and `reason` too when the class is LOOSE.
pub fn parse_header(text: &str, file: &str) -> Result<Header, String> {
    let mut class = None;
    let mut about = None;
    let mut reason = None;
    let mut last_line = 1;
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        last_line = n;
        let Some(rest) = line.strip_prefix('#') else {
            break;
        };
        let Some((key, value)) = rest.split_once(':') else {
            continue;
        };
        let value = value.trim();
        let col = line.find(value).map_or(1, |c| c + 1);
        match key.trim() {
            "class" => {
                class = Some(
                    value
                        .parse::<Class>()
                        .map_err(|e| format!("{file}:{n}:{col}: {e}"))?,
                )
            }
            "about" if !value.is_empty() => about = Some(value.to_string()),
            "reason" if !value.is_empty() => reason = Some(value.to_string()),
            _ => {}
        }
    }
    let class = class
        .ok_or_else(|| format!("{file}:1:1: missing `# class: EXACT|SHADED|LOOSE` header line"))?;
    let about = about.ok_or_else(|| format!("{file}:1:1: missing `# about: ...` header line"))?;
    if class == Class::Loose && reason.is_none() {
        return Err(format!(
            "{file}:{last_line}:1: a LOOSE case needs a `# reason: ...` line naming the spec section"
        ));
    }
    Ok(Header {
        class,
        about,
        reason,
    })
}

/// Where cases are read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Cases {
    /// The corpus built into the library ([`crate::embedded`]).
    BuiltIn,
    /// Every `*.glt` below this folder.
    Dir(PathBuf),
}

impl Cases {
    /// The cases, sorted by name, with their headers read.
    pub fn load(&self) -> Result<Vec<Case>, String> {
        match self {
            Cases::BuiltIn => built_in(),
            Cases::Dir(dir) => discover(dir),
        }
    }

    /// `the built-in corpus` or the folder.
    pub fn describe(&self) -> String {
        match self {
            Cases::BuiltIn => "the built-in corpus".to_string(),
            Cases::Dir(d) => d.display().to_string(),
        }
    }
}

/// The corpus built into the library, sorted by name, with its headers read.
pub fn built_in() -> Result<Vec<Case>, String> {
    let mut cases = Vec::new();
    for (rel, bytes) in crate::embedded::case_files() {
        let path = Path::new(crate::embedded::CASES_FOLDER).join(rel);
        let text = std::str::from_utf8(bytes)
            .map_err(|e| format!("{}: not UTF-8: {e}", path.display()))?
            .to_string();
        let header = parse_header(&text, &path.display().to_string())?;
        cases.push(Case {
            name: rel.strip_suffix(".glt").unwrap_or(rel).to_string(),
            path,
            class: header.class,
            about: header.about,
            reason: header.reason,
            text,
        });
    }
    cases.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(cases)
}

/// Every `*.glt` below `dir`, sorted by name, with its header read.
pub fn discover(dir: &Path) -> Result<Vec<Case>, String> {
    let files = files_below(dir, &["glt"])?;
    let mut cases = Vec::with_capacity(files.len());
    for path in files {
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        let header = parse_header(&text, &path.display().to_string())?;
        let rel = path.strip_prefix(dir).unwrap_or(&path).with_extension("");
        let name = rel
            .components()
            .map(|c| c.as_os_str().to_string_lossy())
            .collect::<Vec<_>>()
            .join("/");
        cases.push(Case {
            name,
            path,
            class: header.class,
            about: header.about,
            reason: header.reason,
            text,
        });
    }
    Ok(cases)
}

/// Every file below `dir` (recursively) whose extension is one of `exts`, sorted.
pub fn files_below(dir: &Path, exts: &[&str]) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries =
            std::fs::read_dir(&d).map_err(|e| format!("{}: cannot list: {e}", d.display()))?;
        for entry in entries {
            let path = entry.map_err(|e| format!("{}: {e}", d.display()))?.path();
            if path.is_dir() {
                stack.push(path);
            } else if path
                .extension()
                .is_some_and(|e| exts.iter().any(|x| e == *x))
            {
                out.push(path);
            }
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_header() {
        let h = parse_header(
            "# class: SHADED\n# about: a lit sphere\n@size 8 8\n",
            "x.glt",
        )
        .unwrap();
        assert_eq!(h.class, Class::Shaded);
        assert_eq!(h.about, "a lit sphere");
        assert_eq!(h.reason, None);
    }

    #[test]
    fn header_errors_name_file_line_and_column() {
        let e = parse_header("# class: FUZZY\n# about: x\n", "a/b.glt").unwrap_err();
        assert!(e.starts_with("a/b.glt:1:10: unknown class `FUZZY`"), "{e}");
        let e = parse_header("# about: x\nglFlush\n", "c.glt").unwrap_err();
        assert!(e.contains("c.glt:1:1: missing `# class"), "{e}");
        let e = parse_header("# class: EXACT\nglFlush\n# about: too late\n", "d.glt").unwrap_err();
        assert!(e.contains("missing `# about"), "{e}");
        let e = parse_header("# class: LOOSE\n# about: lines\n@size 4 4\n", "e.glt").unwrap_err();
        assert!(
            e.contains("e.glt:3:1: a LOOSE case needs a `# reason"),
            "{e}"
        );
    }

    #[test]
    fn loose_with_reason_is_accepted() {
        let h = parse_header(
            "# class: LOOSE\n# about: lines\n# reason: GL 1.5 section 3.4.1\n",
            "f.glt",
        )
        .unwrap();
        assert_eq!(h.reason.as_deref(), Some("GL 1.5 section 3.4.1"));
    }
}
