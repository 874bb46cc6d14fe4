//! What a lexicon entry is: the fields a transcriber edits ([`EntryData`]) and the record the
//! store keeps around them ([`Entry`]: stable id, version, times, authorship, diagnostics).

use crate::notation::{Diagnostic, Severity};
use crate::sigml::{self, HnsSign, Position, Sign, SignBody};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use std::time::{SystemTime, UNIX_EPOCH};

/// A stable identifier: 26 characters of Crockford base32 (the ULID layout: 48 bits of
/// milliseconds since 1970, then 80 random bits), so ids sort by creation time and survive
/// renames, exports and merges of lexicons.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(transparent)]
pub struct EntryId(String);

/// Crockford's base32 alphabet (no I, L, O, U), as ULIDs use it.
const CROCKFORD: &[u8; 32] = b"0123456789ABCDEFGHJKMNPQRSTVWXYZ";

/// Characters in an id: 128 bits in 5-bit digits, rounded up.
const ID_LENGTH: usize = 26;

impl EntryId {
    /// The id for `time` and 80 bits of `random` (the caller supplies the randomness: the store
    /// takes it from SQLite's `randomblob`, which is seeded from the operating system).
    pub fn from_parts(time: Timestamp, random: [u8; 10]) -> EntryId {
        let mut value: u128 = (time.0.max(0) as u128 & ((1 << 48) - 1)) << 80;
        for (i, byte) in random.iter().enumerate() {
            value |= u128::from(*byte) << (8 * (9 - i));
        }
        let text = (0..ID_LENGTH)
            .rev()
            .map(|digit| CROCKFORD[((value >> (5 * digit)) & 31) as usize] as char)
            .collect();
        EntryId(text)
    }

    /// An id read back from the lexicon, which only ever stores ids it generated or checked.
    pub(crate) fn from_parts_unchecked(text: String) -> EntryId {
        EntryId(text)
    }

    /// The id as text.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for EntryId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl FromStr for EntryId {
    type Err = String;

    /// Accepts an id as written by [`EntryId`]'s `Display` (any letter case).
    fn from_str(text: &str) -> Result<EntryId, String> {
        let upper = text.trim().to_ascii_uppercase();
        if upper.len() == ID_LENGTH && upper.bytes().all(|b| CROCKFORD.contains(&b)) {
            Ok(EntryId(upper))
        } else {
            Err(format!(
                "`{text}` is not an entry id ({ID_LENGTH} letters and digits)"
            ))
        }
    }
}

/// Milliseconds since 1970-01-01 UTC.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize,
)]
#[serde(transparent)]
pub struct Timestamp(pub i64);

impl Timestamp {
    /// The current time (a clock before 1970 reads as 1970).
    pub fn now() -> Timestamp {
        let millis = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_millis() as i64)
            .unwrap_or(0);
        Timestamp(millis)
    }
}

/// How far an entry is through review.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Being written, or imported with problems.
    #[default]
    Draft,
    /// Reviewed by someone other than its author.
    Checked,
    /// Released to users of the lexicon.
    Published,
}

impl Status {
    /// The status as stored and as the command line writes it.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Draft => "draft",
            Status::Checked => "checked",
            Status::Published => "published",
        }
    }
}

impl FromStr for Status {
    type Err = String;

    fn from_str(text: &str) -> Result<Status, String> {
        match text {
            "draft" => Ok(Status::Draft),
            "checked" => Ok(Status::Checked),
            "published" => Ok(Status::Published),
            other => Err(format!(
                "`{other}` is not a status (draft, checked or published)"
            )),
        }
    }
}

/// Where an imported entry came from, and what it looked like when it could not be read
/// without loss (so that nothing a file held is ever dropped on import).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Source {
    /// The file it was imported from, as given to the import.
    pub file: String,
    /// Its sign number in that file, from 0.
    pub index: usize,
    /// The sign's original text (a line, or a SiGML element) when reading it lost something.
    pub original: Option<String>,
}

