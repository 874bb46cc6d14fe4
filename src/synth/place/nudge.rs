//! A place out in space moved a little, within what its location means, to where the hand can
//! be turned as notated (docs/synthesis.md §7, "Places nudged for the hand's turn").
//!
//! A location in neutral space or in front of a body site names a region, not a point: the
//! neutral-space heights lie ≈ 15 cm apart on the default body, the columns ≈ 20 cm, the
//! depths 8–11 cm. At the place itself the wrist often cannot turn the hand as notated,
//! while a signer holds the hand a few centimetres off it and turns it exactly: NGT ALARM's
//! index, up beside the shoulder, was 92° off there and is turned as notated 3 cm further
//! forward and out. The
//! search below moves the place by at most a third of the step to the neighbouring grid
//! point, so the hand still reads as the notated location.

use glam::{Quat, Vec3};

use super::hand_point::{PointRequest, place_hand_point_from};
use super::placements::Key;
use super::placer::Placer;
use super::state::HandState;
use crate::synth::arm::solve::REACH_TOLERANCE;
use crate::synth::arm::{ArmPose, BodyAxes};
use crate::synth::side::Side;

/// A hand turned no further than this from the notated rotation stays where it is (radians):
/// 10°, below which a viewer does not see the difference.
pub(super) const NUDGE_FROM: f32 = 10.0_f32.to_radians();
/// Move along each body axis (m): up, down and sideways 4 cm, in depth 2 cm, each
/// under a third of the step to the neighbouring grid point (heights ≈ 15 cm apart on the
/// default body, columns ≈ 20 cm, depths 8–11 cm).
const NUDGE_UP: f32 = 0.04;
const NUDGE_SIDEWAYS: f32 = 0.04;
const NUDGE_DEPTH: f32 = 0.02;
/// Orientation error a metre of move is worth (rad/m): 4, i.e. moving 4 cm must turn the
/// hand 9° closer.
pub(super) const NUDGE_COST: f32 = 4.0;
/// A nudge is kept only when it turns the hand at least this much closer (radians): 5°.
pub(super) const NUDGE_GAIN: f32 = 5.0_f32.to_radians();
/// How much deeper than before the forearm may run into the torso, or the hand into the
/// head, at a nudged place (m): 1 mm, so that a nudge never buys the turn with a forearm in
/// the chest or a hand in the face.
const BODY_SLACK: f32 = 0.001;

/// A nudge: the move and the placement there.
pub(super) type Nudge = (Vec3, (f32, ArmPose));

impl Placer {
    /// A move of the `side` hand's place at `target` (with `hand_point` there, turned by
    /// `rotation`) that lets the wrist turn the hand clearly closer to the notated rotation,
    /// and the placement there; `None` when the hand is turned as notated, or no nearby place
    /// does better. A place is taken only if the hand reaches it, the wrist stays out of the
    /// torso, and neither the forearm nor (by the IK's own checks) the rest of the arm runs
    /// into the body more than before. The answer is kept for the next time the same place
    /// is asked (the editor re-places every posture on every keystroke); it depends on the
    /// request alone, since the placement at `target` is the placer's own.
    pub(super) fn turn_nudge(
        &self,
        side: Side,
        hand_point: Vec3,
        rotation: Quat,
        target: Vec3,
    ) -> Option<Nudge> {
        let key = Key::new(side, hand_point, target, rotation);
        self.nudges.borrow_mut().get_or_insert_with(key, || {
            let placed = self.solve_placed(side, hand_point, target, rotation);
            self.search_nudge(side, hand_point, rotation, target, placed)
        })
    }

