//! Opening a lexicon file safely, and reading entries from it.
//!
//! A file is checked before anything is written to it: it must be SQLite, carry the lexicon
//! mark (or be new and empty), have a schema this build knows, and pass `PRAGMA quick_check`
//! on the tables that hold the transcriber's own data (entries, revisions, autosave) and
//! their indexes. Only then is WAL mode set and the schema migrated. A file that fails any
//! check is refused unchanged with its own [`LexiconError`].
//!
//! The search tables derived from the entries (the full-text index `entry_text` and its
//! shadow tables, the tag and symbol postings) are left out of the check at open: they are
//! more than half the file, checking them made opening a 100,000-entry lexicon miss issue 7's
//! 200 ms, and they hold nothing that is not also in `entry`. They are checked with
//! everything else by [`Lexicon::integrity_check`] and by the quick check an import runs
//! before it writes ([`Lexicon::quick_check`]); a damaged page met by an ordinary edit makes
//! SQLite refuse that edit (`SQLITE_CORRUPT`), so it is rolled back, not spread.

use super::entry::{Entry, EntryId};
use super::error::LexiconError;
use super::rows;
use super::schema::{self, APPLICATION_ID, LATEST_VERSION};
use rusqlite::{Connection, OpenFlags, OptionalExtension, params};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// How long an operation waits for another program's lock before reporting the lexicon as
/// locked. Long enough to ride over another editor's autosave or a batch import's commit,
/// short enough that a stuck lock is reported while the user is still looking.
const BUSY_TIMEOUT: Duration = Duration::from_secs(3);

/// SQLite's page cache for one connection, in KiB (negative `cache_size` means KiB). 16 MiB
/// keeps the search indexes of a 100,000-entry lexicon in memory.
const CACHE_KIB: i64 = 16 * 1024;

/// The tables holding the transcriber's own data, quick-checked (with their indexes) before a
/// file is written to; everything else in the file is derived from `entry`.
const CHECKED_AT_OPEN: &[&str] = &["entry", "revision", "autosave"];

/// An open lexicon: one SQLite file. Several `Lexicon`s (in one process or several) may have
/// the same file open; each sees the others' committed changes.
pub struct Lexicon {
    pub(crate) connection: Connection,
    pub(crate) path: PathBuf,
    pub(crate) author: String,
}

impl Lexicon {
    /// Opens an existing lexicon.
    pub fn open(path: impl AsRef<Path>) -> Result<Lexicon, LexiconError> {
        Lexicon::open_with(path.as_ref(), false)
    }

    /// Opens a lexicon, creating an empty one if the file does not exist.
    pub fn open_or_create(path: impl AsRef<Path>) -> Result<Lexicon, LexiconError> {
        Lexicon::open_with(path.as_ref(), true)
    }

    fn open_with(path: &Path, create: bool) -> Result<Lexicon, LexiconError> {
        let exists = path.exists();
        if !exists && !create {
            return Err(LexiconError::Missing {
                path: path.to_path_buf(),
            });
        }
        let mut flags = OpenFlags::SQLITE_OPEN_READ_WRITE | OpenFlags::SQLITE_OPEN_NO_MUTEX;
        if create {
            flags |= OpenFlags::SQLITE_OPEN_CREATE;
        }
        let sql = |error| LexiconError::from_sqlite(path, error);
        let mut connection = Connection::open_with_flags(path, flags).map_err(sql)?;
        connection.busy_timeout(BUSY_TIMEOUT).map_err(sql)?;
        check_before_writing(&connection, path, exists && !create)?;
        connection
            .pragma_update_and_check(None, "journal_mode", "wal", |row| row.get::<_, String>(0))
            .map_err(sql)?;
        // FULL: a commit is on disk when it returns, so a crash or power cut right after a
        // save loses nothing the transcriber was told was saved.
        connection
            .pragma_update(None, "synchronous", "full")
            .map_err(sql)?;
        connection
            .pragma_update(None, "foreign_keys", true)
            .map_err(sql)?;
        connection
            .pragma_update(None, "cache_size", -CACHE_KIB)
            .map_err(sql)?;
        schema::migrate(&mut connection).map_err(sql)?;
        Ok(Lexicon {
            connection,
            path: path.to_path_buf(),
            author: default_author(),
        })
    }

    /// The file this lexicon lives in.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The name recorded as author of this handle's changes (default: the login name).
    pub fn author(&self) -> &str {
        &self.author
    }

    /// Sets the name recorded as author of this handle's changes and revisions.
    pub fn set_author(&mut self, author: impl Into<String>) {
        self.author = author.into();
    }

    /// The entry with this id.
    pub fn get(&self, id: &EntryId) -> Result<Entry, LexiconError> {
        self.find(id)?
            .ok_or_else(|| LexiconError::NotFound(id.clone()))
    }

