//! One arm, start to finish: clavicle help, swivel choice, two-bone solve, wrist split.

use glam::{Quat, Vec3};

use super::girdle::clavicle_help;
use super::swivel::{SwivelConstraints, choose_swivel, preferred_swivel};
use super::two_bone::{ArmLengths, BodyAxes, ElbowCircle, RestArm};
use super::wrist::{HandRestAxes, split_hand_rotation};
use crate::metrics::Capsule;
use crate::synth::Side;

/// A wrist that misses its target by more than this (m) is reported as unreachable: 1 mm,
/// the touch-contact accuracy the tests demand (issue 5).
pub const REACH_TOLERANCE: f32 = 1e-3;
/// A hand rotation missed by more than this (radians) is reported: 1°, well inside the
/// 22.5° orientation pass mark of §5 item 6, so any visible compromise is reported.
pub const ORIENTATION_TOLERANCE: f32 = 1.0_f32.to_radians();

/// The fixed facts about one arm of one avatar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmRig {
    /// Which arm.
    pub side: Side,
    /// Sternoclavicular joint centre (the clavicle's pivot).
    pub sternoclavicular: Vec3,
    /// Shoulder (glenohumeral) centre with the clavicle at rest.
    pub shoulder: Vec3,
    /// Segment lengths.
    pub lengths: ArmLengths,
    /// Rest pose of the arm.
    pub rest: RestArm,
    /// Rest axes of the hand.
    pub hand_rest: HandRestAxes,
    /// The torso's axes.
    pub body: BodyAxes,
    /// A point of the mid-sagittal plane (e.g. between the sternoclavicular joints).
    pub midline: Vec3,
    /// Upper-arm radius at the elbow (m).
    pub upper_arm_radius: f32,
    /// Forearm radius (m).
    pub forearm_radius: f32,
}

/// What the arm must keep clear of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmEnvironment {
    /// Torso proxy.
    pub torso: Option<Capsule>,
    /// Head proxy.
    pub head: Option<Capsule>,
    /// Minimum gap wanted between arm and torso/head surfaces (m).
    pub clearance: f32,
}

/// One IK request.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmRequest {
    /// Where the wrist centre should be.
    pub wrist: Vec3,
    /// The wanted world rotation of the hand (from rest), if any.
    pub hand_rotation: Option<Quat>,
    /// A notated or continuity-imposed swivel angle that replaces the heuristic's.
    pub swivel: Option<f32>,
    /// Whether the clavicle may help.
    pub use_clavicle: bool,
}

/// The solved arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPose {
    /// Clavicle rotation about the sternoclavicular joint (world, from rest).
    pub clavicle_rotation: Quat,
    /// Shoulder centre after the clavicle moved.
    pub shoulder: Vec3,
    /// Elbow centre.
    pub elbow: Vec3,
    /// Wrist centre reached.
    pub wrist: Vec3,
    /// Upper-arm world rotation (from rest).
    pub shoulder_rotation: Quat,
    /// Elbow flexion (radians, 0 = straight).
    pub elbow_flexion: f32,
    /// Forearm world rotation including its twist (from rest).
    pub forearm_rotation: Quat,
    /// Hand world rotation reached (from rest).
    pub hand_rotation: Quat,
    /// Forearm pronation (+) / supination (−), radians.
    pub pronation: f32,
    /// Wrist palmar flexion (+) / extension (−), radians.
    pub wrist_flexion: f32,
    /// Wrist radial (+) / ulnar (−) deviation, radians.
    pub wrist_deviation: f32,
    /// The swivel angle used.
    pub swivel: f32,
    /// Distance by which the wrist target was missed (m).
    pub shortfall: f32,
    /// Angle by which the wanted hand rotation was missed (radians).
    pub orientation_error: f32,
    /// True when no swivel angle met every clearance and shoulder limit.
    pub constraints_violated: bool,
}

impl ArmPose {
    /// Whether the wrist reached its target within [`REACH_TOLERANCE`].
    pub fn reached(&self) -> bool {
        self.shortfall <= REACH_TOLERANCE
    }

