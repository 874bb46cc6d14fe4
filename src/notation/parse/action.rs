//! Rules for actions: `act1`/`act2` (groups, splits, non-manual units, targets), `act0`
//! movements with their modifiers, replacement, and repetitions.

use super::classes::*;
use super::cursor::{Cursor, Expected, NoMatch, Rule};
use super::hand::{self, BETWEEN, PAREND, PLUS};
use super::location::{self, SEQ_BEGIN, SEQ_END};
use super::repetition;
use crate::notation::ast::*;
use crate::notation::tokens::Class;
use crate::notation::values::{Direction, EllipseDirection, Size};

pub(super) const MOVEMENT: Expected = Expected::named("a movement");
pub(super) const SIZE: Expected = Expected::named("a size (`hamsmallmod`, `hamlargemod`)");
const SIZE_CHANGE: Expected = Expected::named("`hamincreasing` or `hamdecreasing`");
const ARC: Expected = Expected::named("an arc");
pub(super) const ELLIPSE: Expected = Expected::named("an ellipse");
const CLOCK: Expected = Expected::named("a clock position");
const CLOCK_FULL: Expected = Expected::named("`hamclockfull`");
const MANNER: Expected = Expected::named("a manner (`hamfast`, `hamslow`, …)");
const SECOND_MOVE: Expected = Expected::with_rule(
    "a second movement direction",
    "`hambetween` after a movement must be followed by a second direction of the same kind",
);
pub(super) const REPEAT: Expected = Expected::named("a repetition");
pub(super) const ALTERNATING: Expected = Expected::named("`hamalternatingmotion`");
const FINGERPLAY: Expected = Expected::named("`hamfingerplay`");
const DIGIT: Expected = Expected::named("a digit");
const BRUSHING: Expected = Expected::named("`hambrushing`");
const COREF_TAG: Expected = Expected::named("`hamcoreftag`");
const FUSION_END: Expected = Expected::with_rule(
    "`hamfusionend`",
    "the bracket opened by `hamfusionbegin` is not closed",
);
const REPLACEMENT_VALUE: Expected = Expected::with_rule(
    "a new handshape or orientation",
    "`hamreplace` must be followed by the new handshape and/or orientation",
);
const LARGE: Expected = Expected::named("`hamlargemod`");
const NOMOTION: Expected = Expected::named("`hamnomotion`");

pub(super) fn pick_size(c: Class) -> Option<Size> {
    match c {
        Class::Size(s) => Some(s),
        _ => None,
    }
}

pub(super) fn ellipse(c: Class) -> Option<EllipseDirection> {
    match c {
        Class::Ellipse(e) => Some(e),
        _ => None,
    }
}

/// True when the symbol can start an action (used for error recovery).
pub(super) fn starts_motion(class: Class) -> bool {
    matches!(
        class,
        Class::Move(_)
            | Class::Circle(_)
            | Class::WristMove(_)
            | Class::Replace
            | Class::FingerPlay
            | Class::CrossMove(_)
            | Class::NoMotion
    )
}

/// True when the symbol can start an action, brackets included.
pub(super) fn starts_action(class: Class) -> bool {
    starts_motion(class)
        || matches!(
            class,
            Class::ParBegin | Class::SeqBegin | Class::FusionBegin | Class::Repeat(_)
        )
}

/// Deepest nesting of bracketed actions accepted. Real signs nest at most three levels
/// (`hamnosys-spec.md` §3.4: split(par(seq))); the bound keeps hostile input from
/// exhausting the stack.
const MAX_ACTION_NESTING: usize = 32;

const TOO_DEEP: Expected = Expected::with_rule(
    "fewer nested brackets",
    "movements are nested more than 32 brackets deep",
);

/// `act1` (`two` = false) or `act2` (`two` = true, in symmetric signs).
pub(super) fn action(p: &mut Cursor, two: bool) -> Rule<Action> {
    if p.depth >= MAX_ACTION_NESTING {
        return p.fail(TOO_DEEP);
    }
    p.depth += 1;
    let result = nested_action(p, two);
    p.depth -= 1;
    result
}

