//! Capsules the palm keeps out of. The wrist keeps out of the torso proxy grown by the
//! forearm's radius, and the notated hand part out of the proxy itself
//! (`perform/clearance.rs`), but the palm between them did not: a fingertip part is a hand's
//! length from the wrist, and a fist held in front of the wrist passed through the chest on
//! the way between two places (NGT KAST, 44 mm) or down to rest across the body (TEL_5, 109
//! mm). So the palm's capsule, wrist to knuckles, the one the metrics measure, keeps out of
//! the proxy too, with its target moments' allowances, pushed along the normal between the
//! two capsules' closest points. Both are capsules, so each frame's check is one closest-point
//! computation between two segments.
//!
//! The other hand's palm is such a capsule too, only it moves: two hands sent to one place
//! (NGT WELKOM's both hands close at the left of the chest) or crossing on their ways
//! (SCHRIJFTOLK, TOLK) went through each other, up to the two palms' whole thickness. So the
//! dominant hand's palm keeps out of the other's as the other is posed in the same frame
//! ([`OtherPalm`]), with the allowances of both hands' target moments: a notated contact
//! between the hands is placed as the notation has it, and the hands part from it as they
//! leave.

use glam::Vec3;

use crate::avatar::{Avatar, Side};
use crate::metrics::Capsule;
use crate::metrics::body::HandAxis;
use crate::metrics::capsule::closest_points_on_segments;
use crate::synth::head_zone::{HandAt, PUSH_TOLERANCE};
use crate::synth::rig::RigError;

/// Rounds of "move out by what is still too deep" in [`PalmZone::push_out`]: a move along
/// the normal at the closest points takes the hand out by as much unless the closest point
/// slides round the proxy's end; a second round corrects that.
const PUSH_ROUNDS: usize = 2;

/// A capsule (the torso proxy, the other hand's palm) and one hand's palm capsule.
#[derive(Clone, Debug, PartialEq)]
pub struct PalmZone {
    solid: Capsule,
    hand: HandAxis,
}

impl PalmZone {
    /// The zone the hand on `side` of `avatar` keeps out of round `torso` (the proxy the
    /// arm's IK keeps clear of and the metrics measure the hand against).
    pub fn new(avatar: &Avatar, side: Side, torso: Capsule) -> Result<PalmZone, RigError> {
        Ok(PalmZone {
            solid: torso,
            hand: HandAxis::of(avatar, side)?,
        })
    }

    /// How deep `hand` is in the solid (m; ≤ 0 apart: the gap) and the outward normal at
    /// its deepest point (forward where the two axes cross).
    fn deepest(&self, hand: &HandAt) -> (f32, Vec3) {
        let palm = self.hand.capsule(hand.wrist, hand.rotation);
        let closest = closest_points_on_segments(self.solid.a, self.solid.b, palm.a, palm.b);
        let out = (closest.on_second - closest.on_first).normalize_or(Vec3::Z);
        (self.solid.radius + palm.radius - closest.distance, out)
    }

    /// Whether every hand whose notated part is at `part`, `reach` (m) from its wrist, is
    /// clear of the solid.
    pub fn out_of_reach(&self, part: Vec3, reach: f32) -> bool {
        let reach = reach + self.hand.knuckles.length() + self.hand.radius;
        self.solid.point_distance(part) > reach
    }

    /// How deep `hand` is in the solid (m; 0 when clear).
    pub fn depth(&self, hand: &HandAt) -> f32 {
        self.deepest(hand).0.max(0.0)
    }

    /// The solid's outward normal at the hand's deepest point.
    pub fn outward(&self, hand: &HandAt) -> Vec3 {
        self.deepest(hand).1
    }

    /// The move along `out` (a unit vector) that brings `hand` no deeper into the solid than
    /// `allowed` (m); zero when it is not deeper.
    pub fn push_out(&self, hand: &HandAt, out: Vec3, allowed: f32) -> Vec3 {
        hand.pushed_out(out, allowed, PUSH_ROUNDS, |at| self.depth(at))
    }

