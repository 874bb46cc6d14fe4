//! The lexicon store as an editor uses it: entries, versions and conflicts, history and
//! restore, autosave, and refusing damaged, foreign or locked files without touching them.

use signloom::lexicon::{
    Action, EntryData, LATEST_VERSION, Lexicon, LexiconError, Page, Query, Status,
};
use std::path::Path;

const FLAT_HAND_UP: &str = "\u{E001}\u{E020}\u{E03E}\u{E052}";
const INDEX_UP: &str = "\u{E002}\u{E020}\u{E03E}\u{E052}";

fn new_lexicon(dir: &Path, author: &str) -> Lexicon {
    let mut lexicon = Lexicon::open_or_create(dir.join("signs.sqlite")).unwrap();
    lexicon.set_author(author);
    lexicon
}

#[test]
fn an_entry_keeps_every_field_and_gets_a_stable_id() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = new_lexicon(dir.path(), "anna");
    let data = EntryData {
        gloss: "HUIS".into(),
        sign_language: "ngt".into(),
        gloss_language: "nl".into(),
        hamnosys: FLAT_HAND_UP.into(),
        nonmanual: Some(
            "<hamnosys_nonmanual><hnm_mouthpicture picture=\"hUIs\"/></hamnosys_nonmanual>".into(),
        ),
        notes: "Seen in Amsterdam.".into(),
        status: Status::Checked,
        tags: vec!["building".into(), "Home".into()],
        ..EntryData::default()
    };
    let created = lexicon.create(data.clone()).unwrap();
    assert_eq!(created.id.as_str().len(), 26);
    assert_eq!(created.version, 1);
    assert_eq!(created.author, "anna");
    let reopened = Lexicon::open(dir.path().join("signs.sqlite")).unwrap();
    let read = reopened.get(&created.id).unwrap();
    assert_eq!(read.data, data);
    assert_eq!(read, created);
}

#[test]
fn a_second_connection_sees_changes_and_a_stale_edit_is_a_conflict() {
    let dir = tempfile::tempdir().unwrap();
    let mut anna = new_lexicon(dir.path(), "anna");
    let mut ben = Lexicon::open(dir.path().join("signs.sqlite")).unwrap();
    ben.set_author("ben");
    let seen_by_ben = ben.data_version().unwrap();
    let entry = anna.create(EntryData::new("BOOM", INDEX_UP)).unwrap();
    assert_ne!(
        ben.data_version().unwrap(),
        seen_by_ben,
        "ben can tell the list changed"
    );

    let mut bens_copy = ben.get(&entry.id).unwrap();
    let mut annas_copy = anna.get(&entry.id).unwrap();
    bens_copy.data.notes = "ben's note".into();
    let saved = ben.update(&bens_copy).unwrap();
    assert_eq!(saved.version, 2);
    assert_eq!(saved.modified_by, "ben");

    annas_copy.data.notes = "anna's note".into();
    match anna.update(&annas_copy) {
        Err(LexiconError::Conflict { yours, current }) => {
            assert_eq!(yours, 1);
            assert_eq!(current.version, 2);
            assert_eq!(current.data.notes, "ben's note");
            assert_eq!(current.modified_by, "ben");
        }
        other => panic!("expected a conflict, got {other:?}"),
    }
    // Nothing was overwritten, and anna can save once she has based her edit on ben's.
    assert_eq!(anna.get(&entry.id).unwrap().data.notes, "ben's note");
    let mut rebased = anna.get(&entry.id).unwrap();
    rebased.data.notes = "both notes".into();
    assert_eq!(anna.update(&rebased).unwrap().version, 3);
}

#[test]
fn deleting_a_changed_entry_is_a_conflict_and_editing_a_deleted_one_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let mut anna = new_lexicon(dir.path(), "anna");
    let mut ben = Lexicon::open(dir.path().join("signs.sqlite")).unwrap();
    let entry = anna.create(EntryData::new("BOOM", INDEX_UP)).unwrap();
    let mut changed = entry.clone();
    changed.data.gloss = "BOOM2".into();
    ben.update(&changed).unwrap();
    assert!(matches!(
        anna.delete(&entry.id, entry.version),
        Err(LexiconError::Conflict { .. })
    ));
    ben.delete(&entry.id, 2).unwrap();
    assert!(matches!(
        anna.update(&changed),
        Err(LexiconError::Deleted(_))
    ));
}

