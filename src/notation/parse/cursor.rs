//! The parser's cursor over grammar tokens: look-ahead, taking symbols of a class,
//! backtracking, and the record of what was expected at the furthest point reached (from
//! which error messages are made).

use super::hand::BETWEEN;
use crate::notation::ast::{Between, Leaf};
use crate::notation::diagnostic::{Diagnostic, Span};
use crate::notation::tokens::{Class, Token};
use crate::notation::values::ContactKind;

/// A rule did not match; what it expected is recorded in the [`Cursor`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct NoMatch;

/// What a rule returns.
pub(super) type Rule<T> = Result<T, NoMatch>;

/// Something the grammar would accept at a position, as a transcriber would name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Expected {
    /// The construct, e.g. "a palm orientation".
    pub what: &'static str,
    /// A sentence explaining the rule, when breaking it is a typical mistake.
    pub rule: Option<&'static str>,
}

impl Expected {
    /// A construct without a special explanation.
    pub const fn named(what: &'static str) -> Expected {
        Expected { what, rule: None }
    }

    /// A construct whose absence is explained by `rule`.
    pub const fn with_rule(what: &'static str, rule: &'static str) -> Expected {
        Expected {
            what,
            rule: Some(rule),
        }
    }
}

/// Reads grammar tokens with backtracking.
pub(super) struct Cursor<'t> {
    tokens: &'t [Token],
    /// Index of the next token.
    pub pos: usize,
    /// Furthest position where something was expected and not found.
    furthest: usize,
    /// What was expected there.
    expected: Vec<Expected>,
    /// How many actions the cursor is inside (bracket nesting), to bound the recursion.
    pub depth: usize,
}

