//! An arm solve for a point that rides on the forearm: with the wrist's angles held (the
//! hand turned a fixed way relative to the forearm), a hand point is rigidly attached to the
//! forearm, and placing it is a two-bone problem with a longer, bent second bone. Solved in
//! closed form: the elbow flexion from the shoulder–point distance (a sinusoid in the
//! flexion angle), the elbow on its circle about the shoulder–point axis by the usual swivel
//! rules, the shoulder rotation from the two bone directions.
//!
//! This is what places a contact exactly when the notated hand rotation is beyond the
//! wrist's limits: re-aiming the wrist with the rotation it reached does not converge there,
//! because the reachable rotation changes with the forearm, which moves with the wrist.

use glam::{Quat, Vec3};

use super::hand_point::PointRequest;

use crate::numeric::atan2;
use crate::synth::arm::swivel::SwivelConstraints;
use crate::synth::arm::{
    ArmEnvironment, ArmLengths, ArmPose, ArmRig, ElbowCircle, HandRestAxes, RestArm, choose_swivel,
    clavicle_help, preferred_swivel,
};

/// The hand held relative to the untwisted forearm (`hand = forearm · rotation`), with the
/// forearm twist and wrist angles that make it, all within the avatar's limits: what a wrist
/// split or a solved arm gave. Held, the angles do not change with the forearm, so the arm
/// placed with them needs no split of its own (it was 7 % of a typical sign's instructions,
/// re-deriving the angles the held rotation was made of).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldWrist {
    /// The hand's rotation relative to the untwisted forearm.
    pub rotation: Quat,
    /// Forearm pronation (+) / supination (−), radians.
    pub pronation: f32,
    /// Wrist palmar flexion (+) / extension (−), radians.
    pub flexion: f32,
    /// Wrist radial (+) / ulnar (−) deviation, radians.
    pub deviation: f32,
}

impl HeldWrist {
    /// The wrist angles of a solved `arm`, held.
    pub fn of(arm: &ArmPose, rest: &HandRestAxes) -> HeldWrist {
        let untwisted = (arm.forearm_rotation * rest.twist(arm.pronation).conjugate()).normalize();
        HeldWrist {
            rotation: untwisted.conjugate() * arm.hand_rotation,
            pronation: arm.pronation,
            flexion: arm.wrist_flexion,
            deviation: arm.wrist_deviation,
        }
    }

    /// The forearm twisted by `pronation`, the wrist straight.
    pub fn twisted(pronation: f32, rest: &HandRestAxes) -> HeldWrist {
        HeldWrist {
            rotation: rest.twist(pronation),
            pronation,
            flexion: 0.0,
            deviation: 0.0,
        }
    }
}

/// Solve `rig` so that `request.hand_point` (wrist-relative, hand rest frame) is at
/// `request.target` with the hand held at `held` relative to the untwisted forearm, the
/// elbow as near `elbow_hint` as it can be (else at the seed's swivel plus
/// `request.swivel_offset`); `flexion_hint` picks between two elbow flexions that give the
/// same distance (the nearer one). The reported orientation error is against
/// `request.hand_rotation`.
pub fn reach_point(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    held: &HeldWrist,
    request: &PointRequest,
    flexion_hint: f32,
    elbow_hint: Vec3,
) -> ArmPose {
    let (hand_point, target, wanted) = (request.hand_point, request.target, request.hand_rotation);
    let help = clavicle_help(
        rig.sternoclavicular,
        rig.shoulder,
        target,
        rig.midline,
        rig.lengths,
        rig.side,
        &rig.body,
    );
    let shoulder = help.shoulder;
    let l1 = rig.lengths.upper_arm;
    // The hand point in the untwisted forearm's rest frame, from the elbow: the second
    // "bone", flexing about the elbow's own hinge like the forearm does.
    let q = rig.rest.forearm_axis * rig.lengths.forearm + held.rotation * hand_point;
    let effective = ArmLengths {
        upper_arm: l1,
        forearm: q.length(),
    };
    let rest = RestArm {
        forearm_axis: q.normalize_or(rig.rest.forearm_axis),
        ..rig.rest
    };
    let to_target = target - shoulder;
    let theta = rest.flexion_for(effective, to_target.length(), flexion_hint);
    let reach = rest.reach_at(effective, theta);
    let axis = to_target.normalize_or(rig.body.forward);
    let point = shoulder + axis * reach;

    // The circle's frame (ψ = 0 lowest, +ψ outward) as the kernel's; its size from this
    // geometry, since the kernel's own would clamp to the reach of the real forearm's
    // flexion range, which the longer, bent "bone" does not share (θ is already in range).
    let (u, v) = ElbowCircle::swivel_axes(axis, rig.side, &rig.body);
    let cos_alpha = ((l1 * l1 + reach * reach - effective.forearm * effective.forearm)
        / (2.0 * l1 * reach.max(1e-6)))
    .clamp(-1.0, 1.0);
    let circle = ElbowCircle {
        centre: shoulder + axis * (l1 * cos_alpha),
        radius: l1 * (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt(),
        axis,
        u,
        v,
        wrist: point,
        elbow_flexion: theta,
        shortfall: 0.0,
    };
    // The elbow as near the hinted one as this circle allows: the hint is the elbow of a
    // plain solve for (about) the same wrist, so switching between a plain and a held
    // placement from one frame to the next does not move the elbow. Measuring ψ on this
    // circle (about the shoulder–point axis) by the rules instead would put the same ψ in
    // another place than on the wrist's circle.
    let toward = elbow_hint - circle.centre;
    let (along_u, along_v) = (toward.dot(circle.u), toward.dot(circle.v));
    let preferred = if along_u.hypot(along_v) > 1e-6 {
        atan2(along_v, along_u)
    } else {
        preferred_swivel(
            shoulder,
            circle.wrist,
            rig.midline,
            l1 + rig.lengths.forearm,
            rig.side,
            &rig.body,
        ) + request.swivel_offset
    };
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
        &rest,
        preferred,
        rig.side,
        &rig.body,
        &constraints,
    );
    let solved = choice.arm;
    let forearm = solved.forearm_rotation;
    let elbow = solved.elbow;
    let wrist = elbow + forearm * (rig.rest.forearm_axis * rig.lengths.forearm);
    let hand = (forearm * held.rotation).normalize();
    ArmPose {
        clavicle_rotation: help.rotation,
        shoulder,
        elbow,
        wrist,
        shoulder_rotation: solved.shoulder_rotation,
        elbow_flexion: theta,
        forearm_rotation: (forearm * rig.hand_rest.twist(held.pronation)).normalize(),
        hand_rotation: hand,
        pronation: held.pronation,
        wrist_flexion: held.flexion,
        wrist_deviation: held.deviation,
        swivel: choice.swivel,
        shortfall: (wrist + hand * hand_point).distance(target),
        orientation_error: hand.angle_between(wanted),
        constraints_violated: choice.infeasible,
    }
}
