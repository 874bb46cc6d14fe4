//! The wrist kept out of the torso along movements, frame by frame. The placer moves places
//! out of the torso (docs/synthesis.md §7) and transitions bow around it (`detour.rs`), but a
//! movement is a path from its place: NGT WASMACHINE's circle in front of the chest took the
//! right forearm 102 mm into the torso, and STUDENT moves the flat hand "in", toward the body,
//! a big step from a place close to the chest (its wrist now stops; its elbow still swings
//! through the chest, docs/synthesis.md §11). A signer's hand stops at the body. So each
//! frame the wrist is moved out of the keep-out zone (the IK's torso grown by the forearm's
//! radius at the wrist and the clearance) as far as it is deeper than the hand's target
//! moments allow, along the zone's normal at the place of the target the hand comes from (the
//! first target before it): a hand moving into the chest stays in front of it instead of
//! sliding round its side. A target whose wrist is inside (a
//! fingertip touching the chin with the fingers up) keeps that depth at its moment, and the
//! allowance runs linearly between consecutive targets, so a touch and a brushing along the
//! body are performed as placed.
//!
//! That keeps the *planned* wrist out. Where the wrist cannot turn the hand as planned, the
//! arm solve keeps the notated hand part on its path and turns the hand about it, so the
//! solved wrist is elsewhere, and a part the plan takes into the body drags the forearm after
//! it. So [`HandClearance`] also keeps the part out of the torso itself, and moves the whole
//! hand out by what the solved wrist still intrudes, solving once more.
//!
//! The torso proxy ends at the chest, and a movement from a place at the shoulder or beside
//! the head can run through the neck: NGT ALWEER's two fingers go left from the right
//! shoulder top at its depth, HERFST's hands down and across from beside the head, and the
//! fingers went 70–84 mm into the chin. So the wrist also keeps out of the avatar's neck
//! capsule, grown alike, with the same target allowances, pushed round it along its normal
//! at the wrist. And the hand itself keeps out of the head's solids (`synth::head_zone`), with
//! the same allowances, pushed along the head's normal at the hand, and its palm out of the
//! torso proxy (`synth::palm_zone`): the wrist and the part were kept out, the fist between
//! them was not. The dominant hand's palm also keeps out of the other hand's palm as that is
//! shown in the same frame, with allowances only at the moments the notation puts the hands
//! together; its way round the other hand is planned ahead by `apart.rs`, and the frame's
//! push takes out what the plan leaves.

use std::cell::OnceCell;

use glam::Vec3;

use super::detour::KeepOut;
use super::hand_point::HandChain;
use super::reference::HandRef;
use super::timeline::HandTimeline;
use crate::synth::arm::ArmPose;
use crate::synth::head_zone::{HandAt, HeadZone};
use crate::synth::palm_zone::{OtherPalm, PalmZone};
use crate::synth::place::hand_point::PointRequest;

/// After a hand's last target moment its depth is allowed this long (s), as the hand holds
/// there, and then fades out over [`FADE`]: a hold is part of the target.
const HOLD: f32 = 0.3;
/// Before a hand's first target moment and after the hold of its last, the allowance fades
/// in or out over this time (s).
const FADE: f32 = 0.3;

/// A target moment as the clearance sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Moment {
    time: f32,
    /// How deep the kept point or hand is in the zone there (m).
    depth: f32,
    /// The zone's outward normal at the hand part's place; `None` for a clearance that
    /// pushes along the normal at the kept thing itself.
    out: Option<Vec3>,
}

