//! Writing entries out as SiGML: one document for a whole lexicon, a search result or a
//! selection, or one file per sign. HNS entries become `hns_sign`s (with their non-manual XML
//! and, while the notation is unchanged since import, everything the original element held);
//! entries kept as another SiGML unit are written as that element, with the entry's current
//! gloss and languages.

use super::entry::{Entry, EntryId};
use super::error::LexiconError;
use super::query::Query;
use super::search::Page;
use super::store::Lexicon;
use crate::sigml::{self, HnsSign, Item, Position, SigmlDocument, Sign, SignBody, tree};
use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Which entries to export.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Selection {
    /// Every entry, in gloss order.
    All,
    /// The results of a search, in rank order.
    Search(Query),
    /// These entries, in this order.
    Entries(Vec<EntryId>),
}

/// Longest file name stem written by [`export_files`] (well under every file system's limit).
const MAX_STEM_CHARS: usize = 80;

impl Lexicon {
    /// The entries a selection names, complete.
    pub fn select(&self, selection: &Selection) -> Result<Vec<Entry>, LexiconError> {
        let ids: Vec<EntryId> = match selection {
            Selection::Entries(ids) => ids.clone(),
            Selection::All => self.all_ids(&Query::default())?,
            Selection::Search(query) => self.all_ids(query)?,
        };
        ids.iter().map(|id| self.get(id)).collect()
    }

    fn all_ids(&self, query: &Query) -> Result<Vec<EntryId>, LexiconError> {
        let results = self.search(query, Page::first(usize::MAX >> 1))?;
        Ok(results.hits.into_iter().map(|hit| hit.entry.id).collect())
    }

    /// The selection as one SiGML document.
    pub fn export_document(&self, selection: &Selection) -> Result<String, LexiconError> {
        let entries = self.select(selection)?;
        let document = document_of(&entries)?;
        Ok(sigml::write(&document))
    }
}

/// A SiGML document of these entries, in order.
pub fn document_of(entries: &[Entry]) -> Result<SigmlDocument, LexiconError> {
    let mut document = SigmlDocument::new();
    for entry in entries {
        document.items.push(Item::Sign(Sign {
            body: sign_body(entry)?,
            position: Position::default(),
            diagnostics: Vec::new(),
        }));
    }
    Ok(document)
}

/// Writes each entry to its own `.sigml` file in `folder` (named after the gloss, made safe
/// for file systems and unique), returning the files written in entry order.
pub fn export_files(entries: &[Entry], folder: &Path) -> Result<Vec<PathBuf>, LexiconError> {
    let io = |path: &Path, source| LexiconError::Io {
        path: path.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(folder).map_err(|error| io(folder, error))?;
    let mut used: HashSet<String> = HashSet::new();
    let mut written = Vec::new();
    for entry in entries {
        let stem = file_stem(&entry.data.gloss);
        let mut name = stem.clone();
        let mut n = 2;
        while !used.insert(name.to_lowercase()) {
            name = format!("{stem}-{n}");
            n += 1;
        }
        let path = folder.join(format!("{name}.sigml"));
        let text = sigml::write(&document_of(std::slice::from_ref(entry))?);
        std::fs::write(&path, text).map_err(|error| io(&path, error))?;
        written.push(path);
    }
    Ok(written)
}

/// A gloss as a file name: letters, digits, `-`, `_` and `.` kept, everything else `_`.
fn file_stem(gloss: &str) -> String {
    let stem: String = gloss
        .chars()
        .take(MAX_STEM_CHARS)
        .map(|c| {
            if c.is_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    let stem = stem.trim_matches('.').to_string();
    if stem.is_empty() {
        "sign".to_string()
    } else {
        stem
    }
}

fn sign_body(entry: &Entry) -> Result<SignBody, LexiconError> {
    let data = &entry.data;
    let invalid = |what: &str, error: String| {
        LexiconError::Invalid(format!(
            "entry {} (\"{}\"): its {what} is not well-formed XML: {error}",
            entry.id, data.gloss
        ))
    };
    if let Some(xml) = &data.unit_xml {
        let mut element = tree::read(xml)
            .map_err(|error| invalid("SiGML element", error.to_string()))?
            .root;
        set_attribute(&mut element, "gloss", &data.gloss);
        for (name, value) in [
            ("sign_language", &data.sign_language),
            ("gloss_language", &data.gloss_language),
        ] {
            if !value.is_empty() {
                set_attribute(&mut element, name, value);
            }
        }
        return Ok(if element.name == "hamgestural_sign" {
            SignBody::Gestural(element)
        } else {
            SignBody::Other(element)
        });
    }
    let mut sign = original_sign(entry).unwrap_or_else(|| HnsSign::from_text("", &data.hamnosys));
    sign.gloss = data.gloss.clone();
    sign.sign_language = (!data.sign_language.is_empty()).then(|| data.sign_language.clone());
    sign.gloss_language = (!data.gloss_language.is_empty()).then(|| data.gloss_language.clone());
    sign.nonmanual = match &data.nonmanual {
        Some(xml) => Some(
            tree::read(xml)
                .map_err(|error| invalid("non-manual part", error.to_string()))?
                .root,
        ),
        None => None,
    };
    Ok(SignBody::Hns(sign))
}

/// The sign as it was imported, if the import kept it and the notation has not changed since.
fn original_sign(entry: &Entry) -> Option<HnsSign> {
    let original = entry.data.source.as_ref()?.original.as_deref()?;
    let document = sigml::read(original).ok()?;
    let sign = document.signs().next()?;
    match &sign.body {
        SignBody::Hns(hns) if hns.text() == entry.data.hamnosys => Some(hns.clone()),
        _ => None,
    }
}

fn set_attribute(element: &mut tree::Element, name: &str, value: &str) {
    match element.attributes.iter_mut().find(|a| a.name == name) {
        Some(attribute) => attribute.value = value.to_string(),
        None => element.attributes.push(tree::Attribute {
            name: name.to_string(),
            value: value.to_string(),
        }),
    }
}
