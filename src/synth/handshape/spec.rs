//! What a handshape says, in the phonology's terms (gestural SiGML `handconfig`: base form,
//! thumb position, bending codes, selected fingers, splay, cee opening), gathered into the one
//! request the solver takes.

use thiserror::Error;

use super::tables::selected_fingers;
use crate::phonology::{
    BendCode, CeeOpening, Digits, FingerPart, HandConfig, Handshape, ThumbBetween, ThumbCode,
};

/// The twelve base forms a hand can take (every [`Handshape`] except `nondominant`, which
/// names a hand, not a shape), in HamNoSys symbol order.
pub const BASE_FORMS: [Handshape; 12] = [
    Handshape::Fist,
    Handshape::Flat,
    Handshape::Finger2,
    Handshape::Finger23,
    Handshape::Finger23Spread,
    Handshape::Finger2345,
    Handshape::Pinch12,
    Handshape::PinchAll,
    Handshape::Pinch12Open,
    Handshape::Cee12,
    Handshape::CeeAll,
    Handshape::Cee12Open,
];

/// Largest gestural `splay` value (0–2).
const MAX_SPLAY: f32 = 2.0;

/// A complete handshape request.
#[derive(Debug, Clone, PartialEq)]
pub struct HandshapeSpec {
    /// The base form (one of [`BASE_FORMS`]).
    pub base: Handshape,
    /// Thumb position (away, across); `None` = the base form's own.
    pub thumb: Option<ThumbCode>,
    /// Bending of the selected fingers (`mainbend`).
    pub bend: Option<BendCode>,
    /// Per-digit bending (`bend1` … `bend5`; index 0 = thumb), overriding `bend`.
    pub digit_bends: [Option<BendCode>; 5],
    /// Which of fingers 2–5 are selected (extended), overriding the base form.
    pub selected: Option<[bool; 4]>,
    /// Splay 0–2 of the extended fingers; `None` = the base form's own.
    pub splay: Option<f32>,
    /// Opening of a cee shape; `None` = the unmarked opening.
    pub cee_opening: Option<CeeOpening>,
    /// Which of fingers 2–5 meet the thumb in a pinch or cee when the notation says
    /// (`specialfingers` or `opposedfinger` on a pinch or cee base form); `None` = the base
    /// form's own (the index, or all four).
    pub opposing: Option<[bool; 4]>,
    /// Fingers 2–5 the main bend leaves as the base form has them (`exempteddigits`; the
    /// main bend never bends the thumb, so a thumb listed there changes nothing).
    pub exempted: [bool; 4],
    /// Digits in contact (`contactpair` + `contactkind`, and the second pair).
    pub contacts: [Option<DigitContact>; 2],
    /// The thumb lies across the palm under the fingers (`thumbenclosed`).
    pub thumb_enclosed: bool,
    /// The part of the thumb that touches in a pinch or a digit contact (`thumbcontact`);
    /// `None` = its tip.
    pub thumb_part: Option<FingerPart>,
    /// The two fingers (0 = index … 3 = little) the thumb pokes out between
    /// (`thumbbetween`; unspecified: the first two selected fingers, else index and middle).
    pub thumb_between: Option<(usize, usize)>,
}

/// Two digits touching (`contactpair="13" contactkind="midjoint"`: the thumb at the middle
/// finger's middle joint; `"23"` with `nail`: the index crossed over the middle finger's
/// back). Digits are numbered 1 (thumb) to 5 (little finger).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct DigitContact {
    /// The first digit of the pair.
    pub first: u8,
    /// The second digit.
    pub second: u8,
    /// Which part touches: of the finger the thumb touches, or, for two fingers, the part
    /// of the second that the first lies on.
    pub part: FingerPart,
}

impl DigitContact {
    /// The contact a pair of digits and a part make; `None` unless the pair is two different
    /// digits 1–5 (the reader already refuses other digits; a pair like "22" names nothing).
    pub fn of(pair: &Digits, part: Option<FingerPart>) -> Option<DigitContact> {
        match pair.0[..] {
            [first, second]
                if first != second && (1..=5).contains(&first) && (1..=5).contains(&second) =>
            {
                Some(DigitContact {
                    first,
                    second,
                    part: part.unwrap_or(FingerPart::Tip),
                })
            }
            _ => None,
        }
    }

