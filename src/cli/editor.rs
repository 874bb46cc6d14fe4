//! `signloom [FILE]`: the editor, on FILE (a HamNoSys text or SiGML file, or a lexicon
//! database), or with no FILE on a new sign and the user's default lexicon (created from the
//! starter lexicon on first run).

use super::Status;
use anyhow::Context;
use signloom::app::{self, EditorOptions, Session};
use signloom::lexicon::{self, Lexicon, LexiconError};
use std::io::Read;
use std::path::{Path, PathBuf};

/// Hidden: close the window after this many frames (the window smoke test in `.ci/run`).
const EXIT_AFTER_FRAMES_VAR: &str = "SIGNLOOM_EXIT_AFTER_FRAMES";

/// The first bytes of every SQLite database file (SQLite file format, "The Database Header").
const SQLITE_MAGIC: &[u8; 16] = b"SQLite format 3\0";

/// File-name extensions taken for a lexicon even when the file does not exist yet.
const LEXICON_EXTENSIONS: &[&str] = &["sqlite", "sqlite3", "db"];

/// Starts the editor on FILE (or a new sign) and returns when its window is closed.
pub fn run(file: Option<PathBuf>) -> anyhow::Result<Status> {
    let (session, lexicon) = match &file {
        Some(path) if is_lexicon(path) => (Session::new(), Some(Lexicon::open(path))),
        Some(path) => (Session::open(path)?, None),
        None => (Session::new(), Some(default_lexicon())),
    };
    let exit_after_frames =
        match std::env::var(EXIT_AFTER_FRAMES_VAR) {
            Ok(value) => Some(value.parse().with_context(|| {
                format!("{EXIT_AFTER_FRAMES_VAR}={value} is not a frame count")
            })?),
            Err(_) => None,
        };
    app::run(
        session,
        lexicon,
        EditorOptions {
            exit_after_frames,
            autoplay: true,
        },
    )
    .map_err(|error| anyhow::anyhow!("the editor window failed: {error}"))?;
    Ok(Status::Success)
}

/// The user's lexicon in the data directory, filled from the starter lexicon on first run.
fn default_lexicon() -> Result<Lexicon, LexiconError> {
    let path = lexicon::default_lexicon_path()?;
    lexicon::open_or_install_starter(&path).map(|first_run| first_run.lexicon)
}

/// True when `path` names a lexicon database: an SQLite file, or a lexicon extension.
fn is_lexicon(path: &Path) -> bool {
    let mut header = [0u8; 16];
    let starts_like_sqlite = std::fs::File::open(path)
        .and_then(|mut file| file.read_exact(&mut header))
        .is_ok()
        && &header == SQLITE_MAGIC;
    starts_like_sqlite
        || path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| LEXICON_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
}
