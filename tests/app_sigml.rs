//! Interaction tests of the SiGML side of the editor: the tree view and its selection shared
//! with the notation field, the gestural form, opening files dropped on the window. The sign is
//! real: "autobus" from the HearAI Polish corpus (tests/corpora/hearai).

use egui::Key;
use egui::accesskit::{Role, Toggled};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::notation::names;
use std::path::{Path, PathBuf};

/// The notation of `gloss` in the HearAI example file (`ID START END N GLOSS HAMNOSYS`).
fn hearai(gloss: &str) -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/hearai/hamnosys_example.txt"
    );
    std::fs::read_to_string(path)
        .expect("the HearAI corpus")
        .lines()
        .map(|line| line.split_whitespace().collect::<Vec<_>>())
        .find(|fields| fields.get(4) == Some(&gloss))
        .and_then(|fields| fields.get(5).map(|s| s.to_string()))
        .unwrap_or_else(|| panic!("{gloss} is in the corpus"))
}

fn editor(session: Session) -> Harness<'static, EditorApp> {
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .build_eframe(move |cc| EditorApp::new(&cc.egui_ctx, session, EditorOptions::default()));
    harness.run();
    harness
}

fn autobus() -> Harness<'static, EditorApp> {
    editor(Session::from_text(
        &format!("autobus\t{}\n", hearai("autobus")),
        None,
    ))
}

/// True if the tree line for `<name/>` is shown highlighted.
fn tree_highlighted(harness: &Harness<'_, EditorApp>, name: &str) -> bool {
    let label = format!("<{name}/>");
    assert!(
        harness.query_by_label(&label).is_some(),
        "{label} is in the tree"
    );
    harness
        .query_by(move |node| {
            node.role() == Role::Button
                && node.label().as_deref() == Some(label.as_str())
                && node.toggled() == Some(Toggled::True)
        })
        .is_some()
}

#[test]
fn the_tree_shows_the_signs_hns_sigml_with_one_element_per_symbol() {
    let harness = autobus();
    let symbols = names::to_names(&hearai("autobus"));
    assert!(
        harness
            .query_by_label_contains("<hns_sign gloss=\"autobus\">")
            .is_some()
    );
    for name in symbols.split(',') {
        assert!(
            harness.query_by_label(&format!("<{name}/>")).is_some(),
            "<{name}/> is in the tree"
        );
    }
}

#[test]
fn tree_selection_follows_the_cursor() {
    let mut harness = autobus();
    harness.get_by_label("Notation").click();
    harness.run();
    harness.key_press(Key::Home);
    harness.run();
    assert!(tree_highlighted(&harness, "hamfist"));
    for _ in 0..4 {
        harness.key_press(Key::ArrowRight);
    }
    harness.run();
    // The caret is after symbol 4 (hampalml): that symbol is the one explained and highlighted.
    assert!(tree_highlighted(&harness, "hampalml"));
    assert!(!tree_highlighted(&harness, "hamfist"));
}

#[test]
fn clicking_a_tree_element_selects_its_symbol() {
    let mut harness = autobus();
    harness.get_by_label("<hamstomach/>").click();
    harness.run();
    let selection = harness.state().session().current().selection();
    assert_eq!(selection.symbols(), 4..5);
    assert!(
        harness
            .query_by_label_contains("Location: stomach")
            .is_some()
    );
}

#[test]
fn the_gestural_form_shows_its_attributes_and_follows_edits() {
    let mut harness = autobus();
    // Fold the HNS tree away so the whole gestural tree is in view.
    harness.get_by_label("HNS-SiGML").click();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("handshape=\"fist\"")
            .is_some()
    );
    assert!(harness.query_by_label_contains("extfidir=\"o\"").is_some());
    // Replace the palm orientation (symbol 4): select it from the structure list, then click
    // the new one in the palette.
    harness.get_by_label("Sign, symbol by symbol").click();
    harness.run();
    harness.get_by_label("4").click();
    harness.run();
    harness.get_by_label("hampalmu").click();
    harness.run();
    assert!(harness.query_by_label_contains("palmor=\"u\"").is_some());
    assert!(harness.query_by_label_contains("palmor=\"l\"").is_none());
}

#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn a_sigml_file_dropped_on_the_window_opens() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("autobus.sigml");
    let mut session = Session::from_text(&format!("autobus\t{}\n", hearai("autobus")), None);
    session.save_as(&path).unwrap();
    let mut harness = editor(Session::new());
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(path.clone())));
    harness.run();
    let opened = harness.state().session();
    assert_eq!(opened.file(), Some(path.as_path()));
    assert_eq!(opened.current().gloss(), "autobus");
    assert_eq!(opened.current().text(), hearai("autobus"));
}

#[test]
fn a_broken_file_dropped_on_the_window_is_reported_and_nothing_is_lost() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.sigml");
    std::fs::write(&path, "<sigml><hns_sign gloss=\"x\">").unwrap();
    let mut harness = autobus();
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(path)));
    harness.run();
    assert!(harness.query_by_label_contains("broken.sigml").is_some());
    assert_eq!(harness.state().session().current().gloss(), "autobus");
}
