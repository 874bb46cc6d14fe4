//! The thumb's contact solve: the thumb's touching part brought onto its target (finger
//! tips, a part of a finger, a fixed point of the palm) by damped least squares on its four
//! angles and a common curl scale of the fingers it meets, within the avatar's ranges.

use glam::{Mat3, Vec3};

use super::digits::{finger_part_point, thumb_part_point};
use super::geometry::{HandGeometry, finger_positions};
use super::solve::{FingerAngles, ThumbAngles, clamp_thumb};
use super::tables::FULL_FLEXION_DEG;
use crate::phonology::FingerPart;

/// Iteration cap of the contact solver; it converges (or stalls at the thumb's range, see
/// [`STALL_ROUNDS`]) in < 20 on human hand proportions.
const CONTACT_ITERATIONS: usize = 100;
/// A step that brings the thumb tip less than this much closer (m, 1 µm) gains nothing…
const STALL_GAIN: f32 = 1e-6;
/// …and after this many such steps in a row the thumb is as close as its ranges allow.
const STALL_ROUNDS: usize = 3;
/// Damping of the least-squares step (m): keeps steps small near singular thumb poses.
const CONTACT_DAMPING: f32 = 1e-3;
/// Pull toward the preferred thumb pose in the redundant directions, per iteration.
const PREFERENCE_GAIN: f32 = 0.1;
/// Range of the finger-curl scale the contact solver may use.
const CURL_SCALE_RANGE: [f32; 2] = [0.2, 2.0];
/// Finite-difference step for the solver's Jacobian (radians): 1e-3 keeps f32 rounding
/// (1e-7 m on a 0.1 m lever) well below the 1e-4 m-per-radian signal.
const JACOBIAN_STEP: f32 = 1e-3;

/// Direction from the finger tip to the thumb tip across a cee's opening, in the right-hand
/// frame: proximal (toward the wrist) and a little palmar and radial, as in the cee glyph.
const CEE_OPENING_DIRECTION: Vec3 = Vec3::new(0.3, 0.9, 0.3);

/// What the thumb's touching part must meet.
#[derive(Debug, Clone, Copy)]
pub(super) enum ThumbTarget {
    /// The mean tip of the fingers it meets (plus a gap for cee shapes).
    Tips,
    /// A part of one finger that curls with the pinch (NGT F: the index's nail).
    Part(usize, FingerPart),
    /// A fixed point (thumb across or enclosed, a finger posed already).
    Fixed(Vec3),
}

/// The thumb's touching part (its tip unless notated) must meet its target, while the
/// opposing fingers curl by a common scale.
pub(super) struct ContactProblem<'a> {
    pub(super) geometry: &'a HandGeometry,
    /// The fingers whose mean tip the thumb meets.
    pub(super) fingers: [bool; 4],
    /// Each finger's curl at scale 1, MCP / PIP / DIP (radians).
    pub(super) curl: [[f32; 3]; 4],
    /// Each finger's carpometacarpal flexion (radians; a closed finger's palm cupping).
    pub(super) cupping: [f32; 4],
    pub(super) spread: [f32; 4],
    pub(super) gap: f32,
    pub(super) target: ThumbTarget,
    /// The part of the thumb that touches.
    pub(super) thumb_part: FingerPart,
    /// Residual (m) at which the solve stops.
    pub(super) tolerance: f32,
}

