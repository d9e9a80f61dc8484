//! Delta debugging of a failing stream: first over its calls (ddmin: remove chunks of
//! lines while the failure stays), then over its values (each number replaced by a
//! simpler one while the failure stays).

/// Tries per shrink at most (each try renders on minigl and Mesa).
pub const MAX_TRIES: usize = 1500;

/// Shrinks `lines` (the calls of a stream, `@size` excluded) while `fails` holds.
pub fn shrink(lines: &[String], fails: &mut dyn FnMut(&[String]) -> bool) -> Vec<String> {
    let mut tries = 0;
    let mut cur = lines.to_vec();
    let mut test = |c: &[String], tries: &mut usize| {
        *tries += 1;
        fails(c)
    };
    // ddmin over lines.
    let mut n = 2usize;
    while cur.len() >= 2 && tries < MAX_TRIES {
        let chunk = cur.len().div_ceil(n);
        let mut reduced = false;
        let mut start = 0;
        while start < cur.len() && tries < MAX_TRIES {
            let end = (start + chunk).min(cur.len());
            let mut cand = cur[..start].to_vec();
            cand.extend_from_slice(&cur[end..]);
            if !cand.is_empty() && balanced(&cand) && test(&cand, &mut tries) {
                cur = cand;
                reduced = true;
            } else {
                start = end;
            }
        }
        if reduced {
            n = (n - 1).max(2);
        } else if chunk == 1 {
            break;
        } else {
            n = (n * 2).min(cur.len());
        }
    }
    // Values: each number toward 0, 1, -1, or fewer digits.
    let mut i = 0;
    while i < cur.len() && tries < MAX_TRIES {
        let toks: Vec<String> = cur[i].split_whitespace().map(str::to_string).collect();
        for k in 1..toks.len() {
            let Ok(v) = toks[k].parse::<f64>() else {
                continue;
            };
            for simpler in simpler_values(v) {
                let mut t = toks.clone();
                t[k] = simpler;
                let mut cand = cur.clone();
                cand[i] = t.join(" ");
                if cand[i] != cur[i] && test(&cand, &mut tries) {
                    cur = cand;
                    break;
                }
            }
            if tries >= MAX_TRIES {
                break;
            }
        }
        i += 1;
    }
    cur
}

/// Whether every `glBegin` has its `glEnd` and none nests: a shrunk stream stays a
/// valid one (a stream ending inside `glBegin` leaves nothing to read back on Mesa,
/// whose `glReadPixels` fails there).
pub fn balanced(lines: &[String]) -> bool {
    let mut inside = false;
    for l in lines {
        if l.starts_with("glBegin") {
            if inside {
                return false;
            }
            inside = true;
        } else if l.starts_with("glEnd") && !l.starts_with("glEndList") {
            if !inside {
                return false;
            }
            inside = false;
        }
    }
    !inside
}

/// Simpler replacements for `v`, simplest first.
fn simpler_values(v: f64) -> Vec<String> {
    let mut out = Vec::new();
    for c in [0.0, 1.0, -1.0, 0.5] {
        if c != v {
            out.push(super::generator::num(c));
        }
    }
    for digits in 0..3 {
        let p = 10f64.powi(digits);
        let r = (v * p).round() / p;
        if r != v {
            out.push(super::generator::num(r));
        }
    }
    out.dedup();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shrinks_to_the_lines_and_values_that_matter() {
        assert!(balanced(&["glBegin GL_POINTS".into(), "glEnd".into()]));
        assert!(!balanced(&["glBegin GL_POINTS".into()]));
        assert!(!balanced(&["glEnd".into()]));
        let lines: Vec<String> = (0..40).map(|i| format!("glCall {i}.37")).collect();
        // "Fails" while lines 7 and 23 are present and 23's value is above 20.
        let mut fails = |c: &[String]| {
            let has7 = c.iter().any(|l| l.starts_with("glCall 7"));
            let v23 = c.iter().find_map(|l| {
                let v: f64 = l.split(' ').nth(1)?.parse().ok()?;
                (v > 20.0 && v < 24.0).then_some(v)
            });
            has7 && v23.is_some()
        };
        let out = shrink(&lines, &mut fails);
        assert_eq!(out.len(), 2, "{out:?}");
        assert_eq!(out[0], "glCall 7");
        // The one value in (20, 24) left, with at most one decimal.
        let v: f64 = out[1].split(' ').nth(1).unwrap().parse().unwrap();
        assert!(
            v > 20.0 && v < 24.0 && out[1].len() <= "glCall 20.4".len(),
            "{out:?}"
        );
    }
}
