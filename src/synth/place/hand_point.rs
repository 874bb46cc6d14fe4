//! Putting a point of the hand (a fingertip, the palm) on a target with the hand turned as
//! wanted, as far as the wrist allows, with an elbow placed so the wrist can.
//!
//! Three steps, each cheap:
//! 1. The swivel: the seed's rules choose the elbow from the wrist position alone, which can
//!    leave the wrist unable to turn the hand as notated (a fingers-up hand in front of the
//!    chest needs the elbow out and low). [`wrist_friendly_offset`] finds, once per posture,
//!    how far to turn the elbow about the shoulder–wrist axis from the rules' angle: the
//!    swivel is sampled ±90° in 10° steps and refined, each sample costing its orientation
//!    miss plus a little per degree from the rules' angle, and the sample nearest the rules
//!    within 5° of the cheapest is kept. (A closed-form "least wrist swing" angle missed
//!    the best elbow: pronation and the wrist's elliptical cone, not the swing alone, decide
//!    what is reachable.) The offset is kept with the hand, so along a movement the elbow
//!    follows the rules' continuous angle plus a constant.
//! 2. The wrist target: hand point minus the turned hand offset; one IK solve reaches it
//!    exactly when the rotation is reachable (the usual case).
//! 3. Otherwise the wrist's angles are held and the point, now riding on the forearm, is
//!    placed in closed form ([`reach_point`]), the elbow as near the plain solve's as it can
//!    be (so switching between the two from one frame to the next does not move it); asking
//!    instead each round for the rotation the previous round reached does not converge (the
//!    reachable rotation changes with the forearm, which moves with the wrist).

use glam::{Quat, Vec3};

use super::point_reach::{HeldWrist, reach_point};
use crate::synth::arm::solve::ORIENTATION_TOLERANCE;
use crate::synth::arm::{
    ArmEnvironment, ArmPose, ArmRig, WristReach, solve_reach, split_hand_rotation,
};

