//! Reading SiGML into the document model, tolerantly.
//!
//! Only malformed XML or a root that is not SiGML fails the whole document. Everything else is a
//! diagnostic on the sign it concerns, and the other signs are read as usual: an unknown symbol
//! name is an error on its sign (the element is kept), a spelling variant is a warning, an
//! element SiGML does not define is kept and reported.

use super::model::{
    HnsSign, Item, ManualKind, ManualSymbol, Root, SigmlDiagnostic, SigmlDocument, Sign, SignBody,
    Timing,
};
use super::names::{self, ElementName};
use super::nonmanual;
use super::tree::{self, Attribute, Element, Node, Position, XmlError};
use crate::notation::{self, Diagnostic, Span};

/// Why a document could not be read at all.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SigmlError {
    /// The file is not well-formed XML.
    #[error("not well-formed XML: {0}")]
    Xml(#[from] XmlError),
    /// The file is XML but its root element is not a SiGML one.
    #[error(
        "line {}, column {}: the root element is <{root}>, not <sigml> or <sigml_collection>",
        position.line,
        position.column
    )]
    NotSigml {
        /// The root element's name.
        root: String,
        /// Where it is.
        position: Position,
    },
}

impl SigmlError {
    /// Where the problem is.
    pub fn position(&self) -> Position {
        match self {
            SigmlError::Xml(error) => error.position,
            SigmlError::NotSigml { position, .. } => *position,
        }
    }

    /// What is wrong, without the position (for `FILE:LINE:COLUMN: error: …` lines).
    pub fn message(&self) -> String {
        match self {
            SigmlError::Xml(error) => format!("not well-formed XML: {}", error.message),
            SigmlError::NotSigml { root, .. } => {
                format!("the root element is <{root}>, not <sigml> or <sigml_collection>")
            }
        }
    }
}

/// Reads a SiGML document from its text.
pub fn read(source: &str) -> Result<SigmlDocument, SigmlError> {
    from_tree(tree::read(source)?)
}

/// Interprets an element tree already read (the editor has one for its tree view).
pub fn from_tree(document: tree::Document) -> Result<SigmlDocument, SigmlError> {
    let tree::Document {
        doctype,
        before_root,
        root,
        after_root,
    } = document;
    let mut model = SigmlDocument {
        doctype,
        ..SigmlDocument::new()
    };
    model.items.extend(before_root.into_iter().map(Item::Other));
    match root.name.as_str() {
        "sigml" | "sigml_collection" => {
            if root.name == "sigml_collection" {
                model.root = Root::Collection;
            }
            model.root_attributes = root.attributes;
            for node in root.children {
                read_item(node, &mut model);
            }
        }
        "hns_sign" | "hamgestural_sign" => {
            let mut sign = read_sign(root);
            sign.diagnostics.insert(
                0,
                SigmlDiagnostic::warning(
                    sign.position,
                    "the sign is not inside <sigml>; it is read as a one-sign document",
                ),
            );
            model.items.push(Item::Sign(sign));
        }
        _ => {
            return Err(SigmlError::NotSigml {
                root: root.name,
                position: root.position,
            });
        }
    }
    model.items.extend(after_root.into_iter().map(Item::Other));
    Ok(model)
}

/// Elements SiGML allows beside signs, kept as they are.
const SETTINGS: &[&str] = &["avatar", "player_settings"];

fn read_item(node: Node, model: &mut SigmlDocument) {
    match node {
        Node::Element(element) if SETTINGS.contains(&element.name.as_str()) => {
            model.items.push(Item::Other(Node::Element(element)));
        }
        Node::Element(element) => model.items.push(Item::Sign(read_sign(element))),
        Node::Text { content, position } => {
            model.diagnostics.push(SigmlDiagnostic::warning(
                position,
                "text directly inside the root element means nothing in SiGML (kept)",
            ));
            model
                .items
                .push(Item::Other(Node::Text { content, position }));
        }
        other => model.items.push(Item::Other(other)),
    }
}

fn read_sign(element: Element) -> Sign {
    let position = element.position;
    let (body, diagnostics) = match element.name.as_str() {
        "hns_sign" => {
            let mut diagnostics = Vec::new();
            let sign = read_hns(element, &mut diagnostics);
            (SignBody::Hns(sign), diagnostics)
        }
        "hamgestural_sign" => (SignBody::Gestural(element), Vec::new()),
        name => {
            let message = match name {
                "sigmlsign" => {
                    "<sigmlsign> is legacy SiGML 1.0; it is kept unchanged but not interpreted"
                        .to_string()
                }
                "animdata_sign" | "signing_ref" | "hamgestural_segment" => {
                    format!("<{name}> is kept unchanged; signloom does not interpret it")
                }
                _ => format!("<{name}> is not a SiGML signing unit; it is kept unchanged"),
            };
            (
                SignBody::Other(element),
                vec![SigmlDiagnostic::warning(position, message)],
            )
        }
    };
    Sign {
        body,
        position,
        diagnostics,
    }
}

