//! What a posture asks of each hand, as the performer consumes it: where the notated hand
//! part should be, the hand's rotation and its shape — each optional, because a target
//! posture may change only some of them. Postures are resolved on the avatar by
//! [`PostureSource`] (the location resolution lives in `synth::place`).

use glam::{Quat, Vec3};

use super::shape::ShapeVector;
use crate::avatar::JointId;
use crate::notation::Span;
use crate::phonology::{Location, Posture, SignFlags};
use crate::synth::{Side, WarningKind};

/// A point fixed to the hand: the notated hand part (fingertip, palm centre, …).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandPart {
    /// The joint the point moves with (the wrist or a finger joint).
    pub joint: JointId,
    /// Offset from that joint's centre in its rest-aligned frame (m).
    pub offset: Vec3,
}

/// The point of the hand kept on the planned path: one hand part, or on the way from one to
/// another (a transition between signs that name different parts, a brushing contact), so
/// that a change of part never makes the arm jump when the wrist cannot turn the hand as
/// planned.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PinnedPart {
    /// The part at weight 0.
    pub from: HandPart,
    /// The part at weight 1.
    pub to: HandPart,
    /// How far from `from` to `to` (0–1).
    pub weight: f32,
}

impl PinnedPart {
    /// Just `part`.
    pub fn at(part: HandPart) -> PinnedPart {
        PinnedPart {
            from: part,
            to: part,
            weight: 1.0,
        }
    }

    /// Whether `self` and `other` pin the same point of the hand: equal, or both one part
    /// at any weight (a hand holding still keeps blending between a part and itself).
    pub fn pins_same(&self, other: &PinnedPart) -> bool {
        self == other || (self.from == self.to && other.from == other.to && self.to == other.to)
    }

    /// The part a following movement starts from.
    pub fn current(&self) -> HandPart {
        if self.weight >= 0.5 {
            self.to
        } else {
            self.from
        }
    }

    /// On the way from this pin's current part to `to`, `weight` of the way.
    pub fn toward(&self, to: HandPart, weight: f32) -> PinnedPart {
        PinnedPart {
            from: self.current(),
            to,
            weight,
        }
    }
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
    /// Whether the place is against the other hand (on it, or in a constellation with it).
    pub with_other_hand: bool,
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
    /// The elbow's swivel offset from the seed's rules that lets the wrist turn the hand as
    /// wanted here (radians); `None` = unchanged.
    pub swivel_offset: Option<f32>,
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

    /// Where `location` is for the hand performing the sign (`dominant`) or the other one,
    /// and which part of that hand goes there: a place touched on the way (brushing). It
    /// does not change what later target postures keep.
    fn locate(
        &mut self,
        location: &Location,
        flags: &SignFlags,
        dominant: bool,
    ) -> Option<PlaceGoal>;
}
