//! The score: signs laid out in time for both hands. Each sign (each part of a compound) is
//! a transition from wherever the hands are to its initial posture, a short hold, its
//! movements, and a final hold; the next sign's transition starts from there, so signs
//! blend without returning to rest. The performance starts and ends at rest.

use glam::Vec3;

use super::detour::{KeepOut, ShoulderReach};
use super::goal::{HandGoal, HandNow, PostureGoals, PostureSource};
use super::hand_point::HandChain;
use super::options::{PerformOptions, SignInput};
use super::plan::{HandsTrack, PlanWarning, Planner};
use super::random::SplitMix64;
use super::reference::HandRef;
use super::resolve::{Node, Resolver};
use super::sizes::Sizes;
use super::timeline::HandTimeline;
use super::timing::{
    END_PAUSE, FINAL_HOLD, INITIAL_HOLD, MANNER_HOLD, START_PAUSE, TO_REST_FACTOR, transition,
};
use super::track::{Bend, GoalNote, Track};
use crate::notation::Span;
use crate::phonology::defaults::duration_factor;
use crate::phonology::{Manual, SignSpans};
use crate::synth::{Side, SignTiming, SynthWarning, TargetMark, WarningKind};

/// Below this (m) a hand counts as already where it should be: no transition needed.
const ALREADY_THERE: f32 = 1e-3;
/// Deepest compound nesting followed (a file could nest `sign_manual`s without end).
const MAX_PART_DEPTH: usize = 8;

/// Both hands' timelines and what happened on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct Score {
    /// Left hand, right hand.
    pub hands: [HandTimeline; 2],
    /// Each sign's span in time.
    pub signs: Vec<SignTiming>,
    /// Notated target moments.
    pub marks: Vec<TargetMark>,
    /// The notation's symbols of each target moment, when known (parallel to `marks`).
    pub mark_spans: Vec<Option<Span>>,
    /// Problems met while planning.
    pub warnings: Vec<SynthWarning>,
}

impl Score {
    /// End of the performance (s).
    pub fn duration(&self) -> f32 {
        self.hands[0].end_time().max(self.hands[1].end_time())
    }

    /// The timeline of one hand.
    pub fn hand(&self, side: Side) -> &HandTimeline {
        &self.hands[index(side)]
    }
}

fn index(side: Side) -> usize {
    match side {
        Side::Left => 0,
        Side::Right => 1,
    }
}

/// What the sequencer needs about the avatar.
pub struct ScoreContext<'a> {
    /// Hands' joint chains, left then right.
    pub chains: [&'a HandChain; 2],
    /// Rest references, left then right.
    pub rest: [HandRef; 2],
    /// Movement sizes.
    pub sizes: Sizes,
    /// Where each wrist keeps out of between postures, left then right.
    pub keep_out: [Option<KeepOut>; 2],
    /// The balls round the shoulders their wrists cannot enter, left then right.
    pub shoulders: [ShoulderReach; 2],
}

/// Lay out `signs`.
pub fn build_score(
    context: &ScoreContext<'_>,
    source: &mut dyn PostureSource,
    signs: &[SignInput],
    options: &PerformOptions,
) -> Score {
    let mut builder = Builder {
        context,
        source,
        speed: options.speed_factor(),
        dominant_side: options.dominant,
        random: SplitMix64::new(options.seed ^ RANDOM_STREAM),
        score: Score {
            hands: [
                HandTimeline::new(Side::Left, context.rest[0]),
                HandTimeline::new(Side::Right, context.rest[1]),
            ],
            signs: Vec::new(),
            marks: Vec::new(),
            mark_spans: Vec::new(),
            warnings: Vec::new(),
        },
    };
    builder.hold_both(START_PAUSE);
    for (number, input) in signs.iter().enumerate() {
        builder.sign(number, input);
    }
    builder.finish_at_rest();
    builder.score
}

/// Separates the random stream of repetitions from the ambient motion's for one seed.
const RANDOM_STREAM: u64 = 0x5EED_0F2E_9EA7;

struct Builder<'a, 'b> {
    context: &'a ScoreContext<'a>,
    source: &'b mut dyn PostureSource,
    speed: f32,
    dominant_side: Side,
    random: SplitMix64,
    score: Score,
}