fn read_hns(element: Element, diagnostics: &mut Vec<SigmlDiagnostic>) -> HnsSign {
    let position = element.position;
    let mut sign = HnsSign::default();
    let mut has_gloss = false;
    for attribute in element.attributes {
        match attribute.name.as_str() {
            "gloss" => {
                has_gloss = true;
                sign.gloss = attribute.value;
            }
            "gloss_language" => sign.gloss_language = Some(attribute.value),
            "sign_language" => sign.sign_language = Some(attribute.value),
            "duration" | "speed" | "timescale" => {
                read_timing(attribute, &mut sign, position, diagnostics);
            }
            name => {
                diagnostics.push(SigmlDiagnostic::warning(
                    position,
                    format!("attribute {name} is not part of hns_sign (kept)"),
                ));
                sign.other_attributes.push(attribute);
            }
        }
    }
    if !has_gloss {
        diagnostics.push(SigmlDiagnostic::warning(
            position,
            "the sign has no gloss attribute (the SiGML DTD requires one)",
        ));
    }
    let mut has_manual = false;
    for node in element.children {
        match node {
            Node::Element(child) if child.name == "hamnosys_manual" && !has_manual => {
                has_manual = true;
                sign.manual = read_manual(&child, diagnostics);
            }
            Node::Element(child)
                if child.name == "hamnosys_nonmanual" && sign.nonmanual.is_none() =>
            {
                diagnostics.extend(nonmanual::check(&child));
                sign.nonmanual = Some(child);
            }
            Node::Element(child) => {
                let message = if matches!(
                    child.name.as_str(),
                    "hamnosys_manual" | "hamnosys_nonmanual"
                ) {
                    format!(
                        "a second <{}> in one sign (kept, but players use only the first)",
                        child.name
                    )
                } else {
                    format!(
                        "<{}> is not part of an hns_sign (kept unchanged)",
                        child.name
                    )
                };
                diagnostics.push(SigmlDiagnostic::warning(child.position, message));
                sign.other_children.push(Node::Element(child));
            }
            Node::Text { content, position } => {
                diagnostics.push(SigmlDiagnostic::warning(
                    position,
                    "text inside hns_sign means nothing in SiGML (kept)",
                ));
                sign.other_children.push(Node::Text { content, position });
            }
            comment => sign.other_children.push(comment),
        }
    }
    if !has_manual {
        diagnostics.push(SigmlDiagnostic::error(
            position,
            "the sign has no <hamnosys_manual>, so there is nothing to perform",
        ));
    }
    sign
}

fn read_timing(
    attribute: Attribute,
    sign: &mut HnsSign,
    position: Position,
    diagnostics: &mut Vec<SigmlDiagnostic>,
) {
    let number = attribute
        .value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite());
    // A duration may be zero; a speed or time scale of zero would make the effective duration
    // (duration × timescale / speed) meaningless.
    let usable = match attribute.name.as_str() {
        "duration" => number.filter(|&v| v >= 0.0),
        _ => number.filter(|&v| v > 0.0),
    };
    let Some(value) = usable else {
        let wanted = if attribute.name == "duration" {
            "a number of seconds, 0 or more"
        } else {
            "a number greater than 0"
        };
        diagnostics.push(SigmlDiagnostic::warning(
            position,
            format!(
                "{}=\"{}\" is not {wanted}; players ignore it (kept)",
                attribute.name, attribute.value
            ),
        ));
        sign.other_attributes.push(attribute);
        return;
    };
    let slot: &mut Timing = &mut sign.timing;
    match attribute.name.as_str() {
        "duration" => slot.duration = Some(value),
        "speed" => slot.speed = Some(value),
        _ => slot.timescale = Some(value),
    }
}

