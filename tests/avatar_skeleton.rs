//! The skeleton against the H-Anim 2.0 default humanoid, forward kinematics, measurement
//! scaling and joint limits.

use glam::{Quat, Vec3};
use signloom::avatar::{Avatar, Measurements, Pose, Skeleton, default_avatar};
use std::collections::HashMap;

/// Rounding the default avatar's measurements to 0.01 mm and stretching each arm segment to
/// the mean of left and right moves no joint by more than this.
const CENTRE_TOLERANCE_M: f32 = 0.001;

/// Float noise in swing–twist decomposition is ~1e-7 rad; anything below 1e-4 rad (0.006°)
/// is inside the limits.
const ANGLE_TOLERANCE: f32 = 1e-4;

struct CsvRow {
    kind: String,
    name: String,
    centre: Vec3,
    note: String,
}

fn hanim_csv() -> Vec<CsvRow> {
    let text = include_str!("corpora/hanim2-default/hanim2_default_joint_centres.csv");
    text.lines()
        .skip(1)
        .map(|line| {
            let cells: Vec<&str> = line.splitn(7, ',').collect();
            let number = |i: usize| cells[i].parse::<f32>().expect("CSV numbers parse");
            CsvRow {
                kind: cells[0].to_string(),
                name: cells[1].to_string(),
                centre: Vec3::new(number(3), number(4), number(5)),
                note: cells.get(6).unwrap_or(&"").to_string(),
            }
        })
        .collect()
}

#[test]
fn default_avatar_rest_pose_reproduces_the_hanim_default_joint_centres() {
    let avatar = default_avatar();
    let skeleton = &avatar.skeleton;
    let world = skeleton.forward_kinematics(&Pose::rest(skeleton));
    let mut compared = 0;
    for row in hanim_csv().iter().filter(|r| r.kind == "joint") {
        let Some(id) = skeleton.joint(&row.name) else {
            assert!(
                row.note.contains("LOA3"),
                "{} is LOA-2 but missing from the skeleton",
                row.name
            );
            continue;
        };
        // The one erratum: the source's right little DIP lies above its PIP.
        let expected = if row.note.starts_with("SUSPECT") {
            Vec3::new(row.centre.x, 0.7308, row.centre.z)
        } else {
            row.centre
        };
        let error = world.positions[id.0].distance(expected);
        assert!(
            error < CENTRE_TOLERANCE_M,
            "{}: {:?} vs H-Anim {:?} ({error} m)",
            row.name,
            world.positions[id.0],
            expected
        );
        compared += 1;
    }
    assert_eq!(compared, 59, "every LOA-2 upper-body joint is compared");
    assert_eq!(skeleton.joints().len(), 59);
}

#[test]
fn default_fingertips_and_head_top_match_the_hanim_sites() {
    let avatar = default_avatar();
    let skeleton = &avatar.skeleton;
    let world = skeleton.forward_kinematics(&Pose::rest(skeleton));
    let csv: HashMap<String, Vec3> = hanim_csv()
        .into_iter()
        .map(|r| (r.name, r.centre))
        .collect();
    for (index, end) in skeleton.end_sites().iter().enumerate() {
        if let Some(expected) = csv.get(end.name) {
            let error = world.end_sites[index].distance(*expected);
            assert!(error < CENTRE_TOLERANCE_M, "{}: {error} m off", end.name);
        }
    }
    for tip in [
        "skull_tip",
        "l_carpal_distal_phalanx_2_tip",
        "l_carpal_distal_phalanx_3_tip",
    ] {
        assert!(csv.contains_key(tip), "the CSV provides {tip}");
    }
}

#[test]
fn hierarchy_is_hanim_loa2_with_nineteen_finger_joints_per_hand() {
    let skeleton = default_avatar().skeleton;
    for (index, joint) in skeleton.joints().iter().enumerate() {
        if let Some(parent) = joint.parent {
            assert!(
                parent.0 < index,
                "{} is listed before its parent",
                joint.name
            );
        } else {
            assert_eq!(joint.name, "humanoid_root");
        }
    }
    for prefix in ["l_", "r_"] {
        let fingers = skeleton
            .joints()
            .iter()
            .filter(|j| {
                j.name.starts_with(prefix)
                    && (j.name.contains("carpal_")
                        || j.name.contains("carpometacarpal")
                        || j.name.contains("metacarpophalangeal"))
            })
            .count();
        assert_eq!(fingers, 19, "{prefix} hand");
    }
    let parent_of = |name: &str| {
        let id = skeleton.joint(name).unwrap();
        skeleton.get(skeleton.get(id).parent.unwrap()).name
    };
    assert_eq!(parent_of("skullbase"), "vc2");
    assert_eq!(parent_of("l_sternoclavicular"), "vt1");
    assert_eq!(parent_of("r_shoulder"), "r_acromioclavicular");
    assert_eq!(parent_of("l_radiocarpal"), "l_elbow");
    assert_eq!(
        parent_of("r_carpal_distal_interphalangeal_5"),
        "r_carpal_proximal_interphalangeal_5"
    );
    // Frame: the avatar's left is +X.
    let x = |name: &str| skeleton.get(skeleton.joint(name).unwrap()).rest_centre.x;
    assert!(x("l_shoulder") > 0.0 && x("r_shoulder") < 0.0);
}

