//! Entry point of the HamNoSys parser.
//!
//! PROVISIONAL (replaced by the full grammar parser): checks that every character is a
//! HamNoSys symbol and that the sign is not empty. The signature is the contract.

use super::diagnostic::{Diagnostic, Span};
use super::symbols;

/// The result of parsing one sign (or compound) written in HamNoSys.
#[derive(Clone, Debug, PartialEq)]
pub struct Parsed {
    /// Everything found wrong, in text order; never empty for a sign that does not parse.
    pub diagnostics: Vec<Diagnostic>,
}

impl Parsed {
    /// True when there is no error (warnings allowed).
    pub fn is_ok(&self) -> bool {
        !self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Parses one HamNoSys string (PUA characters).
pub fn parse(text: &str) -> Parsed {
    let mut diagnostics = Vec::new();
    if text.trim().is_empty() {
        diagnostics.push(Diagnostic::error(Span::new(0, 0), "the sign is empty"));
    }
    for (i, c) in text.chars().enumerate() {
        if symbols::by_char(c).is_none() {
            diagnostics.push(Diagnostic::error(
                Span::at(i),
                format!("U+{:04X} is not a HamNoSys symbol", c as u32),
            ));
        }
    }
    Parsed { diagnostics }
}
