//! The performer on the built-in avatars: contact at the target moment, durations, blending
//! between signs, start and end at rest — measured on the animation with the avatar's own
//! forward kinematics.

mod perform_support;

use perform_support::*;
use signloom::avatar::Avatar;
use signloom::synth::Animation;
use signloom::synth::perform::{PerformOptions, Performer, perform};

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
