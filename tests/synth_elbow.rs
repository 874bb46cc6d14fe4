//! Elbows are not raised over the shoulder with the forearm hanging from them, a pose signers
//! take only to reach above the head, nor brought across the body's midline
//! (docs/synthesis.md §4, §7): the swivel search weighs an elbow's height over the shoulder
//! and its nearness to the midline (or, under a hand out at its side, in front of the
//! sternum), and a hand at the face does not count its own wrist as the forearm running into
//! the head.

mod perform_support;

use glam::Vec3;
use perform_support::{avatars, hamnosys, joint, ngt, performed};
use signloom::avatar::{Avatar, WorldPose, default_avatar};
use signloom::synth::Animation;

/// An elbow this far over its shoulder (m) with the wrist below it is "raised": 10 cm.
const RAISED: f32 = 0.10;

/// Frames × arms of `animation` with a raised elbow.
fn raised_frames(avatar: &Avatar, animation: &Animation) -> usize {
    let arms = [
        ("r_shoulder", "r_elbow", "r_radiocarpal"),
        ("l_shoulder", "l_elbow", "l_radiocarpal"),
    ]
    .map(|(s, e, w)| (joint(avatar, s), joint(avatar, e), joint(avatar, w)));
    arm_frames(avatar, animation, |world| {
        arms.iter()
            .filter(|(s, e, w)| {
                let [s, e, w] = [s, e, w].map(|j| world.point(*j, Vec3::ZERO));
                e.y - s.y > RAISED && w.y < e.y
            })
            .count()
    })
}

/// The sum over the frames of `animation` of `arms_in(frame's world pose)`.
fn arm_frames(
    avatar: &Avatar,
    animation: &Animation,
    arms_in: impl Fn(&WorldPose) -> usize,
) -> usize {
    animation
        .frames()
        .iter()
        .map(|pose| arms_in(&avatar.skeleton.forward_kinematics(pose)))
        .sum()
}

/// NGT MAXIMA (a bent C at the eye) held its right elbow 28 cm over the shoulder for the
/// whole sign (every ψ counted the wrist at the face as forearm in the head); VERZINNEN (an
/// index nail at the forehead) 41 frames; OPEN-CL{OGEN} (index nails to the forehead) both
/// elbows, its target posture read without the hand's orientation (`Placer::resolve_target`).
#[test]
fn a_hand_at_the_face_is_not_held_on_a_raised_elbow() {
    for gloss in ["MAXIMA", "VERZINNEN", "OPEN-CL{OGEN}"] {
        let sign = ngt(gloss).remove(0);
        for avatar in avatars() {
            let frames = raised_frames(&avatar, &performed(&avatar, &sign));
            assert_eq!(
                frames, 0,
                "{gloss} on {}: {frames} raised-elbow frames",
                avatar.name
            );
        }
    }
}

/// Over every tenth NGT sign on the default avatar (30 fps, no ambient motion): 137 of the
/// 2,203 signs had a raised-elbow frame before, 43 now (docs/synthesis.md §9); of this sample
/// 14 did before, 6 now, and at most 8 may.
#[test]
fn few_real_signs_raise_an_elbow_over_the_shoulder() {
    let avatar = default_avatar();
    let signs = perform_support::ngt_all();
    let sample: Vec<_> = signs.iter().step_by(10).collect();
    let raised: Vec<&str> = sample
        .iter()
        .filter(|sign| raised_frames(&avatar, &performed(&avatar, sign)) > 0)
        .map(|sign| sign.spec.gloss.as_str())
        .collect();
    assert!(
        raised.len() <= 8,
        "{} of {} signs raise an elbow: {raised:?}",
        raised.len(),
        sample.len()
    );
}

/// A point of the body's midline at rest (between the sternoclavicular joints) and the
/// direction out to the avatar's left from it.
fn midline_and_left(avatar: &Avatar) -> (Vec3, Vec3) {
    let rest = avatar
        .skeleton
        .forward_kinematics(&signloom::avatar::Pose::rest(&avatar.skeleton));
    let centre = |name: &str| rest.point(joint(avatar, name), Vec3::ZERO);
    let midline = centre("l_sternoclavicular").lerp(centre("r_sternoclavicular"), 0.5);
    (midline, (centre("l_shoulder") - midline).normalize())
}

/// How far (m) an elbow of `animation` comes past the body's midline toward the other side
/// at worst (negative: how near it stays to it).
fn midline_crossing(avatar: &Avatar, animation: &Animation) -> f32 {
    let (midline, outward) = midline_and_left(avatar);
    let (left, right) = (joint(avatar, "l_elbow"), joint(avatar, "r_elbow"));
    animation
        .frames()
        .iter()
        .map(|pose| {
            let world = avatar.skeleton.forward_kinematics(pose);
            let across =
                |elbow, sign: f32| -sign * (world.point(elbow, Vec3::ZERO) - midline).dot(outward);
            across(left, 1.0).max(across(right, -1.0))
        })
        .fold(f32::NEG_INFINITY, f32::max)
}