fn nested_action(p: &mut Cursor, two: bool) -> Rule<Action> {
    let start = p.pos;
    let (kind, target) = match p.peek() {
        Some(Class::ParBegin) => par_action(p, two)?,
        Some(Class::SeqBegin) => (seq_action(p, two)?, None),
        Some(Class::FusionBegin) => {
            let group = group(p, two, Class::FusionBegin, Class::FusionEnd, FUSION_END)?;
            let target = target(p, two);
            (ActionKind::Fusion(group), target)
        }
        _ => {
            let motion = motion(p)?;
            let target = target(p, two);
            (ActionKind::Motion(Box::new(motion)), target)
        }
    };
    let repetition = p.optional(repetition::repetition);
    Ok(Action {
        span: p.span_from(start),
        kind,
        target,
        repetition,
    })
}

/// `( … )`: a split (with `hamplus`, two-handed signs only) or a simultaneous group.
fn par_action(p: &mut Cursor, two: bool) -> Rule<(ActionKind, Option<Target>)> {
    if two && let Ok(split) = p.attempt(split_action) {
        let target = target(p, two);
        return Ok((ActionKind::Split(Box::new(split)), target));
    }
    let group = group(p, two, Class::ParBegin, Class::ParEnd, PAREND)?;
    let target = target(p, two);
    Ok((ActionKind::Simultaneous(group), target))
}

/// `( act1 {act1} + act1 {act1} )`.
fn split_action(p: &mut Cursor) -> Rule<SplitAction> {
    let start = p.pos;
    p.need_class(hand::PARBEGIN, Class::ParBegin)?;
    let dominant = actions_until(p, false, Class::Plus, PLUS)?;
    let plus = p.need_class(PLUS, Class::Plus)?;
    let nondominant = actions_until(p, false, Class::ParEnd, PAREND)?;
    p.need_class(PAREND, Class::ParEnd)?;
    Ok(SplitAction {
        span: p.span_from(start),
        dominant,
        plus,
        nondominant,
    })
}

/// One or more actions up to (not including) `end`.
fn actions_until(p: &mut Cursor, two: bool, end: Class, what: Expected) -> Rule<Vec<Action>> {
    let mut actions = vec![action(p, two)?];
    while p.peek() != Some(end) {
        match p.attempt(|p| action(p, two)) {
            Ok(a) => actions.push(a),
            Err(NoMatch) => return p.fail(what),
        }
    }
    Ok(actions)
}

/// `open action {action} close`.
fn group(p: &mut Cursor, two: bool, open: Class, close: Class, what: Expected) -> Rule<Group> {
    p.attempt(|p| {
        let start = p.pos;
        p.need_class(Expected::named("a bracket"), open)?;
        let actions = actions_until(p, two, close, what)?;
        p.need_class(what, close)?;
        Ok(Group {
            span: p.span_from(start),
            actions,
        })
    })
}

/// `[ … ]` in action position: finger play of digits, a non-manual unit, or a sequence.
fn seq_action(p: &mut Cursor, two: bool) -> Rule<ActionKind> {
    if let Ok(play) = p.attempt(digit_finger_play) {
        return Ok(ActionKind::Motion(Box::new(play)));
    }
    if let Ok(unit) = p.attempt(|p| nonmanual(p, true)) {
        return Ok(ActionKind::NonManual(Box::new(unit)));
    }
    group(p, two, Class::SeqBegin, Class::SeqEnd, SEQ_END).map(ActionKind::Sequential)
}

