//! One hand's run through the frames: its channels following its plan read ahead (the
//! channel course, which depends on the plan alone), then its arm solved wherever the hand
//! moves (kept out of the body by its clearance), with its cross-fades between arm
//! solutions. The hands are run one after the other, the other hand first, so the dominant
//! hand can keep apart from the other as that is shown (`apart.rs`).

use glam::Vec3;

use super::channels::{ChannelDynamics, HandChannels};
use super::clearance::HandClearance;
use super::continuity::ArmContinuity;
use super::feedforward::fed_reference;
use super::performer::PerformerHand;
use super::reference::HandRef;
use super::timeline::HandTimeline;
use crate::synth::arm::{ArmEnvironment, ArmPose};
use crate::synth::head_zone::HandAt;

/// Below this change of any channel between frames (m, radians) a hand counts as still and
/// its arm is not solved again: 1 µm, far below anything visible.
const STILL: f32 = 1e-6;

/// The channels of a hand starting at `rest` along `timeline`, one state per frame at `fps`
/// (`frames` of them): each frame steps the controllers toward the plan read ahead by their
/// lag.
pub fn channel_course(
    rest: &HandRef,
    timeline: &HandTimeline,
    dynamics: &ChannelDynamics,
    fps: f32,
    frames: usize,
) -> Vec<HandRef> {
    let mut channels = HandChannels::at(rest);
    let lead = dynamics.lead + 0.5 / fps;
    (0..frames)
        .map(|frame| {
            let reference = fed_reference(timeline, frame as f32 / fps, lead, dynamics.omega);
            if frame > 0 {
                channels.step(&reference, dynamics);
            }
            channels.current(&reference)
        })
        .collect()
}

/// What one hand's run needs of the performance.
pub struct RunContext<'a> {
    pub hand: &'a PerformerHand,
    pub environment: &'a ArmEnvironment,
    pub clearance: &'a HandClearance,
    /// The hand's target moments in time order: cross-fades end before them.
    pub targets: &'a [f32],
    pub fps: f32,
}

/// One hand between frames.
pub struct HandRun<'a> {
    context: RunContext<'a>,
    continuity: ArmContinuity,
    /// The arm shown at the last frame and the reference it was solved for.
    last: Option<(ArmPose, HandRef)>,
    /// The move away from the other hand the last arm was solved with.
    last_apart: Vec3,
    /// How far the wrist moved into the last frame (m): a hand passing a target quickly can
    /// only be sampled within half of that of it.
    travel: f32,
}

impl<'a> HandRun<'a> {
    /// A hand at rest before the first frame.
    pub fn new(context: RunContext<'a>) -> HandRun<'a> {
        HandRun {
            context,
            continuity: ArmContinuity::default(),
            last: None,
            last_apart: Vec3::ZERO,
            travel: 0.0,
        }
    }

    /// The arm shown at the last frame and the reference it was solved for.
    pub fn shown(&self) -> Option<&(ArmPose, HandRef)> {
        self.last.as_ref()
    }

    /// How far the wrist moved into the last frame (m).
    pub fn travel(&self) -> f32 {
        self.travel
    }

    /// Solve the arm at `frame` for the channels' state `now`, its planned hand moved by
    /// `apart` and kept out of the other hand held at `other`. Returns whether the arm was
    /// solved again; a hand at rest or holding still keeps the last frame's arm.
    pub fn step(
        &mut self,
        frame: usize,
        now: &HandRef,
        other: Option<&HandAt>,
        apart: Vec3,
    ) -> bool {
        let cx = &self.context;
        let t = frame as f32 / cx.fps;
        if let Some((_, before)) = &self.last
            && unchanged(before, now)
            && !self.continuity.fading()
            && apart == self.last_apart
        {
            self.travel = 0.0;
            return false;
        }
        let hand = cx.hand;
        let solve = |request: &_| hand.place_cold(cx.environment, request);
        let mut planned = hand.chain.request(now);
        planned.target += apart;
        let (request, fresh) = cx
            .clearance
            .place(t, planned, now.wrist + apart, other, solve);
        let next = cx.targets.partition_point(|&m| m <= t);
        let until_target = cx.targets.get(next).map_or(f32::INFINITY, |m| m - t);
        let arm = self.continuity.solve(
            &hand.rig,
            cx.environment,
            &request,
            fresh,
            1.0 / cx.fps,
            until_target,
            |arm| cx.clearance.push_arm(t, arm, other),
        );
        self.travel = self
            .last
            .as_ref()
            .map_or(0.0, |(before, _)| before.wrist.distance(arm.wrist));
        self.last = Some((arm, *now));
        self.last_apart = apart;
        true
    }
}

/// Whether a hand's state is the same as last frame's.
fn unchanged(before: &HandRef, now: &HandRef) -> bool {
    before.part.pins_same(&now.part)
        && (before.swivel_offset - now.swivel_offset).abs() < STILL
        && before.wrist.distance(now.wrist) < STILL
        && (before.rotation.abs_diff_eq(now.rotation, STILL)
            || before.rotation.abs_diff_eq(-now.rotation, STILL))
        && before
            .shape
            .0
            .iter()
            .zip(now.shape.0)
            .all(|(a, b)| (a - b).abs() < STILL)
}
