//! Rules for locations: `loc1`, `loc2`, body/arm/hand levels, contact, co-reference and
//! constellations.

use super::classes::*;
use super::cursor::{Cursor, Expected, NoMatch, Rule};
use super::hand::{BETWEEN, ETC, PARBEGIN, PAREND, PLUS, split};
use crate::notation::ast::*;
use crate::notation::tokens::Class;
use crate::notation::values::{Bending, ContactKind};

pub(super) const LOCATION: Expected = Expected::named("a location");
const SITE: Expected = Expected::named("a body site");
const ARM_SITE: Expected = Expected::named("an arm site");
const HAND_SITE: Expected = Expected::named("a site on the hand");
const SIDE: Expected = Expected::named("a side (`hamlrbeside`, `hamlrat`)");
const SURFACE: Expected = Expected::named("`hampalm` or `hamhandback` (palmar/dorsal side)");
const PART: Expected = Expected::named("an upper/lower part (`hamdoublebent`, `hamdoublehooked`)");
const BEHIND: Expected = Expected::named("`hambehind`");
const CONTACT: Expected = Expected::named("a contact (`hamclose`, `hamtouch`, …)");
const DIGIT: Expected = Expected::named("a digit");
const FINGER_PART: Expected = Expected::named("a finger part");
const ARM_EXTENDED: Expected = Expected::named("`hamarmextended`");
const COREF_REF: Expected = Expected::named("`hamcorefref`");
const SEQBEGIN: Expected = Expected::named("`hamseqbegin`");
const SEQEND: Expected = Expected::with_rule(
    "`hamseqend`",
    "the bracket opened by `hamseqbegin` is not closed",
);
const CONTACT_KIND: Expected = Expected::with_rule(
    "a contact kind",
    "a contact bracket `[ … ]` starts with `hamclose`, `hamtouch`, `haminterlock` or `hamcross`",
);

fn contact_kind(allowed: &'static [ContactKind]) -> impl Fn(Class) -> Option<ContactKind> {
    move |c| match c {
        Class::Contact(k) if allowed.contains(&k) => Some(k),
        _ => None,
    }
}

/// Contacts after a body or arm site (`contactbody`).
const BODY_CONTACTS: &[ContactKind] = &[
    ContactKind::Close,
    ContactKind::Touch,
    ContactKind::ArmExtended,
];
/// Contacts between hands (`contacthand`, and inside `[ … ]`).
const HAND_CONTACTS: &[ContactKind] = &[
    ContactKind::Close,
    ContactKind::Touch,
    ContactKind::Interlock,
    ContactKind::Cross,
];

/// `DIGIT mark`: a co-reference tag or reference.
pub(super) fn coref(p: &mut Cursor, mark: Class, what: Expected) -> Rule<CorefMark> {
    p.attempt(|p| {
        let start = p.pos;
        let digit = p.need(DIGIT, digit)?;
        let marker = p.need_class(what, mark)?;
        Ok(CorefMark {
            span: p.span_from(start),
            digit,
            marker,
        })
    })
}

/// True when the next symbols can only start a body or arm location (not a hand one).
fn starts_body_or_arm(p: &Cursor) -> bool {
    let first = match p.peek() {
        Some(Class::Side(_)) => p.peek_at(1),
        other => other,
    };
    matches!(
        first,
        Some(Class::BodySite(_) | Class::ArmSite(_) | Class::NeutralSpace)
    )
}

/// `loc1 = DIGIT COREFREF | handloc | bodyarmloc`.
pub(super) fn location(p: &mut Cursor) -> Rule<Location> {
    if p.peek().and_then(digit).is_some() && p.peek_at(1) == Some(Class::CorefRef) {
        return coref(p, Class::CorefRef, COREF_REF).map(Location::CorefRef);
    }
    if starts_body_or_arm(p) {
        return body_arm_location(p);
    }
    match hand_location(p) {
        Ok(location) => Ok(Location::Hand(location)),
        Err(NoMatch) => p.fail(LOCATION),
    }
}

/// `bodyarmloc`.
fn body_arm_location(p: &mut Cursor) -> Rule<Location> {
    let start = p.pos;
    if let Some(neutral) = p.take_class(LOCATION, Class::NeutralSpace) {
        let arm_extended = p.take_class(ARM_EXTENDED, Class::Contact(ContactKind::ArmExtended));
        return Ok(Location::Neutral {
            span: p.span_from(start),
            neutral,
            arm_extended,
        });
    }
    body_location(p, true).map(Location::Body)
}

