//! The wanted hand rotation of a configuration, with defaults for what the notation leaves
//! out and a warning for everything taken on trust: a missing direction, a contradiction, a
//! relative orientation performed as absolute.

use glam::{Quat, Vec3};

use super::state::PlaceWarning;
use crate::phonology::direction::{Lateral, Sagittal, Vertical};
use crate::phonology::{Direction, HandConfig};
use crate::synth::WarningKind;
use crate::synth::orientation::{HandFrame, OrientationError, aim_hand, hand_rotation};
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
        Err(OrientationError::PalmAlongFingers { .. })
            if let Some(rotation) = palm_relative_to_fingers(frame, &filled) =>
        {
            rotation
        }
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

/// A palm notated along the fingers (`palm u` with fingers `u`: 339 NGT postures) read the
/// way HamNoSys draws its palm symbols, relative to the extended fingers: the eight palm
/// directions are those of a hand pointing out (`o`), tilted with it onto the finger
/// direction by the shortest turn (a half turn about the vertical for fingers `i`). For any
/// palm not along the fingers this gives what the absolute reading gives (the palm
/// orthogonalised against the fingers); along them it gives e.g. fingers up, palm `u` →
/// palm toward the signer (NGT `EEN`, the number one), palm `d` → away from the signer (the
/// fingerspelled letters `X`, `Z`).
fn palm_relative_to_fingers(frame: &HandFrame, config: &HandConfig) -> Option<Quat> {
    let vector = |first: Option<Direction>, second: Option<Direction>| {
        let a = first?.unit_vector();
        (a + second.map_or(Vec3::ZERO, |d| d.unit_vector())).try_normalize()
    };
    let fingers = vector(config.ext_finger_dir, config.second_ext_finger_dir)?;
    let palm = vector(config.palm_dir, config.second_palm_dir)?;
    let tilt = if fingers.dot(Vec3::Z) < -0.999 {
        Quat::from_rotation_y(std::f32::consts::PI)
    } else {
        Quat::from_rotation_arc(Vec3::Z, fingers)
    };
    aim_hand(frame, fingers, tilt * palm)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::handshape::HandGeometry;

    fn rotation(fingers: &str, palm: &str, warnings: &mut Vec<PlaceWarning>) -> (HandFrame, Quat) {
        let frame = HandFrame::at_rest(&HandGeometry::hanim_default(), Side::Right);
        let config = HandConfig {
            ext_finger_dir: Direction::parse(fingers).ok(),
            palm_dir: Direction::parse(palm).ok(),
            ..HandConfig::default()
        };
        let defaults = OrientationDefaults::for_side(Side::Right);
        let q = wanted_rotation(&frame, &config, defaults, Side::Right, warnings);
        (frame, q)
    }

    #[test]
    fn a_palm_along_the_fingers_is_read_relative_to_them() {
        let mut warnings = Vec::new();
        let (frame, up_up) = rotation("u", "u", &mut warnings);
        assert!((up_up * frame.fingers).angle_between(Vec3::Y) < 1e-3);
        assert!(
            (up_up * frame.palm).angle_between(Vec3::NEG_Z) < 1e-3,
            "toward the signer"
        );
        let (_, up_down) = rotation("u", "d", &mut warnings);
        assert!(
            (up_down * frame.palm).angle_between(Vec3::Z) < 1e-3,
            "away from the signer"
        );
        assert!(warnings.is_empty(), "{warnings:?}");
        // Palms not along the fingers read as before: orthogonalised against them.
        let (_, forward_left_down) = rotation("ol", "d", &mut warnings);
        assert!((forward_left_down * frame.palm).angle_between(Vec3::NEG_Y) < 1e-3);
    }

    #[test]
    fn missing_values_get_defaults_and_are_reported() {
        let mut warnings = Vec::new();
        let frame = HandFrame::at_rest(&HandGeometry::hanim_default(), Side::Right);
        let q = wanted_rotation(
            &frame,
            &HandConfig::default(),
            OrientationDefaults::for_side(Side::Right),
            Side::Right,
            &mut warnings,
        );
        assert!((q * frame.fingers).angle_between(Vec3::Z) < 1e-3);
        assert!(
            (q * frame.palm).angle_between(Vec3::X) < 1e-3,
            "toward the midline"
        );
        assert_eq!(warnings.len(), 2);
    }
}
