//! Locations: sites on the body, head, arm and other hand, with sides, "between", contact,
//! co-reference, and two-handed constellations.

use super::{Between, Leaf, Split};
use crate::notation::diagnostic::Span;
use crate::notation::values::{ArmSite, BodySite, ContactKind, Digit, FingerPart, HandPart, Side};

/// A location of one hand (`loc1`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// `DIGIT hamcorefref`: the location tagged earlier with this digit.
    CorefRef(CorefMark),
    /// `hamneutralspace`, optionally `hamarmextended`.
    Neutral {
        /// Both symbols.
        span: Span,
        /// The `hamneutralspace` symbol.
        neutral: Span,
        /// Far from the body.
        arm_extended: Option<Span>,
    },
    /// A site on the head, trunk or arm.
    Body(BodyLocation),
    /// A site on the other hand.
    Hand(HandLocation),
}

impl Location {
    /// The symbols of the location.
    pub fn span(&self) -> Span {
        match self {
            Location::CorefRef(mark) => mark.span,
            Location::Neutral { span, .. } => *span,
            Location::Body(body) => body.span,
            Location::Hand(hand) => hand.span,
        }
    }
}

/// A digit with `hamcoreftag` (define a location) or `hamcorefref` (use it).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CorefMark {
    /// Both symbols.
    pub span: Span,
    /// The digit naming the location (gestural `def_locname` / `use_locname`, 1–5).
    pub digit: Leaf<Digit>,
    /// The tag or reference symbol.
    pub marker: Span,
}

/// A site on the body or arm with its qualifiers (`bodyarmloc` other than neutral space).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BodyLocation {
    /// All of it.
    pub span: Span,
    /// The site.
    pub site: Site,
    /// `hambetween` and a second site.
    pub between: Option<Between<Site>>,
    /// `hambehind`.
    pub behind: Option<Span>,
    /// Distance or contact with the site.
    pub contact: Option<Contact>,
}

/// A body-level or arm-level site.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Site {
    /// Head or trunk.
    Body(BodyLevel),
    /// Arm.
    Arm(ArmLevel),
}

impl Site {
    /// The symbols of the site.
    pub fn span(&self) -> Span {
        match self {
            Site::Body(site) => site.span,
            Site::Arm(site) => site.span,
        }
    }
}

/// A head or trunk site (`bodylevel`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BodyLevel {
    /// All of it.
    pub span: Span,
    /// Side written before the site.
    pub side_before: Option<Leaf<Side>>,
    /// The site.
    pub site: Leaf<BodySite>,
    /// Upper or lower part (only after eyes, lips, teeth).
    pub part: Option<Leaf<SitePart>>,
    /// `hametc`.
    pub etc: Option<Span>,
    /// Side written after the site.
    pub side_after: Option<Leaf<Side>>,
}

/// Upper or lower part of eyes, lips or teeth (gestural upper…/lower… sites).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SitePart {
    /// Written `hamdoublebent`.
    Upper,
    /// Written `hamdoublehooked`.
    Lower,
}

/// An arm site (`armlevel`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArmLevel {
    /// All of it.
    pub span: Span,
    /// Side written before the site.
    pub side_before: Option<Leaf<Side>>,
    /// The site.
    pub site: Leaf<ArmSite>,
    /// `hametc`.
    pub etc: Option<Span>,
    /// Palmar or dorsal side.
    pub surface: Option<Leaf<Surface>>,
    /// Side written after the site.
    pub side_after: Option<Leaf<Side>>,
}

/// The side of a hand or arm site selected by `hampalm`/`hamhandback` after it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Surface {
    /// Written `hampalm`: the palmar side.
    Palmar,
    /// Written `hamhandback`: the dorsal side.
    Dorsal,
}

/// A site on a hand (`handlevel`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HandLevel {
    /// All of it.
    pub span: Span,
    /// Side written before the site.
    pub side_before: Option<Leaf<Side>>,
    /// The site.
    pub site: HandSite,
    /// Palmar or dorsal side.
    pub surface: Option<Leaf<Surface>>,
    /// Side written after the site.
    pub side_after: Option<Leaf<Side>>,
}

/// What part of the hand (`handsite`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HandSite {
    /// A part of the hand as a whole (palm, back, wrist, …).
    Part(Leaf<HandPart>),
    /// A finger part, of the digits that follow (all fingers when none do).
    FingerPart {
        /// All of it.
        span: Span,
        /// The finger part.
        part: Leaf<FingerPart>,
        /// The digits.
        digits: Vec<Leaf<Digit>>,
    },
    /// One or more digits, optionally a part of them.
    Digits {
        /// All of it.
        span: Span,
        /// The digits (at least one).
        digits: Vec<Leaf<Digit>>,
        /// The finger part.
        part: Option<Leaf<FingerPart>>,
    },
}

/// A location on the other hand (`handloc`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HandLocation {
    /// All of it.
    pub span: Span,
    /// The site.
    pub site: HandLevel,
    /// `hambetween` and a second site.
    pub between: Option<Between<HandLevel>>,
    /// Distance or contact.
    pub contact: Option<Contact>,
}

/// Distance or contact with a site (`contactbody`, `contacthand`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Contact {
    /// One symbol: close, touch, interlock, cross, arm extended.
    Simple(Leaf<ContactKind>),
    /// `[ kind part ]`: which part of the moving hand makes the contact.
    Of(Box<ContactOf>),
}

/// `[ CONTACT site [between site] ]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ContactOf {
    /// From `hamseqbegin` to `hamseqend`.
    pub span: Span,
    /// The kind of contact.
    pub kind: Leaf<ContactKind>,
    /// The part of the moving hand (or arm).
    pub part: ContactPart,
    /// `hambetween` and a second part.
    pub between: Option<Between<ContactPart>>,
}

/// The part of the moving articulator that makes contact.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactPart {
    /// A hand site.
    Hand(HandLevel),
    /// An arm site.
    Arm(ArmLevel),
}

/// Location of a two-handed posture (`loc2`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location2 {
    /// One location (for the dominant hand, or both when symmetric).
    One(Box<Location>),
    /// `( loc + loc )`: dominant and non-dominant locations.
    Split(Box<Split<Location>>),
    /// The hands relative to each other, optionally placed somewhere.
    Constellation(Box<Constellation>),
}

/// Hands placed relative to each other (`constellation`, with the optional place of
/// `loc2only`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Constellation {
    /// All of it.
    pub span: Span,
    /// `( site of dominant hand + site of non-dominant hand )`, if written.
    pub sites: Option<Split<HandLocation>>,
    /// How the hands touch.
    pub contact: Contact,
    /// Where the pair is (neutral space or a body location).
    pub place: Option<Location>,
}
