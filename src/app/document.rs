//! One sign being edited: its gloss, its HamNoSys text, the selection, its undo history and
//! the analysis of the current text. Every edit goes through [`SignDocument::apply`], which
//! records it for undo and re-analyses the sign at once (no "check" button).

use super::analysis::Analysis;
use super::history::{Change, History};
use super::selection::Selection;
use crate::notation::names;

/// A sign in the editor.
#[derive(Clone, Debug)]
pub struct SignDocument {
    gloss: String,
    text: String,
    selection: Selection,
    history: History,
    analysis: Analysis,
    /// True when the sign changed since it was opened or saved.
    modified: bool,
}

impl Default for SignDocument {
    fn default() -> Self {
        SignDocument::new(String::new(), String::new())
    }
}

impl SignDocument {
    /// A sign with this gloss and HamNoSys text, caret at the end, nothing to undo.
    pub fn new(gloss: String, text: String) -> SignDocument {
        let analysis = Analysis::of(&text);
        let end = text.chars().count();
        SignDocument {
            gloss,
            text,
            selection: Selection::caret(end),
            history: History::default(),
            analysis,
            modified: false,
        }
    }

    /// The gloss (the sign's name in the lexicon), possibly empty.
    pub fn gloss(&self) -> &str {
        &self.gloss
    }

    /// The HamNoSys text, one character per symbol.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Number of symbols.
    pub fn len(&self) -> usize {
        self.analysis.symbols().len()
    }

    /// True for an empty sign.
    pub fn is_empty(&self) -> bool {
        self.text.is_empty()
    }

    /// The current selection.
    pub fn selection(&self) -> Selection {
        self.selection
    }

    /// The analysis of the current text.
    pub fn analysis(&self) -> &Analysis {
        &self.analysis
    }

    /// True when there are unsaved changes.
    pub fn is_modified(&self) -> bool {
        self.modified
    }

    /// Marks the sign as saved.
    pub fn mark_saved(&mut self) {
        self.modified = false;
    }

    /// Marks the sign as not yet saved (a sign added in the editor).
    pub fn mark_modified(&mut self) {
        self.modified = true;
    }

    /// True if Undo would do something.
    pub fn can_undo(&self) -> bool {
        self.history.can_undo()
    }

    /// True if Redo would do something.
    pub fn can_redo(&self) -> bool {
        self.history.can_redo()
    }

    /// The selected symbols as text.
    pub fn selected_text(&self) -> String {
        let range = self.selection.symbols();
        self.text
            .chars()
            .skip(range.start)
            .take(range.len())
            .collect()
    }

    /// Moves the caret to `index`; with `extend`, moves only the cursor end of the selection.
    pub fn move_cursor(&mut self, index: usize, extend: bool) {
        let index = index.min(self.len());
        self.selection = if extend {
            Selection {
                anchor: self.selection.anchor,
                cursor: index,
            }
        } else {
            Selection::caret(index)
        };
        self.history.seal();
    }

    /// Sets the selection (clamped to the sign).
    pub fn select(&mut self, selection: Selection) {
        self.selection = selection.clamped(self.len());
        self.history.seal();
    }

    /// Replaces the selection by `inserted` (inserts at the caret) as one undoable edit; the
    /// caret ends after the inserted text.
    pub fn replace_selection(&mut self, inserted: &str) {
        let range = self.selection.symbols();
        if range.is_empty() && inserted.is_empty() {
            return;
        }
        let end = range.start + inserted.chars().count();
        self.apply(Change::Text {
            at: range.start,
            removed: self.selected_text(),
            inserted: inserted.to_owned(),
            selection_before: self.selection,
            selection_after: Selection::caret(end),
        });
    }

    /// Pastes clipboard text: a comma/space-separated list of symbol names is converted to
    /// symbols (unknown names are reported back, not dropped silently); anything else is
    /// inserted as it is, and the parser flags characters that are not HamNoSys.
    pub fn paste(&mut self, clipboard: &str) -> Vec<crate::notation::Diagnostic> {
        if names::looks_like_names(clipboard) {
            let read = names::from_names(clipboard);
            self.replace_selection(&read.text);
            read.diagnostics
        } else {
            self.replace_selection(clipboard);
            Vec::new()
        }
    }

    /// Backspace: deletes the selection, or the symbol before the caret.
    pub fn delete_backward(&mut self) {
        if self.selection.is_caret() {
            let caret = self.selection.cursor;
            if caret == 0 {
                return;
            }
            self.selection = Selection {
                anchor: caret,
                cursor: caret - 1,
            };
        }
        self.replace_selection("");
    }

    /// Delete: deletes the selection, or the symbol after the caret.
    pub fn delete_forward(&mut self) {
        if self.selection.is_caret() {
            let caret = self.selection.cursor;
            if caret >= self.len() {
                return;
            }
            self.selection = Selection::range(caret..caret + 1);
        }
        self.replace_selection("");
    }

    /// Sets the gloss; a run of gloss typing is one undo step.
    pub fn set_gloss(&mut self, gloss: &str) {
        if gloss == self.gloss {
            return;
        }
        self.apply(Change::Gloss {
            before: self.gloss.clone(),
            after: gloss.to_owned(),
        });
    }

    /// Ends a run of gloss typing (the gloss field lost focus).
    pub fn seal_history(&mut self) {
        self.history.seal();
    }

    /// Reverts the last change. Returns false if there was none.
    pub fn undo(&mut self) -> bool {
        let Some(change) = self.history.undo().cloned() else {
            return false;
        };
        self.perform(&inverse(&change));
        if let Change::Text {
            selection_before, ..
        } = change
        {
            self.selection = selection_before.clamped(self.len());
        }
        true
    }