/// A diagnostic as the lexicon keeps it (plain data, independent of the parser's types).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StoredDiagnostic {
    /// True for an error, false for a warning.
    pub error: bool,
    /// First symbol position concerned.
    pub start: usize,
    /// One past the last symbol position concerned.
    pub end: usize,
    /// The message, as the parser or reader wrote it.
    pub message: String,
}

impl From<&Diagnostic> for StoredDiagnostic {
    fn from(diagnostic: &Diagnostic) -> StoredDiagnostic {
        StoredDiagnostic {
            error: diagnostic.severity == Severity::Error,
            start: diagnostic.span.start,
            end: diagnostic.span.end,
            message: diagnostic.to_string(),
        }
    }
}

/// The fields of an entry that a transcriber edits.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EntryData {
    /// The gloss (the sign's name in the lexicon), e.g. `HOUSE` or `EEN_1`.
    pub gloss: String,
    /// The sign language, as SiGML's `sign_language` attribute spells it (e.g. `ngt`), or empty.
    pub sign_language: String,
    /// The language of the gloss (SiGML `gloss_language`), or empty.
    pub gloss_language: String,
    /// The manual notation as HamNoSys private-use text; empty for a sign known only in
    /// gestural SiGML.
    pub hamnosys: String,
    /// The HNS non-manual part, kept as the `<hamnosys_nonmanual>` element's XML, verbatim.
    pub nonmanual: Option<String>,
    /// For a sign that is not an `hns_sign` (a `hamgestural_sign`, or another SiGML unit such
    /// as a legacy `sigmlsign`): its element's XML, kept and exported as it is.
    pub unit_xml: Option<String>,
    /// Free notes.
    pub notes: String,
    /// Review status.
    pub status: Status,
    /// Tags, in the order the transcriber gave them.
    pub tags: Vec<String>,
    /// Where it was imported from, if it was.
    pub source: Option<Source>,
    /// Problems found when it was imported (the SiGML reader's or the name list's), kept until
    /// the notation is edited; the notation's own diagnostics are recomputed on every save.
    pub import_diagnostics: Vec<StoredDiagnostic>,
}

impl EntryData {
    /// An entry with a gloss and HamNoSys text, everything else empty.
    pub fn new(gloss: impl Into<String>, hamnosys: impl Into<String>) -> EntryData {
        EntryData {
            gloss: gloss.into(),
            hamnosys: hamnosys.into(),
            ..EntryData::default()
        }
    }

    /// The diagnostics of the notation as it now stands (as `sigml::diagnose` gives them, so
    /// the lexicon, `check` and the editor agree) plus those kept from the import. A sign held
    /// as another SiGML unit has no HamNoSys to check.
    pub fn diagnostics(&self) -> Vec<StoredDiagnostic> {
        let mut found: Vec<StoredDiagnostic> = Vec::new();
        if !(self.hamnosys.is_empty() && self.unit_xml.is_some()) {
            let sign = Sign {
                body: SignBody::Hns(HnsSign::from_text(self.gloss.as_str(), &self.hamnosys)),
                position: Position::default(),
                diagnostics: Vec::new(),
            };
            found.extend(
                sigml::diagnose(&sign)
                    .diagnostics
                    .iter()
                    .map(|d| StoredDiagnostic::from(&d.diagnostic)),
            );
        }
        found.extend(self.import_diagnostics.iter().cloned());
        found
    }
}

/// An entry as the store holds it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Entry {
    /// Stable id.
    pub id: EntryId,
    /// Incremented by every change; an update must name the version it was based on, which is
    /// how an edit made on a stale copy is detected.
    pub version: i64,
    /// The edited fields.
    pub data: EntryData,
    /// Who created the entry.
    pub author: String,
    /// Who made the latest change.
    pub modified_by: String,
    /// When it was created.
    pub created: Timestamp,
    /// When it was last changed.
    pub modified: Timestamp,
    /// The notation's diagnostics (as of the last save) and the import's.
    pub diagnostics: Vec<StoredDiagnostic>,
}

impl Entry {
    /// True when some diagnostic is an error.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(|d| d.error)
    }
}
