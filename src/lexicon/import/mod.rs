//! Bringing signs into a lexicon: from HamNoSys text files (`text`), SiGML files and folders of
//! them, all read by `read` through the `sigml` module. Nothing is dropped: a sign that does not parse comes in as a draft carrying
//! its diagnostics (and its original text when reading it lost something); a sign already in
//! the lexicon with the same gloss and notation is reported as a duplicate.

mod read;

pub use read::read_source;

use super::entry::{EntryData, EntryId, Status, Timestamp};
use super::error::LexiconError;
use super::history::Action;
use super::store::Lexicon;
use super::write::insert_entry;
use rusqlite::{OptionalExtension, Transaction, params};
use std::path::{Path, PathBuf};

/// Progress is reported after every this many signs: often enough for a smooth bar on a
/// 10,000-sign import (100 updates), rarely enough to cost nothing measurable.
const PROGRESS_STEP: usize = 100;

/// One sign read from a file, not yet in the lexicon.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IncomingSign {
    /// Its fields (with `source` saying file and sign number).
    pub data: EntryData,
    /// Where in the file, for reports (`line 3`, `12:5`).
    pub location: String,
}

/// What to do with a sign whose gloss and notation are already in the lexicon.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Duplicates {
    /// Leave it out and report it.
    #[default]
    Skip,
    /// Import it anyway (still reported).
    Keep,
}

/// How far an import has got.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImportProgress {
    /// Signs handled so far.
    pub done: usize,
    /// Signs to handle in all.
    pub total: usize,
}

/// A sign that came in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ImportedSign {
    /// The file it came from.
    pub file: String,
    /// Its number in that file, from 0.
    pub index: usize,
    /// Where in the file.
    pub location: String,
    /// Its gloss.
    pub gloss: String,
    /// The new entry.
    pub id: EntryId,
    /// Diagnostics it carries (notation and reading).
    pub diagnostics: usize,
    /// How many of them are errors.
    pub errors: usize,
}

/// A sign found to be already in the lexicon.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DuplicateSign {
    /// The file it came from.
    pub file: String,
    /// Its number in that file.
    pub index: usize,
    /// Its gloss.
    pub gloss: String,
    /// The entry it duplicates.
    pub existing: EntryId,
    /// True when it was imported anyway ([`Duplicates::Keep`]).
    pub kept: bool,
}

/// A file that could not be read at all.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnreadableFile {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub reason: String,
}

/// What an import did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ImportReport {
    /// Every sign imported, in input order.
    pub imported: Vec<ImportedSign>,
    /// Every duplicate found.
    pub duplicates: Vec<DuplicateSign>,
    /// Files that could not be read (the others were still imported).
    pub unreadable: Vec<UnreadableFile>,
}

impl ImportReport {
    /// Imported signs that carry at least one error.
    pub fn with_errors(&self) -> usize {
        self.imported.iter().filter(|sign| sign.errors > 0).count()
    }
}

impl Lexicon {
    /// Imports files and folders (a folder: its `.sigml` files, in name order), in one
    /// transaction. Files that cannot be read are reported; the others are still imported.
    pub fn import_paths(
        &mut self,
        paths: &[PathBuf],
        duplicates: Duplicates,
        progress: &mut dyn FnMut(ImportProgress),
    ) -> Result<ImportReport, LexiconError> {
        let (signs, unreadable) = read_paths(paths);
        let mut report = self.import_signs(signs, duplicates, progress)?;
        report.unreadable = unreadable;
        Ok(report)
    }

