//! `metrics::report` on animations of real postures (arm IK on the built-in avatars): each
//! measure must see what a viewer would see — a touch that lands, one that stops short, an
//! elbow bent backwards, an arm pushed through the chest, a smooth reach and a shaky one.

mod animation_support;

use animation_support::{Reach, avatars, fingers_up, reach, sign, through_keys};
use glam::{Quat, Vec3};
use signloom::avatar::{Avatar, Pose};
use signloom::metrics::body::BodyProxies;
use signloom::metrics::report;
use signloom::metrics::report::collisions::BodyPair;
use signloom::metrics::report::targets::ContactKind;
use signloom::synth::orientation::HandFrame;
use signloom::synth::rig::hand_geometry;
use signloom::synth::{Animation, Side, WarningKind};

/// Rest → index fingertip `gap` out from `site` at 0.5 s, held to 0.8 s, back to rest at
/// 1.3 s; the target asks for `wanted`.
fn reach_and_return(
    avatar: &Avatar,
    side: Side,
    site: &str,
    gap: f32,
    wanted: f32,
    fps: f32,
) -> Animation {
    let rest = Pose::rest(&avatar.skeleton);
    let (there, mark) = reach(
        avatar,
        &rest,
        &Reach {
            side,
            site,
            gap,
            hand_rotation: fingers_up(side),
            time: 0.5,
            wanted,
        },
    );
    let mut animation = through_keys(
        &[
            (0.0, rest.clone()),
            (0.5, there.clone()),
            (0.8, there),
            (1.3, rest),
        ],
        fps,
    );
    animation.signs.push(sign(0, "REACH", 0.0, 1.3));
    animation.targets.push(mark);
    animation
}

#[test]
fn a_touch_on_the_nose_lands_on_both_avatars_and_the_contact_check_passes() {
    for avatar in avatars() {
        for side in [Side::Right, Side::Left] {
            let animation = reach_and_return(&avatar, side, "nose", 0.0, 0.0, 30.0);
            let metrics = report(&animation, &avatar).unwrap();
            let target = &metrics.targets[0];
            assert!(
                target.location_error < 1e-3,
                "{} {side:?}: {}",
                avatar.name,
                target.location_error
            );
            let contact = target.contact.as_ref().expect("a touch is checked");
            assert_eq!(contact.kind, ContactKind::Touch);
            assert_eq!(contact.part, "nose");
            assert!(
                contact.gap.abs() < 3e-3 && contact.miss == 0.0,
                "{contact:?}"
            );
            assert_eq!(metrics.worst.contact_miss, Some(0.0));
            let warnings = metrics.warnings();
            assert!(
                warnings
                    .iter()
                    .all(|w| w.kind != WarningKind::ContactMissed),
                "{warnings:?}"
            );
            assert!((metrics.signs[0].duration - 1.3).abs() < 1e-6);
            assert_eq!(metrics.signs[0].frames, 40);
        }
    }
}

#[test]
fn palm_and_finger_errors_measure_the_turn_from_the_notated_rotation() {
    let avatar = &avatars()[0];
    let mut animation = reach_and_return(avatar, Side::Right, "nose", 0.0, 0.0, 30.0);
    let wrist = avatar.skeleton.joint("r_radiocarpal").unwrap();
    let world = avatar.skeleton.forward_kinematics(&animation.sample(0.5));
    let reached = world.orientations[wrist.0];
    let geometry = hand_geometry(avatar, Side::Right).unwrap();
    let rest = HandFrame::at_rest(&geometry, Side::Right);
    // Notate the reached rotation turned 30° about the fingers: the palm is 30° off, the
    // fingers are not; then 40° about the palm normal: the fingers are 40° off, the palm not.
    let fingers = reached * rest.fingers;
    let palm = reached * rest.palm;
    for (turn, want_palm, want_fingers) in [
        (
            Quat::from_axis_angle(fingers, 30f32.to_radians()),
            30.0,
            0.0,
        ),
        (Quat::from_axis_angle(palm, 40f32.to_radians()), 0.0, 40.0),
    ] {
        animation.targets[0].hand_rotation = Some(turn * reached);
        let metrics = report(&animation, avatar).unwrap();
        let target = &metrics.targets[0];
        assert!(
            (target.palm_error.unwrap().to_degrees() - want_palm).abs() < 0.1,
            "{target:?}"
        );
        assert!(
            (target.finger_error.unwrap().to_degrees() - want_fingers).abs() < 0.1,
            "{target:?}"
        );
        let missed = metrics
            .warnings()
            .into_iter()
            .filter(|w| w.kind == WarningKind::OrientationMissed)
            .count();
        assert_eq!(missed, 1, "30° and 40° are beyond the 22.5° tolerance");
    }
    animation.targets[0].hand_rotation = None;
    let metrics = report(&animation, avatar).unwrap();
    assert_eq!(metrics.targets[0].palm_error, None);
}

