//! Stream-level checks of GLU and GLUT calls, made while parsing: a quadric number
//! must be one that `gluNewQuadric` returned earlier in the stream and has not been
//! deleted (in C it would be a dangling pointer), a shape's counts must keep the
//! replay finite, and a GLUT shape must be one freeglut draws without writing out of
//! bounds (see [`crate::glut`]).

use std::collections::BTreeMap;

use super::error::ParseErrorKind as K;
use super::{Arg, Call};

/// Largest `stacks` of `gluCylinder` and `loops` of `gluDisk`/`gluPartialDisk` in a
/// stream: libGLU loops over them unclamped (its slices and sphere stacks are
/// clamped to 239), so a stream caps them to keep its replay short.
pub const MAX_STREAM_LOOPS: i64 = 10_000;

/// A call's problem: the index of the offending argument, its kind and message.
pub(crate) type Problem = (usize, K, String);

/// The quadric numbers a stream has handed out so far.
#[derive(Debug, Default)]
pub(crate) struct StreamNames {
    quadrics: u32,
    /// Deleted quadrics and the line that deleted them.
    deleted: BTreeMap<u32, usize>,
}

fn int(call: &Call, i: usize) -> i64 {
    match call.args.get(i) {
        Some(Arg::Int(v)) => *v,
        _ => 0,
    }
}

impl StreamNames {
    /// Checks one parsed call and notes the names it creates or deletes.
    pub(crate) fn check(&mut self, call: &Call) -> Result<(), Problem> {
        let name = call.func.name;
        if name == "gluNewQuadric" {
            self.quadrics = self.quadrics.saturating_add(1);
            return Ok(());
        }
        if call.func.takes_quadric() {
            let q = int(call, 0);
            let known = u32::try_from(q)
                .ok()
                .filter(|q| (1..=self.quadrics).contains(q));
            let Some(q) = known else {
                let made = match self.quadrics {
                    0 => "the stream has called gluNewQuadric no time yet".to_string(),
                    1 => "gluNewQuadric has returned 1 so far".to_string(),
                    n => format!("gluNewQuadric has returned 1 to {n} so far"),
                };
                return Err((
                    0,
                    K::UnknownName,
                    format!("{name}: quadric {q} was not created by gluNewQuadric ({made})"),
                ));
            };
            if let Some(line) = self.deleted.get(&q) {
                return Err((
                    0,
                    K::UnknownName,
                    format!("{name}: quadric {q} was deleted on line {line}"),
                ));
            }
            if name == "gluDeleteQuadric" {
                self.deleted.insert(q, call.line);
            }
        }
        if let Some((i, e)) = crate::glut::stream_problem(name, |i| int(call, i) as i32) {
            return Err((i, K::OutOfRange, format!("{name}: {e}")));
        }
        let loops = match name {
            "gluCylinder" => Some(5),
            "gluDisk" | "gluPartialDisk" => Some(4),
            _ => None,
        };
        if let Some(i) = loops {
            let n = int(call, i);
            if n > MAX_STREAM_LOOPS {
                let what = if name == "gluCylinder" {
                    "stacks"
                } else {
                    "loops"
                };
                return Err((
                    i,
                    K::OutOfRange,
                    format!("{name} with {n} {what} is too large for a stream (at most {MAX_STREAM_LOOPS})"),
                ));
            }
        }
        Ok(())
    }
}
