//! Interaction tests of the editor window, driven through egui_kittest without rendering:
//! what a transcriber does with the palette, the notation field, the problems list and undo.

use egui::{Event, Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::notation::{Severity, names};

fn editor(session: Session) -> Harness<'static, EditorApp> {
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .build_eframe(move |cc| EditorApp::new(&cc.egui_ctx, session, EditorOptions::default()));
    harness.run();
    harness
}

fn notation(harness: &Harness<'_, EditorApp>) -> String {
    names::to_names(harness.state().session().current().text())
}

/// The row of the problems list that shows `message` (a clickable row, unlike the same message
/// in the symbol explanation).
fn problem_row<'h>(
    harness: &'h Harness<'_, EditorApp>,
    message: &'h str,
) -> Option<egui_kittest::Node<'h>> {
    harness.query_by(move |node| {
        node.role() == egui::accesskit::Role::Button
            && node.label().is_some_and(|label| label.contains(message))
    })
}

fn click(harness: &mut Harness<'_, EditorApp>, label: &str) {
    harness.get_by_label(label).click();
    harness.run();
}

#[test]
fn palette_clicks_insert_glyphs_at_the_caret() {
    let mut harness = editor(Session::new());
    click(&mut harness, "hamflathand");
    click(&mut harness, "hamextfingeru");
    click(&mut harness, "hampalml");
    assert_eq!(notation(&harness), "hamflathand,hamextfingeru,hampalml");
    // The field shows the same sign to assistive technology (and to the user).
    assert_eq!(
        harness.get_by_label("Notation").value().as_deref(),
        Some("hamflathand,hamextfingeru,hampalml")
    );
    // Move the caret back one symbol and insert there.
    harness.key_press(Key::ArrowLeft);
    harness.run();
    click(&mut harness, "hamthumboutmod");
    assert_eq!(
        notation(&harness),
        "hamflathand,hamextfingeru,hamthumboutmod,hampalml"
    );
}

#[test]
fn an_empty_sign_gets_a_hint_not_an_error_until_a_symbol_is_wrong() {
    let mut harness = editor(Session::new());
    assert!(harness.query_by_label_contains("· empty").is_some());
    assert!(
        harness
            .query_by_label_contains("The sign is empty: click a symbol in the palette")
            .is_some()
    );
    assert!(harness.query_by_label_contains("1 error").is_none());
    // One symbol that cannot stand alone: now the parser's error is the transcriber's.
    click(&mut harness, "hampalml");
    let doc = harness.state().session().current();
    let errors = doc.analysis().count(Severity::Error);
    assert_eq!((doc.len(), errors > 0), (1, true));
    let status = format!("1 symbol · {errors} error");
    assert!(
        harness.query_by_label_contains(&status).is_some(),
        "{status}"
    );
    assert!(
        harness
            .query_by_label_contains("The sign is empty: click")
            .is_none()
    );
}

#[test]
fn a_diagnostic_appears_at_its_symbol_and_clears_when_fixed() {
    let mut harness = editor(Session::new());
    click(&mut harness, "hamflathand");
    harness.event(Event::Text("x".into()));
    // "x" starts a symbol name; Escape gives it up, then a non-name character goes in as is.
    harness.key_press(Key::Escape);
    harness.event(Event::Paste("#".into()));
    harness.run();
    let doc = harness.state().session().current();
    let problem = doc
        .analysis()
        .diagnostics_at(1)
        .find(|d| d.severity == Severity::Error)
        .expect("an error at the pasted character")
        .clone();
    assert!(
        problem_row(&harness, &problem.message).is_some(),
        "the problems list shows '{}'",
        problem.message
    );
    harness.key_press(Key::Backspace);
    harness.run();
    let doc = harness.state().session().current();
    assert!(doc.analysis().diagnostics_at(1).next().is_none());
    assert!(problem_row(&harness, &problem.message).is_none());
}

