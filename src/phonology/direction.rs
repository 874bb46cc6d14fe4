//! Directions as gestural SiGML writes them: combinations of the letters u/d (up/down),
//! o/i (out, away from the signer / in, towards the signer) and l/r (left/right), seen from
//! the signer. Extended-finger directions, palm orientations, movement directions, circle axes
//! and base shifts all use them; clock positions and curve directions use the 8 directions of
//! a plane ([`PlaneDirection`]).

use super::keyword::keyword_enum;
use std::fmt;

/// The three components are the notation's own: a direction means the same in HamNoSys and in
/// gestural SiGML.
pub use crate::notation::values::{Lateral, Sagittal, Vertical};

/// One of the 26 directions of space (the cube's faces, edges and corners around the hand).
///
/// Why a struct of three optional components rather than 26 variants: the synthesis needs
/// the vector, symmetry needs to mirror one component, and SiGML spells the letters in a fixed
/// order (vertical, sagittal, lateral: `uol`, `dl`, `ir`) that [`Direction::as_sigml`] restores
/// whatever order a file used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Direction {
    /// Up/down part, if any.
    pub vertical: Option<Vertical>,
    /// Out/in part, if any.
    pub sagittal: Option<Sagittal>,
    /// Left/right part, if any.
    pub lateral: Option<Lateral>,
}

/// Why a direction value could not be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DirectionError {
    /// A letter other than u, d, o, i, l, r.
    #[error("'{0}' is not a direction letter (expected u, d, o, i, l or r)")]
    UnknownLetter(char),
    /// Two letters on the same axis, such as `oi` or `uu`.
    #[error("'{0}' gives the same axis twice")]
    RepeatedAxis(String),
    /// The empty string.
    #[error("a direction needs at least one letter")]
    Empty,
}

impl Direction {
    /// A direction from its three components; `None` everywhere is not a direction.
    pub const fn new(
        vertical: Option<Vertical>,
        sagittal: Option<Sagittal>,
        lateral: Option<Lateral>,
    ) -> Direction {
        Direction {
            vertical,
            sagittal,
            lateral,
        }
    }

    /// Reads `u`, `dl`, `uol`, … (letters in any order, each axis at most once).
    pub fn parse(text: &str) -> Result<Direction, DirectionError> {
        if text.is_empty() {
            return Err(DirectionError::Empty);
        }
        let mut direction = Direction::new(None, None, None);
        for letter in text.chars() {
            let repeated = match letter {
                'u' | 'd' => direction
                    .vertical
                    .replace(if letter == 'u' {
                        Vertical::Up
                    } else {
                        Vertical::Down
                    })
                    .is_some(),
                'o' | 'i' => direction
                    .sagittal
                    .replace(if letter == 'o' {
                        Sagittal::Out
                    } else {
                        Sagittal::In
                    })
                    .is_some(),
                'l' | 'r' => direction
                    .lateral
                    .replace(if letter == 'l' {
                        Lateral::Left
                    } else {
                        Lateral::Right
                    })
                    .is_some(),
                other => return Err(DirectionError::UnknownLetter(other)),
            };
            if repeated {
                return Err(DirectionError::RepeatedAxis(text.to_string()));
            }
        }
        Ok(direction)
    }

    /// The SiGML spelling: vertical, then sagittal, then lateral letter (`uol`).
    pub fn as_sigml(self) -> String {
        let mut text = String::with_capacity(3);
        match self.vertical {
            Some(Vertical::Up) => text.push('u'),
            Some(Vertical::Down) => text.push('d'),
            None => {}
        }
        match self.sagittal {
            Some(Sagittal::Out) => text.push('o'),
            Some(Sagittal::In) => text.push('i'),
            None => {}
        }
        match self.lateral {
            Some(Lateral::Left) => text.push('l'),
            Some(Lateral::Right) => text.push('r'),
            None => {}
        }
        text
    }

    /// The same direction with left and right exchanged (`lr_symm`: the non-dominant hand
    /// mirrors the dominant one).
    pub fn mirrored_lr(self) -> Direction {
        Direction {
            lateral: self.lateral.map(|side| match side {
                Lateral::Left => Lateral::Right,
                Lateral::Right => Lateral::Left,
            }),
            ..self
        }
    }

    /// The unit vector of this direction in the H-Anim frame (+X the signer's left, +Y up, +Z
    /// away from the signer), for a right-handed signer.
    pub fn unit_vector(self) -> glam::Vec3 {
        let x = match self.lateral {
            Some(Lateral::Left) => 1.0,
            Some(Lateral::Right) => -1.0,
            None => 0.0,
        };
        let y = match self.vertical {
            Some(Vertical::Up) => 1.0,
            Some(Vertical::Down) => -1.0,
            None => 0.0,
        };
        let z = match self.sagittal {
            Some(Sagittal::Out) => 1.0,
            Some(Sagittal::In) => -1.0,
            None => 0.0,
        };
        glam::Vec3::new(x, y, z).normalize_or_zero()
    }
}

impl fmt::Display for Direction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.as_sigml())
    }
}

keyword_enum! {
    /// One of the 8 directions within a plane: clock positions of a circle's start and end,
    /// and the direction an arc bulges (`curve`).
    pub enum PlaneDirection {
        /// Up (12 o'clock).
        Up = "u",
        /// Up-right.
        UpRight = "ur",
        /// Right.
        Right = "r",
        /// Down-right.
        DownRight = "dr",
        /// Down (6 o'clock).
        Down = "d",
        /// Down-left.
        DownLeft = "dl",
        /// Left.
        Left = "l",
        /// Up-left.
        UpLeft = "ul",
    }
}

keyword_enum! {
    /// The axis of an ellipse's long side (`ellipse_direction`): horizontal, diagonal up-right,
    /// vertical, diagonal up-left.
    pub enum EllipseDirection {
        /// Horizontal.
        Horizontal = "h",
        /// Up-right diagonal.
        UpRight = "ur",
        /// Vertical.
        Vertical = "v",
        /// Up-left diagonal.
        UpLeft = "ul",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letters_in_any_order_read_to_the_canonical_spelling() {
        assert_eq!(Direction::parse("od").unwrap().as_sigml(), "do");
        assert_eq!(Direction::parse("lou").unwrap().as_sigml(), "uol");
        assert_eq!(Direction::parse("ir").unwrap().as_sigml(), "ir");
    }

    #[test]
    fn contradictory_or_unknown_letters_are_rejected() {
        assert!(matches!(
            Direction::parse("oi"),
            Err(DirectionError::RepeatedAxis(_))
        ));
        assert!(matches!(
            Direction::parse("uuo"),
            Err(DirectionError::RepeatedAxis(_))
        ));
        assert_eq!(
            Direction::parse("ux"),
            Err(DirectionError::UnknownLetter('x'))
        );
        assert_eq!(Direction::parse(""), Err(DirectionError::Empty));
    }

    #[test]
    fn mirroring_swaps_only_left_and_right() {
        let d = Direction::parse("uol").unwrap();
        assert_eq!(d.mirrored_lr().as_sigml(), "uor");
        assert_eq!(Direction::parse("o").unwrap().mirrored_lr().as_sigml(), "o");
    }

    #[test]
    fn vectors_follow_the_hanim_frame() {
        let left = Direction::parse("l").unwrap().unit_vector();
        assert_eq!(left, glam::Vec3::X);
        let out_up = Direction::parse("uo").unwrap().unit_vector();
        assert!((out_up.length() - 1.0).abs() < 1e-6 && out_up.y > 0.0 && out_up.z > 0.0);
    }
}
