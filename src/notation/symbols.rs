//! The HamNoSys 4 symbol table: one source of truth for the parser, the palette and SiGML.
//!
//! The table is `symbols.tsv` (the 209 Universität Hamburg symbols plus the 5 SiGML-only layout
//! tokens), compiled into the binary and indexed once on first use. Besides the canonical SiGML
//! names it knows the spellings real files use (`hamcee12open`, `hamUpperarm`, the font's
//! `hampalmud` typo, …); those are accepted on input with a warning and never written.

use std::collections::HashMap;
use std::sync::LazyLock;

/// The symbol table as shipped: tab-separated, one row per symbol, header first.
const TABLE_TSV: &str = include_str!("symbols.tsv");

/// The broad class of a symbol, as the reference table groups them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Category {
    /// The 12 base handshapes.
    Handshape,
    /// Thumb position modifiers.
    Thumb,
    /// Finger bending modifiers.
    Bending,
    /// Extended-finger directions.
    ExtendedFingerDirection,
    /// Palm orientations (and relative orientation).
    PalmOrientation,
    /// Sites on the head.
    LocationHead,
    /// Sites on the trunk, neutral space and side modifiers.
    LocationBody,
    /// Sites on the arm.
    LocationArm,
    /// Sites on the hand.
    LocationHand,
    /// Digits and parts of a finger.
    FingerPart,
    /// Distance (close, touch, …).
    Distance,
    /// Contact kinds (brushing, interlock, cross, …).
    Contact,
    /// Straight movements, arcs, wavy and zigzag.
    MovementStraight,
    /// Circles, clock positions, ellipses.
    MovementCircle,
    /// Wrist movements, finger play, replacement, no-motion, crossing.
    MovementOther,
    /// Size and manner modifiers.
    SpeedManner,
    /// Repetition and alternation.
    Repetition,
    /// Symmetry operators.
    Symmetry,
    /// The non-dominant hand marker.
    Nondominant,
    /// Brackets, `hamplus` and alternatives.
    BracketsGrouping,
    /// Punctuation, layout tokens, co-reference, obsolete and meta symbols.
    Other,
}

impl Category {
    fn from_table(name: &str) -> Option<Category> {
        Some(match name {
            "handshape" => Category::Handshape,
            "thumb" => Category::Thumb,
            "bending" => Category::Bending,
            "extended-finger-direction" => Category::ExtendedFingerDirection,
            "palm-orientation" => Category::PalmOrientation,
            "location-head" => Category::LocationHead,
            "location-body" => Category::LocationBody,
            "location-arm" => Category::LocationArm,
            "location-hand" => Category::LocationHand,
            "fingerpart" => Category::FingerPart,
            "distance" => Category::Distance,
            "contact" => Category::Contact,
            "movement-straight" => Category::MovementStraight,
            "movement-circle" => Category::MovementCircle,
            "movement-other" => Category::MovementOther,
            "speed-manner" => Category::SpeedManner,
            "repetition" => Category::Repetition,
            "symmetry" => Category::Symmetry,
            "nondominant" => Category::Nondominant,
            "brackets-grouping" => Category::BracketsGrouping,
            "other" => Category::Other,
            _ => return None,
        })
    }

    /// The category's name as the reference table spells it (`"handshape"`, `"location-head"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Category::Handshape => "handshape",
            Category::Thumb => "thumb",
            Category::Bending => "bending",
            Category::ExtendedFingerDirection => "extended-finger-direction",
            Category::PalmOrientation => "palm-orientation",
            Category::LocationHead => "location-head",
            Category::LocationBody => "location-body",
            Category::LocationArm => "location-arm",
            Category::LocationHand => "location-hand",
            Category::FingerPart => "fingerpart",
            Category::Distance => "distance",
            Category::Contact => "contact",
            Category::MovementStraight => "movement-straight",
            Category::MovementCircle => "movement-circle",
            Category::MovementOther => "movement-other",
            Category::SpeedManner => "speed-manner",
            Category::Repetition => "repetition",
            Category::Symmetry => "symmetry",
            Category::Nondominant => "nondominant",
            Category::BracketsGrouping => "brackets-grouping",
            Category::Other => "other",
        }
    }
}

/// One HamNoSys symbol.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    /// The character that encodes it (a private-use code point for all but punctuation and layout).
    pub code: char,
    /// Its canonical SiGML element name, e.g. `hamflathand`.
    pub name: &'static str,
    /// Its broad class.
    pub category: Category,
    /// A short meaning a transcriber recognises.
    pub meaning: &'static str,
    /// False for the five SiGML-only layout tokens (`hamtab`, …), which are not Hamburg symbols.
    pub is_hamburg_symbol: bool,
}

/// How a name given on input matched the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameMatch {
    /// The canonical SiGML name.
    Canonical(&'static Symbol),
    /// A spelling real files use for this symbol; accepted, but worth a warning.
    Alias {
        /// The symbol the alias stands for.
        symbol: &'static Symbol,
        /// Why this spelling exists, for the warning.
        origin: &'static str,
    },
}

impl NameMatch {
    /// The symbol matched, whichever way.
    pub fn symbol(self) -> &'static Symbol {
        match self {
            NameMatch::Canonical(symbol) | NameMatch::Alias { symbol, .. } => symbol,
        }
    }
}

