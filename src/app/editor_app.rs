//! The eframe application: the window layout, keyboard shortcuts, and the glue that turns what
//! the panels report into edits of the session.
//!
//! Layout: menu bar; the notation field across the top; the palette on the left; the signs of
//! the file on the right, under the lexicon panel and above the SiGML tree; the problems list at
//! the bottom; the centre shows the symbol explanation over the live 3D preview. The left
//! panel's "Sites" tab swaps the palette for the avatar picker and the sites panel.

use super::autosave::Autosaver;
use super::avatar_state::CurrentAvatar;
use super::fonts;
use super::palette::Palette;
use super::panels::lexicon::{LexiconAction, LexiconPanel};
use super::panels::notation_field::{self, NameEntry};
use super::panels::recovery::Recovery;
use super::panels::signs::SignsAction;
use super::panels::sites::SitesPanel;
use super::panels::{self, ERROR_COLOR};
use super::preview::{Preview, PreviewAction, PreviewSource};
use super::selection::Selection;
use super::session::Session;
use crate::avatar::AvatarLibrary;
use crate::notation::{Diagnostic, Severity, names};
use egui::{Id, Key, KeyboardShortcut, Modifiers};
use std::path::PathBuf;

/// Options the program passes in (from its command line and environment).
#[derive(Clone, Debug, Default)]
pub struct EditorOptions {
    /// Close the window after this many frames (for the window smoke test in CI).
    pub exit_after_frames: Option<u64>,
    /// Start the preview playing (and looping). The program sets it; tests leave it off so
    /// the editor settles (`Harness::run`) and they drive the transport themselves.
    pub autoplay: bool,
}

/// A message in the status bar: what the last file operation did.
#[derive(Clone, Debug)]
pub(super) struct StatusMessage {
    pub(super) text: String,
    pub(super) is_error: bool,
}

/// Something that would discard unsaved changes, waiting for the user to confirm.
#[derive(Clone, Debug)]
pub(super) enum PendingDiscard {
    Open(PathBuf),
    NewFile,
    /// Switch to another avatar, discarding unsaved avatar edits.
    SwitchAvatar(crate::avatar::AvatarSource),
    Quit,
}

const UNDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
const REDO: KeyboardShortcut =
    KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z);
const REDO_ALTERNATIVE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Y);
const OPEN: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::O);
const SAVE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
const SAVE_AS: KeyboardShortcut =
    KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::S);

/// Width the palette panel opens at: eight palette buttons per row (the eight directions of
/// one plane) plus the scroll bar.
const PALETTE_PANEL_WIDTH: f32 = 340.0;
/// Width the signs and SiGML panel opens at: room for a `hamgestural_sign` line with its
/// gloss and for attribute lists such as `extfidir="u" palmor="l"`.
const SIGNS_PANEL_WIDTH: f32 = 300.0;
/// Height the problems list opens at: about five rows.
const PROBLEMS_PANEL_HEIGHT: f32 = 120.0;

/// The signloom editor.
pub struct EditorApp {
    pub(super) session: Session,
    palette: Palette,
    palette_query: String,
    name_entry: NameEntry,
    paste_problems: Vec<Diagnostic>,
    pub(super) status: Option<StatusMessage>,
    pub(super) pending_discard: Option<PendingDiscard>,
    pub(super) close_confirmed: bool,
    exit_after_frames: Option<u64>,
    frames: u64,
    title: String,
    /// The manual elements highlighted in the SiGML tree last frame (to scroll when it moves).
    tree_highlight: std::ops::Range<usize>,
    pub(super) lexicon: LexiconPanel,
    /// Writes the edited entry to the lexicon's autosave slot.
    pub(super) autosaver: Autosaver,
    /// Unsaved edits found in the autosave slot on start, waiting to be offered.
    pub(super) recoveries: Vec<Recovery>,
    /// The avatar the preview performs on and the sites panel calibrates.
    pub(super) avatar: CurrentAvatar,
    /// Where avatar names are looked up (the picker's list).
    pub(super) avatar_library: AvatarLibrary,
    pub(super) sites: SitesPanel,
    preview: Preview,
}

