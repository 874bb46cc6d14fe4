//! The performer: everything about one avatar that does not change between performances
//! (arm rigs, hand chains, rest references, body proxies), kept so the editor can
//! re-synthesize on every keystroke; and the frame loop that drives the channels, solves the
//! arms and writes the poses.

use glam::{Quat, Vec3};

use super::ambient::Ambient;
use super::apart::Apart;
use super::channels::ChannelDynamics;
use super::clearance::{HandClearance, OtherHand, Zones};
use super::detour::{KeepOut, ShoulderReach};
use super::goal::PostureSource;
use super::hand_point::HandChain;
use super::hand_run::{HandRun, RunContext, channel_course};
use super::options::{PerformOptions, SignInput};
use super::pose_writer::ArmJoints;
use super::reference::HandRef;
use super::score::{Score, ScoreContext, build_score};
use super::shape::ShapeVector;
use super::sizes::Sizes;
use crate::avatar::{Avatar, Pose, Shape};
use crate::metrics::Capsule;
use crate::metrics::body::forearm_wrist_radius;
use crate::synth::Side;
use crate::synth::animation::{Animation, SynthWarning, TargetMark, WarningKind};
use crate::synth::arm::limits::ELBOW_FLEXION;
use crate::synth::arm::{ArmEnvironment, ArmPose, ArmRig};
use crate::synth::head_zone::{HandAt, HeadZone};
use crate::synth::palm_zone::{OtherPalm, PalmZone};
use crate::synth::place::Placer;
use crate::synth::place::hand_point::{PointRequest, place_hand_point_from};
use crate::synth::rig::{RigError, arm_environment, arm_rig};

/// Elbow flexion of the rest pose (radians, 25°): arms hanging with the forearms a little
/// forward, hands relaxed in front of the thighs — the usual waiting posture of a signer
/// (my estimate; a straight arm is also the two-bone solver's singular case).
pub const REST_ELBOW_FLEXION: f32 = 25.0 * std::f32::consts::PI / 180.0;
/// A hand part farther than this from a notated touch target at its moment is reported
/// (m): the +5 mm edge of the touch band of avatars-animation.md §5 item 5.
pub const CONTACT_REPORT: f32 = 0.005;
/// A hand part farther than this from any other notated target is reported (m): the 10 mm
/// location pass mark of §5 item 4.
pub const LOCATION_REPORT: f32 = 0.01;
/// A hand rotation missed by more than this at a target moment is reported (radians):
/// 22.5°, half HamNoSys's 45° quantisation (§5 item 6).
pub const ORIENTATION_REPORT: f32 = 22.5 * std::f32::consts::PI / 180.0;

/// One hand of the avatar, as the frame loop needs it.
#[derive(Clone, Debug, PartialEq)]
pub struct PerformerHand {
    /// Which hand.
    pub side: Side,
    /// The arm.
    pub rig: ArmRig,
    /// The hand's joints.
    pub chain: HandChain,
    /// The rest reference.
    pub rest: HandRef,
    /// The arm's and hand's joints in the pose.
    pub joints: ArmJoints,
    /// The head as this hand keeps out of it (none: the body has no head solids).
    pub head: Option<HeadZone>,
    /// The torso proxy the hand keeps out of (its palm's capsule).
    pub torso: Option<PalmZone>,
    /// The other hand's palm as this hand's keeps out of it (when this hand is dominant).
    pub other_palm: OtherPalm,
}

impl PerformerHand {
    /// The hand's point solve, cold (no warm start): what the clearance measures target
    /// moments with and what each frame shows before the cross-fade.
    pub fn place_cold(&self, environment: &ArmEnvironment, request: &PointRequest) -> ArmPose {
        place_hand_point_from(&self.rig, environment, request, None)
    }
}

/// A reusable performer for one avatar: the editor keeps one and calls
/// [`Performer::perform`] on every edit.
pub struct Performer {
    avatar: Avatar,
    hands: [PerformerHand; 2],
    environment: ArmEnvironment,
    sizes: Sizes,
    /// Placers for a right- and a left-dominant signer, made when first needed (each keeps
    /// its solved handshapes).
    placers: [Option<Placer>; 2],
}

