//! Autosave and crash recovery of the lexicon entry being edited, driven through egui_kittest
//! on temporary lexicons of real signs (the HearAI lexicon corpus): a pause in typing or a
//! lost window focus writes the slot, a save or a clean quit empties it, the next start offers
//! what a crash left (recover or discard), and an editor killed with SIGKILL while an edit is
//! unsaved loses nothing that was autosaved.
//!
//! kittest advances egui's clock by a quarter of a second per step, so the two-second idle
//! wait is a number of steps, not a sleep.

use egui::{Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use signloom::app::autosave::AUTOSAVE_IDLE_SECONDS;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::lexicon::import::Duplicates;
use signloom::lexicon::{Autosaved, EntryId, Lexicon, Page};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use tempfile::TempDir;

/// egui seconds per kittest step (HarnessBuilder's default `step_dt`).
const STEP_SECONDS: f64 = 0.25;
/// Steps that cover the idle wait with a step to spare.
const IDLE_STEPS: usize = (AUTOSAVE_IDLE_SECONDS / STEP_SECONDS) as usize + 2;
/// Names the lexicon the child editor of the SIGKILL test works on.
const CHILD_ENV: &str = "AUTOSAVE_CHILD_DB";
const GLOSS: &str = "NonDomFirst";

fn hearai_lexicon() -> (TempDir, PathBuf) {
    let folder = tempfile::tempdir().expect("a temporary folder");
    let path = folder.path().join("hearai.sqlite");
    let mut lexicon = Lexicon::open_or_create(&path).expect("a new lexicon");
    let corpus = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/lexicon-hearai/hearai.sigml"
    ));
    lexicon
        .import_paths(&[corpus], Duplicates::Keep, &mut |_| {})
        .expect("the corpus imports");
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

fn id_of(path: &Path, gloss: &str) -> EntryId {
    let lexicon = Lexicon::open(path).unwrap();
    let hits: Vec<_> = lexicon
        .list(Page::first(10_000))
        .unwrap()
        .hits
        .into_iter()
        .filter(|hit| hit.entry.gloss == gloss)
        .collect();
    assert_eq!(hits.len(), 1, "one entry glossed {gloss}");
    hits[0].entry.id.clone()
}

/// Searches for the entry and clicks it, then adds a flat hand at the caret (unsaved).
fn open_and_edit(harness: &mut Harness<'_, EditorApp>) -> String {
    harness.get_by_label("Find").click();
    harness.run();
    harness.get_by_label("Find").type_text(GLOSS);
    harness.run();
    harness.get_by_label(GLOSS).click();
    harness.run();
    harness.get_by_label("hamflathand").click();
    harness.run();
    assert!(harness.state().session().is_modified());
    harness.state().session().current().text().to_owned()
}

fn slots(path: &Path) -> Vec<Autosaved> {
    Lexicon::open(path).unwrap().recoverable().unwrap()
}

#[test]
fn a_pause_in_typing_autosaves_the_entry_and_saving_clears_it() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, GLOSS);
    let version = Lexicon::open(&path).unwrap().get(&id).unwrap().version;
    let mut harness = editor(&path);
    let edited = open_and_edit(&mut harness);
    harness.state_mut().flush_autosave();
    assert!(slots(&path).is_empty(), "nothing is written while typing");
    harness.run_steps(IDLE_STEPS);
    harness.state_mut().flush_autosave();
    let found = slots(&path);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].id, id);
    assert_eq!(found[0].base_version, Some(version));
    assert_eq!(found[0].data.hamnosys, edited);
    assert_eq!(found[0].data.gloss, GLOSS);
    // Saving empties the slot.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    harness.state_mut().flush_autosave();
    assert!(slots(&path).is_empty());
    assert_eq!(
        Lexicon::open(&path)
            .unwrap()
            .get(&id)
            .unwrap()
            .data
            .hamnosys,
        edited
    );
}

#[test]
fn losing_the_window_focus_autosaves_at_once() {
    let (_folder, path) = hearai_lexicon();
    let mut harness = editor(&path);
    let edited = open_and_edit(&mut harness);
    harness.event(egui::Event::WindowFocused(false));
    harness.run();
    harness.state_mut().flush_autosave();
    let found = slots(&path);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].data.hamnosys, edited);
}

#[test]
fn quitting_and_discarding_the_edit_empties_the_slot() {
    let (_folder, path) = hearai_lexicon();
    let mut harness = editor(&path);
    open_and_edit(&mut harness);
    harness.run_steps(IDLE_STEPS);
    harness.state_mut().flush_autosave();
    assert_eq!(slots(&path).len(), 1);
    harness
        .input_mut()
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .events
        .push(egui::ViewportEvent::Close);
    harness.run();
    harness.get_by_label("Discard").click();
    harness.run();
    harness.state_mut().flush_autosave();
    assert!(
        slots(&path).is_empty(),
        "a clean quit leaves nothing to recover"
    );
}

