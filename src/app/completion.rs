//! Keyboard entry by name: the symbols a partly typed name can complete to, best first
//! (type `flat` → `hamflathand`).

use crate::notation::{Symbol, symbols};

/// How many completions the editor offers at once; more would not fit under the field, and a
/// transcriber types another letter rather than scroll.
pub const MAX_COMPLETIONS: usize = 8;

/// The symbols whose name completes `typed`, ranked: exact name, then names that start with
/// it (with or without the `ham` prefix, shortest first), then names that contain it, then
/// symbols whose meaning contains it. Case is ignored. At most [`MAX_COMPLETIONS`].
pub fn complete(typed: &str) -> Vec<&'static Symbol> {
    let needle = typed.trim().to_ascii_lowercase();
    if needle.is_empty() {
        return Vec::new();
    }
    let short = needle.strip_prefix("ham").unwrap_or(&needle);
    let mut ranked: Vec<(u8, usize, &'static Symbol)> = symbols::all()
        .iter()
        .filter_map(|symbol| {
            let name = symbol.name.to_ascii_lowercase();
            let bare = name.strip_prefix("ham").unwrap_or(&name);
            let rank = if bare == short {
                0
            } else if bare.starts_with(short) {
                1
            } else if bare.contains(short) {
                2
            } else if needle.len() >= 3 && symbol.meaning.to_lowercase().contains(&needle) {
                3
            } else {
                return None;
            };
            Some((rank, symbol.name.len(), symbol))
        })
        .collect();
    ranked.sort_by_key(|&(rank, len, symbol)| (rank, len, symbol.code));
    ranked
        .into_iter()
        .take(MAX_COMPLETIONS)
        .map(|(.., symbol)| symbol)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(typed: &str) -> Vec<&'static str> {
        complete(typed).iter().map(|s| s.name).collect()
    }

    #[test]
    fn flat_completes_to_the_flat_hand() {
        assert_eq!(names("flat")[0], "hamflathand");
        assert_eq!(names("hamflat")[0], "hamflathand");
        assert_eq!(names("FLAT")[0], "hamflathand");
    }

    #[test]
    fn an_exact_name_comes_first() {
        assert_eq!(names("finger2")[0], "hamfinger2");
        assert_eq!(names("hamchest")[0], "hamchest");
    }

    #[test]
    fn prefix_matches_rank_before_substring_and_meaning_matches() {
        let found = names("palm");
        assert!(found[0].starts_with("hampalm"), "{found:?}");
        let nose = names("nose");
        assert_eq!(nose[0], "hamnose");
    }

    #[test]
    fn nothing_typed_or_nothing_matching_gives_no_completion() {
        assert!(names("").is_empty());
        assert!(names("qqqq").is_empty());
        assert!(names("extfinger").len() <= MAX_COMPLETIONS);
    }
}