#[test]
fn bending_the_elbow_moves_the_hand_forward_and_nothing_above_it() {
    let skeleton = default_avatar().skeleton;
    let elbow = skeleton.joint("r_elbow").unwrap();
    let limits = skeleton.get(elbow).limits;
    let mut pose = Pose::rest(&skeleton);
    pose.set_rotation(
        elbow,
        Quat::from_axis_angle(limits.flexion_axis, 90f32.to_radians()),
    );
    let rest = skeleton.forward_kinematics(&Pose::rest(&skeleton));
    let bent = skeleton.forward_kinematics(&pose);
    let wrist = skeleton.joint("r_radiocarpal").unwrap().0;
    let shoulder = skeleton.joint("r_shoulder").unwrap().0;
    let elbow_centre = bent.positions[elbow.0];
    assert_eq!(bent.positions[shoulder], rest.positions[shoulder]);
    assert_eq!(elbow_centre, rest.positions[elbow.0]);
    // Flexed 90°: the forearm now points forward, at the elbow's height.
    let forearm = bent.positions[wrist] - elbow_centre;
    assert!(forearm.z > 0.26, "wrist in front of the elbow: {forearm:?}");
    assert!(forearm.y.abs() < 0.03, "forearm horizontal: {forearm:?}");
    assert!((forearm.length() - 0.2696).abs() < 1e-3);
    // The fingertips travel with it; the other arm does not move.
    let tip = skeleton
        .end_sites()
        .iter()
        .position(|s| s.name == "r_carpal_distal_phalanx_3_tip")
        .unwrap();
    assert!(bent.end_sites[tip].z > rest.end_sites[tip].z + 0.3);
    let left_wrist = skeleton.joint("l_radiocarpal").unwrap().0;
    assert_eq!(bent.positions[left_wrist], rest.positions[left_wrist]);
    assert!(limits.excess(pose.rotation(elbow)) < ANGLE_TOLERANCE);
}

#[test]
fn doubling_the_forearm_moves_the_wrist_not_the_shoulder() {
    let base = Measurements::HANIM_DEFAULT;
    let long = Measurements {
        forearm: base.forearm * 1.6,
        ..base
    };
    let a = Skeleton::from_measurements(&base);
    let b = Skeleton::from_measurements(&long);
    let centre = |s: &Skeleton, name: &str| s.get(s.joint(name).unwrap()).rest_centre;
    for joint in ["r_shoulder", "r_elbow", "skullbase", "vt1"] {
        assert_eq!(
            centre(&a, joint),
            centre(&b, joint),
            "{joint} must not move"
        );
    }
    let forearm = centre(&b, "r_radiocarpal").distance(centre(&b, "r_elbow"));
    assert!((forearm - long.forearm).abs() < 1e-5);
    assert!(centre(&b, "r_radiocarpal").y < centre(&a, "r_radiocarpal").y - 0.15);
    // The hand keeps its size and moves with the wrist.
    let hand = |s: &Skeleton| centre(s, "r_metacarpophalangeal_3") - centre(s, "r_radiocarpal");
    assert!((hand(&a) - hand(&b)).length() < 1e-5);
}

#[test]
fn measurements_set_the_lengths_they_name() {
    let m = Measurements {
        height: 1.62,
        shoulder_width: 0.36,
        upper_arm: 0.28,
        forearm: 0.24,
        hand_length: 0.17,
        hand_breadth: 0.068,
        ..Measurements::HANIM_DEFAULT
    };
    let avatar = Avatar::from_measurements("test", "", m);
    let s = &avatar.skeleton;
    let c = |name: &str| s.get(s.joint(name).unwrap()).rest_centre;
    for side in ["l_", "r_"] {
        assert!(
            (c(&format!("{side}shoulder")).distance(c(&format!("{side}elbow"))) - m.upper_arm)
                .abs()
                < 1e-5
        );
        assert!(
            (c(&format!("{side}elbow")).distance(c(&format!("{side}radiocarpal"))) - m.forearm)
                .abs()
                < 1e-5
        );
        let tip = s
            .end_sites()
            .iter()
            .find(|e| e.name == format!("{side}carpal_distal_phalanx_3_tip"))
            .unwrap();
        let hand = s
            .end_site_rest_position(tip)
            .distance(c(&format!("{side}radiocarpal")));
        assert!(
            (hand - m.hand_length).abs() < 2e-4,
            "{side} hand length {hand}"
        );
    }
    assert!((c("l_shoulder").x - c("r_shoulder").x - m.shoulder_width).abs() < 1e-5);
    let top = s
        .end_sites()
        .iter()
        .find(|e| e.name == "skull_tip")
        .unwrap();
    assert!((s.end_site_rest_position(top).y - m.height).abs() < 1e-5);
}

