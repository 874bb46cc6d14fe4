//! Property tests: SiGML and text round trips keep every symbol, attribute and non-manual;
//! no input, however mangled, makes the reader panic.

use proptest::prelude::*;
use signloom::notation::symbols;
use signloom::sigml::{
    self, Element, HnsSign, Node, Position, SignBody, Timing, diagnose, document_of, tree,
};

/// Element and attribute contents a transcriber may type, including everything XML escapes.
const TEXT_PATTERN: &str = "[a-zA-Z0-9 äöüß_$:&<>\"'\t\n-]{0,12}";

fn any_symbol() -> impl Strategy<Value = char> {
    let codes: Vec<char> = symbols::all().iter().map(|s| s.code).collect();
    proptest::sample::select(codes)
}

fn any_nonmanual() -> impl Strategy<Value = Option<Element>> {
    let names: Vec<&'static str> = vec![
        "hnm_mouthpicture",
        "hnm_mouthgesture",
        "hnm_eyebrows",
        "hnm_eyegaze",
        "hnm_head",
        "hnm_extra",
    ];
    let child = (
        proptest::sample::select(names),
        proptest::option::of(TEXT_PATTERN),
    )
        .prop_map(|(name, value)| {
            let attribute = if name == "hnm_mouthpicture" {
                "picture"
            } else {
                "tag"
            };
            let element = Element::new(name);
            match value {
                Some(value) => element.with_attribute(attribute, value),
                None => element,
            }
        });
    proptest::option::of(proptest::collection::vec(child, 0..4).prop_map(|children| {
        let mut nonmanual = Element::new("hamnosys_nonmanual");
        nonmanual.children = children.into_iter().map(Node::Element).collect();
        nonmanual
    }))
}

fn any_timing() -> impl Strategy<Value = Timing> {
    let positive = proptest::option::of(0.01f64..10.0);
    (positive.clone(), positive.clone(), positive).prop_map(|(duration, speed, timescale)| Timing {
        duration,
        speed,
        timescale,
    })
}

fn any_sign() -> impl Strategy<Value = HnsSign> {
    (
        TEXT_PATTERN,
        proptest::option::of("[a-z]{2,3}"),
        proptest::collection::vec(any_symbol(), 0..30),
        any_nonmanual(),
        any_timing(),
    )
        .prop_map(|(gloss, language, manual, nonmanual, timing)| {
            let text: String = manual.into_iter().collect();
            let mut sign = HnsSign::from_text(gloss, &text);
            sign.sign_language = language;
            sign.nonmanual = nonmanual;
            sign.timing = timing;
            sign
        })
}

/// Positions say where something was read; a written-and-reread tree has other ones.
fn without_positions(mut element: Element) -> Element {
    element.position = Position::default();
    element.children = element
        .children
        .into_iter()
        .map(|node| match node {
            Node::Element(child) => Node::Element(without_positions(child)),
            other => other,
        })
        .collect();
    element
}

fn hns_signs(document: &sigml::SigmlDocument) -> Vec<&HnsSign> {
    document
        .signs()
        .map(|sign| match &sign.body {
            SignBody::Hns(hns) => hns,
            other => panic!("{other:?}"),
        })
        .collect()
}

