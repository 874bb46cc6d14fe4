//! Turning the signs of a file into entry data, through `sigml` (which reads both SiGML and
//! the `gloss<TAB>hamnosys` text list into one model, and decides every sign's diagnostics).
//!
//! What an entry has no field for — an `hns_sign`'s timing or unknown attributes, elements that
//! name no symbol — is kept: the sign's element as read goes into `Source::original`, and the
//! exporter takes it back from there while the notation is unchanged.

use super::IncomingSign;
use crate::lexicon::entry::{EntryData, Source, StoredDiagnostic};
use crate::sigml::{self, SigmlDiagnostic, Sign, SignBody, tree};

/// The signs of one file's text, read by `sigml::input` (which decides, for every reader of
/// sign files alike, whether it is SiGML or a text sign list). `Err` (with a located reason)
/// when the file cannot be read as SiGML at all.
pub fn read_source(file: &str, text: &str) -> Result<Vec<IncomingSign>, String> {
    let body = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let document = sigml::input::read_signs(file, body).map_err(|error| error.to_string())?;
    let signs: Vec<Sign> = document.signs().cloned().collect();
    let count = signs.len();
    Ok(signs
        .iter()
        .enumerate()
        .map(|(index, sign)| incoming(file, index, count, sign))
        .collect())
}

fn incoming(file: &str, index: usize, count: usize, sign: &Sign) -> IncomingSign {
    let mut import_diagnostics: Vec<StoredDiagnostic> =
        sign.diagnostics.iter().map(stored).collect();
    let mut gloss = sign.gloss().trim().to_string();
    if gloss.is_empty() {
        gloss = super::fallback_gloss(file, index, count);
        import_diagnostics.push(StoredDiagnostic {
            error: false,
            start: 0,
            end: 0,
            message: format!("the sign had no gloss; it was named `{gloss}` after its file"),
        });
    }
    let mut data = EntryData {
        gloss,
        import_diagnostics,
        ..EntryData::default()
    };
    let mut original = None;
    match &sign.body {
        SignBody::Hns(hns) => {
            data.hamnosys = hns.text();
            data.sign_language = hns.sign_language.clone().unwrap_or_default();
            data.gloss_language = hns.gloss_language.clone().unwrap_or_default();
            data.nonmanual = hns.nonmanual.as_ref().map(element_xml);
            let lossy = sign.has_errors()
                || hns.timing != sigml::Timing::default()
                || !hns.other_attributes.is_empty()
                || !hns.other_children.is_empty();
            if lossy {
                original = Some(element_xml(&sigml::write::hns_element(hns)));
            }
        }
        SignBody::Gestural(element) | SignBody::Other(element) => {
            data.sign_language = element.attribute("sign_language").unwrap_or("").to_string();
            data.gloss_language = element
                .attribute("gloss_language")
                .unwrap_or("")
                .to_string();
            data.unit_xml = Some(element_xml(element));
        }
    }
    data.source = Some(Source {
        file: file.to_string(),
        index,
        original,
    });
    IncomingSign {
        data,
        location: format!("{}:{}", sign.position.line, sign.position.column),
    }
}

/// An element as XML text, formatted as the canonical writer formats it.
pub(crate) fn element_xml(element: &tree::Element) -> String {
    let mut out = String::new();
    tree::write_element(element, 0, &mut out);
    out.trim_end().to_string()
}

/// A reading diagnostic as the lexicon keeps it, with its line:column in the message when it
/// is about an element rather than a symbol.
fn stored(diagnostic: &SigmlDiagnostic) -> StoredDiagnostic {
    let mut kept = StoredDiagnostic::from(&diagnostic.diagnostic);
    let position = diagnostic.position;
    kept.message = format!("{}:{}: {}", position.line, position.column, kept.message);
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_lines_in_both_spellings() {
        let signs = read_source(
            "words.txt",
            "HOUSE\t\u{E001}\u{E020}\n\nTREE\thamfinger2,hamextfingeru\r\n",
        )
        .unwrap();
        assert_eq!(signs.len(), 2);
        assert_eq!(signs[0].data.gloss, "HOUSE");
        assert_eq!(signs[0].data.hamnosys, "\u{E001}\u{E020}");
        assert_eq!(signs[1].data.hamnosys, "\u{E002}\u{E020}");
        assert_eq!(signs[1].data.source.as_ref().unwrap().index, 1);
    }

    #[test]
    fn unknown_names_are_kept_with_the_original() {
        let signs = read_source("words.txt", "BAD\thamflathand,hampinchopen,hamchest\n").unwrap();
        let data = &signs[0].data;
        assert_eq!(data.hamnosys.chars().count(), 3, "positions are kept");
        assert!(data.import_diagnostics.iter().any(|d| d.error));
        let original = data.source.as_ref().unwrap().original.as_deref().unwrap();
        assert!(original.contains("<hampinchopen/>"), "{original}");
    }

    #[test]
    fn signs_without_gloss_are_named_after_the_file() {
        let signs = read_source("dir/words.txt", "\u{E001}\n\u{E002}\n").unwrap();
        assert_eq!(signs[0].data.gloss, "words #0");
        assert_eq!(signs[1].data.gloss, "words #1");
    }

    #[test]
    fn gestural_signs_are_kept_as_their_element() {
        let signs = read_source(
            "een.sigml",
            "<sigml><hamgestural_sign gloss=\"EEN\" sign_language=\"ngt\"><sign_manual>\
             <handconfig handshape=\"finger2\"/></sign_manual></hamgestural_sign></sigml>",
        )
        .unwrap();
        let data = &signs[0].data;
        assert_eq!(data.gloss, "EEN");
        assert_eq!(data.sign_language, "ngt");
        assert!(
            data.unit_xml
                .as_deref()
                .unwrap()
                .contains("handshape=\"finger2\"")
        );
        assert!(data.hamnosys.is_empty());
    }

    #[test]
    fn xml_that_is_not_sigml_is_refused_with_a_location() {
        let error = read_source("x.sigml", "<sigml><hns_sign></sigml>").unwrap_err();
        assert!(error.contains("line"), "{error}");
    }
}
