//! The database layout and its versioned migrations.
//!
//! `PRAGMA user_version` is the schema version; migration *n* takes a database from version
//! *n − 1* to *n* inside one transaction, so a crash mid-migration leaves the old version.
//! `PRAGMA application_id` marks the file as a signloom lexicon so that other SQLite files are
//! refused rather than written into.

use rusqlite::Connection;

/// `PRAGMA application_id` of a lexicon: the ASCII bytes "SGLX".
pub const APPLICATION_ID: i64 = 0x5347_4C58;

/// The migrations, oldest first; the schema version is the number applied. A migration is
/// never edited once released: files made by that version depend on it.
const MIGRATIONS: &[&str] = &[
    // 1: entries, their search side tables, revisions, autosave.
    r#"
    CREATE TABLE entry (
        num INTEGER PRIMARY KEY,
        id TEXT NOT NULL UNIQUE,
        gloss TEXT NOT NULL,
        gloss_fold TEXT NOT NULL,
        version INTEGER NOT NULL,
        status TEXT NOT NULL CHECK (status IN ('draft', 'checked', 'published')),
        sign_language TEXT NOT NULL,
        gloss_language TEXT NOT NULL,
        hamnosys TEXT NOT NULL,
        notes TEXT NOT NULL,
        tags TEXT NOT NULL,
        author TEXT NOT NULL,
        modified_by TEXT NOT NULL,
        created INTEGER NOT NULL,
        modified INTEGER NOT NULL,
        diagnostics TEXT NOT NULL,
        error_count INTEGER NOT NULL,
        nonmanual TEXT,
        source TEXT,
        import_diagnostics TEXT NOT NULL,
        unit_xml TEXT
    );
    CREATE INDEX entry_by_gloss_fold ON entry (gloss_fold);
    CREATE INDEX entry_by_gloss ON entry (gloss, hamnosys);

    CREATE TABLE entry_tag (
        entry INTEGER NOT NULL REFERENCES entry (num) ON DELETE CASCADE,
        tag_fold TEXT NOT NULL,
        PRIMARY KEY (tag_fold, entry)
    ) WITHOUT ROWID;
    CREATE INDEX entry_tag_by_entry ON entry_tag (entry);

    CREATE TABLE entry_symbol (
        symbol INTEGER NOT NULL,
        entry INTEGER NOT NULL REFERENCES entry (num) ON DELETE CASCADE,
        PRIMARY KEY (symbol, entry)
    ) WITHOUT ROWID;
    CREATE INDEX entry_symbol_by_entry ON entry_symbol (entry);

    CREATE VIRTUAL TABLE entry_text USING fts5 (
        gloss, tags, notes, hamnosys,
        tokenize = 'trigram case_sensitive 1'
    );

    CREATE TABLE revision (
        num INTEGER PRIMARY KEY,
        entry_id TEXT NOT NULL,
        action TEXT NOT NULL,
        author TEXT NOT NULL,
        at INTEGER NOT NULL,
        version INTEGER NOT NULL,
        before TEXT
    );
    CREATE INDEX revision_by_entry ON revision (entry_id, num);

    CREATE TABLE autosave (
        entry_id TEXT PRIMARY KEY,
        base_version INTEGER,
        data TEXT NOT NULL,
        author TEXT NOT NULL,
        saved INTEGER NOT NULL
    );
    "#,
    // 2: the tag and symbol posting tables carry the entry's folded gloss in their key, so a
    // tag or a handshape/location/movement filter reads its first page of results straight
    // from the posting index in gloss order (no sort of every match, no entry row read for a
    // row that is not shown). Issue 7: tag search 64.6 ms, handshape 11.2 ms, handshape +
    // location 42.2 ms on 100,000 entries; the target is 10 ms.
    r#"
    CREATE TABLE entry_tag_v2 (
        tag_fold TEXT NOT NULL,
        gloss_fold TEXT NOT NULL,
        entry INTEGER NOT NULL REFERENCES entry (num) ON DELETE CASCADE,
        PRIMARY KEY (tag_fold, gloss_fold, entry)
    ) WITHOUT ROWID;
    INSERT INTO entry_tag_v2 (tag_fold, gloss_fold, entry)
        SELECT t.tag_fold, e.gloss_fold, t.entry FROM entry_tag t JOIN entry e ON e.num = t.entry;
    DROP TABLE entry_tag;
    ALTER TABLE entry_tag_v2 RENAME TO entry_tag;
    CREATE INDEX entry_tag_by_entry ON entry_tag (entry);

    CREATE TABLE entry_symbol_v2 (
        symbol INTEGER NOT NULL,
        gloss_fold TEXT NOT NULL,
        entry INTEGER NOT NULL REFERENCES entry (num) ON DELETE CASCADE,
        PRIMARY KEY (symbol, gloss_fold, entry)
    ) WITHOUT ROWID;
    INSERT INTO entry_symbol_v2 (symbol, gloss_fold, entry)
        SELECT s.symbol, e.gloss_fold, s.entry FROM entry_symbol s JOIN entry e ON e.num = s.entry;
    DROP TABLE entry_symbol;
    ALTER TABLE entry_symbol_v2 RENAME TO entry_symbol;
    CREATE INDEX entry_symbol_by_entry ON entry_symbol (entry);
    "#,
];

/// The schema version this build writes.
pub const LATEST_VERSION: i64 = MIGRATIONS.len() as i64;

/// Brings the schema up to [`LATEST_VERSION`], one transaction per migration.
pub fn migrate(connection: &mut Connection) -> rusqlite::Result<()> {
    let current: i64 = connection.pragma_query_value(None, "user_version", |row| row.get(0))?;
    for (index, sql) in MIGRATIONS.iter().enumerate().skip(current.max(0) as usize) {
        let transaction = connection.transaction()?;
        transaction.execute_batch(sql)?;
        transaction.pragma_update(None, "user_version", index as i64 + 1)?;
        transaction.pragma_update(None, "application_id", APPLICATION_ID)?;
        transaction.commit()?;
    }
    Ok(())
}
