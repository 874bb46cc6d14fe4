//! Writing a solved arm and hand into a pose, per frame, without looking joints up by name:
//! the same rotations as `synth::place::posture::write_arm` (tested equal), with the joint
//! ids found once per avatar.

use glam::Quat;

use crate::avatar::{Avatar, JointId, Pose};
use crate::synth::Side;
use crate::synth::arm::ArmPose;
use crate::synth::handshape::{DIGIT_JOINTS, HandPose};
use crate::synth::rig::{RigError, joint};

/// The joints of one arm and hand.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmJoints {
    side: Side,
    sternoclavicular: JointId,
    acromioclavicular: JointId,
    shoulder: JointId,
    elbow: JointId,
    wrist: JointId,
    digits: [JointId; 19],
}

impl ArmJoints {
    /// The joints of the arm on `side` of `avatar`.
    pub fn new(avatar: &Avatar, side: Side) -> Result<ArmJoints, RigError> {
        let p = side.prefix();
        let find = |name: &str| joint(avatar, &format!("{p}{name}"));
        let mut digits = [JointId(0); 19];
        for (slot, name) in digits.iter_mut().zip(DIGIT_JOINTS) {
            *slot = find(name)?;
        }
        Ok(ArmJoints {
            side,
            sternoclavicular: find("sternoclavicular")?,
            acromioclavicular: find("acromioclavicular")?,
            shoulder: find("shoulder")?,
            elbow: find("elbow")?,
            wrist: find("radiocarpal")?,
            digits,
        })
    }

    /// Write `arm` and `hand` as local rotations (the spine assumed at rest).
    pub fn write(&self, arm: &ArmPose, hand: &HandPose, pose: &mut Pose) {
        let clavicle = arm.clavicle_rotation;
        pose.set_rotation(self.sternoclavicular, clavicle);
        pose.set_rotation(self.acromioclavicular, Quat::IDENTITY);
        pose.set_rotation(self.shoulder, clavicle.conjugate() * arm.shoulder_rotation);
        pose.set_rotation(
            self.elbow,
            arm.shoulder_rotation.conjugate() * arm.forearm_rotation,
        );
        pose.set_rotation(
            self.wrist,
            arm.forearm_rotation.conjugate() * arm.hand_rotation,
        );
        for (id, rotation) in self.digits.iter().zip(hand.joint_rotations(self.side)) {
            pose.set_rotation(*id, rotation);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;
    use crate::synth::perform::shape::ShapeVector;
    use crate::synth::place::posture::{place_hand_point, write_arm};
    use crate::synth::rig::{arm_environment, arm_rig};
    use glam::Vec3;

    #[test]
    fn writes_what_the_placer_writes() {
        let avatar = default_avatar();
        for side in [Side::Left, Side::Right] {
            let rig = arm_rig(&avatar, side).unwrap();
            let arm = place_hand_point(
                &rig,
                &arm_environment(&avatar),
                Vec3::new(0.0, -0.15, 0.0),
                Vec3::new(0.1 * side.sign(), 1.2, 0.3),
                Quat::from_rotation_x(-1.0),
            );
            let mut hand = ShapeVector::relaxed().to_pose();
            hand.thumb.sweep = 0.3;
            let (mut a, mut b) = (Pose::rest(&avatar.skeleton), Pose::rest(&avatar.skeleton));
            write_arm(&avatar, side, &arm, &hand, &mut a).unwrap();
            ArmJoints::new(&avatar, side)
                .unwrap()
                .write(&arm, &hand, &mut b);
            assert_eq!(a, b);
        }
    }
}