    /// Imports signs already read, in one transaction (all or nothing). The whole file, its
    /// full-text index included, is quick-checked first: a batch write into a damaged index
    /// would spread the damage.
    pub fn import_signs(
        &mut self,
        signs: Vec<IncomingSign>,
        duplicates: Duplicates,
        progress: &mut dyn FnMut(ImportProgress),
    ) -> Result<ImportReport, LexiconError> {
        self.quick_check()?;
        let author = self.author.clone();
        let total = signs.len();
        let mut ids = Vec::with_capacity(total);
        for _ in 0..total {
            ids.push(self.new_id()?);
        }
        self.write(|tx| {
            let mut report = ImportReport::default();
            let now = Timestamp::now();
            for (done, (sign, id)) in signs.into_iter().zip(ids).enumerate() {
                let (file, index) = sign
                    .data
                    .source
                    .as_ref()
                    .map(|source| (source.file.clone(), source.index))
                    .unwrap_or_default();
                if let Some(existing) = find_duplicate(tx, &sign.data)? {
                    let kept = duplicates == Duplicates::Keep;
                    report.duplicates.push(DuplicateSign {
                        file: file.clone(),
                        index,
                        gloss: sign.data.gloss.clone(),
                        existing,
                        kept,
                    });
                    if !kept {
                        continue;
                    }
                }
                let mut data = sign.data;
                data.status = Status::Draft;
                let entry = insert_entry(tx, &id, data, &author, now, Action::Import)?;
                report.imported.push(ImportedSign {
                    file,
                    index,
                    location: sign.location,
                    gloss: entry.data.gloss.clone(),
                    diagnostics: entry.diagnostics.len(),
                    errors: entry.diagnostics.iter().filter(|d| d.error).count(),
                    id: entry.id,
                });
                if (done + 1) % PROGRESS_STEP == 0 {
                    progress(ImportProgress {
                        done: done + 1,
                        total,
                    });
                }
            }
            progress(ImportProgress { done: total, total });
            Ok(Ok(report))
        })
    }
}

/// Reads the signs of files and folders (a folder: its `.sigml` files, in name order), with
/// the files that could not be read.
pub fn read_paths(paths: &[PathBuf]) -> (Vec<IncomingSign>, Vec<UnreadableFile>) {
    let mut signs = Vec::new();
    let mut unreadable = Vec::new();
    for path in expand_folders(paths, &mut unreadable) {
        match std::fs::read(&path) {
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) => match read_source(&path.display().to_string(), &text) {
                    Ok(read) => signs.extend(read),
                    Err(reason) => unreadable.push(UnreadableFile { path, reason }),
                },
                Err(error) => unreadable.push(UnreadableFile {
                    path,
                    reason: format!(
                        "not UTF-8 text (invalid byte at offset {})",
                        error.utf8_error().valid_up_to()
                    ),
                }),
            },
            Err(error) => unreadable.push(UnreadableFile {
                path,
                reason: error.to_string(),
            }),
        }
    }
    (signs, unreadable)
}

/// Files to read: each path given, with folders replaced by their `.sigml` files.
fn expand_folders(paths: &[PathBuf], unreadable: &mut Vec<UnreadableFile>) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for path in paths {
        if !path.is_dir() {
            files.push(path.clone());
            continue;
        }
        match std::fs::read_dir(path) {
            Ok(listing) => {
                let mut found: Vec<PathBuf> = listing
                    .filter_map(|item| item.ok().map(|item| item.path()))
                    .filter(|file| is_sigml_file(file))
                    .collect();
                found.sort();
                files.extend(found);
            }
            Err(error) => unreadable.push(UnreadableFile {
                path: path.clone(),
                reason: error.to_string(),
            }),
        }
    }
    files
}

fn is_sigml_file(path: &Path) -> bool {
    path.is_file()
        && path
            .extension()
            .is_some_and(|ext| ext.eq_ignore_ascii_case("sigml"))
}

/// The entry already holding this gloss and notation, if any.
fn find_duplicate(tx: &Transaction<'_>, data: &EntryData) -> rusqlite::Result<Option<EntryId>> {
    tx.prepare_cached(
        "SELECT id FROM entry WHERE gloss = ?1 AND hamnosys = ?2 \
         AND coalesce(unit_xml, '') = ?3 LIMIT 1",
    )?
    .query_row(
        params![
            data.gloss,
            data.hamnosys,
            data.unit_xml.as_deref().unwrap_or("")
        ],
        |row| row.get::<_, String>(0),
    )
    .optional()
    .map(|found| found.map(EntryId::from_parts_unchecked))
}

/// The gloss of a sign that has none: the file's name, numbered when the file holds several.
pub(crate) fn fallback_gloss(file: &str, index: usize, count: usize) -> String {
    let stem = Path::new(file)
        .file_stem()
        .map(|stem| stem.to_string_lossy().into_owned())
        .unwrap_or_else(|| file.to_string());
    if count == 1 {
        stem
    } else {
        format!("{stem} #{index}")
    }
}
