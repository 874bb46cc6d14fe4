//! The performer on the built-in avatars: contact at the target moment, durations, blending
//! between signs, start and end at rest — measured on the animation with the avatar's own
//! forward kinematics.

mod perform_support;

use perform_support::*;
use signloom::avatar::Avatar;
use signloom::synth::Animation;
use signloom::synth::perform::{PerformOptions, Performer, perform};
use signloom::synth::{Side, WarningKind};

/// The index fingertip on the nose, fingers up, palm to the left, then a move out.
const TOUCH_NOSE: &str = "hamfinger2,hamextfingeru,hampalml,hamnose,hamtouch,hammoveo";
/// A plain one-movement sign in neutral space.
const MOVE_OUT: &str = "hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo";
/// A sign at the forehead.
const AT_FOREHEAD: &str = "hamfist,hamextfingeru,hampalml,hamforehead,hammovedo";

fn miss_at_marks(avatar: &Avatar, animation: &Animation) -> Vec<(String, f32)> {
    animation
        .targets
        .iter()
        .map(|m| {
            let pose = animation.sample(m.time);
            let world = avatar.skeleton.forward_kinematics(&pose);
            (
                m.label.clone(),
                world
                    .point(m.hand_joint, m.hand_offset)
                    .distance(m.position),
            )
        })
        .collect()
}

#[test]
fn the_idle_hand_of_a_one_handed_sign_is_fed_its_rest_exactly() {
    use signloom::synth::perform::channels::ChannelDynamics;
    use signloom::synth::perform::feedforward::fed_reference;
    // Its timeline is glides from rest to rest; differencing five samples of them fed the
    // channels a micrometre jitter, now the still stretches are read as they are. The moving
    // hand's holds are fed their place, exactly, as well.
    for avatar in avatars() {
        let score = scored(&avatar, MOVE_OUT);
        let dynamics = ChannelDynamics::new(1.0 / 30.0);
        let idle = score.hand(Side::Left);
        assert!(
            !idle.segments.is_empty(),
            "the idle hand has its own timeline"
        );
        let frames = (score.duration() * 30.0) as usize + 1;
        for frame in 0..frames {
            let t = frame as f32 / 30.0;
            let fed = fed_reference(idle, t, dynamics.lead, dynamics.omega);
            assert_eq!(fed, idle.rest, "{}: at {t:.3} s", avatar.name);
        }
        let moving = score.hand(Side::Right);
        let holds: Vec<_> = moving
            .segments
            .iter()
            .filter(|s| s.node.is_still())
            .collect();
        assert!(
            !holds.is_empty(),
            "{}: the sign holds somewhere",
            avatar.name
        );
        for hold in holds.iter().filter(|s| s.length > 0.1) {
            let t = hold.start + 0.5 * hold.length - dynamics.lead;
            let fed = fed_reference(moving, t, dynamics.lead, dynamics.omega);
            assert_eq!(fed, hold.node.start, "{}: at {t:.3} s", avatar.name);
        }
    }
}

#[test]
fn touching_the_nose_puts_the_hand_part_on_it_at_the_target_moment_on_both_avatars() {
    for avatar in avatars() {
        let animation = perform(&avatar, &[hamnosys(TOUCH_NOSE)], &still());
        let misses = miss_at_marks(&avatar, &animation);
        assert!(!misses.is_empty(), "{}: no target moment", avatar.name);
        let (label, miss) = &misses[0];
        assert!(label.contains("nose"), "{label}");
        assert!(
            *miss < 1e-3,
            "{}: {label} missed by {:.2} mm",
            avatar.name,
            miss * 1e3
        );
        eprintln!(
            "{}: {label} at the target moment: {:.3} mm",
            avatar.name,
            miss * 1e3
        );
        // And the nose site of the avatar is where the mark says.
        let nose = avatar.site("nose").unwrap().rest_position(&avatar.skeleton);
        assert!(animation.targets[0].position.distance(nose) < 0.02);
    }
}

#[test]
fn a_plain_one_movement_sign_lasts_a_human_time() {
    for avatar in avatars() {
        for notation in [MOVE_OUT, TOUCH_NOSE, AT_FOREHEAD] {
            let animation = perform(&avatar, &[hamnosys(notation)], &still());
            let sign = &animation.signs[0];
            let length = sign.end - sign.start;
            assert!(
                (0.5..=1.5).contains(&length),
                "{} {notation}: {length:.2} s",
                avatar.name
            );
            assert!(
                animation.duration() > sign.end,
                "ends with the return to rest"
            );
        }
    }
}

fn rest_distance(avatar: &Avatar, animation: &Animation, frame: usize) -> f32 {
    let world = avatar
        .skeleton
        .forward_kinematics(&animation.frames()[frame]);
    let rest = avatar.skeleton.forward_kinematics(&animation.frames()[0]);
    let wrist = joint(avatar, "r_radiocarpal");
    world.positions[wrist.0].distance(rest.positions[wrist.0])
}

