//! The editor's avatar operations: the left panel's Sites tab (picker and sites panel) and
//! its arrow-key nudges, switching avatars (after the unsaved-edits question), opening an
//! avatar file and saving as a new avatar through native dialogs (rfd), saving in place, and
//! the menu that offers them.

use super::editor_app::{EditorApp, PendingDiscard, StatusMessage};
use super::panels::avatar_picker::{AvatarPick, OPEN_FILE_LABEL};
use super::panels::sites::SitesAction;
use crate::avatar::{AvatarLibrary, AvatarSource};
use std::path::{Path, PathBuf};

/// Extension of avatar files.
const AVATAR_EXTENSION: &str = "toml";

impl EditorApp {
    /// The library the avatar picker lists and resolves names with. Without
    /// [`EditorApp::with_avatar_library`] it has no directories: only the built-in avatars,
    /// which keeps tests independent of the user's data directory.
    pub fn avatar_library(&self) -> &AvatarLibrary {
        &self.avatar_library
    }

    /// Lists and resolves avatar names in `library` (the program passes
    /// [`AvatarLibrary::standard`]: the user's avatar directory, then `./avatars/`).
    pub fn with_avatar_library(mut self, library: AvatarLibrary) -> EditorApp {
        self.avatar_library = library;
        self
    }

    /// The sites panel (shown or not, its search and last problem).
    pub fn sites_panel(&self) -> &super::panels::sites::SitesPanel {
        &self.sites
    }

    /// Opens or closes the sites panel.
    pub fn show_sites_panel(&mut self, shown: bool) {
        self.sites.set_shown(shown);
    }

    /// Switches to the avatar from `source`, asking first when the current avatar has unsaved
    /// edits. A file that does not load leaves the current avatar and says where it is wrong.
    pub fn request_avatar(&mut self, source: AvatarSource) {
        if &source == self.avatar.source() && !self.avatar.is_modified() {
            return;
        }
        self.request_discard(PendingDiscard::SwitchAvatar(source));
    }

    /// Loads `source` now (the caller has dealt with unsaved avatar edits).
    pub(super) fn switch_avatar(&mut self, source: AvatarSource) {
        let shown = source.to_string();
        match self.avatar.load(source) {
            Ok(()) => {
                let warnings = self.avatar.warnings().len();
                let text = match warnings {
                    0 => format!("avatar {shown}"),
                    1 => format!("avatar {shown} (1 loading warning: see the sites panel)"),
                    n => format!("avatar {shown} ({n} loading warnings: see the sites panel)"),
                };
                self.sites.set_problem(None);
                self.status = Some(StatusMessage {
                    text,
                    is_error: false,
                });
            }
            Err(error) => self.report_avatar_error(error.to_string()),
        }
    }

    /// Writes the avatar back to its file; a built-in avatar goes to "save as new avatar".
    pub fn save_avatar(&mut self) {
        if !self.avatar.can_save_in_place() {
            self.save_avatar_as_dialog();
            return;
        }
        match self.avatar.save() {
            Ok(path) => self.report_avatar_saved(&path),
            Err(error) => self.report_avatar_error(error.to_string()),
        }
    }

    /// Writes the avatar as a new avatar file at `path` and goes on editing that file.
    pub fn save_avatar_as(&mut self, path: &Path) {
        match self.avatar.save_as(path) {
            Ok(()) => self.report_avatar_saved(path),
            Err(error) => self.report_avatar_error(error.to_string()),
        }
    }

    /// Carries out what the sites panel asked for.
    pub(super) fn handle_sites_action(&mut self, action: SitesAction) {
        match action {
            SitesAction::Pick(AvatarPick::Named(name)) => {
                match self.avatar_library.resolve(Some(&name)) {
                    Ok(source) => self.request_avatar(source),
                    Err(error) => self.report_avatar_error(error.to_string()),
                }
            }
            SitesAction::Pick(AvatarPick::OpenFile) => self.open_avatar_dialog(),
            SitesAction::Save => self.save_avatar(),
            SitesAction::SaveAsNew => self.save_avatar_as_dialog(),
        }
    }

