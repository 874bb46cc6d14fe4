//! The lexicon panel's tools for several entries at once: what is selected (Ctrl/Shift+click in
//! the results), playing the selection as one sequence in the preview, export of the selection, the search result or the whole lexicon (one SiGML
//! document or one file per sign, through native dialogs), and import of files with a progress
//! bar while the background import runs.

use super::lexicon::{LexiconAction, LexiconPanel};
use crate::app::lexicon_transfer::{ExportForm, ImportJob, export, import_summary};
use crate::app::session::SIGML_EXTENSIONS;
use crate::lexicon::Selection;
use egui::Ui;
use std::path::PathBuf;

/// What an export covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportScope {
    /// The entries selected in the result list, in selection order.
    Selected,
    /// Every entry the search box finds, in rank order.
    SearchResult,
    /// Every entry.
    Everything,
}

/// File-name extensions the import dialog offers for HamNoSys text files.
const TEXT_EXTENSIONS: &[&str] = &["txt", "hns", "tsv"];

impl LexiconPanel {
    /// "N selected" with the export menu, the import button, and the bar of a running import.
    pub(super) fn selection_tools(&mut self, ui: &mut Ui) -> Option<LexiconAction> {
        let mut action = None;
        ui.horizontal_wrapped(|ui| {
            ui.weak(match self.selection.len() {
                0 => "none selected (Ctrl+click, Shift+click to select several)".to_owned(),
                1 => "1 selected".to_owned(),
                n => format!("{n} selected"),
            });
            if ui
                .add_enabled(
                    !self.selection.is_empty(),
                    egui::Button::new("Play selection"),
                )
                .clicked()
            {
                let ids = self.selection.entries().to_vec();
                let entries = self.change(|lexicon| ids.iter().map(|id| lexicon.get(id)).collect());
                action = entries.map(LexiconAction::Play);
            }
            ui.menu_button("Export", |ui| {
                let scopes = [
                    (
                        ExportScope::Selected,
                        "selection",
                        !self.selection.is_empty(),
                    ),
                    (ExportScope::SearchResult, "search result", true),
                    (ExportScope::Everything, "whole lexicon", true),
                ];
                for (scope, name, enabled) in scopes {
                    for (per_sign, form) in [
                        (false, "as one SiGML file..."),
                        (true, "one file per sign..."),
                    ] {
                        let label = format!("Export {name} {form}");
                        if ui.add_enabled(enabled, egui::Button::new(label)).clicked() {
                            action = self.export_dialog(scope, per_sign);
                        }
                    }
                }
            });
            let importing = self.import.is_some();
            if ui
                .add_enabled(!importing, egui::Button::new("Import..."))
                .clicked()
            {
                self.import_dialog();
            }
        });
        action.or(self.import_progress(ui))
    }

    /// Asks where to write, then exports `scope`.
    fn export_dialog(&mut self, scope: ExportScope, per_sign: bool) -> Option<LexiconAction> {
        let form = if per_sign {
            ExportForm::FilePerSign(
                rfd::FileDialog::new()
                    .set_title("Export to a folder, one SiGML file per sign")
                    .pick_folder()?,
            )
        } else {
            ExportForm::Document(
                rfd::FileDialog::new()
                    .set_title("Export as one SiGML file")
                    .add_filter("SiGML", SIGML_EXTENSIONS)
                    .set_file_name("lexicon.sigml")
                    .save_file()?,
            )
        };
        Some(self.export(scope, &form))
    }

    /// Exports `scope` in `form` (what the export menu does once the dialog has answered).
    pub fn export(&mut self, scope: ExportScope, form: &ExportForm) -> LexiconAction {
        let selection = match scope {
            ExportScope::Selected => Selection::Entries(self.selection.entries().to_vec()),
            ExportScope::Everything => Selection::All,
            ExportScope::SearchResult => match self.current_query() {
                Some(query) => Selection::Search(query),
                None => {
                    return LexiconAction::Report {
                        text: "the search box does not hold a query the lexicon can read"
                            .to_owned(),
                        is_error: true,
                    };
                }
            },
        };
        let Some(lexicon) = self.lexicon() else {
            return LexiconAction::Report {
                text: "no lexicon is open".to_owned(),
                is_error: true,
            };
        };
        match export(lexicon, &selection, form) {
            Ok(text) => LexiconAction::Report {
                text,
                is_error: false,
            },
            Err(error) => LexiconAction::Report {
                text: error.to_string(),
                is_error: true,
            },
        }
    }

    /// Asks for files to import and starts importing them.
    fn import_dialog(&mut self) {
        let picked = rfd::FileDialog::new()
            .set_title("Import signs into the lexicon")
            .add_filter("SiGML", SIGML_EXTENSIONS)
            .add_filter("HamNoSys text", TEXT_EXTENSIONS)
            .add_filter("All files", &["*"])
            .pick_files();
        if let Some(paths) = picked {
            self.start_import(paths);
        }
    }

    /// Starts importing `paths` (files or folders) in the background; the panel shows its
    /// progress and reports the outcome when it ends.
    pub fn start_import(&mut self, paths: Vec<PathBuf>) {
        if let Some(lexicon) = self.lexicon() {
            self.import = Some(ImportJob::start(lexicon.path(), paths));
        }
    }

    /// True while an import runs.
    pub fn is_importing(&self) -> bool {
        self.import.is_some()
    }

    /// The running import's bar; its report once it has ended.
    fn import_progress(&mut self, ui: &mut Ui) -> Option<LexiconAction> {
        let job = self.import.as_mut()?;
        if let Some(outcome) = job.finished() {
            self.import = None;
            // The import's commit moved the data version: the list refreshes itself.
            return Some(match outcome {
                Ok(report) => LexiconAction::Report {
                    text: import_summary(&report),
                    is_error: !report.unreadable.is_empty(),
                },
                Err(error) => LexiconAction::Report {
                    text: format!("nothing was imported: {error}"),
                    is_error: true,
                },
            });
        }
        match job.progress() {
            Some(step) if step.total > 0 => {
                ui.add(
                    egui::ProgressBar::new(step.done as f32 / step.total as f32)
                        .text(format!("importing: {} of {} signs", step.done, step.total)),
                );
            }
            _ => {
                ui.add(egui::ProgressBar::new(0.0).text("importing: reading the files"));
            }
        }
        ui.ctx().request_repaint();
        None
    }
}
