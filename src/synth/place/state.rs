//! What a resolved posture is: per active hand, where its notated hand part must be, how the
//! hand is shaped and turned, and the arm solved for it; plus everything that could not be
//! done exactly as notated.

use glam::{Quat, Vec3};

use super::hand_frames::HandFrames;
use crate::avatar::JointId;
use crate::phonology::HandConfig;
use crate::synth::arm::ArmPose;
use crate::synth::handshape::HandPose;
use crate::synth::{Side, TargetMark, WarningKind};

/// A problem met while resolving or placing a posture. The performer locates it in time
/// and on the notation (`SynthWarning`).
#[derive(Clone, Debug, PartialEq)]
pub struct PlaceWarning {
    /// What kind of problem.
    pub kind: WarningKind,
    /// The hand it concerns, when it concerns one.
    pub side: Option<Side>,
    /// What happened, in the transcriber's terms.
    pub message: String,
}

impl PlaceWarning {
    /// A warning about one hand.
    pub fn hand(kind: WarningKind, side: Side, message: impl Into<String>) -> PlaceWarning {
        PlaceWarning {
            kind,
            side: Some(side),
            message: message.into(),
        }
    }
}

/// One hand at one posture.
#[derive(Clone, Debug, PartialEq)]
pub struct HandState {
    /// Which physical hand.
    pub side: Side,
    /// The accumulated configuration, as performed by this hand: symmetry mirroring and a
    /// left-dominant signer's mirroring already applied.
    pub config: HandConfig,
    /// The solved handshape.
    pub hand: HandPose,
    /// The wanted world rotation of the hand (from rest).
    pub rotation: Quat,
    /// The notated (or default) hand part is a point fixed in this joint's frame…
    pub hand_joint: JointId,
    /// …at this offset from the joint's centre, in the joint's rest-aligned frame (m), as
    /// [`TargetMark`] has it.
    pub hand_offset: Vec3,
    /// The same point relative to the wrist centre, in the hand's rest frame, with this
    /// handshape: what the arm solve puts on the target.
    pub hand_point: Vec3,
    /// World position where the hand part must be (m), in the frame of the body at rest.
    pub target: Vec3,
    /// Unit direction from the site toward the hand part (the site's outward normal, or the
    /// body's forward axis in neutral space): "close" and "touch" are measured along it.
    pub approach: Vec3,
    /// Distance from the site the notation asks for (m): 0 for touch, the avatar's `close`
    /// distance for close, and so on; in neutral space the grid point's gap in front of the
    /// trunk. `target` already includes it.
    pub wanted_distance: f32,
    /// What the target is, for overlays and warnings ("nose, touch").
    pub label: String,
    /// How far the elbow is swivelled from the seed's rules so the wrist can turn the hand as
    /// wanted (radians); kept along a movement so the elbow moves continuously.
    pub swivel_offset: f32,
    /// The arm solved for `target` at resolve time; the performer's warm start.
    pub arm: ArmPose,
    /// The posed hand's joint frames relative to the wrist (for sites on this hand).
    pub frames: HandFrames,
    /// Whether the notation places the hand against the other hand (on it, or the two in a
    /// constellation): the hands may meet there.
    pub with_other_hand: bool,
}

impl HandState {
    /// The target as the performer records it for the metrics and overlays.
    pub fn target_mark(&self, sign: usize, time: f32) -> TargetMark {
        TargetMark {
            sign,
            side: self.side,
            time,
            position: self.target,
            hand_joint: self.hand_joint,
            hand_offset: self.hand_offset,
            hand_rotation: Some(self.rotation),
            wanted_distance: self.wanted_distance,
            label: self.label.clone(),
            with_other_hand: self.with_other_hand,
        }
    }

    /// Where the hand part is with the arm solved at resolve time (m, world).
    pub fn reached_point(&self) -> Vec3 {
        self.arm.wrist + self.arm.hand_rotation * self.hand_point
    }
}

/// Both hands at one posture.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedPosture {
    /// The hand the notation's dominant-hand description applies to (on the non-dominant
    /// side for a sign flagged `nondominant`).
    pub dominant: HandState,
    /// The other hand, when it takes part (two-handed signs, a location on it, hold-over).
    pub nondominant: Option<HandState>,
    /// Everything that could not be done exactly as notated.
    pub warnings: Vec<PlaceWarning>,
}

impl ResolvedPosture {
    /// The active hands, dominant first.
    pub fn hands(&self) -> impl Iterator<Item = &HandState> {
        std::iter::once(&self.dominant).chain(self.nondominant.as_ref())
    }
}