fn read_manual(manual: &Element, diagnostics: &mut Vec<SigmlDiagnostic>) -> Vec<ManualSymbol> {
    let mut symbols = Vec::new();
    for node in &manual.children {
        let child = match node {
            Node::Element(child) => child,
            Node::Text { content, position } => {
                let shown: String = content.trim().chars().take(20).collect();
                diagnostics.push(SigmlDiagnostic::warning(
                    *position,
                    format!(
                        "text \"{shown}\" inside hamnosys_manual is ignored (players ignore it too)"
                    ),
                ));
                continue;
            }
            // Comments and processing instructions between symbols are formatting.
            Node::Comment { .. } | Node::ProcessingInstruction { .. } => continue,
        };
        let index = symbols.len();
        let span = Span::at(index);
        let kind = match names::classify(&child.name) {
            ElementName::Written(symbol) => ManualKind::Symbol(symbol.code),
            ElementName::Variant { symbol, note } => {
                diagnostics.push(SigmlDiagnostic::at_symbols(
                    Diagnostic::warning(
                        span,
                        format!(
                            "<{}/> ({note}) is accepted and written as <{}/>",
                            child.name,
                            names::written_name(symbol)
                        ),
                    ),
                    child.position,
                ));
                ManualKind::Symbol(symbol.code)
            }
            ElementName::Unknown => {
                diagnostics.push(SigmlDiagnostic::at_symbols(
                    Diagnostic::error(
                        span,
                        format!(
                            "<{}/> at {} is not a HamNoSys symbol (kept, but players drop it)",
                            child.name, child.position
                        ),
                    )
                    .expecting(suggestions(&child.name)),
                    child.position,
                ));
                ManualKind::Unknown(child.clone())
            }
        };
        if matches!(kind, ManualKind::Symbol(_))
            && !(child.attributes.is_empty() && child.is_empty())
        {
            diagnostics.push(SigmlDiagnostic::at_symbols(
                Diagnostic::warning(
                    span,
                    format!(
                        "<{}> is a symbol element and takes no attributes or content; they are not kept",
                        child.name
                    ),
                ),
                child.position,
            ));
        }
        symbols.push(ManualSymbol {
            kind,
            position: child.position,
        });
    }
    symbols
}

