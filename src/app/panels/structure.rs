//! Above the 3D preview: the explanation of the symbol the transcriber is looking at (under
//! the pointer, else at the caret), and, folded away until opened, the sign read symbol by
//! symbol with the category of each, so the structure of the notation can be checked.

use super::{LIST_GLYPH_SIZE, glyph_text, severity_color};
use crate::app::document::SignDocument;
use crate::notation::symbols;
use egui::{RichText, Ui};

/// Glyph size of the explained symbol: two text lines high, so the explanation leaves the
/// preview under it most of the centre.
const HEADER_GLYPH_SIZE: f32 = 40.0;

/// Height of the open symbol list before it scrolls: about six rows, so the preview keeps
/// most of the centre.
const SYMBOL_LIST_HEIGHT: f32 = 190.0;

/// Draws the explanation and the symbol list; returns the symbol clicked in the list.
pub fn show(ui: &mut Ui, doc: &SignDocument, explained: Option<usize>) -> Option<usize> {
    let analysis = doc.analysis();
    match explained {
        Some(index) => explanation(ui, doc, index),
        None => {
            ui.weak("The sign is empty: the symbol at the caret is explained here.");
        }
    }
    let mut clicked = None;
    let selected = doc.selection().symbols();
    egui::CollapsingHeader::new("Sign, symbol by symbol")
        .default_open(false)
        .show(ui, |ui| {
            egui::ScrollArea::vertical()
                .max_height(SYMBOL_LIST_HEIGHT)
                .auto_shrink([false, true])
                .show(ui, |ui| {
                    egui::Grid::new("structure grid")
                        .striped(true)
                        .num_columns(4)
                        .show(ui, |ui| {
                            for (index, &c) in analysis.symbols().iter().enumerate() {
                                let is_selected = selected.contains(&index)
                                    || explained == Some(index) && selected.is_empty();
                                if ui
                                    .selectable_label(is_selected, format!("{}", index + 1))
                                    .clicked()
                                {
                                    clicked = Some(index);
                                }
                                ui.label(glyph_text(c, LIST_GLYPH_SIZE));
                                match symbols::by_char(c) {
                                    Some(symbol) => {
                                        ui.label(symbol.name);
                                        ui.weak(symbol.category.as_str());
                                    }
                                    None => {
                                        ui.label("-");
                                        ui.weak("not a symbol");
                                    }
                                }
                                ui.end_row();
                            }
                        });
                });
        });
    clicked
}

fn explanation(ui: &mut Ui, doc: &SignDocument, index: usize) {
    let analysis = doc.analysis();
    let c = analysis.symbols()[index];
    ui.horizontal(|ui| {
        ui.label(glyph_text(c, HEADER_GLYPH_SIZE));
        ui.vertical(|ui| match analysis.symbol(index) {
            Some(symbol) => {
                ui.horizontal(|ui| {
                    ui.label(RichText::new(symbol.name).strong().size(16.0));
                    ui.weak(format!(
                        "symbol {} of {} · {}",
                        index + 1,
                        doc.len(),
                        symbol.category.as_str()
                    ));
                });
                ui.label(symbol.meaning);
            }
            None => {
                ui.label(format!(
                    "symbol {} of {}: U+{:04X} is not a HamNoSys symbol",
                    index + 1,
                    doc.len(),
                    c as u32
                ));
            }
        });
    });
    for diagnostic in analysis.diagnostics_at(index) {
        ui.colored_label(severity_color(diagnostic.severity), &diagnostic.message);
    }
}