impl Performer {
    /// A performer for `avatar`; fails when the skeleton lacks a joint the arms or hands need.
    pub fn new(avatar: &Avatar) -> Result<Performer, RigError> {
        let environment = arm_environment(avatar);
        let hand = |side: Side| -> Result<PerformerHand, RigError> {
            let rig = arm_rig(avatar, side)?;
            let chain = HandChain::new(avatar, side)?;
            let p = side.prefix();
            let centre = |name: &str| -> Result<Vec3, RigError> {
                Ok(avatar
                    .skeleton
                    .get(crate::synth::rig::joint(avatar, &format!("{p}{name}"))?)
                    .rest_centre)
            };
            let (elbow, wrist) = (centre("elbow")?, centre("radiocarpal")?);
            let bend = Quat::from_rotation_x(-REST_ELBOW_FLEXION);
            let rest = HandRef {
                wrist: elbow + bend * (wrist - elbow),
                rotation: bend,
                shape: ShapeVector::relaxed(),
                part: super::goal::PinnedPart::at(chain.wrist_part()),
                swivel_offset: 0.0,
            };
            Ok(PerformerHand {
                side,
                rig,
                chain,
                rest,
                joints: ArmJoints::new(avatar, side)?,
                head: HeadZone::new(avatar, side)?,
                torso: environment
                    .torso
                    .map(|torso| PalmZone::new(avatar, side, torso))
                    .transpose()?,
                other_palm: OtherPalm::new(avatar, side)?,
            })
        };
        Ok(Performer {
            hands: [hand(Side::Left)?, hand(Side::Right)?],
            environment,
            sizes: Sizes::of(avatar),
            placers: [None, None],
            avatar: avatar.clone(),
        })
    }

    /// Perform `signs`, postures resolved by the avatar's placer.
    pub fn perform(&mut self, signs: &[SignInput], options: &PerformOptions) -> Animation {
        let slot = match options.dominant {
            Side::Right => 0,
            Side::Left => 1,
        };
        if self.placers[slot].is_none() {
            match Placer::new(&self.avatar, options.dominant) {
                Ok(placer) => self.placers[slot] = Some(placer),
                Err(error) => return unperformable(&self.avatar, signs.len(), &error, options),
            }
        }
        let mut placer = self.placers[slot].take().expect("made above");
        placer.forget_names();
        let mut source = super::placement::PlacerSource {
            placer: &mut placer,
            avatar: &self.avatar,
            previous: None,
        };
        let animation = self.perform_with(&mut source, signs, options);
        self.placers[slot] = Some(placer);
        animation
    }

    /// The avatar performed on.
    pub fn avatar(&self) -> &Avatar {
        &self.avatar
    }

    /// The hand on `side`.
    pub fn hand(&self, side: Side) -> &PerformerHand {
        match side {
            Side::Left => &self.hands[0],
            Side::Right => &self.hands[1],
        }
    }

    /// Lay out `signs` in time without animating them (the preview's timeline, tests).
    pub fn score(
        &self,
        source: &mut dyn PostureSource,
        signs: &[SignInput],
        options: &PerformOptions,
    ) -> Score {
        let context = ScoreContext {
            chains: [&self.hands[0].chain, &self.hands[1].chain],
            rest: [self.hands[0].rest, self.hands[1].rest],
            sizes: self.sizes,
            keep_out: [0, 1].map(|k| self.keep_out(k)),
            shoulders: [0, 1].map(|k| {
                let rig = &self.hands[k].rig;
                ShoulderReach::new(rig.shoulder, rig.lengths, ELBOW_FLEXION.max)
            }),
        };
        build_score(&context, source, signs, options)
    }

    /// The zone hand `k`'s wrist keeps out of: the wrist end of the forearm is what a
    /// transition or a movement brings near the torso, and its radius there is the avatar's
    /// forearm's at the wrist.
    fn keep_out(&self, k: usize) -> Option<KeepOut> {
        self.environment
            .torso
            .map(|torso| KeepOut::new(&torso, self.wrist_radius(k), self.environment.clearance))
    }

    /// Hand `k`'s forearm radius at the wrist (m).
    fn wrist_radius(&self, k: usize) -> f32 {
        let hand = &self.hands[k];
        forearm_wrist_radius(&self.avatar, hand.side).unwrap_or(hand.rig.forearm_radius)
    }

    /// The zone hand `k`'s wrist keeps out of around the neck: the avatar's neck capsule
    /// (its wider end's radius) grown as the torso's is.
    fn neck_keep_out(&self, k: usize) -> Option<KeepOut> {
        let part = self.avatar.geometry.part("neck")?;
        match self.avatar.geometry.rest_shape(part) {
            Shape::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => Some(KeepOut::new(
                &Capsule::new(a, b, radius_a.max(radius_b)),
                self.wrist_radius(k),
                self.environment.clearance,
            )),
            _ => None,
        }
    }