/// A zone as a clearance keeps something out of it.
pub trait Zone {
    /// What it keeps out: a point, a hand.
    type Kept;
    /// What of `hand` it keeps out (its wrist, or the hand itself).
    fn kept(hand: &HandAt) -> Self::Kept;
    /// How deep `kept` is in the zone (m; 0 when clear).
    fn depth(&self, kept: &Self::Kept) -> f32;
    /// Whether every hand whose notated part is at `part`, `reach` (m) from its wrist, is
    /// clear of the zone: its depth at a target moment is then the planned one, without a
    /// solve.
    fn out_of_reach(&self, part: Vec3, reach: f32) -> bool;
    /// The zone's outward normal at `kept`.
    fn outward(&self, kept: &Self::Kept) -> Vec3;
    /// The move along `out` (a unit vector) that brings `kept` no deeper than `allowed`
    /// (m); zero when it is not deeper.
    fn push_out(&self, kept: &Self::Kept, out: Vec3, allowed: f32) -> Vec3;
    /// The move along the zone's normal at `kept` itself that brings it no deeper than
    /// `allowed` (m).
    fn push_radial(&self, kept: &Self::Kept, allowed: f32) -> Vec3 {
        self.push_out(kept, self.outward(kept), allowed)
    }
}

impl Zone for KeepOut {
    type Kept = Vec3;
    fn kept(hand: &HandAt) -> Vec3 {
        hand.wrist
    }
    fn depth(&self, point: &Vec3) -> f32 {
        KeepOut::depth(self, *point)
    }
    // Any wrist lies the hand point's distance from the part.
    fn out_of_reach(&self, part: Vec3, reach: f32) -> bool {
        self.gap(part) > reach
    }
    fn outward(&self, point: &Vec3) -> Vec3 {
        KeepOut::outward(self, *point)
    }
    fn push_out(&self, point: &Vec3, out: Vec3, allowed: f32) -> Vec3 {
        KeepOut::push_out(self, *point, out, allowed)
    }
}

impl Zone for HeadZone {
    type Kept = HandAt;
    fn kept(hand: &HandAt) -> HandAt {
        *hand
    }
    fn depth(&self, hand: &HandAt) -> f32 {
        HeadZone::depth(self, hand)
    }
    fn out_of_reach(&self, part: Vec3, reach: f32) -> bool {
        HeadZone::out_of_reach(self, part, reach)
    }
    fn outward(&self, hand: &HandAt) -> Vec3 {
        HeadZone::outward(self, hand)
    }
    fn push_out(&self, hand: &HandAt, out: Vec3, allowed: f32) -> Vec3 {
        HeadZone::push_out(self, hand, out, allowed)
    }
    fn push_radial(&self, hand: &HandAt, allowed: f32) -> Vec3 {
        HeadZone::push_radial(self, hand, allowed)
    }
}

impl Zone for PalmZone {
    type Kept = HandAt;
    fn kept(hand: &HandAt) -> HandAt {
        *hand
    }
    fn depth(&self, hand: &HandAt) -> f32 {
        PalmZone::depth(self, hand)
    }
    fn out_of_reach(&self, part: Vec3, reach: f32) -> bool {
        PalmZone::out_of_reach(self, part, reach)
    }
    fn outward(&self, hand: &HandAt) -> Vec3 {
        PalmZone::outward(self, hand)
    }
    fn push_out(&self, hand: &HandAt, out: Vec3, allowed: f32) -> Vec3 {
        PalmZone::push_out(self, hand, out, allowed)
    }
    fn push_radial(&self, hand: &HandAt, allowed: f32) -> Vec3 {
        PalmZone::push_radial(self, hand, allowed)
    }
}

/// A hand's target moment as its clearances measure it.
struct TargetMoment {
    time: f32,
    /// The hand's planned reference there.
    reference: HandRef,
    /// The point solve's request there: the notated hand part relative to the wrist (hand
    /// rest frame) and where it is.
    request: PointRequest,
    /// The hand the cold point solve gives there, solved when a zone first needs it.
    solved: OnceCell<HandAt>,
    /// Whether it is this hand's own target moment (not only the other hand's).
    own: bool,
    /// Whether the notation puts the hands together there (one on the other, or a
    /// constellation).
    together: bool,
}

/// One hand's keep-out zone and its target moments.
#[derive(Clone, Debug, PartialEq)]
pub struct Clearance<Z> {
    keep_out: Option<Z>,
    /// In time order.
    moments: Vec<Moment>,
}

