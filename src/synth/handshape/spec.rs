//! What a handshape says, in gestural SiGML's terms (`hamnosys-spec.md` §3 `handconfig`):
//! base form, thumb position, bending codes, selected fingers, splay, cee opening.

use thiserror::Error;

/// The twelve HamNoSys base handshapes (gestural SiGML `handshape` values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseForm {
    /// All fingers closed, thumb over them.
    Fist,
    /// Fingers extended together, thumb alongside.
    Flat,
    /// Index extended, others closed.
    Finger2,
    /// Index and middle extended together.
    Finger23,
    /// Index and middle extended and spread.
    Finger23Spread,
    /// All four fingers extended and spread.
    Finger2345,
    /// Thumb and index tips touching, others closed.
    Pinch12,
    /// Thumb and all finger tips bunched together.
    PinchAll,
    /// Thumb and index tips touching, others extended.
    Pinch12Open,
    /// Thumb and index forming a C, others closed.
    Cee12,
    /// Thumb and all fingers forming a C.
    CeeAll,
    /// Thumb and index forming a C, others extended.
    Cee12Open,
}

impl BaseForm {
    /// Every base form, in the HamNoSys symbol order.
    pub const ALL: [BaseForm; 12] = [
        BaseForm::Fist,
        BaseForm::Flat,
        BaseForm::Finger2,
        BaseForm::Finger23,
        BaseForm::Finger23Spread,
        BaseForm::Finger2345,
        BaseForm::Pinch12,
        BaseForm::PinchAll,
        BaseForm::Pinch12Open,
        BaseForm::Cee12,
        BaseForm::CeeAll,
        BaseForm::Cee12Open,
    ];

    /// The gestural SiGML name (`handshape="…"`).
    pub fn name(self) -> &'static str {
        match self {
            BaseForm::Fist => "fist",
            BaseForm::Flat => "flat",
            BaseForm::Finger2 => "finger2",
            BaseForm::Finger23 => "finger23",
            BaseForm::Finger23Spread => "finger23spread",
            BaseForm::Finger2345 => "finger2345",
            BaseForm::Pinch12 => "pinch12",
            BaseForm::PinchAll => "pinchall",
            BaseForm::Pinch12Open => "pinch12open",
            BaseForm::Cee12 => "cee12",
            BaseForm::CeeAll => "ceeall",
            BaseForm::Cee12Open => "cee12open",
        }
    }

    /// The base form with gestural SiGML name `name`.
    pub fn from_name(name: &str) -> Result<Self, HandshapeError> {
        BaseForm::ALL
            .into_iter()
            .find(|b| b.name() == name)
            .ok_or_else(|| HandshapeError::UnknownBaseForm(name.to_string()))
    }
}

/// Thumb position as gestural SiGML's 2-digit code: first digit how far the thumb stands
/// away from the hand, second how far it crosses toward the little finger, each 0–4
/// (`out` = 40, `halfout` = 20, `across` = 24, `opposed` = 44).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ThumbPosition {
    /// Away from the hand, 0–4.
    pub away: u8,
    /// Across toward the little finger, 0–4.
    pub across: u8,
}

impl ThumbPosition {
    /// Thumb extended out to the side.
    pub const OUT: ThumbPosition = ThumbPosition { away: 4, across: 0 };
    /// Thumb half out.
    pub const HALF_OUT: ThumbPosition = ThumbPosition { away: 2, across: 0 };
    /// Thumb across the palm or the closed fingers.
    pub const ACROSS: ThumbPosition = ThumbPosition { away: 2, across: 4 };
    /// Thumb opposed, facing the finger pads.
    pub const OPPOSED: ThumbPosition = ThumbPosition { away: 4, across: 4 };
    /// Thumb alongside the index finger.
    pub const ALONGSIDE: ThumbPosition = ThumbPosition { away: 0, across: 0 };

    /// Parse a `thumbpos` value: a name or a 2-digit code.
    pub fn parse(text: &str) -> Result<Self, HandshapeError> {
        match text {
            "out" => return Ok(ThumbPosition::OUT),
            "halfout" => return Ok(ThumbPosition::HALF_OUT),
            "across" => return Ok(ThumbPosition::ACROSS),
            "opposed" => return Ok(ThumbPosition::OPPOSED),
            _ => {}
        }
        let digits = parse_digits(text).filter(|d| d.len() == 2);
        match digits.as_deref() {
            Some([away, across]) => Ok(ThumbPosition {
                away: *away,
                across: *across,
            }),
            _ => Err(HandshapeError::BadThumbPosition(text.to_string())),
        }
    }
}

/// A bending code: flexion of the MCP, PIP and DIP joints, each 0 (straight) … 4 (fully bent).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct BendCode {
    /// Base (MCP) joint, 0–4.
    pub base: u8,
    /// Middle (PIP) joint, 0–4.
    pub middle: u8,
    /// End (DIP) joint, 0–4.
    pub end: u8,
}

