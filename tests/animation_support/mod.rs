//! Animations built from real postures on the built-in avatars, for the export and metrics
//! tests that must not wait for the performer: an index fingertip placed on a body site by
//! the arm IK (`synth::place::posture`), and poses blended between key poses with a minimum-jerk
//! time course, as a performer would produce them.

#![allow(
    dead_code,
    reason = "each test file uses a different subset of the helpers"
)]

use glam::{Quat, Vec3};
use signloom::avatar::{Avatar, AvatarLibrary, Pose};
use signloom::phonology::Handshape as BaseForm;
use signloom::synth::handshape::{HandshapeSpec, solve_handshape};
use signloom::synth::place::hand_point::place_hand_point;
use signloom::synth::place::posture::{fingertip, write_arm};
use signloom::synth::rig::{arm_environment, arm_rig, hand_geometry};
use signloom::synth::{Animation, Side, SignTiming, TargetMark};

/// Both built-in avatars.
pub fn avatars() -> Vec<Avatar> {
    let library = AvatarLibrary::standard();
    ["default", "compact"]
        .iter()
        .map(|name| library.load(Some(name)).expect("built-in avatar").1.avatar)
        .collect()
}

/// Fingers up and turned toward the midline, per side (the hand rotation `synth_posture`
/// uses to touch the face).
pub fn fingers_up(side: Side) -> Quat {
    Quat::from_rotation_z(-side.sign() * 150f32.to_radians())
        * Quat::from_rotation_y(side.sign() * 0.3)
}

/// What [`reach`] should do.
pub struct Reach<'a> {
    /// Which hand.
    pub side: Side,
    /// The site the index fingertip goes to.
    pub site: &'a str,
    /// How far out from the site along its normal the fingertip stops (m).
    pub gap: f32,
    /// The hand's world rotation from rest.
    pub hand_rotation: Quat,
    /// When the target mark says the fingertip should be there (s).
    pub time: f32,
    /// The gap the target mark asks for (m).
    pub wanted: f32,
}

/// A posture from `base` with the index fingertip (finger2 handshape) placed as `r` says, and
/// the target mark a performer would record for it (sign 0).
pub fn reach(avatar: &Avatar, base: &Pose, r: &Reach) -> (Pose, TargetMark) {
    let Reach {
        side,
        site,
        gap,
        hand_rotation,
        time,
        wanted,
    } = *r;
    let rig = arm_rig(avatar, side).unwrap();
    let env = arm_environment(avatar);
    let geometry = hand_geometry(avatar, side).unwrap();
    let hand = solve_handshape(&HandshapeSpec::base(BaseForm::Finger2), &geometry).unwrap();
    let tip = fingertip(&hand, &geometry, side, 2);
    let site_ref = avatar.site(site).expect("site");
    let site_position = site_ref.rest_position(&avatar.skeleton);
    let normal = site_ref.normal;
    let arm = place_hand_point(&rig, &env, tip, site_position + normal * gap, hand_rotation);
    let mut pose = base.clone();
    write_arm(avatar, side, &arm, &hand, &mut pose).unwrap();
    let tip_name = format!("{}carpal_distal_phalanx_2_tip", side.prefix());
    let end_site = avatar
        .skeleton
        .end_sites()
        .iter()
        .find(|s| s.name == tip_name)
        .unwrap();
    let mark = TargetMark {
        sign: 0,
        side,
        time,
        position: site_position + normal * wanted,
        hand_joint: end_site.parent,
        hand_offset: end_site.offset,
        hand_rotation: Some(hand_rotation),
        wanted_distance: wanted,
        label: format!("{site}, {}", if wanted == 0.0 { "touch" } else { "close" }),
        with_other_hand: false,
    };
    (pose, mark)
}

/// Frames at `fps` through key poses at the given times: a minimum-jerk blend (shortest-arc
/// per joint, root position linear in the same course) between consecutive keys, holding
/// the first and last key outside their times.
pub fn through_keys(keys: &[(f32, Pose)], fps: f32) -> Animation {
    let end = keys.last().unwrap().0;
    let count = (end * fps).round() as usize + 1;
    let mut frames = Vec::with_capacity(count);
    for i in 0..count {
        let t = i as f32 / fps;
        let k = keys
            .windows(2)
            .position(|w| t <= w[1].0)
            .unwrap_or(keys.len() - 2);
        let (t0, a) = (&keys[k].0, &keys[k].1);
        let (t1, b) = (&keys[k + 1].0, &keys[k + 1].1);
        let tau = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        let s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
        let mut pose = a.clone();
        pose.blend_from(a, b, s);
        pose.root_position = a.root_position.lerp(b.root_position, s);
        frames.push(pose);
    }
    Animation::new(fps, frames)
}

/// One sign timing covering `start ..= end`.
pub fn sign(index: usize, gloss: &str, start: f32, end: f32) -> SignTiming {
    SignTiming {
        index,
        gloss: gloss.to_string(),
        start,
        end,
    }
}

/// World position of an end site (fingertip, skull tip) in a pose.
pub fn end_site_position(avatar: &Avatar, pose: &Pose, name: &str) -> Vec3 {
    let world = avatar.skeleton.forward_kinematics(pose);
    let index = avatar
        .skeleton
        .end_sites()
        .iter()
        .position(|s| s.name == name)
        .unwrap();
    world.end_sites[index]
}
