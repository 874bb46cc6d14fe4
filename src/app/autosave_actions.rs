//! The editor's side of autosave and crash recovery: every frame, hand the unsaved edit of the
//! lexicon entry being edited to the [`Autosaver`](super::autosave::Autosaver); on start, offer
//! each edit found in the autosave slot (`panels::recovery`); clear the slot on a save, a
//! discard and a clean quit.
//!
//! Only lexicon entries are autosaved: a sign edited in a `.sigml` or text file has no slot
//! (the file itself is the place to save it, and the discard confirmation guards it).

use super::editor_app::{EditorApp, StatusMessage};
use super::panels::recovery::{self, Recovery, RecoveryChoice};
use super::session::Session;

impl EditorApp {
    /// Autosaves the edited entry when typing has paused or the window lost focus, and keeps
    /// a repaint scheduled while an autosave is pending (no input arrives while idle).
    pub(super) fn autosave_tick(&mut self, ctx: &egui::Context) {
        let unsaved = if self.session.is_modified() {
            let doc = self.session.current();
            self.lexicon.edited(doc.gloss(), doc.text())
        } else {
            None
        };
        let (now, focus_lost) = ctx.input(|i| {
            let lost = i
                .raw
                .events
                .iter()
                .any(|event| matches!(event, egui::Event::WindowFocused(false)));
            (i.time, lost)
        });
        if let Some(seconds) = self.autosaver.tick(now, unsaved, focus_lost) {
            ctx.request_repaint_after_secs(seconds as f32);
        }
        let failures = self.autosaver.failures();
        if let Some(failure) = failures.into_iter().last() {
            self.status = Some(StatusMessage {
                text: failure,
                is_error: true,
            });
        }
    }

    /// Waits until every autosave asked for so far is in the lexicon file (tests, and the
    /// editor before it quits).
    pub fn flush_autosave(&mut self) {
        self.autosaver.flush();
    }

    /// The unsaved edits offered for recovery and not yet answered, first shown first.
    pub fn pending_recoveries(&self) -> &[Recovery] {
        &self.recoveries
    }

    /// Shows the recovery dialog for the first edit found in the slot, and does what the
    /// transcriber chooses.
    pub(super) fn recovery_dialog(&mut self, ctx: &egui::Context) {
        let Some(recovery) = self.recoveries.first() else {
            return;
        };
        let Some(choice) = recovery::show(ctx, recovery) else {
            return;
        };
        let recovery = self.recoveries.remove(0);
        match choice {
            RecoveryChoice::Recover => self.recover(recovery),
            RecoveryChoice::Discard => {
                self.lexicon.discard_autosave(&recovery.autosaved.id);
                self.status = Some(StatusMessage {
                    text: format!(
                        "discarded the unsaved edit of {}",
                        recovery.autosaved.data.gloss
                    ),
                    is_error: false,
                });
            }
            RecoveryChoice::Later => {}
        }
    }

    /// Makes the recovered edit the sign being edited, unsaved: on its entry (based on the
    /// version the edit started from, so a save over a newer version is a conflict), or, when
    /// the entry was deleted since, as a new file-less sign.
    fn recover(&mut self, recovery: Recovery) {
        let autosaved = recovery.autosaved;
        let gloss = autosaved.data.gloss.clone();
        match recovery.stored {
            Some(mut entry) => {
                if let Some(base) = autosaved.base_version {
                    entry.version = base;
                }
                let mut shown = entry.clone();
                shown.data = autosaved.data.clone();
                match crate::lexicon::document_of(std::slice::from_ref(&shown)) {
                    Ok(document) => {
                        self.session = Session::from_document(document, None);
                        self.session.current_mut().mark_modified();
                        self.lexicon.start_editing(entry);
                        let doc = self.session.current();
                        if let Some(snapshot) = self.lexicon.edited(doc.gloss(), doc.text()) {
                            self.autosaver.recovered(snapshot);
                        }
                        self.status = Some(StatusMessage {
                            text: format!(
                                "recovered the unsaved edit of {gloss}: Ctrl+S saves it to the lexicon"
                            ),
                            is_error: false,
                        });
                    }
                    Err(error) => {
                        self.status = Some(StatusMessage {
                            text: error.to_string(),
                            is_error: true,
                        });
                    }
                }
            }
            None => {
                let mut session = Session::new();
                let doc = session.current_mut();
                doc.set_gloss(&gloss);
                doc.replace_selection(&autosaved.data.hamnosys);
                doc.mark_modified();
                self.session = session;
                self.lexicon.stop_editing();
                self.lexicon.discard_autosave(&autosaved.id);
                self.status = Some(StatusMessage {
                    text: format!(
                        "recovered {gloss}, whose entry was deleted since: it is a new file now (Save as to keep it)"
                    ),
                    is_error: false,
                });
            }
        }
    }
}
