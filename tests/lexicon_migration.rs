//! A lexicon written by the previous schema (version 1, `tests/corpora/lexicon-v1`) opens in
//! this build: migration 2 rebuilds the tag and symbol postings in gloss order, and every
//! entry, tag and notation filter result is what it was before.

use signloom::lexicon::{LATEST_VERSION, Lexicon, MatchKind, NotationCriterion, Page, Query, Role};
use std::collections::BTreeSet;
use std::path::PathBuf;

const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/corpora/lexicon-v1/lexicon-v1.sqlite"
);

/// A copy of the version-1 lexicon in a temporary folder (the fixture is never written).
fn version_1_copy() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("old.sqlite");
    std::fs::copy(FIXTURE, &path).unwrap();
    (dir, path)
}

/// What the version-1 file holds, read with plain SQL before anything migrates it: every
/// entry's (id, gloss, notation, tags JSON), the ids tagged `family`, and the ids whose
/// postings hold each of two symbols.
struct Before {
    entries: BTreeSet<(String, String, String, String)>,
    family: BTreeSet<String>,
    flat_hand: BTreeSet<String>,
    fist_at_head: BTreeSet<String>,
}

fn read_before(path: &PathBuf) -> Before {
    let connection = rusqlite::Connection::open(path).unwrap();
    let version: i64 = connection
        .query_row("PRAGMA user_version", [], |row| row.get(0))
        .unwrap();
    assert_eq!(version, 1, "the fixture is a version-1 lexicon");
    let set = |sql: &str| -> BTreeSet<String> {
        let mut statement = connection.prepare(sql).unwrap();
        statement
            .query_map([], |row| row.get(0))
            .unwrap()
            .map(Result::unwrap)
            .collect()
    };
    let mut statement = connection
        .prepare("SELECT id, gloss, hamnosys, tags FROM entry")
        .unwrap();
    let entries = statement
        .query_map([], |row| {
            Ok((row.get(0)?, row.get(1)?, row.get(2)?, row.get(3)?))
        })
        .unwrap()
        .map(Result::unwrap)
        .collect();
    Before {
        entries,
        family: set(
            "SELECT e.id FROM entry_tag t JOIN entry e ON e.num = t.entry WHERE t.tag_fold = 'family'",
        ),
        flat_hand: set(
            "SELECT e.id FROM entry_symbol s JOIN entry e ON e.num = s.entry WHERE s.symbol = 57345",
        ),
        fist_at_head: set(
            "SELECT e.id FROM entry e WHERE e.num IN (SELECT entry FROM entry_symbol WHERE symbol = 57344) \
             AND e.num IN (SELECT entry FROM entry_symbol WHERE symbol = 57408)",
        ),
    }
}

fn ids(lexicon: &Lexicon, query: &Query) -> BTreeSet<String> {
    lexicon
        .search(query, Page::first(100_000))
        .unwrap()
        .hits
        .into_iter()
        .map(|hit| hit.entry.id.to_string())
        .collect()
}

#[test]
fn a_version_1_lexicon_migrates_and_keeps_every_entry_and_result() {
    let (_dir, path) = version_1_copy();
    let before = read_before(&path);
    assert_eq!(before.entries.len(), 330);
    assert_eq!(before.family.len(), 3);
    assert!(!before.flat_hand.is_empty() && !before.fist_at_head.is_empty());

    let lexicon = Lexicon::open(&path).expect("a version-1 lexicon opens");
    lexicon.integrity_check().unwrap();
    let version: i64 = rusqlite::Connection::open(&path)
        .unwrap()
        .query_row("PRAGMA user_version", [], |row| row.get(0))
        .unwrap();
    assert_eq!(version, LATEST_VERSION);
    assert_eq!(LATEST_VERSION, 2);

    let listed = lexicon.list(Page::first(100_000)).unwrap();
    assert_eq!(listed.hits.len(), before.entries.len());
    let after: BTreeSet<(String, String, String, String)> = listed
        .hits
        .iter()
        .map(|hit| {
            let entry = lexicon.get(&hit.entry.id).unwrap();
            (
                entry.id.to_string(),
                entry.data.gloss,
                entry.data.hamnosys,
                serde_json::to_string(&entry.data.tags).unwrap(),
            )
        })
        .collect();
    assert_eq!(after, before.entries);

    let family = lexicon
        .search(&Query::text("family"), Page::first(100))
        .unwrap();
    assert!(family.hits.iter().all(|hit| hit.matched == MatchKind::Tag));
    assert_eq!(ids(&lexicon, &Query::text("FAMILY")), before.family);
    let flat = Query {
        filters: vec![NotationCriterion::uses_named(Role::Handshape, "hamflathand").unwrap()],
        ..Query::default()
    };
    assert_eq!(ids(&lexicon, &flat), before.flat_hand);
    let fist_at_head = Query::parse("handshape:hamfist location:hamhead").unwrap();
    assert_eq!(ids(&lexicon, &fist_at_head), before.fist_at_head);
}

#[test]
fn after_migration_edits_keep_the_postings_in_step() {
    let (_dir, path) = version_1_copy();
    let before = read_before(&path);
    let mut lexicon = Lexicon::open(&path).unwrap();
    // Rename a tagged entry so it sorts first: the tag tier must follow the new gloss.
    let tagged: signloom::lexicon::EntryId = before.family.iter().next().unwrap().parse().unwrap();
    let version = lexicon.get(&tagged).unwrap().version;
    lexicon.rename(&tagged, version, "AAA_FIRST").unwrap();
    let family = lexicon
        .search(&Query::text("family"), Page::first(100))
        .unwrap();
    assert_eq!(family.hits.len(), 3);
    assert_eq!(family.hits[0].entry.id, tagged);
    assert_eq!(family.hits[0].entry.gloss, "AAA_FIRST");
    // Deleting an entry takes its postings with it.
    let version = lexicon.get(&tagged).unwrap().version;
    lexicon.delete(&tagged, version).unwrap();
    assert_eq!(ids(&lexicon, &Query::text("family")).len(), 2);
    lexicon.integrity_check().unwrap();
}
