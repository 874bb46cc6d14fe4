//! Numeric kernels the synthesis and the metrics share.
//!
//! **Arctangent.** A two-argument arctangent for the synthesis kernels' hot loops, and the
//! quaternion axis–angle built on it. The joint-limit clamps, the shoulder's angles, the
//! wrist's split and the rotation channels call `atan2` tens of thousands of times per
//! performed sign, and the C library's costs ≈ 110 instructions a call (10 % of a typical
//! sign's instructions). This one costs under half of that and stays within 2e-7 rad of the
//! exact value (`f32` spacing at π is 2.4e-7), so angles compare and clamp as before.
//! Method (as in Cody & Waite / fdlibm): the ratio of the smaller to the larger magnitude lies
//! in [0, 1]; above tan 15° it is reduced by the addition formula with tan 30°, which leaves
//! an argument within ±tan 15°, where six terms of the arctangent's series are exact to
//! 3e-9; octant and sign follow from the inputs. Zeros, infinities and NaN go to the C
//! library, which has the IEEE special cases.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};

use glam::{Quat, Vec3};

/// tan 15°: above it the argument is reduced.
const TAN_PI_12: f64 = 0.267_949_192_431_122_7;
/// √3 = 1 / tan 30°.
const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// The angle of the point (`x`, `y`) from the positive x axis, in (−π, π], as
/// [`f32::atan2`] (`y.atan2(x)`) gives it, to within 2e-7 rad.
pub fn atan2(y: f32, x: f32) -> f32 {
    let (ay, ax) = (y.abs(), x.abs());
    let finite = ax.is_finite() && ay.is_finite();
    if !finite || (ax == 0.0 && ay == 0.0) {
        return y.atan2(x);
    }
    // In f64, which costs no more per operation, so that the reductions' roundings stay far
    // below the f32 result's.
    let (ay, ax) = (f64::from(ay), f64::from(ax));
    let steep = ay > ax;
    let ratio = if steep { ax / ay } else { ay / ax };
    let first_octant = atan_unit(ratio);
    let first_quadrant = if steep {
        FRAC_PI_2 - first_octant
    } else {
        first_octant
    };
    let half_turn = if x.is_sign_negative() {
        PI - first_quadrant
    } else {
        first_quadrant
    };
    (half_turn as f32).copysign(y)
}

/// atan `z` for `z` in [0, 1].
fn atan_unit(z: f64) -> f64 {
    if z > TAN_PI_12 {
        FRAC_PI_6 + atan_small((z * SQRT_3 - 1.0) / (SQRT_3 + z))
    } else {
        atan_small(z)
    }
}

/// atan `t` for |`t`| ≤ tan 15°: t − t³/3 + t⁵/5 − … to t¹¹ (the next term is below 3e-9,
/// well under the f32 result's rounding).
fn atan_small(t: f64) -> f64 {
    let s = t * t;
    let series = 1.0
        + s * (-1.0 / 3.0
            + s * (1.0 / 5.0 + s * (-1.0 / 7.0 + s * (1.0 / 9.0 + s * (-1.0 / 11.0)))));
    t * series
}

/// Where on [0, 1] a convex function is least (a ternary search of `steps` rounds, each
/// keeping two thirds of the interval), and its value there, the ends included: the
/// distance of a segment's points to a convex solid, or between capsules, is convex along
/// the segment.
pub fn convex_minimum(f: impl Fn(f32) -> f32, steps: usize) -> (f32, f32) {
    let (mut low, mut high) = (0.0f32, 1.0f32);
    for _ in 0..steps {
        let m1 = low + (high - low) / 3.0;
        let m2 = high - (high - low) / 3.0;
        if f(m1) <= f(m2) {
            high = m2;
        } else {
            low = m1;
        }
    }
    [0.5 * (low + high), 0.0, 1.0]
        .map(|s| (s, f(s)))
        .into_iter()
        .min_by(|x, y| x.1.total_cmp(&y.1))
        .expect("three candidates")
}

/// The unit axis and angle (in [0, 2π]) of a unit quaternion, as glam's
/// [`Quat::to_axis_angle`] gives them (the x axis and 0 for a rotation too small to have an
/// axis), with this module's arctangent.
pub fn axis_angle(rotation: Quat) -> (Vec3, f32) {
    let v = Vec3::new(rotation.x, rotation.y, rotation.z);
    let length = v.length();
    if length >= 1e-8 {
        (v / length, 2.0 * atan2(length, rotation.w))
    } else {
        (Vec3::X, 0.0)
    }
}

