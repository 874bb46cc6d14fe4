//! The lexicon panel's multi-selection, export and import, driven through egui_kittest on
//! temporary lexicons of real signs (the HearAI lexicon corpus, the NGT starter lexicon):
//! Ctrl+click and Shift+click select several entries, the selection and a search result are
//! exported as one SiGML document or one file per sign, a file imports in the background with a
//! progress bar, and the starter's gestural signs say why they are read-only.

use egui::Modifiers;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use signloom::app::lexicon_transfer::ExportForm;
use signloom::app::panels::lexicon::LexiconAction;
use signloom::app::panels::lexicon_tools::ExportScope;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::lexicon::import::Duplicates;
use signloom::lexicon::{EntryId, Lexicon, Page, open_or_install_starter};
use std::path::{Path, PathBuf};
use tempfile::TempDir;

fn corpus() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/lexicon-hearai/hearai.sigml"
    ))
}

fn hearai_lexicon() -> (TempDir, PathBuf) {
    let folder = tempfile::tempdir().expect("a temporary folder");
    let path = folder.path().join("hearai.sqlite");
    let mut lexicon = Lexicon::open_or_create(&path).expect("a new lexicon");
    lexicon
        .import_paths(&[corpus()], Duplicates::Keep, &mut |_| {})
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

fn search(harness: &mut Harness<'_, EditorApp>, text: &str) {
    harness.get_by_label("Find").click();
    harness.run();
    harness.get_by_label("Find").type_text(text);
    harness.run();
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

/// The glosses listed in the results, in order.
fn listed(harness: &Harness<'_, EditorApp>) -> Vec<(EntryId, String)> {
    harness
        .state()
        .lexicon_panel()
        .hits()
        .iter()
        .map(|hit| (hit.entry.id.clone(), hit.entry.gloss.clone()))
        .collect()
}

/// A lexicon holding the NGT starter lexicon (66 signs, every gloss once).
fn starter_lexicon() -> (TempDir, PathBuf) {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("lexicon.sqlite");
    drop(open_or_install_starter(&path).expect("the starter lexicon installs"));
    (folder, path)
}

#[test]
fn ctrl_and_shift_clicks_select_several_entries_in_order() {
    let (_folder, path) = starter_lexicon();
    let mut harness = editor(&path);
    let shown = listed(&harness);
    assert!(shown.len() >= 3, "{shown:?}");
    // The first rows: those the list shows without scrolling.
    let (first, second, third) = (&shown[0], &shown[1], &shown[2]);
    harness.get_by_label(&third.1).click();
    harness.run();
    harness
        .get_by_label(&first.1)
        .click_modifiers(Modifiers::COMMAND);
    harness.run();
    assert_eq!(
        harness.state().lexicon_panel().selected(),
        &[third.0.clone(), first.0.clone()]
    );
    assert!(harness.query_by_label("2 selected").is_some());
    // Ctrl+click again takes it out.
    harness
        .get_by_label(&first.1)
        .click_modifiers(Modifiers::COMMAND);
    harness.run();
    assert_eq!(
        harness.state().lexicon_panel().selected(),
        std::slice::from_ref(&third.0)
    );
    // Shift+click adds the whole range between the anchor and the clicked entry, in list
    // order after what was selected.
    harness.get_by_label(&third.1).click();
    harness.run();
    harness
        .get_by_label(&first.1)
        .click_modifiers(Modifiers::SHIFT);
    harness.run();
    assert_eq!(
        harness.state().lexicon_panel().selected(),
        &[third.0.clone(), first.0.clone(), second.0.clone()]
    );
    assert!(harness.query_by_label("3 selected").is_some());
}

#[test]
fn the_selection_and_a_search_result_export_as_sigml() {
    let (folder, path) = hearai_lexicon();
    let mut harness = editor(&path);
    search(&mut harness, "NonDomFirst");
    harness.get_by_label("NonDomFirst").click();
    harness.run();
    let document = folder.path().join("selection.sigml");
    let reported = harness.state_mut().lexicon_panel_mut().export(
        ExportScope::Selected,
        &ExportForm::Document(document.clone()),
    );
    assert!(matches!(
        reported,
        LexiconAction::Report {
            is_error: false,
            ..
        }
    ));
    let written = std::fs::read_to_string(&document).unwrap();
    let read = signloom::sigml::read(&written).unwrap();
    let glosses: Vec<String> = read
        .signs()
        .map(|sign| match &sign.body {
            signloom::sigml::SignBody::Hns(hns) => hns.gloss.clone(),
            _ => String::new(),
        })
        .collect();
    assert_eq!(glosses, ["NonDomFirst"]);
    let stored = Lexicon::open(&path)
        .unwrap()
        .get(&id_of(&path, "NonDomFirst"))
        .unwrap();
    assert_eq!(
        read.signs()
            .next()
            .map(|sign| match &sign.body {
                signloom::sigml::SignBody::Hns(hns) => hns.text(),
                _ => String::new(),
            })
            .unwrap(),
        stored.data.hamnosys
    );

    // The search result "SymClass" (every gloss containing it), one file per sign.
    harness.get_by_label("Find").click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, egui::Key::A);
    harness.get_by_label("Find").type_text("SymClass");
    harness.run();
    let expected = Lexicon::open(&path)
        .unwrap()
        .list(Page::first(10_000))
        .unwrap()
        .hits
        .iter()
        .filter(|hit| hit.entry.gloss.to_lowercase().contains("symclass"))
        .count();
    let files = folder.path().join("one-per-sign");
    harness.state_mut().lexicon_panel_mut().export(
        ExportScope::SearchResult,
        &ExportForm::FilePerSign(files.clone()),
    );
    let written = std::fs::read_dir(&files).unwrap().count();
    assert!(expected > 1);
    assert_eq!(written, expected);
}

#[test]
fn an_import_runs_in_the_background_with_a_bar_and_reports_what_came_in() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("empty.sqlite");
    drop(Lexicon::open_or_create(&path).unwrap());
    let mut harness = editor(&path);
    harness
        .state_mut()
        .lexicon_panel_mut()
        .start_import(vec![corpus()]);
    harness.step();
    assert!(harness.state().lexicon_panel().is_importing());
    let mut saw_bar = false;
    for _ in 0..2_000 {
        saw_bar |= harness
            .query_all_by_label_contains("importing:")
            .next()
            .is_some();
        if !harness.state().lexicon_panel().is_importing() {
            break;
        }
        harness.step();
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(saw_bar, "a progress bar while importing");
    assert!(!harness.state().lexicon_panel().is_importing());
    harness.run();
    assert_eq!(Lexicon::open(&path).unwrap().count().unwrap(), 324);
    assert!(
        harness
            .query_all_by_label_contains("imported 324 signs (72 with errors, kept as drafts)")
            .next()
            .is_some()
    );
    assert_eq!(
        listed(&harness).len(),
        signloom::app::panels::lexicon::PAGE_SIZE,
        "the list shows the new entries"
    );
}

#[test]
fn a_gestural_starter_sign_says_why_it_is_read_only_and_can_be_duplicated() {
    let (_folder, path) = starter_lexicon();
    let mut harness = editor(&path);
    search(&mut harness, "AMSTERDAM");
    harness.get_by_label("AMSTERDAM").click();
    harness.run();
    assert!(
        harness
            .query_all_by_label_contains("gestural SiGML: no HamNoSys to edit")
            .next()
            .is_some()
    );
    harness.get_by_label("Duplicate").click();
    harness.run();
    let copy = Lexicon::open(&path)
        .unwrap()
        .get(&id_of(&path, "AMSTERDAM copy"))
        .unwrap();
    let original = Lexicon::open(&path)
        .unwrap()
        .get(&id_of(&path, "AMSTERDAM"))
        .unwrap();
    assert_eq!(copy.data.unit_xml, original.data.unit_xml);
    assert!(copy.data.unit_xml.is_some());
}

#[test]
fn play_selection_performs_the_selected_signs_as_one_sequence_in_order() {
    let (_folder, path) = starter_lexicon();
    let mut harness = editor(&path);
    search(&mut harness, "AMSTERDAM");
    harness.get_by_label("AMSTERDAM").click();
    harness.run();
    harness.get_by_label("Find").click();
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, egui::Key::A);
    harness.get_by_label("Find").type_text("HUIS");
    harness.run();
    let second = listed(&harness)[0].1.clone();
    harness
        .get_by_label(&second)
        .click_modifiers(Modifiers::COMMAND);
    harness.run();
    assert_eq!(harness.state().lexicon_panel().selected().len(), 2);
    harness.get_by_label("Play selection").click();
    // The preview plays on (it keeps repainting): a few frames, not `run`.
    harness.run_steps(3);
    let preview = harness.state().preview();
    match preview.source() {
        signloom::app::preview::PreviewSource::Sequence(signs) => {
            let glosses: Vec<&str> = signs.iter().map(|(gloss, _)| gloss.as_str()).collect();
            assert_eq!(glosses, ["AMSTERDAM", second.as_str()]);
        }
        other => panic!("the preview plays {other:?}"),
    }
    assert!(preview.transport().is_playing());
    let timings: Vec<&str> = preview
        .performance()
        .animation()
        .signs
        .iter()
        .map(|sign| sign.gloss.as_str())
        .collect();
    assert_eq!(timings, ["AMSTERDAM", second.as_str()]);
}
