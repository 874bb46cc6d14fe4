//! Reading postures: `handconfig`, `split_handconfig` and the location elements.

use super::attributes::{Attributes, child_elements};
use super::diagnostic::{IssueKind, Report};
use crate::phonology::hand::{HandConfig, HandConfigStep, ThumbBetween};
use crate::phonology::joints::{BEND_NAMES, BendCode, THUMB_NAMES, ThumbCode};
use crate::phonology::location::{BodyArmLocation, HandConstellation, HandLocation, Location};
use crate::phonology::posture::Posture;
use crate::sigml::tree::Element;

/// Element names that are part of a posture.
pub(super) fn is_posture_element(name: &str) -> bool {
    matches!(name, "handconfig" | "split_handconfig") || is_location_element(name)
}

/// Element names that are a location.
pub(super) fn is_location_element(name: &str) -> bool {
    matches!(
        name,
        "location_bodyarm"
            | "location_hand"
            | "split_location"
            | "handconstellation"
            | "use_locname"
    )
}

/// Adds one posture element to `posture`: a hand step or the location (a second location is
/// reported and the later one wins, as "later attributes override earlier ones").
pub(super) fn read_posture_element(element: &Element, posture: &mut Posture, report: &mut Report) {
    match element.name.as_str() {
        "handconfig" => posture
            .hands
            .push(HandConfigStep::Shared(Box::new(read_handconfig(
                element, report,
            )))),
        "split_handconfig" => {
            if let Some(step) = read_split_handconfig(element, report) {
                posture.hands.push(step);
            }
        }
        _ => {
            if let Some(location) = read_location(element, report)
                && let Some(earlier) = posture.location.replace(location)
            {
                report.warn(
                        IssueKind::UnexpectedElement,
                        element.position,
                        format!(
                            "a posture has at most one location; this <{}> overrides the earlier one (both are kept)",
                            element.name
                        ),
                    );
                posture.overridden_locations.push(earlier);
            }
        }
    }
}

fn read_split_handconfig(element: &Element, report: &mut Report) -> Option<HandConfigStep> {
    report_dropped(element, &[], report);
    let children = child_elements(element, report);
    let mut configs = Vec::with_capacity(2);
    for child in children {
        if child.name == "handconfig" {
            configs.push(read_handconfig(child, report));
        } else {
            unexpected(child, "split_handconfig", report);
        }
    }
    match <[HandConfig; 2]>::try_from(configs) {
        Ok([dominant, nondominant]) => Some(HandConfigStep::Split {
            dominant: Box::new(dominant),
            nondominant: Box::new(nondominant),
        }),
        Err(configs) => {
            report.error(
                IssueKind::Missing,
                element.position,
                format!(
                    "<split_handconfig> needs exactly two <handconfig> (dominant, non-dominant), found {}",
                    configs.len()
                ),
            );
            None
        }
    }
}

