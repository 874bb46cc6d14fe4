//! A handshape as one vector of joint angles, so it can be interpolated, driven by
//! controllers and wiggled (finger play) like any other channel.

use crate::synth::handshape::{FingerAngles, HandPose, ThumbAngles};

/// Number of angles: thumb abduction, sweep, MCP, IP; then per finger CMC, MCP, spread,
/// PIP, DIP.
pub const SHAPE_ANGLES: usize = 24;

/// Index of a finger's MCP flexion angle (finger 0 = index … 3 = little).
pub fn finger_mcp(finger: usize) -> usize {
    4 + 5 * finger + 1
}

/// Index of a finger's PIP flexion angle.
pub fn finger_pip(finger: usize) -> usize {
    4 + 5 * finger + 3
}

/// Flexion of each finger joint of the relaxed rest hand (radians, 12°): a hanging hand's
/// fingers curl slightly (my estimate; fully straight fingers at rest look rigid).
pub const RELAXED_FLEXION: f32 = 0.21;

/// A handshape's joint angles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeVector(pub [f32; SHAPE_ANGLES]);

impl ShapeVector {
    /// The angles of a solved hand.
    pub fn from_pose(pose: &HandPose) -> ShapeVector {
        let mut v = [0.0; SHAPE_ANGLES];
        let t = &pose.thumb;
        v[..4].copy_from_slice(&[t.abduction, t.sweep, t.mcp, t.ip]);
        for (i, f) in pose.fingers.iter().enumerate() {
            v[4 + 5 * i..9 + 5 * i].copy_from_slice(&[f.cmc, f.mcp, f.spread, f.pip, f.dip]);
        }
        ShapeVector(v.map(|a| if a.is_finite() { a } else { 0.0 }))
    }

    /// The relaxed rest hand.
    pub fn relaxed() -> ShapeVector {
        let mut v = [0.0; SHAPE_ANGLES];
        for finger in 0..4 {
            v[finger_mcp(finger)] = RELAXED_FLEXION;
            v[finger_pip(finger)] = RELAXED_FLEXION;
            v[finger_pip(finger) + 1] = RELAXED_FLEXION;
        }
        ShapeVector(v)
    }

    /// The hand pose of these angles.
    pub fn to_pose(&self) -> HandPose {
        let v = &self.0;
        let finger = |i: usize| {
            let b = 4 + 5 * i;
            FingerAngles {
                cmc: v[b],
                mcp: v[b + 1],
                spread: v[b + 2],
                pip: v[b + 3],
                dip: v[b + 4],
            }
        };
        HandPose {
            thumb: ThumbAngles {
                abduction: v[0],
                sweep: v[1],
                mcp: v[2],
                ip: v[3],
            },
            fingers: [finger(0), finger(1), finger(2), finger(3)],
            contact_residual: None,
        }
    }

    /// `self + (other − self)·t`.
    pub fn lerp(&self, other: &ShapeVector, t: f32) -> ShapeVector {
        ShapeVector(std::array::from_fn(|i| {
            self.0[i] + (other.0[i] - self.0[i]) * t
        }))
    }

    /// `self + (b − a)`: another shape's change added to this one.
    pub fn plus_change(&self, a: &ShapeVector, b: &ShapeVector) -> ShapeVector {
        ShapeVector(std::array::from_fn(|i| self.0[i] + b.0[i] - a.0[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pose_survives_the_vector_round_trip() {
        let mut pose = ShapeVector::relaxed().to_pose();
        pose.thumb.sweep = 0.4;
        pose.fingers[2].spread = -0.1;
        let back = ShapeVector::from_pose(&pose).to_pose();
        assert_eq!(back, pose);
        assert_eq!(
            ShapeVector::from_pose(&pose).0[finger_pip(2)],
            RELAXED_FLEXION
        );
    }
}
