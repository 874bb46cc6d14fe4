//! The motion tree: what the hands do after the initial posture. Leaves are the HamNoSys
//! movement classes; composites combine them in parallel, in sequence, split between the
//! hands, towards a target posture, or repeated.

use super::direction::{Direction, EllipseDirection, PlaneDirection};
use super::hand::{Digits, HandConfig};
use super::keyword::keyword_enum;
use super::location::Location;
use super::posture::Posture;
use super::unknown::UnknownAttributes;

keyword_enum! {
    /// Movement size relative to the default (`size`, `curve_size`, …; HamNoSys `hamsmallmod`
    /// / `hamlargemod`).
    pub enum Size {
        /// Smaller than usual.
        Small = "small",
        /// Larger than usual.
        Big = "big",
    }
}

keyword_enum! {
    /// A size that grows or shrinks during the movement (`*_incrdecr`; HamNoSys
    /// `hamincreasing` / `hamdecreasing`).
    pub enum SizeChange {
        /// Getting larger.
        Increasing = "increasing",
        /// Getting smaller.
        Decreasing = "decreasing",
    }
}

keyword_enum! {
    /// A path that oscillates sideways (`zigzag_style`).
    pub enum ZigzagStyle {
        /// `hamzigzag`: sharp turns.
        Zigzag = "zigzag",
        /// `hamwavy`: smooth waves.
        Wavy = "wavy",
    }
}

keyword_enum! {
    /// Movements of the wrist alone (`wristmotion motion=`).
    pub enum WristMove {
        /// `hamnodding`
        Nodding = "nodding",
        /// `hamswinging`
        Swinging = "swinging",
        /// `hamtwisting`
        Twisting = "twisting",
        /// `hamstircw`: stirring clockwise.
        StirClockwise = "stircw",
        /// `hamstirccw`: stirring counter-clockwise.
        StirCounterClockwise = "stirccw",
    }
}

keyword_enum! {
    /// The obsolete crossing movements (`crossmotion cross=`).
    pub enum CrossKind {
        /// `hammovecross`
        Plus = "plus",
        /// `hammovex`
        X = "x",
    }
}

keyword_enum! {
    /// How a movement is repeated (`repetition`, `second_repetition`).
    pub enum RepetitionKind {
        /// `hamrepeatfromstart`: once more from the start.
        FromStart = "fromstart",
        /// `hamrepeatfromstartseveral`: several times from the start.
        FromStartSeveral = "fromstart_several",
        /// Back and forth and back.
        ToFroTo = "tofroto",
        /// Random repetitions in a plane.
        ManyRandom = "manyrandom",
        /// `hamrepeatcontinue`: continuing from where it ended.
        Continue = "continue",
        /// `hamrepeatcontinueseveral`: continuing several times.
        ContinueSeveral = "continue_several",
        /// `hamrepeatreverse`: back the way it came.
        Reverse = "reverse",
        /// Hands exchange roles.
        Swap = "swap",
    }
}

/// Timing a SiGML element may override: `duration` (seconds), `speed` (factor) and
/// `timescale` (factor); effective duration = duration × timescale / speed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timing {
    /// Duration in seconds; `None` = the synthesizer's default for the movement.
    pub duration: Option<f64>,
    /// Speed factor; `None` = 1.
    pub speed: Option<f64>,
    /// Time-scale factor; `None` = 1.
    pub timescale: Option<f64>,
}

/// Manner flags (HamNoSys `hamfast`, `hamslow`, `hamtense`, `hamrest`, `hamhalt`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Manner {
    /// Quicker than usual.
    pub fast: bool,
    /// Slower than usual.
    pub slow: bool,
    /// With tension.
    pub tense: bool,
    /// Ending with a rest (relaxed stop).
    pub rest: bool,
    /// Ending with a sudden stop.
    pub halt: bool,
}

/// What every motion element may say besides its kind.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionCommon {
    /// Duration, speed and time scale.
    pub timing: Timing,
    /// Manner flags.
    pub manner: Manner,
    /// Bouncing movement.
    pub bouncing: bool,
    /// Fused with its neighbours into one movement (HamNoSys fusion brackets).
    pub fused: bool,
    /// The hands alternate (out of phase) during this movement.
    pub alternating: bool,
    /// Second alternation (HamNoSys: `hamalternatingmotion` twice).
    pub second_alternating: bool,
    /// Directions are absolute, not mirrored for the non-dominant hand.
    pub abs_motion: bool,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// A path that oscillates (`zigzag_*` attributes of directed and circular motions).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Zigzag {
    /// Zigzag or wavy; `None` = a plain path.
    pub style: Option<ZigzagStyle>,
    /// Size of the oscillation.
    pub size: Option<Size>,
    /// The oscillation grows or shrinks.
    pub change: Option<SizeChange>,
    /// Size of that change.
    pub change_size: Option<Size>,
}

