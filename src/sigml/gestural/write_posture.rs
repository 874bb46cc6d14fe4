//! Writing postures: hand configurations and locations.

use super::attributes::AttributeWriter;
use super::read_posture::BEND_ATTRIBUTES;
use crate::phonology::hand::{HandConfig, HandConfigStep};
use crate::phonology::joints::{BEND_NAMES, THUMB_NAMES};
use crate::phonology::location::{BodyArmLocation, HandConstellation, HandLocation, Location};
use crate::phonology::posture::Posture;
use crate::sigml::tree::Element;

/// The posture's elements in DTD order: hand steps, then the location.
pub(super) fn posture_elements(posture: &Posture) -> Vec<Element> {
    let mut elements: Vec<Element> = posture
        .hands
        .iter()
        .map(|step| match step {
            HandConfigStep::Shared(config) => handconfig_element(config),
            HandConfigStep::Split {
                dominant,
                nondominant,
            } => Element::new("split_handconfig")
                .with_child(handconfig_element(dominant))
                .with_child(handconfig_element(nondominant)),
        })
        .collect();
    elements.extend(posture.overridden_locations.iter().map(location_element));
    if let Some(location) = &posture.location {
        elements.push(location_element(location));
    }
    elements
}

/// One `handconfig`, attributes in the DTD's order.
pub(super) fn handconfig_element(config: &HandConfig) -> Element {
    let mut w = AttributeWriter::new();
    w.opt("handshape", &config.handshape);
    w.opt("second_handshape", &config.second_handshape);
    w.flag("approx_shape", config.approx_shape);
    w.opt("splay", &config.splay);
    let bend = |code: &Option<crate::phonology::BendCode>| code.map(|c| c.to_sigml(BEND_NAMES));
    let thumb = |code: &Option<crate::phonology::ThumbCode>| code.map(|c| c.to_sigml(THUMB_NAMES));
    w.opt("mainbend", &bend(&config.main_bend));
    w.opt("second_mainbend", &bend(&config.second_main_bend));
    w.opt("thumbpos", &thumb(&config.thumb_pos));
    w.opt("second_thumbpos", &thumb(&config.second_thumb_pos));
    w.opt("ceeopening", &config.cee_opening);
    w.opt("second_ceeopening", &config.second_cee_opening);
    w.opt("specialfingers", &config.special_fingers);
    w.opt("exempteddigits", &config.exempted_digits);
    for (name, code) in BEND_ATTRIBUTES.iter().zip(&config.digit_bends) {
        w.opt(name, &bend(code));
    }
    w.opt("contactpair", &config.contact_pair);
    w.opt("contactkind", &config.contact_kind);
    w.opt("second_contactpair", &config.second_contact_pair);
    w.opt("second_contactkind", &config.second_contact_kind);
    w.opt("thumbbetween", &config.thumb_between);
    w.flag("thumbenclosed", config.thumb_enclosed);
    w.opt("thumbcontact", &config.thumb_contact);
    w.opt("opposedfinger", &config.opposed_finger);
    w.opt("successivefingers", &config.successive_fingers);
    w.opt("extfidir", &config.ext_finger_dir);
    w.opt("second_extfidir", &config.second_ext_finger_dir);
    w.flag("abs_extfidir", config.abs_ext_finger_dir);
    w.flag("rel_extfidir", config.rel_ext_finger_dir);
    w.flag("approx_extfidir", config.approx_ext_finger_dir);
    w.opt("palmor", &config.palm_dir);
    w.opt("second_palmor", &config.second_palm_dir);
    w.flag("abs_palmor", config.abs_palm_dir);
    w.flag("rel_palmor", config.rel_palm_dir);
    w.flag("approx_palmor", config.approx_palm_dir);
    w.opt("bodypart", &config.body_part);
    w.opt("side", &config.side);
    w.finish("handconfig", &config.unknown)
}

/// A location element.
pub(super) fn location_element(location: &Location) -> Element {
    match location {
        Location::BodyArm(location) => bodyarm_element(location),
        Location::Hand(location) => hand_location_element(location),
        Location::Constellation(constellation) => constellation_element(constellation),
        Location::Split(pair) => {
            let mut element = Element::new("split_location").with_child(location_element(&pair.0));
            if let Some(nondominant) = &pair.1 {
                element = element.with_child(location_element(nondominant));
            }
            element
        }
        Location::UseName(name) => {
            Element::new("use_locname").with_attribute("use_locname", name.clone())
        }
    }
}

fn bodyarm_element(location: &BodyArmLocation) -> Element {
    let mut w = AttributeWriter::new();
    w.opt("location", &location.site);
    w.opt("second_location", &location.second_site);
    w.opt("side", &location.side);
    w.opt("second_side", &location.second_side);
    w.flag("approx_location", location.approx);
    w.flag("second_approx_location", location.second_approx);
    w.flag("behind", location.behind);
    w.opt("contact", &location.contact);
    w.opt("def_locname", &location.define_name);
    let mut element = w.finish("location_bodyarm", &location.unknown);
    if let Some(part) = &location.hand_part {
        element = element.with_child(hand_location_element(part));
    }
    element
}

fn hand_location_element(location: &HandLocation) -> Element {
    let mut w = AttributeWriter::new();
    w.opt("location", &location.site);
    w.opt("second_location", &location.second_site);
    w.opt("digits", &location.digits);
    w.opt("second_digits", &location.second_digits);
    w.opt("side", &location.side);
    w.opt("second_side", &location.second_side);
    w.flag("approx_location", location.approx);
    w.opt("contact", &location.contact);
    w.opt("def_locname", &location.define_name);
    let mut element = w.finish("location_hand", &location.unknown);
    if let Some(part) = &location.hand_part {
        element = element.with_child(hand_location_element(part));
    }
    element
}

fn constellation_element(constellation: &HandConstellation) -> Element {
    let mut w = AttributeWriter::new();
    w.opt("contact", &constellation.contact);
    let mut element = w.finish("handconstellation", &constellation.unknown);
    if let Some(pair) = &constellation.pair {
        element = element
            .with_child(hand_location_element(&pair.0))
            .with_child(hand_location_element(&pair.1));
    }
    if let Some(at) = &constellation.at {
        element = element.with_child(bodyarm_element(at));
    }
    element
}
