//! What a posture asks of each hand, as the performer consumes it: where the notated hand
//! part should be, the hand's rotation and its shape — each optional, because a target
//! posture may change only some of them. Postures are resolved on the avatar by
//! [`PostureSource`] (the location resolution lives in `synth::place`).

use glam::{Quat, Vec3};

use super::shape::ShapeVector;
use crate::avatar::JointId;
use crate::notation::Span;
use crate::phonology::{Posture, SignFlags};
use crate::synth::{Side, WarningKind};

/// A point fixed to the hand: the notated hand part (fingertip, palm centre, …).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandPart {
    /// The joint the point moves with (the wrist or a finger joint).
    pub joint: JointId,
    /// Offset from that joint's centre in its rest-aligned frame (m).
    pub offset: Vec3,
}

/// Where the notated hand part should arrive.
#[derive(Clone, Debug, PartialEq)]
pub struct PlaceGoal {
    /// World position the hand part should reach (m).
    pub target: Vec3,
    /// The hand part.
    pub part: HandPart,
    /// Distance from the site the notation asks for (m).
    pub wanted_distance: f32,
    /// What the place is, for the preview ("nose, touch").
    pub label: String,
}

/// What one posture asks of one hand.
#[derive(Clone, Debug, PartialEq)]
pub struct HandGoal {
    /// Which hand.
    pub side: Side,
    /// Where the hand part goes; `None` = the hand stays where it is.
    pub place: Option<PlaceGoal>,
    /// The hand's world rotation from rest; `None` = unchanged.
    pub rotation: Option<Quat>,
    /// The handshape; `None` = unchanged.
    pub shape: Option<ShapeVector>,
}

/// A problem met while resolving a posture, to be reported as a synthesis warning.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalWarning {
    /// Kind of problem.
    pub kind: WarningKind,
    /// In the transcriber's terms.
    pub message: String,
}

/// A posture resolved for both hands.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PostureGoals {
    /// The hand performing a one-handed sign, or the dominant hand of a two-handed one.
    pub dominant: Option<HandGoal>,
    /// The other hand, when the posture gives it something.
    pub nondominant: Option<HandGoal>,
    /// Problems met.
    pub warnings: Vec<GoalWarning>,
}

/// Where each hand is (reference) when a posture is resolved: what an unchanged aspect of a
/// target posture keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandNow {
    /// Which hand.
    pub side: Side,
    /// World position of the hand part last placed (m).
    pub part_position: Vec3,
    /// The hand's rotation.
    pub rotation: Quat,
}

/// What a posture means on one avatar: the performer asks, the placer answers.
pub trait PostureSource {
    /// Resolve `posture` of a sign with `flags`. `initial` is true for a sign's initial
    /// posture (whose unset parts take the defaults) and false for a target posture (whose
    /// unset parts stay as they are); `now` holds the hands' current references
    /// (dominant first). `span` locates the posture on the notation, for warnings.
    fn resolve(
        &mut self,
        posture: &Posture,
        flags: &SignFlags,
        initial: bool,
        now: [HandNow; 2],
        span: Option<Span>,
    ) -> PostureGoals;
}
