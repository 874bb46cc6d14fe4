//! The HamNoSys 4 parser: text → [`Parsed`] (the signs' AST, the tokens, diagnostics).
//!
//! Every character is one token. Symbols outside the sign grammar (punctuation, alternatives,
//! `hammime`, `hamversion40`, layout tokens, obsolete wrist orientations) and characters that
//! are not HamNoSys are set aside first, kept in [`Parsed::extra`] and flagged; the grammar
//! (`hamnosys-spec.md` §2) is then parsed by recursive descent with backtracking
//! ([`cursor`]), one file per part of the grammar. Errors are reported at the furthest point
//! the grammar reached, with what would have fitted, and parsing resumes at the next
//! movement so that one error does not hide the next.

mod action;
mod classes;
mod cursor;
mod extra;
mod hand;
mod location;
mod repetition;
mod sign;

use super::ast::Sign;
use super::diagnostic::{Diagnostic, Span};
use super::tokens::{self, Class, Token};
use cursor::Cursor;

/// The result of parsing one sign (or compound) written in HamNoSys.
#[derive(Clone, Debug, PartialEq)]
pub struct Parsed {
    /// Everything found wrong, in text order; never empty for a sign that does not parse.
    pub diagnostics: Vec<Diagnostic>,
    /// The signs, in order; several when joined by `hamplus` (a compound or a sequence). A
    /// sign whose initial configuration could not be read is missing (its errors say why).
    pub signs: Vec<Sign>,
    /// The `hamplus` symbols between the signs.
    pub joins: Vec<Span>,
    /// Symbols kept but not part of the sign grammar, and characters that are not HamNoSys,
    /// in text order (each is also flagged in `diagnostics`).
    pub extra: Vec<Token>,
    /// Every character of the input as a token, in order.
    pub tokens: Vec<Token>,
}

impl Parsed {
    /// True when there is no error (warnings allowed).
    pub fn is_ok(&self) -> bool {
        !self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Parses one HamNoSys string (PUA characters).
pub fn parse(text: &str) -> Parsed {
    let tokens = tokens::tokenize(text);
    let mut diagnostics = Vec::new();
    let (grammar, extra) = extra::set_aside(&tokens, &mut diagnostics);
    let mut parsed = Parsed {
        diagnostics: Vec::new(),
        signs: Vec::new(),
        joins: Vec::new(),
        extra,
        tokens: Vec::new(),
    };
    parse_signs(&grammar, &mut parsed, &mut diagnostics);
    diagnostics.sort_by_key(|d| (d.span.start, d.span.end));
    parsed.diagnostics = diagnostics;
    parsed.tokens = tokens;
    parsed
}

/// `signs = [ sign { PLUS sign } ]`, where an empty string or an empty part is an error.
fn parse_signs(grammar: &[Token], parsed: &mut Parsed, diagnostics: &mut Vec<Diagnostic>) {
    let mut p = Cursor::new(grammar);
    if p.len() == 0 {
        let end = parsed.extra.last().map_or(0, |t| t.index + 1);
        diagnostics.push(Diagnostic::error(
            Span::new(0, end),
            "the sign is empty: write at least a handshape",
        ));
        return;
    }
    loop {
        if p.at_end() || p.peek() == Some(Class::Plus) {
            let message = if p.pos == 0 {
                "the sign before `hamplus` is empty: write a sign on both sides of it"
            } else {
                "the sign after `hamplus` is empty: remove the `hamplus` or write the next sign"
            };
            diagnostics
                .push(Diagnostic::error(p.span_of(p.pos), message).expecting(["a handshape"]));
        } else if let Some(sign) = sign::sign(&mut p, diagnostics) {
            parsed.signs.push(sign);
        }
        if p.peek() != Some(Class::Plus) {
            break;
        }
        parsed.joins.push(p.span_of(p.pos));
        p.skip_to(p.pos + 1);
    }
}