    /// The zone a hand's pinned part keeps out of: the torso itself (see `clearance.rs`).
    fn part_keep_out(&self) -> Option<KeepOut> {
        self.environment
            .torso
            .map(|torso| KeepOut::new(&torso, 0.0, 0.0))
    }

    /// Perform `signs` with postures resolved by `source`.
    pub fn perform_with(
        &self,
        source: &mut dyn PostureSource,
        signs: &[SignInput],
        options: &PerformOptions,
    ) -> Animation {
        let score = self.score(source, signs, options);
        self.animate(score, options)
    }

    /// Drive the channels along `score` and solve every frame.
    pub fn animate(&self, score: Score, options: &PerformOptions) -> Animation {
        let fps = options.frame_rate();
        let dynamics = ChannelDynamics::new(1.0 / fps);
        let frame_count = (score.duration() * fps).ceil().max(0.0) as usize + 1;
        let ambient = options
            .ambient
            .then(|| Ambient::new(&self.avatar, options.seed));
        let mut marks: Vec<(usize, usize)> = score
            .marks
            .iter()
            .enumerate()
            .map(|(i, m)| {
                (
                    ((m.time * fps).round().max(0.0) as usize).min(frame_count - 1),
                    i,
                )
            })
            .collect();
        marks.sort_unstable();
        let mut next_mark = 0;
        let mut warnings = Vec::new();
        let mut pose = Pose::rest(&self.avatar.skeleton);
        // Each hand's target moments in time order: cross-fades end before them.
        let target_times: [Vec<f32>; 2] = [Side::Left, Side::Right].map(|side| {
            let mut times: Vec<f32> = score
                .marks
                .iter()
                .filter(|m| m.side == side)
                .map(|m| m.time)
                .collect();
            times.sort_by(f32::total_cmp);
            times
        });
        let placement = |k: usize| {
            move |request: &PointRequest| self.hands[k].place_cold(&self.environment, request)
        };
        // The dominant hand keeps out of the other hand's palm.
        let dominant = match options.dominant {
            Side::Left => 0,
            Side::Right => 1,
        };
        let mut together: Vec<f32> = score
            .marks
            .iter()
            .filter(|m| m.with_other_hand)
            .map(|m| m.time)
            .collect();
        together.sort_by(f32::total_cmp);
        together.dedup();
        let clearance = |k: usize, other: Option<OtherHand>| {
            let hand = &self.hands[k];
            HandClearance::new(
                Zones {
                    wrist: self.keep_out(k),
                    part: self.part_keep_out(),
                    neck: self.neck_keep_out(k),
                    head: hand.head.clone(),
                    torso: hand.torso.clone(),
                },
                &hand.chain,
                score.hand(hand.side),
                &target_times[k],
                other,
                placement(k),
            )
        };
        let courses = [0, 1].map(|k| {
            let hand = &self.hands[k];
            channel_course(
                &hand.rest,
                score.hand(hand.side),
                &dynamics,
                fps,
                frame_count,
            )
        });
        let run = |k: usize, clearance| {
            HandRun::new(RunContext {
                hand: &self.hands[k],
                environment: &self.environment,
                clearance,
                targets: &target_times[k],
                fps,
            })
        };
        // The other hand first, through every frame: the dominant one keeps apart from it as
        // it is shown.
        let other_clearance = clearance(1 - dominant, None);
        let mut other_run = run(1 - dominant, &other_clearance);
        let other_frames: Vec<OtherFrame> = courses[1 - dominant]
            .iter()
            .enumerate()
            .map(|(frame, now)| {
                let solved = other_run.step(frame, now, None, Vec3::ZERO);
                OtherFrame {
                    solved,
                    shown: other_run.shown().cloned(),
                    travel: other_run.travel(),
                }
            })
            .collect();
        let other_shown: Vec<Option<HandAt>> = other_frames
            .iter()
            .map(|f| f.shown.as_ref().map(|(arm, _)| HandAt::of(arm)))
            .collect();
        let dominant_clearance = clearance(
            dominant,
            Some(OtherHand {
                palm: self.hands[dominant].other_palm.clone(),
                timeline: score.hand(self.hands[1 - dominant].side),
                together: &together,
                shown: &other_shown,
                fps,
            }),
        );
        let mut dominant_run = run(dominant, &dominant_clearance);
        let apart = Apart::plan(
            &dominant_clearance,
            &courses[dominant],
            &other_shown,
            &together,
            fps,
        );
        let mut frames = Vec::with_capacity(frame_count);
        for (frame, other) in other_frames.iter().enumerate() {
            let t = frame as f32 / fps;
            if other.solved
                && let Some((arm, now)) = &other.shown
            {
                self.hands[1 - dominant]
                    .joints
                    .write(arm, &now.shape.to_pose(), &mut pose);
            }
            let now = &courses[dominant][frame];
            if dominant_run.step(frame, now, other_shown[frame].as_ref(), apart.at(frame))
                && let Some((arm, now)) = dominant_run.shown()
            {
                self.hands[dominant]
                    .joints
                    .write(arm, &now.shape.to_pose(), &mut pose);
            }
            while next_mark < marks.len() && marks[next_mark].0 == frame {
                let mark = &score.marks[marks[next_mark].1];
                let k = if mark.side == Side::Left { 0 } else { 1 };
                let (shown, travel) = if k == dominant {
                    (dominant_run.shown(), dominant_run.travel())
                } else {
                    (other.shown.as_ref(), other.travel)
                };
                if let Some((arm, now)) = shown {
                    let part = super::goal::HandPart {
                        joint: mark.hand_joint,
                        offset: mark.hand_offset,
                    };
                    let offset = self.hands[k].chain.point(&part, &now.shape);
                    let span = score.mark_spans.get(marks[next_mark].1).copied().flatten();
                    check_mark(mark, span, arm, offset, 0.5 * travel, t, &mut warnings);
                }
                next_mark += 1;
            }
            let mut frame_pose = pose.clone();
            if let Some(ambient) = &ambient {
                ambient.apply(t, &mut frame_pose);
            }
            frames.push(frame_pose);
        }
        let mut animation = Animation::new(fps, frames);
        animation.signs = score.signs;
        let mut targets = score.marks;
        targets.sort_by(|a, b| a.time.total_cmp(&b.time));
        animation.targets = targets;
        let mut all = score.warnings;
        all.extend(warnings);
        animation.warnings = all;
        animation
    }
}

