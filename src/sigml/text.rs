//! The plain-text sign list: one sign per line, `gloss<TAB>hamnosys` or the bare HamNoSys,
//! written as private-use characters or as comma/space-separated symbol names.
//!
//! It is the text side of "HNS-SiGML ⇄ text": reading gives the same [`Sign`] model as SiGML
//! (an `hns_sign` with a gloss and a manual part), so every command treats both inputs alike,
//! and [`write`] is what `signloom convert --to text` produces.
//!
//! Reading rules: line endings may be `\n` or `\r\n`; blank lines without a tab are skipped
//! (they are not signs; a line with a tab is a sign, even an empty one); the first tab separates the gloss from the notation; spaces at the two ends of the
//! notation are layout, not `hamspace`. A notation made of ASCII names is read with
//! [`crate::notation::names`] one name at a time, so that an unknown name keeps its position:
//! it becomes an unknown manual element, exactly as an unknown element in SiGML does, and the
//! sign's symbol positions stay name positions.

use super::model::{HnsSign, ManualKind, ManualSymbol, SigmlDiagnostic, Sign, SignBody};
use super::tree::{Element, Position};
use crate::notation::{Span, names};

/// Separates the gloss from the notation on a line.
const GLOSS_SEPARATOR: char = '\t';

/// Reads every sign of a text sign list, in line order.
pub fn read(source: &str) -> Vec<Sign> {
    let source = source.strip_prefix('\u{FEFF}').unwrap_or(source);
    source
        .lines()
        .enumerate()
        .filter(|(_, line)| line.contains(GLOSS_SEPARATOR) || !line.trim().is_empty())
        .map(|(number, line)| read_line(line, number + 1))
        .collect()
}

fn read_line(line: &str, line_number: usize) -> Sign {
    let (gloss, notation, notation_start) = match line.split_once(GLOSS_SEPARATOR) {
        Some((gloss, notation)) => (gloss.trim(), notation, gloss.chars().count() + 1),
        None => ("", line, 0),
    };
    let leading = notation.len() - notation.trim_start_matches(' ').len();
    let column_base = notation_start + leading + 1;
    let notation = notation.trim_matches(' ');
    let position = |column_offset: usize| Position {
        line: line_number,
        column: column_base + column_offset,
    };
    let mut diagnostics = Vec::new();
    let manual = if names::looks_like_names(notation) {
        read_names(notation, position, &mut diagnostics)
    } else {
        notation
            .chars()
            .enumerate()
            .map(|(offset, c)| ManualSymbol {
                kind: ManualKind::Symbol(c),
                position: position(offset),
            })
            .collect()
    };
    Sign {
        body: SignBody::Hns(HnsSign {
            gloss: gloss.to_string(),
            manual,
            ..HnsSign::default()
        }),
        position: Position {
            line: line_number,
            column: 1,
        },
        diagnostics,
    }
}

/// Names are separated as [`names::from_names`] separates them: commas and/or whitespace.
fn is_name_separator(c: char) -> bool {
    c == ',' || c.is_whitespace()
}

fn read_names(
    notation: &str,
    position: impl Fn(usize) -> Position,
    diagnostics: &mut Vec<SigmlDiagnostic>,
) -> Vec<ManualSymbol> {
    let mut manual = Vec::new();
    let mut column = 0;
    for piece in notation.split_inclusive(is_name_separator) {
        let name = piece.trim_end_matches(is_name_separator);
        let here = position(column);
        column += piece.chars().count();
        if name.is_empty() {
            continue;
        }
        let index = manual.len();
        let read = names::from_names(name);
        for mut diagnostic in read.diagnostics {
            diagnostic.span = Span::at(index);
            diagnostics.push(SigmlDiagnostic::at_symbols(diagnostic, here));
        }
        let kind = match read.text.chars().next() {
            Some(c) => ManualKind::Symbol(c),
            None => ManualKind::Unknown(Element::new(name)),
        };
        manual.push(ManualSymbol {
            kind,
            position: here,
        });
    }
    manual
}

