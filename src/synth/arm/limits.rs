//! Anatomical joint ranges of the arm (`avatars-animation.md` §3.4: AAOS column of Norkin &
//! White, *Measurement of Joint Motion*, Table A.1; Eaton's hand ranges) and the shoulder's
//! decomposition into the angles those ranges are stated in.

use glam::{Quat, Vec3};

use super::two_bone::BodyAxes;
use crate::metrics::JointRange;
use crate::numeric::atan2;
use crate::synth::Side;

/// Elbow flexion 0–150° (AAOS), from the avatar's rest pose (as its elbow limits measure
/// it). Forearm pronation/supination and the wrist's ranges are taken from the avatar's own
/// joint limits (`HandRestAxes`), which hold the same AAOS figures.
pub const ELBOW_FLEXION: JointRange = JointRange::degrees(0.0, 150.0);
/// Humeral internal (+) / external (−) rotation, as [`ShoulderAngles::rotation`] measures it.
/// AAOS gives 70° internal / 90° external, measured clinically at 90° abduction. The twist
/// measured here is relative to the shortest-arc swing out of the hanging pose, which adds
/// the arm's horizontal adduction: a hand placed on the front of the opposite shoulder (a
/// posture every signer reaches) measures ≈ 90° here. Internal is therefore widened to 100°
/// until a clinical (plane-of-elevation) twist reference replaces this one.
pub const SHOULDER_ROTATION: JointRange = JointRange::degrees(-90.0, 100.0);

/// Largest upper-arm elevation (degrees from hanging) per plane of elevation (degrees:
/// 0 = abduction, out to the side; 90 = flexion, forward; 180 = across the body; −90 =
/// extension, back). From AAOS: flexion and abduction 180°, extension 60°, horizontal
/// adduction 135° from the abduction plane (so the arm can still rise fully at 135°); the
/// straight-across and straight-back planes are blocked by the torso below ≈ 35° (my
/// estimate, the torso capsule check handles actual contact). Linear between rows.
const SHOULDER_ELEVATION_LIMITS: [(f32, f32); 6] = [
    (-180.0, 35.0),
    (-90.0, 60.0),
    (0.0, 180.0),
    (90.0, 180.0),
    (135.0, 180.0),
    (180.0, 35.0),
];

/// A shoulder rotation in the terms its limits are given in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShoulderAngles {
    /// Angle of the upper arm from hanging straight down (radians).
    pub elevation: f32,
    /// Plane of elevation (radians): 0 = sideways out, +π/2 = forward, ±π = across/back.
    pub plane: f32,
    /// Humeral rotation about its own axis (radians, + = internal), measured from the
    /// shortest-arc swing out of the rest pose.
    pub rotation: f32,
}

impl ShoulderAngles {
    /// Decompose a shoulder rotation (world axes, relative to `rest_axis` hanging and
    /// `rest_hinge`) for an arm on `side` of a body with axes `body`.
    pub fn from_rotation(
        rotation: Quat,
        rest_axis: Vec3,
        rest_hinge: Vec3,
        side: Side,
        body: &BodyAxes,
    ) -> Self {
        let axis = rotation * rest_axis;
        let down = -body.up;
        let elevation = axis.dot(down).clamp(-1.0, 1.0).acos();
        let plane = atan2(axis.dot(body.forward), axis.dot(body.outward(side)));
        let swing = Quat::from_rotation_arc(rest_axis, axis);
        let swung_hinge = swing * rest_hinge;
        let hinge = rotation * rest_hinge;
        let twist = atan2(swung_hinge.cross(hinge).dot(axis), swung_hinge.dot(hinge));
        // +twist about the upper arm (which points down at rest) turns a bent forearm
        // medially on the left arm: internal rotation. The right arm is the mirror.
        ShoulderAngles {
            elevation,
            plane,
            rotation: twist * side.sign(),
        }
    }

    /// The largest elevation allowed in this plane (radians).
    pub fn max_elevation(&self) -> f32 {
        let plane = self.plane.to_degrees();
        let rows = SHOULDER_ELEVATION_LIMITS;
        for pair in rows.windows(2) {
            let ((p0, e0), (p1, e1)) = (pair[0], pair[1]);
            if plane <= p1 {
                let f = ((plane - p0) / (p1 - p0)).clamp(0.0, 1.0);
                return (e0 + (e1 - e0) * f).to_radians();
            }
        }
        rows[rows.len() - 1].1.to_radians()
    }

    /// Total excess beyond the shoulder's limits (radians; 0 when within).
    pub fn excess(&self) -> f32 {
        (self.elevation - self.max_elevation()).max(0.0) + SHOULDER_ROTATION.excess(self.rotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    #[test]
    fn forward_flexion_is_plane_ninety() {
        // Left arm raised forward to horizontal: rotation about −X by 90° takes −Y to +Z.
        let q = Quat::from_axis_angle(Vec3::NEG_X, FRAC_PI_2);
        let a =
            ShoulderAngles::from_rotation(q, Vec3::NEG_Y, Vec3::NEG_X, Side::Left, &BodyAxes::REST);
        assert!((a.elevation - FRAC_PI_2).abs() < 1e-5);
        assert!((a.plane - FRAC_PI_2).abs() < 1e-5);
        assert!(a.rotation.abs() < 1e-5);
        assert_eq!(a.excess(), 0.0);
    }

    #[test]
    fn reaching_far_back_exceeds_extension() {
        // Arm swung 80° straight back (extension limit 60°).
        let q = Quat::from_axis_angle(Vec3::X, 80f32.to_radians());
        let a = ShoulderAngles::from_rotation(
            q,
            Vec3::NEG_Y,
            Vec3::NEG_X,
            Side::Right,
            &BodyAxes::REST,
        );
        assert!(
            (a.excess().to_degrees() - 20.0).abs() < 0.5,
            "{}",
            a.excess().to_degrees()
        );
    }

    #[test]
    fn internal_rotation_sign_mirrors() {
        let twist_left = Quat::from_axis_angle(Vec3::NEG_Y, 0.5);
        let l = ShoulderAngles::from_rotation(
            twist_left,
            Vec3::NEG_Y,
            Vec3::NEG_X,
            Side::Left,
            &BodyAxes::REST,
        );
        let r = ShoulderAngles::from_rotation(
            twist_left.inverse(),
            Vec3::NEG_Y,
            Vec3::NEG_X,
            Side::Right,
            &BodyAxes::REST,
        );
        assert!((l.rotation - r.rotation).abs() < 1e-5);
        assert!(l.rotation > 0.0);
    }
}
