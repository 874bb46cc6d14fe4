//! The lexicon panel: search the open lexicon as you type (ranked, paged), open an entry into
//! the notation editor, save it back with the store's conflict detection, create, duplicate,
//! rename and delete entries (delete is undone through the store's restore), and browse and
//! restore the selected entry's history. The panel owns the open [`Lexicon`]. Selecting
//! several entries, importing and exporting are drawn by `lexicon_tools`.

use super::recovery::Recovery;
use super::{ERROR_COLOR, LIST_GLYPH_SIZE, WARNING_COLOR};
use crate::app::autosave::Snapshot;
use crate::app::entry_selection::{ClickKind, EntrySelection};
use crate::app::fonts::hamnosys_font;
use crate::app::lexicon_transfer::ImportJob;
use crate::lexicon::{
    Entry, EntryData, EntryId, Hit, Lexicon, LexiconError, Page, Query, Revision,
};
use egui::{Id, RichText, Ui};

/// Results fetched per page; "Show more" fetches the next. Fifty rows fill the panel a few
/// times over, and the store answers a page of that size well within a frame.
pub const PAGE_SIZE: usize = 50;

/// Why a gestural entry opens read-only (the status bar and a refused save say it).
pub const GESTURAL_READ_ONLY: &str =
    "gestural SiGML: no HamNoSys to edit (it can be played, duplicated and exported)";

/// Gloss given to an entry made with "New entry", to be renamed by the transcriber.
const NEW_ENTRY_GLOSS: &str = "NEW";

/// A problem with the lexicon, shown in the problems list.
#[derive(Clone, Debug)]
pub struct LexiconProblem {
    /// What went wrong, as the store words it.
    pub message: String,
    /// For a save refused because someone else changed the entry: their version.
    pub other_version: Option<Box<Entry>>,
}

impl From<LexiconError> for LexiconProblem {
    fn from(error: LexiconError) -> LexiconProblem {
        let other_version = match &error {
            LexiconError::Conflict { current, .. } => Some(current.clone()),
            _ => None,
        };
        LexiconProblem {
            message: error.to_string(),
            other_version,
        }
    }
}

/// What the user asked for in the panel that the editor must carry out.
pub enum LexiconAction {
    /// Edit this entry in the notation editor.
    Open(Box<Entry>),
    /// Perform these entries one after another in the preview ("Play selection").
    Play(Vec<Entry>),
    /// Tell the transcriber what an import or export did (or why it failed).
    Report {
        /// The message.
        text: String,
        /// True when it is a failure.
        is_error: bool,
    },
}

/// The search that produced the results shown, to know when to search again.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Searched {
    query: String,
    limit: usize,
    data_version: i64,
}

/// The lexicon panel's state.
#[derive(Default)]
pub struct LexiconPanel {
    lexicon: Option<Lexicon>,
    problems: Vec<LexiconProblem>,
    query: String,
    query_error: Option<String>,
    limit: usize,
    hits: Vec<Hit>,
    total: usize,
    total_is_exact: bool,
    searched: Option<Searched>,
    pub(super) selection: EntrySelection,
    editing: Option<Entry>,
    pub(super) import: Option<ImportJob>,
    rename: String,
    last_deletion: Option<(i64, String)>,
    /// The selected entry's revisions, and the lexicon's data version they were read at.
    history: Option<(EntryId, i64, Vec<Revision>)>,
}

impl LexiconPanel {
    /// The panel on what opening a lexicon gave: the lexicon, or the store's reason it could
    /// not be opened (shown as a problem; the editor works without a lexicon).
    pub fn new(opened: Result<Lexicon, LexiconError>) -> LexiconPanel {
        let mut panel = LexiconPanel {
            limit: PAGE_SIZE,
            ..LexiconPanel::default()
        };
        match opened {
            Ok(lexicon) => panel.lexicon = Some(lexicon),
            Err(error) => panel.problems.push(error.into()),
        }
        panel
    }

    /// True when the panel has anything to show (a lexicon, or why it could not be opened).
    pub fn is_shown(&self) -> bool {
        self.lexicon.is_some() || !self.problems.is_empty()
    }

