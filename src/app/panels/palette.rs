//! The glyph palette panel: every symbol in the groups of the palette file, drawn in the
//! HamNoSys font, with a tooltip (name, meaning), a search box over names and meanings, click
//! to insert at the caret and drag onto the notation field to insert where it is dropped.

use super::{PaletteDrag, glyph_text, symbol_tooltip};
use crate::app::fonts::PALETTE_GLYPH_SIZE;
use crate::app::palette::{Palette, matches_query};
use crate::notation::Symbol;
use egui::{Button, Id, Role, Sense, Ui, WidgetInfo, vec2};

/// Side of a palette button: the glyph plus a small margin, so rows line up as a grid.
const BUTTON_SIZE: f32 = PALETTE_GLYPH_SIZE + 6.0;

/// The search box's id (undo/redo shortcuts leave a focused text box alone).
pub fn search_id() -> Id {
    Id::unique("signloom.palette_search")
}

/// Draws the palette; returns the symbol clicked this frame, if any.
pub fn show(ui: &mut Ui, palette: &Palette, query: &mut String) -> Option<&'static Symbol> {
    ui.horizontal(|ui| {
        let label = ui.label("Search");
        ui.add(
            egui::TextEdit::singleline(query)
                .id(search_id())
                .hint_text("name or meaning, e.g. index, circle up")
                .desired_width(f32::INFINITY),
        )
        .labelled_by(label.id);
    });
    ui.separator();
    let mut clicked = None;
    let searching = !query.trim().is_empty();
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            let mut found = 0;
            for group in &palette.groups {
                let rows: Vec<Vec<&'static Symbol>> = group
                    .rows
                    .iter()
                    .map(|row| {
                        row.iter()
                            .copied()
                            .filter(|s| matches_query(s, query))
                            .collect()
                    })
                    .filter(|row: &Vec<_>| !row.is_empty())
                    .collect();
                if rows.is_empty() {
                    continue;
                }
                found += rows.iter().map(Vec::len).sum::<usize>();
                egui::CollapsingHeader::new(&group.label)
                    .id_salt(("palette group", &group.label, searching))
                    .default_open(true)
                    .show(ui, |ui| {
                        for row in &rows {
                            ui.horizontal_wrapped(|ui| {
                                ui.spacing_mut().item_spacing = vec2(2.0, 2.0);
                                for symbol in row {
                                    if symbol_button(ui, symbol) {
                                        clicked = Some(*symbol);
                                    }
                                }
                            });
                        }
                    });
            }
            if found == 0 {
                ui.weak(format!(
                    "No symbol name or meaning contains '{}'.",
                    query.trim()
                ));
            }
        });
    clicked
}

/// One palette button; true when clicked.
fn symbol_button(ui: &mut Ui, symbol: &'static Symbol) -> bool {
    let response = ui
        .add(
            Button::new(glyph_text(symbol.code, PALETTE_GLYPH_SIZE))
                .min_size(vec2(BUTTON_SIZE, BUTTON_SIZE))
                .sense(Sense::click_and_drag()),
        )
        .on_hover_ui(|ui| symbol_tooltip(ui, symbol.code));
    response.widget_info(|| WidgetInfo::labeled(Role::Button, true, symbol.name));
    response.dnd_set_drag_payload(PaletteDrag(symbol.code));
    if response.dragged()
        && let Some(pointer) = ui.ctx().pointer_interact_pos()
    {
        let layer = egui::LayerId::new(egui::Order::Tooltip, Id::unique("palette drag"));
        ui.ctx().layer_painter(layer).text(
            pointer + vec2(12.0, 12.0),
            egui::Align2::LEFT_TOP,
            symbol.code,
            crate::app::fonts::hamnosys_font(PALETTE_GLYPH_SIZE),
            ui.visuals().strong_text_color(),
        );
    }
    response.clicked()
}
