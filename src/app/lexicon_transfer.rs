//! Signs in and out of the open lexicon from the editor. An import runs on a background thread
//! with its own connection (one transaction, as `Lexicon::import_paths` does it) and reports
//! its progress, so the panel can draw a bar while a large file goes in and the window stays
//! responsive. An export writes a selection, a search result or the whole lexicon as one SiGML
//! document or one file per sign; [`performable_sequence`] turns selected entries into the
//! sequence the preview performs.

use crate::lexicon::import::{Duplicates, ImportProgress, ImportReport};
use crate::lexicon::{Entry, Lexicon, LexiconError, Selection, export_files};
use crate::phonology::SignSpec;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver};
use std::thread::JoinHandle;

/// An import running in the background.
pub struct ImportJob {
    progress: Receiver<ImportProgress>,
    latest: Option<ImportProgress>,
    worker: Option<JoinHandle<Result<ImportReport, LexiconError>>>,
}

impl ImportJob {
    /// Starts importing `paths` (SiGML files, folders of them, HamNoSys text files) into the
    /// lexicon at `lexicon`; duplicates are left out and reported.
    pub fn start(lexicon: &Path, paths: Vec<PathBuf>) -> ImportJob {
        let (report, progress) = mpsc::channel();
        let lexicon = lexicon.to_path_buf();
        let worker = std::thread::Builder::new()
            .name("signloom import".to_owned())
            .spawn(move || {
                let mut lexicon = Lexicon::open(&lexicon)?;
                lexicon.import_paths(&paths, Duplicates::Skip, &mut |step| {
                    let _ = report.send(step);
                })
            })
            .expect("the operating system starts a thread");
        ImportJob {
            progress,
            latest: None,
            worker: Some(worker),
        }
    }

    /// How far the import has got (signs done of signs read), once it has read its files.
    pub fn progress(&mut self) -> Option<ImportProgress> {
        if let Some(step) = self.progress.try_iter().last() {
            self.latest = Some(step);
        }
        self.latest
    }

    /// The outcome, once the import has ended (then the job is spent).
    pub fn finished(&mut self) -> Option<Result<ImportReport, LexiconError>> {
        if !self.worker.as_ref()?.is_finished() {
            return None;
        }
        let worker = self.worker.take()?;
        Some(worker.join().unwrap_or_else(|_| {
            Err(LexiconError::Invalid(
                "the import stopped unexpectedly; nothing was imported".to_owned(),
            ))
        }))
    }

    /// Waits for the outcome (tests).
    pub fn wait(mut self) -> Result<ImportReport, LexiconError> {
        let worker = self.worker.take().expect("a job is waited for once");
        worker.join().unwrap_or_else(|_| {
            Err(LexiconError::Invalid(
                "the import stopped unexpectedly; nothing was imported".to_owned(),
            ))
        })
    }
}

/// What an import did, in one line for the status bar.
pub fn import_summary(report: &ImportReport) -> String {
    let mut text = format!("imported {} signs", report.imported.len());
    let with_errors = report.with_errors();
    if with_errors > 0 {
        text.push_str(&format!(" ({with_errors} with errors, kept as drafts)"));
    }
    let skipped = report.duplicates.iter().filter(|d| !d.kept).count();
    if skipped > 0 {
        text.push_str(&format!("; {skipped} duplicates left out"));
    }
    for file in &report.unreadable {
        text.push_str(&format!(
            "; could not read {}: {}",
            file.path.display(),
            file.reason
        ));
    }
    text
}

/// How an export is written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExportForm {
    /// One SiGML document at this path (written atomically).
    Document(PathBuf),
    /// One `.sigml` file per sign in this folder.
    FilePerSign(PathBuf),
}

/// Writes the entries `selection` names in the form asked; returns what was done, for the
/// status bar.
pub fn export(
    lexicon: &Lexicon,
    selection: &Selection,
    form: &ExportForm,
) -> Result<String, LexiconError> {
    match form {
        ExportForm::Document(path) => {
            let entries = lexicon.select(selection)?;
            let text = crate::sigml::write(&crate::lexicon::document_of(&entries)?);
            super::session::write_atomically(path, &text).map_err(|source| LexiconError::Io {
                path: path.clone(),
                source,
            })?;
            Ok(format!(
                "exported {} signs to {}",
                entries.len(),
                path.display()
            ))
        }
        ExportForm::FilePerSign(folder) => {
            let entries = lexicon.select(selection)?;
            let written = export_files(&entries, folder)?;
            Ok(format!(
                "exported {} signs, one file each, to {}",
                written.len(),
                folder.display()
            ))
        }
    }
}

/// The entries as (gloss, sign model) for the preview to perform one after another: an HNS
/// entry lowered from its notation, a gestural entry read from its `hamgestural_sign`. Entries
/// that cannot be performed (notation with errors, another kind of SiGML unit) are left out and
/// their glosses returned second, so the caller can say so.
pub fn performable_sequence(entries: &[Entry]) -> (Vec<(String, SignSpec)>, Vec<String>) {
    let mut signs = Vec::new();
    let mut left_out = Vec::new();
    for entry in entries {
        let gloss = entry.data.gloss.clone();
        let spec = if entry.data.hamnosys.is_empty() {
            entry
                .data
                .unit_xml
                .as_deref()
                .and_then(|xml| crate::sigml::tree::read(xml).ok())
                .filter(|tree| tree.root.name == "hamgestural_sign")
                .map(|tree| crate::sigml::gestural::read_sign(&tree.root).0)
        } else {
            let analysis = super::analysis::Analysis::of(&entry.data.hamnosys);
            (analysis.count(crate::notation::Severity::Error) == 0)
                .then(|| analysis.gestural().0.clone())
        };
        match spec {
            Some(spec) => signs.push((gloss.clone(), SignSpec { gloss, ..spec })),
            None => left_out.push(gloss),
        }
    }
    (signs, left_out)
}