impl Clearance<KeepOut> {
    /// The clearance of a hand with `keep_out` (none: nothing is checked) at its target
    /// moments `targets`, pushing out along the zone's normal at the place of the target the
    /// hand comes from: a hand moving into the chest stays in front of it instead of sliding
    /// round its side. `depth_at(zone, target)` is how deep in the zone the hand is at a
    /// target moment, which that moment allows.
    fn along_targets<'t>(
        keep_out: Option<KeepOut>,
        targets: impl Iterator<Item = &'t TargetMoment>,
        depth_at: impl Fn(&KeepOut, &TargetMoment) -> f32,
    ) -> Clearance<KeepOut> {
        Clearance::new(keep_out, targets, depth_at, |zone, target| {
            Some(KeepOut::outward(zone, target.request.target))
        })
    }
}

impl<Z> Clearance<Z> {
    /// As [`Clearance::along_targets`], but pushing out along the zone's normal at the kept
    /// thing itself: a hand passing the neck or the face goes round in front of it.
    fn radial<'t>(
        keep_out: Option<Z>,
        targets: impl Iterator<Item = &'t TargetMoment>,
        depth_at: impl Fn(&Z, &TargetMoment) -> f32,
    ) -> Clearance<Z> {
        Clearance::new(keep_out, targets, depth_at, |_, _| None)
    }

    fn new<'t>(
        keep_out: Option<Z>,
        targets: impl Iterator<Item = &'t TargetMoment>,
        depth_at: impl Fn(&Z, &TargetMoment) -> f32,
        out_at: impl Fn(&Z, &TargetMoment) -> Option<Vec3>,
    ) -> Clearance<Z> {
        let mut moments: Vec<Moment> = keep_out
            .as_ref()
            .map(|zone| {
                targets
                    .map(|target| Moment {
                        time: target.time,
                        depth: depth_at(zone, target),
                        out: out_at(zone, target),
                    })
                    .collect()
            })
            .unwrap_or_default();
        moments.sort_by(|a, b| a.time.total_cmp(&b.time));
        Clearance { keep_out, moments }
    }

    /// How deep in the zone the kept point may be at `t` (m).
    pub fn allowed(&self, t: f32) -> f32 {
        let (Some(first), Some(last)) = (self.moments.first(), self.moments.last()) else {
            return 0.0;
        };
        if t <= first.time {
            return first.depth * ramp((t - (first.time - FADE)) / FADE);
        }
        if t >= last.time {
            return last.depth * ramp(1.0 - (t - last.time - HOLD) / FADE);
        }
        let next = self.moments.partition_point(|m| m.time <= t);
        let (from, to) = (self.moments[next - 1], self.moments[next]);
        let s = if to.time > from.time {
            (t - from.time) / (to.time - from.time)
        } else {
            1.0
        };
        from.depth + (to.depth - from.depth) * s
    }

    /// The move that takes `kept` out of `zone` to the depth allowed at `t`, along the
    /// normal at the place of the target the hand comes from or at `kept` itself (zero when
    /// it is not deeper; a hand without target moments goes out along the normal at `kept`).
    fn push_out_of<Y: Zone>(&self, zone: &Y, t: f32, kept: &Y::Kept) -> Vec3 {
        let from = self.moments.partition_point(|m| m.time <= t);
        let allowed = self.allowed(t);
        match self
            .moments
            .get(from.saturating_sub(1))
            .and_then(|moment| moment.out)
        {
            Some(out) => zone.push_out(kept, out, allowed),
            None => zone.push_radial(kept, allowed),
        }
    }
}

impl<Z: Zone> Clearance<Z> {
    /// [`Clearance::push_out_of`] its own zone (zero without one).
    pub fn push(&self, t: f32, kept: &Z::Kept) -> Vec3 {
        match &self.keep_out {
            Some(zone) => self.push_out_of(zone, t, kept),
            None => Vec3::ZERO,
        }
    }
}

impl Clearance<OtherPalm> {
    /// The move that takes `hand` out of the other hand's palm, held at `other`, to the
    /// depth allowed at `t` (zero without the other hand or when it is not deeper).
    pub fn push_from(&self, t: f32, hand: &HandAt, other: &HandAt) -> Vec3 {
        match &self.keep_out {
            Some(palm) if !palm.far_apart(hand, other) => {
                self.push_out_of(&palm.at(other), t, hand)
            }
            _ => Vec3::ZERO,
        }
    }
}

