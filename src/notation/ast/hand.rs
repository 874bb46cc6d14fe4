//! Hand configuration: handshape (base form, thumb, bending, finger specification) and
//! orientation (extended-finger direction and palm orientation).

use super::{Between, Leaf, PerHand, Split};
use crate::notation::diagnostic::Span;
use crate::notation::values::{
    Bending, Digit, Direction, FingerPart, HandshapeForm, ThumbPosition,
};

/// The hands of a sign's initial posture.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Hands {
    /// One configuration (for one hand, or for both when the sign is symmetric), whose shape
    /// and orientation parts may each be split per hand.
    One(Box<TwoHandConfig>),
    /// `( hand + hand )`: complete configurations for the dominant and the non-dominant hand.
    Split(Box<Split<Hand>>),
}

impl Hands {
    /// True when anything is given per hand.
    pub fn is_split(&self) -> bool {
        match self {
            Hands::Split(_) => true,
            Hands::One(config) => {
                matches!(config.shape, PerHand::Split(_))
                    || matches!(config.orientation, Some(PerHandOrientation::Split(_)))
                    || matches!(
                        &config.orientation,
                        Some(PerHandOrientation::Parts(parts))
                            if matches!(parts.extended, PerHand::Split(_))
                                || matches!(parts.palm, PerHand::Split(_))
                    )
            }
        }
    }
}

/// `shape2 [orientation]`: a handshape and orientation, each possibly split per hand.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TwoHandConfig {
    /// All of it.
    pub span: Span,
    /// The handshape, or `( shape + shape )`.
    pub shape: PerHand<Handshape>,
    /// The orientation, if written.
    pub orientation: Option<PerHandOrientation>,
}

/// The orientation of a [`TwoHandConfig`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PerHandOrientation {
    /// Extended-finger direction then palm orientation, each possibly `( a + b )`.
    Parts(Box<OrientationParts>),
    /// `( ext palm + ext palm )`.
    Split(Box<Split<Orientation>>),
}

/// `ext2 palm2`: extended-finger direction then palm orientation, each possibly `( a + b )`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OrientationParts {
    /// Both parts.
    pub span: Span,
    /// Extended-finger direction.
    pub extended: PerHand<ExtendedFinger>,
    /// Palm orientation.
    pub palm: PerHand<Palm>,
}

/// One hand's configuration (`hand1`): a handshape and optionally its orientation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hand {
    /// All of it.
    pub span: Span,
    /// The handshape.
    pub shape: Handshape,
    /// Extended-finger direction and palm orientation, if written.
    pub orientation: Option<Orientation>,
}

/// Extended-finger direction followed by palm orientation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Orientation {
    /// Both parts.
    pub span: Span,
    /// Where the extended fingers point.
    pub extended: ExtendedFinger,
    /// Where the palm faces.
    pub palm: Palm,
}

/// A handshape (`shape1`): base form, optional "between" second form, finger specification.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Handshape {
    /// All of it.
    pub span: Span,
    /// The first (or only) form.
    pub base: BaseShape,
    /// `hambetween` and the second form: a shape in between the two.
    pub between: Option<Between<BaseShape>>,
    /// Selected fingers, per-digit bending, crossings, thumb specials.
    pub fingers: FingerSpec,
}

/// A base form with its modifiers (`base`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BaseShape {
    /// The form and its modifiers.
    pub span: Span,
    /// The handshape symbol.
    pub form: Leaf<ShapeForm>,
    /// `hametc`: approximately this shape.
    pub etc: Option<Span>,
    /// Thumb modifier.
    pub thumb: Option<Leaf<ThumbPosition>>,
    /// Bending of the selected fingers.
    pub bending: Option<Leaf<Bending>>,
}

/// What the handshape symbol of a [`BaseShape`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShapeForm {
    /// One of the 12 base handshapes.
    Form(HandshapeForm),
    /// `hamnondominant` as a placeholder: the non-dominant hand's current shape.
    Nondominant,
}