#[test]
fn history_lists_every_change_and_any_revision_can_be_restored() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = new_lexicon(dir.path(), "anna");
    let first = lexicon
        .create(EntryData::new("HUIS", FLAT_HAND_UP))
        .unwrap();
    let second = lexicon.rename(&first.id, 1, "HUIS-A").unwrap();
    lexicon.set_author("ben");
    let mut third = second.clone();
    third.data.hamnosys = INDEX_UP.into();
    let third = lexicon.update(&third).unwrap();

    let history = lexicon.history(&first.id).unwrap();
    let actions: Vec<Action> = history.iter().map(|r| r.action).collect();
    assert_eq!(actions, [Action::Update, Action::Update, Action::Create]);
    assert_eq!(history[0].author, "ben");
    assert_eq!(history[1].author, "anna");
    assert_eq!(history[0].version, 3);
    assert_eq!(history[0].before.as_ref().unwrap().data.gloss, "HUIS-A");
    assert_eq!(history[1].before.as_ref().unwrap().data.gloss, "HUIS");
    assert!(history[2].before.is_none());

    // Back to the very first state: gloss and notation as created.
    let restored = lexicon.restore(history[1].number).unwrap();
    assert_eq!(restored.data.gloss, "HUIS");
    assert_eq!(restored.data.hamnosys, FLAT_HAND_UP);
    assert_eq!(restored.version, third.version + 1);
    assert_eq!(restored.created, first.created);
    let history = lexicon.history(&first.id).unwrap();
    assert_eq!(history[0].action, Action::Restore);
    assert_eq!(history[0].before.as_ref().unwrap().data.hamnosys, INDEX_UP);
    assert!(matches!(
        lexicon.restore(history.last().unwrap().number),
        Err(LexiconError::Invalid(_))
    ));
    assert!(matches!(
        lexicon.restore(9999),
        Err(LexiconError::NoRevision(9999))
    ));
}

#[test]
fn delete_is_undone_by_restoring_its_revision() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = new_lexicon(dir.path(), "anna");
    let entry = lexicon
        .create(EntryData {
            tags: vec!["colour".into()],
            ..EntryData::new("ROOD", FLAT_HAND_UP)
        })
        .unwrap();
    let deletion = lexicon.delete(&entry.id, 1).unwrap();
    assert!(lexicon.find(&entry.id).unwrap().is_none());
    assert_eq!(
        lexicon
            .search(&Query::text("rood"), Page::first(10))
            .unwrap()
            .total,
        0
    );

    let back = lexicon.restore(deletion).unwrap();
    assert_eq!(back.id, entry.id);
    assert_eq!(back.data, entry.data);
    assert_eq!(back.created, entry.created);
    assert_eq!(back.version, 2);
    // Back in the search indexes too.
    let found = lexicon
        .search(&Query::text("colour"), Page::first(10))
        .unwrap();
    assert_eq!(found.hits[0].entry.id, entry.id);
}

#[test]
fn duplicate_makes_a_new_draft_with_the_same_notation() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = new_lexicon(dir.path(), "anna");
    let entry = lexicon
        .create(EntryData {
            status: Status::Published,
            ..EntryData::new("HUIS", FLAT_HAND_UP)
        })
        .unwrap();
    let copy = lexicon.duplicate(&entry.id, "HUIS-variant").unwrap();
    assert_ne!(copy.id, entry.id);
    assert_eq!(copy.data.hamnosys, FLAT_HAND_UP);
    assert_eq!(copy.data.status, Status::Draft);
    assert_eq!(lexicon.count().unwrap(), 2);
}

#[test]
fn diagnostics_are_recomputed_on_save() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = new_lexicon(dir.path(), "anna");
    let entry = lexicon.create(EntryData::new("BAD", "\u{E001}x")).unwrap();
    assert!(entry.has_errors());
    let mut fixed = entry.clone();
    fixed.data.hamnosys = FLAT_HAND_UP.into();
    assert!(!lexicon.update(&fixed).unwrap().has_errors());
    assert!(matches!(
        lexicon.create(EntryData::new("  ", FLAT_HAND_UP)),
        Err(LexiconError::Invalid(_))
    ));
}

#[test]
fn autosave_survives_reopening_and_is_cleared_by_saving() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("signs.sqlite");
    let (saved_id, new_id) = {
        let mut lexicon = new_lexicon(dir.path(), "anna");
        let entry = lexicon
            .create(EntryData::new("HUIS", FLAT_HAND_UP))
            .unwrap();
        let mut edited = entry.data.clone();
        edited.notes = "half-typed".into();
        lexicon
            .autosave(&entry.id, Some(entry.version), &edited)
            .unwrap();
        let new_id = lexicon.new_id().unwrap();
        lexicon
            .autosave(&new_id, None, &EntryData::new("NIEUW", INDEX_UP))
            .unwrap();
        (entry.id, new_id)
        // dropped without saving: as after a crash
    };
    let mut lexicon = Lexicon::open(&path).unwrap();
    let found = lexicon.recoverable().unwrap();
    assert_eq!(found.len(), 2);
    let existing = found.iter().find(|a| a.id == saved_id).unwrap();
    assert_eq!(existing.data.notes, "half-typed");
    let current = lexicon.get(&saved_id).unwrap();
    assert!(!existing.is_stale(Some(&current)));

    let fresh = found.iter().find(|a| a.id == new_id).unwrap();
    lexicon
        .create_with_id(new_id.clone(), fresh.data.clone())
        .unwrap();
    let mut recovered = current.clone();
    recovered.data = existing.data.clone();
    lexicon.update(&recovered).unwrap();
    assert!(lexicon.recoverable().unwrap().is_empty());
    assert!(existing.is_stale(Some(&lexicon.get(&saved_id).unwrap())));
}

