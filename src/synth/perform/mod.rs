//! The performer (issue 5): a sequence of signs and an avatar → an [`Animation`].
//!
//! The pipeline inside, one job per file: [`plan`] turns each sign's motion tree into one
//! [`track::Track`] per hand — strokes ([`path`] shapes, [`course`] time courses,
//! [`local_motion`] wrist and finger movements) sized by [`sizes`] and timed by [`timing`];
//! [`resolve`] places a track in space (transitions bowed around the body by [`detour`]) (goals from the [`goal::PostureSource`] become wrist
//! targets through the hand's [`hand_point`] kinematics); [`score`] lays the signs out on
//! both hands' [`timeline`]s, blending each into the next, from rest to rest; the
//! [`performer`] drives the [`channels`] (damped controllers following the references read
//! ahead by their lag), solves the arms by IK every frame, one [`hand_run`] per hand, the
//! other hand first (the wrist kept out of the torso and neck, the hand out of the head, the
//! dominant hand out of the other, by [`clearance`], its way round the other planned by
//! [`apart`]), adds [`ambient`] motion and writes
//! the poses. See `docs/synthesis.md`, "Performer".

pub mod ambient;
pub mod apart;
pub mod channels;
pub mod clearance;
pub mod continuity;
pub mod course;
pub mod detour;
pub mod feedforward;
pub mod goal;
pub mod hand_point;
pub mod hand_run;
pub mod local_motion;
pub mod options;
pub mod path;
pub mod performer;
pub mod placement;
pub mod plan;
pub mod pose_writer;
pub mod random;
pub mod reference;
pub mod resolve;
pub mod score;
pub mod shape;
pub mod sizes;
pub mod timeline;
pub mod timing;
pub mod track;

pub use goal::{GoalWarning, HandGoal, HandNow, HandPart, PlaceGoal, PostureGoals, PostureSource};
pub use options::{PerformOptions, SignInput};
pub use performer::Performer;
pub use placement::PlacerSource;

use crate::avatar::Avatar;
use crate::synth::Animation;

/// Perform `signs` on `avatar`: the one-shot entry point (`signloom animate`, tests). The
/// editor keeps a [`Performer`] instead, which keeps the rigs and the placer's handshape
/// cache between performances. An avatar whose skeleton cannot drive the arms gives a
/// one-frame animation at rest with the reason as a warning.
pub fn perform(avatar: &Avatar, signs: &[SignInput], options: &PerformOptions) -> Animation {
    match Performer::new(avatar) {
        Ok(mut performer) => performer.perform(signs, options),
        Err(error) => performer::unperformable(avatar, signs.len(), &error, options),
    }
}
pub use score::Score;
