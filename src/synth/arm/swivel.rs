//! Choosing the swivel angle ψ (§3.2, Kennaway 2001): the elbow hangs a little out from the
//! shoulder–wrist line, swings further out as the wrist crosses the body and as it rises,
//! and is pushed out of the torso and head when the preferred angle would put it there or
//! would break the shoulder's limits.

use glam::Vec3;

use super::limits::ShoulderAngles;
use super::two_bone::{BodyAxes, ElbowCircle, RestArm, SwivelFamily, TwoBoneSolution};
use crate::metrics::Capsule;
use crate::synth::Side;

/// ψ for a relaxed arm with the wrist in front of its own shoulder: 15°, inside the 10–25°
/// of relaxed arms (§3.2) and near the incumbent's 10–20° "elbow direction" defaults.
pub const SWIVEL_RELAXED: f32 = 15.0_f32.to_radians();
/// ψ for reaches to the opposite shoulder, ear or cheek: 65°, inside §3.2's 60–80°.
pub const SWIVEL_CROSSED: f32 = 65.0_f32.to_radians();
/// Crossing (wrist displacement toward the midline in half-shoulder-widths) at which the
/// elbow starts to swing out: half way to the midline.
const CROSSING_START: f32 = 0.5;
/// Crossing at which the elbow is fully out: the wrist one half-width past the midline,
/// i.e. in front of the opposite shoulder.
const CROSSING_FULL: f32 = 2.0;
/// Extra ψ per arm length the wrist rises above the shoulder: raised hands lift the elbow
/// (§3.2); 30° per arm length matches the incumbent's "up 30°" elbow default.
const SWIVEL_PER_RAISE: f32 = 30.0_f32.to_radians();
/// Largest ψ the heuristic asks for: beyond 90° the elbow would be above the line.
const SWIVEL_MAX: f32 = 90.0_f32.to_radians();
/// Step of the search outward/inward from the preferred ψ when it is infeasible.
const SEARCH_STEP: f32 = 5.0_f32.to_radians();
/// How far the search goes either way from the preferred ψ.
const SEARCH_SPAN: f32 = 150.0_f32.to_radians();
/// Bisection rounds refining the feasible boundary: 5°/2⁶ ≈ 0.08°.
const REFINE_ROUNDS: usize = 6;

/// What the swivel search has to keep the arm clear of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwivelConstraints {
    /// Torso proxy (capsule); the upper arm's distal half, the elbow and the forearm's
    /// proximal half keep clear of it.
    pub torso: Option<Capsule>,
    /// Head proxy; the whole forearm keeps clear of it (the hand may touch the face).
    pub head: Option<Capsule>,
    /// Upper-arm radius at the elbow (m).
    pub upper_arm_radius: f32,
    /// Forearm radius (m).
    pub forearm_radius: f32,
    /// Minimum gap wanted between the arm's surface and torso/head (m).
    pub clearance: f32,
    /// Elbow → wrist in the rest pose (m): with the solved forearm rotation it gives the
    /// wrist, which is not the circle's far end when that is a point of the hand.
    pub forearm: Vec3,
}

/// The swivel angle chosen and why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwivelChoice {
    /// The angle used (radians).
    pub swivel: f32,
    /// The heuristic's preferred angle before constraints.
    pub preferred: f32,
    /// True when no angle satisfied every constraint; `swivel` then has the least violation.
    pub infeasible: bool,
    /// The arm solved at `swivel` (as `solve_on_circle` solves it).
    pub arm: TwoBoneSolution,
}

/// The heuristic ψ (before constraints) for a wrist target: relaxed + crossing + raise.
///
/// `midline` is any point of the body's mid-sagittal plane; crossing is measured as the
/// wrist's displacement from the shoulder toward (and past) it in half-shoulder-widths.
pub fn preferred_swivel(
    shoulder: Vec3,
    wrist: Vec3,
    midline: Vec3,
    arm_length: f32,
    side: Side,
    body: &BodyAxes,
) -> f32 {
    let outward = body.outward(side);
    let half_width = (shoulder - midline).dot(outward).abs().max(1e-3);
    let crossing = (shoulder - wrist).dot(outward) / half_width;
    let f = smoothstep(CROSSING_START, CROSSING_FULL, crossing);
    let raise = ((wrist - shoulder).dot(body.up) / arm_length.max(1e-3)).max(0.0);
    (SWIVEL_RELAXED + (SWIVEL_CROSSED - SWIVEL_RELAXED) * f + SWIVEL_PER_RAISE * raise)
        .min(SWIVEL_MAX)
}