/// How deep in `zone` what it keeps out of the hand is at `target`, as planned or as the cold
/// solve (`solved`) puts it, which that moment allows (a fingertip on the chest with the hand
/// turned past the wrist's limits); not solved where no hand can reach the zone.
fn depth_at<Z: Zone>(
    zone: &Z,
    target: &TargetMoment,
    solved: &dyn Fn(&TargetMoment) -> HandAt,
) -> f32 {
    let planned = zone.depth(&Z::kept(&HandAt {
        wrist: target.reference.wrist,
        rotation: target.reference.rotation,
    }));
    let request = &target.request;
    if zone.out_of_reach(request.target, request.hand_point.length()) {
        return planned;
    }
    planned.max(zone.depth(&Z::kept(&solved(target))))
}

/// A solved wrist or hand this much deeper in its keep-out zone than allowed (m) moves the
/// hand out and is solved again: 1 mm, below which the forearm's surface is still clear of
/// the torso within the clearance.
pub const SOLVED_WRIST_PUSH: f32 = 1e-3;
/// Rounds of that: where the wrist cannot turn the hand as planned, the solve turns it
/// about the notated part and the palm lands elsewhere each time, so one round left NGT
/// HERFST's palm 40 mm in the chin; a few more find the way out or give up.
const SOLVED_PUSH_ROUNDS: usize = 3;

/// The zones one hand keeps out of (none: that one is not checked).
#[derive(Clone, Debug, PartialEq)]
pub struct Zones {
    /// Around the torso, for the wrist (grown by the forearm's radius there).
    pub wrist: Option<KeepOut>,
    /// The torso itself, for the notated hand part.
    pub part: Option<KeepOut>,
    /// Around the neck, for the wrist (grown alike).
    pub neck: Option<KeepOut>,
    /// The head's solids, for the hand.
    pub head: Option<HeadZone>,
    /// The torso proxy, for the hand (its palm's capsule).
    pub torso: Option<PalmZone>,
}

/// The other hand as one hand's clearance keeps out of it.
pub struct OtherHand<'a> {
    /// Its palm as this hand's palm keeps out of it.
    pub palm: OtherPalm,
    /// Its plan, where it is at this hand's target moments and at its own.
    pub timeline: &'a HandTimeline,
    /// The moments the notation puts the hands together (either hand on the other, or the
    /// two in a constellation): only there may the palms meet.
    pub together: &'a [f32],
    /// Where it is shown in each frame (none: not yet posed), at `fps`.
    pub shown: &'a [Option<HandAt>],
    pub fps: f32,
}

impl OtherHand<'_> {
    /// Where it is shown in the frame nearest `t`.
    fn shown_at(&self, t: f32) -> Option<HandAt> {
        let frame = (t * self.fps).round().max(0.0) as usize;
        let last = self.shown.len().checked_sub(1)?;
        self.shown[frame.min(last)]
    }
}

/// One hand's clearances: the wrist out of the zones its end of the forearm needs around
/// the torso and the neck, the notated hand part out of the torso, the hand out of the head.
#[derive(Clone, Debug, PartialEq)]
pub struct HandClearance {
    wrist: Clearance<KeepOut>,
    part: Clearance<KeepOut>,
    neck: Clearance<KeepOut>,
    head: Clearance<HeadZone>,
    torso: Clearance<PalmZone>,
    other_palm: Clearance<OtherPalm>,
}

