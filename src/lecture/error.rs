//! The one error type of scene and object files.

use std::fmt;
use std::path::PathBuf;

/// A malformed or unreadable `.scn` / `.des` file: where, and what was expected.
///
/// Displays as `file:line:col: message`; line and column are 1-based, the column
/// counts characters. An error about a file as a whole (it cannot be read) is
/// placed at `1:1` of that file; a missing object file is placed at its name in
/// the scene file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file the error is in.
    pub file: PathBuf,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub col: usize,
    /// What is wrong, and what was expected.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}",
            self.file.display(),
            self.line,
            self.col,
            self.message
        )
    }
}

impl std::error::Error for SceneError {}
