//! Which overlays the preview draws, and the scene of one frame: the posed avatar with the
//! switched-on overlays (sites, the hands' current targets, the hand paths of the sign at the
//! playhead, the neutral-space grid, the site highlighted in the sites panel).

use crate::avatar::{Avatar, WorldPose};
use crate::render::CameraPreset;
use crate::render::Scene;
use crate::render::animation_overlays::{HandTrajectories, highlight_layer, target_layer};
use crate::render::avatar_scene::{body_scene_for, neutral_space_layer, site_layer};
use crate::synth::Animation;

/// The overlay switches, each shown as a checkbox above the preview.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Overlays {
    /// Every significant site as a dot (names on hover).
    pub sites: bool,
    /// The target each hand is heading for, with a line from the hand to it.
    pub targets: bool,
    /// The index fingertip and wrist paths of the sign at the playhead (from its initial
    /// posture on).
    pub paths: bool,
    /// The 60-point neutral-space grid.
    pub neutral_space: bool,
    /// The site selected in the sites panel, drawn large.
    pub highlight: bool,
}

impl Default for Overlays {
    /// What a transcriber wants while writing a sign: where the hands go and what they aim
    /// at, and the highlighted site; the several hundred sites and the grid only on demand.
    fn default() -> Self {
        Overlays {
            sites: false,
            targets: true,
            paths: true,
            neutral_space: false,
            highlight: true,
        }
    }
}

impl Overlays {
    /// Each switch with its label, for the checkboxes.
    pub fn switches(&mut self) -> [(&'static str, &mut bool); 5] {
        [
            ("Sites", &mut self.sites),
            ("Targets", &mut self.targets),
            ("Hand paths", &mut self.paths),
            ("Neutral space", &mut self.neutral_space),
            ("Highlighted site", &mut self.highlight),
        ]
    }
}

/// Everything one frame of the preview shows.
pub struct FrameContent<'a> {
    /// The avatar.
    pub avatar: &'a Avatar,
    /// Its pose at the playhead, after forward kinematics.
    pub world: &'a WorldPose,
    /// The animation played.
    pub animation: &'a Animation,
    /// Its hand trajectories (computed once per animation).
    pub trajectories: &'a HandTrajectories,
    /// The playhead (s).
    pub time: f32,
    /// The overlay switches.
    pub overlays: Overlays,
    /// The site selected in the sites panel, if any.
    pub highlighted_site: Option<&'a str>,
    /// The camera preset chosen (the signer's own view leaves the head out).
    pub preset: CameraPreset,
}

impl FrameContent<'_> {
    /// The scene to render: the body, then the overlays switched on.
    pub fn scene(&self) -> Scene {
        let (avatar, world) = (self.avatar, self.world);
        let mut scene = body_scene_for(avatar, world, self.preset);
        if self.overlays.sites {
            scene.overlays.push(site_layer(avatar, world));
        }
        if self.overlays.neutral_space {
            scene.overlays.push(neutral_space_layer(avatar));
        }
        if self.overlays.paths {
            let frames = sign_frames(self.animation, self.time);
            scene.overlays.push(self.trajectories.layer(frames));
        }
        if self.overlays.targets {
            scene
                .overlays
                .push(target_layer(self.animation, world, self.time));
        }
        if self.overlays.highlight
            && let Some(layer) = self
                .highlighted_site
                .and_then(|name| highlight_layer(avatar, world, name))
        {
            scene.overlays.push(layer);
        }
        scene
    }
}

/// The frames of the sign being performed at `t`, from its first target (the hands at its
/// initial posture: the way there from rest or from the previous sign is not the sign's
/// movement) to its end; every frame when the animation has no sign timings.
pub fn sign_frames(animation: &Animation, t: f32) -> std::ops::RangeInclusive<usize> {
    let last = animation.frames().len() - 1;
    match animation.sign_at(t).or(animation.signs.first()) {
        Some(sign) => {
            let start = animation
                .targets
                .iter()
                .filter(|mark| mark.sign == sign.index)
                .map(|mark| mark.time)
                .reduce(f32::min)
                .unwrap_or(sign.start)
                .clamp(sign.start, sign.end);
            animation.nearest_frame(start)..=animation.nearest_frame(sign.end)
        }
        None => 0..=last,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{Pose, default_avatar};
    use crate::synth::SignTiming;

    #[test]
    fn each_switch_adds_its_layer_and_the_body_is_always_there() {
        let avatar = default_avatar();
        let animation = Animation::new(30.0, vec![Pose::rest(&avatar.skeleton); 3]);
        let world = avatar.skeleton.forward_kinematics(&animation.sample(0.0));
        let trajectories = HandTrajectories::of(&avatar, &animation);
        let mut content = FrameContent {
            avatar: &avatar,
            world: &world,
            animation: &animation,
            trajectories: &trajectories,
            time: 0.0,
            overlays: Overlays {
                sites: false,
                targets: false,
                paths: false,
                neutral_space: false,
                highlight: false,
            },
            highlighted_site: Some("nose"),
            preset: CameraPreset::Front,
        };
        let bare = content.scene();
        assert!(bare.overlays.is_empty());
        assert!(bare.shapes.len() >= avatar.geometry.parts().len());
        content.overlays.sites = true;
        content.overlays.neutral_space = true;
        content.overlays.highlight = true;
        let scene = content.scene();
        assert_eq!(scene.overlays.len(), 3);
        assert_eq!(scene.overlays[0].points.len(), avatar.sites.len());
        scene.validate().expect("drawable");
    }

    #[test]
    fn the_paths_cover_the_sign_at_the_playhead() {
        let avatar = default_avatar();
        let mut animation = Animation::new(10.0, vec![Pose::rest(&avatar.skeleton); 21]);
        for (index, (start, end)) in [(0.0, 0.8), (1.0, 1.8)].into_iter().enumerate() {
            animation.signs.push(SignTiming {
                index,
                gloss: String::new(),
                start,
                end,
            });
        }
        assert_eq!(sign_frames(&animation, 0.5), 0..=8);
        assert_eq!(sign_frames(&animation, 1.2), 10..=18);
        // With a target, the path starts there: the approach from rest is not drawn.
        let wrist = avatar.skeleton.joint("r_radiocarpal").unwrap();
        animation.targets.push(crate::synth::TargetMark {
            sign: 1,
            side: crate::avatar::Side::Right,
            time: 1.3,
            position: glam::Vec3::ZERO,
            hand_joint: wrist,
            hand_offset: glam::Vec3::ZERO,
            hand_rotation: None,
            wanted_distance: 0.0,
            label: String::new(),
            with_other_hand: false,
        });
        assert_eq!(sign_frames(&animation, 1.2), 13..=18);
        assert_eq!(sign_frames(&animation, 0.5), 0..=8);
        animation.signs.clear();
        assert_eq!(sign_frames(&animation, 1.2), 0..=20);
    }
}
