//! Durations: every timing constant of the performer, with its source, and how the
//! notation's manner and the SiGML timing attributes change them. The incumbent's constants
//! (`incumbent-defaults.md`) are the baseline; `docs/synthesis.md` "Performer" lists where
//! these differ and why.

use crate::phonology::defaults::duration_factor;
use crate::phonology::motion::{Manner, Size, Timing};

/// Rest before the first sign starts (s): the viewer sees the avatar settled before it
/// signs (my choice; the incumbent starts moving at frame 0).
pub const START_PAUSE: f32 = 0.2;
/// Fixed part of a transition between postures (s): avatars-animation.md §3.7's suggested
/// 0.15 s + 0.4 s/m, which viewers prefer over the incumbent's constant `STD_MOVE` 0.27 s
/// because long transitions get more time (Al-khazraji et al. 2020: slower transitions).
pub const TRANSITION_BASE: f32 = 0.15;
/// Transition time per metre travelled by the wrist (s/m), see [`TRANSITION_BASE`].
pub const TRANSITION_PER_METRE: f32 = 0.4;
/// Shortest transition (s): the incumbent's `STD_MOVE` 0.27 s less its 0.15 s inter-sign gap
/// would leave 0.12 s; 0.2 s keeps a handshape change readable (Hwang 2011: ~250 ms windows).
pub const MIN_TRANSITION: f32 = 0.2;
/// Longest transition (s): even a reach across the whole signing space is done in 0.6 s.
pub const MAX_TRANSITION: f32 = 0.6;
/// The relaxation to rest at the end is this much slower than a transition (SignON's 0.5 s
/// relax against its 0.3 s posture change).
pub const TO_REST_FACTOR: f32 = 1.5;
/// Rest held after the hands arrive at rest (s), so the last frames are still.
pub const END_PAUSE: f32 = 0.3;
/// Hold at a sign's initial posture before its movement (s): 0.1 s, the low end of the
/// 0.1–0.2 s holds of avatars-animation.md §3.7.
pub const INITIAL_HOLD: f32 = 0.1;
/// Hold at the end of a sign's movement (s): a final hold lengthens the syllable (Wilbur &
/// Nolen 1986); 0.15 s, mid-range of §3.7.
pub const FINAL_HOLD: f32 = 0.15;
/// A plain straight movement (s): Wilbur & Nolen's mean ASL syllable, 294 ms; SignON 0.3 s.
/// (The incumbent's `STD_MOVE` is 0.27 s.)
pub const STRAIGHT_STROKE: f32 = 0.3;
/// Duration factor of small and big movements: a 4× longer path takes only about 1.5× the
/// time (Fitts-like scaling; my estimate, the incumbent scales curves 1.05 / 1.2).
pub const SIZE_DURATION: [f32; 2] = [0.8, 1.25];
/// An arc takes this much longer than the straight movement (the incumbent's medium curve).
pub const CURVE_FACTOR: f32 = 1.1;
/// One full circle (s): SignON's 0.5 s circular motion (the incumbent: 1.5 × 0.27 = 0.405 s).
pub const CIRCLE_REVOLUTION: f32 = 0.5;
/// A partial circle takes at least this fraction of a full one (a quarter circle still
/// needs its acceleration and deceleration).
pub const MIN_ARC_FRACTION: f32 = 0.4;
/// Waves or zigzags in a wavy/zigzag movement: the incumbent's 3 repetitions.
pub const WAVE_CYCLES: f32 = 3.0;
/// A wavy or zigzag movement (s): the incumbent's 3.5 × 0.27 = 0.95 s, shortened to 0.8 s
/// because its three waves ride on one stroke rather than three moves.
pub const WAVE_STROKE: f32 = 0.8;
/// A wrist movement (one nod, swing, twist or stir), s (my estimate, a syllable and a third).
pub const WRIST_STROKE: f32 = 0.4;
/// Finger play (two ripples), s (my estimate: about 3 Hz per finger, as observed wiggles).
pub const FINGER_PLAY_STROKE: f32 = 0.6;
/// A change of handshape or orientation in place (s): SignON's 0.3 s posture change.
pub const REPLACEMENT_STROKE: f32 = 0.3;
/// Repetitions after the first take this fraction of its time: repeated signs are 12 %
/// shorter (Huenerfauth 2008); 0.85 rather than the incumbent's 0.6, which reads as hurried.
pub const REPEAT_FACTOR: f32 = 0.85;
/// A return move between repetitions from the start: the incumbent's 0.7 of a transition.
pub const RETURN_FACTOR: f32 = 0.7;
/// `hamfast`: ×0.7 (avatars-animation.md §3.7).
pub const FAST_FACTOR: f32 = 0.7;
/// `hamslow`: ×1.4 (§3.7).
pub const SLOW_FACTOR: f32 = 1.4;
/// `hamtense`: ×1.25, a tense movement is slower and held (my estimate).
pub const TENSE_FACTOR: f32 = 1.25;
/// `hamrest` / `hamtense`: extra hold after the movement (s) (my estimate).
pub const MANNER_HOLD: f32 = 0.15;
/// The handshape completes its change at this fraction of the movement to a posture: the
/// incumbent's "handshape leads the movement by 0.8".
pub const HANDSHAPE_LEAD: f32 = 0.8;
/// Shortest stroke the planner produces (s): one frame at 60 fps; a zero duration would
/// leave a stroke without time to happen.
pub const MIN_STROKE: f32 = 1.0 / 60.0;
/// Longest stroke accepted from a file's `duration=` (s): a typo such as 300 must not freeze
/// the editor's preview for minutes.
pub const MAX_STROKE: f32 = 10.0;

