//! Composite motions: parallel, sequential (and fused), split between the hands, toward a
//! target posture, non-manual articulators; and the other hand of a symmetric sign.

use glam::Vec3;

use super::{HandsTrack, Planner};
use crate::notation::Span;
use crate::phonology::motion::{Motion, MotionKind};
use crate::phonology::posture::Posture;
use crate::phonology::{Contact, Location};
use crate::synth::perform::course::Course;
use crate::synth::perform::goal::HandGoal;
use crate::synth::perform::path::Path;
use crate::synth::perform::timing::{REPLACEMENT_STROKE, transition, with_timing};
use crate::synth::perform::track::{Bend, GoalNote, Stroke, Track};

/// Fused movements flow into each other without stopping, so together they take this
/// fraction of their separate durations (my estimate: the stops between them, about a fifth
/// of each stroke, disappear).
const FUSED_FACTOR: f32 = 0.8;

/// Plan one motion node (its span already taken).
pub(super) fn plan_motion(p: &mut Planner<'_>, motion: &Motion, span: Option<Span>) -> HandsTrack {
    let common = &motion.common;
    let planned = match &motion.kind {
        MotionKind::Directed(d) => {
            let hands = p.symmetric(|p| p.directed(d, common, span), common.abs_motion);
            p.brushing(hands, d.brushing.as_deref(), span)
        }
        MotionKind::Circular(c) => {
            let hands = p.symmetric(|p| p.circular(c, common, span), common.abs_motion);
            p.brushing(hands, c.brushing.as_deref(), span)
        }
        MotionKind::Wrist { motion: m, size } => {
            p.symmetric(|p| p.wrist(*m, *size, common, span), common.abs_motion)
        }
        MotionKind::FingerPlay(digits) => p.symmetric(
            |p| p.finger_play(digits.as_ref(), common),
            common.abs_motion,
        ),
        MotionKind::Cross(_) => {
            p.unsupported(span, "the obsolete crossing movements are not performed");
            HandsTrack::one(Track::hold(0.0))
        }
        MotionKind::ChangePosture => p.symmetric(
            |_| Track::hold(with_timing(REPLACEMENT_STROKE, &common.timing)),
            false,
        ),
        MotionKind::NoMotion => HandsTrack::one(Track::hold(0.0)),
        MotionKind::Parallel(children) => {
            let planned: Vec<HandsTrack> = children.iter().map(|m| p.plan(m)).collect();
            combine(planned, parallel)
        }
        MotionKind::Sequence(children) => {
            let planned: Vec<HandsTrack> = children.iter().map(|m| p.plan(m)).collect();
            if common.fused {
                fuse(planned)
            } else {
                combine(planned, Track::Seq)
            }
        }
        MotionKind::Split(pair) => {
            let dominant = p.plan(&pair.0).dominant;
            let nondominant = p.plan(&pair.1).dominant;
            HandsTrack {
                dominant,
                nondominant: Some(nondominant),
            }
        }
        MotionKind::Target(inner, posture) => {
            let inner = inner.as_ref().map(|m| p.plan(m));
            p.toward(inner, posture, span, &motion.common.timing)
        }
        MotionKind::Repeat(inner, repetition) => p.repeat(inner, repetition, span),
        MotionKind::NonManual(config, inner) => {
            let part = config.body_part.as_deref().unwrap_or("another articulator");
            p.unsupported(
                span,
                format!("movements of the {part} as an articulator are not performed"),
            );
            // Keep the span order of the subtree in step.
            let _ = p.plan(inner);
            HandsTrack::one(Track::hold(0.0))
        }
    };
    if common.bouncing {
        p.unsupported(
            span,
            "bouncing is not performed; the movement is made without it",
        );
    }
    // The sign's own out-of-phase flag applies once, to each of its movements.
    if common.alternating || (p.flags.out_of_phase && p.depth == 1) {
        alternate(planned)
    } else {
        planned
    }
}

