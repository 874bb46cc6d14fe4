//! Rules for a whole sign: its prefixes (hold-over, non-dominant, symmetry), initial
//! configuration and the list of actions, with error recovery inside the action list.

use super::action::{self, starts_action, starts_motion};
use super::cursor::{Cursor, Expected, NoMatch, Rule};
use super::hand::{self, PARBEGIN, PAREND, PLUS};
use super::location;
use crate::notation::ast::*;
use crate::notation::diagnostic::Diagnostic;
use crate::notation::tokens::Class;
use crate::notation::values::{Bending, Size};

const SIGN_START: Expected = Expected::with_rule(
    "a handshape (or a symmetry operator, `hamnondominant`, `hamnomotion`)",
    "a sign starts with its handshape, optionally after a symmetry operator, `hamnondominant` or `hamnomotion`",
);
const SYMMETRY_MOD: Expected = Expected::named("a symmetry modifier");

/// Parses one sign from the cursor. Errors found on the way are pushed to `diagnostics`;
/// `None` when the initial configuration could not be read (the actions after it are still
/// checked, so their errors are reported too).
pub(super) fn sign(p: &mut Cursor, diagnostics: &mut Vec<Diagnostic>) -> Option<Sign> {
    let start = p.pos;
    let prefix = p.attempt(|p| {
        let hold_over = p.take_class(SIGN_START, Class::NoMotion);
        // `hamnondominant` is the sign prefix when a configuration follows it; otherwise it
        // is the handshape placeholder.
        let nondominant = match p.peek_at(1) {
            Some(Class::Handshape(_) | Class::Nondominant | Class::SeqBegin) => {
                p.take_class(SIGN_START, Class::Nondominant)
            }
            _ => None,
        };
        let symmetry = match (hold_over, nondominant) {
            (None, None) => symmetry(p),
            _ => None,
        };
        // `cfg1` after the one-hand prefixes, `cfg2` otherwise.
        let one_handed = hold_over.is_some() || nondominant.is_some();
        let config = config(p, !one_handed)?;
        Ok((hold_over, nondominant, symmetry, config))
    });
    let Ok((hold_over, nondominant, symmetry, config)) = prefix else {
        if p.furthest() == p.pos {
            p.expect(SIGN_START);
        }
        diagnostics.push(p.error_at_furthest());
        recover(p, starts_motion);
        let two = matches!(
            p.token(start).and_then(|t| t.class),
            Some(Class::Symmetry(_))
        );
        actions(p, two, diagnostics);
        return None;
    };
    let two = symmetry.is_some();
    let actions = actions(p, two, diagnostics);
    Some(Sign {
        span: p.span_from(start),
        hold_over,
        nondominant,
        symmetry,
        config,
        actions,
    })
}

/// `symmetry = (SYMMPAR | SYMMLR) [ axes ] [ ALTERNATING ] [ NONIPSI ]`.
fn symmetry(p: &mut Cursor) -> Option<Symmetry> {
    let start = p.pos;
    let operator = p.take(SIGN_START, |c| match c {
        Class::Symmetry(s) => Some(s),
        _ => None,
    })?;
    let mut axes: Vec<Leaf<SymmetryAxis>> = Vec::new();
    while axes.len() < 2 {
        let axis = p.take(SYMMETRY_MOD, |c| match c {
            Class::Bend(Bending::Straight) => Some(SymmetryAxis::OutIn),
            Class::Size(Size::Large) => Some(SymmetryAxis::UpDown),
            _ => None,
        });
        match axis {
            Some(axis) if axes.iter().all(|a| a.value != axis.value) => axes.push(axis),
            Some(_) => {
                p.pos -= 1;
                break;
            }
            None => break,
        }
    }
    let alternating = p.take_class(SYMMETRY_MOD, Class::Alternating);
    let non_ipsi = p.take_class(SYMMETRY_MOD, Class::NonIpsi);
    Some(Symmetry {
        span: p.span_from(start),
        operator,
        axes,
        alternating,
        non_ipsi,
    })
}

