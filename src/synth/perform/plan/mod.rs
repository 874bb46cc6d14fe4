//! Planning: a sign's motion tree → one [`Track`] per hand. Leaves (straight, circular,
//! wrist, finger movements) become strokes sized to the avatar ([`leaf`]); composites become
//! sequences, parallels, splits and goals ([`compose`]); repetitions and alternation are
//! planned in [`repeat`]. Whatever the performer cannot do is reported as `Unsupported`,
//! never dropped silently.

mod compose;
mod leaf;
mod repeat;

use glam::Vec3;

use super::goal::{HandNow, PostureSource};
use super::random::SplitMix64;
use super::sizes::Sizes;
use super::track::Track;
use crate::notation::Span;
use crate::phonology::{Motion, SignFlags};
use crate::synth::WarningKind;

/// A problem found while planning, located on the notation when the span is known.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanWarning {
    /// Kind.
    pub kind: WarningKind,
    /// The symbols concerned.
    pub span: Option<Span>,
    /// In the transcriber's terms.
    pub message: String,
}

/// The tracks of both hands for one motion.
#[derive(Clone, Debug, PartialEq)]
pub struct HandsTrack {
    /// The hand performing the sign (the dominant hand of a two-handed sign).
    pub dominant: Track,
    /// The other hand, when the motion moves it.
    pub nondominant: Option<Track>,
}

impl HandsTrack {
    /// The dominant hand only.
    pub fn one(track: Track) -> HandsTrack {
        HandsTrack {
            dominant: track,
            nondominant: None,
        }
    }
}

/// Everything planning needs.
pub struct Planner<'a> {
    /// Movement sizes of the avatar.
    pub sizes: Sizes,
    /// The sign's flags.
    pub flags: SignFlags,
    /// Resolves target postures.
    pub source: &'a mut dyn PostureSource,
    /// The hands' references when the sign's movement starts (dominant first).
    pub now: [HandNow; 2],
    /// Multiplies every world direction of the dominant hand: (−1, 1, 1) mirrors the whole
    /// sign for a left-handed signer.
    pub world_axes: Vec3,
    /// Spans of the motion tree's nodes in pre-order, when known.
    pub spans: &'a [Span],
    /// Next pre-order index into `spans`.
    pub next_span: usize,
    /// Seeded randomness (random repetitions).
    pub random: &'a mut SplitMix64,
    /// Problems found.
    pub warnings: Vec<PlanWarning>,
}

impl Planner<'_> {
    /// Plan `motion` for both hands.
    pub fn plan(&mut self, motion: &Motion) -> HandsTrack {
        let span = self.take_span();
        compose::plan_motion(self, motion, span)
    }

    /// The span of the next motion node in pre-order.
    fn take_span(&mut self) -> Option<Span> {
        let span = self.spans.get(self.next_span).copied();
        self.next_span += 1;
        span
    }

    /// Report something the performer cannot do.
    fn unsupported(&mut self, span: Option<Span>, message: impl Into<String>) {
        self.warnings.push(PlanWarning {
            kind: WarningKind::Unsupported,
            span,
            message: message.into(),
        });
    }

    /// Mirror axes for the other hand of a symmetric sign: left/right under `lr_symm` (unless
    /// the motion is in real space), up/down and out/in under `ud_symm` / `oi_symm`.
    fn mirror_axes(&self, absolute: bool) -> Vec3 {
        let f = &self.flags;
        Vec3::new(
            if f.lr_symm && !f.realspace && !absolute {
                -1.0
            } else {
                1.0
            },
            if f.ud_symm { -1.0 } else { 1.0 },
            if f.oi_symm { -1.0 } else { 1.0 },
        )
    }
}