#[test]
fn joint_limits_accept_the_rest_pose_and_reject_impossible_bends() {
    let skeleton = default_avatar().skeleton;
    for joint in skeleton.joints() {
        assert_eq!(
            joint.limits.excess(Quat::IDENTITY),
            0.0,
            "{} rest pose",
            joint.name
        );
    }
    let get = |name: &str| skeleton.get(skeleton.joint(name).unwrap()).limits;
    // Elbow hyperextension of 30° is 30° outside its 0–150° range.
    let elbow = get("l_elbow");
    let hyper = Quat::from_axis_angle(elbow.flexion_axis, -30f32.to_radians());
    assert!((elbow.excess(hyper).to_degrees() - 30.0).abs() < 0.5);
    let clamped = elbow.clamp(hyper);
    assert!(elbow.excess(clamped) < 1e-4);
    // A 70° pronation is allowed, 120° is not.
    assert!(
        elbow.excess(Quat::from_axis_angle(elbow.twist_axis, 70f32.to_radians())) < ANGLE_TOLERANCE
    );
    assert!(elbow.excess(Quat::from_axis_angle(elbow.twist_axis, 120f32.to_radians())) > 0.6);
    // Fingers flex towards the palm: the index PIP's 90° flexion is fine, bending backwards
    // by 40° is not.
    let pip = get("r_carpal_proximal_interphalangeal_2");
    assert!(
        pip.excess(Quat::from_axis_angle(pip.flexion_axis, 90f32.to_radians())) < ANGLE_TOLERANCE
    );
    assert!(pip.excess(Quat::from_axis_angle(pip.flexion_axis, -40f32.to_radians())) > 0.6);
    // Shoulder: forward flexion 170° allowed; 90° of abduction plus 90° external rotation too.
    let shoulder = get("r_shoulder");
    assert!(
        shoulder.excess(Quat::from_axis_angle(
            shoulder.flexion_axis,
            170f32.to_radians()
        )) < ANGLE_TOLERANCE
    );
    let abducted = Quat::from_axis_angle(shoulder.abduction_axis, 90f32.to_radians())
        * Quat::from_axis_angle(shoulder.twist_axis, -80f32.to_radians());
    assert!(shoulder.excess(abducted) < ANGLE_TOLERANCE);
    assert_eq!(
        get("humanoid_root").excess(Quat::from_rotation_y(3.0)),
        0.0,
        "the root is free"
    );
}

#[test]
fn limit_axes_follow_anatomy() {
    let avatar = default_avatar();
    let skeleton = &avatar.skeleton;
    let rotate_and_measure =
        |joint: &str, child: &str, axis_of: fn(&signloom::avatar::JointLimits) -> Vec3| {
            let id = skeleton.joint(joint).unwrap();
            let mut pose = Pose::rest(skeleton);
            pose.set_rotation(
                id,
                Quat::from_axis_angle(axis_of(&skeleton.get(id).limits), 0.5),
            );
            let moved = skeleton.forward_kinematics(&pose);
            let rest = skeleton.forward_kinematics(&Pose::rest(skeleton));
            let c = skeleton.joint(child).unwrap().0;
            moved.positions[c] - rest.positions[c]
        };
    // Shoulder flexion swings the arm forward; abduction swings it out to its own side.
    assert!(rotate_and_measure("r_shoulder", "r_elbow", |l| l.flexion_axis).z > 0.1);
    assert!(rotate_and_measure("r_shoulder", "r_elbow", |l| l.abduction_axis).x < -0.1);
    assert!(rotate_and_measure("l_shoulder", "l_elbow", |l| l.abduction_axis).x > 0.1);
    // Finger flexion moves the fingertip towards the palm side (medial in the rest pose).
    let r = rotate_and_measure(
        "r_metacarpophalangeal_2",
        "r_carpal_distal_interphalangeal_2",
        |l| l.flexion_axis,
    );
    assert!(r.x > 0.01, "right index flexes towards +X (medial): {r:?}");
    let l = rotate_and_measure(
        "l_metacarpophalangeal_2",
        "l_carpal_distal_interphalangeal_2",
        |l| l.flexion_axis,
    );
    assert!(l.x < -0.01, "left index flexes towards −X (medial): {l:?}");
    // Spine flexion bends the head forward.
    assert!(rotate_and_measure("vt6", "skullbase", |l| l.flexion_axis).z > 0.03);
}
