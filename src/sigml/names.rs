//! HamNoSys symbol names as SiGML elements: which spelling the writer uses, and what the reader
//! says about the spellings it meets.
//!
//! The writer targets what CWASA (the UEA JASigning web player, loc2021) accepts, because a
//! SiGML file is written to be played: CWASA maps element names through a case-sensitive token
//! table and silently drops names it does not know.
//!
//! * U+E060 (upper arm) is written `hamUpperarm`: CWASA's table spells it so and drops the
//!   DTD's `hamupperarm`.
//! * U+E0AE is written `hammovex` (lowercase, the only form the DTD and CWASA accept).
//! * U+E00B is written `hamceeopen` and U+E012 `hamfingerhookmod` (the Hamburg names, which
//!   CWASA accepts besides the UEA spellings `hamcee12open` / `hamfingerhookedmod`).
//! * Every other symbol is written with its name in the symbol table.
//!
//! On input every spelling `notation::symbols::by_name` knows is accepted. The written
//! spelling gives no diagnostic; any other accepted spelling (an alias, other letter case, the
//! DTD's `hamupperarm`) gives a warning at the element, so a transcriber learns that the file
//! is not spelled the way players expect.

use crate::notation::symbols::{self, NameMatch, Symbol};

/// The code point whose SiGML spelling differs from the symbol table's name (see module docs).
const UPPER_ARM: char = '\u{E060}';

/// How CWASA spells U+E060 (its loc2021 token map; `hamupperarm` is silently dropped).
const UPPER_ARM_CWASA_NAME: &str = "hamUpperarm";

/// The element name the canonical writer uses for `symbol`.
pub fn written_name(symbol: &Symbol) -> &'static str {
    if symbol.code == UPPER_ARM {
        UPPER_ARM_CWASA_NAME
    } else {
        symbol.name
    }
}

/// What the reader makes of a `hamnosys_manual` element name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementName {
    /// Exactly the spelling the writer uses.
    Written(&'static Symbol),
    /// Another spelling of a symbol, accepted; `note` says why it deserves a warning.
    Variant {
        /// The symbol the name stands for.
        symbol: &'static Symbol,
        /// Where the spelling comes from or why it is a problem.
        note: &'static str,
    },
    /// No HamNoSys symbol has this name.
    Unknown,
}

/// Classifies a `hamnosys_manual` element name.
pub fn classify(name: &str) -> ElementName {
    match symbols::by_name(name) {
        Some(found) if written_name(found.symbol()) == name => ElementName::Written(found.symbol()),
        Some(NameMatch::Canonical(symbol)) if symbol.code == UPPER_ARM => ElementName::Variant {
            symbol,
            note: "the DTD spelling, which CWASA silently drops",
        },
        Some(NameMatch::Canonical(symbol)) => ElementName::Written(symbol),
        Some(NameMatch::Alias { symbol, origin }) => ElementName::Variant {
            symbol,
            note: origin,
        },
        None => ElementName::Unknown,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writer_spellings_are_what_cwasa_accepts() {
        let name_of = |code: char| written_name(symbols::by_char(code).unwrap());
        assert_eq!(name_of('\u{E060}'), "hamUpperarm");
        assert_eq!(name_of('\u{E0AE}'), "hammovex");
        assert_eq!(name_of('\u{E00B}'), "hamceeopen");
        assert_eq!(name_of('\u{E012}'), "hamfingerhookmod");
        assert_eq!(name_of('\u{E001}'), "hamflathand");
    }

    #[test]
    fn every_written_name_reads_back_without_a_warning() {
        for symbol in symbols::all() {
            assert_eq!(
                classify(written_name(symbol)),
                ElementName::Written(symbol),
                "{}",
                symbol.name
            );
        }
    }

    #[test]
    fn variants_are_accepted_with_a_note() {
        for (name, code) in [
            ("hamupperarm", '\u{E060}'),
            ("hamcee12open", '\u{E00B}'),
            ("hamfingerhookedmod", '\u{E012}'),
            ("hammoveX", '\u{E0AE}'),
            ("hampalmud", '\u{E03C}'),
            ("hammoveudl", '\u{E085}'),
            ("HamFlatHand", '\u{E001}'),
        ] {
            match classify(name) {
                ElementName::Variant { symbol, .. } => assert_eq!(symbol.code, code, "{name}"),
                other => panic!("{name}: {other:?}"),
            }
        }
        assert_eq!(classify("hampinchopen"), ElementName::Unknown);
    }
}
