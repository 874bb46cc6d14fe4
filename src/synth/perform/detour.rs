//! Transitions around the body. A transition moves the wrist in a straight line (min-jerk
//! along it); from a hand hanging beside the thigh to a place in front of the chest that line
//! cuts through the belly, and no elbow swivel can keep the forearm out, since its end is
//! the wrist. People bring the hand forward first. So a straight transition whose wrist would
//! pass closer to the torso than the forearm's radius plus the arm's clearance bows outward,
//! by `detour · sin(πs)` at progress `s` (zero at both ends, so the notated postures are
//! unchanged and the bow starts and ends with the min-jerk's zero speed).
//!
//! A transition must also keep out of the ball round its own shoulder that the wrist
//! cannot enter with the elbow within its range ([`ShoulderReach`]); where it passes
//! through, it bows forward, round the front of the shoulder.
//!
//! The keep-out zone is the IK's own torso capsule (`synth::rig::arm_environment`) grown by
//! the forearm's radius at the wrist and the IK clearance: outside it the forearm's wrist end
//! clears the torso proxy the metrics check (`metrics::body`). The part of an intrusion that the end
//! postures already have (a target on the chest) is left alone: that is the placement's.

use std::f32::consts::PI;

use glam::Vec3;

use crate::metrics::{Capsule, closest_points_on_segments};
use crate::synth::arm::ArmLengths;

/// Samples along a transition checked against the keep-out zone: every 5% of the way, a few
/// millimetres apart on the longest (0.6 m) transitions.
const SAMPLES: usize = 20;
/// Largest bow (m): a hand can swing a forearm's length out of its straight way, no more.
const MAX_DETOUR: f32 = 0.25;
/// Rounds of widening the bow when the first estimate still leaves a sample inside.
const ROUNDS: usize = 4;
/// Below this (m) an intrusion is not worth bowing for (0.5 mm).
const NEGLIGIBLE: f32 = 5e-4;
/// When the straight path runs through the keep-out axis itself, it bows forward (the avatar
/// faces +Z).
const FORWARD: Vec3 = Vec3::Z;

/// The zone the wrist keeps out of during transitions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeepOut {
    /// The torso capsule grown by the forearm's radius and the arm's clearance.
    zone: Capsule,
}

impl KeepOut {
    /// The zone around `torso` for a forearm of `forearm_radius` keeping `clearance` (m).
    pub fn new(torso: &Capsule, forearm_radius: f32, clearance: f32) -> KeepOut {
        KeepOut {
            zone: Capsule::new(torso.a, torso.b, torso.radius + forearm_radius + clearance),
        }
    }

    /// How far `point` lies inside the zone (m; 0 outside) and the outward direction there.
    fn intrusion(&self, point: Vec3) -> (f32, Vec3) {
        let (inside, direction) = self.signed_depth(point);
        (inside.max(0.0), direction)
    }

    /// How far `point` lies inside the zone (m; negative outside: the gap to its surface) and
    /// the outward direction there.
    fn signed_depth(&self, point: Vec3) -> (f32, Vec3) {
        let closest = closest_points_on_segments(point, point, self.zone.a, self.zone.b);
        let away = point - closest.on_second;
        let direction = away.normalize_or(FORWARD);
        (self.zone.radius - away.length(), direction)
    }

    /// How far `point` lies inside the zone (m; 0 outside).
    pub fn depth(&self, point: Vec3) -> f32 {
        self.intrusion(point).0
    }

    /// How far `point` lies outside the zone (m; 0 inside).
    pub fn gap(&self, point: Vec3) -> f32 {
        (-self.signed_depth(point).0).max(0.0)
    }

    /// The zone's outward normal at `point` (forward on the axis itself).
    pub fn outward(&self, point: Vec3) -> Vec3 {
        self.zone.outward(point).unwrap_or(FORWARD)
    }

    /// The move along `out` (a unit vector pointing out of the zone) that brings a wrist at
    /// `wrist` no deeper into the zone than `allowed` (m); zero when it is not deeper or
    /// cannot be measured.
    pub fn push_out(&self, wrist: Vec3, out: Vec3, allowed: f32) -> Vec3 {
        let reach = self.zone.radius - allowed.max(0.0);
        Capsule::new(self.zone.a, self.zone.b, reach).exit_along(wrist, out)
    }

