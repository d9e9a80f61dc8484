//! Errors of the call-stream module: a stream that does not parse, and a replay
//! that meets GL minigl does not model.

use std::fmt;

/// What kind of mistake a [`ParseError`] reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParseErrorKind {
    /// Malformed line structure: stray or unbalanced `(`, `)`, `{`, `}`, `|`, `;`,
    /// or more than one call on a line.
    Syntax,
    /// A function name that is neither modelled nor a known real GL function.
    UnknownFunction,
    /// A real GL 1.x or GLU function outside the modelled subset (see
    /// [`is_unmodelled`](super::is_unmodelled)).
    Unmodelled,
    /// A `GL_` name that is not a known enumerant, or a word where an enum was expected.
    UnknownEnum,
    /// A malformed number, or a literal of the wrong kind (a float for an integer parameter).
    BadNumber,
    /// A number outside the range of the parameter's C type (300 for a `GLubyte`).
    OutOfRange,
    /// Too few or too many arguments, or an array with the wrong number of values.
    WrongCount,
    /// A quadric number that `gluNewQuadric` has not returned earlier in the stream,
    /// or one already deleted.
    UnknownName,
    /// A directive after the first call, or given twice.
    MisplacedDirective,
    /// A line starting with `@` that names no known directive.
    UnknownDirective,
    /// The file could not be read, or is not UTF-8.
    Io,
}

/// One call of a stream that asks for GL outside the modelled subset: an unmodelled
/// function (`glTexImage2D`) or a modelled one asked for an unmodelled feature
/// (`glEnable(GL_TEXTURE_2D)`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnmodelledCall {
    /// 1-based line of the call.
    pub line: usize,
    /// 1-based column of the function name.
    pub col: usize,
    /// The call, e.g. `glTexImage2D` or `glEnable(GL_TEXTURE_2D)`.
    pub what: String,
}

/// Most unmodelled calls an error message lists (the count covers them all).
pub const MAX_LISTED: usize = 1000;

/// Writes the refusal of a stream's unmodelled calls: one call as
/// `file:line:col: … is outside the modelled subset`, several as a counted list, one
/// `file:line:col: call` a line.
fn write_unmodelled(
    f: &mut fmt::Formatter<'_>,
    file: &str,
    calls: &[UnmodelledCall],
) -> fmt::Result {
    let at = |c: &UnmodelledCall| {
        if file.is_empty() {
            format!("{}:{}", c.line, c.col)
        } else {
            format!("{file}:{}:{}", c.line, c.col)
        }
    };
    match calls {
        [] => write!(f, "{file}: no call is outside the modelled subset"),
        [one] => write!(
            f,
            "{}: {} is outside the modelled subset",
            at(one),
            one.what
        ),
        many => {
            let whole = if file.is_empty() { "the stream" } else { file };
            write!(
                f,
                "{whole}: {} calls are outside the modelled subset:",
                many.len()
            )?;
            for c in many.iter().take(MAX_LISTED) {
                write!(f, "\n  {}: {}", at(c), c.what)?;
            }
            if many.len() > MAX_LISTED {
                write!(f, "\n  … and {} more", many.len() - MAX_LISTED)?;
            }
            Ok(())
        }
    }
}

/// A stream that does not parse: where (file, 1-based line and column of the
/// offending token) and what was expected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// The file name given to [`parse`](super::parse) (or the path of [`parse_file`](super::parse_file)).
    pub file: String,
    /// 1-based line; 0 when the file could not be read at all.
    pub line: usize,
    /// 1-based column in characters; 0 when the file could not be read at all.
    pub col: usize,
    /// The kind of mistake.
    pub kind: ParseErrorKind,
    /// What is wrong and what was expected, without the location.
    pub message: String,
    /// For [`ParseErrorKind::Unmodelled`]: every call of the stream outside the
    /// modelled subset, in order (the first is at `line`:`col`); empty otherwise.
    pub unmodelled: Vec<UnmodelledCall>,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.unmodelled.is_empty() {
            write_unmodelled(f, &self.file, &self.unmodelled)
        } else if self.line == 0 {
            write!(f, "{}: {}", self.file, self.message)
        } else {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file, self.line, self.col, self.message
            )
        }
    }
}

impl std::error::Error for ParseError {}

/// Why [`replay_minigl`](super::replay_minigl) refused a stream.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReplayError {
    /// The stream's `@size` was refused by [`Context::new`](crate::Context::new).
    Context(crate::ContextError),
    /// Calls used GL that minigl does not model (`glEnable(GL_TEXTURE_2D)`): every one
    /// of the stream, in order. The stream was replayed to its end; its picture is not
    /// the program's.
    Unmodelled {
        /// The stream's file name (empty when unknown; see [`ReplayError::in_file`]).
        file: String,
        /// The calls.
        calls: Vec<UnmodelledCall>,
    },
    /// A call would have read past the end of its client memory (a vertex array
    /// block, the indices or the list names).
    ClientMemory {
        /// The stream line of the call.
        line: usize,
        /// What minigl reported.
        error: crate::api::MemoryError,
    },
}

impl ReplayError {
    /// The stream line of the first refused call, if the error is about calls.
    pub fn line(&self) -> Option<usize> {
        match self {
            ReplayError::Context(_) => None,
            ReplayError::Unmodelled { calls, .. } => calls.first().map(|c| c.line),
            ReplayError::ClientMemory { line, .. } => Some(*line),
        }
    }

    /// The error with the stream's file name, so that it reads `file:line:col`.
    pub fn in_file(self, name: &str) -> ReplayError {
        match self {
            ReplayError::Unmodelled { calls, .. } => ReplayError::Unmodelled {
                file: name.to_string(),
                calls,
            },
            e => e,
        }
    }
}

impl fmt::Display for ReplayError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReplayError::Context(e) => write!(f, "cannot create the context: {e}"),
            ReplayError::Unmodelled { file, calls } => write_unmodelled(f, file, calls),
            ReplayError::ClientMemory { line, error } => write!(f, "line {line}: {error}"),
        }
    }
}

impl std::error::Error for ReplayError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ReplayError::Context(e) => Some(e),
            ReplayError::Unmodelled { .. } => None,
            ReplayError::ClientMemory { error, .. } => Some(error),
        }
    }
}
