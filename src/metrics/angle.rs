//! The angle between two directions, used for palm and finger-direction errors.

use glam::Vec3;

/// Directions shorter than this (in whatever unit the caller uses) have no direction.
/// 1e-9 is far below any distance the synthesizer produces (sub-micrometre) yet far above
/// the f32 rounding noise of a normalised vector.
const MIN_DIRECTION_LENGTH: f32 = 1e-9;

/// The unsigned angle between `a` and `b` in radians, in `[0, π]`.
///
/// Computed as `atan2(|a×b|, a·b)`, which stays accurate near 0 and π where `acos` of a dot
/// product loses half its digits. Returns `None` when either vector is (near) zero or not
/// finite, because such a vector has no direction and any angle would be invented.
pub fn angle_between(a: Vec3, b: Vec3) -> Option<f32> {
    if !a.is_finite() || !b.is_finite() {
        return None;
    }
    if a.length() < MIN_DIRECTION_LENGTH || b.length() < MIN_DIRECTION_LENGTH {
        return None;
    }
    Some(a.cross(b).length().atan2(a.dot(b)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_2, PI};

    #[test]
    fn right_angle_opposite_and_tiny_angles() {
        assert!((angle_between(Vec3::X, Vec3::Y).unwrap() - FRAC_PI_2).abs() < 1e-6);
        assert!((angle_between(Vec3::X, -Vec3::X * 3.0).unwrap() - PI).abs() < 1e-6);
        let tiny = angle_between(Vec3::X, Vec3::new(1.0, 1e-4, 0.0)).unwrap();
        assert!((tiny - 1e-4).abs() < 1e-8, "{tiny}");
    }

    #[test]
    fn zero_or_nan_has_no_angle() {
        assert_eq!(angle_between(Vec3::ZERO, Vec3::X), None);
        assert_eq!(angle_between(Vec3::X, Vec3::new(f32::NAN, 0.0, 0.0)), None);
    }
}
