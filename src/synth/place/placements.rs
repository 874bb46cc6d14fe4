//! The arm placements of recent postures, kept by the placer between performances: the
//! editor re-performs the whole input on every keystroke, and every posture but the one
//! being edited is placed exactly as before. A placement (the elbow's wrist-friendly swivel
//! offset, found by a swivel scan of ~30 arm solves, and the arm it gives) depends only on
//! the arm, its surroundings (both fixed for a placer) and the request, so a request seen
//! again, bit for bit, gets the same answer back without the search.

use std::collections::VecDeque;

use glam::{Quat, Vec3};

use super::hand_point::{PointRequest, place_hand_point_from, wrist_friendly_offset};
use crate::synth::Side;
use crate::synth::arm::{ArmEnvironment, ArmPose, ArmRig};

/// How many placements are kept: a few dozen postures cover a long phrase; the oldest go
/// first.
const CAPACITY: usize = 64;

/// What a placement is asked: the side, the hand point, its target and the hand rotation,
/// by their bits (equal requests, equal answers; no tolerance that could return another
/// posture's arm).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Key {
    side: Side,
    bits: [u32; 10],
}

impl Key {
    fn new(side: Side, hand_point: Vec3, target: Vec3, rotation: Quat) -> Key {
        let mut bits = [0; 10];
        let values = hand_point
            .to_array()
            .into_iter()
            .chain(target.to_array())
            .chain(rotation.to_array());
        for (bit, value) in bits.iter_mut().zip(values) {
            *bit = value.to_bits();
        }
        Key { side, bits }
    }
}

/// Recent placements, oldest first.
#[derive(Clone, Debug, Default)]
pub struct Placements {
    entries: VecDeque<(Key, (f32, ArmPose))>,
}

impl Placements {
    /// The swivel offset and arm that place `hand_point` on `target` with the hand turned by
    /// `rotation` (see [`wrist_friendly_offset`] and [`place_hand_point_from`]), from the
    /// kept placements when this request was seen before.
    pub fn place(
        &mut self,
        rig: &ArmRig,
        environment: &ArmEnvironment,
        hand_point: Vec3,
        target: Vec3,
        rotation: Quat,
    ) -> (f32, ArmPose) {
        let key = Key::new(rig.side, hand_point, target, rotation);
        if let Some((_, placed)) = self.entries.iter().find(|(k, _)| *k == key) {
            return *placed;
        }
        let swivel_offset = wrist_friendly_offset(rig, environment, hand_point, target, rotation);
        let request = PointRequest {
            hand_point,
            target,
            hand_rotation: rotation,
            swivel_offset,
        };
        let placed = (
            swivel_offset,
            place_hand_point_from(rig, environment, &request, None),
        );
        if self.entries.len() == CAPACITY {
            self.entries.pop_front();
        }
        self.entries.push_back((key, placed));
        placed
    }

    /// How many placements are kept.
    pub fn count(&self) -> usize {
        self.entries.len()
    }
}
