//! Repetitions: once more or several times, from the start, continuing, reversing, to and
//! fro, at random places; with a shifting base and growing or shrinking size; a second
//! repetition symbol repeats the repeated whole.

use glam::Vec3;

use super::{HandsTrack, Planner};
use crate::notation::Span;
use crate::phonology::defaults::performances;
use crate::phonology::motion::{Motion, Repetition, RepetitionKind, SizeChange};
use crate::synth::perform::path::{clock_face, ellipse_axis};
use crate::synth::perform::sizes::{
    BASE_SHIFT_FACTOR, GROW_FACTOR, RANDOM_SPREAD_FACTOR, size_index,
};
use crate::synth::perform::track::{RepeatMode, RepeatPlan, Track};

impl Planner<'_> {
    /// A repeated motion.
    pub(super) fn repeat(
        &mut self,
        inner: &Motion,
        repetition: &Repetition,
        span: Option<Span>,
    ) -> HandsTrack {
        let body = self.plan(inner);
        let Some(kind) = repetition.kind else {
            self.unsupported(span, "a repetition without its kind is performed once");
            return body;
        };
        let first = self.repeat_plan(kind, repetition, span);
        let mut hands = apply(body, &first, self.mirror_axes(inner.common.abs_motion));
        if let Some(second) = repetition.second_kind {
            let plan = self.repeat_plan(second, &Repetition::default(), span);
            hands = apply(hands, &plan, self.mirror_axes(inner.common.abs_motion));
        }
        hands
    }

    fn repeat_plan(
        &mut self,
        kind: RepetitionKind,
        repetition: &Repetition,
        span: Option<Span>,
    ) -> RepeatPlan {
        let count = performances(kind);
        let mode = match kind {
            RepetitionKind::FromStart | RepetitionKind::FromStartSeveral => RepeatMode::FromStart,
            RepetitionKind::Continue | RepetitionKind::ContinueSeveral => RepeatMode::Continue,
            RepetitionKind::Reverse | RepetitionKind::ToFroTo => RepeatMode::Reverse,
            RepetitionKind::ManyRandom => {
                RepeatMode::Random(self.random_offsets(count, repetition))
            }
            RepetitionKind::Swap => {
                self.unsupported(
                    span,
                    "the hands exchanging roles on repetition is not performed; repeated from the start",
                );
                RepeatMode::FromStart
            }
        };
        let step = self.sizes.straight(repetition.base_shift_size) * BASE_SHIFT_FACTOR;
        let base_shift = repetition
            .base_shift
            .map_or(Vec3::ZERO, |d| d.unit_vector() * step * self.world_axes);
        if repetition.base_shift_change.is_some() {
            self.unsupported(
                span,
                "a growing or shrinking base shift is performed as a steady one",
            );
        }
        let grow = GROW_FACTOR[size_index(repetition.size_change_size)];
        let total = match repetition.size_change {
            None => 1.0,
            Some(SizeChange::Increasing) => grow,
            Some(SizeChange::Decreasing) => 1.0 / grow,
        };
        let size_step = if count > 1 {
            total.powf(1.0 / (count - 1) as f32)
        } else {
            1.0
        };
        RepeatPlan {
            mode,
            performances: count,
            base_shift,
            size_step,
        }
    }

    /// Offsets of random repetitions in the plane of the notated ellipse (the frontal plane
    /// when none), seeded.
    fn random_offsets(&mut self, count: u32, repetition: &Repetition) -> Vec<Vec3> {
        let face = clock_face(Vec3::Z);
        let (long, short) = match repetition.ellipse_direction {
            Some(d) => {
                let long = ellipse_axis(face, d);
                (long, long.cross(Vec3::Z).normalize_or(face.0))
            }
            None => (face.1, face.0),
        };
        let spread = self.sizes.straight(None) * RANDOM_SPREAD_FACTOR;
        (1..count)
            .map(|_| {
                let a = self.random.signed();
                let b = self.random.signed() * 0.5;
                (long * a + short * b) * spread * self.world_axes
            })
            .collect()
    }
}

/// The repetition applied to both hands (the other hand's base shift mirrored).
fn apply(body: HandsTrack, plan: &RepeatPlan, mirror: Vec3) -> HandsTrack {
    let nondominant = body.nondominant.map(|track| {
        let mirrored_plan =
            match Track::Repeat(Box::new(Track::hold(0.0)), plan.clone()).mirrored(mirror) {
                Track::Repeat(_, p) => p,
                _ => plan.clone(),
            };
        Track::Repeat(Box::new(track), mirrored_plan)
    });
    HandsTrack {
        dominant: Track::Repeat(Box::new(body.dominant), plan.clone()),
        nondominant,
    }
}
