//! Hand orientation from a wanted hand rotation (§3.1 step 6): the twist about the forearm
//! axis is pronation/supination (done by the forearm), the rest is the wrist's swing split
//! into palmar flexion and radial deviation; each is clamped to its range and what could not
//! be reached is reported.

use glam::{Quat, Vec3};

use super::limits::{FOREARM_PRONATION, WRIST_DEVIATION, WRIST_FLEXION};
use crate::synth::Side;

/// The hand's rest axes (world), for measuring flexion and deviation. `distal` is also the
/// axis the forearm twists about, so it must be the rest forearm's axis
/// ([`HandRestAxes::along_forearm`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandRestAxes {
    /// Wrist → fingers at rest (the forearm axis; H-Anim: −Y).
    pub distal: Vec3,
    /// Out of the palm at rest (H-Anim: toward the thigh, i.e. medial).
    pub palmar: Vec3,
}

impl HandRestAxes {
    /// The rest hand of an arm whose rest elbow and wrist centres are given: distal along the
    /// rest forearm (the forearm twists about its own axis, so the twist axis must be the
    /// forearm's, or the twist would swing the wrist), palm toward the midline.
    pub fn along_forearm(side: Side, elbow: Vec3, wrist: Vec3) -> Self {
        let distal = (wrist - elbow).normalize_or(Vec3::NEG_Y);
        let medial = Vec3::X * -side.sign();
        HandRestAxes {
            distal,
            palmar: (medial - distal * medial.dot(distal)).normalize_or(medial),
        }
    }

    /// Toward the thumb at rest (H-Anim: +Z, forward).
    pub fn radial(&self, side: Side) -> Vec3 {
        self.palmar.cross(self.distal) * side.sign()
    }
}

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
/// rotation `forearm` (from rest, without twist) into twist and wrist swing within limits.
pub fn split_hand_rotation(
    side: Side,
    forearm: Quat,
    wanted_hand: Quat,
    rest: &HandRestAxes,
) -> WristSplit {
    let d = rest.distal.normalize();
    let p = (rest.palmar - d * rest.palmar.dot(d)).normalize();
    let r = rest.radial(side);
    let local = (forearm.conjugate() * wanted_hand).normalize();
    // Twist about d: project the quaternion's vector part on d.
    let along = Vec3::new(local.x, local.y, local.z).dot(d);
    let twist_angle = wrap_angle(2.0 * along.atan2(local.w));
    // +twist about the downward forearm axis pronates the left hand (palm −X → −Z); the
    // right hand is the mirror image.
    let pronation = FOREARM_PRONATION.clamp(twist_angle * side.sign());
    let twist_rotation = Quat::from_axis_angle(d, pronation * side.sign());
    let swing = twist_rotation.conjugate() * local;
    // The short way round: q and −q are the same rotation, but the scaled axis of a
    // quaternion with w < 0 is the long way (angle > π), which would put the flexion and
    // deviation on the wrong side (and make mirrored hands differ).
    let swing = if swing.w < 0.0 { -swing } else { swing };
    let vector = swing.to_scaled_axis();
    let swing_vector = vector - d * vector.dot(d);
    let flexion = WRIST_FLEXION.clamp(swing_vector.dot(d.cross(p)));
    let deviation = WRIST_DEVIATION.clamp(swing_vector.dot(d.cross(r)));
    let wrist_rotation = Quat::from_scaled_axis(d.cross(p) * flexion + d.cross(r) * deviation);
    let achieved = (forearm * twist_rotation * wrist_rotation).normalize();
    WristSplit {
        pronation,
        flexion,
        deviation,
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

    #[test]
    fn a_rotation_and_its_negated_quaternion_split_alike() {
        let rest = HandRestAxes::along_forearm(Side::Right, Vec3::new(0.0, 0.3, 0.0), Vec3::ZERO);
        // Wrist flexed 60° and pronated 30°: inside every limit.
        let wanted = Quat::from_axis_angle(Vec3::NEG_Y, -30f32.to_radians())
            * Quat::from_axis_angle(Vec3::Z, 60f32.to_radians());
        for q in [wanted, -wanted] {
            let split = split_hand_rotation(Side::Right, Quat::IDENTITY, q, &rest);
            assert!(split.error < 1e-3, "{}", split.error.to_degrees());
        }
    }
}
