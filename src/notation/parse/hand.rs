//! Rules for hand configurations: `hand1`, `hand2`, `shape1`, `base`, `fingerspec`, `ext1`,
//! `palm1` and their per-hand `( a + b )` forms.

use super::classes::*;
use super::cursor::{Cursor, Expected, Rule};
use crate::notation::ast::*;
use crate::notation::tokens::Class;
use crate::notation::values::Digit;

pub(super) const HANDSHAPE: Expected = Expected::named("a handshape");
pub(super) const EXTENDED: Expected = Expected::named("an extended-finger direction");
const PALM: Expected = Expected::with_rule(
    "a palm orientation",
    "a palm orientation must follow the extended-finger direction",
);
pub(super) const PLUS: Expected = Expected::named("`hamplus` (dominant + non-dominant)");
pub(super) const PAREND: Expected = Expected::with_rule(
    "`hamparend`",
    "the bracket opened by `hamparbegin` is not closed",
);
pub(super) const PARBEGIN: Expected = Expected::named("`hamparbegin`");
pub(super) const BETWEEN: Expected = Expected::named("`hambetween`");
pub(super) const ETC: Expected = Expected::named("`hametc`");
const THUMB: Expected = Expected::named("a thumb modifier");
const BEND: Expected = Expected::named("a bending");
const FINGER: Expected = Expected::named("a finger");
const DIGIT: Expected = Expected::named("a digit");
const FINGER_PART: Expected = Expected::named("a finger part");
const RELATIVE: Expected = Expected::named("`hamorirelative`");
const SECOND_SHAPE: Expected = Expected::with_rule(
    "a second handshape",
    "`hambetween` in a handshape must be followed by a second handshape",
);

/// `( a + b )` around any per-hand value.
pub(super) fn split<'t, T>(
    p: &mut Cursor<'t>,
    mut half: impl FnMut(&mut Cursor<'t>) -> Rule<T>,
) -> Rule<Split<T>> {
    p.attempt(|p| {
        let start = p.pos;
        p.need_class(PARBEGIN, Class::ParBegin)?;
        let dominant = half(p)?;
        let plus = p.need_class(PLUS, Class::Plus)?;
        let nondominant = half(p)?;
        p.need_class(PAREND, Class::ParEnd)?;
        Ok(Split {
            span: p.span_from(start),
            dominant,
            plus,
            nondominant,
        })
    })
}

/// A value or its `( a + b )` split.
fn per_hand<'t, T>(
    p: &mut Cursor<'t>,
    mut one: impl FnMut(&mut Cursor<'t>) -> Rule<T>,
) -> Rule<PerHand<T>> {
    if p.peek() == Some(Class::ParBegin)
        && let Ok(s) = split(p, &mut one)
    {
        return Ok(PerHand::Split(Box::new(s)));
    }
    one(p).map(PerHand::Both)
}

/// `hand2`: the hands of a two-handed (or any) initial posture. `( shape + shape )` without
/// orientations inside is read as split shapes; `( hand + hand )` needs an orientation inside.
pub(super) fn hands(p: &mut Cursor) -> Rule<Hands> {
    let start = p.pos;
    let shared = p.attempt(|p| {
        let shape = per_hand(p, handshape)?;
        let orientation = p.optional(per_hand_orientation);
        Ok(TwoHandConfig {
            span: p.span_from(start),
            shape,
            orientation,
        })
    });
    match shared {
        Ok(config) => Ok(Hands::One(Box::new(config))),
        Err(_) => split(p, hand).map(|s| Hands::Split(Box::new(s))),
    }
}

/// `ext2 palm2 | ( ext1 palm1 + ext1 palm1 )`.
fn per_hand_orientation(p: &mut Cursor) -> Rule<PerHandOrientation> {
    let start = p.pos;
    if let Ok(parts) = p.attempt(|p| {
        let extended = per_hand(p, extended_finger)?;
        let palm = per_hand(p, palm)?;
        Ok(OrientationParts {
            span: p.span_from(start),
            extended,
            palm,
        })
    }) {
        return Ok(PerHandOrientation::Parts(Box::new(parts)));
    }
    split(p, orientation).map(|s| PerHandOrientation::Split(Box::new(s)))
}

/// `hand1`: a handshape and optionally its orientation.
pub(super) fn hand(p: &mut Cursor) -> Rule<Hand> {
    let start = p.pos;
    let shape = handshape(p)?;
    let orientation = p.optional(orientation);
    Ok(Hand {
        span: p.span_from(start),
        shape,
        orientation,
    })
}

/// `ext1 palm1`.
pub(super) fn orientation(p: &mut Cursor) -> Rule<Orientation> {
    let start = p.pos;
    let extended = extended_finger(p)?;
    let palm = palm(p)?;
    Ok(Orientation {
        span: p.span_from(start),
        extended,
        palm,
    })
}

/// `shape1 = base [ BETWEEN base ] fingerspec`.
pub(super) fn handshape(p: &mut Cursor) -> Rule<Handshape> {
    let start = p.pos;
    let base = base_shape(p)?;
    let between = p.between(|p| base_shape(p).inspect_err(|_| p.expect(SECOND_SHAPE)));
    let fingers = finger_spec(p);
    Ok(Handshape {
        span: p.span_from(start),
        base,
        between,
        fingers,
    })
}