/// Rounds of "hold the reached wrist angles, place the point exactly, re-aim from the new
/// forearm" when the wanted rotation is beyond the wrist's limits: the first places the point,
/// the others only bring the hand closer to the wanted rotation (each is one closed-form
/// solve); 3 rounds, after which the gain seen is below 1°.
const HELD_ROTATION_ROUNDS: usize = 3;
/// A placement that misses by this much less (m) is better whatever its orientation: 0.1 mm.
const REACH_MARGIN: f32 = 1e-4;
/// Among placements that reach, a later candidate must turn the hand this much closer to
/// the wanted rotation to be taken (radians, 5°): near-equal candidates can be very different
/// arm postures, and preferring the earlier one keeps mirrored and neighbouring targets on
/// the same choice.
const ORIENTATION_MARGIN: f32 = 5.0_f32.to_radians();
/// The twist alone and the straight wrist are tried only when the rotation the first solve
/// reached, held, leaves the hand further than this from the wanted one or misses the point
/// (radians, 20°, the elbow's costs counted). They are for a wrist far off: over NGT and
/// hearai at 60 fps they won 5,316 of 192,231 held placements, and 31 of the 104,151 where
/// the reached rotation was within 20°; skipping them there left every corpus metric as it
/// was, and a frame's point solve is two closed-form solves cheaper.
const ALTERNATIVES_BEYOND: f32 = 20.0_f32.to_radians();
/// Placement is exact once the hand point is this close to its target (m): 0.01 mm.
const PLACEMENT_TOLERANCE: f32 = 1e-5;
/// The elbow's swivel is searched this far either way from the rules' angle (radians,
/// 120°): beyond it the elbow would be above the shoulder–wrist line on the far side.
const SWIVEL_SPAN: f32 = 90.0_f32.to_radians();
/// Step of the coarse swivel search (radians, 10°): the wrist's reachable rotations change
/// smoothly with the swivel, and the refinement below narrows the best sample to ≈ 0.3°.
const SWIVEL_STEP: f32 = 10.0_f32.to_radians();
/// Halvings of the step around the best coarse sample.
const SWIVEL_REFINE_ROUNDS: usize = 5;
/// Orientation error (radians) a radian of swivel away from the rules' angle is worth:
/// 0.1, i.e. the elbow moves 10° from its natural place only to turn the hand 1° closer;
/// among near-equal wrists it keeps the natural elbow.
const SWIVEL_COST: f32 = 0.1;
/// Orientation error (radians) a metre of elbow above the shoulder is worth: 3.5, i.e. an
/// elbow raised 10 cm over the shoulder must turn the hand 20° closer to be chosen. Signers
/// lift the elbow over the shoulder only to reach above the head; for a hand at the face a
/// raised elbow with the forearm hanging from it reads as a pose, not a sign.
const ELBOW_RAISE_COST: f32 = 3.5;
/// Orientation error (radians) a metre of elbow inside [`MIDLINE_MARGIN`] is worth: 10,
/// i.e. an elbow on the midline must turn the hand 29° closer to be chosen. Even reaching
/// across the body a signer's elbow stays on its own side; chosen for the wrist alone it
/// crossed over (NGT PERSOON's and ANNULEREN's right elbows ≈ 3 cm past the midline).
const ELBOW_MIDLINE_COST: f32 = 10.0;
/// How near the body's midline an elbow comes before that costs (m): 5 cm.
const MIDLINE_MARGIN: f32 = 0.05;
/// Orientation error (radians) a metre of elbow tucked in toward the midline under a hand
/// out to its side is worth: 10, counted up to [`TUCKED_BAND`]. The forearm then points out
/// across the chest from an elbow in front of the sternum, a posture no signer takes for a
/// hand at its own shoulder or cheek; chosen for the wrist alone it put NGT VERVANGEN's
/// right elbow 4 cm from the midline and the cross-fade out of it 15 cm into the chest, and
/// the left arms of hearai's two hands at the cheeks into the torso (hearai penetration
/// warnings 70 → 11 signs, NGT 343 → 331, for finger-direction p90 49.7° → 57.6° and
/// 32.3° → 32.9°).
const ELBOW_TUCKED_COST: f32 = 10.0;
/// How near the midline (m) an elbow under a hand further out costs: 15 cm, about the
/// width of the chest's front either side of the sternum.
const TUCKED_BAND: f32 = 0.15;
/// Cost of an arm that runs into the body where the rules' arm did not: more than any
/// orientation error.
const COLLISION_COST: f32 = 10.0;

/// One placement: which point of the hand, where, turned how, and the elbow's offset from
/// the seed's swivel angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointRequest {
    /// The hand point relative to the wrist centre, hand rest frame (m).
    pub hand_point: Vec3,
    /// Where it must be (m, world).
    pub target: Vec3,
    /// The wanted hand rotation (world, from rest).
    pub hand_rotation: Quat,
    /// Added to the seed's swivel angle (radians), from [`wrist_friendly_offset`].
    pub swivel_offset: f32,
}

/// What an elbow out of a signer's way costs, in radians of orientation error: raised
/// over the shoulder ([`ELBOW_RAISE_COST`] per metre above it), brought within
/// [`MIDLINE_MARGIN`] of the body's midline or past it ([`ELBOW_MIDLINE_COST`] per metre),
/// or tucked in within [`TUCKED_BAND`] of the midline with the wrist further out
/// ([`ELBOW_TUCKED_COST`] per metre, of the lesser of the two distances: an elbow in front
/// of the sternum is natural when the hand crosses the body, not when it is out at its own
/// side).
fn elbow_cost(rig: &ArmRig, arm: &ArmPose) -> f32 {
    let outward_axis = rig.body.outward(rig.side);
    let outward = (arm.elbow - rig.midline).dot(outward_axis);
    let wrist_further_out = (arm.wrist - arm.elbow).dot(outward_axis);
    ELBOW_RAISE_COST * (arm.elbow - arm.shoulder).dot(rig.body.up).max(0.0)
        + ELBOW_MIDLINE_COST * (MIDLINE_MARGIN - outward).max(0.0)
        + ELBOW_TUCKED_COST * wrist_further_out.min(TUCKED_BAND - outward).max(0.0)
}