#[test]
fn a_file_that_is_not_sqlite_is_refused_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("notes.sqlite");
    std::fs::write(
        &path,
        "HUIS\t\u{E001}\nthis is a text file, not a database\n",
    )
    .unwrap();
    let before = std::fs::read(&path).unwrap();
    for result in [Lexicon::open(&path), Lexicon::open_or_create(&path)] {
        let error = result.err().expect("refused");
        assert!(
            matches!(error, LexiconError::NotADatabase { .. }),
            "{error}"
        );
        assert!(error.to_string().contains("not changed"));
    }
    assert_eq!(std::fs::read(&path).unwrap(), before);
}

#[test]
fn a_damaged_lexicon_is_refused_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("signs.sqlite");
    {
        let mut lexicon = new_lexicon(dir.path(), "anna");
        for i in 0..300 {
            lexicon
                .create(EntryData {
                    notes: "a fairly long note to fill pages ".repeat(4),
                    ..EntryData::new(format!("SIGN{i}"), FLAT_HAND_UP)
                })
                .unwrap();
        }
    }
    let mut bytes = std::fs::read(&path).unwrap();
    let page_size = u16::from_be_bytes([bytes[16], bytes[17]]) as usize;
    assert!(bytes.len() > page_size * 10, "the lexicon spans many pages");
    // Scribble over a page in the middle of the file, keeping the header intact.
    let middle = (bytes.len() / page_size / 2) * page_size;
    for byte in &mut bytes[middle..middle + page_size] {
        *byte = 0x5A;
    }
    std::fs::write(&path, &bytes).unwrap();
    let error = Lexicon::open(&path).err().expect("refused");
    assert!(matches!(error, LexiconError::Corrupt { .. }), "{error}");
    assert!(error.to_string().contains("damaged"));
    assert_eq!(std::fs::read(&path).unwrap(), bytes);
}

#[test]
fn foreign_and_newer_databases_are_refused_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let foreign = dir.path().join("other.sqlite");
    {
        let connection = rusqlite::Connection::open(&foreign).unwrap();
        connection
            .execute_batch("CREATE TABLE accounts (name TEXT); INSERT INTO accounts VALUES ('x');")
            .unwrap();
    }
    let before = std::fs::read(&foreign).unwrap();
    assert!(matches!(
        Lexicon::open_or_create(&foreign),
        Err(LexiconError::Foreign { .. })
    ));
    assert_eq!(std::fs::read(&foreign).unwrap(), before);

    let newer = dir.path().join("signs.sqlite");
    drop(new_lexicon(dir.path(), "anna"));
    {
        let connection = rusqlite::Connection::open(&newer).unwrap();
        connection
            .pragma_update(None, "user_version", LATEST_VERSION + 1)
            .unwrap();
    }
    match Lexicon::open(&newer) {
        Err(LexiconError::NewerSchema {
            found, supported, ..
        }) => {
            assert_eq!(found, LATEST_VERSION + 1);
            assert_eq!(supported, LATEST_VERSION);
        }
        other => panic!("expected NewerSchema, got {:?}", other.err()),
    }
}

#[test]
fn a_locked_lexicon_gives_a_clear_error_and_is_not_changed() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("signs.sqlite");
    let entry_id = {
        let mut lexicon = new_lexicon(dir.path(), "anna");
        lexicon
            .create(EntryData::new("HUIS", FLAT_HAND_UP))
            .unwrap()
            .id
    };
    let holder = rusqlite::Connection::open(&path).unwrap();
    holder
        .execute_batch("PRAGMA locking_mode = EXCLUSIVE; BEGIN EXCLUSIVE;")
        .unwrap();
    let error = Lexicon::open(&path).err().expect("refused while locked");
    assert!(matches!(error, LexiconError::Locked { .. }), "{error}");
    assert!(error.to_string().contains("locked"));
    holder.execute_batch("ROLLBACK;").unwrap();
    drop(holder);
    let lexicon = Lexicon::open(&path).unwrap();
    assert_eq!(lexicon.get(&entry_id).unwrap().data.gloss, "HUIS");
}

#[test]
fn a_missing_file_is_not_created_by_open() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("absent.sqlite");
    assert!(matches!(
        Lexicon::open(&path),
        Err(LexiconError::Missing { .. })
    ));
    assert!(!path.exists());
}
