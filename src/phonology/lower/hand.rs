//! Lowering hands: handshapes (base form, thumb, bending, finger specification) and
//! orientations into `handconfig` steps.

use super::Remarks;
use super::location::{lower_location, lower_location2};
use crate::notation::ast::{
    self, BaseShape, ExtendedFinger, Hands, Palm, PerHand, PerHandOrientation, ShapeForm,
    ThumbSpecial,
};
use crate::notation::values::{Bending, HandshapeForm, ThumbPosition};
use crate::phonology::direction::Direction;
use crate::phonology::hand::{
    CeeOpening, Digits, FingerPart, HandConfig, HandConfigStep, Handshape, ThumbBetween,
};
use crate::phonology::joints::{
    BENT, BendCode, DOUBLE_BENT, DOUBLE_HOOKED, HOOKED, ROUND, THUMB_ACROSS, THUMB_OPPOSED,
    THUMB_OUT, ThumbCode,
};
use crate::phonology::location::{BodyArmLocation, BodySite, Location};
use crate::phonology::posture::Posture;

/// The initial posture of a sign.
pub(super) fn initial_posture(posture: &ast::Posture, remarks: &mut Remarks) -> Posture {
    match posture {
        ast::Posture::Hands { hands, location } => Posture {
            hands: hand_steps(hands, remarks),
            location: location.as_deref().map(|l| lower_location2(l, remarks)),
            overridden_locations: Vec::new(),
        },
        ast::Posture::HandWithLocations(split) => {
            let dominant = split
                .dominant
                .as_ref()
                .map(|l| lower_location(l, remarks))
                .unwrap_or_else(neutral_space);
            let nondominant = split
                .nondominant
                .as_ref()
                .map(|l| lower_location(l, remarks));
            Posture {
                hands: single_hand_steps(&split.hand, remarks),
                location: Some(Location::Split(Box::new((dominant, nondominant)))),
                overridden_locations: Vec::new(),
            }
        }
    }
}

/// HamNoSys's default location when none is written: neutral space in front of the signer.
fn neutral_space() -> Location {
    Location::BodyArm(BodyArmLocation {
        site: Some(BodySite::NeutralSpace),
        ..BodyArmLocation::default()
    })
}

fn hand_steps(hands: &Hands, remarks: &mut Remarks) -> Vec<HandConfigStep> {
    match hands {
        Hands::One(config) => {
            let mut steps = vec![per_hand(&config.shape, |s| shape_config(s, remarks))];
            match &config.orientation {
                None => {}
                Some(PerHandOrientation::Parts(parts)) => match (&parts.extended, &parts.palm) {
                    (PerHand::Both(extended), PerHand::Both(palm)) => {
                        steps.push(shared(extended_config(extended)));
                        steps.push(shared(palm_config(palm)));
                    }
                    (extended, palm) => {
                        let (ext_dom, ext_non) = both_sides(extended, extended_config);
                        let (palm_dom, palm_non) = both_sides(palm, palm_config);
                        steps.push(split(
                            merged(ext_dom, &palm_dom),
                            merged(ext_non, &palm_non),
                        ));
                    }
                },
                Some(PerHandOrientation::Split(orientations)) => steps.push(split(
                    orientation_config(&orientations.dominant),
                    orientation_config(&orientations.nondominant),
                )),
            }
            steps
        }
        Hands::Split(pair) => {
            let mut steps = vec![split(
                shape_config(&pair.dominant.shape, remarks),
                shape_config(&pair.nondominant.shape, remarks),
            )];
            match (&pair.dominant.orientation, &pair.nondominant.orientation) {
                (None, None) => {}
                (dominant, nondominant) => steps.push(split(
                    dominant
                        .as_ref()
                        .map(orientation_config)
                        .unwrap_or_default(),
                    nondominant
                        .as_ref()
                        .map(orientation_config)
                        .unwrap_or_default(),
                )),
            }
            steps
        }
    }
}

/// A one-hand configuration: shape, extended-finger direction, palm, one step each.
pub(super) fn single_hand_steps(hand: &ast::Hand, remarks: &mut Remarks) -> Vec<HandConfigStep> {
    let mut steps = vec![shared(shape_config(&hand.shape, remarks))];
    if let Some(orientation) = &hand.orientation {
        steps.push(shared(extended_config(&orientation.extended)));
        steps.push(shared(palm_config(&orientation.palm)));
    }
    steps
}

fn shared(config: HandConfig) -> HandConfigStep {
    HandConfigStep::Shared(Box::new(config))
}