/// Reads one `handconfig`.
pub(super) fn read_handconfig(element: &Element, report: &mut Report) -> HandConfig {
    for child in child_elements(element, report) {
        unexpected(child, "handconfig", report);
    }
    let mut a = Attributes::of(element);
    let bend = |text: &str| BendCode::parse(text, BEND_NAMES);
    let thumb = |text: &str| ThumbCode::parse(text, THUMB_NAMES);
    let mut config = HandConfig {
        handshape: a.keyword(report, "handshape"),
        second_handshape: a.keyword(report, "second_handshape"),
        approx_shape: a.flag(report, "approx_shape"),
        splay: a.number(report, "splay"),
        main_bend: a.value(report, "mainbend", bend),
        second_main_bend: a.value(report, "second_mainbend", bend),
        thumb_pos: a.value(report, "thumbpos", thumb),
        second_thumb_pos: a.value(report, "second_thumbpos", thumb),
        cee_opening: a.keyword(report, "ceeopening"),
        second_cee_opening: a.keyword(report, "second_ceeopening"),
        special_fingers: a.digits(report, "specialfingers"),
        exempted_digits: a.digits(report, "exempteddigits"),
        digit_bends: [None; 5],
        contact_pair: a.digits(report, "contactpair"),
        contact_kind: a.keyword(report, "contactkind"),
        second_contact_pair: a.digits(report, "second_contactpair"),
        second_contact_kind: a.keyword(report, "second_contactkind"),
        thumb_between: a.value(report, "thumbbetween", ThumbBetween::parse),
        thumb_enclosed: a.flag(report, "thumbenclosed"),
        thumb_contact: a.keyword(report, "thumbcontact"),
        opposed_finger: a.digits(report, "opposedfinger"),
        successive_fingers: a.keyword(report, "successivefingers"),
        ext_finger_dir: a.direction(report, "extfidir"),
        second_ext_finger_dir: a.direction(report, "second_extfidir"),
        abs_ext_finger_dir: a.flag(report, "abs_extfidir"),
        rel_ext_finger_dir: a.flag(report, "rel_extfidir"),
        approx_ext_finger_dir: a.flag(report, "approx_extfidir"),
        palm_dir: a.direction(report, "palmor"),
        second_palm_dir: a.direction(report, "second_palmor"),
        abs_palm_dir: a.flag(report, "abs_palmor"),
        rel_palm_dir: a.flag(report, "rel_palmor"),
        approx_palm_dir: a.flag(report, "approx_palmor"),
        body_part: a.text("bodypart").map(str::to_string),
        side: a.text("side").map(str::to_string),
        unknown: Default::default(),
    };
    for (index, slot) in config.digit_bends.iter_mut().enumerate() {
        *slot = a.value(report, BEND_ATTRIBUTES[index], bend);
    }
    config.unknown = a.finish(report);
    config
}

/// `bend1` … `bend5`, thumb first.
pub(super) const BEND_ATTRIBUTES: [&str; 5] = ["bend1", "bend2", "bend3", "bend4", "bend5"];

/// Reads a location element (any of [`is_location_element`]).
pub(super) fn read_location(element: &Element, report: &mut Report) -> Option<Location> {
    match element.name.as_str() {
        "location_bodyarm" => Some(Location::BodyArm(read_bodyarm(element, report))),
        "location_hand" => Some(Location::Hand(read_hand_location(element, report))),
        "handconstellation" => Some(Location::Constellation(read_constellation(element, report))),
        "use_locname" => {
            let mut a = Attributes::of(element);
            let name = a.text("use_locname");
            report_dropped(element, &["use_locname"], report);
            match name {
                Some(name) => Some(Location::UseName(name.to_string())),
                None => {
                    report.error(
                        IssueKind::Missing,
                        element.position,
                        "<use_locname> needs a use_locname attribute naming the location".into(),
                    );
                    None
                }
            }
        }
        "split_location" => {
            report_dropped(element, &[], report);
            let locations: Vec<Location> = child_elements(element, report)
                .into_iter()
                .filter_map(|child| {
                    if is_location_element(&child.name) {
                        read_location(child, report)
                    } else {
                        unexpected(child, "split_location", report);
                        None
                    }
                })
                .collect();
            let count = locations.len();
            let mut locations = locations.into_iter();
            match (locations.next(), locations.next()) {
                (Some(dominant), nondominant) if count <= 2 => {
                    if nondominant.is_none() {
                        report.warn(
                            IssueKind::Missing,
                            element.position,
                            "<split_location> gives only the dominant hand's location; the non-dominant hand keeps its own".into(),
                        );
                    }
                    Some(Location::Split(Box::new((dominant, nondominant))))
                }
                _ => {
                    report.error(
                        IssueKind::Missing,
                        element.position,
                        format!(
                            "<split_location> needs two locations (dominant, non-dominant), found {count}"
                        ),
                    );
                    None
                }
            }
        }
        _ => {
            unexpected(element, "a posture", report);
            None
        }
    }
}

