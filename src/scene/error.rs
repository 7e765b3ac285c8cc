//! The one error type of scene loading: always located in a file.

use super::desc::SourceLoc;
use thiserror::Error;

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
