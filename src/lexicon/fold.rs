//! Case and accent folding for search: `Ärger`, `ARGER` and `arger` all fold to `arger`.
//!
//! Unicode normalisation is not in `std`, and glosses are written in Latin script by the
//! lexicons this tool serves, so folding is a documented table: lower-case with Rust's Unicode
//! case mapping, then map each precomposed Latin letter of Latin-1 Supplement and Latin
//! Extended-A (plus the Romanian comma-below letters) to its base letter(s), and drop combining
//! diacritical marks (U+0300–U+036F) so decomposed input folds the same way. Letters outside the
//! table (Greek, Cyrillic, HamNoSys symbols, …) are kept as they are, lower-cased.

/// The folded form of `text`, used both for what is indexed and for what is searched.
pub fn fold(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars().flat_map(char::to_lowercase) {
        if is_combining_mark(c) {
            continue;
        }
        match base_letters(c) {
            Some(base) => out.push_str(base),
            None => out.push(c),
        }
    }
    out
}

/// Combining Diacritical Marks block.
fn is_combining_mark(c: char) -> bool {
    ('\u{0300}'..='\u{036F}').contains(&c)
}

/// The base letter(s) of a lower-case accented Latin letter.
fn base_letters(c: char) -> Option<&'static str> {
    Some(match c {
        'à' | 'á' | 'â' | 'ã' | 'ä' | 'å' | 'ā' | 'ă' | 'ą' => "a",
        'æ' => "ae",
        'ç' | 'ć' | 'ĉ' | 'ċ' | 'č' => "c",
        'ď' | 'đ' | 'ð' => "d",
        'è' | 'é' | 'ê' | 'ë' | 'ē' | 'ĕ' | 'ė' | 'ę' | 'ě' => "e",
        'ĝ' | 'ğ' | 'ġ' | 'ģ' => "g",
        'ĥ' | 'ħ' => "h",
        'ì' | 'í' | 'î' | 'ï' | 'ĩ' | 'ī' | 'ĭ' | 'į' | 'ı' => "i",
        'ĳ' => "ij",
        'ĵ' => "j",
        'ķ' | 'ĸ' => "k",
        'ĺ' | 'ļ' | 'ľ' | 'ŀ' | 'ł' => "l",
        'ñ' | 'ń' | 'ņ' | 'ň' | 'ŉ' | 'ŋ' => "n",
        'ò' | 'ó' | 'ô' | 'õ' | 'ö' | 'ø' | 'ō' | 'ŏ' | 'ő' => "o",
        'œ' => "oe",
        'ŕ' | 'ŗ' | 'ř' => "r",
        'ś' | 'ŝ' | 'ş' | 'š' | 'ș' | 'ſ' => "s",
        'ß' => "ss",
        'ţ' | 'ť' | 'ŧ' | 'ț' => "t",
        'þ' => "th",
        'ù' | 'ú' | 'û' | 'ü' | 'ũ' | 'ū' | 'ŭ' | 'ů' | 'ű' | 'ų' => "u",
        'ŵ' => "w",
        'ý' | 'ÿ' | 'ŷ' => "y",
        'ź' | 'ż' | 'ž' => "z",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::fold;

    #[test]
    fn case_and_accents_fold_away() {
        assert_eq!(fold("Ärger"), "arger");
        assert_eq!(fold("ÉCOLE"), "ecole");
        assert_eq!(fold("Straße"), "strasse");
        assert_eq!(fold("Łódź"), "lodz");
        assert_eq!(fold("ȘCOALĂ"), "scoala");
    }

    #[test]
    fn decomposed_input_folds_like_precomposed() {
        assert_eq!(fold("e\u{0301}cole"), fold("école"));
    }

    #[test]
    fn other_scripts_and_notation_are_kept() {
        assert_eq!(fold("ДОМ"), "дом");
        assert_eq!(fold("\u{E001}\u{E020}"), "\u{E001}\u{E020}");
        assert_eq!(fold("EEN_1"), "een_1");
    }
}
