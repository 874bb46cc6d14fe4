//! The plan of one hand's movement before it is placed in time and space: strokes (a path
//! with a time course, wrist and finger movements laid over it) composed in sequence, in
//! parallel, toward a goal posture, and repeated. [`super::resolve`] turns a track into
//! absolute references.

use glam::Vec3;

use super::course::Course;
use super::goal::{HandGoal, PlaceGoal};
use super::local_motion::{FingerPlay, WristOscillation};
use super::path::Path;
use crate::notation::Span;

/// One stroke of one hand.
#[derive(Clone, Debug, PartialEq)]
pub struct Stroke {
    /// How long it takes (s).
    pub duration: f32,
    /// How progress along the path unfolds.
    pub course: Course,
    /// Where the wrist goes, relative to where it starts.
    pub path: Path,
    /// A wrist movement laid over the stroke.
    pub wrist: Option<WristOscillation>,
    /// Finger play laid over the stroke.
    pub finger_play: Option<FingerPlay>,
}

impl Stroke {
    /// A stroke that stays where it is for `duration`.
    pub fn hold(duration: f32) -> Stroke {
        Stroke {
            duration,
            course: Course::MinJerk,
            path: Path::Still,
            wrist: None,
            finger_play: None,
        }
    }
}

/// How a repeated track is repeated.
#[derive(Clone, Debug, PartialEq)]
pub enum RepeatMode {
    /// Each performance starts where the first did (a return move in between).
    FromStart,
    /// Each performance starts where the last ended.
    Continue,
    /// Forth, then back along the same path (once more = back; several = forth/back/forth…).
    Reverse,
    /// Each performance starts at a random point near the first start, these offsets.
    Random(Vec<Vec3>),
}

/// A repetition, as planned.
#[derive(Clone, Debug, PartialEq)]
pub struct RepeatPlan {
    /// How performances follow each other.
    pub mode: RepeatMode,
    /// Performances in all (≥ 1).
    pub performances: u32,
    /// Displacement of each performance's start from the previous one's (m).
    pub base_shift: Vec3,
    /// Size of each performance relative to the previous one (1 = unchanged).
    pub size_step: f32,
}

/// Where a goal's target moment is noted, for the metrics and the preview.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalNote {
    /// The symbols of the target posture or location, when known.
    pub span: Option<Span>,
}

/// How a track toward a goal is bent onto it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bend {
    /// The correction to the goal unfolds with the inner track's own progress: a movement
    /// toward a target (`tgt_motion`, `hammover` + location) heads for the target all along.
    Along,
    /// The correction lags the inner movement (progress squared): movements in parallel with a
    /// target posture (`par_motion` of a movement and a `tgt_motion`) leave in their own
    /// direction and the hand still ends at the target.
    Lagging,
}

/// One hand's planned movement.
#[derive(Clone, Debug, PartialEq)]
pub enum Track {
    /// One stroke.
    Stroke(Stroke),
    /// One after the other.
    Seq(Vec<Track>),
    /// At the same time, stretched to the longest.
    Par(Vec<Track>),
    /// The inner track, bent so that it ends at the goal; rotation and handshape move to the
    /// goal's over the same time (the handshape leading).
    Toward(Box<Track>, Box<HandGoal>, GoalNote, Bend),
    /// Repeated.
    Repeat(Box<Track>, RepeatPlan),
    /// The inner track bent so that, half-way, the hand part touches the place on the way
    /// (brushing).
    Brush(Box<Track>, Box<PlaceGoal>, GoalNote),
}

impl Track {
    /// A hold of `duration`.
    pub fn hold(duration: f32) -> Track {
        Track::Stroke(Stroke::hold(duration))
    }

    /// The track as the other hand of a symmetric sign performs it: every path vector
    /// multiplied by `axes` (±1 per axis). Goals are not touched: the placer resolves them
    /// for each hand.
    pub fn mirrored(&self, axes: Vec3) -> Track {
        match self {
            Track::Stroke(stroke) => Track::Stroke(Stroke {
                path: stroke.path.mirrored(axes),
                ..stroke.clone()
            }),
            Track::Seq(parts) => Track::Seq(parts.iter().map(|t| t.mirrored(axes)).collect()),
            Track::Par(parts) => Track::Par(parts.iter().map(|t| t.mirrored(axes)).collect()),
            Track::Toward(inner, goal, note, bend) => Track::Toward(
                Box::new(inner.mirrored(axes)),
                goal.clone(),
                note.clone(),
                *bend,
            ),
            Track::Brush(inner, place, note) => {
                Track::Brush(Box::new(inner.mirrored(axes)), place.clone(), note.clone())
            }
            Track::Repeat(inner, plan) => Track::Repeat(
                Box::new(inner.mirrored(axes)),
                RepeatPlan {
                    base_shift: plan.base_shift * axes,
                    mode: match &plan.mode {
                        RepeatMode::Random(points) => {
                            RepeatMode::Random(points.iter().map(|p| *p * axes).collect())
                        }
                        other => other.clone(),
                    },
                    ..plan.clone()
                },
            ),
        }
    }

    /// The planned duration, before repetitions' return moves are known (s).
    pub fn nominal_duration(&self) -> f32 {
        match self {
            Track::Stroke(stroke) => stroke.duration,
            Track::Seq(parts) => parts.iter().map(Track::nominal_duration).sum(),
            Track::Par(parts) => parts
                .iter()
                .map(Track::nominal_duration)
                .fold(0.0, f32::max),
            Track::Toward(inner, _, _, _) | Track::Brush(inner, _, _) => inner.nominal_duration(),
            Track::Repeat(inner, plan) => inner.nominal_duration() * plan.performances as f32,
        }
    }
}