/// Writes an unsaved edit into the slot as a crashed editor would have, and returns its text.
fn leave_an_unsaved_edit(path: &Path) -> (EntryId, String) {
    let mut lexicon = Lexicon::open(path).unwrap();
    let id = id_of(path, GLOSS);
    let stored = lexicon.get(&id).unwrap();
    let mut data = stored.data.clone();
    data.hamnosys.push('\u{E001}');
    lexicon.autosave(&id, Some(stored.version), &data).unwrap();
    (id, data.hamnosys)
}

#[test]
fn the_next_start_offers_the_unsaved_edit_and_recovers_it_unsaved() {
    let (_folder, path) = hearai_lexicon();
    let (id, recovered) = leave_an_unsaved_edit(&path);
    let stored = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut harness = editor(&path);
    assert_eq!(harness.state().pending_recoveries().len(), 1);
    assert!(harness.query_by_label("Recover unsaved work?").is_some());
    // Both versions are shown, in the HamNoSys font.
    assert!(harness.query_all_by_label(&recovered).next().is_some());
    assert!(
        harness
            .query_all_by_label(&stored.data.hamnosys)
            .next()
            .is_some()
    );
    harness.get_by_label("Recover").click();
    harness.run();
    let state = harness.state();
    assert!(state.pending_recoveries().is_empty());
    assert_eq!(state.session().current().text(), recovered);
    assert!(state.session().is_modified(), "recovered, not saved");
    assert_eq!(state.lexicon_panel().editing().map(|e| &e.id), Some(&id));
    assert_eq!(Lexicon::open(&path).unwrap().get(&id).unwrap(), stored);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    harness.state_mut().flush_autosave();
    assert_eq!(
        Lexicon::open(&path)
            .unwrap()
            .get(&id)
            .unwrap()
            .data
            .hamnosys,
        recovered
    );
    assert!(slots(&path).is_empty());
}

#[test]
fn discarding_the_offer_empties_the_slot() {
    let (_folder, path) = hearai_lexicon();
    let (id, _) = leave_an_unsaved_edit(&path);
    let stored = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut harness = editor(&path);
    harness.get_by_label("Discard").click();
    harness.run();
    assert!(slots(&path).is_empty());
    assert!(!harness.state().session().is_modified());
    assert_eq!(Lexicon::open(&path).unwrap().get(&id).unwrap(), stored);
}

#[test]
fn a_recovered_edit_of_an_entry_changed_since_is_not_saved_over_it() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, GLOSS);
    let mut lexicon = Lexicon::open(&path).unwrap();
    let read = lexicon.get(&id).unwrap();
    // Someone renames the entry after our editor read it; our editor then autosaves its edit
    // (based on the version it read) and crashes.
    let theirs = lexicon.rename(&id, read.version, "THEIRS").unwrap();
    let mut data = read.data.clone();
    data.hamnosys.push('\u{E001}');
    lexicon.autosave(&id, Some(read.version), &data).unwrap();
    drop(lexicon);
    let mut harness = editor(&path);
    assert!(
        harness
            .query_all_by_label_contains("changed since")
            .next()
            .is_some()
    );
    harness.get_by_label("Recover").click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::S);
    harness.run();
    assert_eq!(Lexicon::open(&path).unwrap().get(&id).unwrap(), theirs);
    assert!(harness.query_by_label("their version: THEIRS").is_some());
}

/// The child of the SIGKILL test: an editor that edits an entry, waits for the autosave, says
/// so, and keeps running until it is killed.
#[test]
fn child_editor() {
    let Ok(path) = std::env::var(CHILD_ENV) else {
        return; // run as an ordinary test: nothing to do
    };
    let mut harness = editor(Path::new(&path));
    let edited = open_and_edit(&mut harness);
    harness.run_steps(IDLE_STEPS);
    harness.state_mut().flush_autosave();
    let mut stdout = std::io::stdout();
    writeln!(stdout, "AUTOSAVED {edited}").unwrap();
    stdout.flush().unwrap();
    loop {
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
}

#[test]
fn an_editor_killed_with_sigkill_leaves_its_unsaved_edit_to_recover() {
    let (_folder, path) = hearai_lexicon();
    let id = id_of(&path, GLOSS);
    let stored = Lexicon::open(&path).unwrap().get(&id).unwrap();
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "child_editor", "--nocapture", "--test-threads=1"])
        .env(CHILD_ENV, &path)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let edited = lines
        .map_while(Result::ok)
        // libtest writes "test child_editor ... " before the test runs, on the same line.
        .find_map(|line| {
            line.split_once("AUTOSAVED ")
                .map(|(_, text)| text.to_owned())
        })
        .expect("the child autosaves its edit");
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    assert_eq!(edited, format!("{}\u{E001}", stored.data.hamnosys));

    let mut harness = editor(&path);
    assert_eq!(harness.state().pending_recoveries().len(), 1);
    harness.get_by_label("Recover").click();
    harness.run();
    assert_eq!(harness.state().session().current().text(), edited);
    assert!(harness.state().session().is_modified());
    assert_eq!(Lexicon::open(&path).unwrap().get(&id).unwrap(), stored);
}
