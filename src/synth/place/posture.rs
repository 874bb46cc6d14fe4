//! A solved arm and hand written into the avatar's [`Pose`] as local joint rotations.

use glam::{Quat, Vec3};

use crate::avatar::{Avatar, Pose};
use crate::synth::arm::ArmPose;
use crate::synth::handshape::{DIGIT_JOINTS, HandGeometry, HandPose};
use crate::synth::rig::{RigError, joint};
use crate::synth::side::Side;

/// Write an arm and hand into `pose` (rotations local to each joint's parent, as the
/// avatar's forward kinematics wants them). The spine is assumed at rest.
pub fn write_arm(
    avatar: &Avatar,
    side: Side,
    arm: &ArmPose,
    hand: &HandPose,
    pose: &mut Pose,
) -> Result<(), RigError> {
    let p = side.prefix();
    let clavicle = arm.clavicle_rotation;
    pose.set_rotation(joint(avatar, &format!("{p}sternoclavicular"))?, clavicle);
    pose.set_rotation(
        joint(avatar, &format!("{p}acromioclavicular"))?,
        Quat::IDENTITY,
    );
    pose.set_rotation(
        joint(avatar, &format!("{p}shoulder"))?,
        clavicle.conjugate() * arm.shoulder_rotation,
    );
    pose.set_rotation(
        joint(avatar, &format!("{p}elbow"))?,
        arm.shoulder_rotation.conjugate() * arm.forearm_rotation,
    );
    pose.set_rotation(
        joint(avatar, &format!("{p}radiocarpal"))?,
        arm.forearm_rotation.conjugate() * arm.hand_rotation,
    );
    for (name, rotation) in DIGIT_JOINTS.iter().zip(hand.joint_rotations(side)) {
        pose.set_rotation(joint(avatar, &format!("{p}{name}"))?, rotation);
    }
    Ok(())
}

/// The fingertip (digit 1 = thumb … 5) of `hand` on `geometry`, relative to the wrist in the
/// rest frame of a hand on `side`.
pub fn fingertip(hand: &HandPose, geometry: &HandGeometry, side: Side, digit: u8) -> Vec3 {
    let tips = hand.tips(geometry, side);
    tips[usize::from(digit.clamp(1, 5)) - 1]
}
