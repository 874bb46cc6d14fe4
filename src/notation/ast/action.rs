//! Actions: movements with their modifiers and targets, groups (simultaneous, sequential,
//! fused), per-hand splits, non-manual articulator units and repetitions.

use super::Leaf;
use super::hand::{ExtendedFinger, Handshape, Palm};
use super::location::{CorefMark, Location, Location2, Site};
use crate::notation::diagnostic::Span;
use crate::notation::values::{
    CrossMotion, Digit, Direction, EllipseDirection, Manner, Repeat, Size, SizeChange, WristMotion,
    ZigzagStyle,
};

/// One action of a sign with its optional repetition.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Action {
    /// All of it, repetition included.
    pub span: Span,
    /// What happens.
    pub kind: ActionKind,
    /// Where the hands end up: a location written after the movement (or group).
    pub target: Option<Target>,
    /// How it repeats.
    pub repetition: Option<Repetition>,
}

/// What an action does.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ActionKind {
    /// An elementary movement.
    Motion(Box<Motion>),
    /// `( a b … )`: at the same time.
    Simultaneous(Group),
    /// `[ a b … ]`: one after the other.
    Sequential(Group),
    /// `hamfusionbegin a b … hamfusionend`: fused into one movement.
    Fusion(Group),
    /// `[ site action ]`: a body or arm articulator performs the action.
    NonManual(Box<NonManual>),
    /// `( dominant actions + non-dominant actions ) [target]`.
    Split(Box<SplitAction>),
}

/// A bracketed group of actions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Group {
    /// From the opening to the closing bracket.
    pub span: Span,
    /// The actions inside (at least one).
    pub actions: Vec<Action>,
}

/// `[ site action ]`: a non-manual articulator (shoulder, head, …) and what it does.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NonManual {
    /// From `hamseqbegin` to `hamseqend`.
    pub span: Span,
    /// The articulator.
    pub articulator: Site,
    /// Its action.
    pub action: Action,
}

/// Different actions for the two hands; a two-handed target after the closing bracket is
/// the enclosing [`Action`]'s target.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitAction {
    /// From `hamparbegin` to `hamparend`.
    pub span: Span,
    /// The dominant hand's actions.
    pub dominant: Vec<Action>,
    /// The `hamplus` symbol.
    pub plus: Span,
    /// The non-dominant hand's actions.
    pub nondominant: Vec<Action>,
}

/// Where a movement ends: a location (for one hand, both, or the hands relative to each
/// other).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Target {
    /// The location and its optional size.
    pub span: Span,
    /// The location.
    pub location: Location2,
    /// `hamlargemod` after a one-hand location: a large movement to it.
    pub large: Option<Span>,
}

/// One elementary movement (`act0` other than groups) with its modifiers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Motion {
    /// All of it.
    pub span: Span,
    /// The movement.
    pub kind: MotionKind,
    /// `[ hambrushing location ]`: brushing contact on the way.
    pub brushing: Option<Brushing>,
    /// `DIGIT hamcoreftag`: the end location is tagged for later reference.
    pub tag: Option<CorefMark>,
    /// Manner symbols in writing order.
    pub manner: Vec<Leaf<Manner>>,
    /// `hamlargemod` after the manner symbols.
    pub manner_large: Option<Span>,
}

/// The kinds of elementary movement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MotionKind {
    /// `hamnomotion`: no movement (e.g. the idle hand of a split).
    NoMotion(Span),
    /// A straight movement.
    Straight(Straight),
    /// A circular movement.
    Circle(Circle),
    /// An obsolete crossing movement.
    Cross {
        /// The symbol.
        motion: Leaf<CrossMotion>,
        /// Its size.
        size: Option<Leaf<Size>>,
    },
    /// A wrist movement.
    Wrist {
        /// The symbol.
        motion: Leaf<WristMotion>,
        /// Its size.
        size: Option<Leaf<Size>>,
    },
    /// A change of handshape and/or orientation.
    Replacement(Box<Replacement>),
    /// Finger play, of the given digits when written as `[ digits hamfingerplay ]`.
    FingerPlay {
        /// All of it.
        span: Span,
        /// The digits that play (empty: all).
        digits: Vec<Leaf<Digit>>,
    },
}

/// A straight movement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Straight {
    /// All of it.
    pub span: Span,
    /// Its direction.
    pub direction: Leaf<Direction>,
    /// `hambetween` and a second direction.
    pub between: Option<super::Between<Leaf<Direction>>>,
    /// Size of the movement.
    pub size: Option<Leaf<Size>>,
    /// Arc or zigzag/wavy path.
    pub path: Option<PathShape>,
}

/// The shape of a straight movement's path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathShape {
    /// Curved: one or two arc symbols and the arc's size.
    Arc {
        /// The arcs (one or two).
        arcs: Vec<Leaf<Direction>>,
        /// Size of the curve.
        size: Option<Leaf<Size>>,
    },
    /// Wavy or zigzag.
    Zigzag {
        /// Which.
        style: Leaf<ZigzagStyle>,
        /// Its amplitude.
        size: Option<Leaf<Size>>,
        /// Plane of the waves.
        ellipse: Option<Leaf<EllipseDirection>>,
        /// Growing or shrinking waves.
        size_change: Option<SizeChangeSpec>,
    },
}