    /// Re-applies the last undone change. Returns false if there was none.
    pub fn redo(&mut self) -> bool {
        let Some(change) = self.history.redo().cloned() else {
            return false;
        };
        self.perform(&change);
        true
    }

    /// Applies a change and records it for undo.
    fn apply(&mut self, change: Change) {
        self.perform(&change);
        self.history.record(change);
    }

    /// Applies a change without recording it: edits the text, sets the selection it ends with,
    /// and re-analyses.
    fn perform(&mut self, change: &Change) {
        match change {
            Change::Text {
                at,
                removed,
                inserted,
                selection_after,
                ..
            } => {
                let start = byte_offset(&self.text, *at);
                let end = byte_offset(&self.text, at + removed.chars().count());
                self.text.replace_range(start..end, inserted);
                self.analysis = Analysis::of(&self.text);
                self.selection = selection_after.clamped(self.len());
            }
            Change::Gloss { after, .. } => after.clone_into(&mut self.gloss),
        }
        self.modified = true;
    }
}

/// The change that undoes `change`.
fn inverse(change: &Change) -> Change {
    match change {
        Change::Text {
            at,
            removed,
            inserted,
            selection_before,
            selection_after,
        } => Change::Text {
            at: *at,
            removed: inserted.clone(),
            inserted: removed.clone(),
            selection_before: *selection_after,
            selection_after: *selection_before,
        },
        Change::Gloss { before, after } => Change::Gloss {
            before: after.clone(),
            after: before.clone(),
        },
    }
}

/// Byte offset of symbol `index` in `text` (the end of the text past the last symbol).
fn byte_offset(text: &str, index: usize) -> usize {
    text.char_indices()
        .nth(index)
        .map_or(text.len(), |(offset, _)| offset)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FLAT: &str = "\u{E001}";
    const EXT_U: &str = "\u{E020}";
    const PALM_L: &str = "\u{E03E}";
    const CHEST: &str = "\u{E052}";

    fn sign(text: &str) -> SignDocument {
        SignDocument::new(String::new(), text.to_owned())
    }

    #[test]
    fn inserting_at_the_caret_moves_it_past_the_insertion() {
        let mut doc = sign("");
        doc.replace_selection(FLAT);
        doc.replace_selection(PALM_L);
        doc.move_cursor(1, false);
        doc.replace_selection(EXT_U);
        assert_eq!(doc.text(), format!("{FLAT}{EXT_U}{PALM_L}"));
        assert_eq!(doc.selection(), Selection::caret(2));
        assert!(doc.is_modified());
    }

    #[test]
    fn every_edit_undoes_and_redoes_exactly() {
        let mut doc = sign(&format!("{FLAT}{EXT_U}{PALM_L}"));
        doc.select(Selection::range(1..3));
        doc.replace_selection(CHEST);
        doc.delete_backward();
        doc.set_gloss("HOUSE");
        let states = [
            (FLAT.to_string(), "HOUSE"),
            (FLAT.to_string(), ""),
            (format!("{FLAT}{CHEST}"), ""),
            (format!("{FLAT}{EXT_U}{PALM_L}"), ""),
        ];
        assert_eq!(
            (doc.text().to_owned(), doc.gloss()),
            (states[0].0.clone(), states[0].1)
        );
        for (text, gloss) in &states[1..] {
            assert!(doc.undo());
            assert_eq!((doc.text(), doc.gloss()), (text.as_str(), *gloss));
        }
        assert!(!doc.undo());
        assert_eq!(doc.selection(), Selection::range(1..3));
        for (text, gloss) in states[..3].iter().rev() {
            assert!(doc.redo());
            assert_eq!((doc.text(), doc.gloss()), (text.as_str(), *gloss));
        }
        assert!(!doc.redo());
    }

    #[test]
    fn every_edit_re_analyses_the_sign() {
        let mut doc = sign("");
        assert!(
            !doc.analysis().parsed().is_ok(),
            "an empty sign is an error"
        );
        doc.replace_selection(FLAT);
        assert!(doc.analysis().parsed().is_ok());
        doc.replace_selection("x");
        let diagnostic = &doc.analysis().parsed().diagnostics[0];
        assert_eq!(diagnostic.span.start, 1);
        doc.undo();
        assert!(doc.analysis().parsed().is_ok());
    }

    #[test]
    fn backspace_and_delete_at_the_edges_do_nothing() {
        let mut doc = sign(FLAT);
        doc.delete_forward();
        assert_eq!(doc.text(), FLAT);
        doc.move_cursor(0, false);
        doc.delete_backward();
        assert_eq!(doc.text(), FLAT);
        assert!(!doc.can_undo());
        doc.delete_forward();
        assert_eq!(doc.text(), "");
    }

    #[test]
    fn pasting_names_inserts_symbols_and_reports_unknown_names() {
        let mut doc = sign("");
        let problems = doc.paste("hamflathand,hamextfingeru,hamnosuchthing");
        assert_eq!(doc.text(), format!("{FLAT}{EXT_U}"));
        assert_eq!(problems.len(), 1);
        assert!(problems[0].message.contains("hamnosuchthing"));
        doc.paste(PALM_L);
        assert_eq!(doc.text(), format!("{FLAT}{EXT_U}{PALM_L}"));
    }

    #[test]
    fn shift_selection_extends_from_the_anchor() {
        let mut doc = sign(&format!("{FLAT}{EXT_U}{PALM_L}"));
        doc.move_cursor(1, false);
        doc.move_cursor(3, true);
        assert_eq!(doc.selected_text(), format!("{EXT_U}{PALM_L}"));
    }
}