    /// The left panel: the palette, or the avatar picker and sites panel (its "Sites" tab),
    /// so calibrating sites leaves the centre to the preview.
    pub(super) fn left_panel(&mut self, ui: &mut egui::Ui) {
        let sites = self.sites.is_shown();
        ui.horizontal(|ui| {
            if ui
                .selectable_label(!sites, egui::RichText::new("Palette").heading())
                .clicked()
            {
                self.sites.set_shown(false);
            }
            if ui
                .selectable_label(sites, egui::RichText::new("Sites").heading())
                .on_hover_text("the avatar and its significant sites, to calibrate them")
                .clicked()
            {
                self.sites.set_shown(true);
            }
        });
        if self.sites.is_shown() {
            self.draw_sites_panel(ui);
        } else {
            self.palette_panel(ui);
        }
    }

    /// The avatar picker and the sites panel, and what they ask for.
    fn draw_sites_panel(&mut self, ui: &mut egui::Ui) {
        if let Some(action) = self.sites.show(ui, &mut self.avatar, &self.avatar_library) {
            self.handle_sites_action(action);
        }
    }

    /// Arrow keys nudge the selected site while the sites panel is active (each press one
    /// undo step).
    pub(super) fn handle_site_keys(&mut self, ctx: &egui::Context) {
        if let Some(delta) = self.sites.keyboard_nudge(ctx, &self.avatar)
            && let Some(site) = self.avatar.highlighted_site().map(str::to_owned)
        {
            self.avatar.seal_edits();
            let nudged = self.avatar.nudge_site(&site, delta);
            self.avatar.seal_edits();
            self.sites
                .set_problem(nudged.err().map(|error| error.to_string()));
        }
    }

    /// The Avatar menu: the avatars, open a file, save, save as new, revert, the sites panel.
    pub(super) fn avatar_menu(&mut self, ui: &mut egui::Ui) {
        ui.menu_button("Avatar", |ui| {
            let current = super::panels::avatar_picker::source_name(self.avatar.source());
            for name in self.avatar_library.known_names() {
                if ui.radio(name == current, name.as_str()).clicked() {
                    self.handle_sites_action(SitesAction::Pick(AvatarPick::Named(name)));
                }
            }
            if ui.button(OPEN_FILE_LABEL).clicked() {
                self.open_avatar_dialog();
            }
            ui.separator();
            let modified = self.avatar.is_modified();
            if ui
                .add_enabled(modified, egui::Button::new("Save avatar"))
                .clicked()
            {
                self.save_avatar();
            }
            if ui.button("Save as new avatar…").clicked() {
                self.save_avatar_as_dialog();
            }
            if ui
                .add_enabled(modified, egui::Button::new("Revert avatar"))
                .clicked()
            {
                self.avatar.revert();
            }
            ui.separator();
            let mut shown = self.sites.is_shown();
            if ui.checkbox(&mut shown, "Sites panel").changed() {
                self.sites.set_shown(shown);
            }
        });
    }

    fn open_avatar_dialog(&mut self) {
        let picked = self
            .avatar_dialog("Open avatar")
            .add_filter("All files", &["*"])
            .pick_file();
        if let Some(path) = picked {
            self.request_avatar(AvatarSource::File(path));
        }
    }

    fn save_avatar_as_dialog(&mut self) {
        let picked = self
            .avatar_dialog("Save as new avatar")
            .set_file_name(format!("{}-calibrated.toml", self.avatar.avatar().name))
            .save_file();
        if let Some(path) = picked {
            self.save_avatar_as(&path);
        }
    }

    /// An avatar file dialog starting in the first library directory (the user's avatar
    /// directory, where `--avatar NAME` finds saved avatars), created if need be.
    fn avatar_dialog(&self, title: &str) -> rfd::FileDialog {
        let dialog = rfd::FileDialog::new()
            .set_title(title)
            .add_filter("Avatar", &[AVATAR_EXTENSION]);
        let directory: Option<PathBuf> = self
            .avatar_library
            .directories
            .first()
            .filter(|directory| std::fs::create_dir_all(directory).is_ok())
            .cloned();
        match directory {
            Some(directory) => dialog.set_directory(directory),
            None => dialog,
        }
    }

    fn report_avatar_saved(&mut self, path: &Path) {
        self.sites.set_problem(None);
        self.status = Some(StatusMessage {
            text: format!("saved avatar {}", path.display()),
            is_error: false,
        });
    }

    /// Shows an avatar error in the status bar and the sites panel (opening it).
    fn report_avatar_error(&mut self, message: String) {
        self.sites.set_problem(Some(message.clone()));
        self.sites.set_shown(true);
        self.status = Some(StatusMessage {
            text: message,
            is_error: true,
        });
    }
}