#[test]
fn undo_and_redo_every_edit_from_the_keyboard() {
    let mut harness = editor(Session::new());
    click(&mut harness, "hamfist");
    click(&mut harness, "hamextfingerr");
    harness.key_press(Key::Backspace);
    harness.run();
    assert_eq!(notation(&harness), "hamfist");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(notation(&harness), "hamfist,hamextfingerr");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(notation(&harness), "hamfist");
    harness.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    harness.run();
    assert_eq!(notation(&harness), "hamfist,hamextfingerr");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    harness.run();
    assert_eq!(notation(&harness), "hamfist");
}

#[test]
fn typing_a_name_offers_completions_and_enter_inserts_the_first() {
    let mut harness = editor(Session::new());
    click(&mut harness, "Notation");
    harness.get_by_label("Notation").type_text("flat");
    harness.run();
    assert_eq!(harness.state().typed_name(), "flat");
    assert!(harness.query_by_label("hamflathand (completion)").is_some());
    harness.key_press(Key::Enter);
    harness.run();
    assert_eq!(notation(&harness), "hamflathand");
    assert_eq!(harness.state().typed_name(), "");
    // Space also accepts, and Down chooses the next completion.
    harness.get_by_label("Notation").type_text("extfinger");
    harness.run();
    harness.key_press(Key::ArrowDown);
    harness.run();
    harness.get_by_label("Notation").type_text(" ");
    harness.run();
    let second = signloom::app::completion::complete("extfinger")[1].name;
    assert_eq!(notation(&harness), format!("hamflathand,{second}"));
}

#[test]
fn clicking_a_completion_inserts_it() {
    let mut harness = editor(Session::new());
    click(&mut harness, "Notation");
    harness.get_by_label("Notation").type_text("chest");
    harness.run();
    click(&mut harness, "hamchest (completion)");
    assert_eq!(notation(&harness), "hamchest");
}

#[test]
fn clicking_a_problem_selects_its_symbols() {
    let session = Session::from_text("hamflathand,hamextfingeru\n", None);
    let mut harness = editor(session);
    harness.event(Event::Paste("?\u{1}".into()));
    harness.run();
    click(&mut harness, "Notation");
    harness.key_press(Key::End);
    harness.run();
    let doc = harness.state().session().current();
    let problem = doc
        .analysis()
        .parsed()
        .diagnostics
        .iter()
        .find(|d| d.span.start == 3)
        .expect("U+0001 is not HamNoSys")
        .clone();
    assert_eq!(doc.selection().cursor, 4);
    problem_row(&harness, &problem.message)
        .expect("the problem is listed")
        .click();
    harness.run();
    let selection = harness.state().session().current().selection();
    assert_eq!(selection.symbols(), problem.span.start..problem.span.end);
}

#[test]
fn pasting_symbol_names_converts_them() {
    let mut harness = editor(Session::new());
    harness.event(Event::Paste("hamceeall,hamthumbopenmod".into()));
    harness.run();
    assert_eq!(notation(&harness), "hamceeall,hamthumbopenmod");
}

#[test]
fn palette_search_filters_by_meaning() {
    let mut harness = editor(Session::new());
    harness.get_by_label("Search").click();
    harness.run();
    harness.get_by_label("Search").type_text("nose");
    harness.run();
    assert!(harness.query_by_label("hamnose").is_some());
    assert!(harness.query_by_label("hamflathand").is_none());
}

#[test]
fn switching_signs_keeps_each_ones_text_and_history() {
    let session = Session::from_text("A\thamfist\nB\thamflathand\n", None);
    let mut harness = editor(session);
    click(&mut harness, "hamextfingeru");
    click(&mut harness, "B");
    assert_eq!(notation(&harness), "hamflathand");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(notation(&harness), "hamflathand", "B has nothing to undo");
    click(&mut harness, "A *");
    assert_eq!(notation(&harness), "hamfist,hamextfingeru");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(notation(&harness), "hamfist");
}

#[test]
fn after_choosing_another_sign_a_click_in_the_field_takes_typing() {
    let session = Session::from_text("A\thamfist\nB\thamflathand\n", None);
    let mut harness = editor(session);
    click(&mut harness, "B");
    click(&mut harness, "Notation");
    harness.get_by_label("Notation").type_text("chest");
    harness.run();
    harness.key_press(Key::Enter);
    harness.run();
    assert_eq!(notation(&harness), "hamflathand,hamchest");
}