impl EditorApp {
    /// The editor on `session`; installs the HamNoSys font in `ctx`.
    pub fn new(ctx: &egui::Context, session: Session, options: EditorOptions) -> EditorApp {
        fonts::install(ctx);
        ctx.memory_mut(|m| m.request_focus(notation_field::field_id()));
        let avatar = CurrentAvatar::default();
        let preview = Preview::new(avatar.avatar(), options.autoplay);
        EditorApp {
            session,
            palette: Palette::default_palette(),
            palette_query: String::new(),
            name_entry: NameEntry::default(),
            paste_problems: Vec::new(),
            status: None,
            pending_discard: None,
            close_confirmed: false,
            exit_after_frames: options.exit_after_frames,
            frames: 0,
            title: String::new(),
            tree_highlight: 0..0,
            lexicon: LexiconPanel::default(),
            autosaver: Autosaver::new(None),
            recoveries: Vec::new(),
            avatar,
            avatar_library: AvatarLibrary::default(),
            sites: SitesPanel::default(),
            preview,
        }
    }

    /// The live preview (what it performs, the animation, the playhead).
    pub fn preview(&self) -> &Preview {
        &self.preview
    }

    /// The preview's overlay switches (what the Overlays menu toggles).
    pub fn preview_overlays_mut(&mut self) -> &mut crate::app::preview::Overlays {
        self.preview.overlays_mut()
    }

    /// Makes the preview play `source`: [`PreviewSource::Sequence`] for several signs one
    /// after another (the lexicon panel's multi-selection), [`PreviewSource::CurrentSign`]
    /// to return to the edited sign.
    pub fn set_preview_source(&mut self, source: PreviewSource) {
        self.preview.set_source(source);
    }

    /// Shows the lexicon panel on what opening a lexicon gave (the lexicon, or why it could
    /// not be opened, which is listed in the problems). Without it the editor has no lexicon,
    /// which keeps tests independent of the user's data directory. Unsaved edits left in the
    /// lexicon's autosave slot (a crash) are offered for recovery.
    pub fn with_lexicon(
        mut self,
        opened: Result<crate::lexicon::Lexicon, crate::lexicon::LexiconError>,
    ) -> EditorApp {
        self.lexicon = LexiconPanel::new(opened);
        self.autosaver = Autosaver::new(self.lexicon.lexicon().map(|l| l.path().to_path_buf()));
        self.recoveries = self.lexicon.recoverable();
        self
    }

    /// The lexicon panel (its lexicon, results and the entry being edited).
    pub fn lexicon_panel(&self) -> &LexiconPanel {
        &self.lexicon
    }

    /// The lexicon panel, to export or import as its menu does once a file dialog answered.
    pub fn lexicon_panel_mut(&mut self) -> &mut LexiconPanel {
        &mut self.lexicon
    }

    /// Loads a lexicon entry into the notation editor, unless that would lose unsaved edits.
    fn open_entry(&mut self, entry: crate::lexicon::Entry) {
        if self.session.is_modified() {
            self.status = Some(StatusMessage {
                text:
                    "unsaved changes: save them (Ctrl+S) or undo them before opening another entry"
                        .to_owned(),
                is_error: true,
            });
            return;
        }
        match crate::lexicon::document_of(std::slice::from_ref(&entry)) {
            Ok(document) => {
                self.session = Session::from_document(document, None);
                let read_only = if crate::app::panels::lexicon::is_gestural_only(&entry) {
                    " (gestural SiGML: read-only)"
                } else {
                    ""
                };
                self.status = Some(StatusMessage {
                    text: format!("editing lexicon entry {}{read_only}", entry.data.gloss),
                    is_error: false,
                });
                self.lexicon.start_editing(entry);
                self.preview.set_source(PreviewSource::CurrentSign);
            }
            Err(error) => {
                self.status = Some(StatusMessage {
                    text: error.to_string(),
                    is_error: true,
                });
            }
        }
    }

