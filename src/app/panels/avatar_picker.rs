//! The avatar picker: a combo of every avatar the library knows (the built-in ones, the
//! user's avatar directory, `./avatars/`) and "Open avatar file…". It only reports the choice;
//! the editor asks about unsaved avatar edits and loads it.

use crate::app::avatar_state::CurrentAvatar;
use crate::avatar::{AvatarLibrary, AvatarSource};
use egui::{Id, Ui};

/// Label of the picker's entry that opens a file dialog.
pub const OPEN_FILE_LABEL: &str = "Open avatar file…";

/// What the user picked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AvatarPick {
    /// An avatar by name (resolved through the library).
    Named(String),
    /// Choose an avatar file in a dialog.
    OpenFile,
}

/// The name the picker shows for where the avatar came from: the built-in name, or the
/// file's stem (how `--avatar` would name it).
pub fn source_name(source: &AvatarSource) -> String {
    match source {
        AvatarSource::BuiltIn(name) => (*name).to_owned(),
        AvatarSource::File(path) => path.file_stem().map_or_else(
            || path.display().to_string(),
            |s| s.to_string_lossy().into_owned(),
        ),
    }
}

/// The picker's id (labelled "Current avatar").
pub fn picker_id() -> Id {
    Id::unique("signloom.avatar_picker")
}

/// Draws the picker; returns what was picked, if anything. The list of names is read when
/// the combo is opened, so avatars saved meanwhile appear.
pub fn show(ui: &mut Ui, current: &CurrentAvatar, library: &AvatarLibrary) -> Option<AvatarPick> {
    let current_name = source_name(current.source());
    let modified = if current.is_modified() { " *" } else { "" };
    let mut picked = None;
    ui.horizontal(|ui| {
        let label = ui.label("Current avatar");
        let response = egui::ComboBox::from_id_salt(picker_id())
            .selected_text(format!("{current_name}{modified}"))
            .show_ui(ui, |ui| {
                for name in library.known_names() {
                    if ui
                        .selectable_label(name == current_name, name.as_str())
                        .clicked()
                    {
                        picked = Some(AvatarPick::Named(name));
                    }
                }
                ui.separator();
                if ui.selectable_label(false, OPEN_FILE_LABEL).clicked() {
                    picked = Some(AvatarPick::OpenFile);
                }
            })
            .response;
        response.labelled_by(label.id).on_hover_text(format!(
            "{} ({})",
            current.avatar().description,
            current.source()
        ));
    });
    picked
}
