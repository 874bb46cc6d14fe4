//! Arm IK on the H-Anim default arm: reaches, elbow placement, limits, mirror symmetry.

use glam::{Quat, Vec3};
use signloom::metrics::Capsule;
use signloom::synth::Side;
use signloom::synth::arm::{
    ArmEnvironment, ArmLengths, ArmPose, ArmRequest, ArmRig, BodyAxes, HandRestAxes, RestArm,
    solve_arm,
};

/// H-Anim 2.0 default humanoid joint centres (shared/avatars/hanim2-default).
fn rig(side: Side) -> ArmRig {
    let m = |v: Vec3| match side {
        Side::Right => v,
        Side::Left => Vec3::new(-v.x, v.y, v.z),
    };
    let sc = m(Vec3::new(-0.0694, 1.4600, -0.0330));
    let shoulder = m(Vec3::new(-0.1907, 1.4407, -0.0325));
    let elbow = m(Vec3::new(-0.1949, 1.1388, -0.0620));
    let wrist = m(Vec3::new(-0.1959, 0.8694, -0.0521));
    let knuckle = m(Vec3::new(-0.1972, 0.7849, -0.0468));
    let body = BodyAxes::REST;
    ArmRig {
        side,
        sternoclavicular: sc,
        shoulder,
        lengths: ArmLengths {
            upper_arm: shoulder.distance(elbow),
            forearm: elbow.distance(wrist),
        },
        rest: RestArm::from_joint_centres(shoulder, elbow, wrist, &body),
        hand_rest: HandRestAxes::from_joint_centres(side, elbow, wrist, knuckle),
        body,
        midline: Vec3::new(0.0, 1.45, -0.03),
        upper_arm_radius: 0.045,
        forearm_radius: 0.038,
    }
}

/// §5 item 9 proxies: torso capsule (half-width ≈ 0.15 m) and head.
fn environment() -> ArmEnvironment {
    ArmEnvironment {
        torso: Some(Capsule::new(
            Vec3::new(0.0, 1.0, -0.04),
            Vec3::new(0.0, 1.33, -0.04),
            0.13,
        )),
        head: Some(Capsule::new(
            Vec3::new(0.005, 1.60, 0.02),
            Vec3::new(0.005, 1.69, 0.02),
            0.085,
        )),
        clearance: 0.01,
    }
}

fn reach(side: Side, wrist: Vec3) -> ArmPose {
    solve_arm(
        &rig(side),
        &environment(),
        &ArmRequest {
            wrist,
            hand_rotation: None,
            swivel: None,
            use_clavicle: true,
        },
    )
}

fn assert_consistent(r: &ArmRig, p: &ArmPose) {
    assert!((p.elbow.distance(p.shoulder) - r.lengths.upper_arm).abs() < 1e-4);
    assert!((p.wrist.distance(p.elbow) - r.lengths.forearm).abs() < 1e-4);
    // The rotations, not just the positions, produce the arm.
    let upper = p.shoulder_rotation * r.rest.upper_arm_axis;
    assert!(upper.angle_between(p.elbow - p.shoulder) < 1e-3);
    let fore = p.forearm_rotation * r.rest.forearm_axis;
    assert!(
        fore.angle_between(p.wrist - p.elbow) < 2e-3,
        "forearm rotation off by {}",
        fore.angle_between(p.wrist - p.elbow)
    );
}

#[test]
fn reachable_targets_are_reached_exactly_with_consistent_rotations() {
    let r = rig(Side::Right);
    for target in [
        Vec3::new(-0.15, 1.25, 0.30), // neutral space, chest height
        Vec3::new(-0.25, 1.45, 0.35), // shoulder height, ipsilateral
        Vec3::new(0.05, 1.10, 0.25),  // low, crossing
        Vec3::new(-0.10, 1.62, 0.15), // in front of the face
    ] {
        let p = reach(Side::Right, target);
        assert!(p.reached(), "{target}: short by {}", p.shortfall);
        assert!(p.wrist.distance(target) < 1e-4);
        assert_consistent(&r, &p);
    }
}