/// `[ (bodylevel | armlevel) action ]`: a non-manual articulator and its action (an `act0`
/// in the initial configuration, an `act1` among the actions).
pub(super) fn nonmanual(p: &mut Cursor, full_action: bool) -> Rule<NonManual> {
    let start = p.pos;
    p.need_class(SEQ_BEGIN, Class::SeqBegin)?;
    let articulator = match p.peek() {
        Some(Class::ArmSite(_)) => Site::Arm(location::arm_level(p)?),
        Some(Class::Side(_)) if matches!(p.peek_at(1), Some(Class::ArmSite(_))) => {
            Site::Arm(location::arm_level(p)?)
        }
        _ => Site::Body(location::body_level(p)?),
    };
    let action = if full_action {
        action(p, false)?
    } else {
        let start = p.pos;
        let motion = motion(p)?;
        Action {
            span: p.span_from(start),
            kind: ActionKind::Motion(Box::new(motion)),
            target: None,
            repetition: None,
        }
    };
    p.need_class(SEQ_END, Class::SeqEnd)?;
    Ok(NonManual {
        span: p.span_from(start),
        articulator,
        action,
    })
}

/// `[ DIGIT {DIGIT} FINGERPLAY ]`.
fn digit_finger_play(p: &mut Cursor) -> Rule<Motion> {
    let start = p.pos;
    p.need_class(SEQ_BEGIN, Class::SeqBegin)?;
    let mut digits = vec![p.need(DIGIT, digit)?];
    while let Some(d) = p.take(DIGIT, digit) {
        digits.push(d);
    }
    p.need_class(FINGERPLAY, Class::FingerPlay)?;
    p.need_class(SEQ_END, Class::SeqEnd)?;
    let span = p.span_from(start);
    Ok(Motion {
        span,
        kind: MotionKind::FingerPlay { span, digits },
        brushing: None,
        tag: None,
        manner: Vec::new(),
        manner_large: None,
    })
}

/// The optional target after a movement: `constellation | loc1 [LARGEMOD]`, or in a
/// symmetric sign any two-handed location.
fn target(p: &mut Cursor, two: bool) -> Option<Target> {
    if !location::starts_location(p.peek()) && p.peek() != Some(Class::ParBegin) {
        return None;
    }
    p.optional(|p| {
        let start = p.pos;
        let location = if two {
            location::location2(p)?
        } else if let Some(c) = p.optional(location::constellation) {
            Location2::Constellation(Box::new(c))
        } else {
            Location2::One(Box::new(location::location(p)?))
        };
        let large = match location {
            Location2::One(_) => p.take_class(LARGE, Class::Size(Size::Large)),
            _ => None,
        };
        Ok(Target {
            span: p.span_from(start),
            location,
            large,
        })
    })
}

/// `act0` without groups: one elementary movement and its modifiers.
fn motion(p: &mut Cursor) -> Rule<Motion> {
    let start = p.pos;
    if let Some(span) = p.take_class(NOMOTION, Class::NoMotion) {
        return Ok(bare(span, MotionKind::NoMotion(span)));
    }
    let kind = match p.peek() {
        Some(Class::Move(_)) => MotionKind::Straight(straight(p)?),
        Some(Class::Circle(_)) => MotionKind::Circle(circle(p)?),
        Some(Class::CrossMove(_)) => {
            let motion = p.need(MOVEMENT, |c| match c {
                Class::CrossMove(m) => Some(m),
                _ => None,
            })?;
            let size = p.take(SIZE, pick_size);
            MotionKind::Cross { motion, size }
        }
        Some(Class::WristMove(_)) => {
            let motion = p.need(MOVEMENT, |c| match c {
                Class::WristMove(m) => Some(m),
                _ => None,
            })?;
            let size = p.take(SIZE, pick_size);
            MotionKind::Wrist { motion, size }
        }
        Some(Class::Replace) => MotionKind::Replacement(Box::new(replacement(p)?)),
        Some(Class::FingerPlay) => {
            let span = p.need_class(FINGERPLAY, Class::FingerPlay)?;
            MotionKind::FingerPlay {
                span,
                digits: Vec::new(),
            }
        }
        _ => return p.fail(MOVEMENT),
    };
    let brushing = p.optional(brushing);
    let tag = if p.peek_at(1) == Some(Class::CorefTag) {
        p.optional(|p| location::coref(p, Class::CorefTag, COREF_TAG))
    } else {
        None
    };
    let mut manner = Vec::new();
    while let Some(m) = p.take(MANNER, |c| match c {
        Class::Manner(m) => Some(m),
        _ => None,
    }) {
        manner.push(m);
    }
    let manner_large = match manner.is_empty() {
        false => p.take_class(LARGE, Class::Size(Size::Large)),
        true => None,
    };
    Ok(Motion {
        span: p.span_from(start),
        kind,
        brushing,
        tag,
        manner,
        manner_large,
    })
}

