//! Ambient motion: breathing, a slight sway of the torso and a drift of the head, so the
//! avatar is alive between and during signs. Each is a sum of slow sinusoids with seeded
//! phases and frequencies (avatars-animation.md §3.6: 0.1–0.5 Hz, 1–2°, breathing 12–18/min),
//! laid on top of the signing after the arms are solved. Deterministic for a seed.

use std::f32::consts::TAU;

use glam::{Quat, Vec3};

use super::random::SplitMix64;
use crate::avatar::{Avatar, JointId, Pose};

/// Breathing rate (Hz): 15 breaths a minute, the middle of the 12–18 of a person at rest.
pub const BREATHING_HZ: f32 = 0.25;
/// Chest pitch per breath (radians, 0.6°), on the thoracic joints.
pub const BREATHING_CHEST: f32 = 0.6 * std::f32::consts::PI / 180.0;
/// Clavicle elevation per breath (radians, 0.8°).
pub const BREATHING_CLAVICLE: f32 = 0.8 * std::f32::consts::PI / 180.0;
/// Torso sway amplitude (radians, 0.7°) at the lumbar joint.
pub const TORSO_SWAY: f32 = 0.7 * std::f32::consts::PI / 180.0;
/// Head drift amplitude (radians, 1.5°) at the skull base.
pub const HEAD_DRIFT: f32 = 1.5 * std::f32::consts::PI / 180.0;
/// Sway and drift frequencies are drawn from this band (Hz).
pub const SWAY_BAND: [f32; 2] = [0.1, 0.35];
/// Sinusoids per swaying axis: two incommensurate ones never repeat visibly.
const COMPONENTS: usize = 2;

/// One seeded slow wave: a sum of sinusoids.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Wave {
    frequency: [f32; COMPONENTS],
    phase: [f32; COMPONENTS],
}

impl Wave {
    fn seeded(random: &mut SplitMix64) -> Wave {
        let mut draw = || SWAY_BAND[0] + (SWAY_BAND[1] - SWAY_BAND[0]) * random.unit();
        let frequency = [draw(), draw()];
        let phase = [random.unit() * TAU, random.unit() * TAU];
        Wave { frequency, phase }
    }

    /// Value in about [−1, 1] at time `t`.
    fn at(&self, t: f32) -> f32 {
        let mut sum = 0.0;
        for k in 0..COMPONENTS {
            sum += (TAU * self.frequency[k] * t + self.phase[k]).sin();
        }
        sum / COMPONENTS as f32
    }
}

/// The ambient motion of one performance.
#[derive(Clone, Debug, PartialEq)]
pub struct Ambient {
    lumbar: Option<JointId>,
    chest: Vec<JointId>,
    clavicles: Vec<(JointId, f32)>,
    head: Option<JointId>,
    breathing_phase: f32,
    torso: [Wave; 2],
    head_waves: [Wave; 3],
}

impl Ambient {
    /// Ambient motion for `avatar`, seeded.
    pub fn new(avatar: &Avatar, seed: u64) -> Ambient {
        let mut random = SplitMix64::new(seed);
        let find = |name: &str| avatar.skeleton.joint(name);
        Ambient {
            lumbar: find("vl5"),
            chest: ["vt10", "vt6"].iter().filter_map(|n| find(n)).collect(),
            clavicles: [("l_sternoclavicular", 1.0), ("r_sternoclavicular", -1.0)]
                .iter()
                .filter_map(|(n, s)| find(n).map(|id| (id, *s)))
                .collect(),
            head: find("skullbase"),
            breathing_phase: random.unit() * TAU,
            torso: [Wave::seeded(&mut random), Wave::seeded(&mut random)],
            head_waves: [
                Wave::seeded(&mut random),
                Wave::seeded(&mut random),
                Wave::seeded(&mut random),
            ],
        }
    }

    /// Lay the ambient motion at time `t` over `pose`.
    pub fn apply(&self, t: f32, pose: &mut Pose) {
        let breath = (TAU * BREATHING_HZ * t + self.breathing_phase).sin();
        let compose = |pose: &mut Pose, joint: JointId, extra: Quat| {
            let current = pose.rotation(joint);
            pose.set_rotation(joint, extra * current);
        };
        for &joint in &self.chest {
            // Breathing in lifts the chest: a small extension (about −X, the front rises).
            compose(
                pose,
                joint,
                Quat::from_rotation_x(-BREATHING_CHEST * 0.5 * breath),
            );
        }
        for &(joint, side) in &self.clavicles {
            // Elevation: the shoulder end rises, about the forward axis (mirrored per side).
            compose(
                pose,
                joint,
                Quat::from_rotation_z(side * BREATHING_CLAVICLE * breath),
            );
        }
        if let Some(joint) = self.lumbar {
            let sway = Vec3::new(self.torso[0].at(t), 0.0, self.torso[1].at(t)) * TORSO_SWAY;
            compose(pose, joint, Quat::from_scaled_axis(sway));
        }
        if let Some(joint) = self.head {
            let drift = Vec3::new(
                self.head_waves[0].at(t),
                self.head_waves[1].at(t),
                self.head_waves[2].at(t) * 0.5,
            ) * HEAD_DRIFT;
            compose(pose, joint, Quat::from_scaled_axis(drift));
        }
    }
}
