//! The printer: AST → HamNoSys string. For every string that parses without error,
//! `print(&parse(s)) == s`: the AST keeps every symbol, and the symbols set aside by the parser
//! are put back at their positions.

use super::ast::*;
use super::parse::Parsed;
use super::tokens::{Class, Token};
use super::values::{Bending, Digit, DirectionFamily, Size, code_of};

mod action;
mod location;

/// The HamNoSys string of a parse result. A result with errors has no complete AST, so its
/// tokens are written as they came (nothing is lost either way).
pub fn print(parsed: &Parsed) -> String {
    if !parsed.is_ok() {
        return parsed.tokens.iter().map(|t| t.code).collect();
    }
    let grammar: Vec<char> = print_signs(&parsed.signs).chars().collect();
    merge(&grammar, &parsed.extra)
}

/// The HamNoSys string of signs joined by `hamplus`.
pub fn print_signs(signs: &[Sign]) -> String {
    let mut out = Printer::default();
    for (i, sign) in signs.iter().enumerate() {
        if i > 0 {
            out.class(Class::Plus);
        }
        out.sign(sign);
    }
    out.text
}

/// The HamNoSys string of one sign.
pub fn print_sign(sign: &Sign) -> String {
    let mut out = Printer::default();
    out.sign(sign);
    out.text
}

/// Puts the set-aside symbols back at their original positions among the grammar's.
fn merge(grammar: &[char], extra: &[Token]) -> String {
    let mut out = String::with_capacity(grammar.len() + extra.len());
    let mut next = grammar.iter();
    let mut extra = extra.iter().peekable();
    let mut index = 0;
    loop {
        if let Some(token) = extra.next_if(|t| t.index == index) {
            out.push(token.code);
        } else if let Some(&c) = next.next() {
            out.push(c);
        } else if let Some(token) = extra.next() {
            out.push(token.code);
        } else {
            return out;
        }
        index += 1;
    }
}

/// The character of a class without a value (brackets, markers).
fn class_code(class: Class) -> char {
    code_of(match class {
        Class::Plus => "hamplus",
        Class::ParBegin => "hamparbegin",
        Class::ParEnd => "hamparend",
        Class::SeqBegin => "hamseqbegin",
        Class::SeqEnd => "hamseqend",
        Class::FusionBegin => "hamfusionbegin",
        Class::FusionEnd => "hamfusionend",
        Class::Between => "hambetween",
        Class::Etc => "hametc",
        Class::OriRelative => "hamorirelative",
        Class::NoMotion => "hamnomotion",
        Class::Nondominant => "hamnondominant",
        Class::NonIpsi => "hamnonipsi",
        Class::Alternating => "hamalternatingmotion",
        Class::NeutralSpace => "hamneutralspace",
        Class::CorefTag => "hamcoreftag",
        Class::CorefRef => "hamcorefref",
        Class::Behind => "hambehind",
        Class::Brushing => "hambrushing",
        Class::Replace => "hamreplace",
        Class::FingerPlay => "hamfingerplay",
        Class::ClockFull => "hamclockfull",
        _ => "",
    })
}

/// Writes AST nodes in the grammar's order.
#[derive(Default)]
struct Printer {
    text: String,
}

impl Printer {
    pub(super) fn push(&mut self, c: char) {
        self.text.push(c);
    }

    pub(super) fn class(&mut self, class: Class) {
        self.push(class_code(class));
    }

    pub(super) fn mark(&mut self, present: Option<impl Sized>, class: Class) {
        if present.is_some() {
            self.class(class);
        }
    }

    pub(super) fn dir(&mut self, family: DirectionFamily, leaf: &Leaf<super::values::Direction>) {
        self.push(family.code(leaf.value));
    }

    pub(super) fn size(&mut self, size: &Option<Leaf<Size>>) {
        if let Some(s) = size {
            self.push(s.value.code());
        }
    }

    fn sign(&mut self, sign: &Sign) {
        self.mark(sign.hold_over, Class::NoMotion);
        self.mark(sign.nondominant, Class::Nondominant);
        if let Some(symmetry) = &sign.symmetry {
            self.symmetry(symmetry);
        }
        for unit in &sign.config.nonmanual {
            self.nonmanual(unit);
        }
        match &sign.config.posture {
            Posture::Hands { hands, location } => {
                self.hands(hands);
                if let Some(location) = location {
                    self.location2(location);
                }
            }
            Posture::HandWithLocations(h) => {
                self.class(Class::ParBegin);
                self.hand(&h.hand);
                if let Some(l) = &h.dominant {
                    self.location(l);
                }
                self.class(Class::Plus);
                if let Some(l) = &h.nondominant {
                    self.location(l);
                }
                self.class(Class::ParEnd);
            }
        }
        for action in &sign.actions {
            self.action(action);
        }
    }

