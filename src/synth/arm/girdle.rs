//! Shoulder-girdle help (§3.3): the clavicle rotates about the sternoclavicular joint to
//! carry the shoulder toward far and crossing targets, and shares high arm elevation
//! (scapulohumeral rhythm, Inman et al. 1944).

use glam::{Quat, Vec3};

use super::two_bone::{ArmLengths, BodyAxes};
use crate::metrics::JointRange;
use crate::synth::Side;

/// Reach, as a fraction of the full arm length, beyond which the clavicle starts to help (§3.3).
pub const CLAVICLE_REACH_FRACTION: f32 = 0.95;
/// Clavicle protraction (+, forward) / retraction (−) range: §3.3's 15–25° classic values.
pub const CLAVICLE_PROTRACTION: JointRange = JointRange::degrees(-15.0, 25.0);
/// Clavicle elevation (+) / depression (−) range: up to 30° at full arm elevation (§3.3);
/// depression ≈ 10° (my estimate; signing hardly uses it).
pub const CLAVICLE_ELEVATION: JointRange = JointRange::degrees(-10.0, 30.0);
/// Arm elevation above which the clavicle takes a share of it (§3.3: "above 90°").
const ELEVATION_SHARE_START: f32 = 90.0_f32.to_radians();
/// The clavicle's share of arm elevation beyond that (scapulohumeral rhythm 2 : 1 → ⅓).
const ELEVATION_SHARE: f32 = 1.0 / 3.0;
/// Fraction of a wrist's crossing past the midline that the shoulder follows forward.
/// My estimate, tuned so a reach to the opposite shoulder protracts ≈ 10°.
const CROSSING_SHARE: f32 = 0.25;

/// The clavicle's contribution to one reach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClavicleHelp {
    /// Clavicle rotation about the sternoclavicular joint (world axes, from rest).
    pub rotation: Quat,
    /// Protraction angle used (radians, + forward).
    pub protraction: f32,
    /// Elevation angle used (radians, + up).
    pub elevation: f32,
    /// Where the shoulder centre moves to.
    pub shoulder: Vec3,
}

/// How much the clavicle helps a reach from `shoulder` (rest) to `target`.
///
/// `sternoclavicular` is the clavicle's pivot; `midline` is any point of the mid-sagittal
/// plane (for the crossing measure). Both angles are clamped to their ranges.
pub fn clavicle_help(
    sternoclavicular: Vec3,
    shoulder: Vec3,
    target: Vec3,
    midline: Vec3,
    lengths: ArmLengths,
    side: Side,
    body: &BodyAxes,
) -> ClavicleHelp {
    let clavicle = shoulder - sternoclavicular;
    let clavicle_length = clavicle.length().max(1e-3);
    let reach = target - shoulder;
    let direction = reach.normalize_or(body.forward);
    let excess =
        (reach.length() - CLAVICLE_REACH_FRACTION * (lengths.upper_arm + lengths.forearm)).max(0.0);
    let mut protraction = excess * direction.dot(body.forward).max(0.0) / clavicle_length;
    let mut elevation = excess * direction.dot(body.up) / clavicle_length;

    let outward = body.outward(side);
    let past_midline = (midline - target).dot(outward).max(0.0);
    protraction += CROSSING_SHARE * past_midline / clavicle_length;

    let arm_elevation = direction.dot(-body.up).clamp(-1.0, 1.0).acos();
    elevation += ((arm_elevation - ELEVATION_SHARE_START) * ELEVATION_SHARE).max(0.0);

    let protraction = CLAVICLE_PROTRACTION.clamp(protraction);
    let elevation = CLAVICLE_ELEVATION.clamp(elevation);
    // Left clavicle points +X: protraction (forward) is about −up, elevation about +forward;
    // the right side mirrors both.
    let s = side.sign();
    let rotation = (Quat::from_axis_angle(body.up, -s * protraction)
        * Quat::from_axis_angle(body.forward, s * elevation))
    .normalize();
    ClavicleHelp {
        rotation,
        protraction,
        elevation,
        shoulder: sternoclavicular + rotation * clavicle,
    }
}