fn split(dominant: HandConfig, nondominant: HandConfig) -> HandConfigStep {
    HandConfigStep::Split {
        dominant: Box::new(dominant),
        nondominant: Box::new(nondominant),
    }
}

fn per_hand<T>(value: &PerHand<T>, mut lower: impl FnMut(&T) -> HandConfig) -> HandConfigStep {
    match value {
        PerHand::Both(one) => shared(lower(one)),
        PerHand::Split(pair) => {
            let dominant = lower(&pair.dominant);
            split(dominant, lower(&pair.nondominant))
        }
    }
}

fn both_sides<T>(value: &PerHand<T>, lower: fn(&T) -> HandConfig) -> (HandConfig, HandConfig) {
    match value {
        PerHand::Both(one) => (lower(one), lower(one)),
        PerHand::Split(pair) => (lower(&pair.dominant), lower(&pair.nondominant)),
    }
}

fn merged(mut first: HandConfig, second: &HandConfig) -> HandConfig {
    first.overlay(second);
    first
}

/// Extended-finger direction and palm in one `handconfig` (split and target postures).
pub(super) fn orientation_config(orientation: &ast::Orientation) -> HandConfig {
    merged(
        extended_config(&orientation.extended),
        &palm_config(&orientation.palm),
    )
}

/// `extfidir`, `second_extfidir` (between), `rel_extfidir` (`hamorirelative`).
pub(super) fn extended_config(extended: &ExtendedFinger) -> HandConfig {
    HandConfig {
        ext_finger_dir: Some(direction(extended.direction.direction())),
        second_ext_finger_dir: extended
            .between
            .as_ref()
            .map(|between| direction(between.second.direction())),
        rel_ext_finger_dir: extended.relative.is_some(),
        ..HandConfig::default()
    }
}

/// `palmor`, `second_palmor` (between), `approx_palmor` (`hametc`), `rel_palmor`.
pub(super) fn palm_config(palm: &Palm) -> HandConfig {
    HandConfig {
        palm_dir: Some(direction(palm.direction.value)),
        second_palm_dir: palm
            .between
            .as_ref()
            .map(|between| direction(between.second.value)),
        approx_palm_dir: palm.etc.is_some(),
        rel_palm_dir: palm.relative.is_some(),
        ..HandConfig::default()
    }
}

/// The notation's direction as the model's (the components are shared types).
pub(super) fn direction(value: crate::notation::values::Direction) -> Direction {
    Direction::new(value.vertical, value.sagittal, value.lateral)
}

/// A handshape: base form and modifiers, the "between" second form, and the finger
/// specification.
pub(super) fn shape_config(shape: &ast::Handshape, remarks: &mut Remarks) -> HandConfig {
    let mut config = HandConfig::default();
    let first = base_parts(&shape.base);
    config.handshape = Some(first.handshape);
    config.approx_shape = shape.base.etc.is_some();
    config.thumb_pos = first.thumb;
    config.cee_opening = first.cee_opening;
    config.main_bend = first.bend;
    if let Some(between) = &shape.between {
        let second = base_parts(&between.second);
        config.second_handshape = Some(second.handshape);
        config.second_thumb_pos = second.thumb;
        config.second_cee_opening = second.cee_opening;
        config.second_main_bend = second.bend;
        if between.second.etc.is_some() {
            config.approx_shape = true;
        }
    }
    finger_spec(&shape.fingers, &mut config, remarks);
    config
}

/// What one base form says.
struct BaseParts {
    handshape: Handshape,
    thumb: Option<ThumbCode>,
    cee_opening: Option<CeeOpening>,
    bend: Option<BendCode>,
}

fn base_parts(base: &BaseShape) -> BaseParts {
    let handshape = match base.form.value {
        ShapeForm::Form(form) => handshape(form),
        ShapeForm::Nondominant => Handshape::Nondominant,
    };
    let mut parts = BaseParts {
        handshape,
        thumb: None,
        cee_opening: None,
        bend: base.bending.map(|bending| bend_code(bending.value)),
    };
    if let Some(thumb) = base.thumb {
        // §3.5: on C shapes, thumb-across means a tight C and thumb-open a slack one.
        match (handshape.is_cee(), thumb.value) {
            (true, ThumbPosition::Across) => parts.cee_opening = Some(CeeOpening::Tight),
            (true, ThumbPosition::Open) => parts.cee_opening = Some(CeeOpening::Slack),
            (_, position) => parts.thumb = Some(thumb_code(position)),
        }
    }
    parts
}