/// `bodylevel|armlevel [ BETWEEN same ] [ BEHIND ] [ contactbody ]`; arm sites only when
/// `arm` (the place of a constellation is a body level).
fn body_location(p: &mut Cursor, arm: bool) -> Rule<BodyLocation> {
    let start = p.pos;
    let site = site(p, arm)?;
    let between = p.optional(|p| {
        let marker = p.need_class(BETWEEN, Class::Between)?;
        let second = match site {
            Site::Body(_) => Site::Body(body_level(p)?),
            Site::Arm(_) => Site::Arm(arm_level(p)?),
        };
        Ok(Between { marker, second })
    });
    let behind = p.take_class(BEHIND, Class::Behind);
    let contact = contact(p, BODY_CONTACTS);
    Ok(BodyLocation {
        span: p.span_from(start),
        site,
        between,
        behind,
        contact,
    })
}

/// A body level or (if `arm`) an arm level.
fn site(p: &mut Cursor, arm: bool) -> Rule<Site> {
    let first = match p.peek() {
        Some(Class::Side(_)) => p.peek_at(1),
        other => other,
    };
    match first {
        Some(Class::ArmSite(_)) if arm => arm_level(p).map(Site::Arm),
        _ => body_level(p).map(Site::Body),
    }
}

/// `bodylevel = SITE [part] [ETC] [SIDE] | SIDE SITE [part] [ETC]`.
pub(super) fn body_level(p: &mut Cursor) -> Rule<BodyLevel> {
    let start = p.pos;
    let side_before = p.take(SIDE, side);
    let site = p.need(SITE, |c| match c {
        Class::BodySite(s) => Some(s),
        _ => None,
    })?;
    let part = if site.value.has_upper_lower_part() {
        p.take(PART, |c| match c {
            Class::Bend(Bending::DoubleBent) => Some(SitePart::Upper),
            Class::Bend(Bending::DoubleHooked) => Some(SitePart::Lower),
            _ => None,
        })
    } else {
        None
    };
    let etc = p.take_class(ETC, Class::Etc);
    let side_after = match side_before {
        None => p.take(SIDE, side),
        Some(_) => None,
    };
    Ok(BodyLevel {
        span: p.span_from(start),
        side_before,
        site,
        part,
        etc,
        side_after,
    })
}

/// `armlevel = [SIDE] ARMSITE [ETC] [HANDBACK|PALM] [SIDE]`, the side on one end only.
pub(super) fn arm_level(p: &mut Cursor) -> Rule<ArmLevel> {
    p.attempt(|p| {
        let start = p.pos;
        let side_before = p.take(SIDE, side);
        let site = p.need(ARM_SITE, |c| match c {
            Class::ArmSite(s) => Some(s),
            _ => None,
        })?;
        let etc = p.take_class(ETC, Class::Etc);
        let surface = p.take(SURFACE, surface);
        let side_after = match side_before {
            None => p.take(SIDE, side),
            Some(_) => None,
        };
        Ok(ArmLevel {
            span: p.span_from(start),
            side_before,
            site,
            etc,
            surface,
            side_after,
        })
    })
}

/// `handlevel = [SIDE] handsite [HANDBACK|PALM] [SIDE]`.
pub(super) fn hand_level(p: &mut Cursor) -> Rule<HandLevel> {
    p.attempt(|p| {
        let start = p.pos;
        let side_before = p.take(SIDE, side);
        let site = hand_site(p)?;
        let surface = p.take(SURFACE, surface);
        let side_after = match side_before {
            None => p.take(SIDE, side),
            Some(_) => None,
        };
        Ok(HandLevel {
            span: p.span_from(start),
            side_before,
            site,
            surface,
            side_after,
        })
    })
}

/// `handsite = HPART | FPART { DIGIT } | DIGIT { DIGIT } [ FPART ]`.
fn hand_site(p: &mut Cursor) -> Rule<HandSite> {
    let start = p.pos;
    if let Some(part) = p.take(HAND_SITE, |c| match c {
        Class::HandPart(h) => Some(h),
        _ => None,
    }) {
        return Ok(HandSite::Part(part));
    }
    if let Some(part) = p.take(FINGER_PART, finger_part) {
        let mut digits = Vec::new();
        while let Some(d) = p.take(DIGIT, digit) {
            digits.push(d);
        }
        return Ok(HandSite::FingerPart {
            span: p.span_from(start),
            part,
            digits,
        });
    }
    let first = p.need(DIGIT, digit)?;
    let mut digits = vec![first];
    // A digit followed by `hamcoreftag`/`hamcorefref` belongs to the co-reference mark.
    while p.peek_at(1) != Some(Class::CorefTag) && p.peek_at(1) != Some(Class::CorefRef) {
        match p.take(DIGIT, digit) {
            Some(d) => digits.push(d),
            None => break,
        }
    }
    let part = p.take(FINGER_PART, finger_part);
    Ok(HandSite::Digits {
        span: p.span_from(start),
        digits,
        part,
    })
}