#[test]
fn a_touch_that_stops_two_centimetres_short_is_a_located_contact_warning() {
    let avatar = &avatars()[0];
    let animation = reach_and_return(avatar, Side::Right, "chin", 0.02, 0.0, 30.0);
    let metrics = report(&animation, avatar).unwrap();
    let target = &metrics.targets[0];
    assert!(
        (target.location_error - 0.02).abs() < 2e-3,
        "{}",
        target.location_error
    );
    let contact = target.contact.as_ref().unwrap();
    assert!((contact.gap - 0.02).abs() < 4e-3, "{contact:?}");
    assert!((contact.miss - (contact.gap - 0.005)).abs() < 1e-6);
    let warnings = metrics.warnings();
    let missed: Vec<_> = warnings
        .iter()
        .filter(|w| w.kind == WarningKind::ContactMissed)
        .collect();
    assert_eq!(missed.len(), 1, "{warnings:?}");
    assert_eq!(missed[0].time, Some(0.5));
    assert!(
        missed[0].message.contains("chin, touch") && !missed[0].message.contains("itself"),
        "{}",
        missed[0].message
    );
    // A touch whose target was itself resolved 2 cm off the skin, the hand exactly on it:
    // the miss is the target's, and the warning says so.
    let mut aimed_off = animation.clone();
    let mark = &mut aimed_off.targets[0];
    let world = avatar
        .skeleton
        .forward_kinematics(&animation.sample(mark.time));
    mark.position = world.point(mark.hand_joint, mark.hand_offset);
    let metrics = report(&aimed_off, avatar).unwrap();
    let contact = metrics.targets[0].contact.as_ref().unwrap();
    assert!(metrics.targets[0].location_error < 1e-4);
    assert!(contact.aimed_off_skin() && (contact.target_gap - 0.02).abs() < 4e-3);
    let warning = metrics
        .warnings()
        .into_iter()
        .find(|w| w.kind == WarningKind::ContactMissed)
        .unwrap();
    assert!(
        warning.message.contains("the target itself lies") && warning.message.contains("off"),
        "{}",
        warning.message
    );
    // The same hand position is a good "close".
    let close = reach_and_return(avatar, Side::Right, "chin", 0.02, 0.02, 30.0);
    let metrics = report(&close, avatar).unwrap();
    assert_eq!(
        metrics.targets[0].contact.as_ref().unwrap().kind,
        ContactKind::Close
    );
    assert_eq!(metrics.worst.contact_miss, Some(0.0));
}

