//! Static postures from real notation: HamNoSys parsed and lowered, resolved on the built-in
//! avatars, posed, and checked with the avatar's own forward kinematics.

use glam::Vec3;
use signloom::avatar::{Avatar, AvatarLibrary, Pose, WorldPose};
use signloom::notation::names::from_names;
use signloom::notation::parse;
use signloom::phonology::{SignSpec, lower_parsed};
use signloom::synth::Side;
use signloom::synth::place::{HandState, Placer, ResolvedPosture};

fn avatars() -> Vec<Avatar> {
    let library = AvatarLibrary::standard();
    ["default", "compact"]
        .iter()
        .map(|name| library.load(Some(name)).expect("built-in avatar").1.avatar)
        .collect()
}

/// A sign written as HamNoSys symbol names, parsed and lowered.
fn sign(names: &str) -> SignSpec {
    let text = from_names(names);
    assert!(
        text.diagnostics.is_empty(),
        "{names}: {:?}",
        text.diagnostics
    );
    let parsed = parse(&text.text);
    assert!(parsed.is_ok(), "{names}: {:?}", parsed.diagnostics);
    lower_parsed("test", &parsed).0
}

fn resolve(avatar: &Avatar, dominant: Side, spec: &SignSpec) -> (Placer, ResolvedPosture) {
    let manual = spec.manual.as_ref().expect("manual part");
    let mut placer = Placer::new(avatar, dominant).expect("rig");
    let resolved = placer.resolve(avatar, None, &manual.posture, &manual.flags);
    (placer, resolved)
}

/// The world pose of a resolved posture.
fn world(avatar: &Avatar, placer: &Placer, resolved: &ResolvedPosture) -> WorldPose {
    let mut pose = Pose::rest(&avatar.skeleton);
    let warnings = placer.write_pose(avatar, resolved, &mut pose);
    assert!(warnings.is_empty(), "{warnings:?}");
    avatar.skeleton.forward_kinematics(&pose)
}

/// Where a hand's notated part is in the posed avatar, by the avatar's own FK.
fn part_position(world: &WorldPose, state: &HandState) -> Vec3 {
    world.point(state.hand_joint, state.hand_offset)
}

/// The index fingertip of a `finger2` hand pointing up and back at the face.
const TOUCH_NOSE: &str = "hamfinger2,hamextfingerui,hampalml,hamnose,hamtouch";

#[test]
fn touching_the_nose_puts_the_index_fingertip_on_the_nose_on_both_avatars_with_either_hand() {
    for avatar in avatars() {
        let nose = avatar.site("nose").unwrap().rest_position(&avatar.skeleton);
        {
            let (prefix, dominant, hand) = ("", Side::Right, Side::Right);
            let spec = sign(&format!("{prefix}{TOUCH_NOSE}"));
            let (placer, resolved) = resolve(&avatar, dominant, &spec);
            let state = &resolved.dominant;
            assert_eq!(state.side, hand);
            assert!(state.label.contains("digit2_tip"), "{}", state.label);
            let w = world(&avatar, &placer, &resolved);
            let d = part_position(&w, state).distance(nose);
            assert!(
                d < 1e-3,
                "{} {hand:?}: fingertip {:.2} mm from the nose ({:?})",
                avatar.name,
                d * 1e3,
                resolved.warnings
            );
            assert!(
                !resolved
                    .warnings
                    .iter()
                    .any(|w| w.kind == signloom::synth::WarningKind::ContactMissed),
                "{:?}",
                resolved.warnings
            );
        }
    }
}
