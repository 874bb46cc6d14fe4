//! The placer as the performer's posture source: `synth::place` resolves each posture on the
//! avatar; this adapter turns its hand states into goals and remembers the last posture, so
//! a target that changes only the handshape keeps the rest, and hold-over has something to
//! hold.

use super::goal::HandPart;
use super::goal::{GoalWarning, HandGoal, HandNow, PlaceGoal, PostureGoals, PostureSource};
use super::shape::ShapeVector;
use crate::avatar::Avatar;
use crate::notation::Span;
use crate::phonology::{Location, Posture, SignFlags};
use crate::synth::place::{HandState, Placer, ResolvedPosture};

/// Postures resolved by a [`Placer`] on one avatar.
pub struct PlacerSource<'a> {
    /// The placer (its handshape cache outlives one performance).
    pub placer: &'a mut Placer,
    /// The avatar.
    pub avatar: &'a Avatar,
    /// The posture resolved last, in this performance.
    pub previous: Option<ResolvedPosture>,
}

fn goal(state: &HandState, place: bool) -> HandGoal {
    HandGoal {
        side: state.side,
        place: place.then(|| PlaceGoal {
            target: state.target,
            part: HandPart {
                joint: state.hand_joint,
                offset: state.hand_offset,
            },
            wanted_distance: state.wanted_distance,
            label: state.label.clone(),
            with_other_hand: state.with_other_hand,
        }),
        rotation: Some(state.rotation),
        shape: Some(ShapeVector::from_pose(&state.hand)),
        // The offset was chosen where the placer put the hand; a posture left where the
        // movement takes it keeps the offset it comes with (NGT OF: one chosen for palms up
        // at the chest centre, −116°, crossed the elbows where the hands really end).
        swivel_offset: place.then_some(state.swivel_offset),
    }
}

impl PostureSource for PlacerSource<'_> {
    fn resolve(
        &mut self,
        posture: &Posture,
        flags: &SignFlags,
        initial: bool,
        _now: [HandNow; 2],
        _span: Option<Span>,
    ) -> PostureGoals {
        let previous = self.previous.as_ref();
        let resolved = if initial {
            self.placer.resolve(self.avatar, previous, posture, flags)
        } else {
            self.placer
                .resolve_target(self.avatar, previous, posture, flags)
        };
        // A target posture without a location leaves the hands where the movement took them;
        // the placer would put them back at the previous posture's location.
        let place = initial || posture.location.is_some();
        let goals = PostureGoals {
            dominant: Some(goal(&resolved.dominant, place)),
            nondominant: resolved.nondominant.as_ref().map(|s| goal(s, place)),
            warnings: resolved
                .warnings
                .iter()
                .map(|w| GoalWarning {
                    kind: w.kind,
                    message: w.message.clone(),
                })
                .collect(),
        };
        self.previous = Some(resolved);
        goals
    }

    fn locate(
        &mut self,
        location: &Location,
        flags: &SignFlags,
        dominant: bool,
    ) -> Option<PlaceGoal> {
        let posture = Posture {
            location: Some(location.clone()),
            ..Posture::default()
        };
        let resolved = self
            .placer
            .resolve(self.avatar, self.previous.as_ref(), &posture, flags);
        let state = if dominant {
            Some(&resolved.dominant)
        } else {
            resolved.nondominant.as_ref()
        };
        state.and_then(|s| goal(s, true).place)
    }
}
