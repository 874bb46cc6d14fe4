//! Cursor and selection in a sign, in symbol indices (the same positions diagnostics and
//! SiGML `hamnosys_manual` elements use).

use std::ops::Range;

/// A selection: `anchor` is where it started, `cursor` where the caret is. Equal for a caret.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// The fixed end (where a Shift-selection began).
    pub anchor: usize,
    /// The moving end, where the caret is drawn.
    pub cursor: usize,
}

impl Selection {
    /// A caret between symbols `index - 1` and `index`.
    pub fn caret(index: usize) -> Selection {
        Selection {
            anchor: index,
            cursor: index,
        }
    }

    /// The selection of the symbols in `range`, caret at its end.
    pub fn range(range: Range<usize>) -> Selection {
        Selection {
            anchor: range.start,
            cursor: range.end,
        }
    }

    /// The symbols covered, in order.
    pub fn symbols(self) -> Range<usize> {
        self.anchor.min(self.cursor)..self.anchor.max(self.cursor)
    }

    /// True for a caret (nothing selected).
    pub fn is_caret(self) -> bool {
        self.anchor == self.cursor
    }

    /// The same selection with both ends no further than `len`.
    pub fn clamped(self, len: usize) -> Selection {
        Selection {
            anchor: self.anchor.min(len),
            cursor: self.cursor.min(len),
        }
    }

    /// The symbol a transcriber is looking at: the first selected one, or for a caret the
    /// symbol just before it (the one just written), or the first symbol at the start.
    pub fn focused_symbol(self, len: usize) -> Option<usize> {
        if len == 0 {
            return None;
        }
        let range = self.symbols();
        Some(if range.is_empty() {
            range.start.saturating_sub(1).min(len - 1)
        } else {
            range.start.min(len - 1)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backwards_selection_covers_the_same_symbols() {
        let selection = Selection {
            anchor: 4,
            cursor: 1,
        };
        assert_eq!(selection.symbols(), 1..4);
        assert!(!selection.is_caret());
    }

    #[test]
    fn focused_symbol_is_the_one_before_the_caret() {
        assert_eq!(Selection::caret(3).focused_symbol(5), Some(2));
        assert_eq!(Selection::caret(0).focused_symbol(5), Some(0));
        assert_eq!(Selection::range(2..4).focused_symbol(5), Some(2));
        assert_eq!(Selection::caret(0).focused_symbol(0), None);
        assert_eq!(Selection::caret(9).focused_symbol(5), Some(4));
    }
}
