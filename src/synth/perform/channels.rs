//! One hand's controllers: the wrist position (a vector channel), the hand rotation (a
//! ball-joint channel along slerp paths) and the 24 handshape angles, each a damped
//! second-order tracker of its reference (`docs/synthesis.md` §1–3). The references are
//! read ahead by the tracking lag, so the hand arrives when the plan says.

use super::reference::HandRef;
use super::shape::{SHAPE_ANGLES, ShapeVector};
use crate::synth::controller::{
    CRITICAL_DAMPING, ControllerParams, FOLLOW_THROUGH_TIME_CONSTANT, ScalarState,
    StepCoefficients, VectorState,
};
use crate::synth::rotation::RotationChannel;

/// Time constant of the wrist-position channel (s): the follow-through spring of §3, ω = 40
/// rad/s, critically damped; it follows the minimum-jerk reference with a 50 ms lag that the
/// read-ahead cancels. (The incumbent drives hand location at "40" too.)
pub const POSITION_TIME_CONSTANT: f32 = FOLLOW_THROUGH_TIME_CONSTANT;
/// Time constant of the hand-rotation channel (s): the same spring, so position and rotation
/// arrive together and a hand part on a target stays there while the hand turns (the
/// feed-forward of `feedforward.rs` assumes one ω for all channels).
pub const ROTATION_TIME_CONSTANT: f32 = FOLLOW_THROUGH_TIME_CONSTANT;
/// Time constant of the handshape channels (s): the same spring; the handshape's own lead
/// (it completes at 0.8 of a transition) is planned in the reference instead.
pub const SHAPE_TIME_CONSTANT: f32 = FOLLOW_THROUGH_TIME_CONSTANT;

/// The controller dynamics of every channel, for one frame step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelDynamics {
    position: StepCoefficients,
    rotation: StepCoefficients,
    shape: StepCoefficients,
    /// How far ahead references are read (s): the channels' tracking lag 2ζ/ω.
    pub lead: f32,
    /// The channels' natural frequency ω (rad/s), for the feed-forward terms.
    pub omega: f32,
}

impl ChannelDynamics {
    /// The dynamics for a frame step of `dt` seconds.
    pub fn new(dt: f32) -> ChannelDynamics {
        let params = |tau: f32| {
            ControllerParams::new(tau, CRITICAL_DAMPING).expect("the channel constants are valid")
        };
        let step =
            |p: ControllerParams| p.step(dt.max(0.0)).expect("a finite, positive frame step");
        let position = params(POSITION_TIME_CONSTANT);
        ChannelDynamics {
            position: step(position),
            rotation: step(params(ROTATION_TIME_CONSTANT)),
            shape: step(params(SHAPE_TIME_CONSTANT)),
            lead: position.tracking_lag(),
            omega: position.natural_frequency(),
        }
    }
}

/// The controlled state of one hand.
#[derive(Clone, Debug, PartialEq)]
pub struct HandChannels {
    wrist: VectorState,
    rotation: RotationChannel,
    shape: [ScalarState; SHAPE_ANGLES],
}

impl HandChannels {
    /// At rest at `reference`.
    pub fn at(reference: &HandRef) -> HandChannels {
        HandChannels {
            wrist: VectorState::at_rest(reference.wrist),
            rotation: RotationChannel::at_rest(reference.rotation),
            shape: reference.shape.0.map(ScalarState::at_rest),
        }
    }

    /// One frame toward `reference`.
    pub fn step(&mut self, reference: &HandRef, dynamics: &ChannelDynamics) {
        if !reference.is_finite() {
            // Hold course rather than take a NaN in: the channels stay finite.
            return;
        }
        self.wrist.step(reference.wrist, &dynamics.position);
        self.rotation.set_target(reference.rotation);
        self.rotation.step(&dynamics.rotation);
        for (state, target) in self.shape.iter_mut().zip(reference.shape.0) {
            state.step(target, &dynamics.shape);
        }
    }

    /// The current wrist position, rotation and handshape, with `reference`'s hand part.
    pub fn current(&self, reference: &HandRef) -> HandRef {
        HandRef {
            wrist: self.wrist.position,
            rotation: self.rotation.orientation(),
            shape: ShapeVector(self.shape.map(|s| s.position)),
            part: reference.part,
        }
    }
}
