//! The editor's open file: a SiGML document (or a HamNoSys text file read into the same model),
//! the `hns_sign`s in it being edited (each a [`SignDocument`] with its own undo history), which
//! one is current, and what reading the file found. Everything the editor does not edit
//! (gestural signs, `hamnosys_nonmanual`, attributes, settings, comments) is kept and written
//! back unchanged when saving as SiGML.

use super::document::SignDocument;
use crate::phonology::SignSpec;
use crate::sigml::{
    self, HnsSign, Item, ManualKind, ManualSymbol, SigmlDiagnostic, SigmlDocument, SigmlError,
    Sign, SignBody, UNKNOWN_SYMBOL,
};
use std::path::{Path, PathBuf};

/// File extensions that mean SiGML; anything else is a HamNoSys text file (docs/cli.md).
pub const SIGML_EXTENSIONS: &[&str] = &["sigml", "xml"];

/// Why a file could not be opened or saved.
#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    /// The file could not be read.
    #[error("cannot read {}: {reason}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        reason: std::io::Error,
    },
    /// The file is not UTF-8 text.
    #[error("{} is not UTF-8 text (SiGML and HamNoSys text files are UTF-8)", path.display())]
    NotText {
        /// The file.
        path: PathBuf,
    },
    /// The file is meant as SiGML but is not readable SiGML.
    #[error("{}: {reason}", path.display())]
    Sigml {
        /// The file.
        path: PathBuf,
        /// Where and why reading stopped.
        reason: SigmlError,
    },
    /// The file could not be written.
    #[error("cannot write {}: {reason}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        reason: std::io::Error,
    },
}

/// How a file is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileFormat {
    /// HNS-SiGML (canonical writer, everything kept).
    Sigml,
    /// `gloss<TAB>hamnosys` lines.
    Text,
}

impl FileFormat {
    /// SiGML for `.sigml`/`.xml`, text otherwise.
    pub fn of_path(path: &Path) -> FileFormat {
        let is_sigml = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| SIGML_EXTENSIONS.iter().any(|s| e.eq_ignore_ascii_case(s)));
        if is_sigml {
            FileFormat::Sigml
        } else {
            FileFormat::Text
        }
    }
}

/// What a save did besides writing the signs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SaveReport {
    /// Units a text file cannot hold (gestural signs, other units), left out of it.
    pub units_left_out: usize,
    /// A gloss had a tab or line break, written as a space.
    pub glosses_changed: bool,
}

/// The signs being edited and the document they belong to.
#[derive(Debug)]
pub struct Session {
    /// The document as read; its `hns_sign` items are replaced by the edited signs on save.
    document: SigmlDocument,
    signs: Vec<SignDocument>,
    /// For each edited sign, the `hns_sign` it was read from (attributes, non-manual part,
    /// unknown manual elements); signs added in the editor have none.
    originals: Vec<Option<HnsSign>>,
    /// For each edited sign, what reading it found.
    read_problems: Vec<Vec<SigmlDiagnostic>>,
    current: usize,
    file: Option<PathBuf>,
    /// Tells this session from every other one made in this run (see [`Session::id`]).
    id: u64,
}

/// The id the next session gets.
static NEXT_SESSION_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

impl Default for Session {
    fn default() -> Self {
        Session::new()
    }
}

impl Session {
    /// A new, unsaved session with one empty sign.
    pub fn new() -> Session {
        Session::from_document(SigmlDocument::new(), None)
    }

    /// A session on a HamNoSys text file's contents.
    pub fn from_text(source: &str, file: Option<PathBuf>) -> Session {
        let mut document = SigmlDocument::new();
        document.items = sigml::text::read(source)
            .into_iter()
            .map(Item::Sign)
            .collect();
        Session::from_document(document, file)
    }

    /// A session on a SiGML document's text.
    pub fn from_sigml(source: &str, file: Option<PathBuf>) -> Result<Session, SigmlError> {
        Ok(Session::from_document(sigml::read(source)?, file))
    }

