//! Hand orientation from a wanted hand rotation (§3.1 step 6): the twist about the forearm
//! axis is pronation/supination (done by the forearm, i.e. at the elbow joint in H-Anim),
//! the rest is the wrist's swing split into palmar flexion and radial deviation. Both are
//! measured exactly as the avatar's joint limits measure them (the elbow's twist axis, the
//! radiocarpal joint's axes and elliptical swing cone), clamped to those limits, and what
//! could not be reached is reported.

use glam::{Quat, Vec3};

use crate::avatar::{AxisRange, JointLimits, swing_twist};
use crate::numeric::atan2;
use crate::synth::Side;

/// The forearm's and the wrist's rest axes and limits (world, rest pose).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandRestAxes {
    /// Elbow → wrist at rest: the axis the forearm twists about (H-Anim: −Y).
    pub distal: Vec3,
    /// Out of the palm at rest (H-Anim: toward the thigh, i.e. medial), ⟂ `distal`.
    pub palmar: Vec3,
    /// The elbow joint's limits: its twist axis (signed so + is pronation) and range.
    pub forearm: JointLimits,
    /// The radiocarpal joint's limits: no twist, an elliptical flexion/deviation cone.
    pub wrist: JointLimits,
}

impl HandRestAxes {
    /// The axes of an avatar's arm from its elbow and radiocarpal joint limits (which the
    /// avatar oriented from its rest geometry) and the rest elbow and wrist centres.
    pub fn new(
        side: Side,
        elbow: Vec3,
        wrist: Vec3,
        forearm: JointLimits,
        wrist_limits: JointLimits,
    ) -> Self {
        let distal = (wrist - elbow).normalize_or(Vec3::NEG_Y);
        let medial = Vec3::X * -side.sign();
        HandRestAxes {
            distal,
            palmar: (medial - distal * medial.dot(distal)).normalize_or(medial),
            forearm,
            wrist: wrist_limits,
        }
    }

    /// The axes of an arm given by its rest elbow, wrist and middle-knuckle centres, with
    /// the anatomical limits oriented the way an avatar orients them.
    pub fn from_joint_centres(side: Side, elbow: Vec3, wrist: Vec3, knuckle: Vec3) -> Self {
        let oriented = |joint: &str, bone: Vec3| {
            let name = format!("{}{joint}", side.prefix());
            let mut limits = JointLimits::for_joint(&name);
            limits.orient(&name, bone.normalize_or(Vec3::NEG_Y));
            limits
        };
        Self::new(
            side,
            elbow,
            wrist,
            oriented("elbow", wrist - elbow),
            oriented("radiocarpal", knuckle - wrist),
        )
    }

    /// The pronation (+) / supination (−) range.
    pub fn pronation_range(&self) -> AxisRange {
        self.forearm.twist
    }

    /// The forearm twist (elbow-local) for a pronation angle.
    pub fn twist(&self, pronation: f32) -> Quat {
        Quat::from_axis_angle(self.forearm.twist_axis, pronation)
    }
}

/// Rounds of "re-aim the forearm twist at what the clamped wrist leaves, re-clamp the wrist"
/// when the wrist is at its limit: each round can only bring the hand closer, and the gain is
/// below 0.1° after a few.
const SPLIT_ROUNDS: usize = 4;

/// A hand rotation split over forearm and wrist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WristSplit {
    /// Forearm pronation (+) / supination (−), radians.
    pub pronation: f32,
    /// Wrist palmar flexion (+) / extension (−), radians.
    pub flexion: f32,
    /// Wrist radial (+) / ulnar (−) deviation, radians.
    pub deviation: f32,
    /// Forearm twist as a rotation about the rest forearm axis (elbow-local).
    pub twist_rotation: Quat,
    /// Wrist rotation in the forearm's rest frame (radiocarpal-local).
    pub wrist_rotation: Quat,
    /// The hand's world rotation actually reached.
    pub achieved: Quat,
    /// Angle between the wanted and the reached hand rotation (radians).
    pub error: f32,
}