    /// The finger (0 = index … 3 = little) the thumb touches, when one of the pair is the
    /// thumb.
    pub fn thumb_to(&self) -> Option<usize> {
        match (self.first, self.second) {
            (1, f) | (f, 1) => Some(usize::from(f) - 2),
            _ => None,
        }
    }

    /// The two fingers (0 = index … 3 = little), when neither is the thumb.
    pub fn fingers(&self) -> Option<(usize, usize)> {
        (self.first != 1 && self.second != 1)
            .then(|| (usize::from(self.first) - 2, usize::from(self.second) - 2))
    }
}

/// The two fingers a `thumbbetween` names: the two listed, else the first two selected, else
/// index and middle. `None` for a list that does not name two fingers 2–5.
pub fn fingers_between(between: &ThumbBetween, selected: [bool; 4]) -> Option<(usize, usize)> {
    match between {
        ThumbBetween::Fingers(digits) => match digits.0[..] {
            [a, b] if a != b && (2..=5).contains(&a) && (2..=5).contains(&b) => {
                Some((usize::from(a.min(b)) - 2, usize::from(a.max(b)) - 2))
            }
            _ => None,
        },
        ThumbBetween::Unspecified => {
            let mut chosen = (0..4).filter(|&i| selected[i]);
            match (chosen.next(), chosen.next()) {
                (Some(a), Some(b)) => Some((a, b)),
                _ => Some((0, 1)),
            }
        }
    }
}

/// Fingers 2–5 of a digit list, as flags; the thumb (1) is left out.
fn finger_flags(digits: &Digits) -> [bool; 4] {
    let mut flags = [false; 4];
    for d in &digits.0 {
        if (2..=5).contains(d) {
            flags[usize::from(*d) - 2] = true;
        }
    }
    flags
}

impl HandshapeSpec {
    /// The plain base form.
    pub fn base(base: Handshape) -> Self {
        HandshapeSpec {
            base,
            thumb: None,
            bend: None,
            digit_bends: [None; 5],
            selected: None,
            splay: None,
            cee_opening: None,
            opposing: None,
            exempted: [false; 4],
            contacts: [None; 2],
            thumb_enclosed: false,
            thumb_part: None,
            thumb_between: None,
        }
    }

    /// The request a (combined) `handconfig` makes. `specialfingers` selects fingers 2–5;
    /// a thumb listed there is ignored here (the thumb's place comes from `thumbpos`). On a
    /// pinch or cee of one finger (`pinch12`, `cee12` and their open forms) the fingers listed
    /// are those that meet the thumb instead of the index, as UEA's HamNoSys-to-SiGML
    /// translation writes "the pinch of thumb and middle finger" (NGT P: `pinch12open`,
    /// `specialfingers="3"`); `opposedfinger` names them too.
    pub fn from_config(config: &HandConfig) -> Result<Self, HandshapeError> {
        let base = config.handshape.ok_or(HandshapeError::NoHandshape)?;
        if base == Handshape::Nondominant {
            return Err(HandshapeError::NotAShape);
        }
        let one_finger_pinch = matches!(
            base,
            Handshape::Pinch12 | Handshape::Pinch12Open | Handshape::Cee12 | Handshape::Cee12Open
        );
        let special = config.special_fingers.as_ref().map(finger_flags);
        let opposed = config.opposed_finger.as_ref().map(finger_flags);
        let (selected, opposing) = if one_finger_pinch {
            (None, opposed.or(special).filter(|f| f.contains(&true)))
        } else {
            (special, None)
        };
        let splay = config.splay.map(|s| s as f32);
        if let Some(s) = splay
            && !(0.0..=MAX_SPLAY).contains(&s)
        {
            return Err(HandshapeError::BadSplay(s));
        }
        Ok(HandshapeSpec {
            base,
            thumb: config.thumb_pos,
            bend: config.main_bend,
            digit_bends: config.digit_bends,
            selected,
            splay,
            cee_opening: config.cee_opening,
            opposing,
            exempted: config
                .exempted_digits
                .as_ref()
                .map_or([false; 4], finger_flags),
            contacts: [
                (&config.contact_pair, config.contact_kind),
                (&config.second_contact_pair, config.second_contact_kind),
            ]
            .map(|(pair, part)| pair.as_ref().and_then(|p| DigitContact::of(p, part))),
            thumb_enclosed: config.thumb_enclosed,
            thumb_part: config.thumb_contact,
            thumb_between: config.thumb_between.as_ref().and_then(|between| {
                fingers_between(between, selected.unwrap_or(selected_fingers(base)))
            }),
        })
    }
}