/// The hands take turns: the other hand starts half a movement later, so one hand is at
/// the middle of its path when the other is at an end.
fn alternate(planned: HandsTrack) -> HandsTrack {
    let Some(nondominant) = planned.nondominant else {
        return planned;
    };
    let half = 0.5 * period(&planned.dominant);
    HandsTrack {
        dominant: Track::Seq(vec![planned.dominant, Track::hold(half)]),
        nondominant: Some(Track::Seq(vec![Track::hold(half), nondominant])),
    }
}

/// One cycle of a track: one performance of a repetition, or the whole track.
fn period(track: &Track) -> f32 {
    match track {
        Track::Repeat(inner, _) => inner.nominal_duration(),
        other => other.nominal_duration(),
    }
}

/// Both hands' parts combined with `make` (a missing other hand holds).
fn combine(planned: Vec<HandsTrack>, make: fn(Vec<Track>) -> Track) -> HandsTrack {
    let any_other = planned.iter().any(|h| h.nondominant.is_some());
    let mut dominant = Vec::with_capacity(planned.len());
    let mut nondominant = Vec::with_capacity(planned.len());
    for hands in planned {
        let duration = hands.dominant.nominal_duration();
        nondominant.push(hands.nondominant.unwrap_or_else(|| Track::hold(duration)));
        dominant.push(hands.dominant);
    }
    HandsTrack {
        dominant: single_or(dominant, make),
        nondominant: any_other.then(|| single_or(nondominant, make)),
    }
}

/// Tracks at the same time. A target posture among them (a `tgt_motion` in a `par_motion`)
/// is where the whole parallel movement ends: the other movements are bent onto it, lagging
/// so that they still leave in their own direction. Summing the target's approach with a
/// straight movement instead would end the hand a movement length past the target.
fn parallel(tracks: Vec<Track>) -> Track {
    let mut parts = Vec::with_capacity(tracks.len());
    let mut goals = Vec::new();
    for track in tracks {
        match track {
            Track::Toward(inner, goal, note, _) => {
                parts.push(*inner);
                goals.push((goal, note));
            }
            other => parts.push(other),
        }
    }
    // Only a path of its own needs room to show; a wrist or finger movement over the
    // approach keeps the approach's own time course.
    let bend = if parts.iter().any(moves) {
        Bend::Lagging
    } else {
        Bend::Along
    };
    goals
        .into_iter()
        .fold(single_or(parts, Track::Par), |track, (goal, note)| {
            Track::Toward(Box::new(track), goal, note, bend)
        })
}

/// Whether `track` moves the wrist along a path of its own.
fn moves(track: &Track) -> bool {
    match track {
        Track::Stroke(stroke) => stroke.path != Path::Still,
        Track::Seq(parts) | Track::Par(parts) => parts.iter().any(moves),
        Track::Toward(inner, ..) | Track::Brush(inner, ..) | Track::Repeat(inner, _) => {
            moves(inner)
        }
    }
}

fn single_or(mut tracks: Vec<Track>, make: fn(Vec<Track>) -> Track) -> Track {
    if tracks.len() == 1 {
        tracks.remove(0)
    } else {
        make(tracks)
    }
}

/// Fused movements: when every part is a plain stroke, one stroke along the chained paths
/// with one time course; otherwise a sequence.
fn fuse(planned: Vec<HandsTrack>) -> HandsTrack {
    let fused = |tracks: Vec<&Track>| -> Option<Track> {
        let strokes: Vec<&Stroke> = tracks
            .iter()
            .map(|t| match t {
                Track::Stroke(s) if s.wrist.is_none() && s.finger_play.is_none() => Some(s),
                _ => None,
            })
            .collect::<Option<_>>()?;
        let total: f32 = strokes.iter().map(|s| s.duration).sum();
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        let chain = strokes
            .iter()
            .map(|s| (s.duration / total, s.path.clone()))
            .collect();
        Some(Track::Stroke(Stroke {
            duration: total * FUSED_FACTOR,
            course: Course::MinJerk,
            path: Path::Chain(chain),
            wrist: None,
            finger_play: None,
        }))
    };
    let dominant = fused(planned.iter().map(|h| &h.dominant).collect());
    let others: Option<Vec<&Track>> = planned.iter().map(|h| h.nondominant.as_ref()).collect();
    let nondominant = others.and_then(fused);
    match dominant {
        Some(dominant)
            if planned.iter().all(|h| h.nondominant.is_none()) || nondominant.is_some() =>
        {
            HandsTrack {
                dominant,
                nondominant,
            }
        }
        _ => combine(planned, Track::Seq),
    }
}

