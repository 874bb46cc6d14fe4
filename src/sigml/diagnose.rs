//! Everything wrong with a sign, in one list: what reading found (names, XML structure) merged
//! with what the HamNoSys parser finds in its manual part.
//!
//! This is the one place that decides what a sign's diagnostics are, so the `check` command,
//! the editor and the lexicon report the same thing.

use super::model::{HnsSign, SigmlDiagnostic, Sign, SignBody, UNKNOWN_SYMBOL};
use super::tree::Position;
use crate::notation::{self, Diagnostic};

/// A sign's HamNoSys text and all its diagnostics, ordered by position in the file.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnosed {
    /// The manual part as HamNoSys text (empty for signs that are not `hns_sign`).
    pub hamnosys: String,
    /// Reading and parsing diagnostics, merged.
    pub diagnostics: Vec<SigmlDiagnostic>,
}

impl Diagnosed {
    /// True when there is no error (warnings allowed).
    pub fn is_ok(&self) -> bool {
        !self.diagnostics.iter().any(SigmlDiagnostic::is_error)
    }
}

/// Diagnoses one sign. Gestural signs are checked by the gestural reader; other units are not
/// HamNoSys, so only what reading found applies to them.
pub fn diagnose(sign: &Sign) -> Diagnosed {
    let mut diagnostics = sign.diagnostics.clone();
    let hamnosys = match &sign.body {
        SignBody::Hns(hns) => {
            let text = hns.text();
            let parsed = notation::parse(&text);
            diagnostics.extend(
                parsed
                    .diagnostics
                    .into_iter()
                    .filter(|d| !is_about_unknown_element(d, &text))
                    .map(|d| {
                        let position = symbol_position(hns, &d, sign.position);
                        SigmlDiagnostic::at_symbols(d, position)
                    }),
            );
            text
        }
        SignBody::Gestural(element) => {
            let (_, found) = super::gestural::read_sign(element);
            diagnostics.extend(
                found
                    .iter()
                    .map(super::gestural::GesturalDiagnostic::to_sigml),
            );
            String::new()
        }
        SignBody::Other(_) => String::new(),
    };
    // Stable: diagnostics at the same place keep reading-then-parsing order.
    diagnostics.sort_by_key(|d| d.position);
    Diagnosed {
        hamnosys,
        diagnostics,
    }
}

/// The reader already reported an element that names no symbol (and kept it); the parser can
/// only say that [`UNKNOWN_SYMBOL`] is not a symbol, which would repeat it less clearly.
fn is_about_unknown_element(diagnostic: &Diagnostic, text: &str) -> bool {
    diagnostic.span.len() == 1 && text.chars().nth(diagnostic.span.start) == Some(UNKNOWN_SYMBOL)
}

/// Where in the file a notation diagnostic is: its first symbol's element, or (for a point at
/// the end of the sign) the last symbol's, or the sign itself when the manual is empty.
fn symbol_position(sign: &HnsSign, diagnostic: &Diagnostic, fallback: Position) -> Position {
    let index = diagnostic
        .span
        .start
        .min(sign.manual.len().saturating_sub(1));
    sign.manual
        .get(index)
        .map(|symbol| symbol.position)
        .filter(|&position| position != Position::default())
        .unwrap_or(fallback)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sigml::read::read;

    #[test]
    fn merges_reading_and_parsing_without_repeating_unknown_elements() {
        let document = read(
            "<sigml>\n<hns_sign gloss=\"x\">\n<hamnosys_manual>\n<hamflathand/><hampinchopen/><hamcee12open/>\n</hamnosys_manual>\n</hns_sign>\n<hns_sign gloss=\"e\"><hamnosys_manual/></hns_sign></sigml>",
        )
        .unwrap();
        let mut signs = document.signs();
        let first = diagnose(signs.next().unwrap());
        let unknown: Vec<_> = first
            .diagnostics
            .iter()
            .filter(|d| d.diagnostic.span.start == 1)
            .collect();
        assert_eq!(unknown.len(), 1, "{:?}", first.diagnostics);
        assert!(!first.is_ok());
        // The empty sign is an error from the parser, located at the sign.
        let empty = diagnose(signs.next().unwrap());
        assert!(!empty.is_ok());
        assert_eq!(empty.diagnostics[0].position.line, 7);
    }

    #[test]
    fn gestural_signs_are_not_parsed_as_hamnosys() {
        let document =
            read("<sigml><hamgestural_sign gloss=\"g\"><sign_manual/></hamgestural_sign></sigml>")
                .unwrap();
        let diagnosed = diagnose(document.signs().next().unwrap());
        assert!(diagnosed.is_ok());
        assert_eq!(diagnosed.hamnosys, "");
    }
}
