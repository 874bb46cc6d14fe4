//! The typed HamNoSys 4 sign tree. Every node carries the [`Span`] (symbol indices) of the
//! symbols it was read from, and every symbol of an accepted sign is in exactly one node, so
//! the printer can write the sign back unchanged.
//!
//! The tree says what the notation says (a handshape with a thumb modifier, a circle with a
//! start clock position, …) with enums and named fields; it does not fill in defaults. That
//! is the job of `phonology::lower`.
//!
//! Files: [`hand`] (handshape and orientation), [`location`], [`action`] (movements and
//! repetitions); this file holds the sign itself and the generic helpers.

pub mod action;
pub mod hand;
pub mod location;

pub use action::*;
pub use hand::*;
pub use location::*;

use super::diagnostic::Span;
use super::values::SymmetryKind;

/// One symbol standing for a value, and where it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Leaf<T> {
    /// What the symbol means.
    pub value: T,
    /// The symbol's position.
    pub span: Span,
}

/// A second value written after `hambetween`: "in between the first and this".
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Between<T> {
    /// The `hambetween` symbol.
    pub marker: Span,
    /// The second value.
    pub second: T,
}

/// A value given separately for each hand: `( dominant + nondominant )`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Split<T> {
    /// From `hamparbegin` to `hamparend`.
    pub span: Span,
    /// Left of `hamplus`: the dominant hand's value.
    pub dominant: T,
    /// The `hamplus` symbol.
    pub plus: Span,
    /// Right of `hamplus`: the non-dominant hand's value.
    pub nondominant: T,
}

/// A value that is either the same for both hands (or for the only hand) or split per hand.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PerHand<T> {
    /// One value.
    Both(T),
    /// `( dominant + nondominant )`.
    Split(Box<Split<T>>),
}

/// One sign, as a whole string or as one part of a compound joined by `hamplus`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sign {
    /// All of the sign's symbols.
    pub span: Span,
    /// Sign-initial `hamnomotion`: the other hand keeps its posture from the previous sign
    /// (gestural `holdover`).
    pub hold_over: Option<Span>,
    /// Sign-initial `hamnondominant`: a one-handed sign made by the non-dominant hand.
    pub nondominant: Option<Span>,
    /// The symmetry operator of a two-handed symmetric sign.
    pub symmetry: Option<Symmetry>,
    /// Initial posture: non-manual units, hands, location.
    pub config: InitialConfig,
    /// The movements, in order.
    pub actions: Vec<action::Action>,
}

impl Sign {
    /// True when the notation describes both hands: a symmetry operator, or a posture or
    /// action split with `hamplus`.
    pub fn is_two_handed(&self) -> bool {
        self.symmetry.is_some() || self.config.is_split()
    }
}

/// The symmetry of a two-handed sign: `hamsymmpar`/`hamsymmlr` and its modifiers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symmetry {
    /// The operator and its modifiers.
    pub span: Span,
    /// Parallel or left/right mirrored.
    pub operator: Leaf<SymmetryKind>,
    /// Extra mirror axes in writing order: `hamfingerstraightmod` = out/in, `hamlargemod` =
    /// up/down (gestural `oi_symm`, `ud_symm`).
    pub axes: Vec<Leaf<SymmetryAxis>>,
    /// `hamalternatingmotion`: the hands move out of phase (gestural `outofphase`).
    pub alternating: Option<Span>,
    /// `hamnonipsi`: left/right in real space (gestural `realspace`).
    pub non_ipsi: Option<Span>,
}

/// An extra mirror axis after a symmetry operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SymmetryAxis {
    /// Written `hamfingerstraightmod`: mirrored out/in.
    OutIn,
    /// Written `hamlargemod`: mirrored up/down.
    UpDown,
}

/// The posture a sign starts from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InitialConfig {
    /// All of it.
    pub span: Span,
    /// Non-manual articulator units before the hands (`[ site action ]`).
    pub nonmanual: Vec<action::NonManual>,
    /// Hands and location.
    pub posture: Posture,
}

impl InitialConfig {
    /// True when hands or location are given per hand.
    pub fn is_split(&self) -> bool {
        match &self.posture {
            Posture::Hands { hands, location } => {
                hands.is_split()
                    || matches!(
                        location.as_deref(),
                        Some(location::Location2::Split(_) | location::Location2::Constellation(_))
                    )
            }
            Posture::HandWithLocations(_) => true,
        }
    }
}

/// Hands and their location.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Posture {
    /// Hand configuration(s) and an optional location.
    Hands {
        /// The hand or hands.
        hands: hand::Hands,
        /// Where they are.
        location: Option<Box<location::Location2>>,
    },
    /// `( hand [location] + [location] )`: one hand configuration, with the dominant hand's
    /// location left of `hamplus` and the non-dominant hand's right of it.
    HandWithLocations(Box<HandWithLocations>),
}

/// `( hand1 [loc1] + [loc1] )`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HandWithLocations {
    /// From `hamparbegin` to `hamparend`.
    pub span: Span,
    /// The hand configuration.
    pub hand: hand::Hand,
    /// Location of the dominant hand, if given.
    pub dominant: Option<location::Location>,
    /// The `hamplus` symbol.
    pub plus: Span,
    /// Location of the non-dominant hand, if given.
    pub nondominant: Option<location::Location>,
}