    /// Performs `entries` one after another in the preview (the lexicon panel's "Play
    /// selection"); entries that cannot be performed are left out and named in the status bar.
    fn play_sequence(&mut self, entries: &[crate::lexicon::Entry]) {
        let (signs, left_out) = crate::app::lexicon_transfer::performable_sequence(entries);
        let glosses: Vec<&str> = signs.iter().map(|(gloss, _)| gloss.as_str()).collect();
        let mut text = if signs.is_empty() {
            "nothing to play".to_owned()
        } else {
            format!("playing {}", glosses.join(", "))
        };
        if !left_out.is_empty() {
            text.push_str(&format!(
                "; left out (errors in the notation, or not a sign the avatar can perform): {}",
                left_out.join(", ")
            ));
        }
        self.status = Some(StatusMessage {
            text,
            is_error: signs.is_empty() || !left_out.is_empty(),
        });
        if signs.is_empty() {
            return;
        }
        self.preview.set_source(PreviewSource::Sequence(signs));
        if !self.preview.transport().is_playing() {
            let duration = self.preview.performance().animation().duration();
            self.preview.transport_mut().toggle_play(duration);
        }
    }

    /// Saves where the sign came from: its lexicon entry, or the session's file.
    fn save_current(&mut self) {
        if self.lexicon.editing().is_some() {
            self.save_to_lexicon();
        } else {
            self.save();
        }
    }

    /// Saves the edited sign into its lexicon entry (Ctrl+S when editing an entry).
    fn save_to_lexicon(&mut self) {
        let doc = self.session.current();
        let (gloss, text) = (doc.gloss().to_owned(), doc.text().to_owned());
        self.status = Some(match self.lexicon.save_editing(&gloss, &text) {
            Ok(saved) => {
                self.session.current_mut().mark_saved();
                self.autosaver.clear(&saved.id);
                StatusMessage {
                    text: format!(
                        "saved {} to the lexicon (version {})",
                        saved.data.gloss, saved.version
                    ),
                    is_error: false,
                }
            }
            Err(message) => StatusMessage {
                text: message,
                is_error: true,
            },
        });
    }

    /// The current avatar (what the preview synthesizes with and the sites panel edits).
    pub fn current_avatar(&self) -> &CurrentAvatar {
        &self.avatar
    }

    /// The current avatar, to edit or switch it.
    pub fn current_avatar_mut(&mut self) -> &mut CurrentAvatar {
        &mut self.avatar
    }

    /// The signs being edited.
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// The name typed so far for keyboard entry.
    pub fn typed_name(&self) -> &str {
        &self.name_entry.typed
    }

