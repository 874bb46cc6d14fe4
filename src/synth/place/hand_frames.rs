//! The posed hand seen from its wrist: the frame of every digit joint relative to the wrist
//! centre in the hand's rest frame, so that any site on the hand (a fingertip, a knuckle, the
//! palm) can be turned into a point the arm solve can place, and a site on a posed hand
//! into a world position.

use glam::{Quat, Vec3};

use crate::avatar::{Avatar, JointId, Site};
use crate::synth::arm::ArmPose;
use crate::synth::handshape::{DIGIT_JOINTS, HandPose};
use crate::synth::rig::{RigError, joint};
use crate::synth::side::Side;

/// The joints of one hand: the wrist and the 19 digit joints in [`DIGIT_JOINTS`] order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandJoints {
    /// The radiocarpal joint.
    pub wrist: JointId,
    /// The wrist's rest centre (m).
    pub wrist_centre: Vec3,
    /// The elbow (parent of the forearm-carried wrist sites).
    pub elbow: JointId,
    /// The shoulder (parent of the upper-arm sites).
    pub shoulder: JointId,
    /// Digit joints, [`DIGIT_JOINTS`] order.
    pub digits: [JointId; 19],
    /// Each digit joint's rest offset from its parent (m).
    offsets: [Vec3; 19],
    /// Index in `digits` of each digit joint's parent; `None` = the wrist.
    parents: [Option<usize>; 19],
}

impl HandJoints {
    /// The joints of `side`'s hand on `avatar`.
    pub fn new(avatar: &Avatar, side: Side) -> Result<HandJoints, RigError> {
        let p = side.prefix();
        let wrist = joint(avatar, &format!("{p}radiocarpal"))?;
        let mut digits = [wrist; 19];
        for (slot, name) in digits.iter_mut().zip(DIGIT_JOINTS) {
            *slot = joint(avatar, &format!("{p}{name}"))?;
        }
        let skeleton = &avatar.skeleton;
        let offsets = digits.map(|id| skeleton.rest_offset(id));
        let parents = digits.map(|id| {
            skeleton
                .get(id)
                .parent
                .and_then(|parent| digits.iter().position(|d| *d == parent))
        });
        Ok(HandJoints {
            wrist,
            wrist_centre: skeleton.get(wrist).rest_centre,
            elbow: joint(avatar, &format!("{p}elbow"))?,
            shoulder: joint(avatar, &format!("{p}shoulder"))?,
            digits,
            offsets,
            parents,
        })
    }

    /// The frames of `hand` posed on a hand of `side`.
    pub fn frames(&self, hand: &HandPose, side: Side) -> HandFrames {
        let local = hand.joint_rotations(side);
        let mut frames = [(Vec3::ZERO, Quat::IDENTITY); 19];
        // DIGIT_JOINTS lists parents before children.
        for k in 0..19 {
            let (position, rotation) = match self.parents[k] {
                Some(parent) => frames[parent],
                None => (Vec3::ZERO, Quat::IDENTITY),
            };
            frames[k] = (position + rotation * self.offsets[k], rotation * local[k]);
        }
        HandFrames {
            joints: *self,
            frames,
        }
    }
}

/// Frames (position relative to the wrist centre, rotation from rest) of a posed hand's
/// digit joints, in the hand's rest frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandFrames {
    joints: HandJoints,
    frames: [(Vec3, Quat); 19],
}

impl HandFrames {
    /// The wrist's rest centre (m, world).
    pub fn wrist_centre(&self) -> Vec3 {
        self.joints.wrist_centre
    }

    /// The frame of `id` relative to the wrist, if it is the wrist or one of its digits.
    pub fn frame(&self, id: JointId) -> Option<(Vec3, Quat)> {
        if id == self.joints.wrist {
            return Some((Vec3::ZERO, Quat::IDENTITY));
        }
        let k = self.joints.digits.iter().position(|d| *d == id)?;
        Some(self.frames[k])
    }

    /// A point given in `id`'s rest-aligned frame, relative to the wrist in the hand's rest
    /// frame; `None` when `id` is not part of this hand.
    pub fn point(&self, id: JointId, offset: Vec3) -> Option<Vec3> {
        self.frame(id)
            .map(|(position, rotation)| position + rotation * offset)
    }

    /// A site's position and outward normal in the world, with the hand on the arm `arm`
    /// (sites on the hand, the forearm or the upper arm of that arm); `None` for sites on
    /// other joints.
    pub fn posed_site(&self, site: &Site, arm: &ArmPose) -> Option<(Vec3, Vec3)> {
        let joints = &self.joints;
        let (centre, rotation) = if site.parent == joints.shoulder {
            (arm.shoulder, arm.shoulder_rotation)
        } else if site.parent == joints.elbow {
            (arm.elbow, arm.forearm_rotation)
        } else {
            let (position, rotation) = self.frame(site.parent)?;
            (
                arm.wrist + arm.hand_rotation * position,
                arm.hand_rotation * rotation,
            )
        };
        Some((centre + rotation * site.offset, rotation * site.normal))
    }
}
