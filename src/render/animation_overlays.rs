//! Overlays drawn from an animation: the paths the hands travel (index fingertip and wrist,
//! by forward kinematics over every frame), the target each hand is heading for, and a
//! highlighted site. The editor's preview draws them over the avatar; they are plain
//! [`OverlayLayer`]s, like the sites and the neutral-space grid of [`super::avatar_scene`].

use crate::avatar::{Avatar, JointId, Side, WorldPose};
use crate::render::colour::Colour;
use crate::render::scene::OverlayLayer;
use crate::synth::{Animation, TargetMark};
use glam::Vec3;
use std::ops::RangeInclusive;

/// The dominant (right) hand's colour for paths and targets: orange, apart from the skin,
/// the clothing, the yellow sites and the cyan neutral space.
pub const RIGHT_HAND_COLOUR: Colour = Colour::from_srgb8(0xff, 0x8c, 0x1a);
/// The non-dominant (left) hand's colour: green.
pub const LEFT_HAND_COLOUR: Colour = Colour::from_srgb8(0x4c, 0xd0, 0x7d);
/// Highlighted site (the one selected in the sites panel): magenta, seen on every colour of
/// the scene.
pub const HIGHLIGHT_COLOUR: Colour = Colour::from_srgb8(0xff, 0x3d, 0xd0);
/// Width of a fingertip path on screen (px).
pub const FINGERTIP_PATH_WIDTH_PX: f32 = 2.5;
/// Width of a wrist path (px): thinner, the secondary trace.
pub const WRIST_PATH_WIDTH_PX: f32 = 1.5;
/// Opacity of the wrist path: fainter than the fingertip's.
pub const WRIST_PATH_OPACITY: f32 = 0.55;
/// Diameter of a target marker (px): larger than a site dot so it reads as the goal.
pub const TARGET_DIAMETER_PX: f32 = 12.0;
/// Width of the line from a hand to its target (px).
pub const TARGET_LINE_WIDTH_PX: f32 = 1.5;
/// Opacity of that line: a hint, not a path.
pub const TARGET_LINE_OPACITY: f32 = 0.7;
/// Diameter of the highlighted site (px): twice a site dot and more.
pub const HIGHLIGHT_DIAMETER_PX: f32 = 13.0;
/// A hand whose fingertip stays within this distance (m) of where it started is not
/// moving in the sign; its "path" would be a blob on the body, so none is drawn.
pub const STILL_HAND_TRAVEL: f32 = 0.01;

/// The colour of a hand's marks.
pub fn hand_colour(side: Side) -> Colour {
    match side {
        Side::Right => RIGHT_HAND_COLOUR,
        Side::Left => LEFT_HAND_COLOUR,
    }
}

/// Where each hand's index fingertip and wrist are in every frame of an animation: computed
/// once per animation, drawn for any span of frames.
#[derive(Clone, Debug, Default)]
pub struct HandTrajectories {
    /// Per side (right, left): fingertip and wrist position per frame.
    hands: Vec<(Side, Vec<Vec3>, Vec<Vec3>)>,
}

impl HandTrajectories {
    /// Runs forward kinematics over every frame of `animation` on `avatar`. A hand the
    /// skeleton lacks (no wrist or index tip) has no trajectory.
    pub fn of(avatar: &Avatar, animation: &Animation) -> HandTrajectories {
        let skeleton = &avatar.skeleton;
        let points: Vec<(Side, JointId, usize)> = [Side::Right, Side::Left]
            .into_iter()
            .filter_map(|side| {
                let wrist = skeleton.joint(&format!("{}radiocarpal", side.prefix()))?;
                let tip_name = format!("{}carpal_distal_phalanx_2_tip", side.prefix());
                let tip = skeleton
                    .end_sites()
                    .iter()
                    .position(|s| s.name == tip_name)?;
                Some((side, wrist, tip))
            })
            .collect();
        let mut hands: Vec<(Side, Vec<Vec3>, Vec<Vec3>)> = points
            .iter()
            .map(|(side, _, _)| (*side, Vec::new(), Vec::new()))
            .collect();
        let mut world: Option<WorldPose> = None;
        for pose in animation.frames() {
            let world = match world.as_mut() {
                Some(world) => {
                    skeleton.forward_kinematics_into(pose, world);
                    world
                }
                None => world.insert(skeleton.forward_kinematics(pose)),
            };
            for ((_, wrist, tip), (_, tips, wrists)) in points.iter().zip(&mut hands) {
                tips.push(world.end_sites[*tip]);
                wrists.push(world.positions[wrist.0]);
            }
        }
        HandTrajectories { hands }
    }

    /// The paths over frames `frames` (clamped to the animation) as lines on top of the
    /// body: the fingertip bold, the wrist faint, in each hand's colour; a hand that stays
    /// still over those frames has none.
    pub fn layer(&self, frames: RangeInclusive<usize>) -> OverlayLayer {
        let mut layer = OverlayLayer::new(false);
        for (side, tips, wrists) in &self.hands {
            let Some(last) = tips.len().checked_sub(1) else {
                continue;
            };
            let range = (*frames.start()).min(last)..=(*frames.end()).min(last);
            let tips = &tips[range.clone()];
            let start = tips[0];
            if tips.iter().all(|p| p.distance(start) < STILL_HAND_TRAVEL) {
                continue;
            }
            let colour = hand_colour(*side);
            layer.polyline(tips, colour, FINGERTIP_PATH_WIDTH_PX);
            for pair in wrists[range].windows(2) {
                layer.lines.push(crate::render::OverlayLine {
                    from: pair[0],
                    to: pair[1],
                    colour,
                    opacity: WRIST_PATH_OPACITY,
                    width_px: WRIST_PATH_WIDTH_PX,
                });
            }
        }
        layer
    }
}

