//! The problems list: every diagnostic of the current sign (click one to select its symbols
//! in the notation field), what lowering to the gestural form had to remark, what reading the file found in this sign (with line:column), and
//! names that could not be read from the last paste.

use super::severity_color;
use crate::notation::{Diagnostic, Span};
use crate::sigml::SigmlDiagnostic;
use egui::{RichText, Ui};

/// Draws the list; returns the span of the diagnostic clicked this frame.
pub fn show(
    ui: &mut Ui,
    diagnostics: &[Diagnostic],
    lowering: &[Diagnostic],
    paste_problems: &[Diagnostic],
    read_problems: &[SigmlDiagnostic],
) -> Option<Span> {
    let mut clicked = None;
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            if diagnostics.is_empty()
                && lowering.is_empty()
                && paste_problems.is_empty()
                && read_problems.is_empty()
            {
                ui.weak("No problems: the sign is well-formed.");
            }
            for diagnostic in diagnostics {
                let text = RichText::new(format!(
                    "{}  {}  {}",
                    diagnostic.severity.as_str(),
                    span_text(diagnostic.span),
                    diagnostic.text()
                ))
                .color(severity_color(diagnostic.severity));
                let row = ui
                    .selectable_label(false, text)
                    .on_hover_text("Select these symbols in the notation field");
                if row.clicked() {
                    clicked = Some(diagnostic.span);
                }
            }
            for remark in lowering {
                ui.colored_label(
                    severity_color(remark.severity),
                    format!(
                        "gestural form, {}: {}",
                        span_text(remark.span),
                        remark.text()
                    ),
                );
            }
            for problem in paste_problems {
                ui.colored_label(
                    severity_color(problem.severity),
                    format!(
                        "pasted text, name {}: {}",
                        problem.span.start + 1,
                        problem.text()
                    ),
                );
            }
            for problem in read_problems {
                ui.colored_label(
                    severity_color(problem.diagnostic.severity),
                    format!(
                        "in the file, line {}: {}",
                        problem.position,
                        problem.diagnostic.text()
                    ),
                );
            }
        });
    clicked
}

/// "symbol 3" or "symbols 3–5" (counting from 1, as a transcriber counts), or "at 3" for a
/// point between symbols.
fn span_text(span: Span) -> String {
    match span.len() {
        0 => format!("before symbol {}", span.start + 1),
        1 => format!("symbol {}", span.start + 1),
        _ => format!("symbols {}-{}", span.start + 1, span.end),
    }
}