    /// Undo/redo and file shortcuts. Undo is left to a focused text box (gloss, search), which
    /// has its own.
    fn handle_shortcuts(&mut self, ctx: &egui::Context) {
        let text_box_focused = ctx.memory(|m| m.focused()).is_some_and(|id| {
            id == gloss_id()
                || id == panels::palette::search_id()
                || id == panels::lexicon::search_id()
                || id == panels::lexicon::rename_id()
                || id == panels::sites::search_id()
        });
        // Space types in the notation field and in any text box (numeric fields included);
        // elsewhere it plays and pauses the preview.
        let typing = ctx.text_edit_focused()
            || text_box_focused
            || ctx.memory(|m| m.has_focus(notation_field::field_id()));
        if !typing && ctx.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Space)) {
            let duration = self.preview.performance().animation().duration();
            self.preview.transport_mut().toggle_play(duration);
        }
        if !text_box_focused {
            let redo = ctx
                .input_mut(|i| i.consume_shortcut(&REDO) || i.consume_shortcut(&REDO_ALTERNATIVE));
            let undo = !redo && ctx.input_mut(|i| i.consume_shortcut(&UNDO));
            // After a click in the sites panel, undo is about site edits.
            let sites = self.sites.is_active(ctx);
            match (undo, redo, sites) {
                (true, _, true) => {
                    self.avatar.undo();
                }
                (_, true, true) => {
                    self.avatar.redo();
                }
                (true, _, false) => {
                    self.session.current_mut().undo();
                }
                (_, true, false) => {
                    self.session.current_mut().redo();
                }
                _ => {}
            }
        }
        self.handle_site_keys(ctx);
        if ctx.input_mut(|i| i.consume_shortcut(&SAVE_AS)) {
            self.save_as_dialog();
        }
        if ctx.input_mut(|i| i.consume_shortcut(&SAVE)) {
            self.save_current();
        }
        if ctx.input_mut(|i| i.consume_shortcut(&OPEN)) {
            self.open_dialog();
        }
    }

    /// Counts frames for `exit_after_frames`; keeps frames coming while counting.
    fn count_frame(&mut self, ctx: &egui::Context) {
        let Some(limit) = self.exit_after_frames else {
            return;
        };
        self.frames += 1;
        if self.frames >= limit {
            self.close_confirmed = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        } else {
            ctx.request_repaint();
        }
    }

    /// Keeps the window title on the file name and its modified state, and the avatar's.
    fn update_title(&mut self, ctx: &egui::Context) {
        let file = self
            .session
            .file()
            .and_then(|path| path.file_name())
            .map_or_else(
                || "untitled".to_owned(),
                |name| name.to_string_lossy().into_owned(),
            );
        let modified = if self.session.is_modified() { " *" } else { "" };
        // Unsaved site calibration shows too: it is lost on quitting just like unsaved signs.
        let avatar = if self.avatar.is_modified() {
            format!(" (avatar {} *)", self.avatar.avatar().name)
        } else {
            String::new()
        };
        let title = format!("{file}{modified}{avatar} - signloom");
        if title != self.title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.title = title;
        }
    }

    fn menu_bar(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("New file").clicked() {
                    self.request_discard(PendingDiscard::NewFile);
                }
                if ui
                    .add(
                        egui::Button::new("Open...").shortcut_text(ui.ctx().format_shortcut(&OPEN)),
                    )
                    .clicked()
                {
                    self.open_dialog();
                }
                if ui
                    .add(egui::Button::new("Save").shortcut_text(ui.ctx().format_shortcut(&SAVE)))
                    .clicked()
                {
                    self.save_current();
                }
                if ui
                    .add(
                        egui::Button::new("Save as...")
                            .shortcut_text(ui.ctx().format_shortcut(&SAVE_AS)),
                    )
                    .clicked()
                {
                    self.save_as_dialog();
                }
                if ui.button("Export gestural SiGML...").clicked() {
                    self.export_gestural_dialog();
                }
                ui.separator();
                if ui.button("Quit").clicked() {
                    ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
                }
            });
            ui.menu_button("Edit", |ui| {
                let doc = self.session.current_mut();
                let undo = egui::Button::new("Undo").shortcut_text(ui.ctx().format_shortcut(&UNDO));
                if ui.add_enabled(doc.can_undo(), undo).clicked() {
                    doc.undo();
                }
                let redo = egui::Button::new("Redo").shortcut_text(ui.ctx().format_shortcut(&REDO));
                if ui.add_enabled(doc.can_redo(), redo).clicked() {
                    doc.redo();
                }
                ui.separator();
                if ui.button("Select all").clicked() {
                    doc.select(Selection::range(0..doc.len()));
                }
                let has_selection = !doc.selection().is_caret();
                if ui
                    .add_enabled(has_selection, egui::Button::new("Copy as symbol names"))
                    .clicked()
                {
                    ui.ctx().copy_text(names::to_names(&doc.selected_text()));
                }
            });
            ui.menu_button("Sign", |ui| {
                if ui.button("New sign").clicked() {
                    self.session.add_sign();
                }
            });
            self.avatar_menu(ui);
            ui.separator();
            self.status_line(ui);
        });
    }

    fn status_line(&self, ui: &mut egui::Ui) {
        if self.session.shows_only_kept_signs() {
            ui.label(format!(
                "{} kept as written (played, not edited here)",
                counted(self.session.kept_units().len(), "gestural sign")
            ));
        } else {
            self.sign_counts(ui);
        }
        if let Some(status) = &self.status {
            ui.separator();
            if status.is_error {
                ui.colored_label(ERROR_COLOR, &status.text);
            } else {
                ui.label(&status.text);
            }
        }
    }

    fn sign_counts(&self, ui: &mut egui::Ui) {
        let doc = self.session.current();
        if doc.is_empty() {
            ui.label(format!(
                "sign {} of {} · empty",
                self.session.current_index() + 1,
                self.session.signs().len()
            ));
            return;
        }
        let errors = doc.analysis().count(Severity::Error);
        let warnings = doc.analysis().count(Severity::Warning);
        ui.label(format!(
            "sign {} of {} · {} · {} · {}",
            self.session.current_index() + 1,
            self.session.signs().len(),
            counted(doc.len(), "symbol"),
            counted(errors, "error"),
            counted(warnings, "warning")
        ));
    }

    fn notation_panel(&mut self, ui: &mut egui::Ui) -> Option<usize> {
        let doc = self.session.current_mut();
        ui.horizontal(|ui| {
            ui.label("Gloss");
            let mut gloss = doc.gloss().to_owned();
            let response = ui.add(
                egui::TextEdit::singleline(&mut gloss)
                    .id(gloss_id())
                    .hint_text("the sign's name, e.g. HOUSE")
                    .desired_width(240.0),
            );
            if response.changed() {
                doc.set_gloss(&gloss);
            }
            if response.lost_focus() {
                doc.seal_history();
            }
        });
        let output = notation_field::show(ui, doc, &mut self.name_entry);
        if !output.paste_problems.is_empty() {
            self.paste_problems = output.paste_problems;
        }
        output.hovered_symbol
    }

    pub(super) fn palette_panel(&mut self, ui: &mut egui::Ui) {
        if let Some(symbol) = panels::palette::show(ui, &self.palette, &mut self.palette_query) {
            self.session
                .current_mut()
                .replace_selection(&symbol.code.to_string());
            ui.memory_mut(|m| m.request_focus(notation_field::field_id()));
        }
    }

    fn signs_panel(&mut self, ui: &mut egui::Ui) {
        if self.lexicon.is_shown() {
            match self.lexicon.show(ui) {
                Some(LexiconAction::Open(entry)) => self.open_entry(*entry),
                Some(LexiconAction::Play(entries)) => self.play_sequence(&entries),
                Some(LexiconAction::Report { text, is_error }) => {
                    self.status = Some(StatusMessage { text, is_error });
                }
                None => {}
            }
            ui.separator();
        }
        match panels::signs::show(ui, &self.session) {
            Some(SignsAction::Select(index)) => self.session.select_sign(index),
            Some(SignsAction::Add) => self.session.add_sign(),
            None => {}
        }
        ui.separator();
        ui.heading("SiGML");
        let hns = crate::sigml::write::hns_element(&self.session.current_hns());
        let doc = self.session.current();
        let gestural = crate::sigml::gestural::write_sign(&crate::phonology::SignSpec {
            gloss: doc.gloss().to_owned(),
            ..doc.analysis().gestural().0.clone()
        });
        let selection = doc.selection();
        let highlighted = if selection.is_caret() {
            doc.selection()
                .focused_symbol(doc.len())
                .map_or(0..0, |i| i..i + 1)
        } else {
            selection.symbols()
        };
        let view = panels::sigml_tree::TreeView {
            hns: &hns,
            gestural: &gestural,
            highlight_moved: highlighted != self.tree_highlight,
            highlighted: highlighted.clone(),
        };
        let clicked = panels::sigml_tree::show(ui, &view);
        self.tree_highlight = highlighted;
        if let Some(index) = clicked {
            self.session
                .current_mut()
                .select(Selection::range(index..index + 1));
            ui.memory_mut(|m| m.request_focus(notation_field::field_id()));
        }
    }

    fn problems_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Problems");
        panels::lexicon::show_problems(ui, self.lexicon.problems());
        if self.session.shows_only_kept_signs() {
            ui.weak("Gestural SiGML has no HamNoSys to check: the preview plays it as written.");
            return;
        }
        let doc = self.session.current();
        // An empty sign is where every sign starts, not a mistake: it gets a hint, not an error
        // (the parser's "the sign is empty" stays an error for `signloom check` and saving).
        if doc.is_empty()
            && self.paste_problems.is_empty()
            && self.session.read_problems().is_empty()
        {
            ui.weak(EMPTY_SIGN_HINT);
            return;
        }
        let clicked = panels::problems::show(
            ui,
            &doc.analysis().parsed().diagnostics,
            &doc.analysis().gestural().1,
            &self.paste_problems,
            self.session.read_problems(),
        );
        if let Some(span) = clicked {
            self.session
                .current_mut()
                .select(Selection::range(span.start..span.end));
            ui.memory_mut(|m| m.request_focus(notation_field::field_id()));
        }
    }

    fn central_panel(
        &mut self,
        ui: &mut egui::Ui,
        hovered: Option<usize>,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        // After the other panels, so this frame's edits are performed in this frame.
        let elapsed = ui.input(|i| i.stable_dt);
        self.preview.update(
            &self.session,
            self.avatar.avatar(),
            self.avatar.revision(),
            elapsed,
        );
        let doc = self.session.current();
        let explained = hovered.or_else(|| doc.selection().focused_symbol(doc.len()));
        if let Some(index) = panels::structure::show(ui, doc, explained) {
            self.session
                .current_mut()
                .select(Selection::range(index..index + 1));
            ui.memory_mut(|m| m.request_focus(notation_field::field_id()));
        }
        ui.separator();
        let action = self.preview.show(
            ui,
            render_state,
            self.avatar.avatar(),
            self.avatar.revision(),
            self.avatar.highlighted_site(),
        );
        if let Some(PreviewAction::SelectSpan(span)) = action {
            self.session
                .current_mut()
                .select(Selection::range(span.start..span.end));
            ui.memory_mut(|m| m.request_focus(notation_field::field_id()));
        }
    }
}