/// The symbol names nearest to an unknown element name, from the ASCII name entry's
/// suggestions (one source of truth for "did you mean").
fn suggestions(name: &str) -> Vec<String> {
    let read = notation::names::from_names(name);
    if let Some(error) = read.diagnostics.iter().find(|d| d.is_error()) {
        return error.expected.clone();
    }
    // Name entry accepts forms SiGML does not (a name without `ham`): suggest the real name.
    read.text
        .chars()
        .filter_map(notation::symbols::by_char)
        .map(|symbol| names::written_name(symbol).to_string())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::notation::Severity;

    fn hns(document: &SigmlDocument, index: usize) -> &HnsSign {
        match &document.signs().nth(index).unwrap().body {
            SignBody::Hns(sign) => sign,
            other => panic!("not hns: {other:?}"),
        }
    }

    fn messages(sign: &Sign) -> Vec<(Severity, String)> {
        sign.diagnostics
            .iter()
            .map(|d| (d.diagnostic.severity, d.diagnostic.message.clone()))
            .collect()
    }

    #[test]
    fn reads_an_hns_sign_with_attributes_manual_and_nonmanual() {
        let document = read(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<sigml>
  <hns_sign gloss="HAUS" gloss_language="de" sign_language="dgs" duration="0.8" speed="1.5" timescale="2">
    <hamnosys_nonmanual>
      <hnm_mouthpicture picture="haUs"/>
      <hnm_eyebrows/>
    </hamnosys_nonmanual>
    <hamnosys_manual>
      <hamflathand/> <hamextfingeru/>
      <!-- palm -->
      <hampalml/>
    </hamnosys_manual>
  </hns_sign>
</sigml>"#,
        )
        .unwrap();
        let sign = hns(&document, 0);
        assert_eq!(sign.gloss, "HAUS");
        assert_eq!(sign.gloss_language.as_deref(), Some("de"));
        assert_eq!(sign.sign_language.as_deref(), Some("dgs"));
        assert_eq!(
            sign.timing,
            Timing {
                duration: Some(0.8),
                speed: Some(1.5),
                timescale: Some(2.0)
            }
        );
        assert_eq!(sign.text(), "\u{E001}\u{E020}\u{E03E}");
        assert_eq!(
            sign.manual[2].position,
            Position {
                line: 11,
                column: 7
            }
        );
        let nonmanual = sign.nonmanual.as_ref().unwrap();
        assert_eq!(nonmanual.elements().count(), 2);
        // The only remark is the tag-less eyebrows element.
        let found = messages(document.signs().next().unwrap());
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(found[0].1.contains("no tag"));
    }

    #[test]
    fn aliases_are_warnings_at_their_element() {
        let document = read(
            "<sigml><hns_sign gloss=\"x\"><hamnosys_manual>\n<hamcee12open/><hamfingerhookedmod/><hamUpperarm/><hamupperarm/><hampalmud/>\n</hamnosys_manual></hns_sign></sigml>",
        )
        .unwrap();
        let sign = document.signs().next().unwrap();
        assert_eq!(
            hns(&document, 0).text(),
            "\u{E00B}\u{E012}\u{E060}\u{E060}\u{E03C}"
        );
        let warnings: Vec<_> = sign.diagnostics.iter().collect();
        // hamUpperarm is the spelling signloom writes: no warning for it.
        let spans: Vec<usize> = warnings.iter().map(|d| d.diagnostic.span.start).collect();
        assert_eq!(spans, [0, 1, 3, 4]);
        assert!(warnings.iter().all(|d| !d.is_error()));
        assert_eq!(
            warnings[1].position,
            Position {
                line: 2,
                column: 16
            }
        );
        assert!(warnings[2].diagnostic.message.contains("CWASA"));
    }

    #[test]
    fn unknown_element_is_an_error_that_keeps_the_element() {
        let document = read(
            "<sigml>\n<hns_sign gloss=\"x\"><hamnosys_manual><hamflathand/>\n  <hampinchopen/><hamchest/></hamnosys_manual></hns_sign></sigml>",
        )
        .unwrap();
        let sign = document.signs().next().unwrap();
        let error = &sign.diagnostics[0];
        assert!(error.is_error());
        assert_eq!(error.diagnostic.span, Span::at(1));
        assert_eq!(error.position, Position { line: 3, column: 3 });
        assert!(error.diagnostic.message.contains("<hampinchopen/> at 3:3"));
        assert!(
            error
                .diagnostic
                .expected
                .iter()
                .any(|s| s == "hampinch12open")
        );
        let manual = &hns(&document, 0).manual;
        assert!(matches!(&manual[1].kind, ManualKind::Unknown(e) if e.name == "hampinchopen"));
        // Later symbols keep their element positions.
        assert_eq!(hns(&document, 0).text(), "\u{E001}\u{FFFD}\u{E052}");
    }

    #[test]
    fn a_bad_sign_among_good_ones_does_not_stop_the_others() {
        let document = read(
            "<sigml><hns_sign gloss=\"a\"><hamnosys_manual><hamfist/></hamnosys_manual></hns_sign>\
             <hns_sign gloss=\"b\"><hamnosys_manual><hamnonsense/></hamnosys_manual></hns_sign>\
             <hns_sign gloss=\"c\"/>\
             <hns_sign gloss=\"d\"><hamnosys_manual><hamflathand/></hamnosys_manual></hns_sign></sigml>",
        )
        .unwrap();
        let signs: Vec<&Sign> = document.signs().collect();
        assert_eq!(signs.len(), 4);
        assert!(!signs[0].has_errors());
        assert!(signs[1].has_errors());
        assert!(signs[2].has_errors(), "no manual is an error");
        assert!(!signs[3].has_errors());
        assert_eq!(hns(&document, 3).text(), "\u{E001}");
    }

    #[test]
    fn collection_root_settings_gestural_and_legacy_units() {
        let document = read(
            r#"<sigml_collection language="lsf" count="2">
  <avatar name="anna"/>
  <!-- a note -->
  <player_settings/>
  <hamgestural_sign gloss="G"><sign_manual><handconfig handshape="flat"/></sign_manual></hamgestural_sign>
  <sigmlsign gloss="OLD"><handconfig d2345="bent"/></sigmlsign>
  <mystery/>
</sigml_collection>"#,
        )
        .unwrap();
        assert_eq!(document.root, Root::Collection);
        assert_eq!(document.root_attributes.len(), 2);
        let signs: Vec<&Sign> = document.signs().collect();
        assert_eq!(signs.len(), 3);
        assert!(matches!(&signs[0].body, SignBody::Gestural(e) if e.elements().count() == 1));
        assert!(signs[0].diagnostics.is_empty());
        assert_eq!(signs[1].gloss(), "OLD");
        assert!(messages(signs[1])[0].1.contains("legacy"));
        assert!(messages(signs[2])[0].1.contains("<mystery>"));
        assert_eq!(document.items.len(), 6);
    }

    #[test]
    fn timing_values_that_are_not_numbers_are_kept_with_a_warning() {
        let document = read(
            "<sigml><hns_sign gloss=\"x\" speed=\"0\" duration=\"fast\" extra=\"1\"><hamnosys_manual/></hns_sign></sigml>",
        )
        .unwrap();
        let sign = hns(&document, 0);
        assert_eq!(sign.timing, Timing::default());
        assert_eq!(sign.other_attributes.len(), 3);
        assert_eq!(document.signs().next().unwrap().diagnostics.len(), 3);
    }

    #[test]
    fn a_root_that_is_not_sigml_is_an_error_and_a_bare_sign_is_read() {
        let error = read("\n <html/>").unwrap_err();
        assert!(matches!(error, SigmlError::NotSigml { .. }));
        assert_eq!(error.position(), Position { line: 2, column: 2 });
        assert!(error.message().contains("<html>"));
        let document =
            read("<hns_sign gloss=\"x\"><hamnosys_manual><hamfist/></hamnosys_manual></hns_sign>")
                .unwrap();
        assert_eq!(document.signs().count(), 1);
        assert!(matches!(read("<sigml>"), Err(SigmlError::Xml(_))));
    }
}
