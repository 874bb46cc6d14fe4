//! The metrics of one performed [`Animation`] on its [`Avatar`] (`avatars-animation.md` §5):
//! the notated target moments measured ([`targets`]), joint-limit excess per joint, capsule
//! penetration per body pair ([`collisions`]), wrist-path smoothness per sign and per movement
//! ([`smoothness`]), and durations — per sign and for the whole animation — plus the
//! [`warnings`] the editor lists. Thresholds live in [`tolerances`].

pub mod collisions;
pub mod smoothness;
pub mod targets;
pub mod tolerances;
pub mod warnings;

use std::ops::Range;

use glam::Vec3;

use self::collisions::BodyPair;
use self::smoothness::{Smoothness, smoothness};
use self::targets::{HandReference, TargetMetrics, measure_target};
use self::tolerances::{LIMIT_COUNT_THRESHOLD, PENETRATION_TOLERANCE, SCRIPTED_CONTACT_WINDOW};
use super::body::BodyProxies;
use super::limits::{ExcessSummary, summarize_excess};
use crate::avatar::{Avatar, JointId, Side, WorldPose};
use crate::synth::Animation;
use crate::synth::orientation::HandFrame;
use crate::synth::rig::{RigError, hand_geometry, joint};

/// The worst value of a series over a span, with when it happened.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Largest value, frames over the series' threshold, and time integral.
    pub summary: ExcessSummary,
    /// When the largest value occurs (s).
    pub time: f32,
}

/// One joint's excess beyond its limits during one sign (§5 item 8; radians).
#[derive(Clone, Debug, PartialEq)]
pub struct LimitExcess {
    /// The sign.
    pub sign: usize,
    /// The joint.
    pub joint: JointId,
    /// Its H-Anim name.
    pub joint_name: &'static str,
    /// Worst excess, frames over 1°, ∫e dt.
    pub peak: Peak,
}

/// One body pair's overlap during one sign (§5 item 9; metres), scripted contacts excluded.
#[derive(Clone, Debug, PartialEq)]
pub struct Penetration {
    /// The sign.
    pub sign: usize,
    /// The two parts.
    pub pair: BodyPair,
    /// Deepest overlap, frames over 5 mm, ∫p dt.
    pub peak: Peak,
}

/// The worst of each measure over a span (a sign or the whole animation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Worst {
    /// Largest location error of a target (m), if the span has targets.
    pub location_error: Option<f32>,
    /// Largest contact miss (m) of a touch/close target, if it has any.
    pub contact_miss: Option<f32>,
    /// Largest palm-direction error (rad), if a target fixes the hand's rotation.
    pub palm_error: Option<f32>,
    /// Largest extended-finger-direction error (rad), likewise.
    pub finger_error: Option<f32>,
    /// Largest joint-limit excess (rad).
    pub limit_excess: f32,
    /// Deepest unscripted penetration (m).
    pub penetration: f32,
}

/// One sign's metrics.
#[derive(Clone, Debug, PartialEq)]
pub struct SignMetrics {
    /// Position of the sign in the input.
    pub index: usize,
    /// Its gloss.
    pub gloss: String,
    /// Start (s).
    pub start: f32,
    /// End (s).
    pub end: f32,
    /// `end − start` (s).
    pub duration: f32,
    /// Frames with `start ≤ t ≤ end`.
    pub frames: usize,
    /// The worst of each measure during the sign (and the transition after it).
    pub worst: Worst,
    /// Each hand's wrist-path smoothness over the sign.
    pub smoothness: Vec<Smoothness>,
}

/// Everything measured on one animation.
#[derive(Clone, Debug, PartialEq)]
pub struct MetricsReport {
    /// Frame rate of the measured animation.
    pub fps: f32,
    /// Its duration (s).
    pub duration: f32,
    /// Its frame count.
    pub frames: usize,
    /// The worst of each measure over the whole animation.
    pub worst: Worst,
    /// Per sign, in order.
    pub signs: Vec<SignMetrics>,
    /// Every target moment, in the animation's order.
    pub targets: Vec<TargetMetrics>,
    /// Wrist-path smoothness between consecutive target moments of a hand within a sign.
    pub movements: Vec<Smoothness>,
    /// Every (sign, joint) with any excess, in sign then joint order.
    pub limits: Vec<LimitExcess>,
    /// Every (sign, body pair) with any unscripted overlap.
    pub penetrations: Vec<Penetration>,
}