    /// The open lexicon.
    pub fn lexicon(&self) -> Option<&Lexicon> {
        self.lexicon.as_ref()
    }

    /// Problems to list: opening failures, refused saves (with the other version).
    pub fn problems(&self) -> &[LexiconProblem] {
        &self.problems
    }

    /// The entry being edited in the notation editor, as it was read (its version is the
    /// base of the next save).
    pub fn editing(&self) -> Option<&Entry> {
        self.editing.as_ref()
    }

    /// The notation editor moved to something else (a file): saves go to files again.
    pub fn stop_editing(&mut self) {
        self.editing = None;
    }

    /// The results of the last search, best first.
    pub fn hits(&self) -> &[Hit] {
        &self.hits
    }

    /// Marks `entry` as the one being edited.
    pub fn start_editing(&mut self, entry: Entry) {
        if !self.selection.contains(&entry.id) {
            self.selection.select_only(entry.id.clone());
        }
        self.rename = entry.data.gloss.clone();
        self.editing = Some(entry);
    }

    /// True when the entry being edited is only gestural SiGML: it is shown, not saved.
    pub fn editing_is_read_only(&self) -> bool {
        self.editing.as_ref().is_some_and(is_gestural_only)
    }

    /// Saves `gloss` and `hamnosys` into the entry being edited, if the lexicon still has the
    /// version it was read at. A conflict (or any failure) becomes a problem and nothing is
    /// overwritten. Returns the entry as saved.
    pub fn save_editing(&mut self, gloss: &str, hamnosys: &str) -> Result<Entry, String> {
        let Some(editing) = self.editing.as_ref() else {
            return Err("no lexicon entry is being edited".to_owned());
        };
        if is_gestural_only(editing) {
            return Err(format!(
                "\"{}\" is {GESTURAL_READ_ONLY}",
                editing.data.gloss
            ));
        }
        let Some(edit) = self.edited(gloss, hamnosys) else {
            return Err("no lexicon entry is being edited".to_owned());
        };
        let Some(lexicon) = self.lexicon.as_mut() else {
            return Err("no lexicon is open".to_owned());
        };
        match lexicon.update_data(&edit.id, edit.base_version, edit.data) {
            Ok(saved) => {
                self.problems.retain(|p| p.other_version.is_none());
                self.start_editing(saved.clone());
                self.searched = None;
                self.history = None;
                Ok(saved)
            }
            Err(error) => {
                let problem = LexiconProblem::from(error);
                let message = problem.message.clone();
                self.problems.push(problem);
                Err(message)
            }
        }
    }

    /// What saving `gloss` and `hamnosys` into the entry being edited would store, and the
    /// version it is based on (also what the autosave slot holds); `None` when no entry is
    /// being edited or it is read-only.
    pub fn edited(&self, gloss: &str, hamnosys: &str) -> Option<Snapshot> {
        let editing = self.editing.as_ref().filter(|e| !is_gestural_only(e))?;
        let mut data: EntryData = editing.data.clone();
        if data.hamnosys != hamnosys {
            data.import_diagnostics.clear();
        }
        data.gloss = gloss.to_owned();
        data.hamnosys = hamnosys.to_owned();
        Some(Snapshot {
            id: editing.id.clone(),
            base_version: editing.version,
            data,
        })
    }

    /// The unsaved edits found in the autosave slot, with their entries as stored now. Edits
    /// the lexicon already holds (saved after all) are cleared from the slot, not offered.
    pub fn recoverable(&mut self) -> Vec<Recovery> {
        let Some(lexicon) = self.lexicon.as_mut() else {
            return Vec::new();
        };
        let found = lexicon.recoverable().and_then(|slots| {
            slots
                .into_iter()
                .map(|autosaved| {
                    let stored = lexicon.find(&autosaved.id)?;
                    Ok(Recovery { autosaved, stored })
                })
                .collect::<Result<Vec<_>, LexiconError>>()
        });
        let recoveries = match found {
            Ok(recoveries) => recoveries,
            Err(error) => {
                self.problems.push(error.into());
                return Vec::new();
            }
        };
        let (saved, unsaved): (Vec<_>, Vec<_>) =
            recoveries.into_iter().partition(Recovery::is_already_saved);
        for recovery in saved {
            self.discard_autosave(&recovery.autosaved.id);
        }
        unsaved
    }

