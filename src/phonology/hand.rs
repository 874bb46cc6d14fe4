//! Hand configurations: what one `handconfig` element says about the shape and orientation of
//! a hand (or, inside `nonmanualconfig`/`nonman_motion`, which other articulator acts).
//!
//! Handconfigs are cumulative: one element may give the shape and the next the orientation,
//! and later attributes override earlier ones, so every field is optional here and
//! [`super::defaults`] says what an unset field means.

use super::direction::Direction;
use super::joints::{BendCode, ThumbCode};
use super::keyword::keyword_enum;
use super::unknown::UnknownAttributes;
use std::fmt;

keyword_enum! {
    /// The twelve HamNoSys base handshapes, plus `nondominant` ("the shape the other hand
    /// has", HamNoSys `hamnondominant` used as a handshape).
    pub enum Handshape {
        /// `hamfist`
        Fist = "fist",
        /// `hamflathand`
        Flat = "flat",
        /// `hamfinger2`: index extended.
        Finger2 = "finger2",
        /// `hamfinger23`: index and middle extended, together.
        Finger23 = "finger23",
        /// `hamfinger23spread`: index and middle extended, spread.
        Finger23Spread = "finger23spread",
        /// `hamfinger2345`: all four fingers extended and spread.
        Finger2345 = "finger2345",
        /// `hampinch12`: thumb and index pinched.
        Pinch12 = "pinch12",
        /// `hampinchall`: thumb and all fingers pinched.
        PinchAll = "pinchall",
        /// `hampinch12open`: thumb and index pinched, other fingers extended.
        Pinch12Open = "pinch12open",
        /// `hamcee12`: thumb and index form a C.
        Cee12 = "cee12",
        /// `hamceeall`: thumb and all fingers form a C.
        CeeAll = "ceeall",
        /// `hamceeopen`: thumb and index form a C, other fingers extended.
        Cee12Open = "cee12open",
        /// `hamnondominant` in handshape position: copy the non-dominant hand's shape.
        Nondominant = "nondominant",
    }
}

impl Handshape {
    /// True for the C shapes, whose thumb modifiers set the C's opening instead of the thumb.
    pub fn is_cee(self) -> bool {
        matches!(
            self,
            Handshape::Cee12 | Handshape::CeeAll | Handshape::Cee12Open
        )
    }
}

keyword_enum! {
    /// How wide a C handshape is opened (`ceeopening`).
    pub enum CeeOpening {
        /// `hamthumbacrossmod` on a C shape: thumb and fingers close together.
        Tight = "tight",
        /// `hamthumbopenmod` on a C shape: thumb and fingers wide apart.
        Slack = "slack",
    }
}

keyword_enum! {
    /// Parts of a finger (contact kinds, hand locations, thumb contact).
    pub enum FingerPart {
        /// `hamfingertip`
        Tip = "tip",
        /// `hamfingernail`
        Nail = "nail",
        /// `hamfingerpad`
        Pad = "pad",
        /// `hamfingermidjoint`
        MidJoint = "midjoint",
        /// `hamfingerbase`
        Base = "base",
        /// `hamfingerside`
        Side = "side",
    }
}

keyword_enum! {
    /// Order in which selected fingers act in succession (`successivefingers`).
    pub enum SuccessiveFingers {
        /// From the little finger towards the thumb.
        TowardsThumb = "towards_thumb",
        /// From the thumb side towards the little finger.
        TowardsPinky = "towards_pinky",
    }
}

/// A list of digits, 1 = thumb … 5 = little finger, in the order written ("23", "345").
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Digits(pub Vec<u8>);

/// Why a digit list could not be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("'{0}' is not a list of digits 1-5")]
pub struct DigitsError(pub String);

impl Digits {
    /// Reads "2", "345", …; every character must be 1–5 and the list must not be empty.
    pub fn parse(text: &str) -> Result<Digits, DigitsError> {
        if text.is_empty() {
            return Err(DigitsError(text.to_string()));
        }
        text.bytes()
            .map(|byte| match byte {
                b'1'..=b'5' => Ok(byte - b'0'),
                _ => Err(DigitsError(text.to_string())),
            })
            .collect::<Result<Vec<u8>, _>>()
            .map(Digits)
    }

    /// The digits, 1 = thumb.
    pub fn as_slice(&self) -> &[u8] {
        &self.0
    }
}

impl fmt::Display for Digits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for digit in &self.0 {
            write!(f, "{digit}")?;
        }
        Ok(())
    }
}

