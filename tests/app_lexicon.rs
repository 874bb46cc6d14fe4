//! The editor's lexicon panel, driven through egui_kittest on temporary lexicons made from
//! real signs (the HearAI lexicon corpus, the NGT starter lexicon): what a transcriber does
//! with it — search, open an entry, edit and save it, delete and undo, and what happens when
//! someone else changed the entry first or the lexicon cannot be opened.

use egui::{Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::lexicon::import::Duplicates;
use signloom::lexicon::{EntryId, Lexicon, Page, open_or_install_starter};
use std::path::{Path, PathBuf};
use tempfile::TempDir;

/// A lexicon in a temporary folder holding every sign of the HearAI lexicon corpus.
fn hearai_lexicon() -> (TempDir, PathBuf) {
    let folder = tempfile::tempdir().expect("a temporary folder");
    let path = folder.path().join("hearai.sqlite");
    let mut lexicon = Lexicon::open_or_create(&path).expect("a new lexicon");
    let corpus = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/lexicon-hearai/hearai.sigml"
    ));
    let report = lexicon
        .import_paths(&[corpus], Duplicates::Keep, &mut |_| {})
        .expect("the corpus imports");
    assert!(report.unreadable.is_empty());
    (folder, path)
}

fn editor(lexicon: &Path) -> Harness<'static, EditorApp> {
    let opened = Lexicon::open(lexicon);
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .build_eframe(move |cc| {
            EditorApp::new(&cc.egui_ctx, Session::new(), EditorOptions::default())
                .with_lexicon(opened)
        });
    harness.run();
    harness
}

fn hit_glosses(harness: &Harness<'_, EditorApp>) -> Vec<String> {
    harness
        .state()
        .lexicon_panel()
        .hits()
        .iter()
        .map(|hit| hit.entry.gloss.clone())
        .collect()
}

fn search(harness: &mut Harness<'_, EditorApp>, text: &str) {
    harness.get_by_label("Find").click();
    harness.run();
    harness.get_by_label("Find").type_text(text);
    harness.run();
}

/// The id of the only entry glossed `gloss`.
fn id_of(path: &Path, gloss: &str) -> EntryId {
    let lexicon = Lexicon::open(path).expect("the lexicon");
    let hits: Vec<_> = lexicon
        .list(Page::first(10_000))
        .expect("a listing")
        .hits
        .into_iter()
        .filter(|hit| hit.entry.gloss == gloss)
        .collect();
    assert_eq!(hits.len(), 1, "one entry glossed {gloss}");
    hits[0].entry.id.clone()
}

/// Searches for `gloss` and clicks its (only) result.
fn open_entry(harness: &mut Harness<'_, EditorApp>, gloss: &str) {
    search(harness, gloss);
    harness.get_by_label(gloss).click();
    harness.run();
}

#[test]
fn typing_in_the_search_box_narrows_the_list_best_first() {
    let (_folder, path) = hearai_lexicon();
    let mut harness = editor(&path);
    let before = hit_glosses(&harness);
    assert_eq!(before.len(), signloom::app::panels::lexicon::PAGE_SIZE);
    search(&mut harness, "SymClass8");
    let after = hit_glosses(&harness);
    assert_eq!(
        after.len(),
        3,
        "the corpus has SymClass8 three times: {after:?}"
    );
    assert!(after.iter().all(|gloss| gloss == "SymClass8"));
    // Shown with their HamNoSys glyphs.
    let notation = Lexicon::open(&path)
        .unwrap()
        .get(&id_of_first(&harness))
        .unwrap();
    assert!(
        harness
            .query_all_by_label(&notation.data.hamnosys)
            .next()
            .is_some()
    );
}

fn id_of_first(harness: &Harness<'_, EditorApp>) -> EntryId {
    harness.state().lexicon_panel().hits()[0].entry.id.clone()
}

#[test]
fn clicking_an_entry_loads_its_notation_into_the_editor() {
    let (_folder, path) = hearai_lexicon();
    let stored = Lexicon::open(&path)
        .unwrap()
        .get(&id_of(&path, "NonDomFirst"))
        .unwrap();
    let mut harness = editor(&path);
    open_entry(&mut harness, "NonDomFirst");
    let doc = harness.state().session().current();
    assert_eq!(doc.text(), stored.data.hamnosys);
    assert_eq!(doc.gloss(), "NonDomFirst");
    assert_eq!(
        harness.state().lexicon_panel().editing().map(|e| &e.id),
        Some(&stored.id)
    );
}

#[test]
fn edit_and_ctrl_s_changes_the_stored_entry() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, "NonDomFirst");
    let before = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut harness = editor(&path);
    open_entry(&mut harness, "NonDomFirst");
    harness.get_by_label("hamflathand").click();
    harness.run();
    let edited = harness.state().session().current().text().to_owned();
    assert_ne!(edited, before.data.hamnosys);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    let after = Lexicon::open(&path).unwrap().get(&id).unwrap();
    assert_eq!(after.data.hamnosys, edited);
    assert_eq!(after.version, before.version + 1);
    assert!(!harness.state().session().is_modified());
}