#[test]
fn the_performance_starts_and_ends_at_rest_and_signs_blend_without_returning_to_it() {
    let avatar = &avatars()[0];
    let signs = [
        hamnosys(TOUCH_NOSE),
        hamnosys(AT_FOREHEAD),
        hamnosys(MOVE_OUT),
    ];
    let animation = perform(avatar, &signs, &still());
    assert_eq!(animation.signs.len(), 3);
    let last = animation.frames().len() - 1;
    assert!(
        rest_distance(avatar, &animation, last) < 1e-3,
        "ends at rest"
    );
    // Consecutive signs touch in time, and between the first sign's start and the last
    // sign's end the right wrist never comes near its rest position.
    for pair in animation.signs.windows(2) {
        assert!((pair[1].start - pair[0].end).abs() < 1e-4, "{pair:?}");
    }
    let from = animation.nearest_frame(animation.signs[0].start + 0.3);
    let to = animation.nearest_frame(animation.signs[2].end);
    let closest = (from..=to)
        .map(|f| rest_distance(avatar, &animation, f))
        .fold(f32::INFINITY, f32::min);
    assert!(
        closest > 0.15,
        "the hand came within {closest:.3} m of rest"
    );
}

#[test]
fn the_same_seed_gives_the_same_frames_and_another_seed_other_ambient_motion() {
    let avatar = &avatars()[1];
    let signs = [hamnosys(MOVE_OUT)];
    let options = PerformOptions {
        seed: 42,
        ..PerformOptions::default()
    };
    let a = perform(avatar, &signs, &options);
    let mut performer = Performer::new(avatar).unwrap();
    let b = performer.perform(&signs, &options);
    let c = perform(avatar, &signs, &PerformOptions { seed: 7, ..options });
    assert_eq!(a.frames(), b.frames());
    assert_ne!(a.frames(), c.frames());
}

#[test]
fn ambient_motion_is_small_and_stays_small_over_a_long_performance() {
    let avatar = &avatars()[0];
    let signs: Vec<_> = (0..6)
        .map(|i| hamnosys([MOVE_OUT, AT_FOREHEAD, TOUCH_NOSE][i % 3]))
        .collect();
    let animation = perform(avatar, &signs, &PerformOptions::default());
    assert!(animation.duration() > 5.0);
    let head = joint(avatar, "skullbase");
    let chest = joint(avatar, "vt6");
    let (mut head_max, mut chest_max) = (0.0f32, 0.0f32);
    for pose in animation.frames() {
        head_max = head_max.max(pose.rotation(head).angle_between(glam::Quat::IDENTITY));
        chest_max = chest_max.max(pose.rotation(chest).angle_between(glam::Quat::IDENTITY));
    }
    assert!(
        (0.3f32.to_radians()..3f32.to_radians()).contains(&head_max),
        "head drifts up to {:.2}°",
        head_max.to_degrees()
    );
    assert!(
        (0.05f32.to_radians()..1.5f32.to_radians()).contains(&chest_max),
        "chest moves up to {:.2}°",
        chest_max.to_degrees()
    );
    // Switched off, the body is still.
    let still_animation = perform(avatar, &signs[..1], &still());
    for pose in still_animation.frames() {
        assert_eq!(pose.rotation(head), glam::Quat::IDENTITY);
    }
}

/// Index finger up, palm left, close to the right of the chest, moving left and brushing
/// the chest centre on the way.
const BRUSH_CHEST: &str = "hamfinger2,hamextfingeru,hampalml,hamchest,hamlrat,hamclose,hammovel,hamseqbegin,hambrushing,hamchest,hamseqend";

