//! Changing entries. Every change is one transaction that also writes a revision row holding
//! the entry as it was before (see `history`), and keeps the search side tables in step.
//! Updates name the version they were based on; a stale version is a
//! [`LexiconError::Conflict`], never a silent overwrite.

use super::entry::{Entry, EntryData, EntryId, Status, Timestamp};
use super::error::LexiconError;
use super::fold::fold;
use super::gestural::gestural_symbols;
use super::history::Action;
use super::rows::{self, to_json};
use super::store::Lexicon;
use crate::notation::symbols;
use rusqlite::{OptionalExtension, Transaction, TransactionBehavior, params, params_from_iter};
use std::collections::BTreeSet;

impl Lexicon {
    /// Adds a new entry with a fresh id.
    pub fn create(&mut self, data: EntryData) -> Result<Entry, LexiconError> {
        let id = self.new_id()?;
        self.create_with_id(id, data)
    }

    /// Adds a new entry under an id obtained from [`Lexicon::new_id`] (the editor allocates the
    /// id when the transcriber starts a new sign, so its autosave slot has a key from the start).
    pub fn create_with_id(&mut self, id: EntryId, data: EntryData) -> Result<Entry, LexiconError> {
        validate(&data)?;
        let author = self.author.clone();
        self.write(|tx| {
            if entry_num(tx, &id)?.is_some() {
                return Ok(Err(LexiconError::Invalid(format!(
                    "an entry with id {id} already exists"
                ))));
            }
            let entry = insert_entry(tx, &id, data, &author, Timestamp::now(), Action::Create)?;
            Ok(Ok(entry))
        })
    }

    /// A fresh entry id (time-ordered, with 80 random bits from SQLite's `randomblob`).
    pub fn new_id(&self) -> Result<EntryId, LexiconError> {
        let random: Vec<u8> = self
            .connection
            .query_row("SELECT randomblob(10)", [], |row| row.get(0))
            .map_err(|error| self.sql_error(error))?;
        let mut bytes = [0u8; 10];
        bytes.copy_from_slice(&random);
        Ok(EntryId::from_parts(Timestamp::now(), bytes))
    }

    /// Saves `edited` (its data) over the stored entry, provided the stored entry is still at
    /// `edited.version`. Returns the entry as saved, with its new version.
    pub fn update(&mut self, edited: &Entry) -> Result<Entry, LexiconError> {
        self.update_data(&edited.id, edited.version, edited.data.clone())
    }

    /// Saves `data` as the entry `id`, provided the stored entry is still at `base_version`.
    pub fn update_data(
        &mut self,
        id: &EntryId,
        base_version: i64,
        data: EntryData,
    ) -> Result<Entry, LexiconError> {
        validate(&data)?;
        let author = self.author.clone();
        self.write(|tx| {
            let current = match current_for_change(tx, id, base_version)? {
                Ok(current) => current,
                Err(refused) => return Ok(Err(refused)),
            };
            Ok(replace_entry(tx, &current, data, &author, Action::Update)?
                .ok_or_else(|| stale(tx, id, base_version)))
        })
    }

    /// Changes only the gloss (the panel's rename).
    pub fn rename(
        &mut self,
        id: &EntryId,
        base_version: i64,
        gloss: &str,
    ) -> Result<Entry, LexiconError> {
        let mut data = self.get(id)?.data;
        data.gloss = gloss.to_string();
        self.update_data(id, base_version, data)
    }

    /// A new draft entry with the same notation, notes and tags as `id`, under `gloss`.
    pub fn duplicate(&mut self, id: &EntryId, gloss: &str) -> Result<Entry, LexiconError> {
        let mut data = self.get(id)?.data;
        data.gloss = gloss.to_string();
        data.status = Status::Draft;
        data.source = None;
        self.create(data)
    }