#[test]
fn a_save_over_someone_elses_change_is_refused_and_shown() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, "NonDomFirst");
    let mut harness = editor(&path);
    open_entry(&mut harness, "NonDomFirst");
    // Someone else renames the entry in the meantime.
    let mut other = Lexicon::open(&path).unwrap();
    let version = other.get(&id).unwrap().version;
    let theirs = other.rename(&id, version, "THEIRS").unwrap();
    harness.get_by_label("hamflathand").click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    let stored = Lexicon::open(&path).unwrap().get(&id).unwrap();
    assert_eq!(stored, theirs, "their change is kept, not overwritten");
    let problems = harness.state().lexicon_panel().problems();
    assert_eq!(problems.len(), 1);
    assert_eq!(
        problems[0]
            .other_version
            .as_deref()
            .map(|e| e.data.gloss.as_str()),
        Some("THEIRS")
    );
    assert!(harness.query_by_label("their version: THEIRS").is_some());
}

#[test]
fn delete_then_undo_brings_the_entry_back() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, "NonDomFirst");
    let before = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut harness = editor(&path);
    open_entry(&mut harness, "NonDomFirst");
    harness.get_by_label("Delete").click();
    harness.run();
    assert!(Lexicon::open(&path).unwrap().find(&id).unwrap().is_none());
    assert!(hit_glosses(&harness).is_empty());
    harness.get_by_label("Undo delete of NonDomFirst").click();
    harness.run();
    let restored = Lexicon::open(&path).unwrap().get(&id).unwrap();
    assert_eq!(restored.data, before.data);
    assert_eq!(hit_glosses(&harness), vec!["NonDomFirst".to_owned()]);
}

#[test]
fn duplicate_and_rename_make_and_name_entries() {
    let (_folder, path) = hearai_lexicon();
    let mut harness = editor(&path);
    open_entry(&mut harness, "NonDomFirst");
    harness.get_by_label("Duplicate").click();
    harness.run();
    let copy = id_of(&path, "NonDomFirst copy");
    assert_eq!(
        harness.state().lexicon_panel().editing().map(|e| &e.id),
        Some(&copy)
    );
    harness.get_by_label("Gloss of selected").click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    harness
        .get_by_label("Gloss of selected")
        .type_text("COPY_RENAMED");
    harness.run();
    harness.get_by_label("Rename").click();
    harness.run();
    assert_eq!(id_of(&path, "COPY_RENAMED"), copy);
}

#[test]
fn gestural_starter_entries_open_read_only() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("lexicon.sqlite");
    let first_run = open_or_install_starter(&path).expect("the starter lexicon installs");
    assert!(first_run.imported.is_some());
    drop(first_run);
    let id = id_of(&path, "AMSTERDAM");
    let before = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut harness = editor(&path);
    open_entry(&mut harness, "AMSTERDAM");
    assert!(harness.state().lexicon_panel().editing_is_read_only());
    // No "the sign is empty" error for a sign that has no HamNoSys to begin with.
    assert!(
        harness
            .query_by_label_contains("1 gestural sign kept as written")
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("the sign is empty")
            .is_none()
    );
    assert!(
        harness
            .query_by_label_contains("Gestural SiGML has no HamNoSys to check")
            .is_some()
    );
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    assert_eq!(Lexicon::open(&path).unwrap().get(&id).unwrap(), before);
}

#[test]
fn a_lexicon_that_cannot_be_opened_is_a_problem_and_the_editor_still_works() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("broken.sqlite");
    std::fs::write(&path, "this is not a database").unwrap();
    let mut harness = editor(&path);
    let problems = harness.state().lexicon_panel().problems();
    assert_eq!(problems.len(), 1);
    assert!(problems[0].message.contains("not a lexicon database"));
    assert!(
        harness
            .query_by_label(&problems[0].message.clone())
            .is_some()
    );
    harness.get_by_label("hamflathand").click();
    harness.run();
    assert_eq!(harness.state().session().current().len(), 1);
}

#[test]
fn restoring_a_revision_from_the_history_puts_the_old_notation_back() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, "NonDomFirst");
    let original = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut harness = editor(&path);
    open_entry(&mut harness, "NonDomFirst");
    harness.get_by_label("hamflathand").click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    assert_ne!(
        Lexicon::open(&path)
            .unwrap()
            .get(&id)
            .unwrap()
            .data
            .hamnosys,
        original.data.hamnosys
    );
    harness.get_by_label("History").click();
    harness.run();
    // The import cannot be restored (nothing before it); the edit can.
    harness.get_by_label("Restore").click();
    harness.run();
    let restored = Lexicon::open(&path).unwrap().get(&id).unwrap();
    assert_eq!(restored.data.hamnosys, original.data.hamnosys);
    assert_eq!(
        harness.state().session().current().text(),
        original.data.hamnosys
    );
}
