//! World positions of every joint, end site and significant site, frame by frame: the
//! `signloom animate --format json` document (docs/cli.md), for plotting, keypoint
//! comparisons with recorded signers and any tool that wants points rather than rotations.

use glam::Vec3;
use serde::Serialize;

use crate::avatar::{Avatar, WorldPose};
use crate::synth::Animation;

/// Positions are written rounded to 0.01 mm: two orders of magnitude below any contact
/// tolerance (§5 item 5 accepts −3…+5 mm), and it keeps a frame of ~500 points short.
const POSITION_STEP: f64 = 1e-5;
/// Times are written rounded to 0.1 ms, far below a frame at any sensible rate.
const TIME_STEP: f64 = 1e-4;

/// One sign's span on the animation's time axis.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SignSpan {
    /// Position of the sign in the input (0-based).
    pub index: usize,
    /// The sign's gloss (may be empty).
    pub gloss: String,
    /// Start (s).
    pub start: f32,
    /// End (s).
    pub end: f32,
}

/// One frame: the time and a position per name of the document's `joints` and `sites`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PositionsFrame {
    /// Frame time (s).
    pub t: f32,
    /// World positions (m) in `joints` order.
    pub joints: Vec<[f32; 3]>,
    /// World positions (m) in `sites` order.
    pub sites: Vec<[f32; 3]>,
}

/// The whole document for one animation, shaped as docs/cli.md specifies.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PositionsDocument {
    /// Frames per second.
    pub fps: f32,
    /// The avatar's name.
    pub avatar: String,
    /// The performed signs.
    pub signs: Vec<SignSpan>,
    /// Every skeleton joint (H-Anim order, parents first), then every end site (the top of
    /// the head and the ten fingertips).
    pub joints: Vec<String>,
    /// Every significant site of the avatar, named as in the avatar file.
    pub sites: Vec<String>,
    /// One entry per animation frame.
    pub frames: Vec<PositionsFrame>,
}

impl PositionsDocument {
    /// The positions of `animation` on `avatar` (the avatar it was performed on), from the
    /// avatar's own forward kinematics.
    pub fn new(animation: &Animation, avatar: &Avatar) -> PositionsDocument {
        let skeleton = &avatar.skeleton;
        let joints = skeleton
            .joint_names()
            .chain(skeleton.end_sites().iter().map(|site| site.name))
            .map(str::to_string)
            .collect();
        let sites = avatar.sites.iter().map(|site| site.name.clone()).collect();
        let mut world = WorldPose {
            orientations: Vec::new(),
            positions: Vec::new(),
            end_sites: Vec::new(),
        };
        let frames = animation
            .frames()
            .iter()
            .enumerate()
            .map(|(index, pose)| {
                skeleton.forward_kinematics_into(pose, &mut world);
                PositionsFrame {
                    t: round(animation.frame_time(index), TIME_STEP),
                    joints: world
                        .positions
                        .iter()
                        .chain(&world.end_sites)
                        .map(|&p| point(p))
                        .collect(),
                    sites: avatar
                        .sites
                        .iter()
                        .map(|site| point(site.world(&world).0))
                        .collect(),
                }
            })
            .collect();
        PositionsDocument {
            fps: animation.fps(),
            avatar: avatar.name.clone(),
            signs: animation
                .signs
                .iter()
                .map(|sign| SignSpan {
                    index: sign.index,
                    gloss: sign.gloss.clone(),
                    start: round(sign.start, TIME_STEP),
                    end: round(sign.end, TIME_STEP),
                })
                .collect(),
            joints,
            sites,
            frames,
        }
    }

    /// The document as compact JSON (one line).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a document of numbers and strings serialises")
    }
}

fn round(value: f32, step: f64) -> f32 {
    ((f64::from(value) / step).round() * step) as f32
}

fn point(p: Vec3) -> [f32; 3] {
    [
        round(p.x, POSITION_STEP),
        round(p.y, POSITION_STEP),
        round(p.z, POSITION_STEP),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{Pose, default_avatar};
    use crate::synth::SignTiming;
    use glam::Quat;

    #[test]
    fn every_frame_lists_a_position_for_every_joint_tip_and_site() {
        let avatar = default_avatar();
        let rest = Pose::rest(&avatar.skeleton);
        let mut bent = rest.clone();
        let elbow = avatar.skeleton.joint("r_elbow").unwrap();
        bent.set_rotation(elbow, Quat::from_rotation_x(-1.2));
        let mut animation = Animation::new(25.0, vec![rest, bent]);
        animation.signs.push(SignTiming {
            index: 0,
            gloss: "BENT".into(),
            start: 0.0,
            end: 0.04,
        });
        let document = PositionsDocument::new(&animation, &avatar);
        assert_eq!(document.frames.len(), 2);
        assert_eq!(
            document.joints.len(),
            avatar.skeleton.joints().len() + avatar.skeleton.end_sites().len()
        );
        assert!(
            document
                .joints
                .iter()
                .any(|j| j == "r_carpal_distal_phalanx_2_tip")
        );
        assert_eq!(document.sites.len(), avatar.sites.len());
        assert!(document.sites.iter().any(|s| s == "nose"));
        for frame in &document.frames {
            assert_eq!(frame.joints.len(), document.joints.len());
            assert_eq!(frame.sites.len(), document.sites.len());
        }
        // The bent elbow moves the right wrist and its sites, and nothing on the left.
        let at = |names: &[String], name: &str| names.iter().position(|n| n == name).unwrap();
        let wrist = at(&document.joints, "r_radiocarpal");
        let left = at(&document.joints, "l_radiocarpal");
        let [a, b] = [&document.frames[0], &document.frames[1]];
        assert!(Vec3::from(a.joints[wrist]).distance(Vec3::from(b.joints[wrist])) > 0.1);
        assert_eq!(a.joints[left], b.joints[left]);
        let json = document.to_json();
        let parsed: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(parsed["fps"], 25.0);
        assert_eq!(parsed["avatar"], "default");
        assert_eq!(parsed["signs"][0]["gloss"], "BENT");
        assert_eq!(parsed["frames"][1]["t"], 0.04);
    }
}