    /// Empties the autosave slot of `id` (a failure becomes a problem).
    pub fn discard_autosave(&mut self, id: &EntryId) {
        self.change(|lexicon| lexicon.discard_autosave(id));
    }

    /// Searches again if the text, the page or the lexicon changed since the last search.
    fn refresh(&mut self) {
        let Some(lexicon) = &self.lexicon else {
            return;
        };
        let data_version = match lexicon.data_version() {
            Ok(version) => version,
            Err(error) => {
                self.query_error = Some(error.to_string());
                return;
            }
        };
        let wanted = Searched {
            query: self.query.clone(),
            limit: self.limit,
            data_version,
        };
        if self.searched.as_ref() == Some(&wanted) {
            return;
        }
        let page = Page::first(self.limit);
        let results = if self.query.trim().is_empty() {
            lexicon.list(page)
        } else {
            Query::parse(&self.query).and_then(|query| lexicon.search(&query, page))
        };
        match results {
            Ok(results) => {
                self.hits = results.hits;
                self.total = results.total;
                self.total_is_exact = results.total_is_exact;
                self.query_error = None;
            }
            Err(error) => self.query_error = Some(error.to_string()),
        }
        self.searched = Some(wanted);
    }

    /// Runs a change on the lexicon; a failure becomes a problem.
    pub(super) fn change<T>(
        &mut self,
        f: impl FnOnce(&mut Lexicon) -> Result<T, LexiconError>,
    ) -> Option<T> {
        let lexicon = self.lexicon.as_mut()?;
        self.searched = None;
        self.history = None;
        match f(lexicon) {
            Ok(value) => Some(value),
            Err(error) => {
                self.problems.push(error.into());
                None
            }
        }
    }

    /// Reads the entry `id` and asks the editor to open it.
    fn open(&mut self, id: &EntryId) -> Option<LexiconAction> {
        let entry = self.change(|lexicon| lexicon.get(id))?;
        self.selection.select_only(id.clone());
        Some(LexiconAction::Open(Box::new(entry)))
    }

    /// The entries selected in the result list, in the order they were selected.
    pub fn selected(&self) -> &[EntryId] {
        self.selection.entries()
    }

    /// The query typed in the search box, as the store reads it (`None` when it does not
    /// parse; the empty box is every entry).
    pub(super) fn current_query(&self) -> Option<Query> {
        if self.query.trim().is_empty() {
            Some(Query::default())
        } else {
            Query::parse(&self.query).ok()
        }
    }

    /// Draws the panel.
    pub fn show(&mut self, ui: &mut Ui) -> Option<LexiconAction> {
        let mut action = None;
        ui.horizontal(|ui| {
            ui.heading("Lexicon");
            if let Some(lexicon) = &self.lexicon {
                ui.weak(file_name(lexicon));
            }
        });
        if self.lexicon.is_none() {
            ui.colored_label(ERROR_COLOR, "no lexicon open (see Problems)");
            return None;
        }
        ui.horizontal(|ui| {
            let label = ui.label("Find");
            ui.add(
                egui::TextEdit::singleline(&mut self.query)
                    .id(search_id())
                    .hint_text("gloss, tags, notes, notation")
                    .desired_width(f32::INFINITY),
            )
            .labelled_by(label.id);
        });
        self.refresh();
        if let Some(error) = &self.query_error {
            ui.colored_label(ERROR_COLOR, error);
        }
        let total = if self.total_is_exact {
            self.total.to_string()
        } else {
            format!("{}+", self.total)
        };
        ui.weak(format!("{} of {total} entries", self.hits.len()));
        action = action.or(self.results(ui));
        action = action.or(self.selection_tools(ui));
        action = action.or(self.entry_actions(ui));
        action
    }

