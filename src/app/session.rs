//! The editor's open file: the signs in it (each a [`SignDocument`] with its own undo
//! history), which one is being edited, where it came from and what was wrong when reading it.

use super::document::SignDocument;
use super::sign_file::{self, FileProblem, FileSign};
use std::path::{Path, PathBuf};

/// Why a file could not be opened or saved.
#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    /// The file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// The file could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
}

/// The signs being edited.
#[derive(Debug)]
pub struct Session {
    signs: Vec<SignDocument>,
    current: usize,
    file: Option<PathBuf>,
    file_problems: Vec<FileProblem>,
}

impl Default for Session {
    fn default() -> Self {
        Session::new()
    }
}

impl Session {
    /// A new, unsaved session with one empty sign.
    pub fn new() -> Session {
        Session {
            signs: vec![SignDocument::default()],
            current: 0,
            file: None,
            file_problems: Vec::new(),
        }
    }

    /// A session on the signs of a HamNoSys text file's contents, remembering `file` as the
    /// place to save to. A file with no signs opens as one empty sign.
    pub fn from_text(source: &str, file: Option<PathBuf>) -> Session {
        let (signs, file_problems) = sign_file::read(source);
        let mut signs: Vec<SignDocument> = signs
            .into_iter()
            .map(|sign| SignDocument::new(sign.gloss, sign.text))
            .collect();
        if signs.is_empty() {
            signs.push(SignDocument::default());
        }
        Session {
            signs,
            current: 0,
            file,
            file_problems,
        }
    }

    /// Opens a HamNoSys text file.
    pub fn open(path: &Path) -> Result<Session, SessionError> {
        let source = std::fs::read_to_string(path).map_err(|source| SessionError::Read {
            path: path.to_owned(),
            source,
        })?;
        Ok(Session::from_text(&source, Some(path.to_owned())))
    }

    /// Saves every sign to `path` (atomically: a temporary file renamed over the old one, so a
    /// failed save never leaves half a file) and makes it the session's file.
    pub fn save_as(&mut self, path: &Path) -> Result<(), SessionError> {
        let contents = sign_file::write(&self.file_signs());
        write_atomically(path, &contents).map_err(|source| SessionError::Write {
            path: path.to_owned(),
            source,
        })?;
        self.file = Some(path.to_owned());
        self.signs.iter_mut().for_each(SignDocument::mark_saved);
        Ok(())
    }

    /// The signs as plain gloss + text pairs, in order.
    pub fn file_signs(&self) -> Vec<FileSign> {
        self.signs
            .iter()
            .map(|sign| FileSign {
                gloss: sign.gloss().to_owned(),
                text: sign.text().to_owned(),
            })
            .collect()
    }

    /// The file the session was opened from or last saved to.
    pub fn file(&self) -> Option<&Path> {
        self.file.as_deref()
    }

    /// Problems found when the file was read (unknown symbol names, …).
    pub fn file_problems(&self) -> &[FileProblem] {
        &self.file_problems
    }

    /// Every sign, in file order.
    pub fn signs(&self) -> &[SignDocument] {
        &self.signs
    }

    /// Index of the sign being edited.
    pub fn current_index(&self) -> usize {
        self.current
    }

    /// The sign being edited.
    pub fn current(&self) -> &SignDocument {
        &self.signs[self.current]
    }

    /// The sign being edited, for editing.
    pub fn current_mut(&mut self) -> &mut SignDocument {
        &mut self.signs[self.current]
    }

    /// Switches to sign `index` (ignored if out of range).
    pub fn select_sign(&mut self, index: usize) {
        if index < self.signs.len() {
            self.current = index;
        }
    }

    /// Adds an empty sign after the last one and switches to it.
    pub fn add_sign(&mut self) {
        self.signs.push(SignDocument::default());
        self.current = self.signs.len() - 1;
    }

    /// True if any sign has unsaved changes.
    pub fn is_modified(&self) -> bool {
        self.signs.iter().any(SignDocument::is_modified)
    }
}

/// Writes `contents` to a temporary file beside `path`, then renames it over `path`.
fn write_atomically(path: &Path, contents: &str) -> std::io::Result<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".signloom-tmp");
    let temporary = PathBuf::from(temporary);
    std::fs::write(&temporary, contents)?;
    std::fs::rename(&temporary, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&temporary);
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn save_as_then_open_keeps_every_sign() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("signs.txt");
        let mut session = Session::new();
        session.current_mut().set_gloss("HOUSE");
        session.current_mut().replace_selection("\u{E009}");
        session.add_sign();
        session.current_mut().replace_selection("\u{E001}");
        assert!(session.is_modified());
        session.save_as(&path).unwrap();
        assert!(!session.is_modified());
        let opened = Session::open(&path).unwrap();
        assert_eq!(opened.file_signs(), session.file_signs());
        assert_eq!(opened.file(), Some(path.as_path()));
    }

    #[test]
    fn opening_a_missing_file_says_which_file() {
        let error = Session::open(Path::new("/nonexistent/signs.txt")).unwrap_err();
        assert!(
            error.to_string().contains("/nonexistent/signs.txt"),
            "{error}"
        );
    }

    #[test]
    fn an_empty_file_opens_as_one_empty_sign() {
        let session = Session::from_text("\n\n", None);
        assert_eq!(session.signs().len(), 1);
        assert!(session.current().is_empty());
    }
}
