//! The egui/eframe editor. Pure state (no egui) lives in [`document`], [`history`],
//! [`selection`], [`entry_selection`], [`analysis`], [`palette`], [`completion`],
//! [`session`], [`avatar_state`] (the current avatar and its calibration), [`site_history`]
//! and [`site_list`], and is unit-tested on its own; [`autosave`] decides when the edited
//! lexicon entry is autosaved and writes it on its own thread, [`lexicon_transfer`] imports
//! and exports for the lexicon panel; [`panels`] draws it, one file per panel;
//! [`editor_app`] is the eframe application that lays the panels out and routes their
//! actions into edits.

pub mod analysis;
pub mod autosave;
mod autosave_actions;
mod avatar_actions;
pub mod avatar_state;
pub mod completion;
pub mod document;
pub mod editor_app;
pub mod entry_selection;
mod file_actions;
pub mod fonts;
pub mod history;
pub mod lexicon_transfer;
pub mod palette;
pub mod panels;
pub mod preview;
pub mod selection;
pub mod session;
pub mod site_history;
pub mod site_list;

pub use avatar_state::{AvatarEditError, CurrentAvatar};
pub use document::SignDocument;
pub use editor_app::{EditorApp, EditorOptions};
pub use session::Session;

/// The window size the editor opens at, and the size its screenshots and snapshot are taken
/// at: the smallest common laptop screen, so every panel fits without scrolling.
pub const WINDOW_SIZE: [f32; 2] = [1280.0, 800.0];

/// Opens the editor window on `session` and, when given, the lexicon panel on what opening a
/// lexicon gave (the lexicon, or the reason it could not be opened), and runs it until it is
/// closed.
pub fn run(
    session: Session,
    lexicon: Option<Result<crate::lexicon::Lexicon, crate::lexicon::LexiconError>>,
    options: EditorOptions,
) -> Result<(), eframe::Error> {
    let native = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: egui::ViewportBuilder::default()
            .with_inner_size(WINDOW_SIZE)
            .with_title("signloom")
            .with_drag_and_drop(true),
        ..Default::default()
    };
    eframe::run_native(
        "signloom",
        native,
        Box::new(move |cc| {
            let app = EditorApp::new(&cc.egui_ctx, session, options)
                .with_avatar_library(crate::avatar::AvatarLibrary::standard());
            Ok(Box::new(match lexicon {
                Some(opened) => app.with_lexicon(opened),
                None => app,
            }))
        }),
    )
}
