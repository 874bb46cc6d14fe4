//! Where the parts of a lowered sign are in the notation: a side table that gives, for each
//! node of the motion tree in pre-order, the symbols it came from, so that the synthesis can
//! locate its warnings on the HamNoSys the transcriber wrote. It mirrors the shapes that
//! `action.rs` builds (a replacement is a target node over a posture change, a group of one
//! is its action, a target after a replacement joins it, an alternation alone adds no node).

use crate::notation::Span;
use crate::notation::ast::{self, ActionKind};

/// The spans of one lowered sign (one `sign_manual`; a compound has one per part).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SignSpans {
    /// All of the sign's symbols.
    pub sign: Span,
    /// The initial configuration (hands and location).
    pub posture: Span,
    /// The initial location, when one is written.
    pub location: Option<Span>,
    /// One span per motion-tree node, in pre-order over `Manual::motions` in order.
    pub motions: Vec<Span>,
}

/// The side table of `sign`.
pub fn sign_spans(sign: &ast::Sign) -> SignSpans {
    let mut motions = Vec::new();
    for unit in &sign.config.nonmanual {
        nonmanual(unit, &mut motions);
    }
    for action in &sign.actions {
        action_spans(action, &mut motions);
    }
    let location = match &sign.config.posture {
        ast::Posture::Hands { location, .. } => location.as_deref().map(location2_span),
        ast::Posture::HandWithLocations(split) => Some(split.span),
    };
    SignSpans {
        sign: sign.span,
        posture: sign.config.span,
        location,
        motions,
    }
}

fn location2_span(location: &ast::Location2) -> Span {
    match location {
        ast::Location2::One(one) => one.span(),
        ast::Location2::Split(pair) => pair.span,
        ast::Location2::Constellation(c) => c.span,
    }
}

fn nonmanual(unit: &ast::NonManual, out: &mut Vec<Span>) {
    out.push(unit.span);
    action_spans(&unit.action, out);
}

fn action_spans(action: &ast::Action, out: &mut Vec<Span>) {
    if let Some(repetition) = &action.repetition
        && repetition.kind.is_some()
    {
        out.push(repetition.span);
    }
    let joins_replacement = matches!(
        &action.kind,
        ActionKind::Motion(m) if matches!(m.kind, ast::MotionKind::Replacement(_))
    );
    if let Some(target) = &action.target
        && !joins_replacement
    {
        out.push(target.span);
    }
    match &action.kind {
        ActionKind::Motion(motion) => {
            out.push(motion.span);
            if matches!(motion.kind, ast::MotionKind::Replacement(_)) {
                out.push(motion.span);
            }
        }
        ActionKind::Simultaneous(group)
        | ActionKind::Sequential(group)
        | ActionKind::Fusion(group) => {
            if group.actions.len() != 1 {
                out.push(group.span);
            }
            for inner in &group.actions {
                action_spans(inner, out);
            }
        }
        ActionKind::NonManual(unit) => nonmanual(unit, out),
        ActionKind::Split(split) => {
            out.push(split.span);
            for side in [&split.dominant, &split.nondominant] {
                match side.len() {
                    0 => out.push(split.span),
                    1 => {}
                    _ => out.push(Span {
                        start: side[0].span.start,
                        end: side[side.len() - 1].span.end,
                    }),
                }
                for inner in side {
                    action_spans(inner, out);
                }
            }
        }
    }
}