impl HandClearance {
    /// The clearances of a hand with joints `chain` along `timeline`, whose target moments
    /// are at `times`, kept out of `zones`. The wrist is allowed at a target moment as deep as
    /// it is planned there or, where the wrist cannot turn the hand as planned, as deep as
    /// `solve` (the cold point placement) puts it (a fingertip on the chest with the hand
    /// turned past the wrist's limits): the hand is placed on its target whatever the pushes
    /// between targets do. With `other`, the hand's palm also keeps out of the other hand's,
    /// as deep as the moments the notation puts the hands together have them, and not at
    /// all elsewhere: two hands notated at one place of the body are not to pass through
    /// each other.
    pub fn new(
        zones: Zones,
        chain: &HandChain,
        timeline: &HandTimeline,
        times: &[f32],
        other: Option<OtherHand>,
        solve: impl Fn(&PointRequest) -> ArmPose,
    ) -> HandClearance {
        // Each target moment's reference and part, read once for all the zones; the hands'
        // moments together matter only to the other hand's palm.
        let together = other.as_ref().map_or(&[][..], |other| other.together);
        let moment = |time: f32, own: bool| {
            let reference = timeline.eval(time);
            TargetMoment {
                time,
                request: chain.request(&reference),
                reference,
                solved: OnceCell::new(),
                own,
                together: together.contains(&time),
            }
        };
        let targets: Vec<TargetMoment> = times
            .iter()
            .map(|&time| moment(time, true))
            .chain(
                together
                    .iter()
                    .filter(|time| !times.contains(time))
                    .map(|&time| moment(time, false)),
            )
            .collect();
        let own = || targets.iter().filter(|target| target.own);
        // The hand the cold solve gives at a target, solved once for all the zones.
        let solved = |target: &TargetMoment| {
            *target
                .solved
                .get_or_init(|| HandAt::of(&solve(&target.request)))
        };
        let wrist_depth = |zone: &KeepOut, target: &TargetMoment| depth_at(zone, target, &solved);
        let hand_depth = |zone: &HeadZone, target: &TargetMoment| depth_at(zone, target, &solved);
        let palm_depth = |zone: &PalmZone, target: &TargetMoment| depth_at(zone, target, &solved);
        // Against the other hand as planned at a moment and as it is shown there (a hand
        // that cannot turn as planned turns about its notated part): a contact between the
        // hands is placed as planned, whichever way the other hand's wrist lets it turn.
        let between_palms = |palm: &OtherPalm, target: &TargetMoment| {
            other.as_ref().map_or(0.0, |other| {
                let reference = other.timeline.eval(target.time);
                let planned = HandAt {
                    wrist: reference.wrist,
                    rotation: reference.rotation,
                };
                let as_shown = other
                    .shown_at(target.time)
                    .map_or(0.0, |shown| depth_at(&palm.at(&shown), target, &solved));
                depth_at(&palm.at(&planned), target, &solved).max(as_shown)
            })
        };
        HandClearance {
            wrist: Clearance::along_targets(zones.wrist, own(), wrist_depth),
            neck: Clearance::radial(zones.neck, own(), wrist_depth),
            part: Clearance::along_targets(zones.part, own(), |zone, target| {
                zone.depth(target.request.target)
            }),
            head: Clearance::radial(zones.head, own(), hand_depth),
            torso: Clearance::radial(zones.torso, own(), palm_depth),
            other_palm: Clearance::radial(
                other.as_ref().map(|other| other.palm.clone()),
                targets.iter().filter(|target| target.together),
                between_palms,
            ),
        }
    }

    /// At `t`, the request `planned` (its target the part where the channels put it, with
    /// the wrist at `wrist`) moved out of the body, and its placement by `solve`.
    pub fn place(
        &self,
        t: f32,
        planned: PointRequest,
        wrist: Vec3,
        other: Option<&HandAt>,
        solve: impl Fn(&PointRequest) -> ArmPose,
    ) -> (PointRequest, ArmPose) {
        let mut request = planned;
        // Each push sees the hand where the ones before it left it.
        let moved = |request: &PointRequest| request.target - planned.target;
        request.target += self.wrist.push(t, &wrist);
        request.target += self.neck.push(t, &(wrist + moved(&request)));
        request.target += self.part.push(t, &request.target);
        let hand = HandAt {
            wrist: wrist + moved(&request),
            rotation: planned.hand_rotation,
        };
        request.target += self.head.push(t, &hand);
        let hand = HandAt {
            wrist: wrist + moved(&request),
            rotation: planned.hand_rotation,
        };
        request.target += self.torso.push(t, &hand);
        if let Some(other) = other {
            let hand = HandAt {
                wrist: wrist + moved(&request),
                rotation: planned.hand_rotation,
            };
            request.target += self.other_palm.push_from(t, &hand, other);
        }
        let mut arm = solve(&request);
        for _ in 0..SOLVED_PUSH_ROUNDS {
            let push = self.push_arm(t, &arm, other);
            if push.length() <= SOLVED_WRIST_PUSH {
                break;
            }
            request.target += push;
            arm = solve(&request);
        }
        (request, arm)
    }

