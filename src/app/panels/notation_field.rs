//! The notation field: the sign drawn as HamNoSys glyphs, with caret and selection, keyboard
//! editing, copy/paste of PUA text, entry of symbols by name with completion, diagnostics
//! underlined at their span (message on hover), and drops from the palette.

use super::{PaletteDrag, severity_color, symbol_tooltip};
use crate::app::completion::complete;
use crate::app::document::SignDocument;
use crate::app::fonts::{FIELD_GLYPH_SIZE, hamnosys_font, invisible_symbol_label};
use crate::notation::{Diagnostic, names, symbols};
use egui::epaint::text::{Galley, LayoutJob, TextFormat, cursor::CCursor};
use egui::{
    Color32, Event, FontId, Id, Key, Modifiers, Pos2, Rect, Sense, Stroke, Ui, Vec2, WidgetInfo,
    vec2,
};
use std::sync::Arc;

/// Inner margin between the field's frame and the glyphs, in points.
const PADDING: f32 = 8.0;
/// Size of the text used for invisible symbols (TAB, LF, …) and non-HamNoSys characters.
const LABEL_SIZE: f32 = 12.0;
/// Diagnostics under a zero-width glyph (a modifier overprinting its base) still get an
/// underline this wide, so they can be seen and hovered.
const MIN_UNDERLINE_WIDTH: f32 = 8.0;
/// Height of the squiggle drawn under a diagnostic's span.
const SQUIGGLE_AMPLITUDE: f32 = 1.5;
/// Horizontal period of that squiggle.
const SQUIGGLE_PERIOD: f32 = 4.0;

/// The name being typed for keyboard entry, and which completion is chosen.
#[derive(Clone, Debug, Default)]
pub struct NameEntry {
    /// What has been typed since the last symbol was inserted.
    pub typed: String,
    /// Index of the chosen completion (Up/Down move it).
    pub chosen: usize,
    /// The pointer was over the completion list last frame: a click on it takes the focus
    /// from the field, and the list must stay up for that click to land.
    popup_hovered: bool,
}

impl NameEntry {
    fn clear(&mut self) {
        self.typed.clear();
        self.chosen = 0;
        self.popup_hovered = false;
    }
}

/// What the field reports back to the editor.
pub struct FieldOutput {
    /// Names that could not be read from pasted text.
    pub paste_problems: Vec<Diagnostic>,
    /// True if the field asked for the symbol explanation to follow the pointer.
    pub hovered_symbol: Option<usize>,
}

/// The notation field's widget id, so other panels can give it the keyboard focus back.
pub fn field_id() -> Id {
    Id::unique("signloom.notation_field")
}

/// Draws the field and applies the user's edits to `doc`.
pub fn show(ui: &mut Ui, doc: &mut SignDocument, entry: &mut NameEntry) -> FieldOutput {
    let id = field_id();
    let width = ui.available_width();
    let layout = GlyphLayout::new(ui, doc, width - 2.0 * PADDING);
    let height = layout.galley.size().y.max(FIELD_GLYPH_SIZE * 1.4) + 2.0 * PADDING;
    let (_, rect) = ui.allocate_space(vec2(width, height));
    let response = ui.interact(rect, id, Sense::click_and_drag());
    let origin = rect.min + Vec2::splat(PADDING);
    let mut output = FieldOutput {
        paste_problems: Vec::new(),
        hovered_symbol: None,
    };

    let text = names::to_names(doc.text());
    response.widget_info(|| {
        let mut info = WidgetInfo::text_edit(true, &text, &text, "HamNoSys");
        info.label = Some("Notation".to_owned());
        info
    });

    // Pointer: press places the caret (Shift extends), dragging selects.
    if let Some(pointer) = response.interact_pointer_pos() {
        let index = layout.boundary_at(pointer - origin);
        let (pressed, shift) = ui.input(|i| (i.pointer.primary_pressed(), i.modifiers.shift));
        if pressed {
            entry.clear();
            doc.move_cursor(index, shift);
            response.request_focus();
        } else if response.dragged() {
            doc.move_cursor(index, true);
        }
    }
    if let Some(drag) = response.dnd_release_payload::<PaletteDrag>() {
        if let Some(pointer) = ui.input(|i| i.pointer.interact_pos()) {
            doc.move_cursor(layout.boundary_at(pointer - origin), false);
        }
        doc.replace_selection(&drag.0.to_string());
        response.request_focus();
    }

    let focused = response.has_focus();
    if focused {
        ui.memory_mut(|m| {
            m.set_focus_lock_filter(
                id,
                egui::EventFilter {
                    tab: true,
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    escape: true,
                },
            );
        });
        output.paste_problems = handle_keyboard(ui, doc, entry);
    }

    // The text may have changed: lay it out again before painting.
    let layout = GlyphLayout::new(ui, doc, width - 2.0 * PADDING);
    paint(ui, rect, origin, &layout, doc, focused);
    if let Some(hover) = response.hover_pos() {
        let drop_preview = response.dnd_hover_payload::<PaletteDrag>().is_some();
        if drop_preview {
            let caret = layout.caret_rect(layout.boundary_at(hover - origin));
            let caret = caret.translate(origin.to_vec2());
            ui.painter().line_segment(
                [caret.center_top(), caret.center_bottom()],
                Stroke::new(2.0, ui.visuals().selection.stroke.color),
            );
        } else if let Some(index) = layout.symbol_at(hover - origin) {
            output.hovered_symbol = Some(index);
            let diagnostics: Vec<&Diagnostic> = doc.analysis().diagnostics_at(index).collect();
            let symbol_char = doc.analysis().symbols()[index];
            response.on_hover_ui_at_pointer(|ui| {
                symbol_tooltip(ui, symbol_char);
                for diagnostic in diagnostics {
                    ui.colored_label(severity_color(diagnostic.severity), &diagnostic.message);
                }
            });
        }
    }
    if !entry.typed.is_empty() {
        if focused || entry.popup_hovered {
            completion_popup(ui, rect, doc, entry);
        } else {
            // The transcriber went elsewhere: the half-typed name is abandoned.
            entry.clear();
        }
    }
    output
}

