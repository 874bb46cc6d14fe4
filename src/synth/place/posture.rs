//! The kernels under a posture: a solved arm and hand written into the avatar's [`Pose`] as
//! local joint rotations, and the placement of a hand point (a fingertip) on a target.

use glam::{Quat, Vec3};

use crate::avatar::{Avatar, Pose};
use crate::synth::arm::{ArmEnvironment, ArmPose, ArmRequest, ArmRig, solve_arm};
use crate::synth::handshape::{DIGIT_JOINTS, HandGeometry, HandPose};
use crate::synth::rig::{RigError, joint};
use crate::synth::side::Side;

/// Most rounds of "solve the arm, keep the hand rotation it reached, re-aim the wrist" when a
/// hand point (not the wrist) must reach a target (12 covers a wanted rotation 65° beyond the
/// wrist's limits).
const PLACEMENT_ROUNDS: usize = 12;
/// Placement stops once the hand point is this close to its target (m): 0.01 mm.
const PLACEMENT_TOLERANCE: f32 = 1e-5;

/// Write an arm and hand into `pose` (rotations local to each joint's parent, as the
/// avatar's forward kinematics wants them). The spine is assumed at rest.
pub fn write_arm(
    avatar: &Avatar,
    side: Side,
    arm: &ArmPose,
    hand: &HandPose,
    pose: &mut Pose,
) -> Result<(), RigError> {
    let p = side.prefix();
    let clavicle = arm.clavicle_rotation;
    pose.set_rotation(joint(avatar, &format!("{p}sternoclavicular"))?, clavicle);
    pose.set_rotation(
        joint(avatar, &format!("{p}acromioclavicular"))?,
        Quat::IDENTITY,
    );
    pose.set_rotation(
        joint(avatar, &format!("{p}shoulder"))?,
        clavicle.conjugate() * arm.shoulder_rotation,
    );
    pose.set_rotation(
        joint(avatar, &format!("{p}elbow"))?,
        arm.shoulder_rotation.conjugate() * arm.forearm_rotation,
    );
    pose.set_rotation(
        joint(avatar, &format!("{p}radiocarpal"))?,
        arm.forearm_rotation.conjugate() * arm.hand_rotation,
    );
    for (name, rotation) in DIGIT_JOINTS.iter().zip(hand.joint_rotations(side)) {
        pose.set_rotation(joint(avatar, &format!("{p}{name}"))?, rotation);
    }
    Ok(())
}

/// Solve the arm so that `hand_point` (given relative to the wrist in the hand's rest frame,
/// e.g. a fingertip from [`HandPose::tips`]) lands on `target` with the hand turned by
/// `hand_rotation` (world, from rest) as far as the wrist allows. The returned pose's
/// `orientation_error` is measured against the rotation finally asked for; compare
/// `hand_rotation` with the pose's to see how far the wanted one was missed.
pub fn place_hand_point(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    hand_point: Vec3,
    target: Vec3,
    hand_rotation: Quat,
) -> ArmPose {
    place_hand_point_from(rig, environment, hand_point, target, hand_rotation, None)
}

/// [`place_hand_point`] with a first guess of the rotation the wrist will reach (the previous
/// frame's, when a target moves along a path): the first wrist target then already allows for
/// the wrist's limits, and the rounds usually end after the first solve.
pub fn place_hand_point_from(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    hand_point: Vec3,
    target: Vec3,
    hand_rotation: Quat,
    reached_guess: Option<Quat>,
) -> ArmPose {
    let first_guess = reached_guess.unwrap_or(hand_rotation);
    let request = ArmRequest {
        wrist: target - first_guess * hand_point,
        hand_rotation: Some(hand_rotation),
        swivel: None,
        use_clavicle: true,
    };
    let mut request = request;
    let mut arm = solve_arm(rig, environment, &request);
    for _ in 0..PLACEMENT_ROUNDS {
        if (arm.wrist + arm.hand_rotation * hand_point).distance(target) < PLACEMENT_TOLERANCE {
            break;
        }
        // Ask for what the wrist could do, so the rotation stops changing between rounds.
        request.hand_rotation = Some(arm.hand_rotation);
        request.wrist = target - arm.hand_rotation * hand_point;
        arm = solve_arm(rig, environment, &request);
    }
    arm
}

/// The fingertip (digit 1 = thumb … 5) of `hand` on `geometry`, relative to the wrist in the
/// rest frame of a hand on `side`.
pub fn fingertip(hand: &HandPose, geometry: &HandGeometry, side: Side, digit: u8) -> Vec3 {
    let tips = hand.tips(geometry, side);
    tips[usize::from(digit.clamp(1, 5)) - 1]
}