fn bare(span: crate::notation::diagnostic::Span, kind: MotionKind) -> Motion {
    Motion {
        span,
        kind,
        brushing: None,
        tag: None,
        manner: Vec::new(),
        manner_large: None,
    }
}

/// `MOVE [BETWEEN MOVE] [SIZE] [ ARC [ARC] [SIZE] | zigzag ]`.
fn straight(p: &mut Cursor) -> Rule<Straight> {
    let start = p.pos;
    let pick = |c| match c {
        Class::Move(d) => Some(d),
        _ => None,
    };
    let direction = p.need(MOVEMENT, pick)?;
    let between = between_of(p, pick)?;
    let size = p.take(SIZE, pick_size);
    let path = if matches!(p.peek(), Some(Class::Arc(_))) {
        let arc = |c| match c {
            Class::Arc(d) => Some(d),
            _ => None,
        };
        let mut arcs = vec![p.need(ARC, arc)?];
        arcs.extend(p.take(ARC, arc));
        let size = p.take(SIZE, pick_size);
        Some(PathShape::Arc { arcs, size })
    } else if let Some(style) = p.take(Expected::named("`hamwavy` or `hamzigzag`"), |c| match c {
        Class::Zigzag(z) => Some(z),
        _ => None,
    }) {
        let size = p.take(SIZE, pick_size);
        let ellipse = p.take(ELLIPSE, ellipse);
        let size_change = size_change(p);
        Some(PathShape::Zigzag {
            style,
            size,
            ellipse,
            size_change,
        })
    } else {
        None
    };
    Ok(Straight {
        span: p.span_from(start),
        direction,
        between,
        size,
        path,
    })
}

/// `[ BETWEEN X ]` for a movement direction of the kind `pick` accepts.
fn between_of(
    p: &mut Cursor,
    pick: impl Fn(Class) -> Option<Direction>,
) -> Rule<Option<Between<Leaf<Direction>>>> {
    let Some(marker) = p.take_class(BETWEEN, Class::Between) else {
        return Ok(None);
    };
    let second = p.need(SECOND_MOVE, pick)?;
    Ok(Some(Between { marker, second }))
}

/// `SIZECHG [SIZE]`.
pub(super) fn size_change(p: &mut Cursor) -> Option<SizeChangeSpec> {
    let start = p.pos;
    let change = p.take(SIZE_CHANGE, |c| match c {
        Class::SizeChange(s) => Some(s),
        _ => None,
    })?;
    let size = p.take(SIZE, pick_size);
    Some(SizeChangeSpec {
        span: p.span_from(start),
        change,
        size,
    })
}

/// `CIRCLE [BETWEEN CIRCLE] [SIZE] [revolutions] [ELLIPSE [SIZE]] [SIZECHG [SIZE]]`.
fn circle(p: &mut Cursor) -> Rule<Circle> {
    let start = p.pos;
    let pick = |c| match c {
        Class::Circle(d) => Some(d),
        _ => None,
    };
    let axis = p.need(MOVEMENT, pick)?;
    let between = between_of(p, pick)?;
    let size = p.take(SIZE, pick_size);
    let revolutions = revolutions(p);
    let ellipse = {
        let start = p.pos;
        p.take(ELLIPSE, ellipse).map(|direction| EllipseSpec {
            direction,
            size: p.take(SIZE, pick_size),
            span: p.span_from(start),
        })
    };
    let size_change = size_change(p);
    Ok(Circle {
        span: p.span_from(start),
        axis,
        between,
        size,
        revolutions,
        ellipse,
        size_change,
    })
}

