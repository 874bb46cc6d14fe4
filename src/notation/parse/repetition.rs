//! Rules for repetitions: repeat symbols, moving and random repetitions, alternation.

use super::action::{
    ALTERNATING, ELLIPSE, MOVEMENT, REPEAT, SIZE, ellipse, pick_size, size_change,
};
use super::cursor::{Cursor, NoMatch, Rule};
use super::hand::ETC;
use super::location::{SEQ_BEGIN, SEQ_END};
use crate::notation::ast::*;
use crate::notation::tokens::Class;
use crate::notation::values::Repeat;

/// `repetition`.
pub(super) fn repetition(p: &mut Cursor) -> Rule<Repetition> {
    let start = p.pos;
    let repeat = |c| match c {
        Class::Repeat(r) => Some(r),
        _ => None,
    };
    let kind = if let Some(first) = p.take(REPEAT, repeat) {
        let etc = p.take_class(ETC, Class::Etc);
        let second = match etc {
            None => p.take(REPEAT, repeat),
            Some(_) => None,
        };
        Some(RepetitionKind::Simple { first, second, etc })
    } else if p.peek() == Some(Class::SeqBegin) {
        let random = p.attempt(|p| {
            let start = p.pos;
            p.need_class(SEQ_BEGIN, Class::SeqBegin)?;
            p.need_class(REPEAT, Class::Repeat(Repeat::FromStartSeveral))?;
            p.need_class(ETC, Class::Etc)?;
            let ellipse = p.need(ELLIPSE, ellipse)?;
            p.need_class(SEQ_END, Class::SeqEnd)?;
            Ok(RepetitionKind::Random {
                span: p.span_from(start),
                ellipse,
            })
        });
        if let Ok(random) = random {
            return Ok(Repetition {
                span: p.span_from(start),
                kind: Some(random),
                size_change: None,
                alternating: Vec::new(),
            });
        }
        Some(p.attempt(base_shift)?)
    } else {
        None
    };
    let size_change = match kind {
        Some(_) => size_change(p),
        None => None,
    };
    let mut alternating = Vec::new();
    while alternating.len() < 2 {
        match p.take_class(ALTERNATING, Class::Alternating) {
            Some(span) => alternating.push(span),
            None => break,
        }
    }
    if kind.is_none() && alternating.is_empty() {
        return Err(NoMatch);
    }
    Ok(Repetition {
        span: p.span_from(start),
        kind,
        size_change,
        alternating,
    })
}

/// `[ REPEAT MOVE [SIZE] [SIZECHG [SIZE]] ]`.
fn base_shift(p: &mut Cursor) -> Rule<RepetitionKind> {
    let start = p.pos;
    p.need_class(SEQ_BEGIN, Class::SeqBegin)?;
    let repeat = p.need(REPEAT, |c| match c {
        Class::Repeat(r) => Some(r),
        _ => None,
    })?;
    let shift = p.need(MOVEMENT, |c| match c {
        Class::Move(d) => Some(d),
        _ => None,
    })?;
    let size = p.take(SIZE, pick_size);
    let change = size_change(p);
    p.need_class(SEQ_END, Class::SeqEnd)?;
    Ok(RepetitionKind::BaseShift {
        span: p.span_from(start),
        repeat,
        shift,
        size,
        size_change: change,
    })
}
