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
    /// A directive after the first call, or given twice.
    MisplacedDirective,
    /// A line starting with `@` that names no known directive.
    UnknownDirective,
    /// The file could not be read, or is not UTF-8.
    Io,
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
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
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

/// Why [`replay_minigl`](super::replay_minigl) stopped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReplayError {
    /// The stream's `@size` was refused by [`Context::new`](crate::Context::new).
    Context(crate::ContextError),
    /// A call used GL that minigl does not model (`glEnable(GL_TEXTURE_2D)`).
    Unmodelled {
        /// The stream line of the call ([`Call::line`](super::Call::line)).
        line: usize,
        /// What minigl reported.
        unmodelled: crate::Unmodelled,
    },
}

impl ReplayError {
    /// The stream line the error is on, if it is a call's.
    pub fn line(&self) -> Option<usize> {
        match self {
            ReplayError::Context(_) => None,
            ReplayError::Unmodelled { line, .. } => Some(*line),
        }
    }
}

impl fmt::Display for ReplayError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReplayError::Context(e) => write!(f, "cannot create the context: {e}"),
            ReplayError::Unmodelled { line, unmodelled } => write!(f, "line {line}: {unmodelled}"),
        }
    }
}

impl std::error::Error for ReplayError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ReplayError::Context(e) => Some(e),
            ReplayError::Unmodelled { unmodelled, .. } => Some(unmodelled),
        }
    }
}