/// Spellings found in real SiGML files and tools, with the canonical name they stand for.
const ALIASES: &[(&str, &str, &str)] = &[
    ("hamcee12open", "hamceeopen", "the UEA DTD spelling"),
    (
        "hamfingerhookedmod",
        "hamfingerhookmod",
        "the UEA DTD spelling",
    ),
    ("hamUpperarm", "hamupperarm", "the CWASA spelling"),
    ("hammoveX", "hammovex", "the Hamburg documentation spelling"),
    (
        "hampalmud",
        "hampalmd",
        "a typo in the HamNoSys font's glyph names",
    ),
    (
        "hammoveudl",
        "hammovedl",
        "a typo in the HamNoSys font's glyph names",
    ),
];

struct Table {
    symbols: Vec<Symbol>,
    by_char: HashMap<char, usize>,
    by_name: HashMap<&'static str, usize>,
    by_lowercase_name: HashMap<String, usize>,
}

static TABLE: LazyLock<Table> = LazyLock::new(build_table);

/// Parses the compiled-in table. The table is part of the program, so a malformed row is a
/// build defect caught by this module's tests, not a user error.
fn build_table() -> Table {
    let symbols: Vec<Symbol> = TABLE_TSV
        .lines()
        .skip(1)
        .filter(|line| !line.trim().is_empty())
        .map(|line| {
            let fields: Vec<&'static str> = line.split('\t').collect();
            let code = u32::from_str_radix(fields[0].trim_start_matches("U+"), 16)
                .ok()
                .and_then(char::from_u32)
                .expect("symbols.tsv: code point column");
            Symbol {
                code,
                name: fields[1],
                category: Category::from_table(fields[2]).expect("symbols.tsv: category column"),
                meaning: fields[3],
                is_hamburg_symbol: fields[4] != "-",
            }
        })
        .collect();
    let by_char = symbols
        .iter()
        .enumerate()
        .map(|(i, s)| (s.code, i))
        .collect();
    let by_name = symbols
        .iter()
        .enumerate()
        .map(|(i, s)| (s.name, i))
        .collect();
    let by_lowercase_name = symbols
        .iter()
        .enumerate()
        .map(|(i, s)| (s.name.to_ascii_lowercase(), i))
        .collect();
    Table {
        symbols,
        by_char,
        by_name,
        by_lowercase_name,
    }
}

/// Every symbol, in code-point order.
pub fn all() -> &'static [Symbol] {
    &TABLE.symbols
}

/// The symbol a character encodes, if it is one.
pub fn by_char(code: char) -> Option<&'static Symbol> {
    TABLE.by_char.get(&code).map(|&i| &TABLE.symbols[i])
}

/// The symbol a SiGML name denotes: the canonical name, a known alias, or the canonical name in
/// other letter case (real files differ in case, e.g. `hamUpperarm`), which is reported as an alias.
pub fn by_name(name: &str) -> Option<NameMatch> {
    if let Some(&i) = TABLE.by_name.get(name) {
        return Some(NameMatch::Canonical(&TABLE.symbols[i]));
    }
    if let Some(&(_, canonical, origin)) = ALIASES.iter().find(|(alias, ..)| *alias == name) {
        let symbol = &TABLE.symbols[TABLE.by_name[canonical]];
        return Some(NameMatch::Alias { symbol, origin });
    }
    TABLE
        .by_lowercase_name
        .get(&name.to_ascii_lowercase())
        .map(|&i| NameMatch::Alias {
            symbol: &TABLE.symbols[i],
            origin: "the canonical name in other letter case",
        })
}

/// True for the characters HamNoSys text is made of (symbols and the ASCII punctuation it uses).
pub fn is_hamnosys_char(code: char) -> bool {
    TABLE.by_char.contains_key(&code)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_has_the_209_hamburg_symbols_and_5_layout_tokens() {
        assert_eq!(all().iter().filter(|s| s.is_hamburg_symbol).count(), 209);
        assert_eq!(all().iter().filter(|s| !s.is_hamburg_symbol).count(), 5);
    }

    #[test]
    fn codes_and_names_are_unique() {
        assert_eq!(TABLE.by_char.len(), all().len());
        assert_eq!(TABLE.by_name.len(), all().len());
    }

    #[test]
    fn known_code_points() {
        assert_eq!(by_char('\u{E001}').unwrap().name, "hamflathand");
        assert_eq!(by_char('\u{E001}').unwrap().category, Category::Handshape);
        assert_eq!(by_char('\u{E0E9}').unwrap().name, "hamsymmlr");
        assert!(by_char('a').is_none());
    }

    #[test]
    fn every_alias_resolves_to_its_symbol_and_is_flagged() {
        for (alias, canonical, _) in ALIASES {
            match by_name(alias) {
                Some(NameMatch::Alias { symbol, .. }) => assert_eq!(symbol.name, *canonical),
                other => panic!("{alias}: {other:?}"),
            }
        }
        assert_eq!(by_name("hampalmud").unwrap().symbol().code, '\u{E03C}');
        assert_eq!(by_name("hammoveudl").unwrap().symbol().code, '\u{E085}');
    }

    #[test]
    fn canonical_names_are_not_aliases_and_unknown_names_are_none() {
        assert!(matches!(
            by_name("hamflathand"),
            Some(NameMatch::Canonical(_))
        ));
        assert!(by_name("hampinchopen").is_none());
        assert!(by_name("").is_none());
    }

    #[test]
    fn other_case_is_accepted_as_alias() {
        assert!(matches!(
            by_name("HamFlatHand"),
            Some(NameMatch::Alias { .. })
        ));
    }
}