impl<'t> Cursor<'t> {
    /// A cursor at the first token.
    pub fn new(tokens: &'t [Token]) -> Cursor<'t> {
        Cursor {
            tokens,
            pos: 0,
            furthest: 0,
            expected: Vec::new(),
            depth: 0,
        }
    }

    /// Number of grammar tokens.
    pub fn len(&self) -> usize {
        self.tokens.len()
    }

    /// True when every token has been read.
    pub fn at_end(&self) -> bool {
        self.pos >= self.tokens.len()
    }

    /// The class of the token `ahead` places after the cursor.
    pub fn peek_at(&self, ahead: usize) -> Option<Class> {
        self.tokens.get(self.pos + ahead).and_then(|t| t.class)
    }

    /// The class of the next token.
    pub fn peek(&self) -> Option<Class> {
        self.peek_at(0)
    }

    /// The token at a cursor position.
    pub fn token(&self, pos: usize) -> Option<&Token> {
        self.tokens.get(pos)
    }

    /// Records that `what` would have fitted at the cursor.
    pub fn expect(&mut self, what: Expected) {
        if self.pos > self.furthest {
            self.furthest = self.pos;
            self.expected.clear();
        }
        if self.pos != self.furthest {
            return;
        }
        // "a handshape" says less than "a handshape (or a symmetry operator, …)" recorded by
        // another rule at the same point: keep only the fuller one.
        if self.expected.iter().any(|e| e.what.starts_with(what.what)) {
            return;
        }
        self.expected.retain(|e| !what.what.starts_with(e.what));
        self.expected.push(what);
    }

    /// Records `what` as expected and fails.
    pub fn fail<T>(&mut self, what: Expected) -> Rule<T> {
        self.expect(what);
        Err(NoMatch)
    }

    /// Takes the next token if `pick` accepts its class, returning what `pick` made of it;
    /// otherwise records `what` as expected.
    pub fn take<T>(
        &mut self,
        what: Expected,
        pick: impl Fn(Class) -> Option<T>,
    ) -> Option<Leaf<T>> {
        match self.peek().and_then(&pick) {
            Some(value) => {
                let span = self.span_of(self.pos);
                self.pos += 1;
                Some(Leaf { value, span })
            }
            None => {
                self.expect(what);
                None
            }
        }
    }

    /// Takes the next token if it is exactly `class`, returning its span.
    pub fn take_class(&mut self, what: Expected, class: Class) -> Option<Span> {
        self.take(what, |c| (c == class).then_some(()))
            .map(|leaf| leaf.span)
    }

    /// Like [`Cursor::take`], failing the rule when the token does not fit.
    pub fn need<T>(&mut self, what: Expected, pick: impl Fn(Class) -> Option<T>) -> Rule<Leaf<T>> {
        self.take(what, pick).ok_or(NoMatch)
    }

    /// Like [`Cursor::take_class`], failing the rule when the token does not fit.
    pub fn need_class(&mut self, what: Expected, class: Class) -> Rule<Span> {
        self.take_class(what, class).ok_or(NoMatch)
    }

    /// Runs `rule`; on failure puts the cursor back where it was (backtracking).
    pub fn attempt<T>(&mut self, rule: impl FnOnce(&mut Cursor<'t>) -> Rule<T>) -> Rule<T> {
        let start = self.pos;
        let result = rule(self);
        if result.is_err() {
            self.pos = start;
        }
        result
    }

    /// Runs an optional `rule`: `None` (and the cursor unchanged) when it does not match.
    pub fn optional<T>(&mut self, rule: impl FnOnce(&mut Cursor<'t>) -> Rule<T>) -> Option<T> {
        self.attempt(rule).ok()
    }

    /// `[ BETWEEN x ]`: an optional `hambetween` followed by a second value read by `second`
    /// (handshapes, directions, palm orientations and locations all take this form).
    pub fn between<T>(
        &mut self,
        second: impl FnOnce(&mut Cursor<'t>) -> Rule<T>,
    ) -> Option<Between<T>> {
        self.optional(|p| {
            let marker = p.need_class(BETWEEN, Class::Between)?;
            let second = second(p)?;
            Ok(Between { marker, second })
        })
    }

    /// The span of the token at a cursor position (an empty span after the last one).
    pub fn span_of(&self, pos: usize) -> Span {
        match self.tokens.get(pos) {
            Some(token) => Span::at(token.index),
            None => Span::new(self.end_index(), self.end_index()),
        }
    }

    /// The span from the token at `start` to the last token read.
    pub fn span_from(&self, start: usize) -> Span {
        if self.pos <= start {
            let at = self.span_of(start).start;
            return Span::new(at, at);
        }
        self.span_of(start).to(self.span_of(self.pos - 1))
    }

    fn end_index(&self) -> usize {
        self.tokens.last().map_or(0, |t| t.index + 1)
    }

    /// Moves the cursor (used by error recovery).
    pub fn skip_to(&mut self, pos: usize) {
        self.pos = pos.min(self.tokens.len());
    }

    /// Furthest position where a rule failed.
    pub fn furthest(&self) -> usize {
        self.furthest
    }

    /// Forgets the recorded expectations (after an error has been reported).
    pub fn reset_expectations(&mut self) {
        self.furthest = self.pos;
        self.expected.clear();
    }

    /// The diagnostic for the furthest failure: where, what was found, what would fit.
    pub fn error_at_furthest(&self) -> Diagnostic {
        let pos = self.furthest;
        let span = self.span_of(pos);
        let found = self.tokens.get(pos);
        let previous = pos.checked_sub(1).and_then(|p| self.tokens.get(p));
        let message = match self.unclosed_bracket(pos) {
            Some(open) => format!(
                "{} (symbol {}) is not closed{}",
                quoted(open),
                open.index + 1,
                found.map_or(String::new(), |f| format!(" before {}", quoted(f)))
            ),
            None => describe_failure(found, previous, &self.expected),
        };
        let expected: Vec<&str> = self.expected.iter().map(|e| e.what).collect();
        Diagnostic::error(span, message).expecting(expected)
    }
}

impl Cursor<'_> {
    /// The innermost bracket still open before `pos`, when the grammar wanted it closed there
    /// (a closing bracket or `hamplus` was among the expected symbols).
    fn unclosed_bracket(&self, pos: usize) -> Option<&Token> {
        let wants_close = self.expected.iter().any(|e| {
            e.what.starts_with("`hamparend`")
                || e.what.starts_with("`hamseqend`")
                || e.what.starts_with("`hamfusionend`")
                || e.what.starts_with("`hamplus`")
        });
        if !wants_close {
            return None;
        }
        let mut open = Vec::new();
        for token in &self.tokens[..pos.min(self.tokens.len())] {
            match token.class {
                Some(Class::ParBegin | Class::SeqBegin | Class::FusionBegin) => open.push(token),
                Some(Class::ParEnd | Class::SeqEnd | Class::FusionEnd) => {
                    open.pop();
                }
                _ => {}
            }
        }
        open.pop()
    }
}

/// A symbol as messages name it: `` `hamextfingeru` ``.
pub(super) fn quoted(token: &Token) -> String {
    format!("`{}`", token.name())
}

/// Builds the message for a failure from what was found, what came before, and what the
/// grammar expected.
fn describe_failure(
    found: Option<&Token>,
    previous: Option<&Token>,
    expected: &[Expected],
) -> String {
    let rule = expected.iter().find_map(|e| e.rule);
    let Some(found) = found else {
        return match rule {
            Some(rule) => format!("{rule}, but the sign ends here"),
            None => format!("the sign ends too early: expected {}", list(expected)),
        };
    };
    if let Some(specific) = previous.and_then(|p| repeated_role(found, p)) {
        return specific;
    }
    let what = quoted(found);
    match rule {
        Some(rule) => format!("{rule}; {what} cannot stand here"),
        None if expected.len() <= MAX_LISTED => match previous {
            Some(previous) => format!(
                "{what} cannot follow {}: expected {}",
                quoted(previous),
                list(expected)
            ),
            None => format!("{what} cannot stand here: expected {}", list(expected)),
        },
        None => match previous {
            Some(previous) => format!("{what} cannot follow {}", quoted(previous)),
            None => format!("{what} cannot stand here"),
        },
    }
}

/// Longest list of alternatives spelled out in a message (the full list is always in the
/// diagnostic's `expected`); longer lists read as noise.
const MAX_LISTED: usize = 3;

/// The common mistake of writing a value twice, explained specifically.
fn repeated_role(found: &Token, previous: &Token) -> Option<String> {
    let (Some(now), Some(before)) = (found.class, previous.class) else {
        return None;
    };
    if let (
        Class::BodySite(_) | Class::ArmSite(_) | Class::Side(_) | Class::Etc | Class::Behind,
        Class::Contact(kind @ (ContactKind::Interlock | ContactKind::Cross)),
    ) = (before, now)
    {
        return Some(format!(
            "{} is contact between the two hands and cannot follow a body site; a body \
             location takes `hamclose`, `hamtouch` or `hamarmextended`{}",
            quoted(found),
            if kind == ContactKind::Interlock {
                " (interlocking needs a site on the other hand)"
            } else {
                ""
            }
        ));
    }
    if let (Class::ParEnd, Class::ExtFinger(_) | Class::Palm(_)) = (before, now) {
        return Some(format!(
            "{} cannot follow `hamparend`: the orientation is either inside the brackets for each \
             hand, `( hand + hand )`, or after a bracket of handshapes only, `( shape + shape ) orientation`",
            quoted(found)
        ));
    }
    let what = match (before, now) {
        (Class::ExtFinger(_), Class::ExtFinger(_)) => {
            return Some(format!(
                "{} cannot follow {}: two extended-finger directions combine only as a cube \
                 corner (e.g. `hamextfingerol` `hamextfingeruo`); write `hambetween` for a \
                 direction in between",
                quoted(found),
                quoted(previous)
            ));
        }
        (Class::Bend(_), Class::Bend(_)) => "the bending",
        (Class::ThumbMod(_), Class::ThumbMod(_)) => "the thumb position",
        (Class::Palm(_), Class::Palm(_)) => "the palm orientation",
        (Class::Repeat(_), Class::Repeat(_)) => "the repetition (at most two repeat symbols)",
        (Class::Handshape(_), Class::Handshape(_)) => "the handshape",
        (Class::Side(_), Class::Side(_)) => "the side",
        (Class::Size(_), Class::Size(_)) => "the size",
        _ => return None,
    };
    Some(format!(
        "{} is given twice: {} already sets {what}",
        quoted(found),
        quoted(previous)
    ))
}

/// "a, b or c".
fn list(expected: &[Expected]) -> String {
    let names: Vec<&str> = expected.iter().map(|e| e.what).collect();
    match names.split_last() {
        None => "nothing more".to_string(),
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}
