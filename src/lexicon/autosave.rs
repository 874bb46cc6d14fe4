//! The autosave slot: the editor writes the entry being edited here every few seconds, and
//! after a crash offers what it finds. An autosave is not a change to the lexicon (no
//! revision, no version); saving or deleting the entry clears its slot.

use super::entry::{Entry, EntryData, EntryId, Timestamp};
use super::error::LexiconError;
use super::rows::{parse_json, to_json};
use super::store::Lexicon;
use rusqlite::params;

/// An unsaved edit found in the autosave slot.
#[derive(Clone, Debug, PartialEq)]
pub struct Autosaved {
    /// The entry being edited (for a new sign: the id it will be created under).
    pub id: EntryId,
    /// The version the edit started from; `None` for a sign not yet saved once.
    pub base_version: Option<i64>,
    /// The edited fields.
    pub data: EntryData,
    /// Who was editing.
    pub author: String,
    /// When the slot was last written.
    pub saved: Timestamp,
}

impl Autosaved {
    /// True when the stored entry has moved on since the edit began (someone else saved it),
    /// so recovering must be resolved like a conflict rather than saved over it.
    pub fn is_stale(&self, current: Option<&Entry>) -> bool {
        match (self.base_version, current) {
            (Some(base), Some(current)) => current.version != base,
            (Some(_), None) => true,
            (None, Some(_)) => true,
            (None, None) => false,
        }
    }
}

impl Lexicon {
    /// Writes (or overwrites) the autosave slot of entry `id`.
    pub fn autosave(
        &mut self,
        id: &EntryId,
        base_version: Option<i64>,
        data: &EntryData,
    ) -> Result<(), LexiconError> {
        let author = self.author.clone();
        self.write(|tx| {
            tx.prepare_cached(
                "INSERT INTO autosave (entry_id, base_version, data, author, saved) \
                 VALUES (?1, ?2, ?3, ?4, ?5) \
                 ON CONFLICT (entry_id) DO UPDATE SET base_version = excluded.base_version, \
                 data = excluded.data, author = excluded.author, saved = excluded.saved",
            )?
            .execute(params![
                id.as_str(),
                base_version,
                to_json(data),
                author,
                Timestamp::now().0
            ])?;
            Ok(Ok(()))
        })
    }

    /// Every unsaved edit in the autosave slots, oldest first.
    pub fn recoverable(&self) -> Result<Vec<Autosaved>, LexiconError> {
        let mut statement = self
            .connection
            .prepare_cached(
                "SELECT entry_id, base_version, data, author, saved FROM autosave ORDER BY saved",
            )
            .map_err(|error| self.sql_error(error))?;
        statement
            .query_map([], |row| {
                let data: String = row.get(2)?;
                Ok(Autosaved {
                    id: EntryId::from_parts_unchecked(row.get(0)?),
                    base_version: row.get(1)?,
                    data: parse_json(2, &data)?,
                    author: row.get(3)?,
                    saved: Timestamp(row.get(4)?),
                })
            })
            .and_then(|rows| rows.collect())
            .map_err(|error| self.sql_error(error))
    }

    /// Empties the autosave slot of `id` (the transcriber chose not to recover it).
    pub fn discard_autosave(&mut self, id: &EntryId) -> Result<(), LexiconError> {
        self.write(|tx| {
            tx.execute(
                "DELETE FROM autosave WHERE entry_id = ?1",
                params![id.as_str()],
            )?;
            Ok(Ok(()))
        })
    }
}