    /// The entry with this id, if there is one.
    pub fn find(&self, id: &EntryId) -> Result<Option<Entry>, LexiconError> {
        let sql = format!("SELECT {} FROM entry WHERE id = ?1", rows::ENTRY_COLUMNS);
        self.connection
            .prepare_cached(&sql)
            .and_then(|mut statement| {
                statement
                    .query_row(params![id.as_str()], rows::entry_from_row)
                    .optional()
            })
            .map_err(|error| self.sql_error(error))
    }

    /// True when the lexicon holds no entry (cheaper than [`Lexicon::count`], which reads a
    /// whole index).
    pub fn is_empty(&self) -> Result<bool, LexiconError> {
        self.connection
            .query_row("SELECT NOT EXISTS (SELECT 1 FROM entry)", [], |row| {
                row.get(0)
            })
            .map_err(|error| self.sql_error(error))
    }

    /// How many entries the lexicon holds.
    pub fn count(&self) -> Result<usize, LexiconError> {
        self.connection
            .query_row("SELECT count(*) FROM entry", [], |row| row.get::<_, i64>(0))
            .map(|n| n as usize)
            .map_err(|error| self.sql_error(error))
    }

    /// A number that changes whenever another connection (another editor, a batch import)
    /// commits a change to this lexicon: the panel polls it to know when to refresh its list.
    /// This connection's own changes do not move it (SQLite's `PRAGMA data_version`).
    pub fn data_version(&self) -> Result<i64, LexiconError> {
        self.connection
            .pragma_query_value(None, "data_version", |row| row.get(0))
            .map_err(|error| self.sql_error(error))
    }

    /// Runs SQLite's `PRAGMA quick_check` over the whole file, the search tables included
    /// (the check made on opening leaves them out): `Ok` when the file is sound,
    /// otherwise [`LexiconError::Corrupt`] with SQLite's report.
    pub fn quick_check(&self) -> Result<(), LexiconError> {
        run_check(&self.connection, &self.path, "quick_check")
    }

    /// Runs SQLite's full `PRAGMA integrity_check` (slower than the check made on opening):
    /// `Ok` when the file is sound, otherwise [`LexiconError::Corrupt`] with SQLite's report.
    pub fn integrity_check(&self) -> Result<(), LexiconError> {
        run_check(&self.connection, &self.path, "integrity_check")
    }

    pub(crate) fn sql_error(&self, error: rusqlite::Error) -> LexiconError {
        LexiconError::from_sqlite(&self.path, error)
    }
}

/// Reads (never writes) enough of the file to decide whether it may be written.
fn check_before_writing(
    connection: &Connection,
    path: &Path,
    must_be_lexicon: bool,
) -> Result<(), LexiconError> {
    let sql = |error| LexiconError::from_sqlite(path, error);
    let tables: i64 = connection
        .query_row("SELECT count(*) FROM sqlite_schema", [], |row| row.get(0))
        .map_err(sql)?;
    let application_id: i64 = connection
        .pragma_query_value(None, "application_id", |row| row.get(0))
        .map_err(sql)?;
    let version: i64 = connection
        .pragma_query_value(None, "user_version", |row| row.get(0))
        .map_err(sql)?;
    let is_new = tables == 0 && application_id == 0 && version == 0;
    if is_new {
        return if must_be_lexicon {
            Err(LexiconError::Foreign {
                path: path.to_path_buf(),
            })
        } else {
            Ok(())
        };
    }
    if application_id != APPLICATION_ID {
        return Err(LexiconError::Foreign {
            path: path.to_path_buf(),
        });
    }
    if version > LATEST_VERSION {
        return Err(LexiconError::NewerSchema {
            path: path.to_path_buf(),
            found: version,
            supported: LATEST_VERSION,
        });
    }
    for table in CHECKED_AT_OPEN {
        run_check(connection, path, &format!("quick_check(\"{table}\")"))?;
    }
    Ok(())
}

/// Runs `quick_check` or `integrity_check`; anything but a single `ok` row is corruption.
fn run_check(connection: &Connection, path: &Path, pragma: &str) -> Result<(), LexiconError> {
    let sql = |error| LexiconError::from_sqlite(path, error);
    let mut statement = connection
        .prepare(&format!("PRAGMA {pragma}"))
        .map_err(sql)?;
    let report: Vec<String> = statement
        .query_map([], |row| row.get(0))
        .and_then(|rows| rows.collect())
        .map_err(sql)?;
    if report.len() == 1 && report[0] == "ok" {
        Ok(())
    } else {
        Err(LexiconError::Corrupt {
            path: path.to_path_buf(),
            detail: report.into_iter().next().unwrap_or_default(),
        })
    }
}

/// The login name, for revisions when no author has been set.
fn default_author() -> String {
    ["SIGNLOOM_AUTHOR", "USER", "LOGNAME", "USERNAME"]
        .iter()
        .find_map(|name| std::env::var(name).ok().filter(|v| !v.is_empty()))
        .unwrap_or_else(|| "unknown".to_string())
}