#[test]
fn the_elbow_hangs_below_the_shoulder_wrist_line() {
    for target in [
        Vec3::new(-0.2, 1.25, 0.3),
        Vec3::new(-0.3, 1.4, 0.3),
        Vec3::new(-0.1, 1.15, 0.35),
    ] {
        let p = reach(Side::Right, target);
        let axis = (p.wrist - p.shoulder).normalize();
        let off = p.elbow - p.shoulder;
        let perpendicular = off - axis * off.dot(axis);
        assert!(
            perpendicular.dot(-Vec3::Y) > 0.0,
            "elbow above the line for {target}"
        );
        // …and slightly out, never in toward the body.
        assert!(perpendicular.dot(-Vec3::X) > 0.0);
    }
}

#[test]
fn a_cross_body_reach_keeps_the_elbow_outside_the_torso() {
    let env = environment();
    let torso = env.torso.unwrap();
    // Right hand to the front of the left shoulder and to the left side of the chest.
    for target in [
        Vec3::new(0.17, 1.40, 0.16),
        Vec3::new(0.14, 1.22, 0.15),
        Vec3::new(0.10, 1.05, 0.16),
    ] {
        let p = reach(Side::Right, target);
        assert!(p.reached(), "{target}");
        let gap = torso.point_distance(p.elbow) - 0.045;
        assert!(
            gap >= 0.01 - 1e-4,
            "{target}: elbow only {gap} m from the torso"
        );
        assert!(!p.constraints_violated);
        // The elbow swings outward for a crossing reach (Kennaway's rule).
        assert!(
            p.swivel > 30f32.to_radians(),
            "{target}: ψ = {}°",
            p.swivel.to_degrees()
        );
    }
}

#[test]
fn reaching_the_face_keeps_the_forearm_out_of_the_head() {
    let head = environment().head.unwrap();
    for target in [Vec3::new(-0.10, 1.62, 0.16), Vec3::new(-0.02, 1.58, 0.17)] {
        let p = reach(Side::Right, target);
        let d = head.segment_distance(p.elbow, p.wrist) - 0.038;
        assert!(d >= 0.01 - 1e-4, "forearm {d} m from the head");
    }
}

#[test]
fn unreachable_targets_get_the_closest_reach_and_a_report() {
    let target = Vec3::new(-0.3, 1.4, 1.2);
    let p = reach(Side::Right, target);
    assert!(!p.reached() && p.shortfall > 0.3);
    // The wrist is as far as it goes, straight toward the target: the elbow at its
    // extension limit, which is the avatar's rest pose (this rest arm is bent ≈ 8°, so that
    // is ≈ 1.3 mm short of the two lengths end to end).
    let r = rig(Side::Right);
    let longest = r.rest.max_reach(r.lengths);
    assert!((p.wrist.distance(p.shoulder) - longest).abs() < 1e-4);
    assert!(p.elbow_flexion.abs() < 1e-3);
    assert!(longest < r.lengths.total() && longest > r.lengths.total() - 2e-3);
    assert!((p.wrist - p.shoulder).angle_between(target - p.shoulder) < 1e-3);
    // Without clavicle help the shortfall is larger.
    let no_clavicle = solve_arm(
        &r,
        &environment(),
        &ArmRequest {
            wrist: target,
            hand_rotation: None,
            swivel: None,
            use_clavicle: false,
        },
    );
    assert!(no_clavicle.shortfall > p.shortfall + 0.01);
    // A target at the shoulder itself: no NaN, reported, elbow at its flexion limit.
    let p = reach(Side::Right, r.shoulder);
    assert!(p.elbow.is_finite() && p.wrist.is_finite() && !p.reached());
    assert!((p.elbow_flexion.to_degrees() - 150.0).abs() < 0.01);
}

