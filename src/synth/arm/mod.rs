//! Arm inverse kinematics (`avatars-animation.md` §3.1–3.4, Kennaway 2001).
//!
//! [`two_bone`] places the elbow on its circle for a swivel angle; [`swivel`] chooses that
//! angle by the seed's rules (elbow below the shoulder–wrist line, out for cross-body reaches,
//! clear of torso and head, shoulder within its limits); [`girdle`] lets the clavicle help on
//! far and crossing reaches; [`wrist`] splits a wanted hand rotation into forearm twist and
//! wrist flexion/deviation; [`limits`] holds the anatomical ranges; [`solve`] runs them in
//! order for one arm. All positions are world metres, all rotations world-axis rotations
//! relative to the rest pose.

pub mod girdle;
pub mod limits;
pub mod solve;
pub mod swivel;
pub mod two_bone;
pub mod wrist;

pub use girdle::{ClavicleHelp, clavicle_help};
pub use limits::ShoulderAngles;
pub use solve::{ArmEnvironment, ArmPose, ArmRequest, ArmRig, WristReach, solve_arm, solve_reach};
pub use swivel::{SwivelChoice, choose_swivel, preferred_swivel};
pub use two_bone::{
    ArmLengths, BodyAxes, ElbowCircle, RestArm, TwoBoneSolution, solve_on_circle, solve_two_bone,
};
pub use wrist::{HandRestAxes, WristSplit, split_hand_rotation};
