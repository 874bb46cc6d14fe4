//! What can go wrong with a lexicon, in words a transcriber can act on.

use super::entry::{Entry, EntryId};
use std::path::PathBuf;

/// A lexicon operation that could not be carried out. Whenever a file is refused (damaged,
/// foreign, newer, locked) it has not been changed.
#[derive(Debug, thiserror::Error)]
pub enum LexiconError {
    /// The file does not exist and the operation does not create one.
    #[error("{}: no such lexicon", path.display())]
    Missing {
        /// The file asked for.
        path: PathBuf,
    },
    /// The file is not an SQLite database at all.
    #[error("{}: not a lexicon database (the file is not SQLite); it was not changed", path.display())]
    NotADatabase {
        /// The file refused.
        path: PathBuf,
    },
    /// An SQLite database, but not one this program made.
    #[error("{}: an SQLite database but not a signloom lexicon; it was not changed", path.display())]
    Foreign {
        /// The file refused.
        path: PathBuf,
    },
    /// SQLite's integrity check failed.
    #[error("{}: the lexicon is damaged ({detail}); it was not changed — restore a backup or export what can be read with `sqlite3 .recover`", path.display())]
    Corrupt {
        /// The file refused.
        path: PathBuf,
        /// SQLite's first complaint.
        detail: String,
    },
    /// Another program holds a lock on the file for longer than we wait.
    #[error("{}: the lexicon is locked by another program; nothing was changed — try again when it has finished", path.display())]
    Locked {
        /// The locked file.
        path: PathBuf,
    },
    /// Written by a newer version of this program.
    #[error("{}: written by a newer signloom (lexicon schema {found}, this version knows up to {supported}); it was not changed", path.display())]
    NewerSchema {
        /// The file refused.
        path: PathBuf,
        /// Its schema version.
        found: i64,
        /// The newest this build can read.
        supported: i64,
    },
    /// No entry has this id.
    #[error("no entry with id {0}")]
    NotFound(EntryId),
    /// The entry changed since the copy being saved was read: saving would overwrite
    /// someone else's edit, so nothing was saved.
    #[error("entry {} (\"{}\") was changed by {} since your copy (your copy is version {yours}, the lexicon has version {}); nothing was saved", current.id, current.data.gloss, current.modified_by, current.version)]
    Conflict {
        /// The version the rejected edit was based on.
        yours: i64,
        /// The entry as it now is in the lexicon.
        current: Box<Entry>,
    },
    /// An entry an operation needs that the lexicon no longer has (deleted by someone else).
    #[error("entry {0} was deleted since your copy was read; nothing was saved")]
    Deleted(EntryId),
    /// Restoring a revision needs a revision that exists.
    #[error("no revision {0} in this lexicon")]
    NoRevision(i64),
    /// The entry cannot be stored as given.
    #[error("invalid entry: {0}")]
    Invalid(String),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The platform gives no data directory (no home directory) for the default lexicon.
    #[error(
        "no data directory for the default lexicon (is HOME set?); open a lexicon file instead"
    )]
    NoDataDirectory,
    /// Any other database failure.
    #[error("{}: database error: {source}", path.display())]
    Database {
        /// The lexicon file.
        path: PathBuf,
        /// What SQLite said.
        source: rusqlite::Error,
    },
}

impl LexiconError {
    /// Classifies an SQLite error on the lexicon at `path`: a busy or locked database and a
    /// file that is not a database each get their own clear message.
    pub(crate) fn from_sqlite(path: &std::path::Path, source: rusqlite::Error) -> LexiconError {
        use rusqlite::ErrorCode;
        let path = path.to_path_buf();
        match source.sqlite_error_code() {
            Some(ErrorCode::DatabaseBusy | ErrorCode::DatabaseLocked) => {
                LexiconError::Locked { path }
            }
            Some(ErrorCode::NotADatabase) => LexiconError::NotADatabase { path },
            Some(ErrorCode::DatabaseCorrupt) => LexiconError::Corrupt {
                path,
                detail: source.to_string(),
            },
            _ => LexiconError::Database { path, source },
        }
    }
}
