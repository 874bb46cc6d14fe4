//! A hand's reference state: what its channels are asked to be at one moment.

use glam::{Quat, Vec3};

use super::goal::HandPart;
use super::shape::ShapeVector;

/// Where one hand should be at one moment: the wrist centre, the hand's world rotation from
/// rest, the handshape, and the hand part the notation cares about (kept on its target when
/// the wrist cannot turn the hand as asked).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandRef {
    /// Wrist centre (m, world).
    pub wrist: Vec3,
    /// Hand rotation (world, from rest).
    pub rotation: Quat,
    /// Joint angles of the hand.
    pub shape: ShapeVector,
    /// The notated hand part.
    pub part: HandPart,
}

impl HandRef {
    /// The state at `s` of the way from `self` to `other` (wrist and rotation at `s`, shape at
    /// `shape_s`); the part is `other`'s.
    pub fn toward(&self, other: &HandRef, s: f32, shape_s: f32) -> HandRef {
        HandRef {
            wrist: self.wrist.lerp(other.wrist, s),
            rotation: self.rotation.slerp(other.rotation, s).normalize(),
            shape: self.shape.lerp(&other.shape, shape_s),
            part: other.part,
        }
    }

    /// True when every number is finite.
    pub fn is_finite(&self) -> bool {
        self.wrist.is_finite()
            && self.rotation.is_finite()
            && self.shape.0.iter().all(|a| a.is_finite())
            && self.part.offset.is_finite()
    }
}
