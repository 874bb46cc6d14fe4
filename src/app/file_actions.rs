//! The editor's file operations: open and save through native dialogs (rfd), files dropped on
//! the window, and the confirmation before unsaved changes are discarded.

use super::editor_app::{EditorApp, PendingDiscard, StatusMessage};
use super::session::{SIGML_EXTENSIONS, Session};
use std::path::{Path, PathBuf};

/// File-name extensions offered for HamNoSys text files.
const TEXT_EXTENSIONS: &[&str] = &["txt", "hns", "tsv"];

/// The file types the open and save dialogs offer, SiGML first.
fn sign_file_dialog(title: &str) -> rfd::FileDialog {
    rfd::FileDialog::new()
        .set_title(title)
        .add_filter("SiGML", SIGML_EXTENSIONS)
        .add_filter("HamNoSys text", TEXT_EXTENSIONS)
}

impl EditorApp {
    /// Asks for a file to open.
    pub(super) fn open_dialog(&mut self) {
        let picked = sign_file_dialog("Open signs")
            .add_filter("All files", &["*"])
            .pick_file();
        if let Some(path) = picked {
            self.request_discard(PendingDiscard::Open(path));
        }
    }

    /// Saves to the session's file, or asks where if it has none.
    pub(super) fn save(&mut self) {
        match self.session.file().map(Path::to_owned) {
            Some(path) => self.save_to(&path),
            None => self.save_as_dialog(),
        }
    }

    /// Asks where to save, then saves there.
    pub(super) fn save_as_dialog(&mut self) {
        let picked = sign_file_dialog("Save signs")
            .set_file_name("signs.sigml")
            .save_file();
        if let Some(path) = picked {
            self.save_to(&path);
        }
    }

    /// Asks where to write the gestural SiGML of every sign (what the synthesizer performs),
    /// and writes it; the session's own file is not changed.
    pub(super) fn export_gestural_dialog(&mut self) {
        let picked = rfd::FileDialog::new()
            .set_title("Export gestural SiGML")
            .add_filter("SiGML", SIGML_EXTENSIONS)
            .set_file_name("signs-gestural.sigml")
            .save_file();
        if let Some(path) = picked {
            self.status = Some(match self.session.export_gestural(&path) {
                Ok(()) => StatusMessage {
                    text: format!("exported gestural SiGML to {}", path.display()),
                    is_error: false,
                },
                Err(error) => StatusMessage {
                    text: error.to_string(),
                    is_error: true,
                },
            });
        }
    }

    fn save_to(&mut self, path: &Path) {
        self.status = Some(match self.session.save_as(path) {
            Ok(report) => {
                let mut text = format!("saved {}", path.display());
                if report.units_left_out > 0 {
                    text.push_str(&format!(
                        "; {} gestural or other units left out (a text file holds HamNoSys only: save as .sigml to keep them)",
                        report.units_left_out
                    ));
                }
                if report.glosses_changed {
                    text.push_str("; tabs and line breaks in glosses were written as spaces");
                }
                StatusMessage {
                    text,
                    is_error: report.units_left_out > 0,
                }
            }
            Err(error) => StatusMessage {
                text: error.to_string(),
                is_error: true,
            },
        });
    }

    /// Opens `path` now, replacing the session (the caller has dealt with unsaved changes).
    pub fn open_file(&mut self, path: &Path) {
        self.status = Some(match Session::open(path) {
            Ok(session) => {
                let count = session.signs().len();
                self.session = session;
                self.lexicon.stop_editing();
                StatusMessage {
                    text: format!("opened {} ({count} signs)", path.display()),
                    is_error: false,
                }
            }
            Err(error) => StatusMessage {
                text: error.to_string(),
                is_error: true,
            },
        });
    }

    /// Does `action` at once if nothing is unsaved, else asks first.
    pub(super) fn request_discard(&mut self, action: PendingDiscard) {
        if self.would_discard(&action) {
            self.pending_discard = Some(action);
        } else {
            self.discard_and(action);
        }
    }

    /// True when `action` would lose unsaved work: the signs for opening or a new file, the
    /// avatar's calibration for switching avatars, either for quitting.
    fn would_discard(&self, action: &PendingDiscard) -> bool {
        match action {
            PendingDiscard::Open(_) | PendingDiscard::NewFile => self.session.is_modified(),
            PendingDiscard::SwitchAvatar(_) => self.avatar.is_modified(),
            PendingDiscard::Quit => self.session.is_modified() || self.avatar.is_modified(),
        }
    }