/// The finger specification after a handshape (`fingerspec`); empty when none is written.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FingerSpec {
    /// Fingers named as the selected (extended) ones, in writing order.
    pub selected: Vec<SelectedFinger>,
    /// Bending given for single digits.
    pub bendings: Vec<DigitBending>,
    /// Digits crossing or touching each other.
    pub contacts: Vec<DigitContact>,
    /// Where the thumb is, when it is special.
    pub thumb: Option<ThumbSpecial>,
}

impl FingerSpec {
    /// True when nothing is written.
    pub fn is_empty(&self) -> bool {
        self.selected.is_empty()
            && self.bendings.is_empty()
            && self.contacts.is_empty()
            && self.thumb.is_none()
    }
}

/// A selected finger, optionally marked as the one opposed to the thumb.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SelectedFinger {
    /// The finger and its mark.
    pub span: Span,
    /// The finger.
    pub finger: Leaf<Digit>,
    /// `hamlargemod` after it: this finger is opposed to the thumb (gestural `opposedfinger`).
    pub opposed: Option<Span>,
}

/// `DIGIT BEND`: one digit bent differently (gestural `bend1`…`bend5`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DigitBending {
    /// Both symbols.
    pub span: Span,
    /// The digit.
    pub digit: Leaf<Digit>,
    /// Its bending.
    pub bending: Leaf<Bending>,
}

/// `DIGIT FPART DIGIT`: two digits in contact at a finger part (finger crossing/contact).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DigitContact {
    /// All three symbols.
    pub span: Span,
    /// The first digit.
    pub first: Leaf<Digit>,
    /// Where they touch.
    pub part: Leaf<FingerPart>,
    /// The second digit.
    pub second: Leaf<Digit>,
}

/// Thumb specials at the end of a finger specification.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ThumbSpecial {
    /// `FINGER hambetween FINGER`: the thumb between these two fingers.
    BetweenFingers {
        /// All three symbols.
        span: Span,
        /// The first finger.
        first: Leaf<Digit>,
        /// The `hambetween` symbol.
        marker: Span,
        /// The second finger.
        second: Leaf<Digit>,
    },
    /// `hambetween` alone: the thumb between the fingers (gestural `thumbbetween`).
    Between(Span),
    /// `hamthumb`: the thumb enclosed by the fingers (gestural `thumbenclosed`).
    Enclosed(Span),
    /// A finger part: where the thumb touches the fingers (gestural `thumbcontact`).
    Contact(Leaf<FingerPart>),
}

/// An extended-finger direction (`ext1`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExtendedFinger {
    /// All of it.
    pub span: Span,
    /// The direction.
    pub direction: ExtDirection,
    /// `hambetween` and a second direction.
    pub between: Option<Between<ExtDirection>>,
    /// `hamorirelative`: relative to the movement path.
    pub relative: Option<Span>,
}

/// One extended-finger direction: one symbol, or two diagonal symbols naming a cube corner.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExtDirection {
    /// One or two symbols.
    pub span: Span,
    /// The first symbol.
    pub first: Leaf<Direction>,
    /// The second symbol of a corner combination (`hamextfingerol hamextfingeruo` = up, out,
    /// left).
    pub second: Option<Leaf<Direction>>,
}

impl ExtDirection {
    /// The direction written: one of the 26 (the corner for a two-symbol combination).
    pub fn direction(&self) -> Direction {
        match &self.second {
            Some(second) => self
                .first
                .value
                .corner(second.value)
                .unwrap_or(self.first.value),
            None => self.first.value,
        }
    }
}

/// A palm orientation (`palm1`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Palm {
    /// All of it.
    pub span: Span,
    /// Where the palm faces (one of 8 directions around the extended fingers).
    pub direction: Leaf<Direction>,
    /// `hambetween` and a second orientation.
    pub between: Option<Between<Leaf<Direction>>>,
    /// `hametc`: approximately.
    pub etc: Option<Span>,
    /// `hamorirelative`: relative to the movement path.
    pub relative: Option<Span>,
}
