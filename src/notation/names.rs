//! ASCII entry: HamNoSys as a list of symbol names (`hamflathand,hamextfingeru,hampalml`),
//! converted to and from the private-use string.
//!
//! Names are separated by commas and/or whitespace. The `ham` prefix may be left out
//! (`flathand`), as people typing names tend to do. Unknown names are errors that say which
//! name, at which position; they are never silently dropped.

use super::diagnostic::{Diagnostic, Span};
use super::symbols::{self, NameMatch};

/// The result of reading a name list.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct NameText {
    /// The HamNoSys string of every name that was recognised, in order.
    pub text: String,
    /// One diagnostic per alias (warning) or unknown name (error). Spans are positions in the
    /// list of names (the n-th name is symbol n), which is where the symbol would have been.
    pub diagnostics: Vec<Diagnostic>,
}

/// Reads a comma/space-separated list of symbol names.
pub fn from_names(list: &str) -> NameText {
    let mut out = NameText::default();
    let names = list
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|name| !name.is_empty());
    for (position, name) in names.enumerate() {
        let span = Span::at(position);
        match lookup(name) {
            Some(NameMatch::Canonical(symbol)) => out.text.push(symbol.code),
            Some(NameMatch::Alias { symbol, origin }) => {
                out.text.push(symbol.code);
                out.diagnostics.push(Diagnostic::warning(
                    span,
                    format!("`{name}` is {origin} for `{}`", symbol.name),
                ));
            }
            None => out.diagnostics.push(
                Diagnostic::error(span, format!("`{name}` is not a HamNoSys symbol name"))
                    .expecting(suggestions(name)),
            ),
        }
    }
    out
}

/// Writes a HamNoSys string as comma-separated canonical names. Characters that are not
/// HamNoSys symbols are written as `U+XXXX` so that nothing is lost.
pub fn to_names(text: &str) -> String {
    text.chars()
        .map(|c| match symbols::by_char(c) {
            Some(symbol) => symbol.name.to_string(),
            None => format!("U+{:04X}", c as u32),
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// True if `line` looks like a name list rather than private-use HamNoSys text.
pub fn looks_like_names(line: &str) -> bool {
    let trimmed = line.trim();
    !trimmed.is_empty() && trimmed.is_ascii() && trimmed.to_ascii_lowercase().contains("ham")
}

fn lookup(name: &str) -> Option<NameMatch> {
    symbols::by_name(name).or_else(|| {
        let prefixed = format!("ham{name}");
        symbols::by_name(&prefixed).map(|found| match found {
            NameMatch::Canonical(symbol) => NameMatch::Alias {
                symbol,
                origin: "a short form (without `ham`)",
            },
            alias => alias,
        })
    })
}

/// Up to three canonical names closest to `name` (edit distance, ignoring the `ham` prefix and
/// letter case), for the message. Typos in real files are usually one or two letters off
/// (`hamindxfinger`) or drop a digit (`hampinchopen`).
fn suggestions(name: &str) -> Vec<String> {
    let needle = name.to_ascii_lowercase();
    let needle = needle.trim_start_matches("ham");
    if needle.len() < 3 {
        return Vec::new();
    }
    let limit = (needle.len() / 3).max(2);
    let mut scored: Vec<(usize, &'static str)> = symbols::all()
        .iter()
        .map(|s| {
            let candidate = s.name.trim_start_matches("ham").to_ascii_lowercase();
            (edit_distance(needle, &candidate), s.name)
        })
        .filter(|&(distance, _)| distance <= limit)
        .collect();
    scored.sort();
    scored
        .into_iter()
        .take(3)
        .map(|(_, name)| name.to_string())
        .collect()
}

/// Levenshtein distance over bytes (symbol names are ASCII).
fn edit_distance(a: &str, b: &str) -> usize {
    let b = b.as_bytes();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.bytes().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitution = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(diagonal + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_convert_to_pua_and_back() {
        let read = from_names("hamflathand,hamextfingeru, hampalml hamchest");
        assert_eq!(read.text, "\u{E001}\u{E020}\u{E03E}\u{E052}");
        assert!(read.diagnostics.is_empty());
        assert_eq!(
            to_names(&read.text),
            "hamflathand,hamextfingeru,hampalml,hamchest"
        );
    }

    #[test]
    fn aliases_are_accepted_with_a_warning() {
        let read = from_names("hamceeopen,hampalmud");
        assert_eq!(read.text, "\u{E00B}\u{E03C}");
        assert_eq!(read.diagnostics.len(), 1);
        assert!(!read.diagnostics[0].is_error());
        assert_eq!(read.diagnostics[0].span, Span::at(1));
        assert!(read.diagnostics[0].message.contains("hampalmd"));
    }

    #[test]
    fn unknown_names_are_located_errors_with_suggestions() {
        let read = from_names("hamflathand,hampinchopen,hamchest");
        assert_eq!(read.text, "\u{E001}\u{E052}");
        let error = &read.diagnostics[0];
        assert!(error.is_error());
        assert_eq!(error.span, Span::at(1));
        assert!(error.message.contains("hampinchopen"));
        assert!(
            error.expected.iter().any(|s| s == "hampinch12open"),
            "{:?}",
            error.expected
        );
    }

    #[test]
    fn typos_get_the_nearest_names() {
        let read = from_names("hamindxfinger");
        assert_eq!(read.diagnostics[0].expected[0], "hamindexfinger");
    }

    #[test]
    fn short_names_without_prefix_work() {
        let read = from_names("flathand");
        assert_eq!(read.text, "\u{E001}");
    }

    #[test]
    fn non_symbols_survive_to_names() {
        assert_eq!(to_names("\u{E001}x"), "hamflathand,U+0078");
    }
}
