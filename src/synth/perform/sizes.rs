//! Movement sizes scaled to the avatar: a notated "small circle" is small for this body.
//! Every size is a multiple of the avatar's hand length (wrist crease → middle fingertip),
//! the body measure closest to the scale of signing movements.

use crate::avatar::Avatar;
use crate::phonology::motion::Size;

/// Length of a plain straight movement, in hand lengths: 0.19 m on the default avatar, the
/// middle of the 10–25 cm path amplitudes of citation-form signs (my estimate from the
/// neutral-space grid spacing, which is one half shoulder width ≈ 0.19 m).
pub const STRAIGHT_HAND_LENGTHS: f32 = 1.0;
/// `hamsmallmod` on a movement: 0.4 × the plain size (the incumbent's straight "small").
pub const SMALL_FACTOR: f32 = 0.4;
/// `hamlargemod` on a movement: 1.6 × the plain size (the incumbent's straight "big").
pub const BIG_FACTOR: f32 = 1.6;
/// Radius of a plain circle, in hand lengths: 8.7 cm on the default avatar. The incumbent's
/// relative radii put a plain circle at 0.2 of a "huge" one; a huge circle is about an arm's
/// reach in diameter, so a plain one spans about a hand length (my reading).
pub const CIRCLE_RADIUS_HAND_LENGTHS: f32 = 0.45;
/// Circle "small": the incumbent's 0.085 / 0.2.
pub const CIRCLE_SMALL_FACTOR: f32 = 0.425;
/// Circle "big": 1.6, as for straight movements (the incumbent's 0.5 / 0.2 = 2.5 reaches
/// past the shoulders on the compact avatar).
pub const CIRCLE_BIG_FACTOR: f32 = 1.6;
/// How far an arc bulges out of its chord, per chord length: plain, small, big (my
/// estimates; a plain arc reads as a clear curve without becoming a half circle).
pub const ARC_BULGE: [f32; 3] = [0.25, 0.12, 0.4];
/// Amplitude of a wavy or zigzag path across its direction, per hand length: plain, small,
/// big (my estimate: a plain wave is about two finger breadths either side).
pub const WAVE_AMPLITUDE_HAND_LENGTHS: [f32; 3] = [0.18, 0.09, 0.3];
/// Long-to-short axis ratio of an ellipse: plain, small, big eccentricity (my estimates).
pub const ELLIPSE_RATIO: [f32; 3] = [1.8, 1.4, 2.5];
/// Radius factor at the end of a growing (increasing) spiral or repetition: plain, small, big.
pub const GROW_FACTOR: [f32; 3] = [2.0, 1.5, 3.0];
/// Distance of a base shift between repetitions, per plain straight movement length.
pub const BASE_SHIFT_FACTOR: f32 = 0.5;
/// Spread of random repetitions (`manyrandom`), per plain straight movement length.
pub const RANDOM_SPREAD_FACTOR: f32 = 0.35;

/// Index into the `[plain, small, big]` tables.
pub fn size_index(size: Option<Size>) -> usize {
    match size {
        None => 0,
        Some(Size::Small) => 1,
        Some(Size::Big) => 2,
    }
}

/// Lengths of one avatar's movements.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sizes {
    /// The avatar's hand length (m).
    pub hand_length: f32,
}

impl Sizes {
    /// The sizes of `avatar`'s movements.
    pub fn of(avatar: &Avatar) -> Sizes {
        let hand_length = avatar.measurements.hand_length;
        Sizes {
            hand_length: if hand_length.is_finite() && hand_length > 0.0 {
                hand_length
            } else {
                crate::avatar::Measurements::HANIM_DEFAULT.hand_length
            },
        }
    }

    /// Length of a straight movement of this size (m).
    pub fn straight(&self, size: Option<Size>) -> f32 {
        self.hand_length * STRAIGHT_HAND_LENGTHS * factor(size, SMALL_FACTOR, BIG_FACTOR)
    }

    /// Radius of a circle of this size (m).
    pub fn circle_radius(&self, size: Option<Size>) -> f32 {
        self.hand_length
            * CIRCLE_RADIUS_HAND_LENGTHS
            * factor(size, CIRCLE_SMALL_FACTOR, CIRCLE_BIG_FACTOR)
    }

    /// Amplitude of a wave or zigzag of this size (m).
    pub fn wave_amplitude(&self, size: Option<Size>) -> f32 {
        self.hand_length * WAVE_AMPLITUDE_HAND_LENGTHS[size_index(size)]
    }
}

fn factor(size: Option<Size>, small: f32, big: f32) -> f32 {
    match size {
        None => 1.0,
        Some(Size::Small) => small,
        Some(Size::Big) => big,
    }
}
