//! The "recover unsaved work?" dialog shown on start when the lexicon's autosave slot holds an
//! edit that was never saved (the editor crashed or was killed): what was recovered beside what
//! the lexicon holds now, and the choice to recover it, discard it, or decide later.

use super::{ERROR_COLOR, LIST_GLYPH_SIZE};
use crate::app::fonts::hamnosys_font;
use crate::lexicon::{Autosaved, Entry, Timestamp};
use egui::{Id, RichText, Ui};

/// An autosaved edit found on start, with the entry as the lexicon holds it now.
#[derive(Clone, Debug)]
pub struct Recovery {
    /// What the slot holds.
    pub autosaved: Autosaved,
    /// The stored entry (`None`: deleted since).
    pub stored: Option<Entry>,
}

impl Recovery {
    /// True when someone saved or deleted the entry after the edit began: saving the recovered
    /// edit will then be refused as a conflict, and the dialog says so.
    pub fn is_stale(&self) -> bool {
        self.autosaved.is_stale(self.stored.as_ref())
    }

    /// True when the slot holds nothing the lexicon does not (the edit was saved after all).
    pub fn is_already_saved(&self) -> bool {
        self.stored
            .as_ref()
            .is_some_and(|stored| stored.data == self.autosaved.data)
    }
}

/// What the transcriber chose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecoveryChoice {
    /// Make the recovered text the edited sign (unsaved).
    Recover,
    /// Empty the slot: the edit is gone.
    Discard,
    /// Leave it in the slot and ask again on the next start (another editor may be working
    /// on it right now).
    Later,
}

/// Draws the dialog for `recovery` (on top of everything) and returns the choice once made.
pub fn show(ctx: &egui::Context, recovery: &Recovery) -> Option<RecoveryChoice> {
    let mut choice = None;
    egui::Modal::new(Id::unique("signloom.recovery")).show(ctx, |ui| {
        ui.heading("Recover unsaved work?");
        let autosaved = &recovery.autosaved;
        ui.label(format!(
            "\"{}\" was being edited by {} and not saved (autosaved {}).",
            autosaved.data.gloss,
            autosaved.author,
            ago(autosaved.saved, Timestamp::now())
        ));
        egui::Grid::new("recovery comparison")
            .num_columns(2)
            .spacing([16.0, 6.0])
            .show(ui, |ui| {
                ui.strong("Recovered");
                sign(ui, &autosaved.data.gloss, &autosaved.data.hamnosys);
                ui.end_row();
                ui.strong("In the lexicon");
                match &recovery.stored {
                    Some(stored) => sign(ui, &stored.data.gloss, &stored.data.hamnosys),
                    None => {
                        ui.colored_label(ERROR_COLOR, "deleted since");
                    }
                }
                ui.end_row();
            });
        if recovery.is_stale() {
            ui.colored_label(
                ERROR_COLOR,
                match &recovery.stored {
                    Some(stored) => format!(
                        "The entry was changed since (now version {} by {}): saving the \
                         recovered text will show both versions before anything is overwritten.",
                        stored.version, stored.modified_by
                    ),
                    None => "The entry was deleted since: the recovered sign opens as a new, \
                             unsaved file."
                        .to_owned(),
                },
            );
        }
        ui.horizontal(|ui| {
            if ui.button("Recover").clicked() {
                choice = Some(RecoveryChoice::Recover);
            }
            if ui.button("Discard").clicked() {
                choice = Some(RecoveryChoice::Discard);
            }
            if ui.button("Later").clicked() {
                choice = Some(RecoveryChoice::Later);
            }
        });
    });
    choice
}

/// A gloss and its notation in the HamNoSys font (or a note that it has none).
fn sign(ui: &mut Ui, gloss: &str, hamnosys: &str) {
    ui.horizontal(|ui| {
        ui.label(gloss);
        if hamnosys.is_empty() {
            ui.weak("(no notation)");
        } else {
            ui.label(RichText::new(hamnosys).font(hamnosys_font(LIST_GLYPH_SIZE)));
        }
    });
}

/// "just now", "5 minutes ago", "3 hours ago", "2 days ago".
fn ago(then: Timestamp, now: Timestamp) -> String {
    const MINUTE: i64 = 60_000;
    const HOUR: i64 = 60 * MINUTE;
    const DAY: i64 = 24 * HOUR;
    let elapsed = (now.0 - then.0).max(0);
    let (count, unit) = match elapsed {
        e if e < MINUTE => return "just now".to_owned(),
        e if e < HOUR => (e / MINUTE, "minute"),
        e if e < DAY => (e / HOUR, "hour"),
        e => (e / DAY, "day"),
    };
    if count == 1 {
        format!("1 {unit} ago")
    } else {
        format!("{count} {unit}s ago")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elapsed_time_reads_naturally() {
        let now = Timestamp(10 * 24 * 3_600_000);
        assert_eq!(ago(Timestamp(now.0 - 5_000), now), "just now");
        assert_eq!(ago(Timestamp(now.0 - 60_000), now), "1 minute ago");
        assert_eq!(ago(Timestamp(now.0 - 3 * 3_600_000), now), "3 hours ago");
        assert_eq!(ago(Timestamp(now.0 - 2 * 86_400_000), now), "2 days ago");
    }
}
