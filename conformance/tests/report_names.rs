//! The conformance report's images are found by the browser whatever the case is
//! called: every `src` in `index.html` decodes (HTML, then URL) to a file that exists.

use image::{Rgba, RgbaImage};
use minigl_conformance::case::Case;
use minigl_conformance::compare::{compare, Class};
use minigl_conformance::report::write_report;
use minigl_conformance::run::{CaseResult, Rendered};
use std::path::PathBuf;

fn result(name: &str) -> CaseResult {
    let ours = RgbaImage::from_pixel(4, 4, Rgba([10, 20, 30, 255]));
    let mut theirs = ours.clone();
    theirs.put_pixel(1, 1, Rgba([200, 20, 30, 255]));
    let bg = [0, 0, 0, 0];
    CaseResult {
        case: Case {
            name: name.to_string(),
            path: PathBuf::from(format!("cases/{name}.glt")),
            class: Class::Exact,
            about: "a case with an awkward name".to_string(),
            reason: None,
            text: String::new(),
        },
        background: bg,
        comparison: Some(compare(Class::Exact, &ours, &theirs, bg)),
        ours: Some(Rendered {
            image: ours,
            queries: Vec::new(),
        }),
        reference: Some(Rendered {
            image: theirs,
            queries: Vec::new(),
        }),
        query_diffs: Vec::new(),
        error: None,
    }
}

/// Undoes the report's HTML escaping of an attribute value.
fn unescape_html(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// Decodes `%XX` escapes.
fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() + 1 {
            let hex = std::str::from_utf8(&b[i + 1..i + 3]).unwrap();
            out.push(u8::from_str_radix(hex, 16).unwrap());
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

#[test]
fn every_image_src_names_an_existing_file() {
    let dir = std::env::temp_dir().join(format!("minigl-report-names-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let names = [
        "depth/plain",
        "odd/with space",
        "odd/quote\"and'apos",
        "odd/<tag>&amp",
        "odd/percent%41#hash?query",
        "odd/ünïcødé",
        "odd/a__b",
        "odd/a/b",
    ];
    let results: Vec<CaseResult> = names.iter().map(|n| result(n)).collect();
    let index = write_report(&dir, &results, "test").unwrap();
    let html = std::fs::read_to_string(&index).unwrap();
    let srcs: Vec<&str> = html
        .split("src=\"")
        .skip(1)
        .map(|rest| &rest[..rest.find('"').unwrap()])
        .collect();
    assert_eq!(srcs.len(), names.len() * 3, "three images a case");
    let mut files = std::collections::HashSet::new();
    for src in &srcs {
        assert!(
            src.bytes()
                .all(|b| b.is_ascii_graphic() && b != b'"' && b != b'<'),
            "{src}"
        );
        let path = percent_decode(&unescape_html(src));
        assert!(dir.join(&path).is_file(), "{src} -> {path} is missing");
        assert!(files.insert(path.clone()), "two cases share {path}");
    }
    // Every case's own name appears, escaped, so the page shows it.
    assert!(
        html.contains("odd/&lt;tag&gt;&amp;amp"),
        "names are escaped"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