/// Where a thumb lies between the fingers (`thumbbetween`): between two named fingers
/// (HamNoSys `FINGER hambetween FINGER`, written `"23"`), or between the fingers without saying
/// which (a lone `hambetween` in the finger specification, written `"true"`).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum ThumbBetween {
    /// Between these fingers.
    Fingers(Digits),
    /// Between the selected fingers, unspecified.
    Unspecified,
}

impl ThumbBetween {
    /// Reads `"23"` or `"true"`.
    pub fn parse(text: &str) -> Result<ThumbBetween, DigitsError> {
        if text == "true" {
            Ok(ThumbBetween::Unspecified)
        } else {
            Digits::parse(text).map(ThumbBetween::Fingers)
        }
    }
}

impl fmt::Display for ThumbBetween {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ThumbBetween::Fingers(digits) => digits.fmt(f),
            ThumbBetween::Unspecified => f.write_str("true"),
        }
    }
}

/// One `handconfig` element: shape (with its "between" second shape), thumb, bending, finger
/// specials, and orientation. `None` means "not said here" (an earlier handconfig or the
/// defaults apply); flags are false unless the attribute says `true`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HandConfig {
    /// Base handshape.
    pub handshape: Option<Handshape>,
    /// Second shape of a "between" handshape (`hambetween`).
    pub second_handshape: Option<Handshape>,
    /// The shape is approximate (`approx_shape`).
    pub approx_shape: bool,
    /// Finger spread 0–2 (`splay`); HamNoSys has no symbol for it.
    pub splay: Option<f64>,
    /// Bending of all selected fingers.
    pub main_bend: Option<BendCode>,
    /// Bending of the second (between) shape.
    pub second_main_bend: Option<BendCode>,
    /// Thumb position.
    pub thumb_pos: Option<ThumbCode>,
    /// Thumb position of the second (between) shape.
    pub second_thumb_pos: Option<ThumbCode>,
    /// Opening of a C shape.
    pub cee_opening: Option<CeeOpening>,
    /// Opening of the second (between) C shape.
    pub second_cee_opening: Option<CeeOpening>,
    /// Fingers that are selected instead of the shape's own (`specialfingers`).
    pub special_fingers: Option<Digits>,
    /// Digits exempted from the shape (`exempteddigits`).
    pub exempted_digits: Option<Digits>,
    /// Per-digit bending, index 0 = thumb (`bend1`…`bend5`).
    pub digit_bends: [Option<BendCode>; 5],
    /// Two digits in contact (`contactpair`, e.g. "13").
    pub contact_pair: Option<Digits>,
    /// Which parts of the pair touch (`contactkind`).
    pub contact_kind: Option<FingerPart>,
    /// A second contacting pair.
    pub second_contact_pair: Option<Digits>,
    /// Which parts of the second pair touch.
    pub second_contact_kind: Option<FingerPart>,
    /// The thumb lies between fingers (`thumbbetween`).
    pub thumb_between: Option<ThumbBetween>,
    /// The thumb is enclosed by the fingers (`thumbenclosed`).
    pub thumb_enclosed: bool,
    /// Part of the thumb in contact with the fingers (`thumbcontact`).
    pub thumb_contact: Option<FingerPart>,
    /// Finger opposed to the thumb (`opposedfinger`, HamNoSys finger + `hamlargemod`).
    pub opposed_finger: Option<Digits>,
    /// Fingers act one after the other (`successivefingers`).
    pub successive_fingers: Option<SuccessiveFingers>,
    /// Extended-finger direction (`extfidir`).
    pub ext_finger_dir: Option<Direction>,
    /// Second extended-finger direction: the hand points between the two.
    pub second_ext_finger_dir: Option<Direction>,
    /// The direction is absolute, not relative to the dominant side (`abs_extfidir`).
    pub abs_ext_finger_dir: bool,
    /// The direction is relative to the movement or the other hand (`rel_extfidir`,
    /// HamNoSys `hamorirelative`).
    pub rel_ext_finger_dir: bool,
    /// The direction is approximate (`approx_extfidir`).
    pub approx_ext_finger_dir: bool,
    /// Palm orientation (`palmor`).
    pub palm_dir: Option<Direction>,
    /// Second palm orientation: between the two.
    pub second_palm_dir: Option<Direction>,
    /// The palm orientation is absolute (`abs_palmor`).
    pub abs_palm_dir: bool,
    /// The palm orientation is relative (`rel_palmor`).
    pub rel_palm_dir: bool,
    /// The palm orientation is approximate (`approx_palmor`, HamNoSys `hametc`).
    pub approx_palm_dir: bool,
    /// The articulator when this is not a hand (`bodypart`, in non-manual configurations).
    pub body_part: Option<String>,
    /// Side of that articulator (`side`).
    pub side: Option<String>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// Invokes `$apply!` with the optional fields that describe the handshape (not its
