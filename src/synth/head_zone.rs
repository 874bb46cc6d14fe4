//! The head as a hand keeps out of it. A movement that starts at the face or passes it is a
//! path from its place, and nothing kept the hand off the head along it: NGT OLIEBOL's hand
//! went 49 mm into the face, KAPPER's over the forehead 48 mm, BENZINE's 42 mm. A signer's
//! hand stops at the skin. So each frame the hand (the palm's capsule, wrist to knuckles, the
//! one the metrics check) is moved out of the head's own solids, the cranium, jaw, nose and
//! neck the renderer draws (`metrics::body::HEAD_PARTS`), as far as it is deeper than its
//! target moments allow (`clearance.rs`): a hand touching the cheek keeps its touch.
//!
//! The solids are those of the rest pose, as the torso's keep-out is: the head's own small
//! ambient and non-manual motion is not followed.

use glam::{Quat, Vec3};

use crate::avatar::{Avatar, Shape, Side};
use crate::metrics::Capsule;
use crate::metrics::body::{HEAD_PARTS, HandAxis};
use crate::metrics::capsule::closest_point_on_segment;
use crate::synth::arm::ArmPose;
use crate::synth::rig::RigError;

/// Rounds of "move out by what is still too deep" in [`HeadZone::push_out`]: the first move
/// is along the normal at the deepest point, so on an ellipsoid a second corrects the
/// curvature and a third is left for a hand between two solids.
const PUSH_ROUNDS: usize = 3;
/// A hand within this (m) of its allowed depth is out: 0.5 mm.
pub(crate) const PUSH_TOLERANCE: f32 = 5e-4;

/// Where one hand is: its wrist and its rotation from rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandAt {
    /// The wrist's centre (m, world).
    pub wrist: Vec3,
    /// The hand's world rotation from rest.
    pub rotation: Quat,
}

impl HandAt {
    /// Where a solved arm holds its hand.
    pub fn of(arm: &ArmPose) -> HandAt {
        HandAt {
            wrist: arm.wrist,
            rotation: arm.hand_rotation,
        }
    }

    /// The move along `out` (a unit vector) that brings this hand no deeper than `allowed`
    /// (m) by `depth`, in up to `rounds` moves by what is still too deep: zero when it is
    /// not deeper. Moving along the normal at the deepest point takes the hand out by as
    /// much, so a round is exact until the deepest point slides round a curved surface.
    pub fn pushed_out(
        &self,
        out: Vec3,
        allowed: f32,
        rounds: usize,
        depth: impl Fn(&HandAt) -> f32,
    ) -> Vec3 {
        let allowed = allowed.max(0.0);
        let mut moved = 0.0;
        for _ in 0..rounds {
            let at = HandAt {
                wrist: self.wrist + out * moved,
                ..*self
            };
            let excess = depth(&at) - allowed;
            if excess <= PUSH_TOLERANCE {
                break;
            }
            moved += excess;
        }
        out * moved
    }
}

/// The head's solids and one hand's proxy.
#[derive(Clone, Debug, PartialEq)]
pub struct HeadZone {
    /// The head's solids in the rest pose (world).
    solids: Vec<Shape>,
    /// A sphere around them all (centre, radius): a hand clear of it, as a hand in front of
    /// the chest is, needs no solid checked (each frame asks).
    bound: (Vec3, f32),
    hand: HandAxis,
}

impl HeadZone {
    /// The zone the hand on `side` of `avatar` keeps out of; `None` when the avatar's body
    /// has none of the head's solids.
    pub fn new(avatar: &Avatar, side: Side) -> Result<Option<HeadZone>, RigError> {
        let solids: Vec<Shape> = HEAD_PARTS
            .iter()
            .filter_map(|name| avatar.geometry.part(name))
            .map(|part| avatar.geometry.rest_shape(part))
            .collect();
        if solids.is_empty() {
            return Ok(None);
        }
        let spheres: Vec<(Vec3, f32)> = solids.iter().map(Shape::bounding_sphere).collect();
        let centre = spheres.iter().map(|s| s.0).sum::<Vec3>() / spheres.len() as f32;
        let radius = spheres
            .iter()
            .map(|(c, r)| c.distance(centre) + r)
            .fold(0.0, f32::max);
        Ok(Some(HeadZone {
            solids,
            bound: (centre, radius),
            hand: HandAxis::of(avatar, side)?,
        }))
    }

    fn capsule(&self, hand: &HandAt) -> Capsule {
        self.hand.capsule(hand.wrist, hand.rotation)
    }

