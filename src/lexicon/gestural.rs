//! The HamNoSys symbols a gestural SiGML sign uses, so that "signs with this handshape /
//! location / movement" also finds signs kept as `hamgestural_sign` (the NGT starter lexicon
//! is all gestural).
//!
//! Gestural attributes name the same things as HNS symbols (hamnosys-spec.md §3.5, UEA's h2s
//! mapping read backwards): `handshape="finger2"` is `hamfinger2` (`flat` is `hamflathand`,
//! `cee12open` is `hamceeopen`); `location="chest"` is `hamchest` and finger parts such as
//! `location="tip"` are `hamfingertip`; `directedmotion direction="u"` is `hammoveu`;
//! `circularmotion axis="l"` is `hamcirclel`; `wristmotion motion="nodding"` is `hamnodding`;
//! `fingerplay` is `hamfingerplay`. A value that names no symbol of the right kind is ignored.

use crate::notation::{Category, symbols};
use crate::sigml::tree::{self, Element};
use std::collections::BTreeSet;

/// The symbols `xml` (a signing unit's element) uses; empty when it is not readable XML.
pub fn gestural_symbols(xml: &str) -> BTreeSet<char> {
    let mut found = BTreeSet::new();
    if let Ok(document) = tree::read(xml) {
        collect(&document.root, &mut found);
    }
    found
}

fn collect(element: &Element, found: &mut BTreeSet<char>) {
    if element.name == "fingerplay" {
        add(found, "hamfingerplay", &[Category::MovementOther]);
    }
    for attribute in &element.attributes {
        let value = attribute.value.as_str();
        match (element.name.as_str(), attribute.name.as_str()) {
            (_, "handshape" | "second_handshape") => {
                let name = match value {
                    "flat" => "hamflathand".to_string(),
                    "cee12open" => "hamceeopen".to_string(),
                    other => format!("ham{other}"),
                };
                add(found, &name, &[Category::Handshape]);
            }
            ("location_bodyarm" | "location_hand", "location" | "second_location") => {
                let places = [
                    Category::LocationHead,
                    Category::LocationBody,
                    Category::LocationArm,
                    Category::LocationHand,
                    Category::FingerPart,
                ];
                if !add(found, &format!("ham{value}"), &places) {
                    add(found, &format!("hamfinger{value}"), &places);
                }
            }
            ("directedmotion", "direction" | "second_direction") => {
                add(
                    found,
                    &format!("hammove{value}"),
                    &[Category::MovementStraight],
                );
            }
            ("circularmotion", "axis" | "second_axis") => {
                add(
                    found,
                    &format!("hamcircle{value}"),
                    &[Category::MovementCircle],
                );
            }
            ("wristmotion", "motion") => {
                add(found, &format!("ham{value}"), &[Category::MovementOther]);
            }
            _ => {}
        }
    }
    for child in element.elements() {
        collect(child, found);
    }
}

/// Adds the symbol called `name` if it is of one of `kinds`; true when it was.
fn add(found: &mut BTreeSet<char>, name: &str, kinds: &[Category]) -> bool {
    match symbols::by_name(name).map(|matched| matched.symbol()) {
        Some(symbol) if kinds.contains(&symbol.category) => {
            found.insert(symbol.code);
            true
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attributes_name_their_symbols() {
        let found = gestural_symbols(
            r#"<hamgestural_sign gloss="x"><sign_manual>
                 <handconfig handshape="flat" second_handshape="cee12open"/>
                 <location_bodyarm location="chest"><location_hand location="tip"/></location_bodyarm>
                 <directedmotion direction="u"/><circularmotion axis="l"/>
                 <wristmotion motion="nodding"/><fingerplay/>
               </sign_manual></hamgestural_sign>"#,
        );
        let names: Vec<&str> = found
            .iter()
            .map(|&c| symbols::by_char(c).unwrap().name)
            .collect();
        for name in [
            "hamflathand",
            "hamceeopen",
            "hamchest",
            "hamfingertip",
            "hammoveu",
            "hamcirclel",
            "hamnodding",
            "hamfingerplay",
        ] {
            assert!(names.contains(&name), "{name} in {names:?}");
        }
        assert_eq!(names.len(), 8);
    }

    #[test]
    fn unknown_values_and_bad_xml_give_nothing() {
        assert!(gestural_symbols("<handconfig handshape=\"blob\"/>").is_empty());
        assert!(gestural_symbols("<unclosed").is_empty());
    }
}
