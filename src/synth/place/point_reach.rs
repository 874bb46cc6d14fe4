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

use glam::{Mat3, Quat, Vec3};

use super::hand_point::PointRequest;

use crate::synth::arm::limits::ELBOW_FLEXION;
use crate::synth::arm::swivel::SwivelConstraints;
use crate::synth::arm::{
    ArmEnvironment, ArmLengths, ArmPose, ArmRig, ElbowCircle, RestArm, choose_swivel,
    clavicle_help, preferred_swivel, split_hand_rotation,
};

/// Solve `rig` so that `request.hand_point` (wrist-relative, hand rest frame) is at
/// `request.target` with the hand held at `held` relative to the untwisted forearm
/// (`hand = forearm · held`), the elbow at the seed's swivel plus `request.swivel_offset`;
/// `flexion_hint` picks between two elbow flexions that give the same distance (the nearer
/// one). The reported orientation error is against `request.hand_rotation`.
pub fn reach_point(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    held: Quat,
    request: &PointRequest,
    flexion_hint: f32,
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
    let u0 = rig.rest.upper_arm_axis;
    let hinge = (rig.rest.hinge_axis - u0 * rig.rest.hinge_axis.dot(u0)).normalize();
    // The hand point in the untwisted forearm's rest frame, from the elbow.
    let q = rig.hand_rest.distal * rig.lengths.forearm + held * hand_point;

    // |L1·u0 + R(θ)q|² = d² with R(θ) the hinge rotation from the rest flexion.
    let hq = hinge.dot(q);
    let a = u0.dot(q) - u0.dot(hinge) * hq;
    let b = u0.dot(hinge.cross(q));
    let c0 = u0.dot(hinge) * hq;
    let distance_at = |theta: f32| {
        let (s, c) = theta.sin_cos();
        (l1 * l1 + q.length_squared() + 2.0 * l1 * (a * c + b * s + c0))
            .max(0.0)
            .sqrt()
    };
    let to_target = target - shoulder;
    let wanted_distance = to_target.length();
    let (theta_min, theta_max) = (
        ELBOW_FLEXION.min - rig.rest.elbow_flexion,
        ELBOW_FLEXION.max - rig.rest.elbow_flexion,
    );
    let hint = flexion_hint - rig.rest.elbow_flexion;
    let theta = flexion_for(
        wanted_distance,
        l1,
        q,
        (a, b, c0),
        (theta_min, theta_max),
        hint,
        distance_at,
    );
    let reach = distance_at(theta);
    let axis = to_target.normalize_or(rig.body.forward);
    let point = shoulder + axis * reach;

    // The elbow lies L1 from the shoulder and |q| from the point.
    let effective = ArmLengths {
        upper_arm: l1,
        forearm: q.length(),
    };
    // The circle's frame (ψ = 0 lowest, +ψ outward) from the kernel; its size from this
    // geometry, since the kernel's own would clamp to the real elbow's flexion limit, which
    // the longer, bent "bone" does not have (the flexion is already within limits).
    let frame = ElbowCircle::new(shoulder, effective, point, rig.side, &rig.body);
    let cos_alpha = ((l1 * l1 + reach * reach - effective.forearm * effective.forearm)
        / (2.0 * l1 * reach.max(1e-6)))
    .clamp(-1.0, 1.0);
    let circle = ElbowCircle {
        centre: shoulder + axis * (l1 * cos_alpha),
        radius: l1 * (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt(),
        wrist: point,
        elbow_flexion: theta + rig.rest.elbow_flexion,
        shortfall: 0.0,
        ..frame
    };
    let rest = RestArm {
        upper_arm_axis: u0,
        hinge_axis: u0.cross(q).normalize_or(hinge),
        elbow_flexion: u0.angle_between(q),
    };
    let preferred = preferred_swivel(
        shoulder,
        circle.wrist,
        rig.midline,
        l1 + rig.lengths.forearm,
        rig.side,
        &rig.body,
    ) + request.swivel_offset;
    let constraints = SwivelConstraints {
        torso: environment.torso,
        head: environment.head,
        upper_arm_radius: rig.upper_arm_radius,
        forearm_radius: rig.forearm_radius,
        clearance: environment.clearance,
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
    let elbow = circle.elbow(choice.swivel);
    let bend = Quat::from_axis_angle(hinge, theta);
    let shoulder_rotation = frame_rotation(u0, bend * q, elbow - shoulder, circle.wrist - elbow);
    let forearm = (shoulder_rotation * bend).normalize();
    let wrist = elbow + forearm * (rig.hand_rest.distal * rig.lengths.forearm);
    let split = split_hand_rotation(rig.side, forearm, forearm * held, &rig.hand_rest);
    ArmPose {
        clavicle_rotation: help.rotation,
        shoulder,
        elbow,
        wrist,
        shoulder_rotation,
        elbow_flexion: theta + rig.rest.elbow_flexion,
        forearm_rotation: (forearm * split.twist_rotation).normalize(),
        hand_rotation: split.achieved,
        pronation: split.pronation,
        wrist_flexion: split.flexion,
        wrist_deviation: split.deviation,
        swivel: choice.swivel,
        shortfall: (wrist + split.achieved * hand_point).distance(target),
        orientation_error: split.achieved.angle_between(wanted),
        constraints_violated: choice.infeasible,
    }
}

/// The hinge angle θ (from the rest flexion, within `range`) at which the point is `d` from
/// the shoulder; the root nearest `hint`, or the in-range θ that comes closest.
fn flexion_for(
    d: f32,
    l1: f32,
    q: Vec3,
    (a, b, c0): (f32, f32, f32),
    range: (f32, f32),
    hint: f32,
    distance_at: impl Fn(f32) -> f32,
) -> f32 {
    let k = (d * d - l1 * l1 - q.length_squared()) / (2.0 * l1) - c0;
    let r = (a * a + b * b).sqrt().max(1e-9);
    let phase = b.atan2(a);
    let mut candidates: Vec<f32> = vec![range.0, range.1];
    let extremum = |t: f32| {
        // Bring t into the range's neighbourhood by whole turns.
        let turns = ((range.0 + range.1) * 0.5 - t) / std::f32::consts::TAU;
        t + turns.round() * std::f32::consts::TAU
    };
    candidates.push(extremum(phase));
    candidates.push(extremum(phase + std::f32::consts::PI));
    if (k / r).abs() <= 1.0 {
        let spread = (k / r).acos();
        candidates.push(extremum(phase + spread));
        candidates.push(extremum(phase - spread));
    }
    candidates
        .into_iter()
        .filter(|t| (range.0..=range.1).contains(t))
        .map(|t| ((distance_at(t) - d).abs(), (t - hint).abs(), t))
        .min_by(|x, y| {
            // Exact roots first (within 0.01 mm), then the one nearest the hint.
            let exact_x = x.0 < 1e-5;
            let exact_y = y.0 < 1e-5;
            exact_y.cmp(&exact_x).then(if exact_x && exact_y {
                x.1.total_cmp(&y.1)
            } else {
                x.0.total_cmp(&y.0)
            })
        })
        .map_or(range.0, |(_, _, t)| t)
}

/// The rotation taking `a0` to the direction of `a1` and then the plane of (`a0`, `b0`) onto
/// that of (`a1`, `b1`).
fn frame_rotation(a0: Vec3, b0: Vec3, a1: Vec3, b1: Vec3) -> Quat {
    let frame = |a: Vec3, b: Vec3| {
        let x = a.normalize_or(Vec3::NEG_Y);
        let y = (b - x * b.dot(x)).normalize_or(x.any_orthonormal_vector());
        Mat3::from_cols(x, y, x.cross(y))
    };
    Quat::from_mat3(&(frame(a1, b1) * frame(a0, b0).transpose())).normalize()
}
