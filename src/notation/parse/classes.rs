//! Extractors from a token class to the value it carries, shared by the parser files.

use crate::notation::ast::Surface;
use crate::notation::tokens::Class;
use crate::notation::values::{Bending, Digit, Direction, FingerPart, Side, ThumbPosition};

pub(super) fn digit(c: Class) -> Option<Digit> {
    match c {
        Class::Digit(d) => Some(d),
        _ => None,
    }
}

pub(super) fn clock(c: Class) -> Option<Direction> {
    match c {
        Class::Clock(d) => Some(d),
        _ => None,
    }
}

pub(super) fn finger(c: Class) -> Option<Digit> {
    digit(c).filter(|d| *d != Digit::Thumb)
}

pub(super) fn bending(c: Class) -> Option<Bending> {
    match c {
        Class::Bend(b) => Some(b),
        _ => None,
    }
}

pub(super) fn finger_part(c: Class) -> Option<FingerPart> {
    match c {
        Class::FingerPart(p) => Some(p),
        _ => None,
    }
}

pub(super) fn thumb_position(c: Class) -> Option<ThumbPosition> {
    match c {
        Class::ThumbMod(t) => Some(t),
        _ => None,
    }
}

pub(super) fn ext_direction(c: Class) -> Option<Direction> {
    match c {
        Class::ExtFinger(d) => Some(d),
        _ => None,
    }
}

pub(super) fn palm_direction(c: Class) -> Option<Direction> {
    match c {
        Class::Palm(d) => Some(d),
        _ => None,
    }
}

pub(super) fn side(c: Class) -> Option<Side> {
    match c {
        Class::Side(s) => Some(s),
        _ => None,
    }
}

pub(super) fn surface(c: Class) -> Option<Surface> {
    match c {
        Class::HandPart(crate::notation::values::HandPart::Palm) => Some(Surface::Palmar),
        Class::HandPart(crate::notation::values::HandPart::HandBack) => Some(Surface::Dorsal),
        _ => None,
    }
}