/// Applies this frame's keyboard events to the sign.
fn handle_keyboard(ui: &Ui, doc: &mut SignDocument, entry: &mut NameEntry) -> Vec<Diagnostic> {
    let mut problems = Vec::new();
    for event in ui.input(|i| i.events.clone()) {
        match event {
            Event::Text(text) => text.chars().for_each(|c| type_char(doc, entry, c)),
            Event::Copy | Event::Cut if !doc.selection().is_caret() => {
                ui.ctx().copy_text(doc.selected_text());
                if matches!(event, Event::Cut) {
                    doc.replace_selection("");
                }
            }
            Event::Paste(pasted) => {
                entry.clear();
                problems.extend(doc.paste(&pasted));
            }
            Event::Key {
                key,
                pressed: true,
                modifiers,
                ..
            } => press_key(doc, entry, key, modifiers),
            _ => {}
        }
    }
    problems
}

/// A typed character: letters and digits build a symbol name; space or comma after a name
/// accepts its completion; anything else (HamNoSys punctuation, PUA characters from a
/// HamNoSys keyboard layout) is inserted as it is, and the parser judges it.
fn type_char(doc: &mut SignDocument, entry: &mut NameEntry, c: char) {
    if c.is_ascii_alphanumeric() {
        entry.typed.push(c);
        entry.chosen = 0;
    } else if !entry.typed.is_empty() && (c == ' ' || c == ',') {
        accept_completion(doc, entry);
    } else {
        entry.clear();
        doc.replace_selection(&c.to_string());
    }
}

/// Inserts the chosen completion of the typed name, if there is one.
fn accept_completion(doc: &mut SignDocument, entry: &mut NameEntry) {
    if let Some(symbol) = complete(&entry.typed).get(entry.chosen) {
        doc.replace_selection(&symbol.code.to_string());
        entry.clear();
    }
}

fn press_key(doc: &mut SignDocument, entry: &mut NameEntry, key: Key, modifiers: Modifiers) {
    let selection = doc.selection();
    let naming = !entry.typed.is_empty();
    match key {
        Key::Enter | Key::Tab if naming => accept_completion(doc, entry),
        Key::Escape => entry.clear(),
        Key::Backspace if naming => {
            entry.typed.pop();
            entry.chosen = 0;
        }
        Key::Backspace => doc.delete_backward(),
        Key::Delete => {
            entry.clear();
            doc.delete_forward();
        }
        Key::ArrowUp if naming => entry.chosen = entry.chosen.saturating_sub(1),
        Key::ArrowDown if naming => {
            let available = complete(&entry.typed).len();
            entry.chosen = (entry.chosen + 1).min(available.saturating_sub(1));
        }
        Key::ArrowLeft | Key::ArrowRight | Key::Home | Key::End => {
            entry.clear();
            let target = match key {
                Key::ArrowLeft if !modifiers.shift && !selection.is_caret() => {
                    selection.symbols().start
                }
                Key::ArrowRight if !modifiers.shift && !selection.is_caret() => {
                    selection.symbols().end
                }
                Key::ArrowLeft => selection.cursor.saturating_sub(1),
                Key::ArrowRight => selection.cursor + 1,
                Key::Home => 0,
                _ => doc.len(),
            };
            doc.move_cursor(target, modifiers.shift);
        }
        Key::A if modifiers.command => {
            entry.clear();
            doc.select(crate::app::selection::Selection::range(0..doc.len()));
        }
        _ => {}
    }
}

