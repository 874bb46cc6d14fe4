//! Synthesis: from targets to joint motion (Kennaway 2001, `docs/synthesis.md`).
//!
//! This module owns the kernels the performer is built from, each a pure function or a small
//! state machine over glam types: the damped joint [`controller`], the ball-joint
//! [`rotation`] channel, [`time_course`]s, the [`arm`] IK (two-bone with swivel, clavicle,
//! wrist split, joint limits), [`rig`] (the avatar seen by the kernels), [`place`] (static
//! postures: locations, hand parts, constellations, the posture solve), hand [`orientation`]
//! from the notated directions and [`handshape`] joint angles from the HamNoSys tables and
//! the hand's geometry; and the [`perform`]er that assembles them into an animation.

pub mod animation;
pub mod arm;
pub mod controller;
pub mod handshape;
pub mod head_zone;
pub mod orientation;
pub mod palm_zone;
pub mod perform;
pub mod place;
pub mod rig;
pub mod rotation;
pub mod side;
pub mod time_course;

pub use animation::{Animation, SignTiming, SynthWarning, TargetMark, WarningKind};
pub use controller::{
    ControllerError, ControllerParams, ScalarState, StepCoefficients, VectorState,
};
pub use rotation::RotationChannel;
pub use side::{MirrorFromRight, Side};
pub use time_course::{Kinematics, QuinticCourse, TimeCourseError};
