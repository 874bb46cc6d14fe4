//! A snapshot of the whole editor window, rendered by wgpu (lavapipe in CI), compared with
//! `tests/snapshots/editor_main_window.png` within the tolerance of `kittest.toml`. It catches
//! what interaction tests cannot: glyphs in the wrong font, panels overlapping, lost colours.
//! After an intended change of the look: `UPDATE_SNAPSHOTS=1 cargo test --test app_snapshot`,
//! and look at the new PNG before committing it.

use egui_kittest::Harness;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};

/// Two signs: "autobus" from the HearAI corpus (well-formed) and one with an error, so the
/// snapshot shows glyphs, the tree, and an underlined diagnostic in the problems list.
fn session() -> Session {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/hearai/hamnosys_example.txt"
    );
    let autobus = std::fs::read_to_string(path)
        .expect("the HearAI corpus")
        .lines()
        .map(|line| line.split_whitespace().collect::<Vec<_>>())
        .find(|fields| fields.get(4) == Some(&"autobus"))
        .map(|fields| fields[5].to_owned())
        .expect("autobus is in the corpus");
    Session::from_text(
        &format!("autobus\t{autobus}\nDRAFT\thamflathand,hamextfingeru,hamchest\n"),
        None,
    )
}

#[test]
fn main_window() {
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .wgpu()
        .build_eframe(|cc| EditorApp::new(&cc.egui_ctx, session(), EditorOptions::default()));
    harness.run();
    // Edit the sign with the error, so its diagnostic is underlined and listed.
    egui_kittest::kittest::Queryable::get_by_label(&harness, "DRAFT").click();
    harness.run();
    harness.snapshot("editor_main_window");
}
