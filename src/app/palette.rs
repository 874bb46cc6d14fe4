//! The glyph palette as data: groups of symbols in the order transcribers look for them, read
//! from a `palettes/*.toml` file and checked against the symbol table, plus search by name or
//! meaning.

use crate::notation::{NameMatch, Symbol, symbols};
use serde::Deserialize;
use std::collections::HashMap;

/// The palette shipped with the editor (`palettes/default.toml`), compiled in so the editor
/// works from any directory.
pub const DEFAULT_PALETTE_TOML: &str = include_str!("../../palettes/default.toml");

/// A checked palette.
#[derive(Clone, Debug)]
pub struct Palette {
    /// The groups, in display order.
    pub groups: Vec<PaletteGroup>,
}

/// One labelled group of symbols ("Handshapes").
#[derive(Clone, Debug)]
pub struct PaletteGroup {
    /// The heading shown above the group.
    pub label: String,
    /// Rows of symbols; each row is drawn as one line of buttons.
    pub rows: Vec<Vec<&'static Symbol>>,
}

/// Why a palette file was rejected.
#[derive(Debug, thiserror::Error)]
pub enum PaletteError {
    /// The file is not valid TOML or not shaped like a palette.
    #[error("palette file: {0}")]
    Toml(#[from] toml::de::Error),
    /// A name that is not in the symbol table.
    #[error("group `{group}`, row {row}: `{name}` is not a HamNoSys symbol name")]
    UnknownSymbol {
        /// The group's label.
        group: String,
        /// Row number, from 1.
        row: usize,
        /// The name as written.
        name: String,
    },
    /// An alias or other-case spelling; palettes must use the canonical SiGML name.
    #[error("group `{group}`: `{name}` should be written `{canonical}` (the canonical SiGML name)")]
    NotCanonical {
        /// The group's label.
        group: String,
        /// The name as written.
        name: String,
        /// The canonical name.
        canonical: &'static str,
    },
    /// The same symbol twice; a palette lists each symbol once so a transcriber finds it in
    /// one place.
    #[error("`{name}` appears in group `{first}` and again in group `{second}`")]
    Duplicate {
        /// The symbol name.
        name: &'static str,
        /// The group it first appears in.
        first: String,
        /// The group it appears in again.
        second: String,
    },
    /// A group with no symbols.
    #[error("group `{0}` has no symbols")]
    EmptyGroup(String),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PaletteFile {
    group: Vec<GroupFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GroupFile {
    label: String,
    rows: Vec<Vec<String>>,
}

impl Palette {
    /// The palette shipped with the editor.
    pub fn default_palette() -> Palette {
        Palette::from_toml(DEFAULT_PALETTE_TOML)
            .expect("palettes/default.toml is checked by the palette tests")
    }

    /// Reads and checks a palette file: every name must be a canonical symbol name, and no
    /// symbol may appear twice.
    pub fn from_toml(source: &str) -> Result<Palette, PaletteError> {
        let file: PaletteFile = toml::from_str(source)?;
        let mut seen: HashMap<&'static str, String> = HashMap::new();
        let mut groups = Vec::with_capacity(file.group.len());
        for group in file.group {
            let mut rows = Vec::with_capacity(group.rows.len());
            for (row_index, names) in group.rows.iter().enumerate() {
                let mut row = Vec::with_capacity(names.len());
                for name in names {
                    let symbol = match symbols::by_name(name) {
                        Some(NameMatch::Canonical(symbol)) => symbol,
                        Some(NameMatch::Alias { symbol, .. }) => {
                            return Err(PaletteError::NotCanonical {
                                group: group.label,
                                name: name.clone(),
                                canonical: symbol.name,
                            });
                        }
                        None => {
                            return Err(PaletteError::UnknownSymbol {
                                group: group.label,
                                row: row_index + 1,
                                name: name.clone(),
                            });
                        }
                    };
                    if let Some(first) = seen.insert(symbol.name, group.label.clone()) {
                        return Err(PaletteError::Duplicate {
                            name: symbol.name,
                            first,
                            second: group.label,
                        });
                    }
                    row.push(symbol);
                }
                if !row.is_empty() {
                    rows.push(row);
                }
            }
            if rows.is_empty() {
                return Err(PaletteError::EmptyGroup(group.label));
            }
            groups.push(PaletteGroup {
                label: group.label,
                rows,
            });
        }
        Ok(Palette { groups })
    }

    /// Every symbol in the palette, in display order.
    pub fn symbols(&self) -> impl Iterator<Item = &'static Symbol> + '_ {
        self.groups
            .iter()
            .flat_map(|g| g.rows.iter().flatten().copied())
    }
}

/// True if `symbol` matches a search query: every word of the query occurs in its name or in
/// its meaning (case-insensitive), so "index ext" finds the pointing hand and "circle up" the
/// upward circles. An empty query matches everything.
pub fn matches_query(symbol: &Symbol, query: &str) -> bool {
    let name = symbol.name.to_ascii_lowercase();
    let meaning = symbol.meaning.to_lowercase();
    query
        .split_whitespace()
        .map(str::to_lowercase)
        .all(|word| name.contains(&word) || meaning.contains(&word))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_palette_lists_every_symbol_exactly_once() {
        let palette = Palette::default_palette();
        let listed: Vec<&str> = palette.symbols().map(|s| s.name).collect();
        for symbol in symbols::all() {
            let count = listed.iter().filter(|&&name| name == symbol.name).count();
            assert_eq!(count, 1, "{} is listed {count} times", symbol.name);
        }
        assert_eq!(listed.len(), symbols::all().len());
    }

    #[test]
    fn default_palette_groups_as_transcribers_think() {
        let palette = Palette::default_palette();
        let labels: Vec<&str> = palette.groups.iter().map(|g| g.label.as_str()).collect();
        assert_eq!(labels[0], "Handshapes");
        assert!(labels.contains(&"Circles and clock"));
        let handshapes = &palette.groups[0];
        assert!(
            handshapes
                .rows
                .iter()
                .flatten()
                .all(|s| s.category == crate::notation::Category::Handshape)
        );
    }

    #[test]
    fn unknown_names_are_rejected_with_their_group_and_row() {
        let error = Palette::from_toml(
            "[[group]]\nlabel = \"Hands\"\nrows = [[\"hamflathand\"], [\"hamflathnd\"]]\n",
        )
        .unwrap_err();
        assert_eq!(
            error.to_string(),
            "group `Hands`, row 2: `hamflathnd` is not a HamNoSys symbol name"
        );
    }

    #[test]
    fn duplicates_and_aliases_are_rejected() {
        let duplicate = Palette::from_toml(
            "[[group]]\nlabel = \"A\"\nrows = [[\"hamfist\"]]\n[[group]]\nlabel = \"B\"\nrows = [[\"hamfist\"]]\n",
        )
        .unwrap_err();
        assert!(matches!(
            duplicate,
            PaletteError::Duplicate {
                name: "hamfist",
                ..
            }
        ));
        let alias = Palette::from_toml("[[group]]\nlabel = \"A\"\nrows = [[\"hamcee12open\"]]\n")
            .unwrap_err();
        assert!(alias.to_string().contains("hamceeopen"), "{alias}");
        let empty = Palette::from_toml("[[group]]\nlabel = \"A\"\nrows = [[]]\n").unwrap_err();
        assert!(matches!(empty, PaletteError::EmptyGroup(_)));
    }

    #[test]
    fn search_matches_every_word_in_name_or_meaning() {
        let flat = symbols::by_name("hamflathand").unwrap().symbol();
        assert!(matches_query(flat, "flat"));
        assert!(matches_query(flat, "fingers EXTENDED"));
        assert!(!matches_query(flat, "flat circle"));
        assert!(matches_query(flat, ""));
        let found: Vec<&str> = Palette::default_palette()
            .symbols()
            .filter(|s| matches_query(s, "nose"))
            .map(|s| s.name)
            .collect();
        assert!(found.contains(&"hamnose"), "{found:?}");
    }
}