    /// A session on a document already read. A document with no `hns_sign` gets one empty
    /// sign to edit.
    pub fn from_document(document: SigmlDocument, file: Option<PathBuf>) -> Session {
        let mut session = Session {
            document,
            signs: Vec::new(),
            originals: Vec::new(),
            read_problems: Vec::new(),
            current: 0,
            file,
            id: NEXT_SESSION_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        };
        let hns: Vec<(HnsSign, Vec<SigmlDiagnostic>)> = session
            .document
            .signs()
            .filter_map(|sign| match &sign.body {
                SignBody::Hns(hns) => Some((hns.clone(), sign.diagnostics.clone())),
                _ => None,
            })
            .collect();
        for (hns, problems) in hns {
            session
                .signs
                .push(SignDocument::new(hns.gloss.clone(), hns.text()));
            session.originals.push(Some(hns));
            session.read_problems.push(problems);
        }
        if session.signs.is_empty() {
            session.add_sign();
            session.signs[0].mark_saved();
        }
        session
    }

    /// Opens a SiGML file (by extension, or by content starting with `<`) or a HamNoSys text
    /// file.
    pub fn open(path: &Path) -> Result<Session, SessionError> {
        let bytes = std::fs::read(path).map_err(|reason| SessionError::Read {
            path: path.to_owned(),
            reason,
        })?;
        let source = String::from_utf8(bytes).map_err(|_| SessionError::NotText {
            path: path.to_owned(),
        })?;
        let looks_like_xml = source
            .trim_start_matches('\u{FEFF}')
            .trim_start()
            .starts_with('<');
        if FileFormat::of_path(path) == FileFormat::Sigml || looks_like_xml {
            Session::from_sigml(&source, Some(path.to_owned())).map_err(|reason| {
                SessionError::Sigml {
                    path: path.to_owned(),
                    reason,
                }
            })
        } else {
            Ok(Session::from_text(&source, Some(path.to_owned())))
        }
    }

    /// The document with the edited signs in place of the ones read, new signs at the end.
    pub fn to_document(&self) -> SigmlDocument {
        let mut document = self.document.clone();
        let mut edited = self.signs.iter().zip(&self.originals);
        for item in &mut document.items {
            if let Item::Sign(Sign {
                body: SignBody::Hns(hns),
                ..
            }) = item
                && let Some((sign, original)) = edited.next()
            {
                *hns = edited_hns(sign, original.as_ref());
            }
        }
        // Signs added here; the blank one a file without `hns_sign` opens with is not written.
        for (sign, original) in
            edited.filter(|(sign, _)| !sign.is_empty() || !sign.gloss().is_empty())
        {
            document.items.push(Item::Sign(Sign {
                body: SignBody::Hns(edited_hns(sign, original.as_ref())),
                position: Default::default(),
                diagnostics: Vec::new(),
            }));
        }
        document
    }

    /// The current sign as the `hns_sign` the file would get.
    pub fn current_hns(&self) -> HnsSign {
        edited_hns(self.current(), self.originals[self.current].as_ref())
    }

    /// Saves to `path` in the format its extension says (atomically: a temporary file renamed
    /// over the old one, so a failed save never leaves half a file) and makes it the session's
    /// file.
    pub fn save_as(&mut self, path: &Path) -> Result<SaveReport, SessionError> {
        let document = self.to_document();
        let mut report = SaveReport::default();
        let contents = match FileFormat::of_path(path) {
            FileFormat::Sigml => sigml::write(&document),
            FileFormat::Text => {
                let hns: Vec<HnsSign> = document
                    .signs()
                    .filter_map(|sign| match &sign.body {
                        SignBody::Hns(hns) => Some(hns.clone()),
                        _ => None,
                    })
                    .collect();
                report.units_left_out = document.signs().count() - hns.len();
                let texts: Vec<(String, String)> =
                    hns.iter().map(|h| (h.gloss.clone(), h.text())).collect();
                let (text, glosses_changed) =
                    sigml::text::write(texts.iter().map(|(g, t)| (g.as_str(), t.as_str())));
                report.glosses_changed = glosses_changed;
                text
            }
        };
        write_atomically(path, &contents).map_err(|reason| SessionError::Write {
            path: path.to_owned(),
            reason,
        })?;
        self.file = Some(path.to_owned());
        self.signs.iter_mut().for_each(SignDocument::mark_saved);
        Ok(report)
    }