impl Planner<'_> {
    /// A leaf for the dominant hand and, in a two-handed sign, its mirror image for the other.
    pub(super) fn symmetric(
        &mut self,
        leaf: impl FnOnce(&mut Self) -> Track,
        absolute: bool,
    ) -> HandsTrack {
        let dominant = leaf(self);
        let nondominant = self
            .flags
            .both_hands
            .then(|| dominant.mirrored(self.mirror_axes(absolute)));
        HandsTrack {
            dominant,
            nondominant,
        }
    }

    /// A movement that brushes `location` on the way (each hand its own place).
    pub(super) fn brushing(
        &mut self,
        hands: HandsTrack,
        location: Option<&Location>,
        span: Option<Span>,
    ) -> HandsTrack {
        let Some(location) = location else {
            return hands;
        };
        // Brushing is contact on the way: a site written without a contact is touched.
        let mut location = location.clone();
        match &mut location {
            Location::BodyArm(body) if body.contact.is_none() => {
                body.contact = Some(Contact::Touch)
            }
            Location::Hand(hand) if hand.contact.is_none() => hand.contact = Some(Contact::Touch),
            _ => {}
        }
        let location = &location;
        let flags = self.flags;
        let wrap = |p: &mut Self, track: Track, dominant: bool| match p
            .source
            .locate(location, &flags, dominant)
        {
            Some(place) => Track::Brush(Box::new(track), Box::new(place), GoalNote { span }),
            None => {
                p.unsupported(
                    span,
                    "the brushed place could not be found; the movement passes without touching",
                );
                track
            }
        };
        let dominant = wrap(self, hands.dominant, true);
        let nondominant = hands.nondominant.map(|t| wrap(self, t, false));
        HandsTrack {
            dominant,
            nondominant,
        }
    }

    /// A movement ending in `posture`.
    pub(super) fn toward(
        &mut self,
        inner: Option<HandsTrack>,
        posture: &Posture,
        span: Option<Span>,
        timing: &crate::phonology::Timing,
    ) -> HandsTrack {
        let goals = self
            .source
            .resolve(posture, &self.flags, false, self.now, span);
        for warning in goals.warnings {
            self.warnings.push(super::PlanWarning {
                kind: warning.kind,
                span,
                message: warning.message,
            });
        }
        let direct = |now: Vec3, goal: &Option<HandGoal>| {
            let distance = goal
                .as_ref()
                .and_then(|g| g.place.as_ref())
                .map_or(0.0, |place| place.target.distance(now));
            Track::hold(with_timing(transition(distance), timing))
        };
        let inner = inner.unwrap_or_else(|| HandsTrack {
            dominant: direct(self.now[0].part_position, &goals.dominant),
            nondominant: goals
                .nondominant
                .as_ref()
                .map(|_| direct(self.now[1].part_position, &goals.nondominant)),
        });
        let note = GoalNote { span };
        let wrap = |track: Track, goal: Option<HandGoal>| match goal {
            Some(goal) => Track::Toward(Box::new(track), Box::new(goal), note.clone(), Bend::Along),
            None => track,
        };
        let duration = inner.dominant.nominal_duration();
        let nondominant = match (inner.nondominant, goals.nondominant) {
            (Some(track), goal) => Some(wrap(track, goal)),
            (None, Some(goal)) => Some(wrap(Track::hold(duration), Some(goal))),
            (None, None) => None,
        };
        HandsTrack {
            dominant: wrap(inner.dominant, goals.dominant),
            nondominant,
        }
    }
}
