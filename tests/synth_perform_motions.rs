//! Movements other than paths, and the hands' roles: a sign of the non-dominant hand, wrist
//! nodding, finger play, a handshape change, alternating hands, sign-level timing.

mod perform_support;

use glam::Quat;
use perform_support::*;
use signloom::avatar::Avatar;
use signloom::synth::Animation;
use signloom::synth::perform::perform;
use signloom::synth::{Side, WarningKind};

fn world_y(avatar: &Avatar, animation: &Animation, joint_name: &str) -> Vec<f32> {
    let id = joint(avatar, joint_name);
    animation
        .frames()
        .iter()
        .map(|pose| avatar.skeleton.forward_kinematics(pose).positions[id.0].y)
        .collect()
}

fn local_angles(avatar: &Avatar, animation: &Animation, joint_name: &str) -> Vec<f32> {
    let id = joint(avatar, joint_name);
    animation
        .frames()
        .iter()
        .map(|pose| pose.rotation(id).angle_between(Quat::IDENTITY))
        .collect()
}

fn range(values: &[f32]) -> f32 {
    values.iter().cloned().fold(f32::MIN, f32::max)
        - values.iter().cloned().fold(f32::MAX, f32::min)
}

#[test]
fn a_sign_of_the_non_dominant_hand_moves_the_left_hand_only() {
    let avatar = &avatars()[0];
    let animation = perform(
        avatar,
        &[hamnosys(
            "hamnondominant,hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo",
        )],
        &still(),
    );
    let right = path(
        avatar,
        &animation,
        joint(avatar, "r_radiocarpal"),
        glam::Vec3::ZERO,
    );
    let left = path(
        avatar,
        &animation,
        joint(avatar, "l_radiocarpal"),
        glam::Vec3::ZERO,
    );
    let moved = |p: &[glam::Vec3]| p.iter().map(|x| x.distance(p[0])).fold(0.0, f32::max);
    assert!(
        moved(&right) < 1e-3,
        "the right hand moved {:.3} m",
        moved(&right)
    );
    assert!(
        moved(&left) > 0.2,
        "the left hand moved {:.3} m",
        moved(&left)
    );
    assert!(animation.targets.iter().all(|m| m.side == Side::Left));
}

#[test]
fn nodding_turns_the_hand_at_the_wrist_and_finger_play_wiggles_the_fingers() {
    let avatar = &avatars()[0];
    let nod = perform(
        avatar,
        &[hamnosys(
            "hamflathand,hamextfingero,hampalmd,hamchest,hamnodding",
        )],
        &still(),
    );
    let plain = perform(
        avatar,
        &[hamnosys("hamflathand,hamextfingero,hampalmd,hamchest")],
        &still(),
    );
    // The plan nods the hand by the notated amplitude about the wrist, which stays put…
    let score = scored(
        avatar,
        "hamflathand,hamextfingero,hampalmd,hamchest,hamnodding",
    );
    let (from, to) = (score.marks[0].time, score.signs[0].end);
    let timeline = score.hand(Side::Right);
    let base = timeline.eval(from);
    let (mut turned, mut moved) = (0.0f32, 0.0f32);
    for i in 0..=50 {
        let r = timeline.eval(from + (to - from) * i as f32 / 50.0);
        turned = turned.max(r.rotation.angle_between(base.rotation));
        moved = moved.max(r.wrist.distance(base.wrist));
    }
    assert!(
        turned > 25f32.to_radians(),
        "planned nod {:.1}°",
        turned.to_degrees()
    );
    assert!(moved < 1e-4, "the wrist moves {moved} m");
    // …and the animation shows it, or says why not (the wrist held at its limits).
    let start = nod.nearest_frame(from);
    let end = nod.nearest_frame(to);
    let hand = joint(avatar, "r_radiocarpal");
    let world: Vec<Quat> = nod.frames()[start..=end]
        .iter()
        .map(|pose| avatar.skeleton.forward_kinematics(pose).orientations[hand.0])
        .collect();
    let shown = world
        .iter()
        .map(|q| q.angle_between(world[0]))
        .fold(0.0, f32::max);
    let reported = nod
        .warnings
        .iter()
        .any(|w| w.kind == WarningKind::OrientationMissed);
    eprintln!(
        "nod: planned {:.1}°, shown {:.1}°, reported {reported}",
        turned.to_degrees(),
        shown.to_degrees()
    );
    assert!(
        shown > 15f32.to_radians() || reported,
        "the nod is lost silently"
    );
    assert!(nod.signs[0].end - nod.signs[0].start > plain.signs[0].end - plain.signs[0].start);

    let play = perform(
        avatar,
        &[hamnosys(
            "hamfinger2345,hamextfingeru,hampalml,hamchest,hamfingerplay",
        )],
        &still(),
    );
    let (start, end) = (
        play.nearest_frame(play.targets[0].time),
        play.nearest_frame(play.signs[0].end),
    );
    for finger in ["r_metacarpophalangeal_2", "r_metacarpophalangeal_5"] {
        let flex = local_angles(avatar, &play, finger);
        assert!(range(&flex[start..=end]) > 0.1, "{finger} barely moves");
    }
}

