//! Static postures on the avatar (issue 5 "Location"; `docs/synthesis.md` §7): from a
//! phonology [`Posture`](crate::phonology::Posture), the sign's flags and the previous
//! posture, where each active hand's notated part must be, how the hand is shaped and turned,
//! and the arms solved for it.
//!
//! API: [`Placer::new`] (one avatar, one dominant side; caches solved handshapes and
//! co-reference names) → [`Placer::resolve`] → [`ResolvedPosture`] (a [`HandState`] per
//! active hand: configuration, [`HandPose`](crate::synth::handshape::HandPose), wanted
//! rotation, hand part as joint + offset and as a wrist-relative point, target, wanted
//! distance, label, solved [`ArmPose`](crate::synth::arm::ArmPose); plus [`PlaceWarning`]s).
//! [`Placer::solve_arm_at`] re-solves one arm for a moved target (warm-started from the
//! previous frame), [`Placer::write_pose`] writes both arms and hands into a pose.
//!
//! Files: [`config`] (per-hand configuration, symmetry), `orient` (rotation with defaults),
//! `shapes` (handshape cache), [`hand_frames`] (the posed hand seen from its wrist), `parts`
//! (notated and default hand parts), `location` (sites, grid, distances), `resolve` (which
//! hand goes where and first, co-reference), `spots` (the target each plan gives: body, other
//! hand, constellation), `nudge` (a place in space, or a pair of hands meeting there, moved
//! within its location so the hands can turn as notated), `placements` (recent answers kept
//! for the next keystroke), `placer` (the [`Placer`]), [`hand_point`] and
//! `point_reach` (a hand point on a target, exactly, with the elbow helping the wrist),
//! [`posture`] (a solved arm and hand into a pose).

pub mod config;
pub mod hand_frames;
pub mod hand_point;
mod location;
mod nudge;
mod orient;
mod parts;
mod placements;
mod placer;
mod point_reach;
pub mod posture;
mod resolve;
mod shapes;
mod spots;
mod state;

pub use location::NEUTRAL_HEIGHT;
pub use parts::{FREE_DIGIT_REACH, TIE_DISTANCE};
pub use placer::{ORIENTATION_REPORT, Placer, PostureKind};
pub use shapes::DEFAULT_HANDSHAPE;
pub use state::{HandState, PlaceWarning, ResolvedPosture};