    /// [`Placer::turn_nudge`]'s search, from `placed`, the placement at `target`.
    fn search_nudge(
        &self,
        side: Side,
        hand_point: Vec3,
        rotation: Quat,
        target: Vec3,
        placed: (f32, ArmPose),
    ) -> Option<Nudge> {
        let error = placed.1.orientation_error;
        if error.is_nan() || error <= NUDGE_FROM {
            return None;
        }
        let body = self.limb(side).rig.body;
        let outward = match side {
            Side::Right => -body.left,
            Side::Left => body.left,
        };
        let axes = nudge_axes(&body, outward);
        let rig = &self.limb(side).rig;
        let acceptable = |arm: &ArmPose, at: Vec3| {
            self.clear_as(side, hand_point, (arm, at), &placed.1, REACH_TOLERANCE)
        };
        let cost =
            |offset: Vec3, arm: &ArmPose| arm.orientation_error + NUDGE_COST * offset.length();
        // Each candidate is solved with the place's own elbow offset (one placement, no swivel
        // scan: a few centimetres change the arm little), the winner again in full.
        let quick = |at: Vec3| {
            let request = PointRequest {
                hand_point,
                target: at,
                hand_rotation: rotation,
                swivel_offset: placed.0,
            };
            (
                placed.0,
                place_hand_point_from(rig, &self.environment, &request, None),
            )
        };
        let (offset, _, candidate) =
            descend_box(&axes, (cost(Vec3::ZERO, &placed.1), placed), |offset| {
                let candidate = quick(target + offset);
                acceptable(&candidate.1, target + offset)
                    .then(|| (cost(offset, &candidate.1), candidate))
            });
        let mut best = (offset, candidate);
        if best.0 == Vec3::ZERO {
            return None;
        }
        let full = self.solve_placed(side, hand_point, target + best.0, rotation);
        if acceptable(&full.1, target + best.0) && cost(best.0, &full.1) < cost(best.0, &best.1.1) {
            best.1 = full;
        }
        let gain = error - best.1.1.orientation_error;
        (best.0 != Vec3::ZERO && gain >= NUDGE_GAIN).then_some(best)
    }

    /// Moves of a pair of hands, `first` and `second` (placed on it), that may turn both
    /// clearly closer to their notated rotations, best first: the single hand's box
    /// searched with each hand solved quickly at its moved target (its own elbow offset, one
    /// placement; moving the first hand moves the part the second is placed on by as much),
    /// and the [`PAIR_CANDIDATES`] cheapest moves that gain by that measure kept. The quick
    /// solve misjudges a moved hand whose elbow would swivel elsewhere there, so the caller
    /// places each again in full and keeps the best that still gains (`resolve.rs`). Empty
    /// when the two are within [`NUDGE_FROM`] together. Kept for the next time the same pair
    /// is asked.
    pub(super) fn pair_nudges(&self, first: &HandState, second: &HandState) -> PairMoves {
        self.pair_nudges
            .borrow_mut()
            .get_or_insert_with(pair_key(first, second), || {
                self.search_pair_nudges(first, second)
            })
    }

    /// Keep the move the caller chose among [`Placer::pair_nudges`]' (or none), so the same
    /// pair asked again places that one alone.
    pub(super) fn settle_pair_nudge(
        &self,
        first: &HandState,
        second: &HandState,
        chosen: Option<Vec3>,
    ) {
        let mut moves = [None; PAIR_CANDIDATES];
        moves[0] = chosen;
        self.pair_nudges
            .borrow_mut()
            .replace(pair_key(first, second), moves);
    }