/// The other hand at one frame, as its run left it.
struct OtherFrame {
    /// Whether its arm was solved at this frame (else it is the frame before's).
    solved: bool,
    shown: Option<(ArmPose, HandRef)>,
    travel: f32,
}

/// The animation of an avatar that cannot perform: its rest pose, and why.
pub(super) fn unperformable(
    avatar: &Avatar,
    signs: usize,
    error: &RigError,
    options: &PerformOptions,
) -> Animation {
    let mut animation = Animation::new(options.frame_rate(), vec![Pose::rest(&avatar.skeleton)]);
    animation.warnings = (0..signs.max(1))
        .map(|sign| SynthWarning {
            sign,
            span: None,
            time: None,
            kind: WarningKind::Unsupported,
            message: format!("this avatar cannot sign: {error}"),
        })
        .collect();
    animation
}

/// Report a target moment the hand did not meet (`sampling`: how far from it the nearest
/// frame can be for a hand passing quickly, m).
fn check_mark(
    mark: &TargetMark,
    span: Option<crate::notation::Span>,
    arm: &ArmPose,
    offset: Vec3,
    sampling: f32,
    t: f32,
    out: &mut Vec<SynthWarning>,
) {
    let reached = arm.wrist + arm.hand_rotation * offset;
    let miss = reached.distance(mark.position);
    let tolerance = sampling
        + if mark.wanted_distance <= 0.0 {
            CONTACT_REPORT
        } else {
            LOCATION_REPORT
        };
    if miss > tolerance {
        let kind = if !arm.reached() {
            WarningKind::Unreachable
        } else if mark.wanted_distance <= 0.0 {
            WarningKind::ContactMissed
        } else {
            WarningKind::Unreachable
        };
        out.push(SynthWarning {
            sign: mark.sign,
            span,
            time: Some(t),
            kind,
            message: format!(
                "{}: the hand misses the target by {:.0} mm",
                mark.label,
                miss * 1000.0
            ),
        });
    }
    if let Some(wanted) = mark.hand_rotation {
        let angle = arm.hand_rotation.angle_between(wanted);
        if angle > ORIENTATION_REPORT {
            out.push(SynthWarning {
                sign: mark.sign,
                span,
                time: Some(t),
                kind: WarningKind::OrientationMissed,
                message: format!(
                    "{}: the hand's orientation is {:.0}° from the notated one (wrist limits)",
                    mark.label,
                    angle.to_degrees()
                ),
            });
        }
    }
}