/// `CLOCK [CLOCKFULL [CLOCKFULL]] [CLOCK] | CLOCKFULL [CLOCKFULL] [CLOCK]`.
fn revolutions(p: &mut Cursor) -> Option<Revolutions> {
    let start = p.pos;
    let first = p.take(CLOCK, clock);
    let mut full = Vec::new();
    while full.len() < 2 {
        match p.take_class(CLOCK_FULL, Class::ClockFull) {
            Some(span) => full.push(span),
            None => break,
        }
    }
    if first.is_none() && full.is_empty() {
        return None;
    }
    let end = p.take(CLOCK, clock);
    Some(Revolutions {
        span: p.span_from(start),
        start: first,
        full,
        end,
    })
}

/// `replacement = REPLACE [SIZECHG] ( shape1 [splittail | [ext1] [palm1]] | splittail |
/// ext1 [palm1] | palm1 )`.
fn replacement(p: &mut Cursor) -> Rule<Replacement> {
    let start = p.pos;
    let marker = p.need_class(MOVEMENT, Class::Replace)?;
    let size_change = p.take(SIZE_CHANGE, |c| match c {
        Class::SizeChange(s) => Some(s),
        _ => None,
    });
    let shape = p.optional(hand::handshape);
    let orientation = match p.optional(split_tail) {
        Some(split) => Some(ReplacementOrientation::Split(Box::new(split))),
        None => orientation_change(p).map(|c| ReplacementOrientation::Both(Box::new(c))),
    };
    if shape.is_none() && orientation.is_none() {
        return p.fail(REPLACEMENT_VALUE);
    }
    Ok(Replacement {
        span: p.span_from(start),
        marker,
        size_change,
        shape,
        orientation,
    })
}

/// `[ext1] [palm1]`, at least one.
fn orientation_change(p: &mut Cursor) -> Option<OrientationChange> {
    let start = p.pos;
    let extended = p.optional(hand::extended_finger);
    let palm = p.optional(hand::palm);
    if extended.is_none() && palm.is_none() {
        return None;
    }
    Some(OrientationChange {
        span: p.span_from(start),
        extended,
        palm,
    })
}

/// `( change + NOMOTION | change )`.
fn split_tail(p: &mut Cursor) -> Rule<SplitOrientationChange> {
    let start = p.pos;
    p.need_class(hand::PARBEGIN, Class::ParBegin)?;
    let dominant = orientation_change(p).ok_or(NoMatch)?;
    let plus = p.need_class(PLUS, Class::Plus)?;
    let nondominant_unchanged = p.take_class(NOMOTION, Class::NoMotion);
    let nondominant = match nondominant_unchanged {
        Some(_) => None,
        None => Some(orientation_change(p).ok_or(NoMatch)?),
    };
    p.need_class(PAREND, Class::ParEnd)?;
    Ok(SplitOrientationChange {
        span: p.span_from(start),
        dominant,
        plus,
        nondominant,
        nondominant_unchanged,
    })
}

/// `[ BRUSHING loc1 ]`.
fn brushing(p: &mut Cursor) -> Rule<Brushing> {
    let start = p.pos;
    p.need_class(SEQ_BEGIN, Class::SeqBegin)?;
    let marker = p.need_class(BRUSHING, Class::Brushing)?;
    let location = location::location(p)?;
    p.need_class(SEQ_END, Class::SeqEnd)?;
    Ok(Brushing {
        span: p.span_from(start),
        marker,
        location,
    })
}
