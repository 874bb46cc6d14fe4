//! Mapping between the `entry` table's rows and [`Entry`] values (lists and small records
//! are stored as JSON text in their own columns).

use super::entry::{Entry, EntryData, EntryId, Source, Status, StoredDiagnostic, Timestamp};
use rusqlite::Row;
use rusqlite::types::Type;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// The columns [`entry_from_row`] reads, in its order.
pub const ENTRY_COLUMNS: &str = "id, version, gloss, sign_language, gloss_language, hamnosys, \
     nonmanual, unit_xml, notes, status, tags, source, import_diagnostics, author, modified_by, \
     created, modified, diagnostics";

/// Reads an entry from a row selected with [`ENTRY_COLUMNS`].
pub fn entry_from_row(row: &Row<'_>) -> rusqlite::Result<Entry> {
    let status: String = row.get(9)?;
    Ok(Entry {
        id: EntryId::from_parts_unchecked(row.get(0)?),
        version: row.get(1)?,
        data: EntryData {
            gloss: row.get(2)?,
            sign_language: row.get(3)?,
            gloss_language: row.get(4)?,
            hamnosys: row.get(5)?,
            nonmanual: row.get(6)?,
            unit_xml: row.get(7)?,
            notes: row.get(8)?,
            status: status
                .parse::<Status>()
                .map_err(|message| conversion_error(9, message))?,
            tags: from_json(row, 10)?,
            source: row
                .get::<_, Option<String>>(11)?
                .map(|text| parse_json::<Source>(11, &text))
                .transpose()?,
            import_diagnostics: from_json(row, 12)?,
        },
        author: row.get(13)?,
        modified_by: row.get(14)?,
        created: Timestamp(row.get(15)?),
        modified: Timestamp(row.get(16)?),
        diagnostics: from_json(row, 17)?,
    })
}

/// JSON text of a value (the types stored this way cannot fail to serialise).
pub fn to_json<T: Serialize>(value: &T) -> String {
    serde_json::to_string(value).expect("lexicon records serialise to JSON")
}

/// A JSON column.
pub fn from_json<T: DeserializeOwned>(row: &Row<'_>, column: usize) -> rusqlite::Result<T> {
    let text: String = row.get(column)?;
    parse_json(column, &text)
}

/// JSON text read from `column`; a malformed value is a conversion error naming the column.
pub fn parse_json<T: DeserializeOwned>(column: usize, text: &str) -> rusqlite::Result<T> {
    serde_json::from_str(text).map_err(|error| conversion_error(column, error.to_string()))
}

fn conversion_error(column: usize, message: String) -> rusqlite::Error {
    rusqlite::Error::FromSqlConversionFailure(column, Type::Text, message.into())
}

/// The stored diagnostics as JSON and how many of them are errors.
pub fn diagnostics_columns(diagnostics: &[StoredDiagnostic]) -> (String, i64) {
    (
        to_json(&diagnostics),
        diagnostics.iter().filter(|d| d.error).count() as i64,
    )
}
