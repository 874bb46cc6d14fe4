//! What a sign means where it says nothing. HamNoSys leaves much implicit (no location symbol
//! means neutral space, a repetition symbol does not say how often); gestural SiGML leaves the
//! same things out. The synthesis takes these values from here, not from its own guesses.
//! Distances, sizes in metres and durations depend on the avatar and belong to the synthesis.

use super::location::{BodyArmLocation, BodySite, Location};
use super::motion::{CircularMotion, RepetitionKind, Timing};
use super::posture::Posture;

/// Where the hands are when a posture gives no location: neutral space in front of the
/// signer (HamNoSys convention: a sign without a location symbol is made in neutral space).
pub const DEFAULT_SITE: BodySite = BodySite::NeutralSpace;

/// How many times a motion is performed in all for each repetition kind. "Several" is taken
/// as three performances, the count UEA's synthesizer uses for its repeated zigzag
/// (incumbent-defaults.md: "zigzag 3.5 (3 repetitions)"); "once more" is two.
pub const PERFORMANCES_ONCE_MORE: u32 = 2;
/// See [`PERFORMANCES_ONCE_MORE`].
pub const PERFORMANCES_SEVERAL: u32 = 3;

/// Speed and time-scale factor when none is given (the DTD's neutral value).
pub const NEUTRAL_FACTOR: f64 = 1.0;

/// The location a posture puts the hands at, with the default made explicit.
pub fn location_or_default(posture: &Posture) -> Location {
    posture.location.clone().unwrap_or_else(|| {
        Location::BodyArm(BodyArmLocation {
            site: Some(DEFAULT_SITE),
            ..BodyArmLocation::default()
        })
    })
}

/// How many times in all a repeated motion is performed.
pub fn performances(kind: RepetitionKind) -> u32 {
    match kind {
        RepetitionKind::FromStart
        | RepetitionKind::Continue
        | RepetitionKind::Reverse
        | RepetitionKind::Swap => PERFORMANCES_ONCE_MORE,
        RepetitionKind::FromStartSeveral
        | RepetitionKind::ContinueSeveral
        | RepetitionKind::ToFroTo
        | RepetitionKind::ManyRandom => PERFORMANCES_SEVERAL,
    }
}

/// Full revolutions a circle makes beyond its first (`clockplus`, `second_clockplus`).
pub fn extra_revolutions(circle: &CircularMotion) -> u32 {
    u32::from(circle.clock_plus) + u32::from(circle.second_clock_plus)
}

/// The factor by which a duration is stretched: `timescale / speed`, each 1 when not given
/// (effective duration = duration × timescale / speed, SiGML DTD). A speed of 0 or less is
/// not a speed and counts as 1.
pub fn duration_factor(timing: &Timing) -> f64 {
    let speed = timing
        .speed
        .filter(|speed| *speed > 0.0)
        .unwrap_or(NEUTRAL_FACTOR);
    timing.timescale.unwrap_or(NEUTRAL_FACTOR) / speed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_posture_without_location_is_in_neutral_space() {
        let Location::BodyArm(location) = location_or_default(&Posture::default()) else {
            panic!("expected a body location");
        };
        assert_eq!(location.site, Some(BodySite::NeutralSpace));
    }

    #[test]
    fn several_means_three_performances() {
        assert_eq!(performances(RepetitionKind::FromStart), 2);
        assert_eq!(performances(RepetitionKind::FromStartSeveral), 3);
    }

    #[test]
    fn timing_factors_combine_as_the_dtd_says() {
        let timing = Timing {
            duration: None,
            speed: Some(2.0),
            timescale: Some(1.5),
        };
        assert!((duration_factor(&timing) - 0.75).abs() < 1e-12);
        assert_eq!(duration_factor(&Timing::default()), 1.0);
        let stopped = Timing {
            speed: Some(0.0),
            ..Timing::default()
        };
        assert_eq!(duration_factor(&stopped), 1.0);
    }
}