    /// [`Placer::pair_nudges`]'s search.
    fn search_pair_nudges(&self, first: &HandState, second: &HandState) -> PairMoves {
        let mut moves = [None; PAIR_CANDIDATES];
        let before = first.arm.orientation_error + second.arm.orientation_error;
        if before.is_nan() || before <= NUDGE_FROM {
            return moves;
        }
        let quick = |hand: &HandState, offset: Vec3| {
            let at = hand.target + offset;
            let request = PointRequest {
                hand_point: hand.hand_point,
                target: at,
                hand_rotation: hand.rotation,
                swivel_offset: hand.swivel_offset,
            };
            let rig = &self.limb(hand.side).rig;
            let arm = place_hand_point_from(rig, &self.environment, &request, None);
            self.keeps_clear(hand, &arm, at)
                .then_some(arm.orientation_error)
        };
        let body = self.limb(first.side).rig.body;
        let axes = nudge_axes(&body, body.outward(first.side));
        let mut gaining = Vec::new();
        descend_box(&axes, (before, ()), |offset| {
            let turned = quick(first, offset)? + quick(second, offset)?;
            let cost = turned + NUDGE_COST * offset.length();
            if before - turned >= NUDGE_GAIN && gaining.iter().all(|&(_, o)| o != offset) {
                gaining.push((cost, offset));
            }
            Some((cost, ()))
        });
        gaining.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (slot, (_, offset)) in moves.iter_mut().zip(gaining) {
            *slot = Some(offset);
        }
        moves
    }

    /// Whether `arm`, holding `hand`'s part at `at` (a pair's hand moved), is no worse for
    /// the body than the hand's own arm ([`Placer::clear_as`]), reaching as well as it did
    /// (within the tolerance).
    pub(super) fn keeps_clear(&self, hand: &HandState, arm: &ArmPose, at: Vec3) -> bool {
        let miss = hand.reached_point().distance(hand.target);
        let reach = REACH_TOLERANCE.max(miss);
        self.clear_as(hand.side, hand.hand_point, (arm, at), &hand.arm, reach)
    }

    /// Whether `arm`, holding `hand_point` at `at` (a nudged place), is no worse for the
    /// body than `before`, the arm at the place itself: it reaches within `reach` (m), its
    /// wrist is out of the torso, it runs no deeper into the body (`Placer::body_depth`),
    /// and it breaks no constraint `before` kept.
    fn clear_as(
        &self,
        side: Side,
        hand_point: Vec3,
        (arm, at): (&ArmPose, Vec3),
        before: &ArmPose,
        reach: f32,
    ) -> bool {
        (arm.wrist + arm.hand_rotation * hand_point).distance(at) <= reach
            && self.wrist_push(side, arm.wrist, at) == Vec3::ZERO
            && self.body_depth(side, arm) <= self.body_depth(side, before) + BODY_SLACK
            && (before.constraints_violated || !arm.constraints_violated)
    }
}

/// How many of a pair's cheapest moves by the quick solve are placed again in full: 3. Over
/// NGT (metrics, 60 fps) orientation-missed went 1,159 → 1,091 signs with the quick search's
/// best alone, → 1,055 with these three, → 1,048 with every candidate placed in full, which
/// made placing a new two-handed posture ten times dearer (2.96 ms against 0.30 ms).
pub(super) const PAIR_CANDIDATES: usize = 3;

/// A pair's candidate moves, best first.
pub(super) type PairMoves = [Option<Vec3>; PAIR_CANDIDATES];

/// What a pair's nudge is kept by: both hands' requests.
fn pair_key(first: &HandState, second: &HandState) -> (Key, Key) {
    let key = |hand: &HandState| Key::new(hand.side, hand.hand_point, hand.target, hand.rotation);
    (key(first), key(second))
}

/// The axes of a place's box and how far it reaches along each (m): up and down, in depth,
/// and sideways (`outward` first, so mirrored hands search in mirrored order).
pub(super) fn nudge_axes(body: &BodyAxes, outward: Vec3) -> [(Vec3, f32); 3] {
    [
        (body.up, NUDGE_UP),
        (body.forward, NUDGE_DEPTH),
        (outward, NUDGE_SIDEWAYS),
    ]
}