/// The laid-out glyphs of a sign, with the display offset of every symbol (an invisible symbol
/// is drawn as a multi-letter label, so display offsets and symbol indices differ).
struct GlyphLayout {
    galley: Arc<Galley>,
    /// Display character offset where symbol `i` starts; one more entry for the end.
    offsets: Vec<usize>,
}

impl GlyphLayout {
    fn new(ui: &Ui, doc: &SignDocument, wrap_width: f32) -> GlyphLayout {
        let visuals = ui.visuals();
        let glyph =
            TextFormat::simple(hamnosys_font(FIELD_GLYPH_SIZE), visuals.strong_text_color());
        let label = TextFormat {
            background: visuals.faint_bg_color,
            valign: egui::Align::Center,
            ..TextFormat::simple(FontId::proportional(LABEL_SIZE), visuals.weak_text_color())
        };
        let mut job = LayoutJob::default();
        job.wrap.max_width = wrap_width.max(FIELD_GLYPH_SIZE);
        let mut offsets = Vec::with_capacity(doc.len() + 1);
        let mut offset = 0;
        for &c in doc.analysis().symbols() {
            offsets.push(offset);
            let (shown, format) = match symbols::by_char(c) {
                Some(symbol) if symbol.name == "hamspace" => (" ".to_owned(), &glyph),
                Some(symbol) => match invisible_symbol_label(symbol) {
                    Some(text) => (format!(" {text} "), &label),
                    None => (c.to_string(), &glyph),
                },
                None if c.is_ascii_graphic() => (format!(" {c} "), &label),
                None => (format!(" U+{:04X} ", c as u32), &label),
            };
            offset += shown.chars().count();
            job.append(&shown, 0.0, format.clone());
        }
        offsets.push(offset);
        if doc.is_empty() {
            // Keeps the row height of the glyph font for the caret in an empty field.
            job.append("", 0.0, glyph);
        }
        let galley = ui.painter().layout_job(job);
        GlyphLayout { galley, offsets }
    }

