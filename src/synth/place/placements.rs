//! The answers to recent placement requests, kept by the placer between performances: the
//! editor re-performs the whole input on every keystroke, and every posture but the one
//! being edited is placed exactly as before. A placement (the elbow's wrist-friendly swivel
//! offset, found by a swivel scan of ~30 arm solves, and the arm it gives) and a place's
//! nudge for the hand's turn (`nudge.rs`, a dozen more solves; a pair's, two dozen) depend
//! only on the arm, its surroundings (both fixed for a placer) and the request, so a request
//! seen again, bit for bit, gets the same answer back without the search.

use std::collections::VecDeque;

use glam::{Quat, Vec3};

use crate::synth::Side;

/// How many answers are kept: a few dozen postures cover a long phrase; the oldest go
/// first.
const CAPACITY: usize = 64;

/// What a placement is asked: the side, the hand point, its target and the hand rotation,
/// by their bits (equal requests, equal answers; no tolerance that could return another
/// posture's arm).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Key {
    side: Side,
    bits: [u32; 10],
}

impl Key {
    pub fn new(side: Side, hand_point: Vec3, target: Vec3, rotation: Quat) -> Key {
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

/// Recent answers, oldest first, by a request's key (a [`Key`], or a pair of them for a
/// pair of hands).
#[derive(Clone, Debug)]
pub struct Recent<V, K = Key> {
    entries: VecDeque<(K, V)>,
}

impl<V, K> Default for Recent<V, K> {
    fn default() -> Self {
        Recent {
            entries: VecDeque::new(),
        }
    }
}

impl<V: Copy, K: PartialEq> Recent<V, K> {
    /// The answer kept for `key`, else `compute`'s, kept for the next time (the oldest
    /// answer goes when the cache is full).
    pub fn get_or_insert_with(&mut self, key: K, compute: impl FnOnce() -> V) -> V {
        if let Some((_, answer)) = self.entries.iter().find(|(k, _)| *k == key) {
            return *answer;
        }
        let answer = compute();
        if self.entries.len() == CAPACITY {
            self.entries.pop_front();
        }
        self.entries.push_back((key, answer));
        answer
    }

    /// Keep `answer` for `key` in place of what was kept (a search's candidates replaced by
    /// the one chosen among them), or as a new answer.
    pub fn replace(&mut self, key: K, answer: V) {
        match self.entries.iter_mut().find(|(k, _)| *k == key) {
            Some(entry) => entry.1 = answer,
            None => {
                if self.entries.len() == CAPACITY {
                    self.entries.pop_front();
                }
                self.entries.push_back((key, answer));
            }
        }
    }

    /// How many answers are kept.
    pub fn count(&self) -> usize {
        self.entries.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(x: f32) -> Key {
        Key::new(
            Side::Right,
            Vec3::ZERO,
            Vec3::new(x, 0.0, 0.0),
            Quat::IDENTITY,
        )
    }

    #[test]
    fn a_replaced_answer_is_what_the_key_gets_next() {
        let mut recent: Recent<u32> = Recent::default();
        assert_eq!(recent.get_or_insert_with(key(1.0), || 7), 7);
        recent.replace(key(1.0), 3);
        assert_eq!(recent.get_or_insert_with(key(1.0), || 9), 3);
        assert_eq!(recent.count(), 1);
        recent.replace(key(2.0), 5);
        assert_eq!(recent.get_or_insert_with(key(2.0), || 9), 5);
        assert_eq!(recent.count(), 2);
    }
}