/// Coordinate descent over a box's corners, edge midpoints and face centres (`axes`: each
/// direction and its extent either way): each round sets one axis to either end of its
/// range, from the best offset so far, until a round improves nothing. `evaluate(offset)`
/// is a candidate's cost and what it found, `None` when it is not acceptable; `start` is the
/// zero offset's. The best offset, its cost and what it found.
pub(super) fn descend_box<T>(
    axes: &[(Vec3, f32); 3],
    start: (f32, T),
    mut evaluate: impl FnMut(Vec3) -> Option<(f32, T)>,
) -> (Vec3, f32, T) {
    let (mut best_cost, mut best_found) = start;
    let mut best = Vec3::ZERO;
    for _ in 0..axes.len() {
        let centre = best;
        let mut improved = false;
        for &(axis, extent) in axes {
            for end in [extent, -extent] {
                let offset = centre + axis * (end - centre.dot(axis));
                if offset == centre {
                    continue;
                }
                if let Some((cost, found)) = evaluate(offset)
                    && cost < best_cost
                {
                    (best, best_cost, best_found, improved) = (offset, cost, found, true);
                }
            }
        }
        if !improved {
            break;
        }
    }
    (best, best_cost, best_found)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;

    /// Over a grid of places in front of the body and of hand turns: every nudge stays in
    /// its box, reaches its place and turns the hand at least `NUDGE_GAIN` closer; and some
    /// places are nudged (else the test would prove nothing).
    #[test]
    fn nudges_stay_within_the_location_and_pay_for_themselves() {
        let avatar = default_avatar();
        let placer = Placer::new(&avatar, Side::Right).expect("rig");
        let rig = &placer.limb(Side::Right).rig;
        let body = rig.body;
        let mut nudged = 0;
        for (up, forward, across) in [(-0.25, 0.3, 0.0), (0.0, 0.25, -0.15), (0.05, 0.2, 0.05)] {
            let target = rig.shoulder + body.up * up + body.forward * forward + body.left * across;
            for step in 0..12 {
                let angle = step as f32 * 0.5;
                let rotation = Quat::from_axis_angle(
                    Vec3::new(angle.cos(), angle.sin(), 0.5).normalize(),
                    angle,
                );
                let placed = placer.solve_placed(Side::Right, Vec3::ZERO, target, rotation);
                let Some((by, moved)) =
                    placer.turn_nudge(Side::Right, Vec3::ZERO, rotation, target)
                else {
                    continue;
                };
                nudged += 1;
                assert!(by.dot(body.up).abs() <= NUDGE_UP + 1e-3, "{by}");
                assert!(by.dot(body.forward).abs() <= NUDGE_DEPTH + 1e-3, "{by}");
                assert!(by.dot(body.left).abs() <= NUDGE_SIDEWAYS + 1e-3, "{by}");
                assert!(moved.1.wrist.distance(target + by) <= REACH_TOLERANCE);
                let gain = placed.1.orientation_error - moved.1.orientation_error;
                assert!(gain >= NUDGE_GAIN, "{}°", gain.to_degrees());
            }
        }
        assert!(nudged > 0, "no place was nudged");
    }

    /// A place asked again gets the kept answer, bit for bit, without a new search.
    #[test]
    fn a_place_asked_again_gets_the_kept_nudge() {
        let avatar = default_avatar();
        let placer = Placer::new(&avatar, Side::Right).expect("rig");
        let rig = &placer.limb(Side::Right).rig;
        let target = rig.shoulder + rig.body.forward * 0.25 + rig.body.up * 0.05;
        let rotation = Quat::from_rotation_x(-1.2);
        let first = placer.turn_nudge(Side::Right, Vec3::ZERO, rotation, target);
        let kept = placer.nudges.borrow().count();
        let again = placer.turn_nudge(Side::Right, Vec3::ZERO, rotation, target);
        assert_eq!(first, again);
        assert_eq!(placer.nudges.borrow().count(), kept);
        let moved = target + rig.body.up * 0.01;
        placer.turn_nudge(Side::Right, Vec3::ZERO, rotation, moved);
        assert_eq!(placer.nudges.borrow().count(), kept + 1);
    }
}
