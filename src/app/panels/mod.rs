//! The editor's panels, one file each, and what they share: severity colours, the symbol
//! tooltip and the drag-and-drop payload of the palette.

pub mod avatar_picker;
pub mod lexicon;
pub mod lexicon_tools;
pub mod notation_field;
pub mod palette;
pub mod problems;
pub mod recovery;
pub mod sigml_tree;
pub mod signs;
pub mod sites;
pub mod structure;

use crate::app::fonts::{hamnosys_font, invisible_symbol_label};
use crate::notation::{Severity, symbols};
use egui::{Color32, RichText, Ui};

/// Red for errors: the sign is not well-formed.
pub const ERROR_COLOR: Color32 = Color32::from_rgb(220, 50, 47);
/// Amber for warnings: accepted but probably not meant.
pub const WARNING_COLOR: Color32 = Color32::from_rgb(215, 150, 0);
/// Glyph size in lists (completions, problems, signs, structure).
pub const LIST_GLYPH_SIZE: f32 = 26.0;
/// Glyph size in the explanation of the focused symbol and in tooltips.
pub const EXPLAINED_GLYPH_SIZE: f32 = 60.0;

/// The colour a diagnostic of this severity is drawn in.
pub fn severity_color(severity: Severity) -> Color32 {
    match severity {
        Severity::Error => ERROR_COLOR,
        Severity::Warning => WARNING_COLOR,
    }
}

/// What is dragged from the palette onto the notation field: the symbol's character.
#[derive(Clone, Copy, Debug)]
pub struct PaletteDrag(pub char);

/// The symbol's glyph (or label) as rich text at `size`.
pub fn glyph_text(c: char, size: f32) -> RichText {
    match symbols::by_char(c).and_then(invisible_symbol_label) {
        Some(label) => RichText::new(label).monospace(),
        None if symbols::by_char(c).is_some() => {
            RichText::new(c.to_string()).font(hamnosys_font(size))
        }
        None => RichText::new(format!("U+{:04X}", c as u32)).monospace(),
    }
}

/// Glyph, name, category and meaning of the symbol `c` (or a note that it is not one).
pub fn symbol_tooltip(ui: &mut Ui, c: char) {
    match symbols::by_char(c) {
        Some(symbol) => {
            ui.horizontal(|ui| {
                ui.label(glyph_text(c, EXPLAINED_GLYPH_SIZE));
                ui.vertical(|ui| {
                    ui.strong(symbol.name);
                    ui.weak(symbol.category.as_str());
                });
            });
            ui.label(symbol.meaning);
        }
        None => {
            ui.colored_label(
                ERROR_COLOR,
                format!("U+{:04X} is not a HamNoSys symbol", c as u32),
            );
        }
    }
}
