//! Static postures from real notation: HamNoSys parsed and lowered, resolved on the built-in
//! avatars, posed, and checked with the avatar's own forward kinematics.

mod perform_support;
use glam::Vec3;
use perform_support::{avatars, spec};
use signloom::avatar::{Avatar, Pose, WorldPose};
use signloom::phonology::SignSpec;
use signloom::synth::Side;
use signloom::synth::place::{HandState, Placer, ResolvedPosture};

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

/// A `finger2` hand pointing back at the face from the dominant side, palm down and out:
/// the index fingertip is the part that meets the nose (no hand part is notated).
const TOUCH_NOSE: &str = "hamfinger2,hamextfingeril,hampalmdr,hamnose,hamtouch";

#[test]
fn touching_the_nose_puts_the_index_fingertip_on_the_nose_on_both_avatars_with_either_hand() {
    for avatar in avatars() {
        let nose = avatar.site("nose").unwrap().rest_position(&avatar.skeleton);
        for (prefix, dominant, hand) in [
            ("", Side::Right, Side::Right),
            ("hamnondominant,", Side::Right, Side::Left),
            ("", Side::Left, Side::Left),
            ("hamnondominant,", Side::Left, Side::Right),
        ] {
            let spec = spec(&format!("{prefix}{TOUCH_NOSE}"));
            let (placer, resolved) = resolve(&avatar, dominant, &spec);
            let state = &resolved.dominant;
            assert_eq!(state.side, hand);
            assert!(state.label.contains("digit2_tip"), "{}", state.label);
            let w = world(&avatar, &placer, &resolved);
            let d = part_position(&w, state).distance(nose);
            // What the performer records for the metrics names the same point.
            let mark = state.target_mark(0, 0.0);
            assert_eq!(
                (mark.hand_joint, mark.hand_offset),
                (state.hand_joint, state.hand_offset)
            );
            assert!(mark.position.distance(nose) < 1e-6 && mark.wanted_distance == 0.0);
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

/// How far a point is outside the chest and abdomen (m; negative inside).
fn torso_clearance(avatar: &Avatar, point: Vec3) -> f32 {
    ["chest", "abdomen"]
        .iter()
        .map(|name| {
            let part = avatar.geometry.part(name).expect("torso part");
            avatar.geometry.rest_shape(part).signed_distance(point)
        })
        .fold(f32::INFINITY, f32::min)
}

#[test]
fn reaching_across_the_body_keeps_the_elbow_outside_the_torso() {
    for avatar in avatars() {
        for (names, site) in [
            (
                "hamflathand,hamextfingeru,hampalmr,hamlrat,hamshoulders,hamtouch",
                "shoulders_left_at",
            ),
            (
                "hamfinger2,hamextfingerul,hampalml,hamlrat,hamcheek,hamtouch",
                "cheek_left_at",
            ),
        ] {
            let (placer, resolved) = resolve(&avatar, Side::Right, &spec(names));
            let w = world(&avatar, &placer, &resolved);
            let state = &resolved.dominant;
            let goal = avatar.site(site).unwrap().rest_position(&avatar.skeleton);
            let d = part_position(&w, state).distance(goal);
            assert!(d < 1e-3, "{} {names}: {:.1} mm off", avatar.name, d * 1e3);
            let elbow = w.positions[avatar.skeleton.joint("r_elbow").unwrap().0];
            let clearance = torso_clearance(&avatar, elbow);
            assert!(
                clearance > 0.02,
                "{} {names}: elbow {:.0} mm from the torso surface",
                avatar.name,
                clearance * 1e3
            );
        }
    }
}

/// The default avatar's hands are the H-Anim humanoid's, whose left and right knuckles are not
/// exact mirror images: the rest hand frames differ by 0.7°, and so do mirrored rotations.
const HAND_ASYMMETRY: f32 = 1.0_f32.to_radians();

#[test]
fn symmetric_postures_mirror_across_the_midplane() {
    for avatar in avatars() {
        let midplane = avatar
            .neutral_space
            .point(
                signloom::avatar::BodyLocation::Chest,
                signloom::avatar::Lateral::Centre,
                signloom::avatar::Distance::Neutral,
            )
            .unwrap()
            .position
            .x;
        for names in [
            "hamsymmlr,hamflathand,hamextfingero,hampalml,hamneutralspace",
            "hamsymmlr,hamfinger2,hamextfingerol,hampalmd,hamchest",
            "hamsymmlr,hamflathand,hamextfingeru,hampalml,hamstomach,hamarmextended",
        ] {
            let (placer, resolved) = resolve(&avatar, Side::Right, &spec(names));
            let other = resolved.nondominant.as_ref().expect("two hands");
            let w = world(&avatar, &placer, &resolved);
            let right = part_position(&w, &resolved.dominant);
            let left = part_position(&w, other);
            let mirrored = Vec3::new(2.0 * midplane - right.x, right.y, right.z);
            assert!(
                left.distance(mirrored) < 1e-3,
                "{} {names}: left {left} vs mirrored right {mirrored}",
                avatar.name
            );
            // The hands themselves mirror: the left hand's rotation is the reflection of the
            // right's (x → −x reverses the y and z components of the quaternion's axis).
            let q = resolved.dominant.rotation;
            let reflected = glam::Quat::from_xyzw(q.x, -q.y, -q.z, q.w);
            assert!(
                other.rotation.angle_between(reflected) < HAND_ASYMMETRY,
                "{} {names}: rotations do not mirror ({:.2}°)",
                avatar.name,
                other.rotation.angle_between(reflected).to_degrees()
            );
        }
    }
}

#[test]
fn close_keeps_the_hand_part_a_finger_breadth_off_the_site_and_touch_does_not() {
    for avatar in avatars() {
        let nose = avatar.site("nose").unwrap();
        let (position, normal) = (nose.rest_position(&avatar.skeleton), nose.normal);
        for (contact, wanted) in [
            ("hamclose", avatar.distances.close),
            ("hamtouch", avatar.distances.touch),
        ] {
            let names = format!("hamfinger2,hamextfingeril,hampalmdr,hamnose,{contact}");
            let (placer, resolved) = resolve(&avatar, Side::Right, &spec(&names));
            let state = &resolved.dominant;
            assert!((state.wanted_distance - wanted).abs() < 1e-6);
            let w = world(&avatar, &placer, &resolved);
            let part = part_position(&w, state);
            let off = part - position;
            assert!(
                (off.length() - wanted).abs() < 1e-3 && (off.dot(normal) - wanted).abs() < 1e-3,
                "{} {contact}: the fingertip is {:.1} mm from the nose, wanted {:.1} mm",
                avatar.name,
                off.length() * 1e3,
                wanted * 1e3
            );
        }
        assert!(avatar.distances.close > 0.01);
    }
}

/// A fingerspelled B (NGT's alphabet: a flat hand, fingers up, palm away, close at the
/// right of the shoulders) is held there itself: the upper chest's normal leans up, and the
/// heel of the hand, which leads along it, took the wrist to the site and held the hand up
/// at the face with its palm 53° off the notation.
#[test]
fn a_hand_pointing_up_at_the_shoulders_is_held_there_and_not_by_its_wrist() {
    let names =
        "hamflathand,hamthumbacrossmod,hamextfingeru,hampalmd,hamshoulders,hamlrat,hamclose";
    for avatar in avatars() {
        let (placer, resolved) = resolve(&avatar, Side::Right, &spec(names));
        let state = &resolved.dominant;
        assert!(
            !state.label.contains("wrist"),
            "{}: {}",
            avatar.name,
            state.label
        );
        let w = world(&avatar, &placer, &resolved);
        let shoulders = avatar.site("shoulders_right_at").unwrap();
        let height = shoulders.rest_position(&avatar.skeleton).y;
        let palm = avatar.site("r_palm").unwrap();
        let palm_height = w.point(palm.parent, palm.offset).y;
        assert!(
            (palm_height - height).abs() < 0.06,
            "{}: the palm's centre is {:.0} mm from the shoulders' height ({})",
            avatar.name,
            (palm_height - height) * 1e3,
            state.label
        );
        assert!(
            state.arm.orientation_error.to_degrees() < 22.5,
            "{}: the hand is turned {:.0}° from the notation",
            avatar.name,
            state.arm.orientation_error.to_degrees()
        );
    }
}

#[test]
fn a_location_on_the_other_hand_brings_the_fingertip_to_its_posed_palm() {
    for avatar in avatars() {
        for dominant in [Side::Right, Side::Left] {
            let spec = spec("hamfinger2,hamextfingerd,hampalmd,hampalm,hamtouch");
            let (placer, resolved) = resolve(&avatar, dominant, &spec);
            let base = resolved
                .nondominant
                .as_ref()
                .expect("the other hand is the base");
            assert_eq!(base.side, dominant.opposite());
            let state = &resolved.dominant;
            assert!(state.label.contains("digit2_tip"), "{}", state.label);
            let w = world(&avatar, &placer, &resolved);
            let palm = avatar
                .site(&format!("{}palm", dominant.opposite().prefix()))
                .unwrap();
            let palm_position = w.point(palm.parent, palm.offset);
            let d = part_position(&w, state).distance(palm_position);
            assert!(
                d < 1e-3,
                "{} {dominant:?}: fingertip {:.1} mm from the other palm ({:?})",
                avatar.name,
                d * 1e3,
                resolved.warnings
            );
        }
    }
}

#[test]
fn moving_the_target_step_by_step_moves_the_arm_continuously() {
    for avatar in avatars() {
        for names in [
            "hamflathand,hamextfingerol,hampalml,hamneutralspace",
            TOUCH_NOSE,
            "hamfinger2,hamextfingeru,hampalml,hamchest",
        ] {
            let (placer, resolved) = resolve(&avatar, Side::Right, &spec(names));
            let state = &resolved.dominant;
            let mut previous = state.arm;
            // 20 cm across the body in 5 mm steps, as a straight movement sampled per frame.
            for step in 1..=40 {
                let target = state.target + Vec3::new(0.005 * step as f32, 0.0, 0.0);
                let arm = placer.solve_arm_at(state, target, Some(&previous));
                let point = arm.wrist + arm.hand_rotation * state.hand_point;
                assert!(
                    point.distance(target) < 1e-3,
                    "{} {names} step {step}: {:.1} mm off",
                    avatar.name,
                    point.distance(target) * 1e3
                );
                let swivel_jump = (arm.swivel - previous.swivel).abs().to_degrees();
                let elbow_jump = arm.elbow.distance(previous.elbow);
                assert!(
                    swivel_jump < 5.0 && elbow_jump < 0.02,
                    "{} {names} step {step}: swivel jumps {swivel_jump:.1}°, elbow {:.0} mm",
                    avatar.name,
                    elbow_jump * 1e3
                );
                previous = arm;
            }
        }
    }
}

#[test]
fn a_constellation_brings_the_named_parts_of_both_hands_together_in_front_of_the_chest() {
    for avatar in avatars() {
        let names = "hamsymmlr,hamflathand,hamextfingero,hampalml,hamparbegin,hampalm,hamplus,hampalm,hamparend,hamtouch";
        let (placer, resolved) = resolve(&avatar, Side::Right, &spec(names));
        let other = resolved.nondominant.as_ref().expect("two hands");
        assert!(
            resolved.dominant.label.contains("palm"),
            "{}",
            resolved.dominant.label
        );
        assert!(other.label.contains("palm"), "{}", other.label);
        let w = world(&avatar, &placer, &resolved);
        let (right, left) = (
            part_position(&w, &resolved.dominant),
            part_position(&w, other),
        );
        assert!(
            right.distance(left) < 1e-3,
            "{}: palms {:.1} mm apart ({:?})",
            avatar.name,
            right.distance(left) * 1e3,
            resolved.warnings
        );
        let chest = avatar
            .neutral_space
            .point(
                signloom::avatar::BodyLocation::Chest,
                signloom::avatar::Lateral::Centre,
                signloom::avatar::Distance::Neutral,
            )
            .unwrap()
            .position;
        // At the chest's neutral point, or within the box a pair may be nudged over for the
        // hands' turn (docs/synthesis.md §7): 4 cm up or down and sideways, 2 cm in depth.
        let off = right - chest;
        assert!(
            off.x.abs() <= 0.04 + 1e-3 && off.y.abs() <= 0.04 + 1e-3 && off.z.abs() <= 0.02 + 1e-3,
            "{}: meeting at {right}, {off} from the chest's point",
            avatar.name
        );
    }
}

#[test]
fn a_split_location_places_each_hand_at_its_own_site() {
    for avatar in avatars() {
        let names = "hamparbegin,hamfinger2,hamextfingerul,hampalml,hamplus,hamflathand,hamextfingerur,hampalmr,hamparend,hamparbegin,hamchin,hamtouch,hamplus,hamchest,hamtouch,hamparend";
        let (placer, resolved) = resolve(&avatar, Side::Right, &spec(names));
        let other = resolved.nondominant.as_ref().expect("two hands");
        let w = world(&avatar, &placer, &resolved);
        for (state, site) in [(&resolved.dominant, "chin"), (other, "chest")] {
            assert!(state.label.starts_with(site), "{}", state.label);
            let goal = avatar.site(site).unwrap().rest_position(&avatar.skeleton);
            let d = part_position(&w, state).distance(goal);
            assert!(
                d < 1e-3,
                "{} {site}: {:.1} mm ({:?})",
                avatar.name,
                d * 1e3,
                resolved.warnings
            );
        }
    }
}

#[test]
fn hold_over_keeps_the_other_hand_and_a_target_without_location_keeps_the_place() {
    let avatar = &avatars()[0];
    let mut placer = Placer::new(avatar, Side::Right).unwrap();
    let two = spec("hamsymmlr,hamflathand,hamextfingero,hampalml,hamchest");
    let manual = two.manual.as_ref().unwrap();
    let first = placer.resolve(avatar, None, &manual.posture, &manual.flags);
    let held = spec("hamnomotion,hamfinger2,hamextfingeril,hampalmdr,hamnose,hamtouch");
    let manual = held.manual.as_ref().unwrap();
    assert!(manual.flags.holdover);
    let second = placer.resolve(avatar, Some(&first), &manual.posture, &manual.flags);
    assert_eq!(
        second.nondominant, first.nondominant,
        "the other hand is held over"
    );
    assert!(second.dominant.label.starts_with("nose"));
    // A posture that changes only the handshape keeps the hand part where it was.
    let mut reshaped = manual.posture.clone();
    reshaped.location = None;
    let third = placer.resolve(
        avatar,
        Some(&second),
        &reshaped,
        &signloom::phonology::SignFlags::default(),
    );
    assert!(third.dominant.target.distance(second.dominant.target) < 1e-6);
}

/// A target posture notates only what changes, even when that is both the handshape and the
/// location (NGT OPEN-CL{OGEN}: a new handshape at the forehead): the orientation it does not
/// notate is the one the hand has. Read as a sign's start, it took the default orientation
/// (fingers out, palm toward the midline): here 90° from the hand's.
#[test]
fn a_target_with_a_new_handshape_and_place_keeps_the_orientation() {
    for avatar in avatars() {
        let mut placer = Placer::new(&avatar, Side::Right).unwrap();
        let start = spec("hamflathand,hamextfingeru,hampalml,hamchest");
        let manual = start.manual.as_ref().unwrap();
        let first = placer.resolve(&avatar, None, &manual.posture, &manual.flags);
        let change = spec("hamfinger2,hamforehead");
        let target = &change.manual.as_ref().unwrap().posture;
        let flags = &manual.flags;
        let turn = |resolved: &ResolvedPosture| {
            resolved
                .dominant
                .rotation
                .angle_between(first.dominant.rotation)
                .to_degrees()
        };
        let kept = placer.resolve_target(&avatar, Some(&first), target, flags);
        assert!(
            turn(&kept) < 0.01,
            "{}: turned {:.1}°",
            avatar.name,
            turn(&kept)
        );
        assert!(
            kept.dominant.label.starts_with("forehead"),
            "{}",
            kept.dominant.label
        );
        // A sign's start with both is taken as written: the default orientation.
        let written = placer.resolve(&avatar, Some(&first), target, flags);
        assert!(
            turn(&written) > 30.0,
            "{}: turned only {:.1}°",
            avatar.name,
            turn(&written)
        );
    }
}

#[test]
fn a_tagged_location_is_found_again_by_its_name() {
    use signloom::phonology::{BodyArmLocation, BodySite, Contact, Location};
    let avatar = &avatars()[0];
    let mut placer = Placer::new(avatar, Side::Right).unwrap();
    let spec = spec(TOUCH_NOSE);
    let manual = spec.manual.as_ref().unwrap();
    let mut tagged = manual.posture.clone();
    tagged.location = Some(Location::BodyArm(BodyArmLocation {
        site: Some(BodySite::Chin),
        contact: Some(Contact::Touch),
        define_name: Some("1".to_string()),
        ..BodyArmLocation::default()
    }));
    let defined = placer.resolve(avatar, None, &tagged, &manual.flags);
    let mut used = manual.posture.clone();
    used.location = Some(Location::UseName("1".to_string()));
    let again = placer.resolve(avatar, None, &used, &manual.flags);
    assert!(again.dominant.target.distance(defined.dominant.target) < 1e-6);
    used.location = Some(Location::UseName("2".to_string()));
    let unknown = placer.resolve(avatar, None, &used, &manual.flags);
    assert!(
        unknown
            .warnings
            .iter()
            .any(|w| w.message.contains("never tagged")),
        "{:?}",
        unknown.warnings
    );
}

#[test]
fn up_down_and_in_out_symmetry_mirror_the_other_hand_s_directions_too() {
    use signloom::phonology::Direction;
    let avatar = &avatars()[0];
    for (names, fingers, palm) in [
        (
            "hamsymmlr,hamflathand,hamextfingerul,hampalml,hamneutralspace",
            "ur",
            "r",
        ),
        (
            "hamsymmlr,hamlargemod,hamflathand,hamextfingerul,hampalml,hamneutralspace",
            "dr",
            "r",
        ),
        (
            "hamsymmlr,hamfingerstraightmod,hamflathand,hamextfingerol,hampalmd,hamneutralspace",
            "ir",
            "d",
        ),
    ] {
        let spec = spec(names);
        let (_, resolved) = resolve(avatar, Side::Right, &spec);
        let other = resolved.nondominant.as_ref().expect("two hands");
        assert_eq!(
            other.config.ext_finger_dir,
            Direction::parse(fingers).ok(),
            "{names}"
        );
        assert_eq!(
            other.config.palm_dir,
            Direction::parse(palm).ok(),
            "{names}"
        );
    }
}

/// The editor re-performs every posture on each keystroke: a posture placed again comes
/// from the placer's kept placements, identical to the first solve, and a different posture
/// is solved anew.
#[test]
fn a_posture_placed_again_is_the_same_and_is_not_searched_again() {
    for avatar in avatars() {
        let touch = spec(TOUCH_NOSE);
        let (mut placer, first) = resolve(&avatar, Side::Right, &touch);
        let kept = placer.cached_placements();
        assert!(kept > 0, "the first solve is kept");
        let manual = touch.manual.as_ref().unwrap();
        let again = placer.resolve(&avatar, None, &manual.posture, &manual.flags);
        assert_eq!(again, first);
        assert_eq!(placer.cached_placements(), kept, "nothing new was solved");
        let chest = spec("hamflathand,hamextfingeruo,hampalmd,hamchest");
        let chest_manual = chest.manual.as_ref().unwrap();
        let other = placer.resolve(&avatar, None, &chest_manual.posture, &chest_manual.flags);
        assert_ne!(other.dominant.target, first.dominant.target);
        assert!(placer.cached_placements() > kept, "a new posture is solved");
        // A fresh placer solves the same posture to the same arm.
        let (_, fresh) = resolve(&avatar, Side::Right, &touch);
        assert_eq!(fresh, first);
    }
}
