//! Printing actions and repetitions.

use super::Printer;
use crate::notation::ast::*;
use crate::notation::tokens::Class;
use crate::notation::values::{DirectionFamily, Size};

impl Printer {
    pub(super) fn action(&mut self, a: &Action) {
        match &a.kind {
            ActionKind::Motion(m) => self.motion(m),
            ActionKind::Simultaneous(g) => self.group(g, Class::ParBegin, Class::ParEnd),
            ActionKind::Sequential(g) => self.group(g, Class::SeqBegin, Class::SeqEnd),
            ActionKind::Fusion(g) => self.group(g, Class::FusionBegin, Class::FusionEnd),
            ActionKind::NonManual(n) => self.nonmanual(n),
            ActionKind::Split(s) => {
                self.class(Class::ParBegin);
                for a in &s.dominant {
                    self.action(a);
                }
                self.class(Class::Plus);
                for a in &s.nondominant {
                    self.action(a);
                }
                self.class(Class::ParEnd);
            }
        }
        if let Some(t) = &a.target {
            self.location2(&t.location);
            if t.large.is_some() {
                self.push(Size::Large.code());
            }
        }
        if let Some(r) = &a.repetition {
            self.repetition(r);
        }
    }

    fn group(&mut self, g: &Group, open: Class, close: Class) {
        self.class(open);
        for a in &g.actions {
            self.action(a);
        }
        self.class(close);
    }

    pub(super) fn nonmanual(&mut self, n: &NonManual) {
        self.class(Class::SeqBegin);
        match &n.articulator {
            Site::Body(b) => self.body_level(b),
            Site::Arm(a) => self.arm_level(a),
        }
        self.action(&n.action);
        self.class(Class::SeqEnd);
    }

    fn motion(&mut self, m: &Motion) {
        match &m.kind {
            MotionKind::NoMotion(_) => self.class(Class::NoMotion),
            MotionKind::Straight(s) => self.straight(s),
            MotionKind::Circle(c) => self.circle(c),
            MotionKind::Cross { motion, size } => {
                self.push(motion.value.code());
                self.size(size);
            }
            MotionKind::Wrist { motion, size } => {
                self.push(motion.value.code());
                self.size(size);
            }
            MotionKind::Replacement(r) => self.replacement(r),
            MotionKind::FingerPlay { digits, .. } if digits.is_empty() => {
                self.class(Class::FingerPlay)
            }
            MotionKind::FingerPlay { digits, .. } => {
                self.class(Class::SeqBegin);
                for d in digits {
                    self.push(d.value.code());
                }
                self.class(Class::FingerPlay);
                self.class(Class::SeqEnd);
            }
        }
        if let Some(b) = &m.brushing {
            self.class(Class::SeqBegin);
            self.class(Class::Brushing);
            self.location(&b.location);
            self.class(Class::SeqEnd);
        }
        if let Some(tag) = &m.tag {
            self.coref(tag, Class::CorefTag);
        }
        for manner in &m.manner {
            self.push(manner.value.code());
        }
        if m.manner_large.is_some() {
            self.push(Size::Large.code());
        }
    }

    fn straight(&mut self, s: &Straight) {
        self.dir(DirectionFamily::Move, &s.direction);
        if let Some(b) = &s.between {
            self.class(Class::Between);
            self.dir(DirectionFamily::Move, &b.second);
        }
        self.size(&s.size);
        match &s.path {
            Some(PathShape::Arc { arcs, size }) => {
                for arc in arcs {
                    self.dir(DirectionFamily::Arc, arc);
                }
                self.size(size);
            }
            Some(PathShape::Zigzag {
                style,
                size,
                ellipse,
                size_change,
            }) => {
                self.push(style.value.code());
                self.size(size);
                if let Some(e) = ellipse {
                    self.push(e.value.code());
                }
                self.size_change(size_change);
            }
            None => {}
        }
    }

    fn size_change(&mut self, change: &Option<SizeChangeSpec>) {
        if let Some(c) = change {
            self.push(c.change.value.code());
            self.size(&c.size);
        }
    }

    fn circle(&mut self, c: &Circle) {
        self.dir(DirectionFamily::Circle, &c.axis);
        if let Some(b) = &c.between {
            self.class(Class::Between);
            self.dir(DirectionFamily::Circle, &b.second);
        }
        self.size(&c.size);
        if let Some(r) = &c.revolutions {
            if let Some(start) = &r.start {
                self.dir(DirectionFamily::Clock, start);
            }
            for _ in &r.full {
                self.class(Class::ClockFull);
            }
            if let Some(end) = &r.end {
                self.dir(DirectionFamily::Clock, end);
            }
        }
        if let Some(e) = &c.ellipse {
            self.push(e.direction.value.code());
            self.size(&e.size);
        }
        self.size_change(&c.size_change);
    }

    fn replacement(&mut self, r: &Replacement) {
        self.class(Class::Replace);
        if let Some(change) = &r.size_change {
            self.push(change.value.code());
        }
        if let Some(shape) = &r.shape {
            self.handshape(shape);
        }
        match &r.orientation {
            Some(ReplacementOrientation::Both(change)) => self.orientation_change(change),
            Some(ReplacementOrientation::Split(s)) => {
                self.class(Class::ParBegin);
                self.orientation_change(&s.dominant);
                self.class(Class::Plus);
                match &s.nondominant {
                    Some(change) => self.orientation_change(change),
                    None => self.class(Class::NoMotion),
                }
                self.class(Class::ParEnd);
            }
            None => {}
        }
    }

    fn orientation_change(&mut self, c: &OrientationChange) {
        if let Some(e) = &c.extended {
            self.extended(e);
        }
        if let Some(p) = &c.palm {
            self.palm(p);
        }
    }

    fn repetition(&mut self, r: &Repetition) {
        match &r.kind {
            Some(RepetitionKind::Simple { first, second, etc }) => {
                self.push(first.value.code());
                self.mark(*etc, Class::Etc);
                if let Some(second) = second {
                    self.push(second.value.code());
                }
            }
            Some(RepetitionKind::BaseShift {
                repeat,
                shift,
                size,
                size_change,
                ..
            }) => {
                self.class(Class::SeqBegin);
                self.push(repeat.value.code());
                self.dir(DirectionFamily::Move, shift);
                self.size(size);
                self.size_change(size_change);
                self.class(Class::SeqEnd);
            }
            Some(RepetitionKind::Random { ellipse, .. }) => {
                self.class(Class::SeqBegin);
                self.push(crate::notation::values::Repeat::FromStartSeveral.code());
                self.class(Class::Etc);
                self.push(ellipse.value.code());
                self.class(Class::SeqEnd);
            }
            None => {}
        }
        self.size_change(&r.size_change);
        for _ in &r.alternating {
            self.class(Class::Alternating);
        }
    }
}
