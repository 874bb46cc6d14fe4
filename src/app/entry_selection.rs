//! The entries selected in the lexicon panel's result list, as a file manager selects files:
//! a click selects one entry, Ctrl+click adds or removes one, Shift+click selects the range
//! from the last clicked entry. The selection keeps the order entries were added in, which is
//! the order "Play selection" performs them and "Export selection" writes them.

use crate::lexicon::EntryId;

/// How a result was clicked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClickKind {
    /// A plain click: this entry alone.
    Only,
    /// Ctrl (Cmd on macOS) + click: add it, or take it out if it was in.
    Toggle,
    /// Shift + click: every entry between the anchor and this one, in list order.
    Range,
}

impl ClickKind {
    /// The kind of click the held modifiers make.
    pub fn from_modifiers(modifiers: egui::Modifiers) -> ClickKind {
        if modifiers.shift {
            ClickKind::Range
        } else if modifiers.command {
            ClickKind::Toggle
        } else {
            ClickKind::Only
        }
    }
}

/// An ordered set of entries, with the anchor a Shift+click range starts from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EntrySelection {
    entries: Vec<EntryId>,
    anchor: Option<EntryId>,
}

impl EntrySelection {
    /// The selected entries, in the order they were added.
    pub fn entries(&self) -> &[EntryId] {
        &self.entries
    }

    /// True when `id` is selected.
    pub fn contains(&self, id: &EntryId) -> bool {
        self.entries.contains(id)
    }

    /// Number of entries selected.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True when nothing is selected.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entry clicked last (what rename, duplicate, delete and history act on), if it is
    /// still selected.
    pub fn anchor(&self) -> Option<&EntryId> {
        self.anchor.as_ref().filter(|id| self.contains(id))
    }

    /// `id` alone.
    pub fn select_only(&mut self, id: EntryId) {
        self.entries = vec![id.clone()];
        self.anchor = Some(id);
    }

    /// Nothing.
    pub fn clear(&mut self) {
        self.entries.clear();
        self.anchor = None;
    }

    /// Takes `id` out (the entry was deleted).
    pub fn remove(&mut self, id: &EntryId) {
        self.entries.retain(|e| e != id);
    }

    /// Applies a click on `id`, whose list is `list` (the result list shown, in order).
    pub fn click(&mut self, id: &EntryId, kind: ClickKind, list: &[EntryId]) {
        match kind {
            ClickKind::Only => self.select_only(id.clone()),
            ClickKind::Toggle => {
                if self.contains(id) {
                    self.remove(id);
                } else {
                    self.entries.push(id.clone());
                }
                self.anchor = Some(id.clone());
            }
            ClickKind::Range => {
                let from = self
                    .anchor()
                    .and_then(|anchor| list.iter().position(|e| e == anchor));
                let to = list.iter().position(|e| e == id);
                match (from, to) {
                    (Some(from), Some(to)) => {
                        let range = if from <= to { from..=to } else { to..=from };
                        for entry in &list[range] {
                            if !self.contains(entry) {
                                self.entries.push(entry.clone());
                            }
                        }
                    }
                    _ => self.select_only(id.clone()),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids(n: usize) -> Vec<EntryId> {
        (0..n)
            .map(|i| format!("01HAAAAAAAAAAAAAAAAAAAAAA{i}").parse().unwrap())
            .collect()
    }

    #[test]
    fn a_plain_click_selects_one_entry() {
        let list = ids(5);
        let mut selection = EntrySelection::default();
        selection.click(&list[1], ClickKind::Only, &list);
        selection.click(&list[3], ClickKind::Only, &list);
        assert_eq!(selection.entries(), &list[3..4]);
        assert_eq!(selection.anchor(), Some(&list[3]));
    }

    #[test]
    fn ctrl_click_adds_in_click_order_and_removes() {
        let list = ids(5);
        let mut selection = EntrySelection::default();
        selection.click(&list[3], ClickKind::Only, &list);
        selection.click(&list[0], ClickKind::Toggle, &list);
        selection.click(&list[4], ClickKind::Toggle, &list);
        assert_eq!(
            selection.entries(),
            &[list[3].clone(), list[0].clone(), list[4].clone()]
        );
        selection.click(&list[0], ClickKind::Toggle, &list);
        assert_eq!(selection.entries(), &[list[3].clone(), list[4].clone()]);
        assert_eq!(selection.anchor(), None, "the anchor was taken out");
    }

    #[test]
    fn shift_click_adds_the_range_from_the_anchor_either_way() {
        let list = ids(6);
        let mut selection = EntrySelection::default();
        selection.click(&list[4], ClickKind::Only, &list);
        selection.click(&list[2], ClickKind::Range, &list);
        assert_eq!(
            selection.entries(),
            &[list[4].clone(), list[2].clone(), list[3].clone()]
        );
        // Without an anchor a Shift+click is a plain click.
        let mut fresh = EntrySelection::default();
        fresh.click(&list[1], ClickKind::Range, &list);
        assert_eq!(fresh.entries(), &list[1..2]);
    }
}