/// `base = ( HS | NONDOMINANT ) [ ETC ] [ THUMBMOD [ BEND ] | BEND [ THUMBMOD ] ]`.
fn base_shape(p: &mut Cursor) -> Rule<BaseShape> {
    let start = p.pos;
    let form = p.need(HANDSHAPE, |c| match c {
        Class::Handshape(h) => Some(ShapeForm::Form(h)),
        Class::Nondominant => Some(ShapeForm::Nondominant),
        _ => None,
    })?;
    let etc = p.take_class(ETC, Class::Etc);
    let (thumb, bending) = match p.take(THUMB, thumb_position) {
        Some(thumb) => (Some(thumb), p.take(BEND, bending)),
        None => {
            let bend = p.take(BEND, bending);
            let thumb = bend.and_then(|_| p.take(THUMB, thumb_position));
            (thumb, bend)
        }
    };
    Ok(BaseShape {
        span: p.span_from(start),
        form,
        etc,
        thumb,
        bending,
    })
}

/// `fingerspec`: selected fingers, digit bendings, digit contacts, thumb special. Each list
/// only takes what the next list cannot (one or two symbols of look-ahead).
fn finger_spec(p: &mut Cursor) -> FingerSpec {
    let mut spec = FingerSpec::default();
    loop {
        let next = p.peek_at(1);
        let starts_later_item = matches!(next, Some(Class::Bend(_)))
            || (matches!(next, Some(Class::FingerPart(_)))
                && matches!(p.peek_at(2), Some(Class::Digit(_))))
            || (next == Some(Class::Between) && p.peek_at(2).and_then(finger).is_some());
        if starts_later_item {
            break;
        }
        let start = p.pos;
        let Some(finger) = p.take(FINGER, finger) else {
            break;
        };
        let opposed = p.take_class(Expected::named("`hamlargemod` (opposed finger)"), large());
        spec.selected.push(SelectedFinger {
            span: p.span_from(start),
            finger,
            opposed,
        });
    }
    while p.peek().and_then(digit).is_some() && p.peek_at(1).and_then(bending).is_some() {
        let start = p.pos;
        let (Some(digit), Some(bending)) = (p.take(DIGIT, digit), p.take(BEND, bending)) else {
            break;
        };
        spec.bendings.push(DigitBending {
            span: p.span_from(start),
            digit,
            bending,
        });
    }
    while p.peek().and_then(digit).is_some()
        && p.peek_at(1).and_then(finger_part).is_some()
        && p.peek_at(2).and_then(digit).is_some()
    {
        let start = p.pos;
        let (Some(first), Some(part), Some(second)) = (
            p.take(DIGIT, digit),
            p.take(FINGER_PART, finger_part),
            p.take(DIGIT, digit),
        ) else {
            break;
        };
        spec.contacts.push(DigitContact {
            span: p.span_from(start),
            first,
            part,
            second,
        });
    }
    spec.thumb = thumb_special(p);
    spec
}

/// `[ FINGER BETWEEN FINGER | BETWEEN | THUMB | FPART ]`.
fn thumb_special(p: &mut Cursor) -> Option<ThumbSpecial> {
    if p.peek().and_then(finger).is_some()
        && p.peek_at(1) == Some(Class::Between)
        && p.peek_at(2).and_then(finger).is_some()
    {
        let start = p.pos;
        let first = p.take(FINGER, finger)?;
        let marker = p.take_class(BETWEEN, Class::Between)?;
        let second = p.take(FINGER, finger)?;
        return Some(ThumbSpecial::BetweenFingers {
            span: p.span_from(start),
            first,
            marker,
            second,
        });
    }
    // A finger part followed by a digit is a location on the other hand, not a thumb contact.
    let part_is_location = p.peek_at(1).and_then(digit).is_some();
    match p.peek() {
        Some(Class::Between) => p
            .take_class(BETWEEN, Class::Between)
            .map(ThumbSpecial::Between),
        Some(Class::Digit(Digit::Thumb)) => p
            .take_class(DIGIT, Class::Digit(Digit::Thumb))
            .map(ThumbSpecial::Enclosed),
        Some(Class::FingerPart(_)) if !part_is_location => {
            p.take(FINGER_PART, finger_part).map(ThumbSpecial::Contact)
        }
        _ => None,
    }
}

fn large() -> Class {
    Class::Size(crate::notation::values::Size::Large)
}

/// `ext1 = extdir [ BETWEEN extdir ] [ ORIRELATIVE ]`.
pub(super) fn extended_finger(p: &mut Cursor) -> Rule<ExtendedFinger> {
    let start = p.pos;
    let direction = ext_dir(p)?;
    let between = p.between(|p| ext_dir(p));
    let relative = p.take_class(RELATIVE, Class::OriRelative);
    Ok(ExtendedFinger {
        span: p.span_from(start),
        direction,
        between,
        relative,
    })
}

/// One direction symbol, or two diagonals naming a cube corner: the pair shares its out/in
/// component and adds one vertical and one lateral component (e.g. `ol` + `uo`).
fn ext_dir(p: &mut Cursor) -> Rule<ExtDirection> {
    let start = p.pos;
    let first = p.need(EXTENDED, ext_direction)?;
    let second = p.peek().and_then(ext_direction).filter(|&second| {
        second.sagittal.is_some()
            && second.sagittal == first.value.sagittal
            && first.value.corner(second).is_some()
    });
    let second = second.and_then(|_| p.take(EXTENDED, ext_direction));
    Ok(ExtDirection {
        span: p.span_from(start),
        first,
        second,
    })
}

/// `palm1 = PALM [ BETWEEN PALM | ETC ] [ ORIRELATIVE ]`.
pub(super) fn palm(p: &mut Cursor) -> Rule<Palm> {
    let start = p.pos;
    let direction = p.need(PALM, palm_direction)?;
    let between = p.between(|p| p.need(PALM, palm_direction));
    let etc = match between {
        None => p.take_class(ETC, Class::Etc),
        Some(_) => None,
    };
    let relative = p.take_class(RELATIVE, Class::OriRelative);
    Ok(Palm {
        span: p.span_from(start),
        direction,
        between,
        etc,
        relative,
    })
}