    fn discard_and(&mut self, action: PendingDiscard) {
        if let Some(editing) = self.lexicon.editing() {
            let id = editing.id.clone();
            self.autosaver.clear(&id);
        }
        match action {
            PendingDiscard::Open(path) => self.open_file(&path),
            PendingDiscard::NewFile => {
                self.session = Session::new();
                self.lexicon.stop_editing();
                self.status = None;
            }
            PendingDiscard::SwitchAvatar(source) => self.switch_avatar(source),
            PendingDiscard::Quit => {
                self.close_confirmed = true;
            }
        }
    }

    /// A close request with unsaved changes is held back until the user confirms; a clean
    /// quit (nothing unsaved, or the discard confirmed) empties the autosave slots this editor
    /// wrote, so the next start offers nothing to recover.
    pub(super) fn handle_close_request(&mut self, ctx: &egui::Context) {
        if !ctx.input(|i| i.viewport().close_requested()) {
            return;
        }
        if self.would_discard(&PendingDiscard::Quit) && !self.close_confirmed {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.pending_discard = Some(PendingDiscard::Quit);
        } else {
            self.autosaver.clear_all_and_flush();
        }
    }

    /// The "discard unsaved changes?" dialog.
    pub(super) fn confirm_discard(&mut self, ctx: &egui::Context) {
        let Some(action) = self.pending_discard.clone() else {
            return;
        };
        let question = match &action {
            PendingDiscard::Open(path) => {
                format!("Open {} and discard the unsaved changes?", path.display())
            }
            PendingDiscard::NewFile => {
                "Start a new file and discard the unsaved changes?".to_owned()
            }
            PendingDiscard::SwitchAvatar(source) => format!(
                "Switch to avatar {source} and discard the unsaved site edits of {}?",
                self.avatar.avatar().name
            ),
            PendingDiscard::Quit => match (self.session.is_modified(), self.avatar.is_modified()) {
                (true, true) => format!(
                    "Quit and discard the unsaved changes to the signs and the site edits of avatar {}?",
                    self.avatar.avatar().name
                ),
                (false, true) => format!(
                    "Quit and discard the unsaved site edits of avatar {}?",
                    self.avatar.avatar().name
                ),
                _ => "Quit and discard the unsaved changes?".to_owned(),
            },
        };
        let mut decision = None;
        egui::Modal::new(egui::Id::unique("signloom.discard")).show(ctx, |ui| {
            ui.heading("Unsaved changes");
            ui.label(question);
            ui.horizontal(|ui| {
                if ui.button("Discard").clicked() {
                    decision = Some(true);
                }
                if ui.button("Cancel").clicked() {
                    decision = Some(false);
                }
            });
        });
        match decision {
            Some(true) => {
                self.pending_discard = None;
                let quitting = matches!(action, PendingDiscard::Quit);
                self.discard_and(action);
                if quitting {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
            Some(false) => self.pending_discard = None,
            None => {}
        }
    }

    /// Opens the first file dropped on the window: an avatar file (`.toml`) becomes the
    /// current avatar, anything else is opened as signs.
    pub(super) fn handle_dropped_files(&mut self, ctx: &egui::Context) {
        let dropped: Option<PathBuf> = ctx.input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|file| file.path().to_owned())
                .find(|path| !path.as_os_str().is_empty())
        });
        if let Some(path) = dropped {
            if path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
            {
                self.request_avatar(crate::avatar::AvatarSource::File(path));
            } else {
                self.request_discard(PendingDiscard::Open(path));
            }
        }
    }

    /// While a file is dragged over the window, says what dropping it does.
    pub(super) fn show_file_drop_hint(&self, ctx: &egui::Context) {
        if ctx.input(|i| i.raw.hovered_files.is_empty()) {
            return;
        }
        let painter = ctx.layer_painter(egui::LayerId::new(
            egui::Order::Foreground,
            egui::Id::unique("file drop hint"),
        ));
        let screen = ctx.content_rect();
        painter.rect_filled(screen, 0.0, egui::Color32::from_black_alpha(160));
        painter.text(
            screen.center(),
            egui::Align2::CENTER_CENTER,
            "Drop a .sigml or HamNoSys text file to open it, or an avatar .toml to use it",
            egui::FontId::proportional(24.0),
            egui::Color32::WHITE,
        );
    }
}
