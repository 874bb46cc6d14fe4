//! Postures on the real avatars: the kernels fed from the avatar model, checked with the
//! avatar's own forward kinematics and body geometry.

mod perform_support;
use glam::{Quat, Vec3};
use perform_support::avatars;
use signloom::avatar::{Avatar, Pose};
use signloom::phonology::Handshape as BaseForm;
use signloom::synth::Side;
use signloom::synth::handshape::{HandshapeSpec, solve_handshape};
use signloom::synth::place::hand_point::place_hand_point;
use signloom::synth::place::posture::{fingertip, write_arm};
use signloom::synth::rig::{arm_environment, arm_rig, hand_geometry};

/// Pose `side`'s index finger (finger2 handshape) so its tip is on `site`, fingers pointing up
/// and palm facing the body's midline, then return the pose and the fingertip's distance from
/// the site according to the avatar's own FK.
fn touch(avatar: &Avatar, side: Side, site: &str, hand_rotation: Quat) -> (Pose, f32, bool) {
    let rig = arm_rig(avatar, side).unwrap();
    let env = arm_environment(avatar);
    let geometry = hand_geometry(avatar, side).unwrap();
    let hand = solve_handshape(&HandshapeSpec::base(BaseForm::Finger2), &geometry).unwrap();
    let tip = fingertip(&hand, &geometry, side, 2);
    let target = avatar
        .site(site)
        .expect("site")
        .rest_position(&avatar.skeleton);
    let arm = place_hand_point(&rig, &env, tip, target, hand_rotation);
    let mut pose = Pose::rest(&avatar.skeleton);
    write_arm(avatar, side, &arm, &hand, &mut pose).unwrap();
    let world = avatar.skeleton.forward_kinematics(&pose);
    let tip_name = format!("{}carpal_distal_phalanx_2_tip", side.prefix());
    let index = avatar
        .skeleton
        .end_sites()
        .iter()
        .position(|s| s.name == tip_name)
        .unwrap();
    (pose, world.end_sites[index].distance(target), arm.reached())
}

/// The index pointing back at the face from the hand's own side, palm down and out
/// (HamNoSys `hamextfingeril,hampalmdr` for the right hand, mirrored for the left): a
/// rotation the wrist reaches at the nose.
fn pointing_at_the_face(side: Side) -> Quat {
    use signloom::phonology::{Direction, HandConfig};
    use signloom::synth::orientation::{HandFrame, hand_rotation};
    let avatar = &avatars()[0];
    let geometry = hand_geometry(avatar, side).unwrap();
    let (fingers, palm) = match side {
        Side::Right => ("il", "dr"),
        Side::Left => ("ir", "dl"),
    };
    let config = HandConfig {
        ext_finger_dir: Some(Direction::parse(fingers).unwrap()),
        palm_dir: Some(Direction::parse(palm).unwrap()),
        ..HandConfig::default()
    };
    hand_rotation(&HandFrame::at_rest(&geometry, side), &config).unwrap()
}

#[test]
fn touching_the_nose_brings_the_fingertip_within_a_millimetre_on_both_avatars() {
    for avatar in avatars() {
        for side in [Side::Right, Side::Left] {
            let (_, d, reached) = touch(&avatar, side, "nose", pointing_at_the_face(side));
            assert!(reached, "{} {side:?}: nose out of reach", avatar.name);
            assert!(
                d < 1e-3,
                "{} {side:?}: fingertip {:.2} mm from the nose",
                avatar.name,
                d * 1e3
            );
        }
    }
}

#[test]
fn reaching_the_opposite_shoulder_keeps_the_elbow_outside_the_chest() {
    for avatar in avatars() {
        let chest = avatar.geometry.part("chest").unwrap();
        let abdomen = avatar.geometry.part("abdomen").unwrap();
        for side in [Side::Right, Side::Left] {
            let other = if side == Side::Right {
                "shoulders_left_at"
            } else {
                "shoulders_right_at"
            };
            let (pose, d, _) = touch(&avatar, side, other, pointing_at_the_face(side));
            assert!(
                d < 1e-3,
                "{} {side:?}: fingertip {:.2} mm off",
                avatar.name,
                d * 1e3
            );
            let world = avatar.skeleton.forward_kinematics(&pose);
            let elbow = world.positions[avatar
                .skeleton
                .joint(&format!("{}elbow", side.prefix()))
                .unwrap()
                .0];
            // The spine is at rest, so the rest shapes are where the body is.
            for part in [chest, abdomen] {
                let gap = avatar.geometry.rest_shape(part).signed_distance(elbow);
                assert!(
                    gap > 0.03,
                    "{} {side:?}: elbow {gap:.3} m from the {} surface",
                    avatar.name,
                    part.name
                );
            }
        }
    }
}