impl BendCode {
    /// All joints straight.
    pub const STRAIGHT: BendCode = BendCode {
        base: 0,
        middle: 0,
        end: 0,
    };

    /// Parse a bending value: `bent` 400, `round` 222, `hooked` 044, `dblbent` 440,
    /// `dblhooked` 444, `halfbent` 200, or any 3-digit code of 0–4.
    pub fn parse(text: &str) -> Result<Self, HandshapeError> {
        let code = match text {
            "bent" => "400",
            "round" => "222",
            "hooked" => "044",
            "dblbent" => "440",
            "dblhooked" => "444",
            "halfbent" => "200",
            other => other,
        };
        match parse_digits(code).as_deref() {
            Some([base, middle, end]) => Ok(BendCode {
                base: *base,
                middle: *middle,
                end: *end,
            }),
            _ => Err(HandshapeError::BadBendCode(text.to_string())),
        }
    }
}

/// How wide a cee shape opens (`ceeopening`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CeeOpening {
    /// Thumb and finger close together.
    Tight,
    /// The unmarked opening.
    Normal,
    /// Wide open.
    Slack,
}

/// A complete handshape request.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandshapeSpec {
    /// The base form.
    pub base: BaseForm,
    /// Thumb position; `None` = the base form's own.
    pub thumb: Option<ThumbPosition>,
    /// Bending of the selected fingers (`mainbend`).
    pub bend: Option<BendCode>,
    /// Per-digit bending (`bend1` … `bend5`; index 0 = thumb), overriding `bend`.
    pub digit_bends: [Option<BendCode>; 5],
    /// Which of fingers 2–5 are selected (extended), overriding the base form.
    pub selected: Option<[bool; 4]>,
    /// Splay 0–2 of the extended fingers; `None` = the base form's own.
    pub splay: Option<u8>,
    /// Opening of a cee shape.
    pub cee_opening: CeeOpening,
}

impl HandshapeSpec {
    /// The plain base form.
    pub fn base(base: BaseForm) -> Self {
        HandshapeSpec {
            base,
            thumb: None,
            bend: None,
            digit_bends: [None; 5],
            selected: None,
            splay: None,
            cee_opening: CeeOpening::Normal,
        }
    }
}

/// Why a handshape value was refused.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum HandshapeError {
    /// Not one of the twelve base form names.
    #[error(
        "unknown handshape \"{0}\" (expected fist, flat, finger2, finger23, finger23spread, finger2345, pinch12, pinchall, pinch12open, cee12, ceeall or cee12open)"
    )]
    UnknownBaseForm(String),
    /// Not a bending name or a 3-digit code of 0–4.
    #[error(
        "bending \"{0}\" is neither bent, round, hooked, dblbent, dblhooked, halfbent nor a 3-digit code of 0–4"
    )]
    BadBendCode(String),
    /// Not a thumb position name or a 2-digit code of 0–4.
    #[error(
        "thumb position \"{0}\" is neither out, halfout, across, opposed nor a 2-digit code of 0–4"
    )]
    BadThumbPosition(String),
    /// Splay outside 0–2.
    #[error("splay {0} is outside 0–2")]
    BadSplay(u8),
    /// A digit code or thumb value outside 0–4.
    #[error("joint code digit {0} is outside 0–4")]
    BadDigit(u8),
    /// The hand geometry cannot be posed.
    #[error(transparent)]
    Geometry(#[from] super::geometry::HandGeometryError),
}

fn parse_digits(text: &str) -> Option<Vec<u8>> {
    text.chars()
        .map(|c| c.to_digit(10).filter(|d| *d <= 4).map(|d| d as u8))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknowns_are_errors() {
        for b in BaseForm::ALL {
            assert_eq!(BaseForm::from_name(b.name()), Ok(b));
        }
        assert!(matches!(
            BaseForm::from_name("flathand"),
            Err(HandshapeError::UnknownBaseForm(_))
        ));
    }

    #[test]
    fn bending_and_thumb_codes() {
        assert_eq!(
            BendCode::parse("hooked"),
            Ok(BendCode {
                base: 0,
                middle: 4,
                end: 4
            })
        );
        assert_eq!(
            BendCode::parse("310"),
            Ok(BendCode {
                base: 3,
                middle: 1,
                end: 0
            })
        );
        assert!(BendCode::parse("510").is_err());
        assert!(BendCode::parse("22").is_err());
        assert_eq!(
            ThumbPosition::parse("across"),
            Ok(ThumbPosition { away: 2, across: 4 })
        );
        assert_eq!(
            ThumbPosition::parse("13"),
            Ok(ThumbPosition { away: 1, across: 3 })
        );
        assert!(ThumbPosition::parse("out!").is_err());
    }
}