/// `handloc = handlevel [ BETWEEN handlevel ] [ contacthand ]`.
pub(super) fn hand_location(p: &mut Cursor) -> Rule<HandLocation> {
    let start = p.pos;
    let site = hand_level(p)?;
    let between = p.between(|p| hand_level(p));
    let contact = contact(p, HAND_CONTACTS);
    Ok(HandLocation {
        span: p.span_from(start),
        site,
        between,
        contact,
    })
}

/// `contactbody` / `contacthand`: one of `allowed`, or a contact bracket.
fn contact(p: &mut Cursor, allowed: &'static [ContactKind]) -> Option<Contact> {
    if let Some(kind) = p.take(CONTACT, contact_kind(allowed)) {
        return Some(Contact::Simple(kind));
    }
    p.optional(contact_of).map(|c| Contact::Of(Box::new(c)))
}

/// `contactof = [ CONTACT ( handlevel [BETWEEN handlevel] | armlevel [BETWEEN armlevel] ) ]`.
fn contact_of(p: &mut Cursor) -> Rule<ContactOf> {
    let start = p.pos;
    p.need_class(SEQBEGIN, Class::SeqBegin)?;
    let kind = p.need(CONTACT_KIND, contact_kind(HAND_CONTACTS))?;
    let part = contact_part(p)?;
    let between = p.optional(|p| {
        let marker = p.need_class(BETWEEN, Class::Between)?;
        let second = match part {
            ContactPart::Hand(_) => ContactPart::Hand(hand_level(p)?),
            ContactPart::Arm(_) => ContactPart::Arm(arm_level(p)?),
        };
        Ok(Between { marker, second })
    });
    p.need_class(SEQEND, Class::SeqEnd)?;
    Ok(ContactOf {
        span: p.span_from(start),
        kind,
        part,
        between,
    })
}

fn contact_part(p: &mut Cursor) -> Rule<ContactPart> {
    match arm_level(p) {
        Ok(arm) => Ok(ContactPart::Arm(arm)),
        Err(NoMatch) => hand_level(p).map(ContactPart::Hand),
    }
}

/// `loc2 = loc1 | loc2only`.
pub(super) fn location2(p: &mut Cursor) -> Rule<Location2> {
    if let Some(c) = p.optional(constellation_with_place) {
        return Ok(Location2::Constellation(Box::new(c)));
    }
    if p.peek() == Some(Class::ParBegin)
        && let Ok(s) = split(p, location)
    {
        return Ok(Location2::Split(Box::new(s)));
    }
    location(p).map(|l| Location2::One(Box::new(l)))
}

/// `constellation ( NEUTRALSPACE [ARMEXTENDED] | [ bodylevel … ] )`.
fn constellation_with_place(p: &mut Cursor) -> Rule<Constellation> {
    let start = p.pos;
    let mut c = constellation(p)?;
    c.place = if p.peek() == Some(Class::NeutralSpace) {
        Some(body_arm_location(p)?)
    } else {
        p.optional(|p| body_location(p, false).map(Location::Body))
    };
    c.span = p.span_from(start);
    Ok(c)
}

/// `constellation = [ ( handloc + handloc ) ] contacthand`: the hands relative to each other.
pub(super) fn constellation(p: &mut Cursor) -> Rule<Constellation> {
    p.attempt(|p| {
        let start = p.pos;
        let sites = if p.peek() == Some(Class::ParBegin) {
            Some(split_hand_locations(p)?)
        } else {
            None
        };
        let contact = contact(p, HAND_CONTACTS).ok_or(NoMatch)?;
        Ok(Constellation {
            span: p.span_from(start),
            sites,
            contact,
            place: None,
        })
    })
}

fn split_hand_locations(p: &mut Cursor) -> Rule<Split<HandLocation>> {
    let start = p.pos;
    p.need_class(PARBEGIN, Class::ParBegin)?;
    let dominant = hand_location(p)?;
    let plus = p.need_class(PLUS, Class::Plus)?;
    let nondominant = hand_location(p)?;
    p.need_class(PAREND, Class::ParEnd)?;
    Ok(Split {
        span: p.span_from(start),
        dominant,
        plus,
        nondominant,
    })
}

/// True when the next symbol can start a location.
pub(super) fn starts_location(class: Option<Class>) -> bool {
    matches!(
        class,
        Some(
            Class::BodySite(_)
                | Class::ArmSite(_)
                | Class::NeutralSpace
                | Class::Side(_)
                | Class::HandPart(_)
                | Class::Digit(_)
                | Class::FingerPart(_)
                | Class::Contact(_)
        )
    )
}

/// The `[` of a brushing or contact bracket is `hamseqbegin`.
pub(super) const SEQ_BEGIN: Expected = SEQBEGIN;
/// The `]` closing it.
pub(super) const SEQ_END: Expected = SEQEND;