#[test]
fn a_brushing_movement_passes_the_brushed_place_half_way() {
    for avatar in avatars() {
        // The plan passes exactly through the brushed place at the brushing moment…
        let score = scored(&avatar, BRUSH_CHEST);
        let brush = score
            .marks
            .iter()
            .find(|m| m.label.contains("brushed"))
            .expect("a brushing moment");
        assert_eq!(brush.wanted_distance, 0.0, "brushing touches");
        let reference = score.hand(Side::Right).eval(brush.time);
        let performer = Performer::new(&avatar).unwrap();
        let chain = &performer.hand(Side::Right).chain;
        let planned =
            reference.wrist + reference.rotation * chain.pinned(&reference.part, &reference.shape);
        assert!(
            planned.distance(brush.position) < 1e-4,
            "{} planned {planned}",
            avatar.name
        );
        // …and the hand, sampled finely, comes within the touch band of it.
        let animation = perform(
            &avatar,
            &[hamnosys(BRUSH_CHEST)],
            &PerformOptions {
                fps: 120.0,
                ..still()
            },
        );
        let mark = animation
            .targets
            .iter()
            .find(|m| m.label.contains("brushed"))
            .unwrap();
        let closest = animation
            .frames()
            .iter()
            .map(|pose| {
                avatar
                    .skeleton
                    .forward_kinematics(pose)
                    .point(mark.hand_joint, mark.hand_offset)
                    .distance(mark.position)
            })
            .fold(f32::INFINITY, f32::min);
        // Where the wrist cannot turn the hand as notated the placement may miss; that must
        // then be reported, never silent.
        let reported = animation.warnings.iter().any(|w| {
            matches!(
                w.kind,
                WarningKind::ContactMissed | WarningKind::OrientationMissed
            )
        });
        eprintln!(
            "{}: closest pass {:.1} mm from the brushed place",
            avatar.name,
            closest * 1e3
        );
        assert!(
            closest < 5e-3 || reported,
            "{}: the hand passes {:.1} mm from the brushed place, unreported",
            avatar.name,
            closest * 1e3
        );
        // (The default avatar used to pass within 5 mm here too, with the wrist turned 15°
        // past its own elliptical flexion/deviation cone; within the avatar's limits the
        // index-up, palm-left hand at the chest is ≈ 60° off and reported.)
        let on_the_way = animation
            .targets
            .iter()
            .filter(|m| m.time < mark.time)
            .count();
        assert!(on_the_way >= 1, "the initial posture comes first");
    }
}

#[test]
fn what_is_not_performed_is_reported_on_its_symbols_with_a_time() {
    let avatar = &avatars()[0];
    // Symbol 5 (index 4) is the obsolete cross movement.
    let animation = perform(
        avatar,
        &[
            hamnosys(MOVE_OUT),
            hamnosys("hamflathand,hamextfingeruo,hampalmd,hamchest,hammovecross"),
        ],
        &still(),
    );
    let unsupported: Vec<_> = animation
        .warnings
        .iter()
        .filter(|w| w.kind == WarningKind::Unsupported)
        .collect();
    assert_eq!(unsupported.len(), 1, "{:?}", animation.warnings);
    let w = unsupported[0];
    assert_eq!(w.sign, 1);
    let span = w.span.expect("located on the notation");
    assert_eq!((span.start, span.end), (4, 5), "{w:?}");
    let time = w.time.expect("a moment");
    let sign = &animation.signs[1];
    assert!(
        (sign.start..=sign.end).contains(&time),
        "{time} outside {sign:?}"
    );
}

/// NGT handshapes that name a digit contact, the fingers of a pinch or an enclosed thumb
/// are performed as notated, on both avatars: at the sign's last target moment the thumb
/// tip is where the shape puts it (the avatar's own forward kinematics), and nothing is
/// reported as posed without.
#[test]
fn ngt_digit_contacts_and_pinches_of_other_fingers_are_posed_as_notated() {
    // Gloss, the digits (2–5) whose tips' mean the thumb tip meets (three or more bunch
    // behind the leading two), the digit whose tip stands free of the thumb (≥ 4 cm).
    let cases: [(&str, &[u8], Option<u8>); 8] = [
        ("P-SP", &[3], Some(2)),
        ("D-SP", &[3, 4], Some(2)),
        ("INJECTIE", &[2, 3], Some(5)),
        ("VERDOVEN", &[2, 3], Some(5)),
        ("F-SP", &[], Some(3)),
        ("E-SP", &[], None),
        ("R-SP", &[], None),
        ("IETS", &[], None),
    ];
    let tip = |digit: u8| format!("r_carpal_distal_phalanx_{digit}_tip");
    for avatar in avatars() {
        for (gloss, meets, free) in cases {
            let sign = ngt(gloss).remove(0);
            let animation = performed(&avatar, &sign);
            let unposed: Vec<_> = animation
                .warnings
                .iter()
                .filter(|w| w.message.contains("posed without"))
                .collect();
            assert!(unposed.is_empty(), "{gloss}: {unposed:?}");
            let mark = animation
                .targets
                .iter()
                .rfind(|m| m.side == Side::Right)
                .expect("a target of the right hand");
            let world = avatar
                .skeleton
                .forward_kinematics(&animation.sample(mark.time));
            let at = |digit: u8| {
                let (joint, offset) = end_site(&avatar, &tip(digit));
                world.point(joint, offset)
            };
            let thumb = at(1);
            if !meets.is_empty() {
                let mean = meets.iter().map(|d| at(*d)).sum::<glam::Vec3>() / meets.len() as f32;
                let d = thumb.distance(mean);
                assert!(
                    d < 6e-3,
                    "{gloss} on {}: thumb to {meets:?} {:.1} mm",
                    avatar.name,
                    d * 1e3
                );
            }
            if let Some(digit) = free {
                let d = thumb.distance(at(digit));
                assert!(
                    d > 0.04,
                    "{gloss} on {}: digit {digit} {:.1} mm from the thumb",
                    avatar.name,
                    d * 1e3
                );
            }
        }
    }
}
