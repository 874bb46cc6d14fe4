//! Smoothness of the hands' paths (§5 item 10): LDLJ of the wrist path over a span of frames.

use glam::Vec3;

use super::tolerances::MIN_SMOOTHNESS_EXCURSION;
use crate::avatar::Side;
use crate::metrics::jerk::{JerkNormalisation, log_dimensionless_jerk};

/// Peak-speed normalisation: defined for return paths and circles as well as point-to-point
/// moves (a minimum-jerk move scores −5.32; more negative is less smooth).
pub const JERK_NORMALISATION: JerkNormalisation = JerkNormalisation::PeakSpeed;

/// LDLJ of one hand over one span.
#[derive(Clone, Debug, PartialEq)]
pub struct Smoothness {
    /// Which hand.
    pub side: Side,
    /// Span start (s).
    pub start: f32,
    /// Span end (s).
    pub end: f32,
    /// The wrist's largest distance from where it was at the start (m).
    pub excursion: f32,
    /// LDLJ (peak-speed form); `None` when the hand holds still (excursion below
    /// [`MIN_SMOOTHNESS_EXCURSION`]) or the span has fewer than four frames.
    pub ldlj: Option<f32>,
}

/// The smoothness of `path` (wrist positions sampled every `dt` s) between `start` and `end`.
pub fn smoothness(side: Side, start: f32, end: f32, path: &[Vec3], dt: f32) -> Smoothness {
    let excursion = path.first().map_or(0.0, |&first| {
        path.iter().map(|p| p.distance(first)).fold(0.0, f32::max)
    });
    let ldlj = if excursion < MIN_SMOOTHNESS_EXCURSION {
        None
    } else {
        log_dimensionless_jerk(path, dt, JERK_NORMALISATION)
            .ok()
            .filter(|value| value.is_finite())
    };
    Smoothness {
        side,
        start,
        end,
        excursion,
        ldlj,
    }
}