/// Measures `animation`, performed on `avatar`. Fails only when the avatar lacks the arm and
/// hand joints every signing avatar has.
pub fn report(animation: &Animation, avatar: &Avatar) -> Result<MetricsReport, RigError> {
    let proxies = BodyProxies::new(avatar)?;
    let hands = [
        hand_reference(avatar, Side::Left)?,
        hand_reference(avatar, Side::Right)?,
    ];
    let skeleton = &avatar.skeleton;
    let frame_count = animation.frames().len();
    let dt = 1.0 / animation.fps();
    let mut world = WorldPose {
        orientations: Vec::new(),
        positions: Vec::new(),
        end_sites: Vec::new(),
    };
    let targets: Vec<TargetMetrics> = animation
        .targets
        .iter()
        .enumerate()
        .map(|(index, mark)| {
            skeleton.forward_kinematics_into(&animation.sample(mark.time), &mut world);
            let hand = &hands[side_slot(mark.side)];
            measure_target(avatar, hand, &world, index, mark)
        })
        .collect();

    let series = FrameSeries::measure(animation, avatar, &proxies, &hands, &targets);
    let (limits, penetrations) = peaks_per_sign(animation, avatar, &series);

    let span_path = |side: Side, start: f32, end: f32| {
        let first = animation.nearest_frame(start);
        let frames = first..animation.nearest_frame(end).max(first) + 1;
        smoothness(
            side,
            start,
            end,
            &series.wrists[side_slot(side)][frames],
            dt,
        )
    };
    let mut movements = Vec::new();
    for sign in &animation.signs {
        for side in Side::BOTH {
            let mut times: Vec<f32> = animation
                .targets
                .iter()
                .filter(|m| m.sign == sign.index && m.side == side)
                .map(|m| m.time)
                .collect();
            times.sort_by(f32::total_cmp);
            for pair in times.windows(2) {
                movements.push(span_path(side, pair[0], pair[1]));
            }
        }
    }

    let signs = animation
        .signs
        .iter()
        .map(|sign| SignMetrics {
            index: sign.index,
            gloss: sign.gloss.clone(),
            start: sign.start,
            end: sign.end,
            duration: sign.end - sign.start,
            frames: (0..frame_count)
                .filter(|&f| {
                    let t = animation.frame_time(f);
                    sign.start <= t && t <= sign.end
                })
                .count(),
            worst: worst(
                targets.iter().filter(|t| t.sign == sign.index),
                limits.iter().filter(|l| l.sign == sign.index),
                penetrations.iter().filter(|p| p.sign == sign.index),
            ),
            smoothness: Side::BOTH
                .iter()
                .map(|&side| span_path(side, sign.start, sign.end))
                .collect(),
        })
        .collect();

    Ok(MetricsReport {
        fps: animation.fps(),
        duration: animation.duration(),
        frames: frame_count,
        worst: worst(targets.iter(), limits.iter(), penetrations.iter()),
        signs,
        targets,
        movements,
        limits,
        penetrations,
    })
}

/// What is measured on every frame: each wrist's position, each body pair's overlap (zero
/// where a notated contact excuses it) and each limited joint's excess.
struct FrameSeries {
    wrists: [Vec<Vec3>; 2],
    /// By [`BodyPair::ALL`] index, then frame.
    depths: Vec<Vec<f32>>,
    /// The joints that have limits (all but the free root), and their excess by frame.
    limited: Vec<JointId>,
    excess: Vec<Vec<f32>>,
}

impl FrameSeries {
    fn measure(
        animation: &Animation,
        avatar: &Avatar,
        proxies: &BodyProxies,
        hands: &[HandReference; 2],
        targets: &[TargetMetrics],
    ) -> FrameSeries {
        let skeleton = &avatar.skeleton;
        let frame_count = animation.frames().len();
        let limited: Vec<JointId> = (0..skeleton.joints().len())
            .map(JointId)
            .filter(|&id| !skeleton.get(id).limits.free)
            .collect();
        let mut series = FrameSeries {
            wrists: [
                Vec::with_capacity(frame_count),
                Vec::with_capacity(frame_count),
            ],
            depths: vec![vec![0.0; frame_count]; BodyPair::ALL.len()],
            excess: vec![vec![0.0; frame_count]; limited.len()],
            limited,
        };
        let mut world = WorldPose {
            orientations: Vec::new(),
            positions: Vec::new(),
            end_sites: Vec::new(),
        };
        for (frame, pose) in animation.frames().iter().enumerate() {
            skeleton.forward_kinematics_into(pose, &mut world);
            let t = animation.frame_time(frame);
            for (k, hand) in hands.iter().enumerate() {
                series.wrists[k].push(world.positions[hand.wrist.0]);
            }
            let body = proxies.pose(&world);
            let in_contact = Side::BOTH.map(|side| (side, in_scripted_contact(targets, side, t)));
            for (k, pair) in BodyPair::ALL.iter().enumerate() {
                let excused = in_contact
                    .iter()
                    .any(|&(side, contact)| contact && pair.involves_hand(side));
                series.depths[k][frame] = if excused { 0.0 } else { pair.depth(&body) };
            }
            for (k, &id) in series.limited.iter().enumerate() {
                series.excess[k][frame] = skeleton.get(id).limits.excess(pose.rotation(id));
            }
        }
        series
    }
}

