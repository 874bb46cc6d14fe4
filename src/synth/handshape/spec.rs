//! What a handshape says, in the phonology's terms (gestural SiGML `handconfig`: base form,
//! thumb position, bending codes, selected fingers, splay, cee opening), gathered into the one
//! request the solver takes.

use thiserror::Error;

use crate::phonology::{BendCode, CeeOpening, HandConfig, Handshape, ThumbCode};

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
        }
    }

    /// The request a (combined) `handconfig` makes. `specialfingers` selects fingers 2–5;
    /// a thumb listed there is ignored here (the thumb's place comes from `thumbpos`).
    pub fn from_config(config: &HandConfig) -> Result<Self, HandshapeError> {
        let base = config.handshape.ok_or(HandshapeError::NoHandshape)?;
        if base == Handshape::Nondominant {
            return Err(HandshapeError::NotAShape);
        }
        let selected = config.special_fingers.as_ref().map(|digits| {
            let mut s = [false; 4];
            for d in &digits.0 {
                if (2..=5).contains(d) {
                    s[usize::from(*d) - 2] = true;
                }
            }
            s
        });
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