#[test]
fn both_hands_on_mirrored_sites_mirror() {
    let avatar = &avatars()[0];
    let (right, _, _) = touch(
        avatar,
        Side::Right,
        "nose_right_at",
        pointing_at_the_face(Side::Right),
    );
    let (left, _, _) = touch(
        avatar,
        Side::Left,
        "nose_left_at",
        pointing_at_the_face(Side::Left),
    );
    let wr = avatar.skeleton.forward_kinematics(&right);
    let wl = avatar.skeleton.forward_kinematics(&left);
    let at = |w: &signloom::avatar::WorldPose, name: &str| {
        w.positions[avatar.skeleton.joint(name).unwrap().0]
    };
    // Relative to each arm's own shoulder: the default avatar's H-Anim centres are themselves
    // 12 mm asymmetric (l_shoulder x = 0.2029, r_shoulder x = −0.1907).
    let re = at(&wr, "r_elbow") - at(&wr, "r_shoulder");
    let le = at(&wl, "l_elbow") - at(&wl, "l_shoulder");
    assert!(
        le.distance(Vec3::new(-re.x, re.y, re.z)) < 0.01,
        "{le} vs {re}"
    );
}

#[test]
fn a_notated_orientation_is_what_the_avatar_shows() {
    use signloom::phonology::{Direction, HandConfig};
    use signloom::synth::arm::{ArmRequest, solve_arm};
    use signloom::synth::orientation::{HandFrame, hand_rotation};
    for avatar in avatars() {
        let side = Side::Right;
        let rig = arm_rig(&avatar, side).unwrap();
        let env = arm_environment(&avatar);
        let geometry = hand_geometry(&avatar, side).unwrap();
        let frame = HandFrame::at_rest(&geometry, side);
        let hand = solve_handshape(&HandshapeSpec::base(BaseForm::Flat), &geometry).unwrap();
        // Flat hand in front of the chest: fingers out, palm down; fingers out-left, palm down;
        // fingers up, palm left.
        // The third is a known gap: the swivel does not yet consider the hand, so a
        // fingers-up hand in front of the chest is missed — and the miss must be reported.
        for (fingers, palm, reachable) in [("o", "d", true), ("ol", "d", true), ("u", "l", false)] {
            let config = HandConfig {
                ext_finger_dir: Some(Direction::parse(fingers).unwrap()),
                palm_dir: Some(Direction::parse(palm).unwrap()),
                ..HandConfig::default()
            };
            let wanted = hand_rotation(&frame, &config).unwrap();
            let wrist = rig.shoulder + Vec3::new(0.05, -0.25, 0.3);
            let arm = solve_arm(
                &rig,
                &env,
                &ArmRequest {
                    wrist,
                    hand_rotation: Some(wanted),
                    swivel: None,
                    use_clavicle: true,
                },
            );
            assert!(
                // §5 item 6: within 22.5°, half of HamNoSys's 45° step; what the wrist's
                // limits cost is reported, not hidden.
                arm.reached() && (!reachable || arm.orientation_error < 22.5f32.to_radians()),
                "{} {fingers}/{palm}: missed by {:.1}°",
                avatar.name,
                arm.orientation_error.to_degrees()
            );
            let mut pose = Pose::rest(&avatar.skeleton);
            write_arm(&avatar, side, &arm, &hand, &mut pose).unwrap();
            let world = avatar.skeleton.forward_kinematics(&pose);
            let at = |n: &str| world.positions[avatar.skeleton.joint(n).unwrap().0];
            let shown = at("r_metacarpophalangeal_3") - at("r_radiocarpal");
            let notated = Direction::parse(fingers).unwrap().unit_vector();
            assert!(
                // The avatar shows what the solver reports: the fingers are off by no more
                // than the reported miss.
                shown.angle_between(notated) <= arm.orientation_error + 0.2f32.to_radians(),
                "{} {fingers}/{palm}: fingers {shown}",
                avatar.name
            );
        }
    }
}