    /// Whether the hand reached its wanted rotation within [`ORIENTATION_TOLERANCE`].
    pub fn oriented(&self) -> bool {
        self.orientation_error <= ORIENTATION_TOLERANCE
    }
}

/// What a solve takes from the wrist target alone: the clavicle's help and the elbow's
/// circle. Solving one wrist at several swivel angles (the wrist-friendly swivel search
/// samples 29) shares them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WristReach {
    clavicle_rotation: Quat,
    shoulder: Vec3,
    circle: ElbowCircle,
}

impl WristReach {
    /// The reach of `rig` toward a wrist at `wrist`, the clavicle helping or not.
    pub fn new(rig: &ArmRig, wrist: Vec3, use_clavicle: bool) -> WristReach {
        let (clavicle_rotation, shoulder) = if use_clavicle {
            let help = clavicle_help(
                rig.sternoclavicular,
                rig.shoulder,
                wrist,
                rig.midline,
                rig.lengths,
                rig.side,
                &rig.body,
            );
            (help.rotation, help.shoulder)
        } else {
            (Quat::IDENTITY, rig.shoulder)
        };
        let circle = ElbowCircle::new(shoulder, rig.lengths, &rig.rest, wrist, rig.side, &rig.body);
        WristReach {
            clavicle_rotation,
            shoulder,
            circle,
        }
    }

    /// The seed's swivel angle for this reach (before constraints).
    pub fn rules_swivel(&self, rig: &ArmRig) -> f32 {
        preferred_swivel(
            self.shoulder,
            self.circle.wrist,
            rig.midline,
            rig.lengths.upper_arm + rig.lengths.forearm,
            rig.side,
            &rig.body,
        )
    }
}

/// Solve one arm for one request.
pub fn solve_arm(rig: &ArmRig, environment: &ArmEnvironment, request: &ArmRequest) -> ArmPose {
    let reach = WristReach::new(rig, request.wrist, request.use_clavicle);
    solve_reach(
        rig,
        environment,
        &reach,
        request.hand_rotation,
        request.swivel,
    )
}

/// Solve one arm along `reach`, the hand turned toward `hand_rotation` if given, the elbow at
/// `swivel` if given, else at the seed's angle (both then kept clear of the body by the
/// swivel search).
pub fn solve_reach(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    reach: &WristReach,
    hand_rotation: Option<Quat>,
    swivel: Option<f32>,
) -> ArmPose {
    let WristReach {
        clavicle_rotation,
        shoulder,
        circle,
    } = *reach;
    let preferred = swivel.unwrap_or_else(|| reach.rules_swivel(rig));
    let constraints = SwivelConstraints {
        torso: environment.torso,
        head: environment.head,
        upper_arm_radius: rig.upper_arm_radius,
        forearm_radius: rig.forearm_radius,
        clearance: environment.clearance,
        forearm: rig.rest.forearm_axis * rig.lengths.forearm,
    };
    let choice = choose_swivel(
        &circle,
        shoulder,
        &rig.rest,
        preferred,
        rig.side,
        &rig.body,
        &constraints,
    );
    let arm = choice.arm;
    let wanted = hand_rotation.unwrap_or(arm.forearm_rotation);
    let split = split_hand_rotation(arm.forearm_rotation, wanted, &rig.hand_rest);
    ArmPose {
        clavicle_rotation,
        shoulder,
        elbow: arm.elbow,
        wrist: arm.wrist,
        shoulder_rotation: arm.shoulder_rotation,
        elbow_flexion: arm.elbow_flexion,
        forearm_rotation: (arm.forearm_rotation * split.twist_rotation).normalize(),
        hand_rotation: split.achieved,
        pronation: split.pronation,
        wrist_flexion: split.flexion,
        wrist_deviation: split.deviation,
        swivel: choice.swivel,
        shortfall: arm.shortfall,
        orientation_error: if hand_rotation.is_some() {
            split.error
        } else {
            0.0
        },
        constraints_violated: choice.infeasible,
    }
}