fn read_bodyarm(element: &Element, report: &mut Report) -> BodyArmLocation {
    let mut a = Attributes::of(element);
    let mut location = BodyArmLocation {
        site: a.keyword(report, "location"),
        second_site: a.keyword(report, "second_location"),
        side: a.keyword(report, "side"),
        second_side: a.keyword(report, "second_side"),
        approx: a.flag(report, "approx_location"),
        second_approx: a.flag(report, "second_approx_location"),
        behind: a.flag(report, "behind"),
        contact: a.keyword(report, "contact"),
        define_name: a.text("def_locname").map(str::to_string),
        hand_part: None,
        unknown: Default::default(),
    };
    location.unknown = a.finish(report);
    if location.site.is_none() && !location.unknown.iter().any(|(name, _)| name == "location") {
        report.warn(
            IssueKind::Missing,
            element.position,
            "<location_bodyarm> has no location attribute".into(),
        );
    }
    location.hand_part = read_hand_part(element, report);
    location
}

fn read_hand_location(element: &Element, report: &mut Report) -> HandLocation {
    let mut a = Attributes::of(element);
    let mut location = HandLocation {
        site: a.keyword(report, "location"),
        second_site: a.keyword(report, "second_location"),
        digits: a.digits(report, "digits"),
        second_digits: a.digits(report, "second_digits"),
        side: a.keyword(report, "side"),
        second_side: a.keyword(report, "second_side"),
        approx: a.flag(report, "approx_location"),
        contact: a.keyword(report, "contact"),
        define_name: a.text("def_locname").map(str::to_string),
        hand_part: None,
        unknown: Default::default(),
    };
    location.unknown = a.finish(report);
    location.hand_part = read_hand_part(element, report);
    location
}

/// The optional `location_hand` child saying which part of the moving hand is at the site.
fn read_hand_part(element: &Element, report: &mut Report) -> Option<Box<HandLocation>> {
    let mut part = None;
    for child in child_elements(element, report) {
        if child.name == "location_hand" && part.is_none() {
            part = Some(Box::new(read_hand_location(child, report)));
        } else {
            unexpected(child, &element.name, report);
        }
    }
    part
}

fn read_constellation(element: &Element, report: &mut Report) -> HandConstellation {
    let mut a = Attributes::of(element);
    let contact = a.keyword(report, "contact");
    let unknown = a.finish(report);
    let mut hands = Vec::new();
    let mut at = None;
    for child in child_elements(element, report) {
        match child.name.as_str() {
            "location_hand" if at.is_none() && hands.len() < 2 => {
                hands.push(read_hand_location(child, report))
            }
            "location_bodyarm" if at.is_none() => at = Some(read_bodyarm(child, report)),
            _ => unexpected(child, "handconstellation", report),
        }
    }
    let pair = match <[HandLocation; 2]>::try_from(hands) {
        Ok([dominant, nondominant]) => Some(Box::new((dominant, nondominant))),
        Err(hands) if hands.is_empty() => None,
        Err(_) => {
            report.error(
                IssueKind::Missing,
                element.position,
                "<handconstellation> takes either no <location_hand> or two (dominant, non-dominant); found one".into(),
            );
            None
        }
    };
    HandConstellation {
        contact,
        pair,
        at,
        unknown,
    }
}

/// Reports an element that has no meaning inside `parent`.
pub(super) fn unexpected(element: &Element, parent: &str, report: &mut Report) {
    report.error(
        IssueKind::UnexpectedElement,
        element.position,
        format!("<{}> has no meaning inside {parent}; ignored", element.name),
    );
}

/// Grouping elements whose model has no place for extra attributes (`split_handconfig`,
/// `split_location`, `use_locname`): every attribute not in `known` is reported as not kept.
pub(super) fn report_dropped(element: &Element, known: &[&str], report: &mut Report) {
    for attribute in &element.attributes {
        if !known.contains(&attribute.name.as_str()) {
            report.warn(
                IssueKind::UnknownAttribute,
                element.position,
                format!(
                    "<{}> has no attribute '{}'; it is not kept",
                    element.name, attribute.name
                ),
            );
        }
    }
}
