//! An entry's history: one revision per change (who, when, what kind, the entry before), and
//! restoring any of them — which is also how a deletion is undone.

use super::entry::{Entry, EntryId, Timestamp};
use super::error::LexiconError;
use super::rows::parse_json;
use super::store::Lexicon;
use super::write::{read_entry, replace_entry, store_row, write_revision};
use rusqlite::{OptionalExtension, params};
use std::str::FromStr;

/// What a revision recorded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// The entry was made in the editor.
    Create,
    /// The entry came in from a file.
    Import,
    /// The entry was edited.
    Update,
    /// The entry was deleted.
    Delete,
    /// An earlier state was restored.
    Restore,
}

impl Action {
    /// The action as stored.
    pub fn as_str(self) -> &'static str {
        match self {
            Action::Create => "create",
            Action::Import => "import",
            Action::Update => "update",
            Action::Delete => "delete",
            Action::Restore => "restore",
        }
    }
}

impl FromStr for Action {
    type Err = String;

    fn from_str(text: &str) -> Result<Action, String> {
        Ok(match text {
            "create" => Action::Create,
            "import" => Action::Import,
            "update" => Action::Update,
            "delete" => Action::Delete,
            "restore" => Action::Restore,
            other => return Err(format!("unknown revision action `{other}`")),
        })
    }
}

/// One change to one entry.
#[derive(Clone, Debug, PartialEq)]
pub struct Revision {
    /// The revision's number, unique in the lexicon and increasing with time.
    pub number: i64,
    /// The entry changed.
    pub entry_id: EntryId,
    /// What was done.
    pub action: Action,
    /// Who did it.
    pub author: String,
    /// When.
    pub at: Timestamp,
    /// The entry's version after the change (for a deletion: the version deleted).
    pub version: i64,
    /// The entry as it was before the change; `None` for a creation or import.
    pub before: Option<Entry>,
}

impl Lexicon {
    /// The entry's revisions, newest first. Works for deleted entries too.
    pub fn history(&self, id: &EntryId) -> Result<Vec<Revision>, LexiconError> {
        let mut statement = self
            .connection
            .prepare_cached(
                "SELECT num, entry_id, action, author, at, version, before FROM revision \
                 WHERE entry_id = ?1 ORDER BY num DESC",
            )
            .map_err(|error| self.sql_error(error))?;
        statement
            .query_map(params![id.as_str()], revision_from_row)
            .and_then(|rows| rows.collect())
            .map_err(|error| self.sql_error(error))
    }

    /// One revision by number.
    pub fn revision(&self, number: i64) -> Result<Revision, LexiconError> {
        self.connection
            .prepare_cached(
                "SELECT num, entry_id, action, author, at, version, before FROM revision \
                 WHERE num = ?1",
            )
            .and_then(|mut statement| {
                statement
                    .query_row(params![number], revision_from_row)
                    .optional()
            })
            .map_err(|error| self.sql_error(error))?
            .ok_or(LexiconError::NoRevision(number))
    }

    /// Puts the entry back as it was before revision `number` (for a deletion: undeletes it
    /// with its id, creation time and author). The restore is itself a change with its own
    /// revision, so it can be undone in turn. Restoring the state before a creation means
    /// deleting the entry, which is [`Lexicon::delete`]'s job, so it is refused.
    pub fn restore(&mut self, number: i64) -> Result<Entry, LexiconError> {
        let revision = self.revision(number)?;
        let Some(before) = revision.before else {
            return Err(LexiconError::Invalid(format!(
                "revision {number} created entry {}; there is no earlier state to restore \
                 (delete the entry instead)",
                revision.entry_id
            )));
        };
        let author = self.author.clone();
        self.write(|tx| {
            let restored = match read_entry(tx, &before.id)? {
                Some(current) => {
                    replace_entry(tx, &current, before.data.clone(), &author, Action::Restore)?
                        .expect("entry read in this transaction")
                }
                None => {
                    let last_version: i64 = tx.query_row(
                        "SELECT max(version) FROM revision WHERE entry_id = ?1",
                        params![before.id.as_str()],
                        |row| row.get(0),
                    )?;
                    let now = Timestamp::now();
                    let entry = Entry {
                        version: last_version + 1,
                        modified_by: author.clone(),
                        modified: now,
                        diagnostics: before.data.diagnostics(),
                        ..before.clone()
                    };
                    store_row(tx, &entry)?;
                    write_revision(
                        tx,
                        &entry.id,
                        Action::Restore,
                        &author,
                        now,
                        entry.version,
                        None,
                    )?;
                    entry
                }
            };
            Ok(Ok(restored))
        })
    }
}

fn revision_from_row(row: &rusqlite::Row<'_>) -> rusqlite::Result<Revision> {
    let action: String = row.get(2)?;
    let before: Option<String> = row.get(6)?;
    Ok(Revision {
        number: row.get(0)?,
        entry_id: EntryId::from_parts_unchecked(row.get(1)?),
        action: action.parse().map_err(|message: String| {
            rusqlite::Error::FromSqlConversionFailure(
                2,
                rusqlite::types::Type::Text,
                message.into(),
            )
        })?,
        author: row.get(3)?,
        at: Timestamp(row.get(4)?),
        version: row.get(5)?,
        before: before.map(|text| parse_json(6, &text)).transpose()?,
    })
}