/// The rotation vector (axis × angle) of a unit quaternion, as [`Quat::to_scaled_axis`].
pub fn scaled_axis(rotation: Quat) -> Vec3 {
    let (axis, angle) = axis_angle(rotation);
    axis * angle
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_2, PI};

    /// Largest difference from the exact (f64) arctangent, and where.
    fn worst_error(points: impl Iterator<Item = (f32, f32)>) -> (f64, f32, f32) {
        let mut worst = (0.0, 0.0, 0.0);
        for (y, x) in points {
            let error = (atan2(y, x) as f64 - (y as f64).atan2(x as f64)).abs();
            if error > worst.0 {
                worst = (error, y, x);
            }
        }
        worst
    }

    #[test]
    fn it_is_within_a_fifth_of_a_microradian_of_the_exact_angle_all_round() {
        // Every direction on a fine circle, at several scales, plus the awkward ratios
        // (near tan 15°, 1/√3 where the reduction cancels, and 1).
        let circle = (0..200_000).flat_map(|i| {
            let angle = (i as f64 / 200_000.0) * std::f64::consts::TAU - std::f64::consts::PI;
            [1e-6, 0.37, 1.0, 5e3].map(|r| ((r * angle.sin()) as f32, (r * angle.cos()) as f32))
        });
        let (error, y, x) = worst_error(circle);
        assert!(error < 2e-7, "{error:e} at ({y}, {x})");
        let ratios = (0..100_000).flat_map(|i| {
            let z = i as f32 / 100_000.0;
            [(z, 1.0), (1.0, z), (-z, 1.0), (z, -1.0), (-1.0, -z)]
        });
        let (error, y, x) = worst_error(ratios);
        assert!(error < 2e-7, "{error:e} at ({y}, {x})");
    }

    #[test]
    fn axes_zeros_infinities_and_nan_are_the_library_s() {
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MIN_POSITIVE,
        ];
        for y in special {
            for x in special {
                let (got, want) = (atan2(y, x), y.atan2(x));
                assert!(
                    (got - want).abs() <= 2.5e-7
                        && got.is_sign_negative() == want.is_sign_negative(),
                    "atan2({y}, {x}) = {got}, the library's {want}"
                );
            }
        }
        assert!(atan2(f32::NAN, 1.0).is_nan() && atan2(1.0, f32::NAN).is_nan());
        // Exactly on the axes, the quadrant boundaries.
        assert_eq!(atan2(0.0, 2.0), 0.0);
        assert_eq!(atan2(2.0, 0.0), FRAC_PI_2);
        assert_eq!(atan2(0.0, -2.0), PI);
        assert_eq!(atan2(-0.0, -2.0), -PI);
    }

    #[test]
    fn the_least_value_of_a_convex_function_is_found_inside_or_at_an_end() {
        let (s, v) = convex_minimum(|s| (s - 0.3).abs() + 1.0, 40);
        assert!((s - 0.3).abs() < 1e-5 && (v - 1.0).abs() < 1e-5, "{s} {v}");
        assert_eq!(convex_minimum(|s| s, 40), (0.0, 0.0));
        assert_eq!(convex_minimum(|s| -s, 40), (1.0, -1.0));
    }

    #[test]
    fn axis_and_angle_agree_with_glam_s() {
        for i in 0..2_000 {
            let t = i as f32 * 0.01;
            let axis = Vec3::new(t.sin(), (1.7 * t).cos(), 0.3 + (0.4 * t).sin()).normalize();
            let rotation = Quat::from_axis_angle(axis, t % 6.2);
            let ((got_axis, got_angle), (want_axis, want_angle)) =
                (axis_angle(rotation), rotation.to_axis_angle());
            assert!((got_angle - want_angle).abs() < 5e-7, "angle at {t}");
            assert!(got_axis.abs_diff_eq(want_axis, 1e-6), "axis at {t}");
            assert!(scaled_axis(rotation).abs_diff_eq(rotation.to_scaled_axis(), 3e-6));
        }
        assert_eq!(axis_angle(Quat::IDENTITY), (Vec3::X, 0.0));
    }
}