impl ContactProblem<'_> {
    /// Finger `i` curled by `scale`, each joint stopping at its full flexion (a bend
    /// profile scaled up would pass it: `hooked` × 2 is a PIP of 200°).
    pub(super) fn finger(&self, i: usize, scale: f32) -> FingerAngles {
        let curled = |k: usize| (self.curl[i][k] * scale).min(FULL_FLEXION_DEG[k].to_radians());
        FingerAngles {
            cmc: self.cupping[i],
            mcp: curled(0),
            spread: self.spread[i],
            pip: curled(1),
            dip: curled(2),
        }
    }

    fn target(&self, scale: f32) -> Vec3 {
        match self.target {
            ThumbTarget::Fixed(point) => return point,
            ThumbTarget::Part(finger, part) => {
                return finger_part_point(self.geometry, finger, &self.finger(finger, scale), part);
            }
            ThumbTarget::Tips => {}
        }
        let mut sum = Vec3::ZERO;
        let mut n = 0.0;
        for i in 0..4 {
            if self.fingers[i] {
                let f = self.finger(i, scale);
                sum += finger_positions(&self.geometry.fingers[i], &f.local_rotations())[3];
                n += 1.0;
            }
        }
        sum / n + CEE_OPENING_DIRECTION.normalize() * self.gap
    }

    fn residual(&self, x: &[f32; 5]) -> Vec3 {
        let thumb = ThumbAngles::from_array([x[0], x[1], x[2], x[3]]);
        thumb_part_point(self.geometry, &thumb, self.thumb_part) - self.target(x[4])
    }

    fn clamp(&self, x: &mut [f32; 5]) {
        let thumb = ThumbAngles::from_array([x[0], x[1], x[2], x[3]]);
        let thumb = clamp_thumb(thumb, self.geometry).to_array();
        x[..4].copy_from_slice(&thumb);
        x[4] = x[4].clamp(CURL_SCALE_RANGE[0], CURL_SCALE_RANGE[1]);
    }

    /// Damped least squares on the 3-D tip error with 5 unknowns (4 thumb angles + curl
    /// scale); the two redundant directions are pulled toward the preferred pose.
    pub(super) fn solve(&self, preferred: ThumbAngles) -> (ThumbAngles, f32, f32) {
        let mut best = self.solve_from(preferred, 1.0);
        // A finger the thumb reaches only when it curls further (the ring finger of NGT
        // HOE), or only when it curls less (NGT K's middle finger, bent at the knuckle), is
        // not found from the table's curl: the solve stalls at the thumb's range. It starts
        // again from the fingers curled as far as the scale goes each way.
        for scale in CURL_SCALE_RANGE {
            if best.2 < self.tolerance || !self.fingers.contains(&true) {
                break;
            }
            let again = self.solve_from(preferred, scale);
            if again.2 < best.2 {
                best = again;
            }
        }
        best
    }

    /// One solve, the curl scale starting (and pulled toward) `scale`.
    fn solve_from(&self, preferred: ThumbAngles, scale: f32) -> (ThumbAngles, f32, f32) {
        let p = preferred.to_array();
        let pref = [p[0], p[1], p[2], p[3], scale];
        let mut x = pref;
        let mut r = self.residual(&x);
        let mut stalled = 0;
        for _ in 0..CONTACT_ITERATIONS {
            if r.length() < self.tolerance || stalled >= STALL_ROUNDS {
                break;
            }
            let mut jac = [Vec3::ZERO; 5];
            for k in 0..5 {
                let mut xp = x;
                xp[k] += JACOBIAN_STEP;
                let mut xm = x;
                xm[k] -= JACOBIAN_STEP;
                jac[k] = (self.residual(&xp) - self.residual(&xm)) / (2.0 * JACOBIAN_STEP);
            }
            // J Jᵀ + λ² I (3×3).
            let mut jjt = Mat3::from_diagonal(Vec3::splat(CONTACT_DAMPING * CONTACT_DAMPING));
            for c in &jac {
                jjt += Mat3::from_cols(*c * c.x, *c * c.y, *c * c.z);
            }
            let y = jjt.inverse() * (-r);
            let step: [f32; 5] = std::array::from_fn(|k| jac[k].dot(y));
            // Null-space pull: (I − J⁺J)(pref − x).
            let pull: [f32; 5] = std::array::from_fn(|k| pref[k] - x[k]);
            let jp = jac
                .iter()
                .zip(pull.iter())
                .fold(Vec3::ZERO, |acc, (c, v)| acc + *c * *v);
            let yp = jjt.inverse() * jp;
            for k in 0..5 {
                x[k] += step[k] + PREFERENCE_GAIN * (pull[k] - jac[k].dot(yp));
            }
            self.clamp(&mut x);
            let next = self.residual(&x);
            // A target outside the thumb's range (the thumb across a small fist) is met as
            // closely as the joints allow; once a step gains almost nothing, that is it.
            stalled = if r.length() - next.length() < STALL_GAIN {
                stalled + 1
            } else {
                0
            };
            r = next;
        }
        (
            ThumbAngles::from_array([x[0], x[1], x[2], x[3]]),
            x[4],
            r.length(),
        )
    }
}