#[test]
fn an_elbow_bent_backwards_is_a_joint_limit_warning_naming_it() {
    let avatar = &avatars()[0];
    let rest = Pose::rest(&avatar.skeleton);
    let elbow = avatar.skeleton.joint("r_elbow").unwrap();
    let mut hyper = rest.clone();
    // Flexion is about −X for the arm (forearm forward); +X bends it backwards.
    hyper.set_rotation(elbow, Quat::from_rotation_x(25f32.to_radians()));
    let mut animation = through_keys(&[(0.0, rest.clone()), (0.4, hyper), (0.8, rest)], 30.0);
    animation.signs.push(sign(0, "HYPER", 0.0, 0.8));
    let metrics = report(&animation, avatar).unwrap();
    let worst = metrics
        .limits
        .iter()
        .find(|l| l.joint_name == "r_elbow")
        .expect("elbow excess");
    assert!(
        (worst.peak.summary.max.to_degrees() - 25.0).abs() < 0.5,
        "{:?}",
        worst.peak
    );
    assert!((worst.peak.time - 0.4).abs() < 1e-6);
    assert!(
        metrics.limits.iter().all(|l| l.joint_name == "r_elbow"),
        "{:?}",
        metrics.limits
    );
    let warnings = metrics.warnings();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(warnings[0].kind, WarningKind::JointLimit);
    assert!(
        warnings[0].message.starts_with("r_elbow goes 25.0°"),
        "{}",
        warnings[0].message
    );
}

#[test]
fn an_arm_swung_through_the_chest_is_a_penetration_but_a_notated_touch_is_not() {
    let avatar = &avatars()[0];
    let rest = Pose::rest(&avatar.skeleton);
    let mut through = rest.clone();
    // Swing the right arm 70° toward the midline in the frontal plane: into the torso.
    through.set_rotation(
        avatar.skeleton.joint("r_shoulder").unwrap(),
        Quat::from_rotation_z(70f32.to_radians()),
    );
    let mut animation = through_keys(
        &[(0.0, rest.clone()), (0.5, through), (1.0, rest.clone())],
        30.0,
    );
    animation.signs.push(sign(0, "THROUGH", 0.0, 1.0));
    let metrics = report(&animation, avatar).unwrap();
    let arm = metrics
        .penetrations
        .iter()
        .find(|p| {
            p.pair == BodyPair::UpperArmTorso(Side::Right)
                || p.pair == BodyPair::ForearmTorso(Side::Right)
        })
        .expect("the arm passes through the torso");
    assert!(arm.peak.summary.max > 0.02, "{arm:?}");
    assert!(metrics.penetrations.iter().all(|p| !matches!(
        p.pair,
        BodyPair::UpperArmTorso(Side::Left) | BodyPair::ForearmTorso(Side::Left)
    )));
    assert!(
        metrics
            .warnings()
            .iter()
            .any(|w| w.kind == WarningKind::Penetration && w.message.starts_with("Right"))
    );

    // A flat touch of the chest (fingertip on the skin, so the hand's proxy meets the torso's)
    // is notated: the contact check judges it, not the penetration check.
    let (touching, mark) = reach(
        avatar,
        &rest,
        &Reach {
            side: Side::Right,
            site: "chest",
            gap: 0.0,
            hand_rotation: Quat::from_rotation_z(2.2) * Quat::from_rotation_y(-0.9),
            time: 0.5,
            wanted: 0.0,
        },
    );
    let mut animation = through_keys(&[(0.0, rest.clone()), (0.5, touching), (1.0, rest)], 30.0);
    animation.signs.push(sign(0, "CHEST", 0.0, 1.0));
    animation.targets.push(mark);
    // The proxies do overlap at the touch (so the exclusion is what keeps it out)…
    let proxies = BodyProxies::new(avatar).unwrap();
    let body = proxies.pose(&avatar.skeleton.forward_kinematics(&animation.sample(0.5)));
    assert!(BodyPair::HandTorso(Side::Right).depth(&body) > 0.0);
    // …and the report leaves it to the contact check.
    let metrics = report(&animation, avatar).unwrap();
    assert!(
        metrics
            .penetrations
            .iter()
            .all(|p| !p.pair.involves_hand(Side::Right)),
        "{:?}",
        metrics.penetrations
    );
}

