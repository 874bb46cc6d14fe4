//! The hand's geometry (phalanx lengths and finger base offsets) and its forward kinematics.
//!
//! Positions are relative to the wrist centre in the **right** hand's rest frame (H-Anim
//! axes: −Y distal, +X palmar, +Z radial/thumb side). The left hand is the mirror image
//! (`MirrorFromRight::mirror_right`). The avatar fills this from its own rest joint centres.

use glam::{Quat, Vec3};
use thiserror::Error;

/// Segments shorter than this (m) are refused: 2 mm is far below any real phalanx (the
/// shortest, a little-finger distal phalanx, is ≈ 15 mm).
const MIN_SEGMENT: f32 = 2e-3;

/// H-Anim joint name suffixes of one hand in the order [`HandPose::joint_rotations`] uses
/// (prefix `l_` or `r_`).
///
/// [`HandPose::joint_rotations`]: super::HandPose::joint_rotations
pub const DIGIT_JOINTS: [&str; 19] = [
    "carpometacarpal_1",
    "metacarpophalangeal_1",
    "carpal_interphalangeal_1",
    "carpometacarpal_2",
    "metacarpophalangeal_2",
    "carpal_proximal_interphalangeal_2",
    "carpal_distal_interphalangeal_2",
    "carpometacarpal_3",
    "metacarpophalangeal_3",
    "carpal_proximal_interphalangeal_3",
    "carpal_distal_interphalangeal_3",
    "carpometacarpal_4",
    "metacarpophalangeal_4",
    "carpal_proximal_interphalangeal_4",
    "carpal_distal_interphalangeal_4",
    "carpometacarpal_5",
    "metacarpophalangeal_5",
    "carpal_proximal_interphalangeal_5",
    "carpal_distal_interphalangeal_5",
];

/// Rest joint centres of one finger (digits 2–5), wrist-relative, right-hand frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FingerGeometry {
    /// Carpometacarpal joint (base of the metacarpal).
    pub cmc: Vec3,
    /// Metacarpophalangeal joint (knuckle).
    pub mcp: Vec3,
    /// Proximal interphalangeal joint.
    pub pip: Vec3,
    /// Distal interphalangeal joint.
    pub dip: Vec3,
    /// Fingertip.
    pub tip: Vec3,
}

/// Rest joint centres of the thumb, wrist-relative, right-hand frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThumbGeometry {
    /// Carpometacarpal joint.
    pub cmc: Vec3,
    /// Metacarpophalangeal joint.
    pub mcp: Vec3,
    /// Interphalangeal joint.
    pub ip: Vec3,
    /// Thumb tip.
    pub tip: Vec3,
}

/// One hand's geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandGeometry {
    /// The thumb.
    pub thumb: ThumbGeometry,
    /// Index, middle, ring, little.
    pub fingers: [FingerGeometry; 4],
}

/// Why a hand geometry was refused.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum HandGeometryError {
    /// A joint position is NaN or infinite.
    #[error("hand geometry: digit {digit} has a position that is not finite")]
    NonFinite {
        /// Digit number, 1 = thumb … 5 = little finger.
        digit: usize,
    },
    /// Two consecutive joints (nearly) coincide.
    #[error("hand geometry: digit {digit} segment {segment} is shorter than 2 mm")]
    DegenerateSegment {
        /// Digit number, 1 = thumb … 5 = little finger.
        digit: usize,
        /// Segment index from the base (0 = metacarpal).
        segment: usize,
    },
}

