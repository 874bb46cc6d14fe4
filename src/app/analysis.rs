//! What the editor knows about the current text: the parse result with its diagnostics, the
//! symbol at each position, and the sign lowered to the avatar-independent sign model (what
//! gestural SiGML says). Rebuilt from scratch on every edit, which is cheap enough (see
//! `benches/app.rs`) that no incremental cache is needed.

use crate::notation::{self, Diagnostic, Parsed, Severity, Symbol, symbols};
use crate::phonology::{self, SignSpec};

/// The analysis of one HamNoSys string.
#[derive(Clone, Debug)]
pub struct Analysis {
    parsed: Parsed,
    symbols: Vec<char>,
    gestural: (SignSpec, Vec<Diagnostic>),
}

impl Analysis {
    /// Parses `text`, indexes its symbols and lowers it to the sign model.
    pub fn of(text: &str) -> Analysis {
        let parsed = notation::parse(text);
        let gestural = phonology::lower::lower_parsed("", &parsed);
        Analysis {
            parsed,
            symbols: text.chars().collect(),
            gestural,
        }
    }

    /// The sign model (without gloss) and the remarks lowering made (HamNoSys the model cannot
    /// express, defaults it had to assume).
    pub fn gestural(&self) -> &(SignSpec, Vec<Diagnostic>) {
        &self.gestural
    }

    /// The parser's result.
    pub fn parsed(&self) -> &Parsed {
        &self.parsed
    }

    /// The characters of the text, one per symbol position.
    pub fn symbols(&self) -> &[char] {
        &self.symbols
    }

    /// The table entry of the symbol at `index`, if that character is a HamNoSys symbol.
    pub fn symbol(&self, index: usize) -> Option<&'static Symbol> {
        self.symbols.get(index).copied().and_then(symbols::by_char)
    }

    /// The diagnostics that cover symbol `index` (an empty span at `index` counts as covering
    /// it, so a "missing symbol here" message is found from the symbol after the gap).
    pub fn diagnostics_at(&self, index: usize) -> impl Iterator<Item = &Diagnostic> {
        self.parsed.diagnostics.iter().filter(move |d| {
            (d.span.start..d.span.end).contains(&index)
                || (d.span.is_empty() && d.span.start == index)
        })
    }

    /// How many diagnostics have this severity.
    pub fn count(&self, severity: Severity) -> usize {
        self.parsed
            .diagnostics
            .iter()
            .filter(|d| d.severity == severity)
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_are_looked_up_by_position() {
        let analysis = Analysis::of("\u{E001}x");
        assert_eq!(analysis.symbol(0).map(|s| s.name), Some("hamflathand"));
        assert!(analysis.symbol(1).is_none());
        assert!(analysis.symbol(2).is_none());
    }

    #[test]
    fn diagnostics_are_found_at_their_span() {
        let analysis = Analysis::of("\u{E001}x\u{E001}");
        assert_eq!(analysis.diagnostics_at(1).count(), 1);
        assert!(analysis.diagnostics_at(1).all(|d| d.is_error()));
        assert!(analysis.count(Severity::Error) >= 1);
    }

    #[test]
    fn an_empty_span_is_found_at_its_position() {
        let analysis = Analysis::of("");
        assert_eq!(analysis.diagnostics_at(0).count(), 1);
    }
}