/// `SIZECHG [SIZE]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SizeChangeSpec {
    /// Both symbols.
    pub span: Span,
    /// Growing or shrinking.
    pub change: Leaf<SizeChange>,
    /// By how much.
    pub size: Option<Leaf<Size>>,
}

/// A circular movement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Circle {
    /// All of it.
    pub span: Span,
    /// The axis of the circle.
    pub axis: Leaf<Direction>,
    /// `hambetween` and a second axis.
    pub between: Option<super::Between<Leaf<Direction>>>,
    /// Size.
    pub size: Option<Leaf<Size>>,
    /// Start, extra revolutions and end.
    pub revolutions: Option<Revolutions>,
    /// Flattening into an ellipse and its size.
    pub ellipse: Option<EllipseSpec>,
    /// Growing or shrinking.
    pub size_change: Option<SizeChangeSpec>,
}

/// Clock positions and full revolutions of a circle.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Revolutions {
    /// All of it.
    pub span: Span,
    /// Start clock position.
    pub start: Option<Leaf<Direction>>,
    /// `hamclockfull` symbols (0–2): extra revolutions (gestural `clockplus`).
    pub full: Vec<Span>,
    /// End clock position.
    pub end: Option<Leaf<Direction>>,
}

/// `ELLIPSE [SIZE]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EllipseSpec {
    /// Both symbols.
    pub span: Span,
    /// The plane.
    pub direction: Leaf<EllipseDirection>,
    /// How flat.
    pub size: Option<Leaf<Size>>,
}

/// `hamreplace`: the hand changes to a new shape and/or orientation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Replacement {
    /// All of it.
    pub span: Span,
    /// The `hamreplace` symbol.
    pub marker: Span,
    /// Growing or shrinking during the change.
    pub size_change: Option<Leaf<SizeChange>>,
    /// The new handshape.
    pub shape: Option<Handshape>,
    /// The new orientation.
    pub orientation: Option<ReplacementOrientation>,
}

/// The orientation tail of a replacement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReplacementOrientation {
    /// The same for both hands (or the only hand).
    Both(Box<OrientationChange>),
    /// `( change + change-or-nomotion )`.
    Split(Box<SplitOrientationChange>),
}

/// `( change + change-or-nomotion )` in a replacement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitOrientationChange {
    /// Brackets included.
    pub span: Span,
    /// The dominant hand's new orientation.
    pub dominant: OrientationChange,
    /// The `hamplus` symbol.
    pub plus: Span,
    /// The non-dominant hand's new orientation; `None` when it is `hamnomotion` (unchanged).
    pub nondominant: Option<OrientationChange>,
    /// The `hamnomotion` symbol when the non-dominant hand does not change.
    pub nondominant_unchanged: Option<Span>,
}

/// A new extended-finger direction and/or palm orientation (at least one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OrientationChange {
    /// All of it.
    pub span: Span,
    /// New extended-finger direction.
    pub extended: Option<ExtendedFinger>,
    /// New palm orientation.
    pub palm: Option<Palm>,
}

/// `[ hambrushing location ]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Brushing {
    /// From `hamseqbegin` to `hamseqend`.
    pub span: Span,
    /// The `hambrushing` symbol.
    pub marker: Span,
    /// What is brushed.
    pub location: Location,
}

/// How an action repeats.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Repetition {
    /// All of it.
    pub span: Span,
    /// The kind of repetition (absent when only alternation is written).
    pub kind: Option<RepetitionKind>,
    /// The repetitions grow or shrink.
    pub size_change: Option<SizeChangeSpec>,
    /// `hamalternatingmotion` symbols (0–2): the hands alternate.
    pub alternating: Vec<Span>,
}

/// The repetition symbols proper.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RepetitionKind {
    /// One repeat symbol, optionally `hametc` (approximately) or a second repeat symbol.
    Simple {
        /// The first repeat symbol.
        first: Leaf<Repeat>,
        /// A second repeat symbol.
        second: Option<Leaf<Repeat>>,
        /// `hametc` after it.
        etc: Option<Span>,
    },
    /// `[ REPEAT MOVE [size] [sizechange] ]`: repeat while shifting the base position.
    BaseShift {
        /// Brackets included.
        span: Span,
        /// The repeat symbol.
        repeat: Leaf<Repeat>,
        /// Direction of the shift (gestural `repetition_baseshift`).
        shift: Leaf<Direction>,
        /// Size of the shift.
        size: Option<Leaf<Size>>,
        /// Growing or shrinking shifts.
        size_change: Option<SizeChangeSpec>,
    },
    /// `[ hamrepeatfromstartseveral hametc ELLIPSE ]`: random repetitions in a plane.
    Random {
        /// Brackets included.
        span: Span,
        /// The plane.
        ellipse: Leaf<EllipseDirection>,
    },
}
