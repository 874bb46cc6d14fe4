//! What the channels are fed: the planned reference read ahead by the controllers' tracking
//! lag 2ζ/ω (Kennaway's lead) and by half a frame (the reference is held over each frame
//! step), plus the second- and third-derivative terms that cancel what the lead leaves.
//!
//! For a critically damped tracker `H(s) = ω²/(s + ω)²` fed `r(t + 2/ω)`, the output is
//! `r + r̈/ω² − ⅔ r⃛/ω³ + O(ω⁻⁵)`: a minimum-jerk arrival is missed by ⅔·60Δ/(T³ω³) ≈ 4 mm
//! for a 35 cm, 0.37 s reach. Feeding `r − r̈/ω² + ⅔ r⃛/ω³` instead makes the error O(ω⁻⁵)
//! (tens of µm), so the hand is on its target when the plan says, while re-targeting and
//! abrupt stops still pass through the spring. Derivatives are central differences of the
//! planned reference; the correction is bounded so a kink in the plan (a halt) cannot kick.

use glam::{Quat, Vec3};

use super::reference::HandRef;
use super::shape::{SHAPE_ANGLES, ShapeVector};
use super::timeline::HandTimeline;
use crate::numeric::scaled_axis;

/// Step of the central differences (s): 10 ms, well below the 0.2 s shortest transition
/// (truncation error ~ (h/T)²) and well above f32 rounding of positions (1e-7 m / h³).
pub const DIFFERENCE_STEP: f32 = 0.01;
/// Largest position correction (m): a plain one-revolution circle needs 3 cm (its peak
/// centripetal acceleration over ω²); more than 5 cm only comes from a kink in the plan (a
/// halt's sudden stop), which is left to the spring.
pub const MAX_POSITION_CORRECTION: f32 = 0.05;
/// Largest rotation or joint-angle correction (radians).
pub const MAX_ANGLE_CORRECTION: f32 = 0.1;

/// The reference to feed the channels at time `t` for a tracker of natural frequency
/// `omega`, read `lead` seconds ahead.
pub fn fed_reference(timeline: &HandTimeline, t: f32, lead: f32, omega: f32) -> HandRef {
    let at = t + lead;
    let h = DIFFERENCE_STEP;
    // A hand holding still needs no correction: one read instead of five samples.
    if let Some(still) = timeline.still_over(at - 2.0 * h, at + 2.0 * h) {
        return still;
    }
    let samples: [HandRef; 5] = std::array::from_fn(|k| timeline.eval(at + (k as f32 - 2.0) * h));
    let centre = samples[2];
    let (a2, a3) = (1.0 / (omega * omega), 2.0 / (3.0 * omega * omega * omega));
    let correct = |v: [f32; 5]| -> f32 {
        let second = (v[3] - 2.0 * v[2] + v[1]) / (h * h);
        let third = (v[4] - 2.0 * v[3] + 2.0 * v[1] - v[0]) / (2.0 * h * h * h);
        -a2 * second + a3 * third
    };
    let component = |f: &dyn Fn(&HandRef) -> Vec3| -> Vec3 {
        let v: [Vec3; 5] = std::array::from_fn(|k| f(&samples[k]));
        Vec3::new(
            correct(v.map(|p| p.x)),
            correct(v.map(|p| p.y)),
            correct(v.map(|p| p.z)),
        )
    };
    let wrist = component(&|r| r.wrist).clamp_length_max(MAX_POSITION_CORRECTION);
    let inverse = centre.rotation.conjugate();
    let turn = component(&|r| {
        let d = r.rotation * inverse;
        let d = if d.w < 0.0 { -d } else { d };
        scaled_axis(d)
    })
    .clamp_length_max(MAX_ANGLE_CORRECTION);
    let mut shape = centre.shape;
    for (i, angle) in shape.0.iter_mut().enumerate().take(SHAPE_ANGLES) {
        let v: [f32; 5] = std::array::from_fn(|k| samples[k].shape.0[i]);
        *angle += correct(v).clamp(-MAX_ANGLE_CORRECTION, MAX_ANGLE_CORRECTION);
    }
    let fed = HandRef {
        wrist: centre.wrist + wrist,
        rotation: (Quat::from_scaled_axis(turn) * centre.rotation).normalize(),
        shape: ShapeVector(shape.0),
        part: centre.part,
        swivel_offset: centre.swivel_offset,
    };
    // A sample that is not finite makes its correction not finite (NaN and infinity carry
    // through the differences and the bounds); the plan is then fed as it is. Checked on the
    // result: one reference instead of five.
    if fed.is_finite() { fed } else { centre }
}
