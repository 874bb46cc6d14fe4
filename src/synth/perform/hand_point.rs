//! Where a point fixed to the hand (a fingertip, a knuckle, the palm) is relative to the
//! wrist for a given handshape: forward kinematics of the hand's own joints, so the notated
//! hand part can be put on its target while the fingers move.

use glam::Vec3;

use super::goal::{HandPart, PinnedPart};
use super::reference::HandRef;
use super::shape::ShapeVector;
use crate::avatar::{Avatar, JointId};
use crate::synth::Side;
use crate::synth::handshape::DIGIT_JOINTS;
use crate::synth::place::hand_point::PointRequest;
use crate::synth::rig::{RigError, joint};

/// One joint of the hand chain.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ChainJoint {
    id: JointId,
    /// Index of the parent in the chain; `None` = the wrist.
    parent: Option<usize>,
    /// Rest offset from the parent joint's centre (m).
    offset: Vec3,
}

/// The hand's joints on one side of one avatar, wrist first.
#[derive(Clone, Debug, PartialEq)]
pub struct HandChain {
    side: Side,
    wrist: JointId,
    joints: Vec<ChainJoint>,
}

impl HandChain {
    /// The hand on `side` of `avatar`.
    pub fn new(avatar: &Avatar, side: Side) -> Result<HandChain, RigError> {
        let p = side.prefix();
        let wrist = joint(avatar, &format!("{p}radiocarpal"))?;
        let mut ids = Vec::with_capacity(DIGIT_JOINTS.len());
        for name in DIGIT_JOINTS {
            ids.push(joint(avatar, &format!("{p}{name}"))?);
        }
        let skeleton = &avatar.skeleton;
        let joints = ids
            .iter()
            .map(|&id| {
                let parent_id = skeleton.get(id).parent;
                let parent = parent_id.and_then(|pid| ids.iter().position(|&other| other == pid));
                let from = match parent {
                    Some(index) => skeleton.get(ids[index]).rest_centre,
                    None => skeleton.get(wrist).rest_centre,
                };
                ChainJoint {
                    id,
                    parent,
                    offset: skeleton.get(id).rest_centre - from,
                }
            })
            .collect();
        Ok(HandChain {
            side,
            wrist,
            joints,
        })
    }

    /// The wrist joint.
    pub fn wrist(&self) -> JointId {
        self.wrist
    }

    /// The hand part at the wrist centre (what is placed when the notation names no part).
    pub fn wrist_part(&self) -> HandPart {
        HandPart {
            joint: self.wrist,
            offset: Vec3::ZERO,
        }
    }

    /// The pinned point relative to the wrist centre (the blend of its two parts' points).
    pub fn pinned(&self, pin: &PinnedPart, shape: &ShapeVector) -> Vec3 {
        if pin.from == pin.to || pin.weight >= 1.0 {
            return self.point(&pin.to, shape);
        }
        if pin.weight <= 0.0 {
            return self.point(&pin.from, shape);
        }
        self.point(&pin.from, shape)
            .lerp(self.point(&pin.to, shape), pin.weight)
    }

    /// The point solve's request that puts `reference`'s pinned part where the plan has it,
    /// the hand turned as planned.
    pub fn request(&self, reference: &HandRef) -> PointRequest {
        let hand_point = self.pinned(&reference.part, &reference.shape);
        PointRequest {
            hand_point,
            target: reference.wrist + reference.rotation * hand_point,
            hand_rotation: reference.rotation,
            swivel_offset: reference.swivel_offset,
        }
    }

    /// Position of `part` relative to the wrist centre, in the hand's rest frame, for the
    /// handshape `shape`. A part on a joint outside the hand counts as the wrist centre
    /// plus its offset.
    pub fn point(&self, part: &HandPart, shape: &ShapeVector) -> Vec3 {
        let Some(index) = self.joints.iter().position(|j| j.id == part.joint) else {
            return part.offset;
        };
        let rotations = shape.to_pose().joint_rotations(self.side);
        // A point in a joint's frame is `offset + R·p` in its parent's; walk up to the wrist.
        let mut point = part.offset;
        let mut current = Some(index);
        while let Some(i) = current {
            let j = &self.joints[i];
            point = j.offset + rotations[i] * point;
            current = j.parent;
        }
        point
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;
    use crate::phonology::Handshape;
    use crate::synth::handshape::{HandshapeSpec, solve_handshape};
    use crate::synth::rig::hand_geometry;

    #[test]
    fn fingertips_agree_with_the_handshape_solver() {
        let avatar = default_avatar();
        for side in [Side::Left, Side::Right] {
            let chain = HandChain::new(&avatar, side).unwrap();
            let geometry = hand_geometry(&avatar, side).unwrap();
            let pose =
                solve_handshape(&HandshapeSpec::base(Handshape::Pinch12), &geometry).unwrap();
            let tips = pose.tips(&geometry, side);
            let shape = ShapeVector::from_pose(&pose);
            let tip_site = avatar
                .skeleton
                .end_sites()
                .iter()
                .find(|s| s.name == format!("{}carpal_distal_phalanx_2_tip", side.prefix()))
                .unwrap();
            let part = HandPart {
                joint: tip_site.parent,
                offset: tip_site.offset,
            };
            let p = chain.point(&part, &shape);
            assert!(p.distance(tips[1]) < 1e-4, "{side:?}: {p} vs {}", tips[1]);
            assert_eq!(chain.point(&chain.wrist_part(), &shape), Vec3::ZERO);
        }
    }
}