#[test]
fn left_and_right_arms_mirror() {
    for target in [
        Vec3::new(-0.15, 1.25, 0.30),
        Vec3::new(0.12, 1.30, 0.2),
        Vec3::new(-0.1, 1.6, 0.15),
    ] {
        let right = reach(Side::Right, target);
        let left = reach(Side::Left, Vec3::new(-target.x, target.y, target.z));
        let mirror = |v: Vec3| Vec3::new(-v.x, v.y, v.z);
        assert!(left.elbow.distance(mirror(right.elbow)) < 1e-4);
        assert!(left.shoulder.distance(mirror(right.shoulder)) < 1e-4);
        assert!((left.swivel - right.swivel).abs() < 1e-4);
    }
}

#[test]
fn the_elbow_moves_smoothly_as_the_hand_sweeps_across_the_body() {
    let mut previous: Option<ArmPose> = None;
    for i in 0..=60 {
        let x = -0.35 + 0.55 * i as f32 / 60.0;
        let p = reach(Side::Right, Vec3::new(x, 1.3, 0.25));
        assert!(p.elbow.is_finite());
        if let Some(q) = previous {
            assert!(
                (p.swivel - q.swivel).abs() < 10f32.to_radians(),
                "ψ jumps at x = {x}"
            );
            assert!(p.elbow.distance(q.elbow) < 0.03, "elbow jumps at x = {x}");
        }
        previous = Some(p);
    }
}

#[test]
fn hand_rotation_is_split_into_twist_and_wrist_within_limits() {
    let r = rig(Side::Left);
    let env = environment();
    let target = Vec3::new(0.15, 1.25, 0.30);
    let bare = solve_arm(
        &r,
        &env,
        &ArmRequest {
            wrist: target,
            hand_rotation: None,
            swivel: None,
            use_clavicle: true,
        },
    );
    let flexion_axis = r.hand_rest.wrist.flexion_axis;
    // Wanted: 40° pronation then 30° palmar flexion, relative to the forearm.
    let twist = r.hand_rest.twist(40f32.to_radians());
    let flex = Quat::from_axis_angle(flexion_axis, 30f32.to_radians());
    let wanted = bare.forearm_rotation * twist * flex;
    let pose = solve_arm(
        &r,
        &env,
        &ArmRequest {
            wrist: target,
            hand_rotation: Some(wanted),
            swivel: None,
            use_clavicle: true,
        },
    );
    assert!(
        (pose.pronation.to_degrees() - 40.0).abs() < 0.1,
        "{}",
        pose.pronation.to_degrees()
    );
    assert!((pose.wrist_flexion.to_degrees() - 30.0).abs() < 0.1);
    assert!(pose.wrist_deviation.abs() < 1e-3 && pose.oriented());
    // Beyond the wrist's 80° flexion: clamped, and the miss is reported.
    let too_far = bare.forearm_rotation * Quat::from_axis_angle(flexion_axis, 120f32.to_radians());
    let pose = solve_arm(
        &r,
        &env,
        &ArmRequest {
            wrist: target,
            hand_rotation: Some(too_far),
            swivel: None,
            use_clavicle: true,
        },
    );
    assert!((pose.wrist_flexion.to_degrees() - 80.0).abs() < 0.1);
    assert!(!pose.oriented() && (pose.orientation_error.to_degrees() - 40.0).abs() < 0.5);
}

#[test]
fn no_target_in_a_wide_box_produces_nan() {
    let mut seed: u32 = 12345;
    let mut next = || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    for _ in 0..500 {
        let t = Vec3::new(next() * 2.0 - 1.0, 0.5 + next() * 1.6, next() * 2.0 - 1.0);
        let q = Quat::from_euler(
            glam::EulerRot::XYZ,
            next() * 6.0,
            next() * 6.0,
            next() * 6.0,
        );
        for side in [Side::Left, Side::Right] {
            let p = solve_arm(
                &rig(side),
                &environment(),
                &ArmRequest {
                    wrist: t,
                    hand_rotation: Some(q),
                    swivel: None,
                    use_clavicle: true,
                },
            );
            assert!(
                p.elbow.is_finite()
                    && p.wrist.is_finite()
                    && p.hand_rotation.is_finite()
                    && p.swivel.is_finite(),
                "{t}"
            );
        }
    }
}
