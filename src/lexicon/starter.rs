//! First run: the lexicon the editor opens when it is given none — a database in the user's
//! data directory, filled from the starter lexicon shipped in `lexicons/` the first time.

use super::error::LexiconError;
use super::import::{Duplicates, ImportReport, read_source};
use super::store::Lexicon;
use std::path::{Path, PathBuf};

/// The starter lexicon (66 NGT signs, Apache-2.0; see lexicons/NOTICE.md), compiled in so a
/// first run needs nothing installed beside the program.
pub const STARTER_SIGML: &str = include_str!("../../lexicons/ngt-starter.sigml");

/// How the starter lexicon is named in the imported entries' source.
const STARTER_NAME: &str = "lexicons/ngt-starter.sigml";

/// The default lexicon's file name inside the data directory.
const DEFAULT_FILE: &str = "lexicon.sqlite";

/// What opening the default lexicon did.
pub struct FirstRun {
    /// The open lexicon.
    pub lexicon: Lexicon,
    /// The starter import, when this run filled a new lexicon.
    pub imported: Option<ImportReport>,
}

/// Where the default lexicon lives: `lexicon.sqlite` in the platform's data directory for
/// signloom (e.g. `~/.local/share/signloom/` on Linux).
pub fn default_lexicon_path() -> Result<PathBuf, LexiconError> {
    directories::ProjectDirs::from("org", "signloom", "signloom")
        .map(|dirs| dirs.data_dir().join(DEFAULT_FILE))
        .ok_or(LexiconError::NoDataDirectory)
}

/// Opens the lexicon at `path`, creating it (and its folder) and importing the starter
/// lexicon if it does not exist yet or was created but never used (a first run interrupted
/// before its import committed). An existing lexicon is never touched beyond opening.
pub fn open_or_install_starter(path: &Path) -> Result<FirstRun, LexiconError> {
    if let Some(folder) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(folder).map_err(|source| LexiconError::Io {
            path: folder.to_path_buf(),
            source,
        })?;
    }
    let mut lexicon = Lexicon::open_or_create(path)?;
    if !lexicon.is_empty()? || lexicon.has_history()? {
        return Ok(FirstRun {
            lexicon,
            imported: None,
        });
    }
    let signs = read_source(STARTER_NAME, STARTER_SIGML).map_err(|reason| {
        LexiconError::Invalid(format!("the built-in starter lexicon: {reason}"))
    })?;
    let report = lexicon.import_signs(signs, Duplicates::Skip, &mut |_| {})?;
    Ok(FirstRun {
        lexicon,
        imported: Some(report),
    })
}

impl Lexicon {
    /// True once any change has been recorded (an emptied lexicon still has history).
    pub fn has_history(&self) -> Result<bool, LexiconError> {
        self.connection
            .query_row("SELECT EXISTS (SELECT 1 FROM revision)", [], |row| {
                row.get(0)
            })
            .map_err(|error| self.sql_error(error))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_run_imports_the_starter_once() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("new").join("lexicon.sqlite");
        let first = open_or_install_starter(&path).unwrap();
        let report = first.imported.unwrap();
        assert_eq!(report.imported.len(), 66);
        assert_eq!(report.with_errors(), 0);
        assert!(report.unreadable.is_empty());
        let mut lexicon = first.lexicon;
        let one = lexicon
            .search(
                &crate::lexicon::Query::text("een_1"),
                crate::lexicon::Page::first(1),
            )
            .unwrap();
        let id = one.hits[0].entry.id.clone();
        lexicon.delete(&id, 1).unwrap();
        drop(lexicon);
        let again = open_or_install_starter(&path).unwrap();
        assert!(again.imported.is_none());
        assert_eq!(
            again.lexicon.count().unwrap(),
            65,
            "the user's deletion stands"
        );
    }
}
