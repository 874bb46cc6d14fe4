//! Lowering locations: body, arm and hand sites with sides, "between", contact and
//! co-reference, split locations and hand constellations.

use super::Remarks;
use super::hand::finger_part;
use crate::notation::ast::{self, ContactPart, Location2, Site, SitePart, Surface};
use crate::notation::values::{self, ArmSite, ContactKind, HandPart};
use crate::phonology::hand::Digits;
use crate::phonology::location::{
    BodyArmLocation, BodySite, Contact, HandConstellation, HandLocation, HandSite, Location, Side,
};

/// A two-handed location (`loc2`).
pub(super) fn lower_location2(location: &Location2, remarks: &mut Remarks) -> Location {
    match location {
        Location2::One(one) => lower_location(one, remarks),
        Location2::Split(pair) => Location::Split(Box::new((
            lower_location(&pair.dominant, remarks),
            Some(lower_location(&pair.nondominant, remarks)),
        ))),
        Location2::Constellation(constellation) => {
            Location::Constellation(lower_constellation(constellation, remarks))
        }
    }
}

/// A one-hand location (`loc1`).
pub(super) fn lower_location(location: &ast::Location, remarks: &mut Remarks) -> Location {
    match location {
        ast::Location::CorefRef(mark) => Location::UseName(mark.digit.value.number().to_string()),
        ast::Location::Neutral { arm_extended, .. } => Location::BodyArm(BodyArmLocation {
            site: Some(BodySite::NeutralSpace),
            contact: arm_extended.map(|_| Contact::ArmExtended),
            ..BodyArmLocation::default()
        }),
        ast::Location::Body(body) => Location::BodyArm(body_location(body, remarks)),
        ast::Location::Hand(hand) => Location::Hand(hand_location(hand, remarks)),
    }
}

fn body_location(body: &ast::BodyLocation, remarks: &mut Remarks) -> BodyArmLocation {
    let first = site(&body.site, remarks);
    let mut location = BodyArmLocation {
        site: Some(first.site),
        side: first.side,
        approx: first.approx,
        behind: body.behind.is_some(),
        ..BodyArmLocation::default()
    };
    if let Some(between) = &body.between {
        let second = site(&between.second, remarks);
        location.second_site = Some(second.site);
        location.second_side = second.side;
        location.second_approx = second.approx;
    }
    if let Some(contact) = &body.contact {
        let (kind, part) = contact_of(contact, remarks);
        location.contact = Some(kind);
        location.hand_part = part.map(Box::new);
    }
    location
}

/// What one body or arm site says.
struct SiteParts {
    site: BodySite,
    side: Option<Side>,
    approx: bool,
}

fn site(site: &Site, remarks: &mut Remarks) -> SiteParts {
    match site {
        Site::Body(level) => {
            let body = body_site(level.site.value, level.part.map(|p| p.value));
            SiteParts {
                site: body,
                side: lr_side(level.side_before, level.side_after, level.span, remarks),
                approx: level.etc.is_some(),
            }
        }
        Site::Arm(level) => {
            let lr = lr_side(level.side_before, level.side_after, level.span, remarks);
            SiteParts {
                site: arm_body_site(level.site.value),
                side: surface_or_side(lr, level.surface, level.span, remarks),
                approx: level.etc.is_some(),
            }
        }
    }
}

/// Side symbols take their meaning from where they are written: before the site = the
/// signer's left of it, after = the right (`hamlrbeside` → `*_beside`, `hamlrat` → `*_at`).
fn lr_side(
    before: Option<ast::Leaf<values::Side>>,
    after: Option<ast::Leaf<values::Side>>,
    span: crate::notation::Span,
    remarks: &mut Remarks,
) -> Option<Side> {
    let left = before.map(|side| match side.value {
        values::Side::Beside => Side::LeftBeside,
        values::Side::At => Side::LeftAt,
    });
    let right = after.map(|side| match side.value {
        values::Side::Beside => Side::RightBeside,
        values::Side::At => Side::RightAt,
    });
    if left.is_some() && right.is_some() {
        remarks.cannot(
            span,
            "a site takes one side in gestural SiGML; the side written before it is used",
        );
    }
    left.or(right)
}