/// A straight or arced movement (`directedmotion`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DirectedMotion {
    /// Direction of travel; `None` only for a file that omits it.
    pub direction: Option<Direction>,
    /// Distance relative to the default.
    pub size: Option<Size>,
    /// Second direction: between the two.
    pub second_direction: Option<Direction>,
    /// Size of the second direction.
    pub second_size: Option<Size>,
    /// The path bulges towards this side (HamNoSys arcs).
    pub curve: Option<PlaneDirection>,
    /// Size of the bulge.
    pub curve_size: Option<Size>,
    /// Zigzag or wavy path.
    pub zigzag: Zigzag,
    /// The path is an ellipse with this long axis.
    pub ellipse_direction: Option<EllipseDirection>,
    /// Tag the end location for later co-reference.
    pub define_name: Option<String>,
    /// A location touched (brushed) on the way.
    pub brushing: Option<Box<Location>>,
}

/// A circular movement (`circularmotion`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CircularMotion {
    /// Axis the hand circles around; `None` only for a file that omits it.
    pub axis: Option<Direction>,
    /// Second axis: between the two.
    pub second_axis: Option<Direction>,
    /// Radius relative to the default.
    pub size: Option<Size>,
    /// Clock position where the circle starts; `None` = the default start (see defaults).
    pub start: Option<PlaneDirection>,
    /// Clock position where it ends; `None` = a full circle back to the start.
    pub end: Option<PlaneDirection>,
    /// One extra full revolution (`hamclockfull`).
    pub clock_plus: bool,
    /// A second extra revolution.
    pub second_clock_plus: bool,
    /// The circle is an ellipse with this long axis.
    pub ellipse_direction: Option<EllipseDirection>,
    /// Size of the ellipse's eccentricity.
    pub ellipse_size: Option<Size>,
    /// Zigzag or wavy path.
    pub zigzag: Zigzag,
    /// The radius grows or shrinks (a spiral).
    pub size_change: Option<SizeChange>,
    /// Size of that change.
    pub size_change_size: Option<Size>,
    /// Tag the end location for later co-reference.
    pub define_name: Option<String>,
    /// A location touched (brushed) on the way.
    pub brushing: Option<Box<Location>>,
}

/// How a repeated motion is repeated (`rpt_motion` attributes).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Repetition {
    /// Kind of repetition; `None` only for a file that omits it.
    pub kind: Option<RepetitionKind>,
    /// A second repetition symbol.
    pub second_kind: Option<RepetitionKind>,
    /// Each repetition is larger/smaller.
    pub size_change: Option<SizeChange>,
    /// Size of that change.
    pub size_change_size: Option<Size>,
    /// The starting point moves in this direction between repetitions.
    pub base_shift: Option<Direction>,
    /// Distance of the base shift.
    pub base_shift_size: Option<Size>,
    /// The base shift grows or shrinks.
    pub base_shift_change: Option<SizeChange>,
    /// Size of that change.
    pub base_shift_change_size: Option<Size>,
    /// The number of repetitions is approximate (HamNoSys `hametc`).
    pub approx: bool,
    /// Random repetitions lie in an ellipse with this long axis.
    pub ellipse_direction: Option<EllipseDirection>,
}

/// One node of the motion tree.
#[derive(Clone, Debug, PartialEq)]
pub enum MotionKind {
    /// Straight or arced path.
    Directed(DirectedMotion),
    /// Circle, arc of a circle, or spiral.
    Circular(CircularMotion),
    /// Wrist movement.
    Wrist {
        /// Which wrist movement.
        motion: Option<WristMove>,
        /// Its size.
        size: Option<Size>,
    },
    /// Fingers wiggle (`fingerplay`); `None` = all selected fingers.
    FingerPlay(Option<Digits>),
    /// Obsolete crossing movement.
    Cross(Option<CrossKind>),
    /// The movement consists of changing to the target posture (only inside a target).
    ChangePosture,
    /// No movement (a placeholder, e.g. the idle hand of a split).
    NoMotion,
    /// Motions performed at the same time (`par_motion`).
    Parallel(Vec<Motion>),
    /// Motions one after the other (`seq_motion`).
    Sequence(Vec<Motion>),
    /// The dominant hand does the first, the non-dominant the second (`split_motion`).
    Split(Box<(Motion, Motion)>),
    /// A motion ending in a target posture (`tgt_motion`). The motion is `None` when a file
    /// gives only the target (the NGT lexicon does, with the motion commented out): the hands
    /// move to the posture by the most direct path.
    Target(Option<Box<Motion>>, Posture),
    /// A repeated motion (`rpt_motion`).
    Repeat(Box<Motion>, Repetition),
    /// A motion of another articulator (`nonman_motion`): the configuration names it.
    NonManual(HandConfig, Box<Motion>),
}

/// A motion with its timing and manner.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// What moves how.
    pub kind: MotionKind,
    /// Timing, manner and flags.
    pub common: MotionCommon,
}

impl Motion {
    /// A motion with no timing or manner of its own.
    pub fn plain(kind: MotionKind) -> Motion {
        Motion {
            kind,
            common: MotionCommon::default(),
        }
    }
}