/// Duration of a transition over `distance` metres.
pub fn transition(distance: f32) -> f32 {
    let d = if distance.is_finite() {
        distance.max(0.0)
    } else {
        0.0
    };
    (TRANSITION_BASE + TRANSITION_PER_METRE * d).clamp(MIN_TRANSITION, MAX_TRANSITION)
}

/// The size factor of a stroke's duration.
pub fn size_factor(size: Option<Size>) -> f32 {
    match size {
        None => 1.0,
        Some(Size::Small) => SIZE_DURATION[0],
        Some(Size::Big) => SIZE_DURATION[1],
    }
}

/// The manner factor of a stroke's duration.
pub fn manner_factor(manner: &Manner) -> f32 {
    let mut f = 1.0;
    if manner.fast {
        f *= FAST_FACTOR;
    }
    if manner.slow {
        f *= SLOW_FACTOR;
    }
    if manner.tense {
        f *= TENSE_FACTOR;
    }
    f
}

/// A default duration after the notation's own timing: `duration=` replaces it, `speed=` and
/// `timescale=` stretch it (SiGML DTD: duration × timescale / speed). The result is within
/// [`MIN_STROKE`, `MAX_STROKE`].
pub fn with_timing(default: f32, timing: &Timing) -> f32 {
    let base = match timing.duration {
        Some(d) if d.is_finite() && d > 0.0 => d as f32,
        _ => default,
    };
    let factor = duration_factor(timing) as f32;
    let value = base
        * if factor.is_finite() && factor > 0.0 {
            factor
        } else {
            1.0
        };
    clamp_stroke(value)
}

/// A duration kept within [`MIN_STROKE`, `MAX_STROKE`] (NaN → the minimum).
pub fn clamp_stroke(value: f32) -> f32 {
    if value.is_nan() {
        MIN_STROKE
    } else {
        value.clamp(MIN_STROKE, MAX_STROKE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transitions_grow_with_distance_within_bounds() {
        assert_eq!(transition(0.0), MIN_TRANSITION);
        assert!((transition(0.3) - 0.27).abs() < 1e-6);
        assert_eq!(transition(5.0), MAX_TRANSITION);
        assert_eq!(transition(f32::NAN), MIN_TRANSITION);
    }

    #[test]
    fn sigml_timing_is_honoured_and_bounded() {
        let t = Timing {
            duration: Some(0.5),
            speed: Some(2.0),
            timescale: None,
        };
        assert!((with_timing(0.3, &t) - 0.25).abs() < 1e-6);
        let silly = Timing {
            duration: Some(300.0),
            ..Timing::default()
        };
        assert_eq!(with_timing(0.3, &silly), MAX_STROKE);
        assert_eq!(with_timing(0.3, &Timing::default()), 0.3);
    }
}