    /// [`PalmZone::push_out`] along the normal at the hand's deepest point, measured once
    /// for a hand that is not too deep (every frame's usual case).
    pub fn push_radial(&self, hand: &HandAt, allowed: f32) -> Vec3 {
        let (depth, out) = self.deepest(hand);
        if depth - allowed.max(0.0) > PUSH_TOLERANCE {
            self.push_out(hand, out, allowed)
        } else {
            Vec3::ZERO
        }
    }
}

/// One hand's palm and the other's, as the first keeps out of the second wherever the other
/// hand is.
#[derive(Clone, Debug, PartialEq)]
pub struct OtherPalm {
    own: HandAxis,
    other: HandAxis,
}

impl OtherPalm {
    /// The zone of the hand on `side` of `avatar` round the palm of its other hand.
    pub fn new(avatar: &Avatar, side: Side) -> Result<OtherPalm, RigError> {
        Ok(OtherPalm {
            own: HandAxis::of(avatar, side)?,
            other: HandAxis::of(avatar, side.opposite())?,
        })
    }

    /// Whether the two palms, held at `own` and `other`, are too far apart to touch: their
    /// wrists farther apart than both palms' lengths and radii (every frame of a one-handed
    /// sign asks, so it is answered without the capsules).
    pub fn far_apart(&self, own: &HandAt, other: &HandAt) -> bool {
        let reach = self.own.knuckles.length()
            + self.other.knuckles.length()
            + self.own.radius
            + self.other.radius;
        own.wrist.distance_squared(other.wrist) > reach * reach
    }

    /// The zone round the other hand's palm where `other` holds it.
    pub fn at(&self, other: &HandAt) -> PalmZone {
        PalmZone {
            solid: self.other.capsule(other.wrist, other.rotation),
            hand: self.own,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;
    use glam::Quat;

    #[test]
    fn a_palm_in_the_chest_is_moved_out_to_the_allowed_depth() {
        let avatar = default_avatar();
        let torso = Capsule::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.4, 0.0), 0.12);
        let zone = PalmZone::new(&avatar, Side::Right, torso).unwrap();
        // A hand pointing down in front of the chest, its palm's capsule 20 mm into it.
        let wrist = Vec3::new(0.0, 1.3, 0.12 + zone.hand.radius - 0.02);
        let hand = HandAt {
            wrist,
            rotation: Quat::from_rotation_arc(zone.hand.knuckles.normalize(), Vec3::NEG_Y),
        };
        assert!(
            (zone.depth(&hand) - 0.02).abs() < 1e-3,
            "{}",
            zone.depth(&hand)
        );
        let out = zone.outward(&hand);
        assert!(out.z > 0.99, "{out}");
        for allowed in [0.0, 0.005] {
            let push = zone.push_out(&hand, out, allowed);
            let moved = HandAt {
                wrist: hand.wrist + push,
                ..hand
            };
            assert!((zone.depth(&moved) - allowed).abs() < 1e-3);
        }
        assert_eq!(zone.push_out(&hand, out, 0.03), Vec3::ZERO);
        assert!(zone.out_of_reach(Vec3::new(0.0, 1.3, 0.6), 0.1));
        assert!(!zone.out_of_reach(wrist, 0.1));
    }

    #[test]
    fn the_other_palm_pushes_only_a_hand_near_enough_to_touch_it() {
        let avatar = default_avatar();
        let palms = OtherPalm::new(&avatar, Side::Right).unwrap();
        let at = |x: f32| HandAt {
            wrist: Vec3::new(x, 1.2, 0.3),
            rotation: Quat::IDENTITY,
        };
        assert!(palms.far_apart(&at(-0.4), &at(0.4)));
        assert!(!palms.far_apart(&at(0.0), &at(0.01)));
        // Side by side, 1 cm apart at the wrists: the palms overlap, and the push leaves
        // them just touching.
        let zone = palms.at(&at(0.0));
        let depth = zone.depth(&at(0.01));
        assert!(depth > 0.005, "{depth}");
        let push = zone.push_radial(&at(0.01), 0.0);
        let moved = HandAt {
            wrist: at(0.01).wrist + push,
            ..at(0.01)
        };
        assert!(zone.depth(&moved) < 1e-3, "{}", zone.depth(&moved));
    }
}