/// How far (radians) to swivel the elbow from the seed's angle so that the wrist can turn
/// the hand as wanted at this target; 0 when it can already.
pub fn wrist_friendly_offset(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    hand_point: Vec3,
    target: Vec3,
    hand_rotation: Quat,
) -> f32 {
    // One wrist at many swivel angles: its clavicle help and elbow circle are shared.
    let reach = WristReach::new(rig, target - hand_rotation * hand_point, true);
    let wanted = Some(hand_rotation);
    let natural = solve_reach(rig, environment, &reach, wanted, None);
    if natural.orientation_error <= ORIENTATION_TOLERANCE {
        return 0.0;
    }
    let rules = reach.rules_swivel(rig);
    let solve = |offset: f32| solve_reach(rig, environment, &reach, wanted, Some(rules + offset));
    // The swivel's cost: the orientation missed, plus a little for every degree the elbow
    // moves from the rules' angle, plus an elbow raised or near the midline, plus a
    // prohibitive cost for a collision the rules' elbow did not have.
    let cost = |arm: &ArmPose| {
        let collision = arm.constraints_violated && !natural.constraints_violated;
        arm.orientation_error
            + SWIVEL_COST * (arm.swivel - rules).abs()
            + elbow_cost(rig, arm)
            + if collision { COLLISION_COST } else { 0.0 }
    };
    let coarse = (SWIVEL_SPAN / SWIVEL_STEP).round() as i32;
    let mut samples = vec![(cost(&natural), natural.swivel - rules)];
    for k in -coarse..=coarse {
        let arm = solve(k as f32 * SWIVEL_STEP);
        samples.push((cost(&arm), arm.swivel - rules));
    }
    // Of the samples within a margin of the cheapest, the elbow nearest the rules' angle:
    // near-equal minima far apart would otherwise be chosen by rounding, and mirrored or
    // neighbouring targets could take different ones.
    let cheapest = samples.iter().map(|s| s.0).fold(f32::INFINITY, f32::min);
    let mut best = samples
        .into_iter()
        .filter(|s| s.0 <= cheapest + ORIENTATION_MARGIN)
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .unwrap_or((cheapest, 0.0));
    // Refine around the best sample by halving steps.
    let mut step = SWIVEL_STEP * 0.5;
    for _ in 0..SWIVEL_REFINE_ROUNDS {
        for offset in [best.1 - step, best.1 + step] {
            let arm = solve(offset);
            let c = cost(&arm);
            if c < best.0 {
                best = (c, arm.swivel - rules);
            }
        }
        step *= 0.5;
    }
    best.1
}

/// Solve the arm so that `hand_point` (relative to the wrist in the hand's rest frame, e.g.
/// a fingertip from `HandPose::tips`) lands on `target` with the hand turned by
/// `hand_rotation` (world, from rest) as far as the wrist allows, the elbow by the seed's
/// rules alone.
pub fn place_hand_point(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    hand_point: Vec3,
    target: Vec3,
    hand_rotation: Quat,
) -> ArmPose {
    let request = PointRequest {
        hand_point,
        target,
        hand_rotation,
        swivel_offset: 0.0,
    };
    place_hand_point_from(rig, environment, &request, None)
}