/// The target each hand is heading for at time `t`: its first target mark at or after `t`,
/// or its last one once all are past, among the marks of the sign being performed at `t`
/// (all marks when the animation has no sign timings). A hand with no mark in that sign
/// (resting, held over) and every hand once the last sign is over (relaxing to rest) show
/// none: a mark left from another sign was drawn at a place the hand was not going to.
pub fn current_targets(animation: &Animation, t: f32) -> Vec<&TargetMark> {
    let sign = match animation.sign_at(t).or_else(|| animation.signs.first()) {
        Some(sign) if t > sign.end => return Vec::new(),
        Some(sign) => Some(sign.index),
        None => None,
    };
    [Side::Right, Side::Left]
        .into_iter()
        .filter_map(|side| {
            let mut marks = animation
                .targets
                .iter()
                .filter(|m| m.side == side && sign.is_none_or(|s| m.sign == s));
            let next = marks.clone().find(|m| m.time >= t);
            next.or_else(|| marks.next_back())
        })
        .collect()
}

/// Marks for the current targets at `t`: a dot at each target and a line to it from the
/// notated hand part where the pose `world` has it; on top of the body.
pub fn target_layer(animation: &Animation, world: &WorldPose, t: f32) -> OverlayLayer {
    let mut layer = OverlayLayer::new(false);
    for mark in current_targets(animation, t) {
        let colour = hand_colour(mark.side);
        let hand = world.point(mark.hand_joint, mark.hand_offset);
        layer.lines.push(crate::render::OverlayLine {
            from: hand,
            to: mark.position,
            colour,
            opacity: TARGET_LINE_OPACITY,
            width_px: TARGET_LINE_WIDTH_PX,
        });
        layer.point(mark.position, colour, TARGET_DIAMETER_PX);
    }
    layer
}

/// The site `name` as a large dot on top of the body, or `None` if the avatar lacks it.
pub fn highlight_layer(avatar: &Avatar, world: &WorldPose, name: &str) -> Option<OverlayLayer> {
    let site = avatar.site(name)?;
    let mut layer = OverlayLayer::new(false);
    layer.point(site.world(world).0, HIGHLIGHT_COLOUR, HIGHLIGHT_DIAMETER_PX);
    Some(layer)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{Pose, default_avatar};
    use glam::Quat;

    /// The right elbow bending over ten frames; the left arm still.
    fn bending_elbow(avatar: &Avatar) -> Animation {
        let elbow = avatar.skeleton.joint("r_elbow").unwrap();
        let frames = (0..10)
            .map(|i| {
                let mut pose = Pose::rest(&avatar.skeleton);
                pose.set_rotation(elbow, Quat::from_rotation_x(-0.15 * i as f32));
                pose
            })
            .collect();
        Animation::new(10.0, frames)
    }

    #[test]
    fn only_the_moving_hand_has_a_path_and_it_follows_the_frames() {
        let avatar = default_avatar();
        let animation = bending_elbow(&avatar);
        let trajectories = HandTrajectories::of(&avatar, &animation);
        let layer = trajectories.layer(0..=9);
        assert!(!layer.depth_test);
        let fingertip: Vec<_> = layer
            .lines
            .iter()
            .filter(|l| l.width_px == FINGERTIP_PATH_WIDTH_PX)
            .collect();
        assert_eq!(
            fingertip.len(),
            9,
            "one segment between each pair of frames"
        );
        assert!(fingertip.iter().all(|l| l.colour == RIGHT_HAND_COLOUR));
        // The bending elbow raises the fingertip forwards.
        assert!(fingertip[8].to.z > fingertip[0].from.z + 0.05);
        // A span in which nothing moves draws nothing; a span past the end is clamped.
        assert!(trajectories.layer(0..=0).lines.is_empty());
        assert_eq!(trajectories.layer(5..=50).lines.len(), 2 * 4);
    }

    #[test]
    fn each_hand_heads_for_its_next_target_then_keeps_the_last() {
        let avatar = default_avatar();
        let mut animation = bending_elbow(&avatar);
        let wrist = avatar.skeleton.joint("r_radiocarpal").unwrap();
        for (time, x) in [(0.2, 0.1), (0.6, 0.2)] {
            animation.targets.push(TargetMark {
                sign: 0,
                side: Side::Right,
                time,
                position: Vec3::new(x, 1.2, 0.3),
                hand_joint: wrist,
                hand_offset: Vec3::ZERO,
                hand_rotation: None,
                wanted_distance: 0.0,
                label: "neutral space".into(),
                with_other_hand: false,
            });
        }
        assert_eq!(current_targets(&animation, 0.0)[0].time, 0.2);
        assert_eq!(current_targets(&animation, 0.3)[0].time, 0.6);
        assert_eq!(current_targets(&animation, 0.9)[0].time, 0.6);
        let world = avatar.skeleton.forward_kinematics(&animation.sample(0.3));
        let layer = target_layer(&animation, &world, 0.3);
        assert_eq!(layer.points.len(), 1);
        assert_eq!(layer.points[0].position, Vec3::new(0.2, 1.2, 0.3));
        assert_eq!(layer.lines[0].from, world.positions[wrist.0]);
    }

    #[test]
    fn a_highlighted_site_is_drawn_only_if_the_avatar_has_it() {
        let avatar = default_avatar();
        let world = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        let layer = highlight_layer(&avatar, &world, "nose").expect("the nose is a site");
        assert_eq!(layer.points[0].colour, HIGHLIGHT_COLOUR);
        assert!(highlight_layer(&avatar, &world, "no_such_site").is_none());
    }
}