/// orientation or what articulates): the list [`HandConfig::overlay`] and
/// [`HandConfig::take_shape_of`] share, so a new shape attribute is added once.
macro_rules! shape_options {
    ($apply:ident) => {
        $apply!(
            handshape,
            second_handshape,
            splay,
            main_bend,
            second_main_bend,
            thumb_pos,
            second_thumb_pos,
            cee_opening,
            second_cee_opening,
            special_fingers,
            exempted_digits,
            contact_pair,
            contact_kind,
            second_contact_pair,
            second_contact_kind,
            thumb_between,
            thumb_contact,
            opposed_finger,
            successive_fingers
        )
    };
}

impl HandConfig {
    /// True when nothing at all is said (an empty `<handconfig/>`).
    pub fn is_empty(&self) -> bool {
        *self == HandConfig::default()
    }

    /// Applies `later` on top of `self`: every field `later` sets wins, flags accumulate.
    /// This is how consecutive handconfig elements combine.
    pub fn overlay(&mut self, later: &HandConfig) {
        macro_rules! take {
            ($($field:ident),*) => {$(
                if later.$field.is_some() { self.$field = later.$field.clone(); }
            )*};
        }
        shape_options!(take);
        take!(
            ext_finger_dir,
            second_ext_finger_dir,
            palm_dir,
            second_palm_dir,
            body_part,
            side
        );
        for (mine, theirs) in self.digit_bends.iter_mut().zip(later.digit_bends) {
            if theirs.is_some() {
                *mine = theirs;
            }
        }
        self.approx_shape |= later.approx_shape;
        self.thumb_enclosed |= later.thumb_enclosed;
        self.abs_ext_finger_dir |= later.abs_ext_finger_dir;
        self.rel_ext_finger_dir |= later.rel_ext_finger_dir;
        self.approx_ext_finger_dir |= later.approx_ext_finger_dir;
        self.abs_palm_dir |= later.abs_palm_dir;
        self.rel_palm_dir |= later.rel_palm_dir;
        self.approx_palm_dir |= later.approx_palm_dir;
        self.unknown.0.extend(later.unknown.0.iter().cloned());
    }
}

impl HandConfig {
    /// Takes the handshape of `other` with every modifier of it (bends, thumb, selected
    /// and exempted fingers, digit contacts, splay, opening), unset ones included: a new
    /// handshape is a whole handshape, so nothing of the old one's modifiers carries over
    /// (NGT IETS: a pinch with the thumb's pad touching, then a fist).
    pub fn take_shape_of(&mut self, other: &HandConfig) {
        macro_rules! copy {
            ($($field:ident),*) => {$( self.$field = other.$field.clone(); )*};
        }
        shape_options!(copy);
        copy!(approx_shape, digit_bends, thumb_enclosed);
    }
}

/// One step of a posture's hand description: either for the hands together (one hand, or
/// both hands under symmetry) or split between the dominant and non-dominant hand
/// (`split_handconfig`).
#[derive(Clone, Debug, PartialEq)]
pub enum HandConfigStep {
    /// A `handconfig` that applies to the hand(s) the sign uses.
    Shared(Box<HandConfig>),
    /// A `split_handconfig`: dominant first, then non-dominant.
    Split {
        /// What the dominant hand does.
        dominant: Box<HandConfig>,
        /// What the non-dominant hand does.
        nondominant: Box<HandConfig>,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_handshape_takes_its_own_modifiers_and_keeps_the_orientation() {
        let mut pinch = HandConfig {
            handshape: Some(Handshape::Pinch12),
            thumb_contact: Some(FingerPart::Pad),
            main_bend: Some(BendCode::from_units([4, 0, 0])),
            second_handshape: Some(Handshape::Flat),
            palm_dir: Some(Direction::parse("l").unwrap()),
            ..HandConfig::default()
        };
        let fist = HandConfig {
            handshape: Some(Handshape::Fist),
            ..HandConfig::default()
        };
        pinch.take_shape_of(&fist);
        assert_eq!(pinch.handshape, Some(Handshape::Fist));
        assert_eq!(
            (pinch.thumb_contact, pinch.main_bend, pinch.second_handshape),
            (None, None, None)
        );
        assert_eq!(pinch.palm_dir, Some(Direction::parse("l").unwrap()));
    }
}