/// Place a hand point as `request` says, warm-started from the previous frame's arm when a
/// target moves along a path: the first wrist target then already allows for the wrist's
/// limits (and when the wanted rotation is beyond them, the previous frame's wrist angles
/// are tried first), so the search usually ends after one solve. The pose's
/// `orientation_error` is against `request.hand_rotation`.
pub fn place_hand_point_from(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    request: &PointRequest,
    warm: Option<&ArmPose>,
) -> ArmPose {
    let PointRequest {
        hand_point,
        target,
        hand_rotation,
        swivel_offset,
    } = *request;
    let miss = |arm: &ArmPose| (arm.wrist + arm.hand_rotation * hand_point).distance(target);
    let untwisted = |arm: &ArmPose| {
        (arm.forearm_rotation * rig.hand_rest.twist(arm.pronation).conjugate()).normalize()
    };
    let place = |held: &HeldWrist, near: &ArmPose| {
        reach_point(
            rig,
            environment,
            held,
            request,
            near.elbow_flexion,
            near.elbow,
        )
    };
    // Along a path, the previous frame's wrist angles usually still place the point: tried
    // first when the wrist could not reach the wanted rotation there (one solve), after the
    // plain solve otherwise.
    let held_from = |previous: &ArmPose| place(&HeldWrist::of(previous, &rig.hand_rest), previous);
    let previous_held = warm.filter(|arm| arm.orientation_error > ORIENTATION_TOLERANCE);
    if let Some(previous) = previous_held {
        let arm = held_from(previous);
        if miss(&arm) < PLACEMENT_TOLERANCE {
            return arm;
        }
    }
    let first_guess = warm.map_or(hand_rotation, |arm| arm.hand_rotation);
    // The rules' angle plus the offset; the rules alone when the offset is zero.
    let reach = WristReach::new(rig, target - first_guess * hand_point, true);
    let swivel = (swivel_offset != 0.0).then(|| reach.rules_swivel(rig) + swivel_offset);
    let first = solve_reach(rig, environment, &reach, Some(hand_rotation), swivel);
    if miss(&first) < PLACEMENT_TOLERANCE {
        return first;
    }
    if let Some(previous) = warm.filter(|_| previous_held.is_none()) {
        let arm = held_from(previous);
        if miss(&arm) < PLACEMENT_TOLERANCE {
            return arm;
        }
    }
    // A placement that reaches as well wins when it turns the hand clearly closer, an elbow
    // raised over the shoulder or near the midline counted against it.
    let better = |a: &ArmPose, b: &ArmPose| {
        let (ma, mb) = (miss(a), miss(b));
        if (ma - mb).abs() > REACH_MARGIN {
            ma < mb
        } else {
            a.orientation_error + elbow_cost(rig, a) + ORIENTATION_MARGIN
                < b.orientation_error + elbow_cost(rig, b)
        }
    };
    // Candidate held rotations: what the first solve reached, the same forearm twist with
    // the wrist straight, and the hand in line with the forearm. The one that places the
    // point and turns the hand closest to the wanted rotation is refined.
    let reached = HeldWrist::of(&first, &rig.hand_rest);
    let twist_only = HeldWrist::twisted(first.pronation, &rig.hand_rest);
    // Nothing is better than a placement that reaches within the margin with the hand
    // within the margin of the wanted rotation (`better`'s costs are never negative), so
    // the search ends there, on exactly what the whole search would choose; and the
    // alternatives to the reached rotation are for a hand left far off.
    let within = |arm: &ArmPose, cost: f32| {
        miss(arm) <= REACH_MARGIN && arm.orientation_error + elbow_cost(rig, arm) <= cost
    };
    let unbeatable = |arm: &ArmPose| within(arm, ORIENTATION_MARGIN);
    let candidates = [
        (reached, ORIENTATION_MARGIN),
        (twist_only, ALTERNATIVES_BEYOND),
        (HeldWrist::twisted(0.0, &rig.hand_rest), ALTERNATIVES_BEYOND),
    ];
    let mut best = first;
    for (held, enough) in candidates {
        if within(&best, enough) {
            break;
        }
        let arm = place(&held, &first);
        if better(&arm, &best) {
            best = arm;
        }
    }
    for _ in 0..HELD_ROTATION_ROUNDS {
        if unbeatable(&best) {
            break;
        }
        let forearm = untwisted(&best);
        let split = split_hand_rotation(forearm, hand_rotation, &rig.hand_rest);
        let held = HeldWrist {
            rotation: forearm.conjugate() * split.achieved,
            pronation: split.pronation,
            flexion: split.flexion,
            deviation: split.deviation,
        };
        // A held rotation turned less than the margin moves the hand about as little, so it
        // cannot turn it the margin closer: 97.5 % of rounds over the corpora were placed
        // only to be rejected.
        if held
            .rotation
            .angle_between(forearm.conjugate() * best.hand_rotation)
            < ORIENTATION_MARGIN
        {
            break;
        }
        let arm = place(&held, &best);
        if !better(&arm, &best) {
            break;
        }
        best = arm;
    }
    best
}
