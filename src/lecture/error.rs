//! The one error type of scene and object files.

use std::fmt;
use std::path::PathBuf;

/// A malformed or unreadable `.scn` / `.des` file: where, and what was expected.
///
/// Displays as `file:line:col: message`; line and column are 1-based, the column
/// counts characters. A scene file that cannot be read at all has line and column
/// 0 and displays as `file: message` (as `.glt` parse errors do); a missing object
/// file is placed at its name in the scene file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file the error is in.
    pub file: PathBuf,
    /// 1-based line; 0 when the file could not be read at all.
    pub line: usize,
    /// 1-based column, in characters; 0 when the file could not be read at all.
    pub col: usize,
    /// What is wrong, and what was expected.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            return write!(f, "{}: {}", self.file.display(), self.message);
        }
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