    fn symbol_count(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The caret's rectangle before symbol `index`, relative to the galley's origin.
    fn caret_rect(&self, index: usize) -> Rect {
        let offset = self.offsets[index.min(self.symbol_count())];
        self.galley.pos_from_cursor(CCursor::new(offset))
    }

    /// The rectangle of symbol `index` (zero width for a modifier that overprints its base).
    fn symbol_rect(&self, index: usize) -> Rect {
        let start = self.caret_rect(index);
        let end = self.caret_rect(index + 1);
        if (end.center().y - start.center().y).abs() < 1.0 {
            Rect::from_x_y_ranges(start.min.x..=end.max.x, start.y_range())
        } else {
            Rect::from_x_y_ranges(start.min.x..=self.galley.rect.max.x, start.y_range())
        }
    }

    /// The caret position nearest to `pos` (relative to the galley's origin).
    fn boundary_at(&self, pos: Vec2) -> usize {
        let display = self.galley.cursor_from_pos(pos).index.0;
        match self.offsets.binary_search(&display) {
            Ok(index) => index,
            Err(next) => {
                let before = next - 1;
                let middle = (self.offsets[before] + self.offsets[next]) / 2;
                if display <= middle { before } else { next }
            }
        }
    }

    /// The symbol whose glyph is under `pos`, if any.
    fn symbol_at(&self, pos: Vec2) -> Option<usize> {
        let pos = Pos2::ZERO + pos;
        (0..self.symbol_count()).find(|&i| {
            let rect = self.symbol_rect(i);
            rect.width() > 0.0 && rect.contains(pos)
        })
    }
}

fn paint(
    ui: &Ui,
    rect: Rect,
    origin: Pos2,
    layout: &GlyphLayout,
    doc: &SignDocument,
    focused: bool,
) {
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let frame_stroke = if focused {
        visuals.selection.stroke
    } else {
        visuals.widgets.inactive.bg_stroke
    };
    painter.rect(
        rect,
        visuals.widgets.inactive.corner_radius,
        visuals.extreme_bg_color,
        frame_stroke,
        egui::StrokeKind::Inside,
    );
    let offset = origin.to_vec2();
    for index in doc.selection().symbols() {
        let mut selected = layout.symbol_rect(index).translate(offset);
        if selected.width() < 1.0 {
            selected = selected.expand2(vec2(MIN_UNDERLINE_WIDTH / 2.0, 0.0));
        }
        painter.rect_filled(selected, 2.0, visuals.selection.bg_fill);
    }
    if doc.is_empty() {
        painter.text(
            origin + vec2(2.0, layout.galley.size().y / 2.0),
            egui::Align2::LEFT_CENTER,
            "Click a symbol in the palette, drag one here, or type its name (flat, extfingeru, …)",
            FontId::proportional(13.0),
            visuals.weak_text_color(),
        );
    }
    painter.galley(origin, layout.galley.clone(), visuals.strong_text_color());
    for diagnostic in &doc.analysis().parsed().diagnostics {
        let color = severity_color(diagnostic.severity);
        let span = diagnostic.span;
        if span.is_empty() {
            let at = layout.caret_rect(span.start).translate(offset);
            let tip = at.center_bottom();
            painter.add(egui::Shape::convex_polygon(
                vec![tip + vec2(-4.0, 5.0), tip + vec2(4.0, 5.0), tip],
                color,
                Stroke::NONE,
            ));
            continue;
        }
        for index in span.start..span.end.min(layout.symbol_count()) {
            let mut under = layout.symbol_rect(index).translate(offset);
            if under.width() < MIN_UNDERLINE_WIDTH {
                under = under.expand2(vec2((MIN_UNDERLINE_WIDTH - under.width()) / 2.0, 0.0));
            }
            squiggle(&painter, under.left_bottom(), under.right_bottom(), color);
        }
    }
    if focused {
        let caret = layout.caret_rect(doc.selection().cursor).translate(offset);
        painter.line_segment(
            [caret.center_top(), caret.center_bottom()],
            Stroke::new(2.0, visuals.text_cursor.stroke.color),
        );
    }
}

/// A wavy underline from `from` to `to` (same height), in the style of spell checkers.
fn squiggle(painter: &egui::Painter, from: Pos2, to: Pos2, color: Color32) {
    let steps = ((to.x - from.x) / (SQUIGGLE_PERIOD / 2.0)).ceil().max(1.0) as usize;
    let points: Vec<Pos2> = (0..=steps)
        .map(|step| {
            let x = (from.x + step as f32 * SQUIGGLE_PERIOD / 2.0).min(to.x);
            let y = from.y - 2.0
                + if step % 2 == 0 {
                    0.0
                } else {
                    SQUIGGLE_AMPLITUDE * 2.0
                };
            Pos2::new(x, y)
        })
        .collect();
    painter.add(egui::Shape::line(points, Stroke::new(1.5, color)));
}

/// The completions of the typed name under the field; click or Enter inserts one.
fn completion_popup(ui: &Ui, field: Rect, doc: &mut SignDocument, entry: &mut NameEntry) {
    let completions = complete(&entry.typed);
    let mut accepted = None;
    let area = egui::Area::new(field_id().with("completions"))
        .order(egui::Order::Foreground)
        .fixed_pos(field.left_bottom() + vec2(0.0, 2.0))
        .show(ui.ctx(), |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label("Symbol name:");
                    ui.monospace(&entry.typed);
                });
                if completions.is_empty() {
                    ui.colored_label(
                        ui.visuals().warn_fg_color,
                        format!("no symbol name contains '{}'", entry.typed),
                    );
                }
                for (index, symbol) in completions.iter().enumerate() {
                    let row = ui.horizontal(|ui| {
                        ui.label(
                            egui::RichText::new(symbol.code.to_string())
                                .font(hamnosys_font(super::LIST_GLYPH_SIZE)),
                        );
                        let choice = ui.selectable_label(index == entry.chosen, symbol.name);
                        choice.widget_info(|| {
                            WidgetInfo::selected(
                                egui::Role::Button,
                                true,
                                index == entry.chosen,
                                format!("{} (completion)", symbol.name),
                            )
                        });
                        choice
                    });
                    if row.inner.clicked() {
                        accepted = Some(index);
                    }
                }
                ui.weak("Enter, Tab or space inserts · Up/Down choose · Esc cancels");
            });
        });
    entry.popup_hovered = area.response.contains_pointer();
    if let Some(index) = accepted {
        entry.chosen = index;
        accept_completion(doc, entry);
        ui.memory_mut(|m| m.request_focus(field_id()));
    }
}