/// "1 error", "2 errors".
fn counted(count: usize, noun: &str) -> String {
    if count == 1 {
        format!("1 {noun}")
    } else {
        format!("{count} {noun}s")
    }
}

/// What the problems panel says while the current sign has no symbols yet.
const EMPTY_SIGN_HINT: &str =
    "The sign is empty: click a symbol in the palette, or type its name (flat, extfingeru, …).";

/// The gloss field's id.
fn gloss_id() -> Id {
    Id::unique("signloom.gloss")
}

impl eframe::App for EditorApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.count_frame(&ctx);
        self.handle_close_request(&ctx);
        self.handle_dropped_files(&ctx);
        self.handle_shortcuts(&ctx);
        self.recovery_dialog(&ctx);

        egui::Panel::top("menu").show(ui, |ui| self.menu_bar(ui));
        let hovered = egui::Panel::top("notation")
            .show(ui, |ui| {
                ui.add_space(4.0);
                let hovered = self.notation_panel(ui);
                ui.add_space(4.0);
                hovered
            })
            .inner;
        egui::Panel::bottom("problems")
            .resizable(true)
            .default_size(PROBLEMS_PANEL_HEIGHT)
            .show(ui, |ui| self.problems_panel(ui));
        egui::Panel::left("palette")
            .resizable(true)
            .default_size(PALETTE_PANEL_WIDTH)
            .show(ui, |ui| self.left_panel(ui));
        egui::Panel::right("signs")
            .resizable(true)
            .default_size(SIGNS_PANEL_WIDTH)
            .show(ui, |ui| self.signs_panel(ui));
        let render_state = frame.wgpu_render_state();
        egui::CentralPanel::default().show(ui, |ui| self.central_panel(ui, hovered, render_state));
        self.select_site_clicked_in_preview(&ctx);

        self.autosave_tick(&ctx);
        self.confirm_discard(&ctx);
        self.show_file_drop_hint(&ctx);
        self.update_title(&ctx);
    }
}