    /// The scrolled list of results.
    fn results(&mut self, ui: &mut Ui) -> Option<LexiconAction> {
        let mut clicked = None;
        let mut more = false;
        let click_kind = ClickKind::from_modifiers(click_modifiers(ui));
        egui::ScrollArea::vertical()
            .id_salt("lexicon results")
            .auto_shrink([false, true])
            .max_height(ui.available_height() * 0.4)
            .show(ui, |ui| {
                for hit in &self.hits {
                    let entry = &hit.entry;
                    let selected = self.selection.contains(&entry.id);
                    let response = ui
                        .horizontal(|ui| {
                            let label = ui.selectable_label(selected, &entry.gloss);
                            ui.weak(entry.status.as_str());
                            if entry.errors > 0 {
                                ui.colored_label(ERROR_COLOR, counted(entry.errors, "error"));
                            }
                            label
                        })
                        .inner;
                    if entry.hamnosys.is_empty() {
                        ui.weak("gestural SiGML");
                    } else {
                        ui.label(
                            RichText::new(&entry.hamnosys).font(hamnosys_font(LIST_GLYPH_SIZE)),
                        );
                    }
                    if response.clicked() {
                        clicked = Some(entry.id.clone());
                    }
                }
                let more_exist = self.hits.len() < self.total || !self.total_is_exact;
                if more_exist && self.hits.len() >= self.limit && ui.button("Show more").clicked() {
                    more = true;
                }
            });
        if more {
            self.limit += PAGE_SIZE;
        }
        let id = clicked?;
        if click_kind == ClickKind::Only {
            return self.open(&id);
        }
        let list: Vec<EntryId> = self.hits.iter().map(|hit| hit.entry.id.clone()).collect();
        self.selection.click(&id, click_kind, &list);
        None
    }

    /// New, duplicate, rename, delete, undo delete, history.
    fn entry_actions(&mut self, ui: &mut Ui) -> Option<LexiconAction> {
        let mut action = None;
        ui.horizontal_wrapped(|ui| {
            if ui.button("New entry").clicked() {
                let created =
                    self.change(|lexicon| lexicon.create(EntryData::new(NEW_ENTRY_GLOSS, "")));
                if let Some(entry) = created {
                    action = Some(LexiconAction::Open(Box::new(entry)));
                }
            }
            let selected = self.selection.anchor().cloned();
            let has_selection = selected.is_some();
            if ui
                .add_enabled(has_selection, egui::Button::new("Duplicate"))
                .clicked()
                && let Some(id) = &selected
            {
                let copy = self.change(|lexicon| {
                    let gloss = format!("{} copy", lexicon.get(id)?.data.gloss);
                    lexicon.duplicate(id, &gloss)
                });
                if let Some(entry) = copy {
                    action = Some(LexiconAction::Open(Box::new(entry)));
                }
            }
            if ui
                .add_enabled(has_selection, egui::Button::new("Delete"))
                .clicked()
                && let Some(id) = &selected
            {
                let deleted = self.change(|lexicon| {
                    let entry = lexicon.get(id)?;
                    let revision = lexicon.delete(id, entry.version)?;
                    Ok((revision, entry.data.gloss))
                });
                if deleted.is_some() {
                    self.last_deletion = deleted;
                    self.selection.remove(id);
                    if self.editing.as_ref().is_some_and(|e| &e.id == id) {
                        self.editing = None;
                    }
                }
            }
            if let Some((revision, gloss)) = self.last_deletion.clone()
                && ui.button(format!("Undo delete of {gloss}")).clicked()
                && let Some(entry) = self.change(|lexicon| lexicon.restore(revision))
            {
                self.last_deletion = None;
                action = self.open(&entry.id);
            }
        });
        if let Some(editing) = self.editing.as_ref().filter(|e| is_gestural_only(e)) {
            ui.colored_label(
                WARNING_COLOR,
                format!("{} is {GESTURAL_READ_ONLY}", editing.data.gloss),
            );
        }
        if let Some(id) = self.selection.anchor().cloned() {
            ui.horizontal(|ui| {
                let label = ui.label("Gloss of selected");
                ui.add(
                    egui::TextEdit::singleline(&mut self.rename)
                        .id(rename_id())
                        .desired_width(120.0),
                )
                .labelled_by(label.id);
                if ui.button("Rename").clicked() {
                    let gloss = self.rename.trim().to_owned();
                    let renamed = self.change(|lexicon| {
                        let version = lexicon.get(&id)?.version;
                        lexicon.rename(&id, version, &gloss)
                    });
                    if let Some(entry) = renamed
                        && self.editing.as_ref().is_some_and(|e| e.id == id)
                    {
                        action = Some(LexiconAction::Open(Box::new(entry)));
                    }
                }
            });
            action = action.or(self.history_view(ui, &id));
        }
        action
    }