/// `hampalm`/`hamhandback` after an arm or hand site select its palmar/dorsal side; the
/// gestural `side` attribute holds one side, so a left/right side wins over it.
fn surface_or_side(
    lr: Option<Side>,
    surface: Option<ast::Leaf<Surface>>,
    span: crate::notation::Span,
    remarks: &mut Remarks,
) -> Option<Side> {
    let face = surface.map(|surface| match surface.value {
        Surface::Palmar => Side::Palmar,
        Surface::Dorsal => Side::Dorsal,
    });
    if lr.is_some() && face.is_some() {
        remarks.cannot(
            span,
            "gestural SiGML gives a site one side: the palmar/dorsal side is dropped for the left/right one",
        );
    }
    lr.or(face)
}

/// Head/trunk site symbol (with upper/lower part for eyes, lips, teeth) → `location` value.
fn body_site(site: values::BodySite, part: Option<SitePart>) -> BodySite {
    use values::BodySite as N;
    match (site, part) {
        (N::Eyes, Some(SitePart::Upper)) => BodySite::UpperEyelid,
        (N::Eyes, Some(SitePart::Lower)) => BodySite::LowerEyelid,
        (N::Lips, Some(SitePart::Upper)) => BodySite::UpperLip,
        (N::Lips, Some(SitePart::Lower)) => BodySite::LowerLip,
        (N::Teeth, Some(SitePart::Upper)) => BodySite::UpperTeeth,
        (N::Teeth, Some(SitePart::Lower)) => BodySite::LowerTeeth,
        (N::Head, _) => BodySite::Head,
        (N::HeadTop, _) => BodySite::HeadTop,
        (N::Forehead, _) => BodySite::Forehead,
        (N::Eyebrows, _) => BodySite::Eyebrows,
        (N::Eyes, None) => BodySite::Eyes,
        (N::Nose, _) => BodySite::Nose,
        (N::Nostrils, _) => BodySite::Nostrils,
        (N::Ear, _) => BodySite::Ear,
        (N::Earlobe, _) => BodySite::Earlobe,
        (N::Cheek, _) => BodySite::Cheek,
        (N::Lips, None) => BodySite::Lips,
        (N::Tongue, _) => BodySite::Tongue,
        (N::Teeth, None) => BodySite::Teeth,
        (N::Chin, _) => BodySite::Chin,
        (N::UnderChin, _) => BodySite::UnderChin,
        (N::Neck, _) => BodySite::Neck,
        (N::ShoulderTop, _) => BodySite::ShoulderTop,
        (N::Shoulders, _) => BodySite::Shoulders,
        (N::Chest, _) => BodySite::Chest,
        (N::Stomach, _) => BodySite::Stomach,
        (N::BelowStomach, _) => BodySite::BelowStomach,
    }
}

fn arm_body_site(site: ArmSite) -> BodySite {
    match site {
        ArmSite::UpperArm => BodySite::UpperArm,
        ArmSite::Elbow => BodySite::Elbow,
        ArmSite::ElbowInside => BodySite::ElbowInside,
        ArmSite::LowerArm => BodySite::LowerArm,
    }
}

fn arm_hand_site(site: ArmSite) -> HandSite {
    match site {
        ArmSite::UpperArm => HandSite::UpperArm,
        ArmSite::Elbow => HandSite::Elbow,
        ArmSite::ElbowInside => HandSite::ElbowInside,
        ArmSite::LowerArm => HandSite::LowerArm,
    }
}

fn hand_part_site(part: HandPart) -> HandSite {
    match part {
        HandPart::WristBack => HandSite::WristBack,
        HandPart::WristPulse => HandSite::WristPulse,
        HandPart::ThumbBall => HandSite::ThumbBall,
        HandPart::Palm => HandSite::Palm,
        HandPart::HandBack => HandSite::HandBack,
        HandPart::ThumbSide => HandSite::ThumbSide,
        HandPart::PinkySide => HandSite::PinkySide,
    }
}