impl HandGeometry {
    /// The H-Anim 2.0 default humanoid's left hand, mirrored into the right-hand frame
    /// (`shared/avatars/hanim2-default`, joint and `_tip` site centres relative to
    /// `l_radiocarpal`). The little-finger tip has no published centre: it extends the
    /// little finger's middle phalanx by the ring finger's distal/middle ratio (1.2).
    pub fn hanim_default() -> Self {
        let finger = |cmc: [f32; 3], mcp: [f32; 3], pip: [f32; 3], dip: [f32; 3], tip: [f32; 3]| {
            FingerGeometry {
                cmc: Vec3::from(cmc),
                mcp: Vec3::from(mcp),
                pip: Vec3::from(pip),
                dip: Vec3::from(dip),
                tip: Vec3::from(tip),
            }
        };
        HandGeometry {
            thumb: ThumbGeometry {
                cmc: Vec3::new(0.0060, -0.0191, 0.0049),
                mcp: Vec3::new(0.0033, -0.0437, 0.0829),
                ip: Vec3::new(0.0029, -0.0504, 0.1047),
                tip: Vec3::new(0.0002, -0.0602, 0.1342),
            },
            fingers: [
                finger(
                    [0.0001, -0.0639, 0.0303],
                    [0.0001, -0.0848, 0.0303],
                    [-0.0033, -0.1300, 0.0335],
                    [-0.0044, -0.1524, 0.0347],
                    [-0.0105, -0.1805, 0.0338],
                ),
                finger(
                    [-0.0003, -0.0634, 0.0053],
                    [-0.0003, -0.0845, 0.0053],
                    [-0.0029, -0.1390, 0.0080],
                    [-0.0042, -0.1652, 0.0089],
                    [-0.0096, -0.1932, 0.0092],
                ),
                finger(
                    [0.0028, -0.0644, -0.0211],
                    [0.0028, -0.0848, -0.0211],
                    [0.0011, -0.1376, -0.0194],
                    [0.0001, -0.1618, -0.0184],
                    [-0.0051, -0.1913, -0.0173],
                ),
                finger(
                    [0.0059, -0.0597, -0.0453],
                    [0.0059, -0.0797, -0.0453],
                    [0.0046, -0.1211, -0.0441],
                    [0.0036, -0.1386, -0.0434],
                    [0.0024, -0.1596, -0.0426],
                ),
            ],
        }
    }

    /// Check that every position is finite and every segment has a length.
    pub fn validate(&self) -> Result<(), HandGeometryError> {
        let t = &self.thumb;
        let chains: Vec<(usize, Vec<Vec3>)> = std::iter::once((1, vec![t.cmc, t.mcp, t.ip, t.tip]))
            .chain(
                self.fingers
                    .iter()
                    .enumerate()
                    .map(|(i, f)| (i + 2, vec![f.cmc, f.mcp, f.pip, f.dip, f.tip])),
            )
            .collect();
        for (digit, points) in chains {
            if points.iter().any(|p| !p.is_finite()) {
                return Err(HandGeometryError::NonFinite { digit });
            }
            for (segment, pair) in points.windows(2).enumerate() {
                if pair[0].distance(pair[1]) < MIN_SEGMENT {
                    return Err(HandGeometryError::DegenerateSegment { digit, segment });
                }
            }
        }
        Ok(())
    }
}

/// World (hand-frame) positions of a finger's MCP, PIP, DIP and tip for local joint rotations
/// `[cmc, mcp, pip, dip]` (each relative to its rest, in its parent's frame).
pub fn finger_positions(g: &FingerGeometry, local: &[Quat; 4]) -> [Vec3; 4] {
    let r0 = local[0];
    let mcp = g.cmc + r0 * (g.mcp - g.cmc);
    let r1 = r0 * local[1];
    let pip = mcp + r1 * (g.pip - g.mcp);
    let r2 = r1 * local[2];
    let dip = pip + r2 * (g.dip - g.pip);
    let r3 = r2 * local[3];
    let tip = dip + r3 * (g.tip - g.dip);
    [mcp, pip, dip, tip]
}

/// Hand-frame positions of the thumb's MCP, IP and tip for local rotations `[cmc, mcp, ip]`.
pub fn thumb_positions(g: &ThumbGeometry, local: &[Quat; 3]) -> [Vec3; 3] {
    let r0 = local[0];
    let mcp = g.cmc + r0 * (g.mcp - g.cmc);
    let r1 = r0 * local[1];
    let ip = mcp + r1 * (g.ip - g.mcp);
    let r2 = r1 * local[2];
    let tip = ip + r2 * (g.tip - g.ip);
    [mcp, ip, tip]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_hand_is_valid_and_has_hanim_proportions() {
        let g = HandGeometry::hanim_default();
        g.validate().unwrap();
        // Wrist → middle fingertip 0.194 m (§1.4).
        assert!((g.fingers[1].tip.length() - 0.194).abs() < 0.002);
    }

    #[test]
    fn broken_geometry_is_refused_with_its_digit() {
        let mut g = HandGeometry::hanim_default();
        g.fingers[2].dip = g.fingers[2].pip;
        assert_eq!(
            g.validate(),
            Err(HandGeometryError::DegenerateSegment {
                digit: 4,
                segment: 2
            })
        );
        let mut g = HandGeometry::hanim_default();
        g.thumb.tip.y = f32::NAN;
        assert_eq!(g.validate(), Err(HandGeometryError::NonFinite { digit: 1 }));
    }
}
