//! The HTML report of a conformance run (`minigl conformance --report DIR`): one row
//! per case with its status, class, metrics and query differences, and the minigl,
//! Mesa and amplified-difference images side by side; failures first.

use crate::compare::difference_image;
use crate::run::CaseResult;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// The file-name stem of a case's images: ASCII letters, digits, `.`, `_` and `-` are
/// kept and every other byte is written `~XX` (hex), so that the stem is one flat file
/// name, distinct for distinct case names, and safe in a URL and in HTML
/// (`depth/func-less` → `depth~2Ffunc-less`).
pub fn stem(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for b in name.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b'-') {
            out.push(char::from(b));
        } else {
            let _ = write!(out, "~{b:02X}");
        }
    }
    out
}

/// Percent-encodes a relative URL path: every byte but unreserved characters and `/`
/// (RFC 3986 section 2.3).
pub fn url_path(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b'-' | b'~' | b'/') {
            out.push(char::from(b));
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    out
}

const STYLE: &str = "
body { font-family: sans-serif; margin: 1.5em; background: #fafafa; color: #222; }
h1 { font-size: 1.4em; }
table { border-collapse: collapse; }
td, th { border: 1px solid #ccc; padding: 4px 8px; vertical-align: top; text-align: left; }
tr.fail td.status { background: #f4c7c3; font-weight: bold; }
tr.pass td.status { background: #c8e6c9; }
td.metrics { font-family: monospace; font-size: 0.85em; white-space: pre; }
td.name code { font-weight: bold; }
.about { font-size: 0.85em; color: #555; max-width: 28em; }
.why { font-size: 0.85em; color: #a00; max-width: 28em; }
figure { display: inline-block; margin: 0 6px 0 0; text-align: center; }
figure img { image-rendering: pixelated; width: 192px; border: 1px solid #999; background: #fff; }
figcaption { font-size: 0.75em; }
pre.q { font-size: 0.75em; max-width: 40em; overflow-x: auto; }
";

/// Writes `index.html` and the images of `results` into `dir`; returns the index path.
pub fn write_report(
    dir: &Path,
    results: &[CaseResult],
    reference: &str,
) -> Result<PathBuf, String> {
    let img_dir = dir.join("img");
    std::fs::create_dir_all(&img_dir).map_err(|e| format!("{}: {e}", img_dir.display()))?;
    let mut order: Vec<&CaseResult> = results.iter().collect();
    order.sort_by(|a, b| {
        a.passed()
            .cmp(&b.passed())
            .then(a.case.name.cmp(&b.case.name))
    });
    let failed = results.iter().filter(|r| !r.passed()).count();

    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>minigl conformance</title><style>{STYLE}</style></head><body>\n\
         <h1>minigl conformance against {}</h1>\n<p><b>{} passed, {failed} failed</b> of {} cases.</p>\n",
        escape(reference),
        results.len() - failed,
        results.len()
    );
    // Per area and class counts.
    let mut areas: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    for r in results {
        let area = r.case.name.split('/').next().unwrap_or("").to_string();
        let e = areas.entry(area).or_default();
        if r.passed() {
            e.0 += 1;
        } else {
            e.1 += 1;
        }
    }
    html.push_str("<table><tr><th>area</th><th>passed</th><th>failed</th></tr>\n");
    for (area, (p, f)) in &areas {
        let _ = writeln!(
            html,
            "<tr><td>{}</td><td>{p}</td><td>{f}</td></tr>",
            escape(area)
        );
    }
    html.push_str("</table>\n<h2>Cases</h2>\n<table>\n<tr><th>status</th><th>class</th><th>case</th><th>metrics</th><th>minigl | Mesa | difference (×32, magenta: coverage)</th></tr>\n");

    for r in order {
        let s = stem(&r.case.name);
        let mut figures = String::new();
        let ours = r.ours.as_ref().map(|x| &x.image);
        let theirs = r.reference.as_ref().map(|x| &x.image);
        for (label, img) in [("minigl", ours), ("Mesa", theirs)] {
            if let Some(img) = img {
                let file = format!("img/{s}.{}.png", label.to_ascii_lowercase());
                img.save(dir.join(&file))
                    .map_err(|e| format!("{}: {e}", dir.join(&file).display()))?;
                let _ = write!(
                    figures,
                    "<figure><img src=\"{src}\" alt=\"{label} image of {name}\"><figcaption>{label}</figcaption></figure>",
                    src = escape(&url_path(&file)),
                    name = escape(&r.case.name)
                );
            }
        }
        if let (Some(a), Some(b)) = (ours, theirs) {
            let file = format!("img/{s}.diff.png");
            difference_image(a, b, r.background)
                .save(dir.join(&file))
                .map_err(|e| format!("{}: {e}", dir.join(&file).display()))?;
            let _ = write!(
                figures,
                "<figure><img src=\"{}\" alt=\"difference image of {}\"><figcaption>difference</figcaption></figure>",
                escape(&url_path(&file)),
                escape(&r.case.name)
            );
        }
        let metrics = match &r.comparison {
            Some(c) => {
                let m = &c.metrics;
                format!(
                    "max |Δ| {}\nmean |Δ| {:.3}\ndiffering {}\nat |Δ|=2 {}\nover 2 {}\ncoverage {}\nunmatched {}\ncovered {} / {}\nquery diffs {}",
                    m.max_delta, m.mean_delta, m.differing, m.at_limit, m.over_limit,
                    m.coverage_mismatch, m.unmatched, m.covered, m.pixels, r.query_diffs.len()
                )
            }
            None => String::from("-"),
        };
        let mut why = String::new();
        if !r.passed() {
            let _ = write!(
                why,
                "<div class=\"why\">{}</div>",
                escape(&r.failure_summary())
            );
        }
        if !r.query_diffs.is_empty() {
            why.push_str("<pre class=\"q\">");
            for d in r.query_diffs.iter().take(12) {
                let _ = writeln!(
                    why,
                    "minigl: {}\nMesa:   {}",
                    escape(d.ours.as_deref().unwrap_or("(none)")),
                    escape(d.reference.as_deref().unwrap_or("(none)"))
                );
            }
            if r.query_diffs.len() > 12 {
                let _ = writeln!(why, "… {} more", r.query_diffs.len() - 12);
            }
            why.push_str("</pre>");
        }
        let reason = r
            .case
            .reason
            .as_ref()
            .map(|x| format!("<div class=\"about\"><i>{}</i></div>", escape(x)))
            .unwrap_or_default();
        let _ = writeln!(
            html,
            "<tr class=\"{cls}\"><td class=\"status\">{status}</td><td>{class}</td>\
             <td class=\"name\"><code>{name}</code><div class=\"about\">{about}</div>{reason}{why}</td>\
             <td class=\"metrics\">{metrics}</td><td>{figures}</td></tr>",
            cls = if r.passed() { "pass" } else { "fail" },
            status = if r.passed() { "PASS" } else { "FAIL" },
            class = r.case.class,
            name = escape(&r.case.name),
            about = escape(&r.case.about),
        );
    }
    html.push_str("</table>\n</body></html>\n");
    let index = dir.join("index.html");
    std::fs::write(&index, html).map_err(|e| format!("{}: {e}", index.display()))?;
    Ok(index)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(
            escape("<a href=\"x\">&'"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;"
        );
    }

    #[test]
    fn stems_are_flat_distinct_and_url_safe() {
        assert_eq!(stem("depth/func-less"), "depth~2Ffunc-less");
        assert_ne!(stem("a/b"), stem("a__b"));
        assert_ne!(stem("a~2Fb"), stem("a/b"));
        for name in ["x y", "q\"<>&'", "50%#?", "é/ü", "../up"] {
            let s = stem(name);
            assert!(
                s.bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b"._-~".contains(&b)),
                "{s}"
            );
            assert!(
                !s.contains('/') && s != ".." && !s.starts_with("../"),
                "{s}"
            );
            assert_eq!(url_path(&s), s, "a stem needs no URL encoding");
            assert_eq!(escape(&s), s, "a stem needs no HTML escaping");
        }
        assert_eq!(url_path("img/a b%.png"), "img/a%20b%25.png");
    }
}
