//! Query lines whose answer GL leaves to the implementation: `glGetString` and the
//! implementation limits. minigl answers them with its own values (its name, GL 1.5, its
//! limits), so when minigl's lines are compared with another implementation's, such a
//! line agrees when both answers have the form GL requires (GL 1.5 sections 6.1.11 and
//! 6.2, Tables 6.29-6.31), and every other line agrees only when it is the same text.

use crate::gl::*;

/// Whether two replayers' lines for the same call agree (see the module docs).
pub fn queries_agree(a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    let (Some((ca, va)), Some((cb, vb))) = (a.split_once(" -> "), b.split_once(" -> ")) else {
        return false;
    };
    if ca != cb {
        return false;
    }
    let words: Vec<&str> = ca.split_whitespace().collect();
    match words.as_slice() {
        [_, "glGetString", name] => string_form(name, va) && string_form(name, vb),
        [_, get, pname] if get.starts_with("glGet") && get.ends_with('v') => {
            match enum_value(pname) {
                Some(p) => limit_form(p, va) && limit_form(p, vb),
                None => false,
            }
        }
        _ => false,
    }
}

/// Whether `value` (as a query line prints it) is a `glGetString(name)` GL accepts.
fn string_form(name: &str, value: &str) -> bool {
    let Some(s) = value.strip_prefix('"').and_then(|v| v.strip_suffix('"')) else {
        return false;
    };
    match name {
        "GL_VENDOR" | "GL_RENDERER" => !s.is_empty(),
        // "<major>.<minor>[.<release>][ <vendor information>]", at least 1.5.
        "GL_VERSION" => {
            let number = s.split(' ').next().unwrap_or("");
            let parts: Vec<&str> = number.split('.').collect();
            let nums: Option<Vec<u32>> = parts.iter().map(|p| p.parse().ok()).collect();
            matches!(nums.as_deref(), Some([major, minor, ..]) if (*major, *minor) >= (1, 5))
                && (2..=3).contains(&parts.len())
        }
        "GL_EXTENSIONS" => s
            .split_whitespace()
            .all(|e| e.starts_with("GL_") && e.len() > 3),
        _ => false,
    }
}

/// Whether a limit's printed values (`{v v}`) meet GL 1.5's minimum for `pname`.
fn limit_form(pname: GLenum, value: &str) -> bool {
    let Some(inner) = value.strip_prefix('{').and_then(|v| v.strip_suffix('}')) else {
        return false;
    };
    let v: Option<Vec<f64>> = inner.split(' ').map(|x| x.parse().ok()).collect();
    let Some(v) = v else {
        return false;
    };
    let at_least = |min: f64| matches!(v.as_slice(), [x] if *x >= min);
    match pname {
        GL_MAX_LIGHTS => at_least(8.0),
        GL_MAX_CLIP_PLANES => at_least(6.0),
        GL_MAX_MODELVIEW_STACK_DEPTH => at_least(32.0),
        GL_MAX_PROJECTION_STACK_DEPTH => at_least(2.0),
        GL_MAX_ATTRIB_STACK_DEPTH => at_least(16.0),
        GL_SUBPIXEL_BITS => at_least(4.0),
        GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => {
            matches!(v.as_slice(), [x] if *x > 0.0)
        }
        GL_MAX_VIEWPORT_DIMS => matches!(v.as_slice(), [w, h] if *w >= 1.0 && *h >= 1.0),
        // Ranges that include 1 (GL 1.5 Table 6.31).
        GL_POINT_SIZE_RANGE
        | GL_LINE_WIDTH_RANGE
        | GL_ALIASED_POINT_SIZE_RANGE
        | GL_ALIASED_LINE_WIDTH_RANGE => {
            matches!(v.as_slice(), [lo, hi] if *lo <= 1.0 && *hi >= 1.0)
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_agree_by_form() {
        let ours = "3: glGetString GL_VERSION -> \"1.5 minigl 0.1.0\"";
        let mesa = "3: glGetString GL_VERSION -> \"4.5 (Compatibility Profile) Mesa 22.3.6\"";
        assert!(queries_agree(ours, mesa));
        assert!(!queries_agree(
            ours,
            "3: glGetString GL_VERSION -> \"version one\""
        ));
        assert!(!queries_agree(
            ours,
            "3: glGetString GL_VERSION -> \"1.1 old\""
        ));
        assert!(!queries_agree(
            ours,
            "4: glGetString GL_VERSION -> \"4.5 Mesa\""
        ));
        assert!(!queries_agree(ours, "3: glGetString GL_VERSION -> NULL"));
        assert!(queries_agree(
            "1: glGetString GL_EXTENSIONS -> \"GL_EXT_a GL_B_c\"",
            "1: glGetString GL_EXTENSIONS -> \"GL_ARB_x\""
        ));
        assert!(!queries_agree(
            "1: glGetString GL_EXTENSIONS -> \"GL_EXT_a\"",
            "1: glGetString GL_EXTENSIONS -> \"EXT_a\""
        ));
        assert!(queries_agree(
            "2: glGetString 0x1234 -> NULL",
            "2: glGetString 0x1234 -> NULL"
        ));
    }

    #[test]
    fn limits_agree_above_gl_minimums_and_other_values_only_when_equal() {
        assert!(queries_agree(
            "5: glGetIntegerv GL_MAX_LIGHTS -> {8}",
            "5: glGetIntegerv GL_MAX_LIGHTS -> {16}"
        ));
        assert!(!queries_agree(
            "5: glGetIntegerv GL_MAX_LIGHTS -> {7}",
            "5: glGetIntegerv GL_MAX_LIGHTS -> {8}"
        ));
        assert!(queries_agree(
            "6: glGetFloatv GL_ALIASED_LINE_WIDTH_RANGE -> {1 255}",
            "6: glGetFloatv GL_ALIASED_LINE_WIDTH_RANGE -> {1 64}"
        ));
        assert!(!queries_agree(
            "7: glGetIntegerv GL_LINE_WIDTH -> {1}",
            "7: glGetIntegerv GL_LINE_WIDTH -> {2}"
        ));
    }
}