    /// Writes the gestural SiGML of every sign (HamNoSys lowered to the sign model, as the
    /// synthesizer performs it) to `path`, atomically; the session's file does not change.
    pub fn export_gestural(&self, path: &Path) -> Result<(), SessionError> {
        let specs: Vec<_> = self
            .signs
            .iter()
            .map(|sign| SignSpec {
                gloss: sign.gloss().to_owned(),
                ..sign.analysis().gestural().0.clone()
            })
            .collect();
        let contents = sigml::gestural::write_document(specs.iter());
        write_atomically(path, &contents).map_err(|reason| SessionError::Write {
            path: path.to_owned(),
            reason,
        })
    }

    /// A number no other session of this run has: the preview tells a newly opened file or
    /// lexicon entry from further edits of the same one by it.
    pub fn id(&self) -> u64 {
        self.id
    }

    /// The file the session was opened from or last saved to.
    pub fn file(&self) -> Option<&Path> {
        self.file.as_deref()
    }

    /// What reading the file found in the current sign (unknown element names, spelling
    /// variants, attributes out of range), with line:column.
    pub fn read_problems(&self) -> &[SigmlDiagnostic] {
        &self.read_problems[self.current]
    }

    /// Document-level remarks and the units kept without editing (gestural signs, …).
    pub fn document(&self) -> &SigmlDocument {
        &self.document
    }

    /// The signing units of the file that are kept but not edited here (gestural signs and
    /// other units), as (gloss, element name), in file order.
    pub fn kept_units(&self) -> Vec<(&str, &str)> {
        self.document
            .signs()
            .filter_map(|sign| match &sign.body {
                SignBody::Hns(_) => None,
                SignBody::Gestural(element) | SignBody::Other(element) => {
                    Some((sign.gloss(), element.name.as_str()))
                }
            })
            .collect()
    }

    /// True while the current sign is the blank one a file without `hns_sign` opens with
    /// (a gestural SiGML file or lexicon entry), still untouched: there is no HamNoSys to
    /// check, so "the sign is empty" would be no problem of the transcriber's.
    pub fn shows_only_kept_signs(&self) -> bool {
        let doc = self.current();
        self.originals[self.current].is_none()
            && doc.is_empty()
            && doc.gloss().is_empty()
            && !self.kept_units().is_empty()
    }

    /// Every sign being edited, in file order.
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
        let mut sign = SignDocument::default();
        sign.mark_modified();
        self.signs.push(sign);
        self.originals.push(None);
        self.read_problems.push(Vec::new());
        self.current = self.signs.len() - 1;
    }

    /// True if any sign has unsaved changes.
    pub fn is_modified(&self) -> bool {
        self.signs.iter().any(SignDocument::is_modified)
    }
}

/// The `hns_sign` for an edited sign: the original's attributes and non-manual part, the
/// edited gloss and manual part. Each [`UNKNOWN_SYMBOL`] in the text stands for the original's
/// unknown elements in order, so they are written back as they were read.
fn edited_hns(sign: &SignDocument, original: Option<&HnsSign>) -> HnsSign {
    let mut hns = original.cloned().unwrap_or_default();
    let mut unknown = original
        .into_iter()
        .flat_map(|o| o.manual.iter())
        .filter(|m| matches!(m.kind, ManualKind::Unknown(_)))
        .cloned();
    hns.gloss = sign.gloss().to_owned();
    hns.manual = sign
        .text()
        .chars()
        .map(|c| match (c, c == UNKNOWN_SYMBOL) {
            (_, true) => unknown.next().unwrap_or(ManualSymbol {
                kind: ManualKind::Symbol(c),
                position: Default::default(),
            }),
            (c, false) => ManualSymbol {
                kind: ManualKind::Symbol(c),
                position: Default::default(),
            },
        })
        .collect();
    hns
}

