//! What the caller asks of a performance: the signs (with where they came from in the
//! notation) and the options.

use crate::phonology::{SignSpans, SignSpec};
use crate::synth::Side;

/// Frame rate when none is asked for: the incumbent's 30 fps.
pub const DEFAULT_FPS: f32 = 30.0;
/// Lowest frame rate accepted; lower rates are raised to it (one frame per second would not
/// show a movement at all).
pub const MIN_FPS: f32 = 5.0;
/// Highest frame rate accepted (a typo such as 30000 must not allocate millions of poses).
pub const MAX_FPS: f32 = 1000.0;
/// Slowest and fastest global speed factors accepted.
pub const SPEED_RANGE: [f32; 2] = [0.1, 10.0];

/// One sign to perform.
#[derive(Clone, Debug, PartialEq)]
pub struct SignInput {
    /// The sign.
    pub spec: SignSpec,
    /// Where its parts are in the HamNoSys it was lowered from (one per sign of the parse, a
    /// compound's parts in order); empty when it came from gestural SiGML.
    pub spans: Vec<SignSpans>,
}

impl SignInput {
    /// A sign with no notation behind it (gestural SiGML, the lexicon).
    pub fn unlocated(spec: SignSpec) -> SignInput {
        SignInput {
            spec,
            spans: Vec::new(),
        }
    }
}

/// How to perform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerformOptions {
    /// Frames per second.
    pub fps: f32,
    /// Breathing, sway and head drift on top of the signing.
    pub ambient: bool,
    /// Seed of the ambient motion and of random repetitions: the same seed, the same frames.
    pub seed: u64,
    /// The signer's dominant hand; HamNoSys is written for a right-handed signer, so a
    /// left-handed performance mirrors every sign.
    pub dominant: Side,
    /// Global speed factor (2 = twice as fast).
    pub speed: f32,
}

impl Default for PerformOptions {
    fn default() -> Self {
        PerformOptions {
            fps: DEFAULT_FPS,
            ambient: true,
            seed: 0,
            dominant: Side::Right,
            speed: 1.0,
        }
    }
}

impl PerformOptions {
    /// The frame rate actually used: finite and within [`MIN_FPS`, `MAX_FPS`].
    pub fn frame_rate(&self) -> f32 {
        if self.fps.is_finite() {
            self.fps.clamp(MIN_FPS, MAX_FPS)
        } else {
            DEFAULT_FPS
        }
    }

    /// The speed factor actually used.
    pub fn speed_factor(&self) -> f32 {
        if self.speed.is_finite() && self.speed > 0.0 {
            self.speed.clamp(SPEED_RANGE[0], SPEED_RANGE[1])
        } else {
            1.0
        }
    }
}