    /// The bow (peak displacement, reached half-way) that keeps the straight wrist path from
    /// `from` to `to` out of the zone, beyond what its ends already intrude; zero when the
    /// path is clear or cannot be measured.
    pub fn detour(&self, from: Vec3, to: Vec3) -> Vec3 {
        if !from.is_finite() || !to.is_finite() {
            return Vec3::ZERO;
        }
        let (start_in, _) = self.intrusion(from);
        let (end_in, _) = self.intrusion(to);
        let excess = |s: f32, bow: Vec3| {
            let point = from.lerp(to, s) + bow * bulge(s);
            let (depth, direction) = self.intrusion(point);
            (depth - (start_in + (end_in - start_in) * s), direction)
        };
        // The direction: outward at the deepest sample of the straight path.
        let deepest = (1..SAMPLES)
            .map(|i| i as f32 / SAMPLES as f32)
            .map(|s| (s, excess(s, Vec3::ZERO)))
            .max_by(|a, b| a.1.0.total_cmp(&b.1.0));
        let Some((_, (depth, direction))) = deepest else {
            return Vec3::ZERO;
        };
        if depth <= NEGLIGIBLE {
            return Vec3::ZERO;
        }
        let mut amount = 0.0;
        for _ in 0..ROUNDS {
            let bow = direction * amount;
            let needed = (1..SAMPLES)
                .map(|i| i as f32 / SAMPLES as f32)
                .map(|s| {
                    let (depth, outward) = excess(s, bow);
                    // Moving along `direction` gains only its outward part.
                    depth / (bulge(s) * direction.dot(outward).max(0.3))
                })
                .fold(0.0f32, f32::max);
            if needed <= NEGLIGIBLE {
                break;
            }
            amount = (amount + needed).min(MAX_DETOUR);
            if amount >= MAX_DETOUR {
                break;
            }
        }
        direction * amount
    }
}

/// The ball round a shoulder that its wrist cannot enter: the elbow would have to bend past
/// its range. A straight transition from behind the head down to rest passes through it
/// (NGT KAPPER: 8 cm from the shoulder at its height), and the arm, folded past its limits,
/// dropped behind the back; people bring the hand forward round the shoulder, so such a
/// transition bows forward until it clears the ball, beyond what its ends already enter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShoulderReach {
    centre: Vec3,
    radius: f32,
}

impl ShoulderReach {
    /// The ball round the shoulder joint at `shoulder` of an arm of `lengths` whose elbow
    /// bends at most `flexion` (radians): the wrist's least distance from the shoulder.
    pub fn new(shoulder: Vec3, lengths: ArmLengths, flexion: f32) -> ShoulderReach {
        let (upper, fore) = (lengths.upper_arm, lengths.forearm);
        let closest = (upper * upper + fore * fore + 2.0 * upper * fore * flexion.cos()).sqrt();
        ShoulderReach {
            centre: shoulder,
            radius: closest,
        }
    }

    /// How far `point` lies inside the ball (m; 0 outside).
    fn depth(&self, point: Vec3) -> f32 {
        (self.radius - point.distance(self.centre)).max(0.0)
    }

    /// The forward bow (peak, reached half-way) that keeps the wrist path from `from` to
    /// `to`, already bowed by `bow`, out of the ball beyond what its ends enter; zero when it
    /// is clear.
    pub fn detour(&self, from: Vec3, to: Vec3, bow: Vec3) -> Vec3 {
        if !from.is_finite() || !to.is_finite() || !bow.is_finite() {
            return Vec3::ZERO;
        }
        let (start_in, end_in) = (self.depth(from), self.depth(to));
        let needed = (1..SAMPLES)
            .map(|i| i as f32 / SAMPLES as f32)
            .map(|s| {
                let radius = self.radius - (start_in + (end_in - start_in) * s);
                let away = from.lerp(to, s) + bow * bulge(s) - self.centre;
                // Least a ≥ 0 with |away + a·bulge·F| ≥ radius.
                let along = away.dot(FORWARD);
                let clear = along * along - away.length_squared() + radius * radius;
                if away.length() >= radius || clear < 0.0 {
                    0.0
                } else {
                    (clear.sqrt() - along) / bulge(s)
                }
            })
            .fold(0.0f32, f32::max);
        if needed <= NEGLIGIBLE {
            return Vec3::ZERO;
        }
        FORWARD * needed.min(MAX_DETOUR)
    }
}

