//! The one error type of scene loading, always located in a file, and the place it points to.

use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;
use thiserror::Error;

/// A place in a scene file.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SourceLoc {
    /// The file.
    pub file: Arc<PathBuf>,
    /// 1-based line.
    pub line: u32,
    /// 1-based column.
    pub col: u32,
}

impl fmt::Display for SourceLoc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.col)
    }
}

/// A scene that could not be loaded: `file:line:col: message` (what was found, what was expected).
#[derive(Debug, Error, Clone, PartialEq)]
#[error("{loc}: {message}")]
pub struct SceneError {
    /// Where the problem is.
    pub loc: SourceLoc,
    /// What was found and what was expected.
    pub message: String,
}

impl SceneError {
    /// An error at `loc`.
    pub fn new(loc: SourceLoc, message: impl Into<String>) -> Self {
        Self { loc, message: message.into() }
    }
}

/// Result of the scene loader.
pub type Result<T> = std::result::Result<T, SceneError>;