fn contact_kind(kind: ContactKind) -> Contact {
    match kind {
        ContactKind::Close => Contact::Close,
        ContactKind::Touch => Contact::Touch,
        ContactKind::Interlock => Contact::Interlock,
        ContactKind::Cross => Contact::Cross,
        ContactKind::ArmExtended => Contact::ArmExtended,
    }
}

/// A contact: its kind, and for `[ kind part ]` the part of the moving hand (a nested
/// `location_hand`).
fn contact_of(contact: &ast::Contact, remarks: &mut Remarks) -> (Contact, Option<HandLocation>) {
    match contact {
        ast::Contact::Simple(kind) => (contact_kind(kind.value), None),
        ast::Contact::Of(of) => {
            let mut part = contact_part(&of.part, remarks);
            if let Some(between) = &of.between {
                let second = contact_part(&between.second, remarks);
                part.second_site = second.site;
                part.second_digits = second.digits;
                part.second_side = second.side;
            }
            (contact_kind(of.kind.value), Some(part))
        }
    }
}

fn contact_part(part: &ContactPart, remarks: &mut Remarks) -> HandLocation {
    match part {
        ContactPart::Hand(level) => hand_level(level, remarks),
        ContactPart::Arm(level) => {
            let lr = lr_side(level.side_before, level.side_after, level.span, remarks);
            HandLocation {
                site: Some(arm_hand_site(level.site.value)),
                side: surface_or_side(lr, level.surface, level.span, remarks),
                approx: level.etc.is_some(),
                ..HandLocation::default()
            }
        }
    }
}

/// A site on a hand: hand part, finger part of digits, or digits with an optional part.
fn hand_level(level: &ast::HandLevel, remarks: &mut Remarks) -> HandLocation {
    let (site, digits) = match &level.site {
        ast::HandSite::Part(part) => (Some(hand_part_site(part.value)), None),
        ast::HandSite::FingerPart { part, digits, .. } => {
            (Some(finger_part(part.value).into()), digit_list(digits))
        }
        ast::HandSite::Digits { digits, part, .. } => (
            part.map(|part| finger_part(part.value).into()),
            digit_list(digits),
        ),
    };
    let lr = lr_side(level.side_before, level.side_after, level.span, remarks);
    HandLocation {
        site,
        digits,
        side: surface_or_side(lr, level.surface, level.span, remarks),
        ..HandLocation::default()
    }
}

fn digit_list(digits: &[ast::Leaf<values::Digit>]) -> Option<Digits> {
    (!digits.is_empty()).then(|| Digits(digits.iter().map(|d| d.value.number()).collect()))
}

fn hand_location(hand: &ast::HandLocation, remarks: &mut Remarks) -> HandLocation {
    let mut location = hand_level(&hand.site, remarks);
    if let Some(between) = &hand.between {
        let second = hand_level(&between.second, remarks);
        location.second_site = second.site;
        location.second_digits = second.digits;
        location.second_side = second.side;
    }
    if let Some(contact) = &hand.contact {
        let (kind, part) = contact_of(contact, remarks);
        location.contact = Some(kind);
        location.hand_part = part.map(Box::new);
    }
    location
}

fn lower_constellation(
    constellation: &ast::Constellation,
    remarks: &mut Remarks,
) -> HandConstellation {
    let (contact, part) = contact_of(&constellation.contact, remarks);
    if part.is_some() {
        remarks.cannot(
            constellation.span,
            "a hand constellation's contact takes no hand part in gestural SiGML; the part is dropped",
        );
    }
    let pair = constellation.sites.as_ref().map(|sites| {
        Box::new((
            hand_location(&sites.dominant, remarks),
            hand_location(&sites.nondominant, remarks),
        ))
    });
    let at = constellation.place.as_ref().and_then(|place| {
        match lower_location(place, remarks) {
            Location::BodyArm(body) => Some(body),
            _ => {
                remarks.cannot(
                    place.span(),
                    "a hand constellation is placed at a body location or in neutral space; this place is dropped",
                );
                None
            }
        }
    });
    HandConstellation {
        contact: Some(contact),
        pair,
        at,
        unknown: Default::default(),
    }
}