/// Writes `contents` to a temporary file beside `path`, then renames it over `path`.
pub(crate) fn write_atomically(path: &Path, contents: &str) -> std::io::Result<()> {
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

    const SIGML: &str = r#"<?xml version="1.0" encoding="utf-8"?>
<sigml>
  <hns_sign gloss="HOUSE" sign_language="dgs">
    <hamnosys_nonmanual><hnm_mouthpicture picture="haus"/></hamnosys_nonmanual>
    <hamnosys_manual><hamflathand/><hampinchopen/><hamextfingeru/></hamnosys_manual>
  </hns_sign>
  <hamgestural_sign gloss="KEPT"><sign_manual/></hamgestural_sign>
</sigml>
"#;

    #[test]
    fn save_as_text_then_open_keeps_every_sign() {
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
        let texts = |s: &Session| -> Vec<(String, String)> {
            s.signs()
                .iter()
                .map(|d| (d.gloss().to_owned(), d.text().to_owned()))
                .collect()
        };
        assert_eq!(texts(&opened), texts(&session));
        assert_eq!(opened.file(), Some(path.as_path()));
    }

    #[test]
    fn sigml_keeps_what_the_editor_does_not_edit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("signs.sigml");
        let mut session = Session::from_sigml(SIGML, None).unwrap();
        assert_eq!(
            session.signs().len(),
            1,
            "the gestural sign is kept, not edited"
        );
        assert!(
            session
                .read_problems()
                .iter()
                .any(|p| p.diagnostic.message.contains("hampinchopen")),
            "{:?}",
            session.read_problems()
        );
        session.current_mut().set_gloss("HOME");
        session.current_mut().replace_selection("\u{E03E}");
        session.save_as(&path).unwrap();
        let written = std::fs::read_to_string(&path).unwrap();
        for kept in [
            "sign_language=\"dgs\"",
            "haus",
            "<hampinchopen",
            "KEPT",
            "HOME",
        ] {
            assert!(written.contains(kept), "{kept} missing from\n{written}");
        }
        let reopened = Session::open(&path).unwrap();
        assert_eq!(reopened.current().text(), session.current().text());
    }

    #[test]
    fn a_gestural_only_file_shows_its_kept_signs_until_a_sign_is_written() {
        let gestural =
            "<sigml><hamgestural_sign gloss=\"ONE\"><sign_manual/></hamgestural_sign></sigml>";
        let mut session = Session::from_sigml(gestural, None).unwrap();
        assert!(session.shows_only_kept_signs());
        session.current_mut().replace_selection("\u{E001}");
        assert!(!session.shows_only_kept_signs(), "a sign is being written");
        let hns = Session::from_text("ONE\thamflathand\n", None);
        assert!(!hns.shows_only_kept_signs());
    }

    #[test]
    fn the_blank_sign_of_a_gestural_only_file_is_not_saved_into_it() {
        let gestural =
            "<sigml><hamgestural_sign gloss=\"ONE\"><sign_manual/></hamgestural_sign></sigml>";
        let session = Session::from_sigml(gestural, None).unwrap();
        assert_eq!(session.signs().len(), 1);
        assert_eq!(session.to_document().signs().count(), 1);
    }

    #[test]
    fn a_text_file_cannot_hold_gestural_signs_and_says_so() {
        let dir = tempfile::tempdir().unwrap();
        let mut session = Session::from_sigml(SIGML, None).unwrap();
        let report = session.save_as(&dir.path().join("signs.txt")).unwrap();
        assert_eq!(report.units_left_out, 1);
    }

    #[test]
    fn broken_sigml_is_a_located_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("broken.sigml");
        std::fs::write(&path, "<sigml><hns_sign>").unwrap();
        let error = Session::open(&path).unwrap_err();
        assert!(error.to_string().contains("broken.sigml"), "{error}");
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
    fn an_empty_file_opens_as_one_empty_unmodified_sign() {
        let session = Session::from_text("\n\n", None);
        assert_eq!(session.signs().len(), 1);
        assert!(session.current().is_empty());
        assert!(!session.is_modified());
    }
}