/// One phase: a node per hand (`None` = hold), stretched to a common length.
struct Phase {
    dominant: Option<Node>,
    other: Option<Node>,
    /// Extra length beyond the nodes (s).
    extra: f32,
}

impl Builder<'_, '_> {
    fn resolver(&self, side: Side) -> Resolver<'_> {
        Resolver {
            chain: self.context.chains[index(side)],
            side,
            keep_out: self.context.keep_out[index(side)],
            shoulder: self.context.shoulders[index(side)],
        }
    }

    fn now(&self, side: Side) -> HandNow {
        let r = self.score.hand(side).current();
        let chain = self.context.chains[index(side)];
        HandNow {
            side,
            part_position: r.wrist + r.rotation * chain.pinned(&r.part, &r.shape),
            rotation: r.rotation,
        }
    }

    fn hold_both(&mut self, length: f32) {
        for side in [Side::Left, Side::Right] {
            let at = self.score.hand(side).current();
            let node = self.resolver(side).transition(at, at, length);
            self.score.hands[index(side)].push(node, length / self.speed);
        }
    }

    /// Push one phase for both hands; returns its start time.
    fn phase(&mut self, sign: usize, dominant: Side, phase: Phase, factor: f32) -> f32 {
        let start = self.score.hand(dominant).end_time();
        let length = phase
            .dominant
            .as_ref()
            .map_or(0.0, |n| n.duration)
            .max(phase.other.as_ref().map_or(0.0, |n| n.duration))
            + phase.extra;
        let length = length * factor / self.speed;
        for (side, node) in [
            (dominant, phase.dominant),
            (dominant.opposite(), phase.other),
        ] {
            let node = node.unwrap_or_else(|| {
                let at = self.score.hand(side).current();
                self.resolver(side).transition(at, at, length)
            });
            let mut marks = Vec::new();
            let scale = if node.duration > 0.0 {
                length / node.duration
            } else {
                1.0
            };
            node.marks(start, scale, &mut marks);
            for mark in marks {
                self.score.mark_spans.push(mark.span);
                self.score.marks.push(TargetMark {
                    sign,
                    side,
                    time: mark.time,
                    position: mark.position,
                    hand_joint: mark.part.joint,
                    hand_offset: mark.part.offset,
                    hand_rotation: mark.rotation,
                    wanted_distance: mark.wanted_distance,
                    label: mark.label,
                    with_other_hand: mark.with_other_hand,
                });
            }
            self.score.hands[index(side)].push(node, length);
        }
        start
    }

    fn sign(&mut self, number: usize, input: &SignInput) {
        let Some(manual) = &input.spec.manual else {
            self.warn(
                number,
                None,
                None,
                WarningKind::Unsupported,
                "the sign has no manual part; nothing is performed",
            );
            return;
        };
        let start = self.score.hand(self.dominant_side).end_time();
        let factor = self.sign_factor(input);
        let mut units = Vec::new();
        if !flatten(manual, 0, &mut units) {
            self.warn(
                number,
                None,
                None,
                WarningKind::Unsupported,
                "compound parts nested too deeply are not performed",
            );
        }
        let first_segment = [
            self.score.hands[0].segments.len(),
            self.score.hands[1].segments.len(),
        ];
        let (first_mark, first_warning) = (self.score.marks.len(), self.score.warnings.len());
        for (part, unit) in units.iter().enumerate() {
            let spans = input.spans.get(part);
            self.unit(number, unit, spans, factor);
        }
        if let Some(wanted) = input.spec.timing.duration {
            let natural = self.score.hand(self.dominant_side).end_time() - start;
            let wanted = super::timing::clamp_stroke(wanted as f32 * factor);
            if natural > 0.0 {
                self.stretch(
                    start,
                    wanted / natural,
                    first_segment,
                    first_mark,
                    first_warning,
                );
            }
        }
        let end = self.score.hand(self.dominant_side).end_time();
        self.score.signs.push(SignTiming {
            index: number,
            gloss: input.spec.gloss.clone(),
            start,
            end,
        });
    }

    /// Stretch everything after `start` (segments from `first_segment`, marks and warnings
    /// from their indices) by `factor`: a sign-level `duration=`.
    fn stretch(
        &mut self,
        start: f32,
        factor: f32,
        first_segment: [usize; 2],
        first_mark: usize,
        first_warning: usize,
    ) {
        for (hand, first) in self.score.hands.iter_mut().zip(first_segment) {
            let mut at = start;
            for segment in &mut hand.segments[first..] {
                segment.start = at;
                segment.length *= factor;
                at += segment.length;
            }
        }
        let moved = |t: f32| start + (t - start) * factor;
        for mark in &mut self.score.marks[first_mark..] {
            mark.time = moved(mark.time);
        }
        for warning in &mut self.score.warnings[first_warning..] {
            warning.time = warning.time.map(moved);
        }
    }

    /// The sign-level timing as a factor on its phases: `duration=` sets the sign's length
    /// (applied after the fact, see [`Builder::unit`]), `speed=`/`timescale=` stretch it.
    fn sign_factor(&self, input: &SignInput) -> f32 {
        let f = duration_factor(&input.spec.timing) as f32;
        if f.is_finite() && f > 0.0 { f } else { 1.0 }
    }

    fn warn(
        &mut self,
        sign: usize,
        span: Option<Span>,
        time: Option<f32>,
        kind: WarningKind,
        message: &str,
    ) {
        self.score.warnings.push(SynthWarning {
            sign,
            span,
            time,
            kind,
            message: message.to_string(),
        });
    }

    fn plan_warnings(&mut self, sign: usize, time: f32, warnings: Vec<PlanWarning>) {
        for w in warnings {
            self.score.warnings.push(SynthWarning {
                sign,
                span: w.span,
                time: Some(time),
                kind: w.kind,
                message: w.message,
            });
        }
    }

    fn unit(&mut self, sign: usize, manual: &Manual, spans: Option<&SignSpans>, factor: f32) {
        let flags = manual.flags;
        let dominant = if flags.nondominant {
            self.dominant_side.opposite()
        } else {
            self.dominant_side
        };
        let other = dominant.opposite();
        let now = [self.now(dominant), self.now(other)];
        let posture_span = spans.map(|s| s.location.unwrap_or(s.posture));
        let goals = self
            .source
            .resolve(&manual.posture, &flags, true, now, posture_span);
        let unit_start = self.score.hand(dominant).end_time();
        let PostureGoals {
            dominant: dominant_goal,
            nondominant: other_goal,
            warnings,
        } = goals;
        for w in warnings {
            self.score.warnings.push(SynthWarning {
                sign,
                span: posture_span,
                time: Some(unit_start),
                kind: w.kind,
                message: w.message,
            });
        }
        // Transition to the initial posture.
        let first = self.approach(dominant, dominant_goal.as_ref(), posture_span);
        let second = if flags.holdover {
            None
        } else {
            match other_goal.as_ref() {
                Some(goal) => self.approach(other, Some(goal), posture_span),
                None => self.relax(other),
            }
        };
        if dominant_goal.is_none() {
            self.warn(
                sign,
                posture_span,
                Some(unit_start),
                WarningKind::Location,
                "the initial posture places no hand; the hands stay where they are",
            );
        }
        self.phase(
            sign,
            dominant,
            Phase {
                dominant: first,
                other: second,
                extra: 0.0,
            },
            1.0,
        );
        self.phase(
            sign,
            dominant,
            Phase {
                dominant: None,
                other: None,
                extra: INITIAL_HOLD,
            },
            factor,
        );
        // The movements.
        let motion_spans: &[Span] = spans.map_or(&[], |s| &s.motions);
        let mut next_span = 0;
        let mut extra_hold = 0.0;
        for motion in &manual.motions {
            let now = [self.now(dominant), self.now(other)];
            let mut planner = Planner {
                sizes: self.context.sizes,
                flags,
                source: &mut *self.source,
                now,
                world_axes: if self.dominant_side == Side::Left {
                    Vec3::new(-1.0, 1.0, 1.0)
                } else {
                    Vec3::ONE
                },
                spans: motion_spans,
                next_span,
                random: &mut self.random,
                warnings: Vec::new(),
                depth: 0,
            };
            let HandsTrack {
                dominant: track,
                nondominant: other_track,
            } = planner.plan(motion);
            next_span = planner.next_span;
            let warnings = std::mem::take(&mut planner.warnings);
            let manner = &motion.common.manner;
            if manner.rest || manner.tense {
                extra_hold = MANNER_HOLD;
            }
            let first = self
                .resolver(dominant)
                .resolve(&track, self.score.hand(dominant).current());
            let second = if flags.holdover {
                None
            } else {
                other_track.map(|t| {
                    self.resolver(other)
                        .resolve(&t, self.score.hand(other).current())
                })
            };
            let start = self.phase(
                sign,
                dominant,
                Phase {
                    dominant: Some(first),
                    other: second,
                    extra: 0.0,
                },
                factor,
            );
            self.plan_warnings(sign, start, warnings);
        }
        self.phase(
            sign,
            dominant,
            Phase {
                dominant: None,
                other: None,
                extra: FINAL_HOLD + extra_hold,
            },
            factor,
        );
    }

    /// The movement of `side` to its goal, timed by the distance.
    fn approach(&self, side: Side, goal: Option<&HandGoal>, span: Option<Span>) -> Option<Node> {
        let goal = goal?;
        let resolver = self.resolver(side);
        let from = self.score.hand(side).current();
        let note = GoalNote { span };
        let probe = resolver.resolve(
            &Track::Toward(
                Box::new(Track::hold(1.0)),
                Box::new(goal.clone()),
                note.clone(),
                Bend::Along,
            ),
            from,
        );
        let distance = probe.end.wrist.distance(from.wrist);
        let turned = probe.end.rotation.angle_between(from.rotation);
        if distance < ALREADY_THERE && turned < 1e-3 && probe.end.shape == from.shape {
            return Some(probe_with(
                &resolver,
                goal,
                note,
                from,
                super::timing::MIN_TRANSITION,
            ));
        }
        Some(probe_with(
            &resolver,
            goal,
            note,
            from,
            transition(distance),
        ))
    }

    /// The idle hand goes back to rest (or stays there).
    fn relax(&self, side: Side) -> Option<Node> {
        let from = self.score.hand(side).current();
        let rest = self.context.rest[index(side)];
        let distance = from.wrist.distance(rest.wrist);
        if distance < ALREADY_THERE && from.rotation.angle_between(rest.rotation) < 1e-3 {
            return None;
        }
        Some(
            self.resolver(side)
                .transition(from, rest, transition(distance)),
        )
    }

    fn finish_at_rest(&mut self) {
        let mut nodes = Vec::new();
        let mut length: f32 = 0.0;
        for side in [Side::Left, Side::Right] {
            let from = self.score.hand(side).current();
            let rest = self.context.rest[index(side)];
            let duration = transition(from.wrist.distance(rest.wrist)) * TO_REST_FACTOR;
            length = length.max(duration);
            nodes.push((side, from, rest));
        }
        for (side, from, rest) in nodes {
            let node = self.resolver(side).transition(from, rest, length);
            self.score.hands[index(side)].push(node, length / self.speed);
        }
        self.hold_both(END_PAUSE);
    }
}

fn probe_with(
    resolver: &Resolver<'_>,
    goal: &HandGoal,
    note: GoalNote,
    from: HandRef,
    duration: f32,
) -> Node {
    resolver.resolve(
        &Track::Toward(
            Box::new(Track::hold(duration)),
            Box::new(goal.clone()),
            note,
            Bend::Along,
        ),
        from,
    )
}

/// The performable parts of a manual in order: itself, or its (nested) parts. False when
/// some were nested deeper than [`MAX_PART_DEPTH`] and left out.
fn flatten<'m>(manual: &'m Manual, depth: usize, out: &mut Vec<&'m Manual>) -> bool {
    if manual.parts.is_empty() {
        out.push(manual);
        true
    } else if depth < MAX_PART_DEPTH {
        let mut complete = true;
        for part in &manual.parts {
            complete &= flatten(part, depth + 1, out);
        }
        complete
    } else {
        false
    }
}
