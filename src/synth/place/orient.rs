//! The wanted hand rotation of a configuration, with defaults for what the notation leaves
//! out and a warning for everything taken on trust: a missing direction, a contradiction, a
//! relative orientation performed as absolute.

use glam::Quat;

use super::state::PlaceWarning;
use crate::phonology::direction::{Lateral, Sagittal, Vertical};
use crate::phonology::{Direction, HandConfig};
use crate::synth::WarningKind;
use crate::synth::orientation::{HandFrame, OrientationError, hand_rotation};
use crate::synth::side::Side;

/// What a hand does when its orientation is not (fully) notated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientationDefaults {
    /// Extended fingers when none is given: out, away from the signer (the hand in front of
    /// the body, as in HamNoSys's unmarked "handshake" posture; my choice).
    pub fingers: Direction,
    /// Palm when none is given: toward the midline (the handshake posture), or, when that
    /// lies along the fingers, down.
    pub palm: Direction,
    /// The fallback palm.
    pub palm_fallback: Direction,
}

impl OrientationDefaults {
    /// The defaults for a hand on `side`: its palm faces the body's midline.
    pub fn for_side(side: Side) -> OrientationDefaults {
        let medial = match side {
            Side::Left => Lateral::Right,
            Side::Right => Lateral::Left,
        };
        OrientationDefaults {
            fingers: Direction::new(None, Some(Sagittal::Out), None),
            palm: Direction::new(None, None, Some(medial)),
            palm_fallback: Direction::new(Some(Vertical::Down), None, None),
        }
    }
}

/// The rotation `config` asks of a hand with rest frame `frame`; on a contradiction, the
/// extended-finger direction is kept and the palm is chosen by the defaults (reported).
pub fn wanted_rotation(
    frame: &HandFrame,
    config: &HandConfig,
    defaults: OrientationDefaults,
    side: Side,
    warnings: &mut Vec<PlaceWarning>,
) -> Quat {
    let mut filled = config.clone();
    let mut missing = Vec::new();
    if filled.ext_finger_dir.is_none() {
        filled.ext_finger_dir = Some(defaults.fingers);
        filled.second_ext_finger_dir = None;
        missing.push(format!(
            "no extended-finger direction is notated; the fingers point `{}`",
            defaults.fingers.as_sigml()
        ));
    }
    if filled.palm_dir.is_none() {
        let palm = palm_default(frame, &filled, defaults);
        filled.palm_dir = Some(palm);
        filled.second_palm_dir = None;
        missing.push(format!(
            "no palm orientation is notated; the palm faces `{}`",
            palm.as_sigml()
        ));
    }
    for message in missing {
        warnings.push(PlaceWarning::hand(
            WarningKind::ConflictingOrientation,
            side,
            message,
        ));
    }
    if config.rel_ext_finger_dir || config.rel_palm_dir {
        warnings.push(PlaceWarning::hand(
            WarningKind::Unsupported,
            side,
            "a relative orientation (to the movement or the other hand) is performed as written, in the signer's frame",
        ));
    }
    match hand_rotation(frame, &filled) {
        Ok(rotation) => rotation,
        Err(error) => {
            let mut fixed = filled.clone();
            if matches!(error, OrientationError::OppositeBetween(..)) {
                fixed.second_ext_finger_dir = None;
                fixed.second_palm_dir = None;
            }
            fixed.palm_dir = Some(palm_default(frame, &fixed, defaults));
            fixed.second_palm_dir = None;
            warnings.push(PlaceWarning::hand(
                WarningKind::ConflictingOrientation,
                side,
                format!(
                    "{error}; the palm faces `{}` instead",
                    fixed.palm_dir.map_or(String::new(), |d| d.as_sigml())
                ),
            ));
            hand_rotation(frame, &fixed).unwrap_or(Quat::IDENTITY)
        }
    }
}

/// The default palm for `config`'s fingers: toward the midline unless that lies along them.
fn palm_default(
    frame: &HandFrame,
    config: &HandConfig,
    defaults: OrientationDefaults,
) -> Direction {
    let trial = HandConfig {
        palm_dir: Some(defaults.palm),
        second_palm_dir: None,
        ..config.clone()
    };
    match hand_rotation(frame, &trial) {
        Err(OrientationError::PalmAlongFingers { .. }) => defaults.palm_fallback,
        _ => defaults.palm,
    }
}