    /// Deletes the entry, provided it is still at `base_version`. Returns the number of the
    /// revision that records the deletion: [`Lexicon::restore`] of it is the undo.
    pub fn delete(&mut self, id: &EntryId, base_version: i64) -> Result<i64, LexiconError> {
        let author = self.author.clone();
        self.write(|tx| {
            let current = match current_for_change(tx, id, base_version)? {
                Ok(current) => current,
                Err(refused) => return Ok(Err(refused)),
            };
            let num = entry_num(tx, id)?.expect("entry read in this transaction");
            unindex(tx, num)?;
            tx.execute("DELETE FROM entry WHERE num = ?1", params![num])?;
            tx.execute(
                "DELETE FROM autosave WHERE entry_id = ?1",
                params![id.as_str()],
            )?;
            let revision = write_revision(
                tx,
                id,
                Action::Delete,
                &author,
                Timestamp::now(),
                current.version,
                Some(&current),
            )?;
            Ok(Ok(revision))
        })
    }

    /// Runs `change` in one immediate (write-locking) transaction, committed only when it
    /// returns `Ok(Ok(_))`. The inner `Result` carries refusals (conflicts, missing entries)
    /// that roll back without being database errors.
    pub(crate) fn write<T>(
        &mut self,
        change: impl FnOnce(&Transaction<'_>) -> rusqlite::Result<Result<T, LexiconError>>,
    ) -> Result<T, LexiconError> {
        let path = self.path.clone();
        let sql = |error| LexiconError::from_sqlite(&path, error);
        let tx = self
            .connection
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(sql)?;
        match change(&tx).map_err(sql)? {
            Ok(value) => {
                tx.commit().map_err(sql)?;
                Ok(value)
            }
            Err(refused) => Err(refused),
        }
    }
}

/// Refuses data the store cannot keep meaningfully.
fn validate(data: &EntryData) -> Result<(), LexiconError> {
    if data.gloss.trim().is_empty() {
        return Err(LexiconError::Invalid("the gloss is empty".to_string()));
    }
    Ok(())
}

/// The row number of the entry `id`.
pub(crate) fn entry_num(tx: &Transaction<'_>, id: &EntryId) -> rusqlite::Result<Option<i64>> {
    tx.prepare_cached("SELECT num FROM entry WHERE id = ?1")?
        .query_row(params![id.as_str()], |row| row.get(0))
        .optional()
}

/// The stored entry, if it is still at `base_version`; otherwise the refusal to report.
fn current_for_change(
    tx: &Transaction<'_>,
    id: &EntryId,
    base_version: i64,
) -> rusqlite::Result<Result<Entry, LexiconError>> {
    let current = read_entry(tx, id)?;
    Ok(match current {
        None => Err(LexiconError::Deleted(id.clone())),
        Some(current) if current.version != base_version => Err(LexiconError::Conflict {
            yours: base_version,
            current: Box::new(current),
        }),
        Some(current) => Ok(current),
    })
}

/// The refusal for an update whose guard found the row changed.
fn stale(tx: &Transaction<'_>, id: &EntryId, base_version: i64) -> LexiconError {
    match read_entry(tx, id) {
        Ok(Some(current)) => LexiconError::Conflict {
            yours: base_version,
            current: Box::new(current),
        },
        _ => LexiconError::Deleted(id.clone()),
    }
}

/// The entry `id` as stored, read inside the transaction.
pub(crate) fn read_entry(tx: &Transaction<'_>, id: &EntryId) -> rusqlite::Result<Option<Entry>> {
    let sql = format!("SELECT {} FROM entry WHERE id = ?1", rows::ENTRY_COLUMNS);
    tx.prepare_cached(&sql)?
        .query_row(params![id.as_str()], rows::entry_from_row)
        .optional()
}

/// Inserts a new entry with its search rows and its creation revision.
pub(crate) fn insert_entry(
    tx: &Transaction<'_>,
    id: &EntryId,
    data: EntryData,
    author: &str,
    now: Timestamp,
    action: Action,
) -> rusqlite::Result<Entry> {
    let entry = Entry {
        id: id.clone(),
        version: 1,
        diagnostics: data.diagnostics(),
        data,
        author: author.to_string(),
        modified_by: author.to_string(),
        created: now,
        modified: now,
    };
    store_row(tx, &entry)?;
    write_revision(tx, id, action, author, now, entry.version, None)?;
    tx.execute(
        "DELETE FROM autosave WHERE entry_id = ?1",
        params![id.as_str()],
    )?;
    Ok(entry)
}

/// Replaces the stored `current` by `data` (one version later) and records `current` as the
/// revision's old value. `None` when the stored row is no longer at `current.version`.
pub(crate) fn replace_entry(
    tx: &Transaction<'_>,
    current: &Entry,
    mut data: EntryData,
    author: &str,
    action: Action,
) -> rusqlite::Result<Option<Entry>> {
    if data.hamnosys != current.data.hamnosys || data.unit_xml != current.data.unit_xml {
        // Import diagnostics describe the notation as imported; once it is edited they no
        // longer say anything about it.
        data.import_diagnostics.clear();
    }
    let now = Timestamp::now().max(current.modified);
    let entry = Entry {
        id: current.id.clone(),
        version: current.version + 1,
        diagnostics: data.diagnostics(),
        data,
        author: current.author.clone(),
        modified_by: author.to_string(),
        created: current.created,
        modified: now,
    };
    let num = entry_num(tx, &current.id)?.expect("entry read in this transaction");
    if !update_row(tx, num, current.version, &entry)? {
        return Ok(None);
    }
    write_revision(
        tx,
        &entry.id,
        action,
        author,
        now,
        entry.version,
        Some(current),
    )?;
    tx.execute(
        "DELETE FROM autosave WHERE entry_id = ?1",
        params![entry.id.as_str()],
    )?;
    Ok(Some(entry))
}

/// The entry columns, in the placeholder order `?1`…`?20` that [`row_values`] follows.
const ROW_COLUMNS: &str = "id, gloss, gloss_fold, version, status, sign_language, \
     gloss_language, hamnosys, notes, tags, author, modified_by, created, modified, \
     diagnostics, error_count, nonmanual, source, import_diagnostics, unit_xml";

/// Values of [`ROW_COLUMNS`] for `entry`.
fn row_values(entry: &Entry) -> Vec<rusqlite::types::Value> {
    use rusqlite::types::Value;
    let data = &entry.data;
    let (diagnostics, error_count) = rows::diagnostics_columns(&entry.diagnostics);
    let text = |s: &str| Value::Text(s.to_string());
    let optional = |s: Option<String>| s.map_or(Value::Null, Value::Text);
    vec![
        text(entry.id.as_str()),
        text(&data.gloss),
        Value::Text(fold(&data.gloss)),
        Value::Integer(entry.version),
        text(data.status.as_str()),
        text(&data.sign_language),
        text(&data.gloss_language),
        text(&data.hamnosys),
        text(&data.notes),
        Value::Text(to_json(&data.tags)),
        text(&entry.author),
        text(&entry.modified_by),
        Value::Integer(entry.created.0),
        Value::Integer(entry.modified.0),
        Value::Text(diagnostics),
        Value::Integer(error_count),
        optional(data.nonmanual.clone()),
        optional(data.source.as_ref().map(to_json)),
        Value::Text(to_json(&data.import_diagnostics)),
        optional(data.unit_xml.clone()),
    ]
}

/// Inserts the entry row and its search rows.
pub(crate) fn store_row(tx: &Transaction<'_>, entry: &Entry) -> rusqlite::Result<()> {
    let placeholders = (1..=20)
        .map(|i| format!("?{i}"))
        .collect::<Vec<_>>()
        .join(", ");
    tx.prepare_cached(&format!(
        "INSERT INTO entry ({ROW_COLUMNS}) VALUES ({placeholders})"
    ))?
    .execute(params_from_iter(row_values(entry)))?;
    let num = tx.last_insert_rowid();
    index(tx, num, &entry.data)
}

/// Overwrites the row of `entry` if the stored version is still `base_version` (the
/// optimistic-concurrency guard itself); returns false when it was not.
fn update_row(
    tx: &Transaction<'_>,
    num: i64,
    base_version: i64,
    entry: &Entry,
) -> rusqlite::Result<bool> {
    let assignments = ROW_COLUMNS
        .split(',')
        .enumerate()
        .map(|(i, column)| format!("{} = ?{}", column.trim(), i + 1))
        .collect::<Vec<_>>()
        .join(", ");
    let mut values = row_values(entry);
    values.push(rusqlite::types::Value::Integer(num));
    values.push(rusqlite::types::Value::Integer(base_version));
    let changed = tx
        .prepare_cached(&format!(
            "UPDATE entry SET {assignments} WHERE num = ?21 AND version = ?22"
        ))?
        .execute(params_from_iter(values))?;
    if changed == 0 {
        return Ok(false);
    }
    unindex(tx, num)?;
    tx.prepare_cached("DELETE FROM entry_tag WHERE entry = ?1")?
        .execute(params![num])?;
    tx.prepare_cached("DELETE FROM entry_symbol WHERE entry = ?1")?
        .execute(params![num])?;
    index(tx, num, &entry.data)?;
    Ok(true)
}

/// Adds the entry's rows to the tag, symbol and full-text tables (symbols: those of the
/// HamNoSys text, and those a gestural sign's attributes name). Tag and symbol rows carry the
/// folded gloss, the order results are shown in (schema migration 2).
fn index(tx: &Transaction<'_>, num: i64, data: &EntryData) -> rusqlite::Result<()> {
    let gloss_fold = fold(&data.gloss);
    let tags: BTreeSet<String> = data.tags.iter().map(|tag| fold(tag)).collect();
    let mut insert_tag = tx.prepare_cached(
        "INSERT INTO entry_tag (entry, tag_fold, gloss_fold) VALUES (?1, ?2, ?3)",
    )?;
    for tag in &tags {
        insert_tag.execute(params![num, tag, gloss_fold])?;
    }
    let mut used: BTreeSet<u32> = data
        .hamnosys
        .chars()
        .filter(|&c| symbols::is_hamnosys_char(c))
        .map(u32::from)
        .collect();
    if let Some(xml) = &data.unit_xml {
        used.extend(gestural_symbols(xml).into_iter().map(u32::from));
    }
    let mut insert_symbol = tx.prepare_cached(
        "INSERT INTO entry_symbol (symbol, gloss_fold, entry) VALUES (?1, ?2, ?3)",
    )?;
    for symbol in used {
        insert_symbol.execute(params![symbol, gloss_fold, num])?;
    }
    let tag_text = tags.into_iter().collect::<Vec<_>>().join("\n");
    tx.prepare_cached(
        "INSERT INTO entry_text (rowid, gloss, tags, notes, hamnosys) VALUES (?1, ?2, ?3, ?4, ?5)",
    )?
    .execute(params![
        num,
        gloss_fold,
        tag_text,
        fold(&data.notes),
        data.hamnosys
    ])?;
    Ok(())
}

/// Removes the entry's full-text row (tag and symbol rows go with the entry row by cascade).
fn unindex(tx: &Transaction<'_>, num: i64) -> rusqlite::Result<()> {
    tx.prepare_cached("DELETE FROM entry_text WHERE rowid = ?1")?
        .execute(params![num])?;
    Ok(())
}

/// Records a change: who, when, what kind, the version it produced, and the entry before it.
pub(crate) fn write_revision(
    tx: &Transaction<'_>,
    id: &EntryId,
    action: Action,
    author: &str,
    at: Timestamp,
    version: i64,
    before: Option<&Entry>,
) -> rusqlite::Result<i64> {
    tx.prepare_cached(
        "INSERT INTO revision (entry_id, action, author, at, version, before) \
         VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
    )?
    .execute(params![
        id.as_str(),
        action.as_str(),
        author,
        at.0,
        version,
        before.map(to_json)
    ])?;
    Ok(tx.last_insert_rowid())
}
