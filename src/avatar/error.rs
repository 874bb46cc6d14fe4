//! Errors and warnings of loading, saving and looking up avatars. Every message names the
//! file and, where there is one, the line and field.

use std::path::PathBuf;

/// Why an avatar could not be loaded, saved or found.
#[derive(Debug, thiserror::Error)]
pub enum AvatarError {
    /// The file could not be read.
    #[error("{}: cannot read avatar file: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file could not be written.
    #[error("{}: cannot write avatar file: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file's content is wrong at a known place.
    #[error("{file}:{line}: {message}")]
    Invalid {
        /// The file (as given, or `built-in:NAME`).
        file: String,
        /// 1-based line.
        line: usize,
        /// The field, as a dotted path (`measurements.forearm`, `sites.chin_left.parent`).
        field: String,
        /// What is wrong, naming the field (`site `chin`: parent joint …`).
        message: String,
    },
    /// `--avatar NAME` named no known avatar.
    #[error("no avatar named `{name}` (known: {})", known.join(", "))]
    UnknownName {
        /// The name asked for.
        name: String,
        /// The names that exist.
        known: Vec<String>,
    },
}

/// Something in an avatar file that was accepted but replaced or repaired; always shown to
/// the user, never dropped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AvatarWarning {
    /// The file.
    pub file: String,
    /// 1-based line, when the warning is about something written in the file.
    pub line: Option<usize>,
    /// What happened.
    pub message: String,
}

impl std::fmt::Display for AvatarWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: warning: {}", self.file, self.message),
            None => write!(f, "{}: warning: {}", self.file, self.message),
        }
    }
}

/// A site or location that the avatar does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LookupError {
    /// Neither a location nor digits were given.
    #[error("no location given")]
    NoLocation,
    /// A location word that is not a HamNoSys/SiGML location.
    #[error("`{0}` is not a HamNoSys location")]
    UnknownLocation(String),
    /// A side word that is not a SiGML side.
    #[error(
        "`{0}` is not a SiGML side (left_beside, left_at, right_at, right_beside, front, back, palmar, dorsal, radial, ulnar)"
    )]
    UnknownSide(String),
    /// A side that makes no sense for that location.
    #[error("location `{location}` has no side `{side}`")]
    NoSuchSide {
        /// The location word.
        location: String,
        /// The side word.
        side: String,
    },
    /// A digit number outside 1–5.
    #[error("`{0}` is not a digit (1 = thumb … 5 = little finger)")]
    BadDigit(String),
    /// The resolved site name is not in this avatar's table.
    #[error("this avatar has no site `{0}`")]
    MissingSite(String),
}
