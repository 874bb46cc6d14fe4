//! One file's text, whichever form it is in: SiGML or the text sign list, told apart by the
//! file name and the content, read into one [`SigmlDocument`].
//!
//! Every reader of sign files (the command line's INPUT, lexicon import, the editor's Open)
//! should decide the form here, so they all accept the same files.

use super::model::{Item, SigmlDocument};
use super::read::{self, SigmlError};
use super::text;
use std::path::Path;

/// File extensions that are SiGML whatever the content looks like.
pub const SIGML_EXTENSIONS: &[&str] = &["sigml", "xml"];

/// True if a file called `name` with this text is SiGML: by extension, or by content (XML
/// starts with `<` after a byte-order mark and white space; a HamNoSys line never does).
pub fn is_sigml(name: &str, source: &str) -> bool {
    let by_extension = Path::new(name)
        .extension()
        .and_then(|extension| extension.to_str())
        .is_some_and(|extension| {
            SIGML_EXTENSIONS
                .iter()
                .any(|known| extension.eq_ignore_ascii_case(known))
        });
    by_extension
        || source
            .trim_start_matches('\u{FEFF}')
            .trim_start()
            .starts_with('<')
}

/// Reads the signs of a file called `name` (the name only decides the form). A text sign list
/// always reads; SiGML fails only when it is not well-formed or not SiGML.
pub fn read_signs(name: &str, source: &str) -> Result<SigmlDocument, SigmlError> {
    if is_sigml(name, source) {
        read::read(source)
    } else {
        let mut document = SigmlDocument::new();
        document.items = text::read(source).into_iter().map(Item::Sign).collect();
        Ok(document)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn form_is_decided_by_extension_then_content() {
        assert!(is_sigml("a.SiGML", "hamflathand"));
        assert!(is_sigml("-", "\u{FEFF}\n  <sigml/>"));
        assert!(!is_sigml("a.txt", "HAUS\t\u{E001}"));
        let document = read_signs("list.txt", "A\thamflathand\nB\thamfist\n").unwrap();
        assert_eq!(document.signs().count(), 2);
        assert!(read_signs("broken.sigml", "hamflathand").is_err());
    }
}
