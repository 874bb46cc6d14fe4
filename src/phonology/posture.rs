//! Postures: a hand description (shape and orientation, possibly split between the hands)
//! and at most one location. The initial configuration of a sign is a posture; so is the
//! target of a `tgt_motion`.

use super::hand::{HandConfig, HandConfigStep};
use super::location::Location;

/// What the hands look like and where they are at one moment.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Posture {
    /// `handconfig` / `split_handconfig` elements in order; they accumulate.
    pub hands: Vec<HandConfigStep>,
    /// Where the hands are; `None` = unchanged (a target) or the default (an initial posture).
    pub location: Option<Location>,
    /// Locations a file gave before `location` in the same posture (the DTD allows one; the
    /// NGT lexicon has two signs with two). The last one counts, as later attributes override
    /// earlier ones; the earlier ones are kept only so that writing the sign back loses nothing.
    pub overridden_locations: Vec<Location>,
}

impl Posture {
    /// True when the posture says nothing (a target that only changes nothing).
    pub fn is_empty(&self) -> bool {
        self.hands.is_empty() && self.location.is_none() && self.overridden_locations.is_empty()
    }

    /// The combined configuration of the dominant hand (shared and dominant split steps
    /// overlaid in order).
    pub fn dominant(&self) -> HandConfig {
        self.combined(true)
    }

    /// The combined configuration of the non-dominant hand.
    pub fn nondominant(&self) -> HandConfig {
        self.combined(false)
    }

    fn combined(&self, dominant_hand: bool) -> HandConfig {
        let mut config = HandConfig::default();
        for step in &self.hands {
            match step {
                HandConfigStep::Shared(shared) => config.overlay(shared),
                HandConfigStep::Split {
                    dominant,
                    nondominant,
                } => config.overlay(if dominant_hand { dominant } else { nondominant }),
            }
        }
        config
    }
}