/// Split `wanted_hand` (world rotation of the hand from rest) given the forearm's world
/// rotation `forearm` (from rest, without twist) into forearm twist and wrist swing within
/// the avatar's limits.
///
/// The twist is the one that leaves the wrist no twist about its own axis (the hand's
/// wrist → middle-knuckle direction, a few degrees off the forearm's): the radiocarpal
/// joint has no axial rotation, so a twist measured about the forearm alone would leave
/// one there.
pub fn split_hand_rotation(forearm: Quat, wanted_hand: Quat, rest: &HandRestAxes) -> WristSplit {
    let e = rest.forearm.twist_axis;
    let w = rest.wrist.twist_axis;
    let local = (forearm.conjugate() * wanted_hand).normalize();
    let v = Vec3::new(local.x, local.y, local.z);
    // T(−τ)·local has no component along w: tan(τ/2) = v·w / (q_w e·w + (e × v)·w).
    let half = atan2(v.dot(w), local.w * e.dot(w) + e.cross(v).dot(w));
    let twist = wrap_angle(2.0 * half);
    let range = rest.pronation_range();
    let mut pronation = twist.clamp(range.min, range.max);
    let mut wrist_rotation = rest.wrist.clamp(rest.twist(pronation).conjugate() * local);
    // When the wrist had to be clamped, the forearm can make up part of the difference:
    // alternately the twist nearest what the clamped wrist leaves (the swing–twist twist of
    // local · wrist⁻¹ is the closest rotation about e) and the wrist for that twist.
    let error = |p: f32, w: Quat| (rest.twist(p) * w).angle_between(local);
    let mut current = error(pronation, wrist_rotation);
    for _ in 0..SPLIT_ROUNDS {
        if current < 1e-6 {
            break;
        }
        let leftover = local * wrist_rotation.conjugate();
        let (_, better) = swing_twist(leftover, e);
        let better = better.clamp(range.min, range.max);
        let wrist = rest.wrist.clamp(rest.twist(better).conjugate() * local);
        let candidate = error(better, wrist);
        if candidate + 1e-6 >= current {
            break;
        }
        (pronation, wrist_rotation, current) = (better, wrist, candidate);
    }
    let twist_rotation = rest.twist(pronation);
    let components = rest.wrist.components(wrist_rotation);
    let achieved = (forearm * twist_rotation * wrist_rotation).normalize();
    WristSplit {
        pronation,
        flexion: components.flexion,
        deviation: components.abduction,
        twist_rotation,
        wrist_rotation,
        achieved,
        error: achieved.angle_between(wanted_hand.normalize()),
    }
}

/// An angle brought into (−π, π].
fn wrap_angle(a: f32) -> f32 {
    let wrapped =
        (a + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI;
    if wrapped <= -std::f32::consts::PI {
        wrapped + std::f32::consts::TAU
    } else {
        wrapped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rest(side: Side) -> HandRestAxes {
        let m = |v: Vec3| Vec3::new(v.x * -side.sign(), v.y, v.z);
        // H-Anim default right arm: the hand a few degrees off the forearm's axis.
        HandRestAxes::from_joint_centres(
            side,
            m(Vec3::new(-0.1949, 1.1388, -0.0620)),
            m(Vec3::new(-0.1959, 0.8694, -0.0521)),
            m(Vec3::new(-0.1972, 0.7849, -0.0468)),
        )
    }

    #[test]
    fn a_rotation_and_its_negated_quaternion_split_alike() {
        let rest = rest(Side::Right);
        let wanted = rest.twist(30f32.to_radians())
            * Quat::from_axis_angle(rest.wrist.flexion_axis, 60f32.to_radians());
        for q in [wanted, -wanted] {
            let split = split_hand_rotation(Quat::IDENTITY, q, &rest);
            assert!(split.error < 1e-3, "{}", split.error.to_degrees());
            assert!((split.pronation.to_degrees() - 30.0).abs() < 0.5);
            assert!((split.flexion.to_degrees() - 60.0).abs() < 0.5);
        }
    }

    #[test]
    fn the_split_stays_within_the_avatars_limits_on_both_sides() {
        // Pronation 50°, extension 60°, radial deviation 15°: inside each range, but past
        // the wrist's elliptical cone (60/70, 15/20 → 1.14 > 1).
        for side in [Side::Left, Side::Right] {
            let rest = rest(side);
            let swing = rest.wrist.flexion_axis * -60f32.to_radians()
                + rest.wrist.abduction_axis * 15f32.to_radians();
            let wanted = rest.twist(50f32.to_radians()) * Quat::from_scaled_axis(swing);
            let split = split_hand_rotation(Quat::IDENTITY, wanted, &rest);
            assert!(rest.forearm.excess(split.twist_rotation) < 1e-4);
            assert!(rest.wrist.excess(split.wrist_rotation) < 1e-4);
            assert!(
                split.error > 1f32.to_radians(),
                "the cone's corner is out of reach"
            );
            assert!(split.error < 10f32.to_radians());
            assert!((split.pronation.to_degrees() - 50.0).abs() < 0.5);
        }
    }
}