/// Rest → fingertip on the nose (0.4 s) → on the chin (0.9 s) → rest (1.4 s), right hand.
fn nose_then_chin(avatar: &Avatar, fps: f32) -> Animation {
    let rest = Pose::rest(&avatar.skeleton);
    let up = fingers_up(Side::Right);
    let (nose, first) = reach(
        avatar,
        &rest,
        &Reach {
            side: Side::Right,
            site: "nose",
            gap: 0.0,
            hand_rotation: up,
            time: 0.4,
            wanted: 0.0,
        },
    );
    let (chin, second) = reach(
        avatar,
        &rest,
        &Reach {
            side: Side::Right,
            site: "chin",
            gap: 0.0,
            hand_rotation: up,
            time: 0.9,
            wanted: 0.0,
        },
    );
    let mut animation = through_keys(
        &[(0.0, rest.clone()), (0.4, nose), (0.9, chin), (1.4, rest)],
        fps,
    );
    animation.signs.push(sign(0, "NOSE-CHIN", 0.0, 1.4));
    animation.targets.extend([first, second]);
    animation
}

#[test]
fn a_minimum_jerk_stroke_scores_its_textbook_ldlj_and_a_shaky_one_much_lower() {
    // Both avatars: on the compact one the arm IK once put the nose and the chin on different
    // elbow branches (the elbow 0.43 m apart, raised above the shoulder for the nose), and a
    // joint-space blend between them was no single stroke (LDLJ −6.3).
    for avatar in &avatars() {
        min_jerk_stroke_on(avatar);
    }
}

fn min_jerk_stroke_on(avatar: &Avatar) {
    let animation = nose_then_chin(avatar, 60.0);
    let metrics = report(&animation, avatar).unwrap();
    assert_eq!(
        metrics.movements.len(),
        1,
        "one movement between two target moments"
    );
    let movement = &metrics.movements[0];
    assert_eq!((movement.start, movement.end), (0.4, 0.9));
    assert!(movement.excursion > 0.02, "{movement:?}");
    // A minimum-jerk stroke scores −5.32 in the peak-speed form; the blend is minimum-jerk
    // in joint angles, so the wrist path is close to, not exactly, minimum-jerk.
    let stroke = movement.ldlj.unwrap();
    assert!((stroke + 5.32).abs() < 0.4, "{stroke}");
    let right = &metrics.signs[0].smoothness[1];
    assert_eq!(right.side, Side::Right);
    let left = &metrics.signs[0].smoothness[0];
    assert_eq!(left.ldlj, None, "the resting hand has no jerk measure");
    // Three strokes and two stops in one sign are less smooth than one stroke.
    assert!(right.ldlj.unwrap() < stroke - 1.0, "{:?}", right.ldlj);

    let shoulder = avatar.skeleton.joint("r_shoulder").unwrap();
    let frames: Vec<Pose> = animation
        .frames()
        .iter()
        .enumerate()
        .map(|(i, pose)| {
            let mut p = pose.clone();
            let tremor = Quat::from_rotation_x(0.01 * (i as f32 * 1.3).sin());
            p.set_rotation(shoulder, pose.rotation(shoulder) * tremor);
            p
        })
        .collect();
    let mut shaky = Animation::new(animation.fps(), frames);
    shaky.signs = animation.signs.clone();
    shaky.targets = animation.targets.clone();
    let metrics = report(&shaky, avatar).unwrap();
    let tremor = metrics.movements[0].ldlj.unwrap();
    assert!(tremor < stroke - 3.0, "smooth {stroke}, shaky {tremor}");
    for target in &metrics.targets {
        assert!(target.location_error.is_finite());
    }
}

#[test]
fn an_animation_without_signs_or_targets_is_still_measured() {
    let avatar = &avatars()[0];
    let rest = Pose::rest(&avatar.skeleton);
    let mut moved = rest.clone();
    moved.root_position += Vec3::new(0.0, 0.0, 0.1);
    let animation = through_keys(&[(0.0, rest), (0.5, moved)], 30.0);
    let metrics = report(&animation, avatar).unwrap();
    assert!(metrics.signs.is_empty() && metrics.targets.is_empty());
    assert_eq!(metrics.frames, 16);
    assert_eq!(metrics.worst.location_error, None);
    assert_eq!(metrics.worst.penetration, 0.0);
    assert!(metrics.warnings().is_empty());
}
