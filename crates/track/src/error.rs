//! Errors of the track crate.

use stochrail_contact::ContactError;
use stochrail_profile::ProfileError;

/// What can go wrong reading or building a turnout.
#[derive(Debug, thiserror::Error)]
pub enum TrackError {
    /// A file could not be parsed: its name, the line if known, and the problem.
    #[error("{file}{}: {message}", line.map_or(String::new(), |l| format!(":{l}")))]
    Parse {
        /// File name.
        file: String,
        /// 1-based line.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// The description is readable but inconsistent: which file and field, and why.
    #[error("{file}: {message}")]
    Invalid {
        /// File name.
        file: String,
        /// What is wrong, naming the field.
        message: String,
    },
    /// The structural model is singular or its modes failed their check.
    #[error("track modes: {0}")]
    Modal(String),
    /// The modal cache could not be read or written.
    #[error("modal cache {path}: {message}")]
    Cache {
        /// The cache file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A section profile is unusable.
    #[error(transparent)]
    Profile(#[from] ProfileError),
    /// The contact layer refused a rail.
    #[error(transparent)]
    Contact(#[from] ContactError),
}