#[test]
fn a_replacement_changes_the_handshape_in_place() {
    let avatar = &avatars()[0];
    let animation = perform(
        avatar,
        &[hamnosys(
            "hamfist,hamextfingeruo,hampalmd,hamchest,hamreplace,hamflathand",
        )],
        &still(),
    );
    let index = local_angles(avatar, &animation, "r_metacarpophalangeal_2");
    let at_start = index[animation.nearest_frame(animation.targets[0].time)];
    let at_end = index[animation.nearest_frame(animation.signs[0].end)];
    assert!(
        at_start > 60f32.to_radians(),
        "a fist: {:.0}°",
        at_start.to_degrees()
    );
    assert!(
        at_end < 20f32.to_radians(),
        "a flat hand: {:.0}°",
        at_end.to_degrees()
    );
}

#[test]
fn alternating_hands_reach_their_highest_points_at_different_times() {
    let avatar = &avatars()[0];
    let animation = perform(
        avatar,
        &[hamnosys(
            "hamsymmlr,hamalternatingmotion,hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveu,hamrepeatfromstart",
        )],
        &still(),
    );
    let argmax = |v: &[f32]| {
        v.iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, _)| i)
            .unwrap()
    };
    let right = world_y(avatar, &animation, "r_radiocarpal");
    let left = world_y(avatar, &animation, "l_radiocarpal");
    let gap = (argmax(&right) as f32 - argmax(&left) as f32).abs() / animation.fps();
    assert!(gap > 0.1, "the hands peak {gap:.2} s apart");
    assert!(
        range(&left) > 0.15 && range(&right) > 0.15,
        "both hands move"
    );
}

#[test]
fn a_sign_level_duration_is_honoured() {
    let avatar = &avatars()[0];
    let mut sign = hamnosys("hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo");
    sign.spec.timing.duration = Some(2.0);
    let animation = perform(avatar, &[sign], &still());
    let length = animation.signs[0].end - animation.signs[0].start;
    assert!((length - 2.0).abs() < 0.02, "{length:.3} s");
    let fast = perform(
        avatar,
        &[hamnosys(
            "hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo",
        )],
        &signloom::synth::perform::PerformOptions {
            speed: 2.0,
            ..still()
        },
    );
    let normal = perform(
        avatar,
        &[hamnosys(
            "hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo",
        )],
        &still(),
    );
    let ratio =
        (normal.signs[0].end - normal.signs[0].start) / (fast.signs[0].end - fast.signs[0].start);
    assert!((ratio - 2.0).abs() < 0.05, "speed 2 → {ratio:.2}× shorter");
}

#[test]
fn hold_over_keeps_the_other_hand_where_the_previous_sign_left_it() {
    let avatar = &avatars()[0];
    let signs = [
        hamnosys("hamsymmlr,hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo"),
        hamnosys("hamnomotion,hamfinger2,hamextfingeru,hampalml,hamnose,hamtouch"),
    ];
    assert!(signs[1].spec.manual.as_ref().unwrap().flags.holdover);
    let animation = perform(avatar, &signs, &still());
    let left = path(
        avatar,
        &animation,
        joint(avatar, "l_radiocarpal"),
        glam::Vec3::ZERO,
    );
    let (first, second) = (&animation.signs[0], &animation.signs[1]);
    let held = left[animation.nearest_frame(first.end)];
    let drift = (animation.nearest_frame(second.start)..=animation.nearest_frame(second.end))
        .map(|f| left[f].distance(held))
        .fold(0.0, f32::max);
    assert!(drift < 0.01, "the held hand drifts {drift:.3} m");
    // Without hold-over the idle hand goes back down.
    let plain = [
        hamnosys("hamsymmlr,hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo"),
        hamnosys("hamfinger2,hamextfingeru,hampalml,hamnose,hamtouch"),
    ];
    let animation = perform(avatar, &plain, &still());
    let left = path(
        avatar,
        &animation,
        joint(avatar, "l_radiocarpal"),
        glam::Vec3::ZERO,
    );
    let end = animation.nearest_frame(animation.signs[1].end);
    assert!(left[end].distance(left[0]) < 0.01, "the idle hand rests");
}
