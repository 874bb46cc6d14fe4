//! The dominant hand's path bent round the other hand. Two hands sent to one place (NGT
//! WELKOM's both hands close at the left of the chest) or crossing on their ways (SCHRIJFTOLK,
//! TOLK) went through each other, up to the two palms' whole thickness. A signer's hands do
//! not: the moving hand passes over or beside the other.
//!
//! Pushing the hand out frame by frame, as the body's keep-outs do (`clearance.rs`), kinks its
//! path wherever it meets the other palm, and hands meet fast: a fist striking down past the
//! base hand (VERSLAAN) goes from clear to 11 mm deep in one frame at 60 fps, and the kink
//! made 66 NGT movements jerkier (LDLJ worse by up to 5). The other hand is run through all
//! its frames first (`hand_run.rs`), so the push is planned instead: at every frame, the
//! move that takes the dominant hand's planned palm out of the other's palm as shown to the
//! depth that the moments the notation puts the hands together allow
//! (`HandClearance::apart`); then each frame takes the largest of those moves near it,
//! faded by a smooth window of ±[`EASE`], along their weighted mean direction. The hand
//! starts to give way before it reaches the other palm and comes back after, with a
//! continuous slope. The window closes on the hands' target moments, so a target is placed
//! as planned. What the plan misses (the dominant hand shown elsewhere than planned, when
//! its wrist cannot turn it as planned) the frame's own push still takes out.

use glam::Vec3;

use super::clearance::HandClearance;
use super::reference::HandRef;
use crate::synth::head_zone::HandAt;

/// Half the window over which a move away from the other hand is eased in and out (s):
/// about half a transition, so the hand's path bends rather than jumps.
pub const EASE: f32 = 0.15;

/// The dominant hand's planned moves away from the other hand, one per frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Apart {
    /// Empty when the hands never meet.
    moves: Vec<Vec3>,
}

impl Apart {
    /// The moves for the hand kept by `clearance` whose channels are at `own` in each frame
    /// (at `fps`), the other hand shown at `other` (none: not yet posed); the window closes
    /// on the moments `targets` the hands are to be placed as planned.
    pub fn plan(
        clearance: &HandClearance,
        own: &[HandRef],
        other: &[Option<HandAt>],
        targets: &[f32],
        fps: f32,
    ) -> Apart {
        let frames = other.len();
        let pushes: Vec<Vec3> = other
            .iter()
            .enumerate()
            .map(|(frame, other)| {
                let Some(other) = other else {
                    return Vec3::ZERO;
                };
                let t = frame as f32 / fps;
                let planned = HandAt {
                    wrist: own[frame].wrist,
                    rotation: own[frame].rotation,
                };
                clearance.apart(t, &planned, other)
            })
            .collect();
        if pushes.iter().all(|push| *push == Vec3::ZERO) {
            return Apart::default();
        }
        let moves: Vec<Vec3> = (0..frames)
            .map(|frame| {
                // A target moment is placed as planned: the window closes on it.
                let t = frame as f32 / fps;
                let to_target = targets.iter().map(|&m| (m - t).abs()).fold(EASE, f32::min);
                let window = to_target * fps;
                if window < 1.0 {
                    return pushes[frame];
                }
                let reach = window.ceil() as usize;
                let near = frame.saturating_sub(reach)..(frame + reach + 1).min(frames);
                let (mut size, mut direction) = (0.0f32, Vec3::ZERO);
                for (j, push) in pushes[near.clone()].iter().enumerate() {
                    let offset = (near.start + j).abs_diff(frame) as f32;
                    let w = fade(offset / window);
                    size = size.max(push.length() * w);
                    direction += *push * w;
                }
                direction.normalize_or_zero() * size
            })
            .collect();
        Apart { moves }
    }

    /// The move at `frame` (zero past the plan or where the hands do not meet).
    pub fn at(&self, frame: usize) -> Vec3 {
        self.moves.get(frame).copied().unwrap_or(Vec3::ZERO)
    }
}

/// A smooth window: 1 at 0, 0 from ±1, cos² between (its slope is 0 at both ends).
fn fade(x: f32) -> f32 {
    if x.abs() >= 1.0 {
        0.0
    } else {
        (x * std::f32::consts::FRAC_PI_2).cos().powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_is_smooth_and_ends_at_zero() {
        assert_eq!(fade(0.0), 1.0);
        assert!((fade(0.5) - 0.5).abs() < 1e-6);
        assert_eq!(fade(1.0), 0.0);
        assert_eq!(fade(-1.5), 0.0);
        // The slope near both ends is flat.
        assert!(1.0 - fade(0.01) < 1e-3);
        assert!(fade(0.99) < 1e-3);
    }
}