/// Handshape symbol → `handshape` value (flathand → flat, ceeopen → cee12open).
pub(super) fn handshape(form: HandshapeForm) -> Handshape {
    match form {
        HandshapeForm::Fist => Handshape::Fist,
        HandshapeForm::Flat => Handshape::Flat,
        HandshapeForm::Finger2 => Handshape::Finger2,
        HandshapeForm::Finger23 => Handshape::Finger23,
        HandshapeForm::Finger23Spread => Handshape::Finger23Spread,
        HandshapeForm::Finger2345 => Handshape::Finger2345,
        HandshapeForm::Pinch12 => Handshape::Pinch12,
        HandshapeForm::PinchAll => Handshape::PinchAll,
        HandshapeForm::Pinch12Open => Handshape::Pinch12Open,
        HandshapeForm::Cee12 => Handshape::Cee12,
        HandshapeForm::CeeAll => Handshape::CeeAll,
        HandshapeForm::CeeOpen => Handshape::Cee12Open,
    }
}

/// Thumb modifier → `thumbpos` (out, across, and thumb-open → opposed).
pub(super) fn thumb_code(position: ThumbPosition) -> ThumbCode {
    match position {
        ThumbPosition::Out => THUMB_OUT,
        ThumbPosition::Across => THUMB_ACROSS,
        ThumbPosition::Open => THUMB_OPPOSED,
    }
}

/// Bending modifier → joint code, by the names of §1.2 (straight → bent = 400, bend → round,
/// hook → hooked, doublebent → dblbent, doublehooked → dblhooked).
pub(super) fn bend_code(bending: Bending) -> BendCode {
    match bending {
        Bending::Straight => BENT,
        Bending::Bend => ROUND,
        Bending::Hook => HOOKED,
        Bending::DoubleBent => DOUBLE_BENT,
        Bending::DoubleHooked => DOUBLE_HOOKED,
    }
}

/// Finger part symbol → the model's finger part.
pub(super) fn finger_part(part: crate::notation::values::FingerPart) -> FingerPart {
    use crate::notation::values::FingerPart as N;
    match part {
        N::Tip => FingerPart::Tip,
        N::Nail => FingerPart::Nail,
        N::Pad => FingerPart::Pad,
        N::MidJoint => FingerPart::MidJoint,
        N::Base => FingerPart::Base,
        N::Side => FingerPart::Side,
    }
}

/// The finger specification: selected fingers → `specialfingers` (and `opposedfinger` for a
/// finger marked with `hamlargemod`), per-digit bending → `bend1`…`bend5`, digit contacts →
/// `contactpair`/`contactkind` (two at most), thumb specials → `thumbbetween`,
/// `thumbenclosed`, `thumbcontact`.
fn finger_spec(spec: &ast::FingerSpec, config: &mut HandConfig, remarks: &mut Remarks) {
    if !spec.selected.is_empty() {
        config.special_fingers = Some(Digits(
            spec.selected
                .iter()
                .map(|selected| selected.finger.value.number())
                .collect(),
        ));
        let opposed: Vec<u8> = spec
            .selected
            .iter()
            .filter(|selected| selected.opposed.is_some())
            .map(|selected| selected.finger.value.number())
            .collect();
        if !opposed.is_empty() {
            config.opposed_finger = Some(Digits(opposed));
        }
    }
    for bending in &spec.bendings {
        let slot = usize::from(bending.digit.value.number() - 1);
        if config.digit_bends[slot].is_some() {
            remarks.cannot(
                bending.span,
                "this digit's bending is already given; the later one is used",
            );
        }
        config.digit_bends[slot] = Some(bend_code(bending.bending.value));
    }
    for (index, contact) in spec.contacts.iter().enumerate() {
        let pair = Digits(vec![
            contact.first.value.number(),
            contact.second.value.number(),
        ]);
        let kind = finger_part(contact.part.value);
        match index {
            0 => {
                config.contact_pair = Some(pair);
                config.contact_kind = Some(kind);
            }
            1 => {
                config.second_contact_pair = Some(pair);
                config.second_contact_kind = Some(kind);
            }
            _ => remarks.cannot(
                contact.span,
                "gestural SiGML holds at most two digit contacts per handshape; this one is dropped",
            ),
        }
    }
    match &spec.thumb {
        None => {}
        Some(ThumbSpecial::BetweenFingers { first, second, .. }) => {
            config.thumb_between = Some(ThumbBetween::Fingers(Digits(vec![
                first.value.number(),
                second.value.number(),
            ])))
        }
        Some(ThumbSpecial::Between(_)) => config.thumb_between = Some(ThumbBetween::Unspecified),
        Some(ThumbSpecial::Enclosed(_)) => config.thumb_enclosed = true,
        Some(ThumbSpecial::Contact(part)) => config.thumb_contact = Some(finger_part(part.value)),
    }
}