/// `cfg1` / `cfg2`: non-manual units, hands, location.
fn config(p: &mut Cursor, two: bool) -> Rule<InitialConfig> {
    let start = p.pos;
    let mut nonmanual = Vec::new();
    while p.peek() == Some(Class::SeqBegin) {
        match p.attempt(|p| action::nonmanual(p, false)) {
            Ok(unit) => nonmanual.push(unit),
            Err(NoMatch) => break,
        }
    }
    let posture = match p.attempt(|p| hands_posture(p, two)) {
        Ok(posture) => posture,
        Err(NoMatch) => Posture::HandWithLocations(Box::new(p.attempt(hand_with_locations)?)),
    };
    Ok(InitialConfig {
        span: p.span_from(start),
        nonmanual,
        posture,
    })
}

/// `hand2 [loc2]` (or `hand1 [loc1]` in a one-handed sign).
fn hands_posture(p: &mut Cursor, two: bool) -> Rule<Posture> {
    let hands = if two {
        hand::hands(p)?
    } else {
        let h = hand::hand(p)?;
        Hands::One(Box::new(TwoHandConfig {
            span: h.span,
            shape: PerHand::Both(h.shape),
            orientation: h.orientation.map(|o| {
                PerHandOrientation::Parts(Box::new(OrientationParts {
                    span: o.span,
                    extended: PerHand::Both(o.extended),
                    palm: PerHand::Both(o.palm),
                }))
            }),
        }))
    };
    let location = if location::starts_location(p.peek()) || p.peek() == Some(Class::ParBegin) {
        if two {
            p.optional(location::location2)
        } else {
            p.optional(location::location)
                .map(|l| Location2::One(Box::new(l)))
        }
    } else {
        None
    };
    Ok(Posture::Hands {
        hands,
        location: location.map(Box::new),
    })
}

/// `( hand1 PLUS loc1 )` or `( hand1 loc1 PLUS [loc1] )`.
fn hand_with_locations(p: &mut Cursor) -> Rule<HandWithLocations> {
    let start = p.pos;
    p.need_class(PARBEGIN, Class::ParBegin)?;
    let hand = hand::hand(p)?;
    let dominant = p.optional(location::location);
    let plus = p.need_class(PLUS, Class::Plus)?;
    let nondominant = p.optional(location::location);
    if dominant.is_none() && nondominant.is_none() {
        return p.fail(location::LOCATION);
    }
    p.need_class(PAREND, Class::ParEnd)?;
    Ok(HandWithLocations {
        span: p.span_from(start),
        hand,
        dominant,
        plus,
        nondominant,
    })
}

/// `{ act }` up to the end of the sign (a top-level `hamplus` or the end of the text).
/// An action that does not parse is reported, skipped up to the next symbol that can start
/// an action, and the rest is parsed as usual.
fn actions(p: &mut Cursor, two: bool, diagnostics: &mut Vec<Diagnostic>) -> Vec<Action> {
    let mut actions = Vec::new();
    while !p.at_end() && p.peek() != Some(Class::Plus) {
        match p.attempt(|p| action::action(p, two)) {
            Ok(action) => actions.push(action),
            Err(NoMatch) => {
                p.expect(action::MOVEMENT);
                diagnostics.push(p.error_at_furthest());
                recover(p, starts_action);
            }
        }
    }
    actions
}

/// Skips past the furthest failure to the next symbol `resumes` accepts outside any bracket
/// opened while skipping, stopping at a top-level `hamplus` (the next sign).
fn recover(p: &mut Cursor, resumes: fn(Class) -> bool) {
    p.skip_to(p.furthest().max(p.pos + 1));
    let mut depth = 0usize;
    while let Some(class) = p.peek() {
        if depth == 0 && (class == Class::Plus || resumes(class)) {
            break;
        }
        match class {
            Class::ParBegin | Class::SeqBegin | Class::FusionBegin => depth += 1,
            Class::ParEnd | Class::SeqEnd | Class::FusionEnd => depth = depth.saturating_sub(1),
            _ => {}
        }
        p.skip_to(p.pos + 1);
    }
    p.reset_expectations();
}