/// The bow's shape along the way: 0 at both ends, 1 half-way.
pub fn bulge(s: f32) -> f32 {
    (PI * s.clamp(0.0, 1.0)).sin()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn torso() -> Capsule {
        Capsule::new(Vec3::new(0.0, 1.14, 0.0), Vec3::new(0.0, 1.335, 0.0), 0.12)
    }

    #[test]
    fn a_path_through_the_belly_bows_out_and_clears_it() {
        let keep_out = KeepOut::new(&torso(), 0.04, 0.01);
        // Hanging beside the thigh → in front of the chest: the straight line passes 0.13 m
        // from the axis, inside the 0.17 m zone.
        let (from, to) = (Vec3::new(-0.2, 0.85, 0.0), Vec3::new(-0.03, 1.3, 0.19));
        let bow = keep_out.detour(from, to);
        assert!(bow.length() > 0.01, "{bow}");
        for i in 0..=100 {
            let s = i as f32 / 100.0;
            let point = from.lerp(to, s) + bow * bulge(s);
            let (depth, _) = keep_out.intrusion(point);
            assert!(depth < 2e-3, "s {s}: {depth} m inside");
        }
        // The ends are where they were.
        assert_eq!(bulge(0.0), 0.0);
        assert!(bulge(1.0).abs() < 1e-6);
    }

    #[test]
    fn depth_inside_and_gap_outside_are_measured_from_the_surface() {
        let keep_out = KeepOut::new(&torso(), 0.04, 0.01);
        let radius = torso().radius + 0.05;
        let axis = Vec3::new(0.0, 1.2, 0.0);
        let inside = axis + Vec3::Z * (radius - 0.02);
        let outside = axis + Vec3::Z * (radius + 0.03);
        assert!((keep_out.depth(inside) - 0.02).abs() < 1e-5);
        assert_eq!(keep_out.gap(inside), 0.0);
        assert!((keep_out.gap(outside) - 0.03).abs() < 1e-5);
        assert_eq!(keep_out.depth(outside), 0.0);
    }

    #[test]
    fn a_clear_path_and_an_end_on_the_body_are_left_straight() {
        let keep_out = KeepOut::new(&torso(), 0.04, 0.01);
        let clear = keep_out.detour(Vec3::new(-0.3, 1.2, 0.3), Vec3::new(0.3, 1.2, 0.3));
        assert_eq!(clear, Vec3::ZERO);
        // Straight in to a place on the chest: only the end intrudes, and that is the
        // placement's, not the transition's.
        let into = keep_out.detour(Vec3::new(0.0, 1.25, 0.4), Vec3::new(0.0, 1.25, 0.15));
        assert_eq!(into, Vec3::ZERO);
        assert_eq!(keep_out.detour(Vec3::NAN, Vec3::ZERO), Vec3::ZERO);
    }

    #[test]
    fn a_path_past_the_shoulder_bows_forward_round_its_reach() {
        let lengths = ArmLengths {
            upper_arm: 0.30,
            forearm: 0.27,
        };
        let shoulder = Vec3::new(-0.19, 1.44, -0.03);
        let straight = ShoulderReach::new(shoulder, lengths, 0.0);
        assert!(
            (straight.radius - 0.57).abs() < 1e-5,
            "a straight arm reaches its length"
        );
        let reach = ShoulderReach::new(shoulder, lengths, 150f32.to_radians());
        assert!((reach.radius - 0.151).abs() < 1e-3, "{}", reach.radius);
        // From behind the head down to rest: the straight way passes 8 cm from the shoulder.
        let (from, to) = (Vec3::new(-0.08, 1.68, -0.09), Vec3::new(-0.2, 0.9, 0.06));
        let bow = reach.detour(from, to, Vec3::ZERO);
        assert!(bow.x == 0.0 && bow.y == 0.0 && bow.z > 0.05, "{bow}");
        for i in 1..SAMPLES {
            let s = i as f32 / SAMPLES as f32;
            let point = from.lerp(to, s) + bow * bulge(s);
            assert!(reach.depth(point) < 1e-3, "{s}: {point} inside");
        }
        // In front of the chest, far from the shoulder: straight.
        let clear = reach.detour(
            Vec3::new(-0.2, 0.9, 0.06),
            Vec3::new(0.0, 1.25, 0.35),
            Vec3::ZERO,
        );
        assert_eq!(clear, Vec3::ZERO);
    }
}
