//! Movements of the hand in place: the wrist's nodding, swinging, twisting and stirring, and
//! finger play. Both are offsets laid over the channel references, expressed in the hand's
//! own rest axes, so the two hands of a symmetric sign move anatomically alike (mirrored).

use std::f32::consts::{PI, TAU};

use glam::{Quat, Vec3};

use super::shape::{ShapeVector, finger_mcp, finger_pip};
use crate::phonology::motion::{Size, WristMove};
use crate::synth::Side;

/// Peak angle of a plain wrist nod (flexion), swing (deviation), twist (pronation) and stir
/// (cone half-angle), radians: 30°, 20°, 45°, 15° — within the wrist's 80°/30°/80° ranges
/// and large enough to read at signing distance (my estimates).
pub const WRIST_AMPLITUDE: [f32; 4] = [0.52, 0.35, 0.79, 0.26];
/// Wrist amplitude factor for small and big.
pub const WRIST_SIZE_FACTOR: [f32; 2] = [0.5, 1.5];
/// Finger play: flexion toward the palm, 0.35 rad (the incumbent's value).
pub const FINGER_PLAY_TOWARD_PALM: f32 = 0.35;
/// Finger play: extension away from the palm, 0.05 rad (the incumbent's value).
pub const FINGER_PLAY_AWAY: f32 = 0.05;
/// Finger play: cycles per stroke (the incumbent's 2).
pub const FINGER_PLAY_CYCLES: f32 = 2.0;
/// Finger play: phase lag between neighbouring fingers (a quarter cycle), so they ripple
/// rather than beat together.
pub const FINGER_PLAY_LAG: f32 = 0.25;

/// A wrist movement over one stroke.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WristOscillation {
    /// Which movement.
    pub kind: WristMove,
    /// Peak angle (radians).
    pub amplitude: f32,
}

impl WristOscillation {
    /// The movement `kind` of this size.
    pub fn new(kind: WristMove, size: Option<Size>) -> WristOscillation {
        let base = WRIST_AMPLITUDE[match kind {
            WristMove::Nodding => 0,
            WristMove::Swinging => 1,
            WristMove::Twisting => 2,
            WristMove::StirClockwise | WristMove::StirCounterClockwise => 3,
        }];
        let factor = match size {
            None => 1.0,
            Some(Size::Small) => WRIST_SIZE_FACTOR[0],
            Some(Size::Big) => WRIST_SIZE_FACTOR[1],
        };
        WristOscillation {
            kind,
            amplitude: base * factor,
        }
    }

    /// The rotation (in the hand's rest frame, applied before the hand's own rotation) at
    /// progress `s`; identity at both ends.
    pub fn local_rotation(&self, side: Side, s: f32) -> Quat {
        // Rest axes of a hanging hand: distal −Y, palmar toward the midline, radial +Z.
        let distal = Vec3::NEG_Y;
        let palmar = Vec3::X * -side.sign();
        let radial = Vec3::Z;
        // Flexion turns the fingers toward the palm: about distal × palmar.
        let flexion_axis = distal.cross(palmar).normalize();
        let deviation_axis = palmar.cross(radial).normalize() * -1.0;
        let a = self.amplitude;
        match self.kind {
            // Down and back up: (1 − cos)/2 flexes once and returns.
            WristMove::Nodding => {
                Quat::from_axis_angle(flexion_axis, a * 0.5 * (1.0 - (s * TAU).cos()))
            }
            WristMove::Swinging => Quat::from_axis_angle(deviation_axis, a * (s * TAU).sin()),
            WristMove::Twisting => Quat::from_axis_angle(distal, a * (s * TAU).sin()),
            WristMove::StirClockwise | WristMove::StirCounterClockwise => {
                let sense = if self.kind == WristMove::StirClockwise {
                    1.0
                } else {
                    -1.0
                };
                // The fingers trace a cone: flexion and deviation a quarter cycle apart,
                // faded in and out so the cone starts and ends on the axis.
                let envelope = (s * PI).sin();
                let angle = s * TAU;
                let tilt = flexion_axis * angle.cos() + deviation_axis * sense * angle.sin();
                Quat::from_scaled_axis(tilt * a * envelope)
            }
        }
    }
}

/// Finger play over one stroke: the chosen fingers flex and extend in a ripple.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FingerPlay {
    /// Which fingers (index … little) play.
    pub fingers: [bool; 4],
}

impl FingerPlay {
    /// The change to add to the shape at progress `s` (zero at both ends).
    pub fn offset(&self, s: f32) -> ShapeVector {
        let mut v = [0.0; super::shape::SHAPE_ANGLES];
        let envelope = (s * PI).sin();
        for (finger, plays) in self.fingers.iter().enumerate() {
            if !plays {
                continue;
            }
            let phase = (s * FINGER_PLAY_CYCLES - finger as f32 * FINGER_PLAY_LAG) * TAU;
            let wave = phase.sin();
            let flex = if wave >= 0.0 {
                wave * FINGER_PLAY_TOWARD_PALM
            } else {
                wave * FINGER_PLAY_AWAY
            } * envelope;
            v[finger_mcp(finger)] = flex;
            v[finger_pip(finger)] = flex * 0.5;
        }
        ShapeVector(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrist_movements_start_and_end_at_the_base_orientation() {
        for kind in [
            WristMove::Nodding,
            WristMove::Swinging,
            WristMove::Twisting,
            WristMove::StirClockwise,
            WristMove::StirCounterClockwise,
        ] {
            let w = WristOscillation::new(kind, None);
            for side in [Side::Left, Side::Right] {
                assert!(w.local_rotation(side, 0.0).angle_between(Quat::IDENTITY) < 1e-4);
                assert!(w.local_rotation(side, 1.0).angle_between(Quat::IDENTITY) < 1e-4);
                let peak = (0..=20)
                    .map(|i| {
                        w.local_rotation(side, i as f32 / 20.0)
                            .angle_between(Quat::IDENTITY)
                    })
                    .fold(0.0, f32::max);
                assert!(peak > 0.5 * w.amplitude, "{kind:?} barely moves");
            }
        }
    }

    #[test]
    fn a_nod_flexes_the_fingers_toward_the_palm() {
        let w = WristOscillation::new(WristMove::Nodding, None);
        for side in [Side::Left, Side::Right] {
            let fingers = w.local_rotation(side, 0.5) * Vec3::NEG_Y;
            let palmar = Vec3::X * -side.sign();
            assert!(fingers.dot(palmar) > 0.3, "{side:?}: {fingers}");
        }
    }
}