/// Why a handshape request was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HandshapeError {
    /// The hand configuration names no handshape at all.
    #[error("the hand configuration gives no handshape")]
    NoHandshape,
    /// `nondominant` names the other hand, it is not a shape to pose.
    #[error("\"nondominant\" names the other hand, not a handshape to pose")]
    NotAShape,
    /// Splay outside 0–2.
    #[error("splay {0} is outside 0–2")]
    BadSplay(f32),
    /// The hand geometry cannot be posed.
    #[error(transparent)]
    Geometry(#[from] super::geometry::HandGeometryError),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::phonology::Digits;

    #[test]
    fn a_handconfig_becomes_a_request() {
        let config = HandConfig {
            handshape: Some(Handshape::Finger2),
            special_fingers: Some(Digits(vec![2, 5])),
            splay: Some(1.0),
            ..HandConfig::default()
        };
        let spec = HandshapeSpec::from_config(&config).unwrap();
        assert_eq!(spec.selected, Some([true, false, false, true]));
        assert_eq!(spec.splay, Some(1.0));
    }

    #[test]
    fn a_pinchs_fingers_and_digit_contacts_are_read_from_the_config() {
        // NGT P: the fingers listed on a one-finger pinch are the thumb's partners.
        let p = HandConfig {
            handshape: Some(Handshape::Pinch12Open),
            special_fingers: Some(Digits(vec![3])),
            exempted_digits: Some(Digits(vec![1, 2])),
            ..HandConfig::default()
        };
        let spec = HandshapeSpec::from_config(&p).unwrap();
        assert_eq!(spec.opposing, Some([false, true, false, false]));
        assert_eq!(spec.selected, None);
        assert_eq!(spec.exempted, [true, false, false, false]);
        // An opposed finger names the partner too; on a flat hand the listed fingers are
        // the selected ones, as before.
        let opposed = HandConfig {
            opposed_finger: Some(Digits(vec![4])),
            ..p.clone()
        };
        let spec = HandshapeSpec::from_config(&opposed).unwrap();
        assert_eq!(spec.opposing, Some([false, false, true, false]));
        let flat = HandConfig {
            handshape: Some(Handshape::Flat),
            ..p
        };
        let spec = HandshapeSpec::from_config(&flat).unwrap();
        assert_eq!(
            (spec.opposing, spec.selected),
            (None, Some([false, true, false, false]))
        );
        // NGT K: "13" midjoint; a pair like "22" names no contact.
        let k = HandConfig {
            handshape: Some(Handshape::Finger23Spread),
            contact_pair: Some(Digits(vec![1, 3])),
            contact_kind: Some(FingerPart::MidJoint),
            second_contact_pair: Some(Digits(vec![2, 2])),
            ..HandConfig::default()
        };
        let spec = HandshapeSpec::from_config(&k).unwrap();
        let contact = spec.contacts[0].unwrap();
        assert_eq!((contact.thumb_to(), contact.fingers()), (Some(1), None));
        assert_eq!(contact.part, FingerPart::MidJoint);
        assert_eq!(spec.contacts[1], None);
    }

    #[test]
    fn impossible_requests_are_refused() {
        assert_eq!(
            HandshapeSpec::from_config(&HandConfig::default()),
            Err(HandshapeError::NoHandshape)
        );
        let other_hand = HandConfig {
            handshape: Some(Handshape::Nondominant),
            ..HandConfig::default()
        };
        assert_eq!(
            HandshapeSpec::from_config(&other_hand),
            Err(HandshapeError::NotAShape)
        );
        let wide = HandConfig {
            handshape: Some(Handshape::Flat),
            splay: Some(3.0),
            ..HandConfig::default()
        };
        assert_eq!(
            HandshapeSpec::from_config(&wide),
            Err(HandshapeError::BadSplay(3.0))
        );
    }
}
