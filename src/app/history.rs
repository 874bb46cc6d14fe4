//! The undo/redo command stack: every change to a sign is recorded as an [`Change`] that knows
//! how to apply and revert itself, so undo is exact whatever produced the change (palette,
//! typing, paste, deletion, gloss edit).

use super::selection::Selection;

/// One reversible change to a sign.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Change {
    /// Symbols `removed` at symbol index `at` were replaced by `inserted`.
    Text {
        /// Symbol index where the change starts.
        at: usize,
        /// The text that was there before.
        removed: String,
        /// The text that is there after.
        inserted: String,
        /// The selection before the change, restored by undo.
        selection_before: Selection,
        /// The selection after the change, restored by redo.
        selection_after: Selection,
    },
    /// The gloss changed from `before` to `after`.
    Gloss {
        /// The gloss before.
        before: String,
        /// The gloss after.
        after: String,
    },
}

/// The undo and redo stacks of one sign.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: Vec<Change>,
    redo: Vec<Change>,
    /// When false, the next gloss change may merge into the last one (typing a gloss is one step).
    sealed: bool,
}

impl History {
    /// Records a change that has just been applied. A new change clears the redo stack, as in
    /// every editor. Consecutive gloss changes merge into one step until [`History::seal`].
    pub fn record(&mut self, change: Change) {
        self.redo.clear();
        if let (
            Change::Gloss { after, .. },
            Some(Change::Gloss {
                after: last_after, ..
            }),
        ) = (&change, self.undo.last_mut())
            && !self.sealed
        {
            last_after.clone_from(after);
            return;
        }
        self.sealed = matches!(change, Change::Text { .. });
        self.undo.push(change);
    }

    /// Ends the current run of gloss typing, so the next gloss change is its own undo step.
    pub fn seal(&mut self) {
        self.sealed = true;
    }

    /// Takes the change to revert, moving it to the redo stack.
    pub fn undo(&mut self) -> Option<&Change> {
        let change = self.undo.pop()?;
        self.sealed = true;
        self.redo.push(change);
        self.redo.last()
    }

    /// Takes the change to re-apply, moving it back to the undo stack.
    pub fn redo(&mut self) -> Option<&Change> {
        let change = self.redo.pop()?;
        self.sealed = true;
        self.undo.push(change);
        self.undo.last()
    }

    /// True if there is something to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// True if there is something to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gloss(before: &str, after: &str) -> Change {
        Change::Gloss {
            before: before.into(),
            after: after.into(),
        }
    }

    fn text(inserted: &str) -> Change {
        Change::Text {
            at: 0,
            removed: String::new(),
            inserted: inserted.into(),
            selection_before: Selection::caret(0),
            selection_after: Selection::caret(1),
        }
    }

    #[test]
    fn undo_then_redo_returns_the_same_change() {
        let mut history = History::default();
        history.record(text("a"));
        assert_eq!(history.undo(), Some(&text("a")));
        assert!(!history.can_undo());
        assert_eq!(history.redo(), Some(&text("a")));
        assert!(!history.can_redo());
    }

    #[test]
    fn a_new_change_clears_redo() {
        let mut history = History::default();
        history.record(text("a"));
        history.undo();
        history.record(text("b"));
        assert!(!history.can_redo());
    }

    #[test]
    fn gloss_typing_merges_until_sealed() {
        let mut history = History::default();
        history.record(gloss("", "H"));
        history.record(gloss("H", "HE"));
        history.seal();
        history.record(gloss("HE", "HEY"));
        assert_eq!(history.undo(), Some(&gloss("HE", "HEY")));
        assert_eq!(history.undo(), Some(&gloss("", "HE")));
        assert!(!history.can_undo());
    }

    #[test]
    fn a_text_change_separates_gloss_runs() {
        let mut history = History::default();
        history.record(gloss("", "A"));
        history.record(text("x"));
        history.record(gloss("A", "AB"));
        assert_eq!(history.undo(), Some(&gloss("A", "AB")));
        assert_eq!(history.undo(), Some(&text("x")));
    }
}
