//! Printing locations.

use super::Printer;
use crate::notation::ast::*;
use crate::notation::tokens::Class;
use crate::notation::values::{Bending, HandPart};

impl Printer {
    pub(super) fn location2(&mut self, l: &Location2) {
        match l {
            Location2::One(l) => self.location(l),
            Location2::Split(s) => self.split(s, Self::location),
            Location2::Constellation(c) => self.constellation(c),
        }
    }

    pub(super) fn constellation(&mut self, c: &Constellation) {
        if let Some(sites) = &c.sites {
            self.split(sites, Self::hand_location);
        }
        self.contact(&c.contact);
        if let Some(place) = &c.place {
            self.location(place);
        }
    }

    pub(super) fn location(&mut self, l: &Location) {
        match l {
            Location::CorefRef(mark) => self.coref(mark, Class::CorefRef),
            Location::Neutral { arm_extended, .. } => {
                self.class(Class::NeutralSpace);
                if arm_extended.is_some() {
                    self.push(crate::notation::values::ContactKind::ArmExtended.code());
                }
            }
            Location::Body(b) => {
                self.site(&b.site);
                if let Some(between) = &b.between {
                    self.class(Class::Between);
                    self.site(&between.second);
                }
                self.mark(b.behind, Class::Behind);
                if let Some(c) = &b.contact {
                    self.contact(c);
                }
            }
            Location::Hand(h) => self.hand_location(h),
        }
    }

    pub(super) fn coref(&mut self, mark: &CorefMark, class: Class) {
        self.push(mark.digit.value.code());
        self.class(class);
    }

    fn site(&mut self, site: &Site) {
        match site {
            Site::Body(b) => self.body_level(b),
            Site::Arm(a) => self.arm_level(a),
        }
    }

    pub(super) fn body_level(&mut self, b: &BodyLevel) {
        self.side(&b.side_before);
        self.push(b.site.value.code());
        if let Some(part) = &b.part {
            self.push(match part.value {
                SitePart::Upper => Bending::DoubleBent.code(),
                SitePart::Lower => Bending::DoubleHooked.code(),
            });
        }
        self.mark(b.etc, Class::Etc);
        self.side(&b.side_after);
    }

    pub(super) fn arm_level(&mut self, a: &ArmLevel) {
        self.side(&a.side_before);
        self.push(a.site.value.code());
        self.mark(a.etc, Class::Etc);
        self.surface(&a.surface);
        self.side(&a.side_after);
    }

    fn side(&mut self, side: &Option<Leaf<crate::notation::values::Side>>) {
        if let Some(s) = side {
            self.push(s.value.code());
        }
    }

    fn surface(&mut self, surface: &Option<Leaf<Surface>>) {
        if let Some(s) = surface {
            self.push(match s.value {
                Surface::Palmar => HandPart::Palm.code(),
                Surface::Dorsal => HandPart::HandBack.code(),
            });
        }
    }

    fn hand_level(&mut self, h: &HandLevel) {
        self.side(&h.side_before);
        match &h.site {
            HandSite::Part(part) => self.push(part.value.code()),
            HandSite::FingerPart { part, digits, .. } => {
                self.push(part.value.code());
                for d in digits {
                    self.push(d.value.code());
                }
            }
            HandSite::Digits { digits, part, .. } => {
                for d in digits {
                    self.push(d.value.code());
                }
                if let Some(part) = part {
                    self.push(part.value.code());
                }
            }
        }
        self.surface(&h.surface);
        self.side(&h.side_after);
    }

    fn hand_location(&mut self, h: &HandLocation) {
        self.hand_level(&h.site);
        if let Some(b) = &h.between {
            self.class(Class::Between);
            self.hand_level(&b.second);
        }
        if let Some(c) = &h.contact {
            self.contact(c);
        }
    }

    fn contact(&mut self, c: &Contact) {
        match c {
            Contact::Simple(kind) => self.push(kind.value.code()),
            Contact::Of(of) => {
                self.class(Class::SeqBegin);
                self.push(of.kind.value.code());
                self.contact_part(&of.part);
                if let Some(b) = &of.between {
                    self.class(Class::Between);
                    self.contact_part(&b.second);
                }
                self.class(Class::SeqEnd);
            }
        }
    }

    fn contact_part(&mut self, part: &ContactPart) {
        match part {
            ContactPart::Hand(h) => self.hand_level(h),
            ContactPart::Arm(a) => self.arm_level(a),
        }
    }
}