/// Writes one `gloss<TAB>hamnosys` line per sign, HamNoSys as private-use characters — except
/// for a sign that contains a layout token which is a control character (`hamtab`,
/// `hamlinefeed`, `hampagebreak`, `hamreturn`) or starts or ends with `hamspace`: such a sign
/// would not read back from a line, so it is written as symbol names instead.
/// A tab or line break inside a gloss would break the format; it is written as a space, and the
/// returned flag says whether that happened to any gloss.
pub fn write<'a>(signs: impl IntoIterator<Item = (&'a str, &'a str)>) -> (String, bool) {
    let mut out = String::new();
    let mut changed = false;
    for (gloss, text) in signs {
        let clean: String = gloss
            .chars()
            .map(|c| {
                if matches!(c, '\t' | '\n' | '\r') {
                    ' '
                } else {
                    c
                }
            })
            .collect();
        changed |= clean != gloss;
        out.push_str(&clean);
        out.push(GLOSS_SEPARATOR);
        if survives_as_pua(text) {
            out.push_str(text);
        } else {
            out.push_str(&names::to_names(text));
        }
        out.push('\n');
    }
    (out, changed)
}

/// True if `text` written as private-use characters on a line reads back unchanged.
fn survives_as_pua(text: &str) -> bool {
    !text.contains(['\t', '\n', '\r', '\u{000C}']) && !text.starts_with(' ') && !text.ends_with(' ')
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sigml::model::UNKNOWN_SYMBOL;

    fn hns(sign: &Sign) -> &HnsSign {
        match &sign.body {
            SignBody::Hns(hns) => hns,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn reads_bare_and_glossed_pua_lines() {
        let signs = read("\u{E001}\u{E020}\r\n\nHAUS\t \u{E000}\u{E03E}\n");
        assert_eq!(signs.len(), 2);
        assert_eq!(hns(&signs[0]).gloss, "");
        assert_eq!(hns(&signs[0]).text(), "\u{E001}\u{E020}");
        assert_eq!(hns(&signs[1]).gloss, "HAUS");
        assert_eq!(hns(&signs[1]).text(), "\u{E000}\u{E03E}");
        assert_eq!(signs[1].position.line, 3);
        assert_eq!(
            hns(&signs[1]).manual[1].position,
            Position { line: 3, column: 8 }
        );
    }

    #[test]
    fn reads_names_keeping_positions_of_unknown_names() {
        let signs = read("A\thamflathand, hampinchopen,hamchest\n");
        let sign = hns(&signs[0]);
        assert_eq!(sign.text(), format!("\u{E001}{UNKNOWN_SYMBOL}\u{E052}"));
        let error = &signs[0].diagnostics[0];
        assert!(error.is_error());
        assert_eq!(error.diagnostic.span, Span::at(1));
        assert_eq!(
            error.position,
            Position {
                line: 1,
                column: 16
            }
        );
        assert_eq!(sign.manual[2].position.column, 29);
    }

    #[test]
    fn name_aliases_are_warnings_at_their_index() {
        let signs = read("hamflathand hamcee12open\n");
        let warning = &signs[0].diagnostics[0];
        assert!(!warning.is_error());
        assert_eq!(warning.diagnostic.span, Span::at(1));
    }

    #[test]
    fn written_lines_read_back() {
        let (text, changed) = write([("HAUS", "\u{E001}\u{E020}"), ("", "\u{E000}")]);
        assert!(!changed);
        assert_eq!(text, "HAUS\t\u{E001}\u{E020}\n\t\u{E000}\n");
        let signs = read(&text);
        assert_eq!(hns(&signs[0]).gloss, "HAUS");
        assert_eq!(hns(&signs[1]).text(), "\u{E000}");
        let (_, changed) = write([("A\tB", "\u{E000}")]);
        assert!(changed);
    }

    #[test]
    fn signs_a_line_cannot_hold_as_pua_are_written_as_names() {
        let (text, _) = write([("T", "\u{E001}\t"), ("S", " \u{E001}")]);
        assert_eq!(text, "T\thamflathand,hamtab\nS\thamspace,hamflathand\n");
        let signs = read(&text);
        assert_eq!(hns(&signs[0]).text(), "\u{E001}\t");
        assert_eq!(hns(&signs[1]).text(), " \u{E001}");
    }
}
