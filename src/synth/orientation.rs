//! Hand orientation from the notation (issue 5 "Orientation"): the extended-finger direction
//! (where the fingers would point if extended: the wrist → middle-knuckle axis, §5 item 6)
//! and the palm orientation (where the palm faces) give one world rotation of the hand.
//! "Between" values average the two directions.

use glam::{Mat3, Quat, Vec3};
use thiserror::Error;

use super::handshape::HandGeometry;
use super::side::{MirrorFromRight, Side};
use crate::phonology::{Direction, HandConfig};

/// A palm direction closer than this to the finger direction (radians, 10°) leaves no palm
/// orientation once the finger direction is met: HamNoSys's palm values are 45° apart, so any
/// real notation is ≥ 45° off the fingers, and anything within 10° is a contradiction.
const MIN_PALM_TO_FINGER_ANGLE: f32 = 10.0_f32.to_radians();

/// Why a hand orientation could not be formed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum OrientationError {
    /// No extended-finger direction was given.
    #[error("no extended-finger direction is given")]
    NoFingerDirection,
    /// No palm orientation was given.
    #[error("no palm orientation is given")]
    NoPalmOrientation,
    /// A "between" pair of opposite directions has no direction between them.
    #[error("\"{0}\" and \"{1}\" are opposite: there is no direction between them")]
    OppositeBetween(String, String),
    /// The palm would face along the fingers.
    #[error("palm orientation \"{palm}\" points along the extended fingers \"{fingers}\"")]
    PalmAlongFingers {
        /// Extended-finger direction as written.
        fingers: String,
        /// Palm orientation as written.
        palm: String,
    },
}

/// The hand's own rest axes: the extended-finger axis (wrist → middle knuckle) and the palm
/// normal, in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandFrame {
    /// Unit wrist → MCP3 direction at rest.
    pub fingers: Vec3,
    /// Unit palm normal at rest, perpendicular to `fingers`.
    pub palm: Vec3,
}

impl HandFrame {
    /// The rest frame of a hand on `side` with this geometry: fingers along wrist → MCP3,
    /// palm toward the midline (H-Anim rest: palms toward the thighs).
    pub fn at_rest(geometry: &HandGeometry, side: Side) -> Self {
        let fingers = side
            .mirror_right(geometry.fingers[1].mcp)
            .normalize_or(Vec3::NEG_Y);
        let medial = Vec3::X * -side.sign();
        HandFrame {
            fingers,
            palm: (medial - fingers * medial.dot(fingers)).normalize_or(medial),
        }
    }
}

/// The world rotation (from rest) that points the hand's fingers along `fingers` with its
/// palm facing as close to `palm` as the fingers allow.
pub fn aim_hand(rest: &HandFrame, fingers: Vec3, palm: Vec3) -> Option<Quat> {
    let f = fingers.try_normalize()?;
    let p = palm - f * palm.dot(f);
    if p.length() < MIN_PALM_TO_FINGER_ANGLE.sin() * palm.length() {
        return None;
    }
    let p = p.normalize();
    let from = Mat3::from_cols(rest.fingers, rest.palm, rest.fingers.cross(rest.palm));
    let to = Mat3::from_cols(f, p, f.cross(p));
    Some(Quat::from_mat3(&(to * from.transpose())).normalize())
}

fn direction(first: Direction, second: Option<Direction>) -> Result<Vec3, OrientationError> {
    let a = first.unit_vector();
    match second {
        None => Ok(a),
        Some(b) => (a + b.unit_vector())
            .try_normalize()
            .ok_or_else(|| OrientationError::OppositeBetween(first.as_sigml(), b.as_sigml())),
    }
}

/// The hand rotation a (combined) `handconfig` asks for.
pub fn hand_rotation(rest: &HandFrame, config: &HandConfig) -> Result<Quat, OrientationError> {
    let finger_dir = config
        .ext_finger_dir
        .ok_or(OrientationError::NoFingerDirection)?;
    let palm_dir = config.palm_dir.ok_or(OrientationError::NoPalmOrientation)?;
    let fingers = direction(finger_dir, config.second_ext_finger_dir)?;
    let palm = direction(palm_dir, config.second_palm_dir)?;
    aim_hand(rest, fingers, palm).ok_or_else(|| OrientationError::PalmAlongFingers {
        fingers: finger_dir.as_sigml(),
        palm: palm_dir.as_sigml(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::handshape::HandGeometry;

    fn all_directions() -> Vec<Direction> {
        let mut out = Vec::new();
        for v in ["", "u", "d"] {
            for s in ["", "o", "i"] {
                for l in ["", "l", "r"] {
                    let text = format!("{v}{s}{l}");
                    if !text.is_empty() {
                        out.push(Direction::parse(&text).unwrap());
                    }
                }
            }
        }
        out
    }

    #[test]
    fn every_finger_direction_with_every_compatible_palm() {
        let rest = HandFrame::at_rest(&HandGeometry::hanim_default(), Side::Right);
        let dirs = all_directions();
        assert_eq!(dirs.len(), 26);
        let (mut ok, mut refused) = (0, 0);
        for f in &dirs {
            for p in &dirs {
                let config = HandConfig {
                    ext_finger_dir: Some(*f),
                    palm_dir: Some(*p),
                    ..HandConfig::default()
                };
                match hand_rotation(&rest, &config) {
                    Ok(q) => {
                        let fv = f.unit_vector();
                        assert!((q * rest.fingers).angle_between(fv) < 1e-3);
                        let pv = p.unit_vector();
                        let want = (pv - fv * pv.dot(fv)).normalize();
                        assert!((q * rest.palm).angle_between(want) < 1e-3);
                        ok += 1;
                    }
                    Err(OrientationError::PalmAlongFingers { .. }) => {
                        // Only (anti)parallel pairs are refused.
                        assert!(f.unit_vector().cross(p.unit_vector()).length() < 0.2);
                        refused += 1;
                    }
                    Err(e) => panic!("{e}"),
                }
            }
        }
        assert_eq!(refused, 52, "each direction with itself and its opposite");
        assert_eq!(ok, 26 * 26 - 52);
    }

    #[test]
    fn between_and_missing_values() {
        let rest = HandFrame::at_rest(&HandGeometry::hanim_default(), Side::Left);
        let d = |t: &str| Direction::parse(t).unwrap();
        let config = HandConfig {
            ext_finger_dir: Some(d("u")),
            second_ext_finger_dir: Some(d("o")),
            palm_dir: Some(d("d")),
            ..HandConfig::default()
        };
        let q = hand_rotation(&rest, &config).unwrap();
        assert!((q * rest.fingers).angle_between(Vec3::new(0.0, 1.0, 1.0)) < 1e-3);
        let opposite = HandConfig {
            second_ext_finger_dir: Some(d("d")),
            ..config.clone()
        };
        assert!(matches!(
            hand_rotation(&rest, &opposite),
            Err(OrientationError::OppositeBetween(..))
        ));
        let no_palm = HandConfig {
            palm_dir: None,
            ..config
        };
        assert_eq!(
            hand_rotation(&rest, &no_palm),
            Err(OrientationError::NoPalmOrientation)
        );
    }
}
