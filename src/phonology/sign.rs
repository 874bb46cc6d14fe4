//! A whole sign as gestural SiGML describes it: sign-level flags, the manual part (initial
//! posture and motions, or a sequence of manual parts) and the non-manual tiers.

use super::motion::{Motion, Timing};
use super::nonmanual::Nonmanual;
use super::posture::Posture;
use super::unknown::UnknownAttributes;

/// Sign-level flags of `sign_manual` (all default false, as in the DTD).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SignFlags {
    /// Both hands take part (`hamsymmpar`, `hamsymmlr`, or two hands given explicitly).
    pub both_hands: bool,
    /// The non-dominant hand mirrors left/right (`hamsymmlr`).
    pub lr_symm: bool,
    /// Mirrored up/down (symmetry + `hamlargemod`).
    pub ud_symm: bool,
    /// Mirrored out/in (symmetry + `hamfingerstraightmod`).
    pub oi_symm: bool,
    /// The hands move out of phase (symmetry + `hamalternatingmotion`).
    pub out_of_phase: bool,
    /// A one-handed sign made with the non-dominant hand (`hamnondominant` prefix).
    pub nondominant: bool,
    /// The non-dominant hand keeps the previous sign's posture (`hamnomotion` prefix).
    pub holdover: bool,
    /// Directions are real-space, not mirrored (`hamnonipsi`).
    pub realspace: bool,
}

/// The manual part of a sign.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Manual {
    /// Sign-level flags.
    pub flags: SignFlags,
    /// Configurations of non-manual articulators acting like hands (`nonmanualconfig`).
    pub nonmanual_configs: Vec<Posture>,
    /// The initial posture.
    pub posture: Posture,
    /// Motions after the posture, in sequence.
    pub motions: Vec<Motion>,
    /// Nested manual parts performed one after another (compounds); when non-empty,
    /// `posture` and `motions` are empty.
    pub parts: Vec<Manual>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// One gestural sign: the avatar-independent description the synthesis consumes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SignSpec {
    /// The gloss (`gloss=`, required by the DTD; may be empty in real files).
    pub gloss: String,
    /// Language of the gloss.
    pub gloss_language: Option<String>,
    /// The sign language.
    pub sign_language: Option<String>,
    /// Sign-level timing.
    pub timing: Timing,
    /// The manual part.
    pub manual: Option<Manual>,
    /// The non-manual tiers.
    pub nonmanual: Option<Nonmanual>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}
