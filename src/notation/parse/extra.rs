//! Symbols outside the sign grammar: set aside before parsing, kept, and flagged with a
//! message saying why they are not part of the sign.

use super::cursor::quoted;
use crate::notation::diagnostic::{Diagnostic, Span};
use crate::notation::tokens::{Class, OutsideKind, Token};

/// Splits the tokens into those the grammar reads and those it does not, flagging the latter
/// (and the obsolete crossing movements the grammar still reads). Inside alternatives
/// `{ a | b }` only the first alternative is read.
pub(super) fn set_aside(
    tokens: &[Token],
    diagnostics: &mut Vec<Diagnostic>,
) -> (Vec<Token>, Vec<Token>) {
    let mut grammar = Vec::with_capacity(tokens.len());
    let mut extra = Vec::new();
    let mut in_later_alternative = false;
    for (i, token) in tokens.iter().enumerate() {
        let outside = match token.class {
            None => {
                diagnostics.push(Diagnostic::error(
                    Span::at(token.index),
                    format!("{} is not a HamNoSys symbol", describe_char(token.code)),
                ));
                extra.push(*token);
                continue;
            }
            Some(Class::Outside(kind)) => kind,
            Some(_) if in_later_alternative => {
                extra.push(*token);
                continue;
            }
            Some(Class::CrossMove(_)) => {
                diagnostics.push(Diagnostic::warning(
                    Span::at(token.index),
                    format!(
                        "{} is an obsolete HamNoSys 2 crossing movement, kept in HamNoSys 4 only \
                         for old transcriptions",
                        quoted(token)
                    ),
                ));
                grammar.push(*token);
                continue;
            }
            Some(_) => {
                grammar.push(*token);
                continue;
            }
        };
        extra.push(*token);
        match outside {
            OutsideKind::AltBegin => in_later_alternative = false,
            OutsideKind::MetaAlt => in_later_alternative = true,
            OutsideKind::AltEnd => in_later_alternative = false,
            _ => {}
        }
        if let Some(diagnostic) = flag(tokens, i, outside) {
            diagnostics.push(diagnostic);
        }
    }
    (grammar, extra)
}

/// The diagnostic for one outside symbol (`None` for the parts of an alternative after its
/// opening bracket, which that bracket's error covers).
fn flag(tokens: &[Token], i: usize, kind: OutsideKind) -> Option<Diagnostic> {
    let token = &tokens[i];
    let span = Span::at(token.index);
    let name = quoted(token);
    Some(match kind {
        OutsideKind::Punctuation if at_sign_boundary(tokens, i) => Diagnostic::warning(
            span,
            format!(
                "{name} is sentence punctuation, not part of a sign; it is kept but the avatar ignores it"
            ),
        ),
        OutsideKind::Punctuation => Diagnostic::error(
            span,
            format!(
                "{name} inside a sign: sentence punctuation can only stand between signs \
                 (the avatar rejects a sign containing it); remove it or join the signs with `hamplus`"
            ),
        ),
        OutsideKind::AltBegin => {
            let end = tokens[i..]
                .iter()
                .find(|t| t.class == Some(Class::Outside(OutsideKind::AltEnd)))
                .map_or(token.index + 1, |t| t.index + 1);
            Diagnostic::error(
                Span::new(token.index, end),
                "alternatives `{ … | … }` are transcription meta-notation with no single form to \
                 perform; only the first alternative is checked: write one form for the avatar",
            )
        }
        OutsideKind::MetaAlt | OutsideKind::AltEnd => return None,
        OutsideKind::Mime => Diagnostic::warning(
            span,
            "`hammime` marks the sign as mimed; it is kept, but it is not part of the sign's form and the avatar ignores it",
        ),
        OutsideKind::Version => Diagnostic::warning(
            span,
            "`hamversion40` only labels the notation version; it is kept but is not part of the sign",
        ),
        OutsideKind::Layout => Diagnostic::warning(
            span,
            format!("{name} is a layout token, not part of a sign; it is kept for layout only"),
        ),
        OutsideKind::ObsoleteWrist => Diagnostic::error(
            span,
            format!(
                "{name} is a HamNoSys 2 wrist orientation, obsolete in HamNoSys 4: write a palm \
                 orientation after the extended-finger direction instead"
            ),
        )
        .expecting(["a palm orientation"]),
    })
}

/// True when only outside symbols or `hamplus` separate the token from the start or end of
/// the text, i.e. it stands between signs rather than inside one.
fn at_sign_boundary(tokens: &[Token], i: usize) -> bool {
    let is_boundary = |t: &Token| !matches!(t.class, Some(Class::Outside(_)) | None);
    let before = tokens[..i].iter().rev().find(|t| is_boundary(t));
    let after = tokens[i + 1..].iter().find(|t| is_boundary(t));
    let separates = |t: Option<&Token>| t.is_none_or(|t| t.class == Some(Class::Plus));
    separates(before) || separates(after)
}

/// A character for messages: its code point, and the character itself when printable.
fn describe_char(code: char) -> String {
    if code.is_control() {
        format!("U+{:04X}", code as u32)
    } else {
        format!("U+{:04X} `{code}`", code as u32)
    }
}