    /// The deepest solid for `hand`: how deep the hand is in it (m; ≤ 0 apart: the gap)
    /// and the outward normal at the hand's deepest point; `None` when the hand is clear
    /// of every solid's bounding sphere.
    fn deepest(&self, hand: &HandAt) -> Option<(f32, Vec3)> {
        let capsule = self.capsule(hand);
        let (centre, bound) = self.bound;
        let (_, nearest) = closest_point_on_segment(centre, capsule.a, capsule.b);
        if nearest.distance(centre) - bound >= capsule.radius {
            return None;
        }
        self.solids
            .iter()
            .filter(|solid| solid.may_reach(capsule.a, capsule.b, capsule.radius))
            .map(|solid| {
                let (s, distance) = solid.deepest_on_segment(capsule.a, capsule.b);
                let point = capsule.a.lerp(capsule.b, s);
                (capsule.radius - distance, solid.outward(point))
            })
            .max_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// Whether every hand whose notated part is at `part`, `reach` (m) from its wrist, is
    /// clear of the head: `part` is farther than that reach and the hand's length from every
    /// solid's bounding sphere.
    pub fn out_of_reach(&self, part: Vec3, reach: f32) -> bool {
        let reach = reach + self.hand.knuckles.length() + self.hand.radius;
        !self
            .solids
            .iter()
            .any(|solid| solid.may_reach(part, part, reach))
    }

    /// The outward normal at `point` of the solid nearest it (or deepest around it).
    pub fn outward_at(&self, point: Vec3) -> Vec3 {
        self.solids
            .iter()
            .map(|solid| (solid.signed_distance(point), solid))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map_or(Vec3::Y, |(_, solid)| solid.outward(point))
    }

    /// How deep `hand` is in the head (m; 0 when clear).
    pub fn depth(&self, hand: &HandAt) -> f32 {
        self.deepest(hand).map_or(0.0, |(depth, _)| depth.max(0.0))
    }

    /// The outward normal of the head at the hand's deepest point (up when the hand is far
    /// from it).
    pub fn outward(&self, hand: &HandAt) -> Vec3 {
        self.deepest(hand).map_or(Vec3::Y, |(_, out)| out)
    }

    /// The move along `out` (a unit vector) that brings `hand` no deeper into the head than
    /// `allowed` (m); zero when it is not deeper.
    pub fn push_out(&self, hand: &HandAt, out: Vec3, allowed: f32) -> Vec3 {
        hand.pushed_out(out, allowed, PUSH_ROUNDS, |at| self.depth(at))
    }

    /// [`HeadZone::push_out`] along the normal at the hand's deepest point, the head's
    /// solids measured once for a hand that is not too deep (every frame's usual case).
    pub fn push_radial(&self, hand: &HandAt, allowed: f32) -> Vec3 {
        match self.deepest(hand) {
            Some((depth, out)) if depth - allowed.max(0.0) > PUSH_TOLERANCE => {
                self.push_out(hand, out, allowed)
            }
            _ => Vec3::ZERO,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;

    #[test]
    fn a_hand_in_the_forehead_is_moved_out_to_the_allowed_depth() {
        let avatar = default_avatar();
        let zone = HeadZone::new(&avatar, Side::Right).unwrap().unwrap();
        let Shape::Ellipsoid { centre, radii } = avatar
            .geometry
            .rest_shape(avatar.geometry.part("cranium").unwrap())
        else {
            panic!("the cranium is an ellipsoid");
        };
        // The hand flat across the forehead, its palm's capsule 20 mm into it; a hand in
        // front of the shoulder is clear.
        let front = centre + Vec3::Z * radii.z;
        let across = Quat::from_rotation_z(-std::f32::consts::FRAC_PI_2);
        let knuckles = across * zone.hand.knuckles;
        let hand = HandAt {
            wrist: front + Vec3::Z * (zone.hand.radius - 0.02) - knuckles * 0.5,
            rotation: across,
        };
        assert!(
            (zone.depth(&hand) - 0.02).abs() < 2e-3,
            "{}",
            zone.depth(&hand)
        );
        let out = zone.outward(&hand);
        assert!(out.z > 0.9, "{out}");
        for allowed in [0.0, 0.005] {
            let push = zone.push_out(&hand, out, allowed);
            let moved = HandAt {
                wrist: hand.wrist + push,
                ..hand
            };
            let depth = zone.depth(&moved);
            assert!((depth - allowed).abs() < 1e-3, "{allowed}: {depth}");
        }
        assert_eq!(zone.push_out(&hand, out, 0.03), Vec3::ZERO);
        let away = HandAt {
            wrist: Vec3::new(-0.2, 1.2, 0.3),
            rotation: Quat::IDENTITY,
        };
        assert_eq!(zone.depth(&away), 0.0);
        assert_eq!(zone.push_out(&away, Vec3::Z, 0.0), Vec3::ZERO);
    }
}
