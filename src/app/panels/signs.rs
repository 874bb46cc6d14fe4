//! The signs of the open file: gloss and notation of each, click to edit one, add a new one.
//! The lexicon panel (`lexicon`) sits above it when a lexicon is open.

use super::LIST_GLYPH_SIZE;
use crate::app::fonts::hamnosys_font;
use crate::app::session::Session;
use egui::{RichText, Ui};

/// What the user asked for in the signs panel.
pub enum SignsAction {
    /// Edit sign `n`.
    Select(usize),
    /// Add an empty sign and edit it.
    Add,
}

/// Draws the list of signs in the session.
pub fn show(ui: &mut Ui, session: &Session) -> Option<SignsAction> {
    let mut action = None;
    ui.horizontal(|ui| {
        ui.heading("Signs");
        if ui.button("New sign").clicked() {
            action = Some(SignsAction::Add);
        }
    });
    egui::ScrollArea::vertical()
        .id_salt("signs list")
        .auto_shrink([false, true])
        .max_height(ui.available_height() * 0.5)
        .show(ui, |ui| {
            for (index, sign) in session.signs().iter().enumerate() {
                let gloss = if sign.gloss().is_empty() {
                    format!("sign {}", index + 1)
                } else {
                    sign.gloss().to_owned()
                };
                let marker = if sign.is_modified() { " *" } else { "" };
                let errors = sign.analysis().count(crate::notation::Severity::Error);
                let selected = index == session.current_index();
                let response = ui
                    .horizontal(|ui| {
                        let label = ui.selectable_label(selected, format!("{gloss}{marker}"));
                        if sign.is_empty() {
                            ui.weak("empty");
                        } else if errors > 0 {
                            let noun = if errors == 1 { "error" } else { "errors" };
                            ui.colored_label(super::ERROR_COLOR, format!("{errors} {noun}"));
                        }
                        label
                    })
                    .inner;
                let preview: String = sign.text().chars().filter(|c| !c.is_control()).collect();
                ui.label(RichText::new(preview).font(hamnosys_font(LIST_GLYPH_SIZE)));
                if response.clicked() {
                    action = Some(SignsAction::Select(index));
                }
            }
            let kept = session.kept_units();
            if !kept.is_empty() {
                ui.separator();
                ui.label(format!(
                    "{} units kept as they are (not HamNoSys; saved back unchanged as SiGML):",
                    kept.len()
                ));
                for (gloss, element) in kept {
                    ui.weak(format!("{gloss}  <{element}>"));
                }
            }
        });
    action
}