proptest! {
    #[test]
    fn sigml_round_trip_keeps_symbols_attributes_and_nonmanuals(signs in proptest::collection::vec(any_sign(), 1..5)) {
        let written = sigml::write(&document_of(signs.clone()));
        let reread = sigml::read(&written).expect("our own output reads");
        let reread = hns_signs(&reread);
        prop_assert_eq!(reread.len(), signs.len());
        for (original, again) in signs.iter().zip(reread) {
            prop_assert_eq!(again.text(), original.text());
            prop_assert_eq!(&again.gloss, &original.gloss);
            prop_assert_eq!(&again.sign_language, &original.sign_language);
            prop_assert_eq!(again.timing, original.timing);
            prop_assert_eq!(
                again.nonmanual.clone().map(without_positions),
                original.nonmanual.clone()
            );
        }
        // Writing is canonical: a second pass changes nothing.
        let document = sigml::read(&written).unwrap();
        prop_assert_eq!(sigml::write(&document), written);
    }

    #[test]
    fn sigml_to_text_to_sigml_keeps_symbols_and_nonmanuals(signs in proptest::collection::vec(any_sign(), 1..5)) {
        let document = sigml::read(&sigml::write(&document_of(signs.clone()))).unwrap();
        let texts: Vec<(String, String)> = hns_signs(&document)
            .iter()
            .map(|hns| (hns.gloss.replace(['\t', '\n', '\r'], " "), hns.text()))
            .collect();
        let (lines, _) = sigml::text::write(texts.iter().map(|(g, t)| (g.as_str(), t.as_str())));
        let from_text = sigml::text::read(&lines);
        prop_assert_eq!(from_text.len(), signs.len(), "{:?}", lines);
        let rebuilt: Vec<HnsSign> = from_text
            .into_iter()
            .zip(hns_signs(&document))
            .map(|(sign, read)| match sign.body {
                SignBody::Hns(mut hns) => {
                    hns.nonmanual = read.nonmanual.clone();
                    hns
                }
                other => panic!("{other:?}"),
            })
            .collect();
        let again = sigml::read(&sigml::write(&document_of(rebuilt))).unwrap();
        for (original, again) in hns_signs(&document).iter().zip(hns_signs(&again)) {
            prop_assert_eq!(again.text(), original.text());
            prop_assert_eq!(
                again.nonmanual.clone().map(without_positions),
                original.nonmanual.clone().map(without_positions)
            );
        }
    }

    #[test]
    fn mutated_sigml_never_panics(
        cuts in proptest::collection::vec((0usize..2000, 0usize..40, "[<>/=\"'&;!?a-z \n-]{0,6}"), 1..8)
    ) {
        let mut source = realistic_document();
        for (at, length, insert) in cuts {
            let mut at = at.min(source.len());
            while !source.is_char_boundary(at) { at -= 1; }
            let mut end = (at + length).min(source.len());
            while !source.is_char_boundary(end) { end -= 1; }
            source.replace_range(at..end, &insert);
        }
        if let Ok(document) = sigml::read(&source) {
            for sign in document.signs() {
                let _ = diagnose(sign);
            }
            let _ = sigml::write(&document);
        }
        let _ = tree::read(&source).map(|document| tree::write(&document));
    }

    #[test]
    fn arbitrary_text_never_panics(source in "\\PC{0,200}") {
        let _ = sigml::read(&source);
        for sign in sigml::text::read(&source) {
            let _ = diagnose(&sign);
        }
    }
}

/// A document with every kind of content the reader handles.
fn realistic_document() -> String {
    r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- lexicon -->
<sigml>
  <avatar name="anna"/>
  <hns_sign gloss="HAUS" gloss_language="de" duration="0.8">
    <hamnosys_nonmanual>
      <hnm_mouthpicture picture="haUs"/>
      <hnm_eyebrows tag="RB"/>
    </hamnosys_nonmanual>
    <hamnosys_manual>
      <hamsymmlr/><hamflathand/><hamextfingeru/><hampalml/><hamforehead/><hamtouch/>
      <hamparbegin/><hammoved/><hamreplace/><hamfist/><hamparend/>
    </hamnosys_manual>
  </hns_sign>
  <hns_sign gloss="A&amp;B"><hamnosys_manual><hamcee12open/><hampinchopen/><hamUpperarm/></hamnosys_manual></hns_sign>
  <hamgestural_sign gloss="G">
    <sign_manual both_hands="true">
      <handconfig handshape="flat" extfidir="u"/>
      <par_motion><directedmotion direction="o"/><wristmotion motion="nodding"/></par_motion>
    </sign_manual>
  </hamgestural_sign>
  <sigmlsign gloss="OLD"/>
</sigml>
"#
    .to_string()
}

#[test]
fn realistic_document_reads_as_expected() {
    // The mutation test starts from this document; make sure it exercises what it should.
    let document = sigml::read(&realistic_document()).unwrap();
    assert_eq!(document.signs().count(), 4);
    let hns = hns_signs_of_kind(&document);
    assert_eq!(hns[0].manual.len(), 11);
    assert!(hns[0].nonmanual.is_some());
}

fn hns_signs_of_kind(document: &sigml::SigmlDocument) -> Vec<&HnsSign> {
    document
        .signs()
        .filter_map(|sign| match &sign.body {
            SignBody::Hns(hns) => Some(hns),
            _ => None,
        })
        .collect()
}