    /// The move that takes the planned hand `own` out of the other hand's palm, planned at
    /// `other`, to the depth allowed at `t` (zero for a hand that does not keep out of the
    /// other).
    pub fn apart(&self, t: f32, own: &HandAt, other: &HandAt) -> Vec3 {
        self.other_palm.push_from(t, own, other)
    }

    /// The move that takes the hand of the solved `arm` out of the zones at `t`, its wrist
    /// out of the torso's and the neck's, the hand out of the head and the torso (zero when
    /// it is out).
    pub fn push_arm(&self, t: f32, arm: &ArmPose, other: Option<&HandAt>) -> Vec3 {
        let hand = HandAt::of(arm);
        self.wrist.push(t, &arm.wrist)
            + self.neck.push(t, &arm.wrist)
            + self.head.push(t, &hand)
            + self.torso.push(t, &hand)
            + other.map_or(Vec3::ZERO, |other| {
                self.other_palm.push_from(t, &hand, other)
            })
    }
}

/// 0 below 0, 1 above 1, linear between.
fn ramp(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::Capsule;

    fn zone() -> KeepOut {
        KeepOut::new(
            &Capsule::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.5, 0.0), 0.15),
            0.03,
            0.01,
        )
    }

    fn clearance(moments: &[(f32, f32)]) -> Clearance<KeepOut> {
        Clearance {
            keep_out: Some(zone()),
            moments: moments
                .iter()
                .map(|&(time, depth)| Moment {
                    time,
                    depth,
                    out: Some(Vec3::Z),
                })
                .collect(),
        }
    }

    #[test]
    fn the_allowance_runs_between_target_moments_and_fades_outside_them() {
        let c = clearance(&[(1.0, 0.02), (2.0, 0.04)]);
        assert_eq!(c.allowed(1.0), 0.02);
        assert!((c.allowed(1.5) - 0.03).abs() < 1e-6);
        assert_eq!(c.allowed(2.0 + HOLD), 0.04);
        assert!((c.allowed(2.0 + HOLD + FADE / 2.0) - 0.02).abs() < 1e-6);
        assert!(c.allowed(2.0 + HOLD + FADE).abs() < 1e-6);
        assert!((c.allowed(1.0 - FADE / 2.0) - 0.01).abs() < 1e-6);
        assert_eq!(c.allowed(0.0), 0.0);
        assert_eq!(clearance(&[]).allowed(1.0), 0.0);
    }

    #[test]
    fn a_wrist_deeper_than_allowed_is_taken_out_along_its_target_s_normal() {
        // The target's place faces forward (+Z); the zone reaches 0.19 m from the axis.
        let c = clearance(&[(0.5, 0.0)]);
        let wrist = Vec3::new(0.0, 1.2, 0.05);
        let moved = wrist + c.push(1.0, &wrist);
        assert!(
            (moved - Vec3::new(0.0, 1.2, 0.19)).length() < 1e-5,
            "{moved}"
        );
        // A wrist gone round to the side (or behind the axis) still comes out in front,
        // where the hand came from, not through the side.
        let beside = Vec3::new(0.12, 1.2, -0.02);
        let moved = beside + c.push(1.0, &beside);
        assert!(moved.x == beside.x && moved.z > 0.1, "{moved}");
        let out = Vec3::new(moved.x, 0.0, moved.z).length();
        assert!((out - 0.19).abs() < 1e-5, "{moved}");
        // Outside the zone: nothing.
        assert_eq!(c.push(1.0, &Vec3::new(0.0, 1.2, 0.25)), Vec3::ZERO);
        // No deeper than allowed: nothing.
        assert_eq!(clearance(&[(1.0, 0.15)]).push(1.0, &wrist), Vec3::ZERO);
    }
}