/// The joint-limit and penetration peaks of every sign's frames.
fn peaks_per_sign(
    animation: &Animation,
    avatar: &Avatar,
    series: &FrameSeries,
) -> (Vec<LimitExcess>, Vec<Penetration>) {
    let mut limits = Vec::new();
    let mut penetrations = Vec::new();
    for slot in sign_slots(animation) {
        for (k, &id) in series.limited.iter().enumerate() {
            let found = peak(
                &series.excess[k],
                slot.frames.clone(),
                animation,
                LIMIT_COUNT_THRESHOLD,
            );
            if let Some(peak) = found {
                limits.push(LimitExcess {
                    sign: slot.index,
                    joint: id,
                    joint_name: avatar.skeleton.get(id).name,
                    peak,
                });
            }
        }
        for (k, &pair) in BodyPair::ALL.iter().enumerate() {
            let found = peak(
                &series.depths[k],
                slot.frames.clone(),
                animation,
                PENETRATION_TOLERANCE,
            );
            if let Some(peak) = found {
                penetrations.push(Penetration {
                    sign: slot.index,
                    pair,
                    peak,
                });
            }
        }
    }
    (limits, penetrations)
}

fn hand_reference(avatar: &Avatar, side: Side) -> Result<HandReference, RigError> {
    let geometry = hand_geometry(avatar, side)?;
    Ok(HandReference {
        wrist: joint(avatar, &format!("{}radiocarpal", side.prefix()))?,
        rest: HandFrame::at_rest(&geometry, side),
    })
}

fn side_slot(side: Side) -> usize {
    match side {
        Side::Left => 0,
        Side::Right => 1,
    }
}

/// Whether the hand on a side is within [`SCRIPTED_CONTACT_WINDOW`] of one of its notated
/// touch/close moments at a time.
fn in_scripted_contact(targets: &[TargetMetrics], side: Side, t: f32) -> bool {
    targets.iter().any(|target| {
        target.side == side
            && target.contact.is_some()
            && (target.time - t).abs() <= SCRIPTED_CONTACT_WINDOW
    })
}

/// The frames a sign answers for: from its start (the first sign also from frame 0) to the
/// next sign's start, so a transition counts for the sign it leaves.
struct SignSlot {
    index: usize,
    frames: Range<usize>,
}

fn sign_slots(animation: &Animation) -> Vec<SignSlot> {
    let count = animation.frames().len();
    if animation.signs.is_empty() {
        return vec![SignSlot {
            index: 0,
            frames: 0..count,
        }];
    }
    let first_frame = |start: f32| (0..count).find(|&f| animation.frame_time(f) >= start);
    animation
        .signs
        .iter()
        .enumerate()
        .map(|(k, sign)| {
            let begin = if k == 0 {
                0
            } else {
                first_frame(sign.start).unwrap_or(count)
            };
            let end = animation
                .signs
                .get(k + 1)
                .and_then(|next| first_frame(next.start))
                .unwrap_or(count);
            SignSlot {
                index: sign.index,
                frames: begin..end.max(begin),
            }
        })
        .collect()
}

/// The peak of `series` over `frames`, or `None` when it is zero throughout.
fn peak(
    series: &[f32],
    frames: Range<usize>,
    animation: &Animation,
    threshold: f32,
) -> Option<Peak> {
    let offset = frames.start;
    let values = &series[frames];
    let summary = summarize_excess(values, 1.0 / animation.fps(), threshold);
    if summary.max <= 0.0 {
        return None;
    }
    let worst = values.iter().position(|&v| v == summary.max).unwrap_or(0);
    Some(Peak {
        summary,
        time: animation.frame_time(offset + worst),
    })
}

fn worst<'a>(
    targets: impl Iterator<Item = &'a TargetMetrics>,
    limits: impl Iterator<Item = &'a LimitExcess>,
    penetrations: impl Iterator<Item = &'a Penetration>,
) -> Worst {
    let max = |a: Option<f32>, b: Option<f32>| match (a, b) {
        (Some(x), Some(y)) => Some(x.max(y)),
        (x, None) => x,
        (None, y) => y,
    };
    let mut out = Worst::default();
    for t in targets {
        out.location_error = max(out.location_error, Some(t.location_error));
        out.contact_miss = max(out.contact_miss, t.contact.as_ref().map(|c| c.miss));
        out.palm_error = max(out.palm_error, t.palm_error);
        out.finger_error = max(out.finger_error, t.finger_error);
    }
    out.limit_excess = limits.map(|l| l.peak.summary.max).fold(0.0, f32::max);
    out.penetration = penetrations.map(|p| p.peak.summary.max).fold(0.0, f32::max);
    out
}
