//! Hand orientation as a viewer sees it (issue 5, §5 item 6): common notated orientations,
//! placed in neutral space on either hand, are reached within 22.5° both by the placer's own
//! account (`arm.hand_rotation` against the wanted rotation) and on the posed skeleton, where
//! the finger and palm directions are measured from the joint centres the avatar's forward
//! kinematics puts out — so a sign or mirroring slip anywhere between notation, IK and pose
//! shows up, even one the placer's bookkeeping shares — and the elbow and wrist stay within
//! the avatar's own joint limits.

mod perform_support;
use glam::Vec3;
use perform_support::{avatars, spec};
use signloom::avatar::{Avatar, Pose, WorldPose};
use signloom::phonology::Direction;
use signloom::synth::Side;
use signloom::synth::place::Placer;

/// §5 item 6: half of HamNoSys's 45° step.
const PASS: f32 = 22.5;

/// (extended fingers, palm) for the right hand, HamNoSys direction letters; the left hand
/// gets the mirror image (l ↔ r). Fingers forward with the palm down, up, toward the midline
/// or down-in; fingers up (palm in, forward via the relative reading, or toward the body);
/// fingers across the body and down-forward — the orientations most NGT signs in front of
/// the body start from.
const COMMON: &[(&str, &str)] = &[
    ("o", "d"),
    ("o", "u"),
    ("o", "l"),
    ("o", "dl"),
    ("o", "ul"),
    ("ol", "d"),
    ("ol", "l"),
    ("uo", "l"),
    ("uo", "d"),
    ("l", "d"),
    ("l", "l"),
];

fn mirrored(letters: &str, side: Side) -> String {
    match side {
        Side::Right => letters.to_string(),
        Side::Left => letters
            .chars()
            .map(|c| match c {
                'l' => 'r',
                'r' => 'l',
                other => other,
            })
            .collect(),
    }
}

/// Finger direction (wrist → middle knuckle, the extended-finger axis of §5 item 6) and palm
/// normal (out of the palm: across the knuckles × fingers, signed for the side) of the posed
/// hand.
fn seen(avatar: &Avatar, world: &WorldPose, side: Side) -> (Vec3, Vec3) {
    let p = |n: &str| {
        let joint = avatar.skeleton.joint(&format!("{}{n}", side.prefix()));
        world.positions[joint.expect("H-Anim hand joint").0]
    };
    let wrist = p("radiocarpal");
    let fingers = (p("metacarpophalangeal_3") - wrist).normalize();
    let across = p("metacarpophalangeal_2") - p("metacarpophalangeal_5");
    let palm = (across.cross(fingers) * -side.sign()).normalize();
    (fingers, (palm - fingers * palm.dot(fingers)).normalize())
}

/// The wanted finger direction and palm normal (orthogonalised against the fingers).
fn wanted(fingers: &str, palm: &str) -> (Vec3, Vec3) {
    let f = Direction::parse(fingers).expect("direction").unit_vector();
    let p = Direction::parse(palm).expect("direction").unit_vector();
    (f, (p - f * p.dot(f)).normalize())
}

#[test]
fn common_orientations_in_neutral_space_are_seen_as_notated_on_both_hands() {
    let mut failures = Vec::new();
    for avatar in avatars() {
        let mut placer = Placer::new(&avatar, Side::Right).expect("rig");
        for side in [Side::Right, Side::Left] {
            for (fingers, palm) in COMMON {
                let (fingers, palm) = (mirrored(fingers, side), mirrored(palm, side));
                let names = format!(
                    "{}hamflathand,hamextfinger{fingers},hampalm{palm},hamneutralspace",
                    if side == Side::Left {
                        "hamnondominant,"
                    } else {
                        ""
                    }
                );
                let spec = spec(&names);
                let manual = spec.manual.as_ref().expect("manual");
                let resolved = placer.resolve(&avatar, None, &manual.posture, &manual.flags);
                let hand = resolved
                    .hands()
                    .find(|h| h.side == side)
                    .expect("the notated hand is placed");
                let mut pose = Pose::rest(&avatar.skeleton);
                assert!(placer.write_pose(&avatar, &resolved, &mut pose).is_empty());
                let world = avatar.skeleton.forward_kinematics(&pose);
                let (seen_fingers, seen_palm) = seen(&avatar, &world, side);
                let (want_fingers, want_palm) = wanted(&fingers, &palm);
                let reported = hand
                    .arm
                    .hand_rotation
                    .angle_between(hand.rotation)
                    .to_degrees();
                let finger_miss = seen_fingers.angle_between(want_fingers).to_degrees();
                let palm_miss = seen_palm.angle_between(want_palm).to_degrees();
                if reported > PASS || finger_miss > PASS || palm_miss > PASS {
                    failures.push(format!(
                        "{} {side:?} fingers {fingers} palm {palm}: reported {reported:.0}°, \
                         seen fingers {finger_miss:.0}° and palm {palm_miss:.0}° off",
                        avatar.name
                    ));
                }
                // Within the avatar's own limits: elbow flexion and pronation, wrist flexion
                // and deviation are measured about the avatar's axes (its elbow is a hinge
                // with twist, its wrist an elliptical cone without twist).
                for joint in ["elbow", "radiocarpal"] {
                    let id = avatar
                        .skeleton
                        .joint(&format!("{}{joint}", side.prefix()))
                        .expect("H-Anim arm joint");
                    let excess = avatar
                        .skeleton
                        .get(id)
                        .limits
                        .excess(pose.rotation(id))
                        .to_degrees();
                    assert!(
                        excess < 0.5,
                        "{} {side:?} fingers {fingers} palm {palm}: {joint} {excess:.1}° past \
                         the avatar's limits",
                        avatar.name
                    );
                }
                // The placer's account and the skeleton agree: the hand's rest directions
                // turned by the rotation the placer says it reached are what the pose shows.
                let rest = avatar
                    .skeleton
                    .forward_kinematics(&Pose::rest(&avatar.skeleton));
                let (rest_fingers, rest_palm) = seen(&avatar, &rest, side);
                let turned = hand.arm.hand_rotation;
                let drift = (turned * rest_fingers)
                    .angle_between(seen_fingers)
                    .max((turned * rest_palm).angle_between(seen_palm))
                    .to_degrees();
                assert!(
                    drift < 0.5,
                    "{} {side:?} fingers {fingers} palm {palm}: the pose is {drift:.1}° from \
                     the rotation the placer reports",
                    avatar.name
                );
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
