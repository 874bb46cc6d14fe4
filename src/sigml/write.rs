//! Writing the document model as canonical SiGML.
//!
//! The model becomes an element tree and [`tree::write`] formats it (UTF-8, XML declaration,
//! two-space indentation). An `hns_sign` is written with its attributes in a fixed order
//! (`gloss`, `gloss_language`, `sign_language`, `duration`, `speed`, `timescale`, then any
//! others as read), its `hamnosys_nonmanual` unchanged, and a `hamnosys_manual` of one empty
//! element per symbol, spelled as CWASA accepts (see [`super::names`]). Everything the reader
//! kept without interpreting it (gestural signs, settings, unknown elements) is written back
//! as it was read.

use super::model::{HnsSign, Item, ManualKind, SigmlDocument, SignBody, Timing};
use super::names;
use super::tree::{self, Element, Node};
use crate::notation::symbols;

/// Writes a document as canonical SiGML text.
pub fn write(document: &SigmlDocument) -> String {
    tree::write(&to_tree(document))
}

/// The element tree the canonical writer formats (the editor shows it in its tree view).
pub fn to_tree(document: &SigmlDocument) -> tree::Document {
    let mut root = Element::new(document.root.element_name());
    root.attributes = document.root_attributes.clone();
    root.children = document
        .items
        .iter()
        .map(|item| match item {
            Item::Sign(sign) => Node::Element(match &sign.body {
                SignBody::Hns(hns) => hns_element(hns),
                SignBody::Gestural(element) | SignBody::Other(element) => element.clone(),
            }),
            Item::Other(node) => node.clone(),
        })
        .collect();
    tree::Document {
        doctype: document.doctype.clone(),
        before_root: Vec::new(),
        root,
        after_root: Vec::new(),
    }
}

/// The `hns_sign` element for one sign.
pub fn hns_element(sign: &HnsSign) -> Element {
    let mut element = Element::new("hns_sign").with_attribute("gloss", sign.gloss.as_str());
    let optional = [
        ("gloss_language", sign.gloss_language.clone()),
        ("sign_language", sign.sign_language.clone()),
    ];
    let Timing {
        duration,
        speed,
        timescale,
    } = sign.timing;
    let timing = [
        ("duration", duration),
        ("speed", speed),
        ("timescale", timescale),
    ];
    for (name, value) in optional {
        if let Some(value) = value {
            element = element.with_attribute(name, value);
        }
    }
    for (name, value) in timing {
        if let Some(value) = value {
            element = element.with_attribute(name, value.to_string());
        }
    }
    element
        .attributes
        .extend(sign.other_attributes.iter().cloned());
    if let Some(nonmanual) = &sign.nonmanual {
        element.children.push(Node::Element(nonmanual.clone()));
    }
    element.children.push(Node::Element(manual_element(sign)));
    element.children.extend(sign.other_children.iter().cloned());
    element
}

/// Characters that are no HamNoSys symbol cannot be an element; they are written as a comment
/// inside `hamnosys_manual` (which players ignore) so the file still shows what was there.
fn manual_element(sign: &HnsSign) -> Element {
    let mut manual = Element::new("hamnosys_manual");
    manual.children = sign
        .manual
        .iter()
        .map(|symbol| match &symbol.kind {
            ManualKind::Symbol(c) => match symbols::by_char(*c) {
                Some(known) => Node::Element(Element::new(names::written_name(known))),
                None => Node::Comment {
                    content: format!(" not a HamNoSys symbol: U+{:04X} ", *c as u32),
                    position: symbol.position,
                },
            },
            ManualKind::Unknown(element) => Node::Element(element.clone()),
        })
        .collect();
    manual
}

/// A `<sigml>` document holding these `hns_sign`s, in order.
pub fn document_of(signs: impl IntoIterator<Item = HnsSign>) -> SigmlDocument {
    let mut document = SigmlDocument::new();
    document.items = signs
        .into_iter()
        .map(|sign| {
            Item::Sign(super::model::Sign {
                body: SignBody::Hns(sign),
                position: tree::Position::default(),
                diagnostics: Vec::new(),
            })
        })
        .collect();
    document
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sigml::read::read;

    #[test]
    fn writes_one_element_per_symbol_with_cwasa_names() {
        let mut sign = HnsSign::from_text("ARM", "\u{E001}\u{E060}\u{E0AE}\u{E00B}\u{E012}");
        sign.sign_language = Some("dgs".to_string());
        sign.timing.duration = Some(0.5);
        let written = write(&document_of([sign]));
        assert_eq!(
            written,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<sigml>\n  <hns_sign gloss=\"ARM\" sign_language=\"dgs\" duration=\"0.5\">\n    <hamnosys_manual>\n      <hamflathand/>\n      <hamUpperarm/>\n      <hammovex/>\n      <hamceeopen/>\n      <hamfingerhookmod/>\n    </hamnosys_manual>\n  </hns_sign>\n</sigml>\n"
        );
    }

    #[test]
    fn nonmanual_unknown_elements_and_gestural_signs_survive() {
        let source = r#"<?xml version="1.0" encoding="UTF-8"?>
<sigml>
  <avatar name="marc"/>
  <hns_sign gloss="a" extra="e">
    <hamnosys_nonmanual>
      <hnm_mouthpicture picture="a"/>
      <hnm_eyebrows/>
    </hamnosys_nonmanual>
    <hamnosys_manual>
      <hamflathand/>
      <hampinchopen/>
    </hamnosys_manual>
  </hns_sign>
  <hamgestural_sign gloss="g">
    <sign_manual both_hands="true">
      <handconfig handshape="flat"/>
    </sign_manual>
  </hamgestural_sign>
</sigml>
"#;
        let document = read(source).unwrap();
        assert_eq!(write(&document), source);
    }

    #[test]
    fn empty_nonmanual_and_collection_root_are_written_back() {
        let source = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<sigml_collection language=\"lsf\" count=\"1\">\n  <hns_sign gloss=\"\">\n    <hamnosys_nonmanual/>\n    <hamnosys_manual>\n      <hamfist/>\n    </hamnosys_manual>\n  </hns_sign>\n</sigml_collection>\n";
        let document = read(source).unwrap();
        assert!(document.signs().all(|sign| sign.diagnostics.is_empty()));
        assert_eq!(write(&document), source);
    }

    #[test]
    fn characters_that_are_no_symbol_become_a_comment() {
        let written = write(&document_of([HnsSign::from_text("x", "\u{E001}x")]));
        assert!(
            written.contains("<!-- not a HamNoSys symbol: U+0078 -->"),
            "{written}"
        );
    }
}