/// Elbows chosen for the wrist's sake alone crossed the midline (NGT at 30 fps: PERSOON's
/// right elbow 29 mm past it, ANNULEREN's 28 mm, SHOW's 17 mm, DOEI's 6 mm; here PERSOON's
/// 15 mm on the default avatar). An elbow within 5 cm of the midline now costs the swivel
/// search and the held-rotation choice 10 rad per metre; these stay on their own side. NGT
/// OF's hands move out and up to palms up, and both elbows met in front of the chin (58 mm
/// past the midline): the swivel offset chosen for palms up at the start's place was carried
/// to where the movement ends; a target posture without a location now keeps the offset the
/// hand comes with.
#[test]
fn elbows_stay_on_their_own_side_of_the_midline() {
    for gloss in ["PERSOON", "ANNULEREN", "SHOW", "DOEI", "OF"] {
        let sign = ngt(gloss).remove(0);
        for avatar in avatars() {
            let crossing = midline_crossing(&avatar, &performed(&avatar, &sign));
            println!("{gloss} on {}: {:.1} mm", avatar.name, crossing * 1000.0);
            assert!(
                crossing < 0.0,
                "{gloss} on {}: an elbow {:.0} mm past the midline",
                avatar.name,
                crossing * 1000.0
            );
        }
    }
}

/// Frames × arms of `animation` whose elbow is tucked in front of the chest under a hand out
/// at its side: the elbow within 5 cm of the midline, the wrist more than 5 cm further out.
fn tucked_frames(avatar: &Avatar, animation: &Animation) -> usize {
    let (midline, left) = midline_and_left(avatar);
    let arms = [
        ("l_elbow", "l_radiocarpal", left),
        ("r_elbow", "r_radiocarpal", -left),
    ]
    .map(|(e, w, out)| (joint(avatar, e), joint(avatar, w), out));
    arm_frames(avatar, animation, |world| {
        arms.iter()
            .filter(|(e, w, out)| {
                let (e, w) = (world.point(*e, Vec3::ZERO), world.point(*w, Vec3::ZERO));
                (e - midline).dot(*out) < 0.05 && (w - e).dot(*out) > 0.05
            })
            .count()
    })
}

/// A hand at its own shoulder or cheek with a hard orientation: chosen for the wrist alone,
/// the elbow came in front of the sternum with the forearm pointing out across the chest.
/// NGT VERVANGEN's right elbow (a pinch beside the right shoulder, fingers out-right) came
/// within 4 cm of the midline, and the cross-fade out of it took the upper arm 15 cm into
/// the chest; hearai's two index hands at the cheeks, fingers right, the left elbow 35 mm
/// from the midline and the upper arm 16 mm into the torso. An elbow tucked in under a hand further out now
/// costs the swivel search and the held-rotation choice 10 rad per metre.
#[test]
fn an_elbow_is_not_tucked_in_front_of_the_chest_under_a_hand_at_its_side() {
    let hearai = "hamparbegin,hamfinger2,hamthumbacrossmod,hamplus,hamflathand,\
                  hamfingerstraightmod,hambetween,hamfist,hamparend,hamextfingerr,hampalmd,\
                  hamcheek,hammovedo";
    let signs = [
        ("VERVANGEN", ngt("VERVANGEN").remove(0)),
        ("hearai NDomHanBF2-0", hamnosys(hearai)),
    ];
    for (name, sign) in &signs {
        for avatar in avatars() {
            let frames = tucked_frames(&avatar, &performed(&avatar, sign));
            assert_eq!(
                frames, 0,
                "{name} on {}: {frames} tucked-elbow frames",
                avatar.name
            );
        }
    }
}

/// NGT KAPPER's scissors move in over the top of the head to its back. The straight way
/// from there down to rest passes 8 cm from the right shoulder at its height, nearer than
/// the wrist can come with the elbow within its range: the arm, folded past its limits,
/// dropped behind the back (the elbow 29 cm behind the shoulder, the shoulder 107° past its
/// range). The way bows forward round the shoulder instead: the elbow stays in front of
/// the back and the shoulder within its range on both avatars.
#[test]
fn an_arm_coming_down_from_behind_the_head_comes_round_in_front_of_the_shoulder() {
    use signloom::metrics::report;
    let sign = ngt("KAPPER").remove(0);
    for avatar in avatars() {
        let animation = performed(&avatar, &sign);
        let measured = report(&animation, &avatar).expect("a signing avatar");
        let shoulder = measured
            .limits
            .iter()
            .filter(|l| l.joint_name == "r_shoulder")
            .map(|l| l.peak.summary.max.to_degrees())
            .fold(0.0, f32::max);
        assert!(
            shoulder < 2.0,
            "{}: r_shoulder {shoulder:.1}° past its range",
            avatar.name
        );
        let [s, e] = ["r_shoulder", "r_elbow"].map(|name| joint(&avatar, name));
        let behind = arm_frames(&avatar, &animation, |world| {
            let [s, e] = [s, e].map(|j| world.point(j, Vec3::ZERO));
            usize::from(s.z - e.z > 0.15)
        });
        assert_eq!(
            behind, 0,
            "{}: frames with the elbow 15 cm behind the shoulder",
            avatar.name
        );
    }
}