    fn symmetry(&mut self, s: &Symmetry) {
        self.push(s.operator.value.code());
        for axis in &s.axes {
            self.push(match axis.value {
                SymmetryAxis::OutIn => Bending::Straight.code(),
                SymmetryAxis::UpDown => Size::Large.code(),
            });
        }
        self.mark(s.alternating, Class::Alternating);
        self.mark(s.non_ipsi, Class::NonIpsi);
    }

    pub(super) fn split<T>(&mut self, s: &Split<T>, mut half: impl FnMut(&mut Self, &T)) {
        self.class(Class::ParBegin);
        half(self, &s.dominant);
        self.class(Class::Plus);
        half(self, &s.nondominant);
        self.class(Class::ParEnd);
    }

    fn per_hand<T>(&mut self, value: &PerHand<T>, mut one: impl FnMut(&mut Self, &T)) {
        match value {
            PerHand::Both(v) => one(self, v),
            PerHand::Split(s) => self.split(s, one),
        }
    }

    fn hands(&mut self, hands: &Hands) {
        match hands {
            Hands::One(config) => {
                self.per_hand(&config.shape, Self::handshape);
                match &config.orientation {
                    Some(PerHandOrientation::Parts(parts)) => {
                        self.per_hand(&parts.extended, Self::extended);
                        self.per_hand(&parts.palm, Self::palm);
                    }
                    Some(PerHandOrientation::Split(s)) => self.split(s, Self::orientation),
                    None => {}
                }
            }
            Hands::Split(s) => self.split(s, Self::hand),
        }
    }

    pub(super) fn hand(&mut self, hand: &Hand) {
        self.handshape(&hand.shape);
        if let Some(o) = &hand.orientation {
            self.orientation(o);
        }
    }

    fn orientation(&mut self, o: &Orientation) {
        self.extended(&o.extended);
        self.palm(&o.palm);
    }

    pub(super) fn handshape(&mut self, shape: &Handshape) {
        self.base(&shape.base);
        if let Some(b) = &shape.between {
            self.class(Class::Between);
            self.base(&b.second);
        }
        let f = &shape.fingers;
        for s in &f.selected {
            self.push(s.finger.value.code());
            if s.opposed.is_some() {
                self.push(Size::Large.code());
            }
        }
        for b in &f.bendings {
            self.push(b.digit.value.code());
            self.push(b.bending.value.code());
        }
        for c in &f.contacts {
            self.push(c.first.value.code());
            self.push(c.part.value.code());
            self.push(c.second.value.code());
        }
        match &f.thumb {
            Some(ThumbSpecial::BetweenFingers { first, second, .. }) => {
                self.push(first.value.code());
                self.class(Class::Between);
                self.push(second.value.code());
            }
            Some(ThumbSpecial::Between(_)) => self.class(Class::Between),
            Some(ThumbSpecial::Enclosed(_)) => self.push(Digit::Thumb.code()),
            Some(ThumbSpecial::Contact(part)) => self.push(part.value.code()),
            None => {}
        }
    }

    fn base(&mut self, base: &BaseShape) {
        match base.form.value {
            ShapeForm::Form(form) => self.push(form.code()),
            ShapeForm::Nondominant => self.class(Class::Nondominant),
        }
        self.mark(base.etc, Class::Etc);
        let thumb = base.thumb.map(|t| (t.span.start, t.value.code()));
        let bending = base.bending.map(|b| (b.span.start, b.value.code()));
        let mut modifiers: Vec<(usize, char)> = thumb.into_iter().chain(bending).collect();
        // Both orders are written; the spans say which one this sign used.
        modifiers.sort_by_key(|&(start, _)| start);
        for (_, c) in modifiers {
            self.push(c);
        }
    }

    pub(super) fn extended(&mut self, e: &ExtendedFinger) {
        self.ext_dir(&e.direction);
        if let Some(b) = &e.between {
            self.class(Class::Between);
            self.ext_dir(&b.second);
        }
        self.mark(e.relative, Class::OriRelative);
    }

    fn ext_dir(&mut self, d: &ExtDirection) {
        self.dir(DirectionFamily::ExtendedFinger, &d.first);
        if let Some(second) = &d.second {
            self.dir(DirectionFamily::ExtendedFinger, second);
        }
    }

    pub(super) fn palm(&mut self, p: &Palm) {
        self.dir(DirectionFamily::Palm, &p.direction);
        if let Some(b) = &p.between {
            self.class(Class::Between);
            self.dir(DirectionFamily::Palm, &b.second);
        }
        self.mark(p.etc, Class::Etc);
        self.mark(p.relative, Class::OriRelative);
    }
}