/// How badly swivel `psi` violates the constraints (0 = acceptable): penetration depths
/// into the clearance zones plus shoulder limit excess (metres and radians added; both are
/// only compared with 0 or with each other for the same arm). Every term is ≥ 0, so once the
/// sum reaches `bound` the rest is left out: the search only asks whether a swivel is
/// acceptable and whether it is less bad than the least so far, and a partial sum at or over
/// that answers both as the whole would. A search that finds no acceptable swivel tries all
/// 61, and most of them are already worse than the least on the torso alone.
#[allow(clippy::too_many_arguments)]
fn violation(
    family: &SwivelFamily,
    shoulder: Vec3,
    rest: &RestArm,
    psi: f32,
    side: Side,
    body: &BodyAxes,
    limits: &SwivelConstraints,
    bound: f32,
) -> f32 {
    let solution = family.at(psi);
    let elbow = solution.elbow;
    let wrist = elbow + solution.forearm_rotation * limits.forearm;
    let mut v = 0.0;
    let fore_mid = elbow.lerp(wrist, 0.5);
    if let Some(torso) = &limits.torso {
        // The upper arm's distal half (its proximal end is at the shoulder, on the torso's
        // edge by construction) and the elbow.
        let upper_mid = shoulder.lerp(elbow, 0.5);
        v += (limits.upper_arm_radius + limits.clearance
            - torso.segment_distance(upper_mid, elbow))
        .max(0.0);
        v += (limits.forearm_radius + limits.clearance - torso.segment_distance(elbow, fore_mid))
            .max(0.0);
        if v >= bound {
            return v;
        }
    }
    if let Some(head) = &limits.head {
        // The wrist's own nearness to the head is the notation's (a hand at the face, the
        // same for every ψ): only the forearm coming nearer than its wrist counts. Counting
        // it made every elbow infeasible for a hand before the eyes, and the least-bad one
        // was raised over the head (NGT MAXIMA).
        let wanted = limits.forearm_radius + limits.clearance;
        // Every point of the forearm lies within half its length of its middle, so a
        // middle that far from the head plus the gap wanted is clear (the usual case: the
        // hand below the face), and the two segment distances are not needed.
        let clear = head.point_distance(fore_mid) - 0.5 * elbow.distance(wrist) >= wanted;
        if !clear {
            let allowed = wanted.min(head.segment_distance(wrist, wrist));
            v += (allowed - head.segment_distance(elbow, wrist)).max(0.0);
        }
        if v >= bound {
            return v;
        }
    }
    let angles = ShoulderAngles::from_rotation(
        solution.shoulder_rotation,
        rest.upper_arm_axis,
        rest.hinge_axis,
        side,
        body,
    );
    v + angles.excess()
}

/// Choose ψ: the preferred angle if it is feasible, else the feasible angle nearest to it
/// (searching both ways in 5° steps, then refining the boundary), else the least-bad one.
#[allow(clippy::too_many_arguments)]
pub fn choose_swivel(
    circle: &ElbowCircle,
    shoulder: Vec3,
    rest: &RestArm,
    preferred: f32,
    side: Side,
    body: &BodyAxes,
    limits: &SwivelConstraints,
) -> SwivelChoice {
    let family = SwivelFamily::new(circle, shoulder, rest);
    let bad =
        |psi: f32, bound: f32| violation(&family, shoulder, rest, psi, side, body, limits, bound);
    let at_preferred = bad(preferred, f32::INFINITY);
    if at_preferred == 0.0 {
        return SwivelChoice {
            swivel: preferred,
            preferred,
            infeasible: false,
            arm: family.at(preferred),
        };
    }
    let steps = (SEARCH_SPAN / SEARCH_STEP) as usize;
    let mut least = (at_preferred, preferred);
    for k in 1..=steps {
        // Outward first: the seed's rule moves the elbow away from the body.
        for dir in [1.0, -1.0] {
            let psi = preferred + dir * k as f32 * SEARCH_STEP;
            // `least.0` > 0 here, so a sum cut off at it is neither 0 nor less than it.
            let b = bad(psi, least.0);
            if b == 0.0 {
                let (mut infeasible_psi, mut ok) = (psi - dir * SEARCH_STEP, psi);
                for _ in 0..REFINE_ROUNDS {
                    let mid = 0.5 * (infeasible_psi + ok);
                    if bad(mid, f32::MIN_POSITIVE) == 0.0 {
                        ok = mid
                    } else {
                        infeasible_psi = mid
                    }
                }
                return SwivelChoice {
                    swivel: ok,
                    preferred,
                    infeasible: false,
                    arm: family.at(ok),
                };
            }
            if b < least.0 {
                least = (b, psi);
            }
        }
    }
    SwivelChoice {
        swivel: least.1,
        preferred,
        infeasible: true,
        arm: family.at(least.1),
    }
}

fn smoothstep(edge0: f32, edge1: f32, x: f32) -> f32 {
    let t = ((x - edge0) / (edge1 - edge0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}