    /// The selected entry's revisions, newest first, each restorable.
    fn history_view(&mut self, ui: &mut Ui, id: &EntryId) -> Option<LexiconAction> {
        let data_version = self.searched.as_ref().map_or(0, |s| s.data_version);
        let stale = self
            .history
            .as_ref()
            .is_none_or(|(shown, version, _)| shown != id || *version != data_version);
        if stale && let Some(lexicon) = &self.lexicon {
            let revisions = match lexicon.history(id) {
                Ok(revisions) => revisions,
                Err(error) => {
                    self.problems.push(error.into());
                    Vec::new()
                }
            };
            self.history = Some((id.clone(), data_version, revisions));
        }
        let mut restore = None;
        egui::CollapsingHeader::new("History")
            .id_salt("lexicon history")
            .show(ui, |ui| {
                let Some((_, _, revisions)) = &self.history else {
                    return;
                };
                for revision in revisions {
                    ui.horizontal(|ui| {
                        ui.label(format!(
                            "#{} {} v{} by {}",
                            revision.number,
                            revision.action.as_str(),
                            revision.version,
                            revision.author
                        ));
                        if revision.before.is_some() && ui.small_button("Restore").clicked() {
                            restore = Some(revision.number);
                        }
                    });
                }
            });
        let number = restore?;
        let entry = self.change(|lexicon| lexicon.restore(number))?;
        self.history = None;
        self.open(&entry.id)
    }
}

/// Draws the lexicon's problems (for the problems list), with the other version of a
/// conflicting entry.
pub fn show_problems(ui: &mut Ui, problems: &[LexiconProblem]) {
    for problem in problems {
        ui.colored_label(ERROR_COLOR, &problem.message);
        if let Some(other) = &problem.other_version {
            ui.horizontal(|ui| {
                ui.label(format!("their version: {}", other.data.gloss));
                ui.label(RichText::new(&other.data.hamnosys).font(hamnosys_font(LIST_GLYPH_SIZE)));
            });
        }
    }
}

/// True for an entry known only as gestural SiGML (no HamNoSys to edit): shown read-only.
pub fn is_gestural_only(entry: &Entry) -> bool {
    entry.data.hamnosys.is_empty() && entry.data.unit_xml.is_some()
}

/// The lexicon's file name, for the heading.
fn file_name(lexicon: &Lexicon) -> String {
    lexicon
        .path()
        .file_name()
        .map_or_else(String::new, |name| name.to_string_lossy().into_owned())
}

/// The modifiers held when the primary button was released this frame (what a click was made
/// with), or those held now.
fn click_modifiers(ui: &Ui) -> egui::Modifiers {
    ui.input(|i| {
        i.events
            .iter()
            .rev()
            .find_map(|event| match event {
                egui::Event::PointerButton {
                    button: egui::PointerButton::Primary,
                    pressed: false,
                    modifiers,
                    ..
                } => Some(*modifiers),
                _ => None,
            })
            .unwrap_or(i.modifiers)
    })
}

/// "1 error", "2 errors".
fn counted(count: usize, noun: &str) -> String {
    if count == 1 {
        format!("1 {noun}")
    } else {
        format!("{count} {noun}s")
    }
}

/// The search box's id (a text box: it keeps its own undo).
pub fn search_id() -> Id {
    Id::unique("signloom.lexicon.search")
}

/// The rename box's id (a text box: it keeps its own undo).
pub fn rename_id() -> Id {
    Id::unique("signloom.lexicon.rename")
}
