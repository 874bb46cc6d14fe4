//! Time courses of a stroke: how progress `s ∈ [0, 1]` along a planned path unfolds over the
//! stroke's normalised time `u ∈ [0, 1]`. The controllers follow these references (see
//! `docs/synthesis.md` §3 for why the reference is minimum-jerk rather than a step).

/// Fraction of a cruising stroke spent speeding up (and, symmetrically, slowing down): a
/// fifth of the stroke, so a two-revolution circle keeps a steady speed for 60 % of it, as
/// the two-thirds power law asks of constant-curvature paths (`avatars-animation.md` §3.6).
pub const CRUISE_RAMP: f32 = 0.2;

/// How a stroke's progress unfolds in time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Course {
    /// Minimum jerk (Flash & Hogan 1985): a point-to-point human reach, peak speed mid-way.
    MinJerk,
    /// Smooth start and stop around a constant speed ([`CRUISE_RAMP`]): circles of more than
    /// one revolution, waves and zigzags, whose constant curvature wants constant speed.
    Cruise,
    /// `hamhalt`: speeding up all the way into a sudden stop (the first half of a
    /// minimum-jerk course, stretched), which the follow-through spring turns into a jolt.
    Halt,
}

impl Course {
    /// Progress at normalised time `u` (clamped to `[0, 1]`).
    pub fn progress(self, u: f32) -> f32 {
        let u = if u.is_nan() { 0.0 } else { u.clamp(0.0, 1.0) };
        match self {
            Course::MinJerk => min_jerk(u),
            Course::Halt => 2.0 * min_jerk(0.5 * u),
            Course::Cruise => cruise(u, CRUISE_RAMP),
        }
    }
}

/// `10u³ − 15u⁴ + 6u⁵`.
pub fn min_jerk(u: f32) -> f32 {
    u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
}

/// A speed profile that rises smoothly (smoothstep) over `ramp`, holds, and falls
/// symmetrically; integrated and normalised to end at 1.
fn cruise(u: f32, ramp: f32) -> f32 {
    let speed = 1.0 / (1.0 - ramp);
    let ramp_area = |x: f32| x * x * x - 0.5 * x * x * x * x;
    if u < ramp {
        speed * ramp * ramp_area(u / ramp)
    } else if u > 1.0 - ramp {
        1.0 - speed * ramp * ramp_area((1.0 - u) / ramp)
    } else {
        speed * (0.5 * ramp + (u - ramp))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_course_runs_from_zero_to_one_monotonically() {
        for course in [Course::MinJerk, Course::Cruise, Course::Halt] {
            assert!(course.progress(0.0).abs() < 1e-6);
            assert!((course.progress(1.0) - 1.0).abs() < 1e-5, "{course:?}");
            let mut last = 0.0;
            for i in 1..=100 {
                let s = course.progress(i as f32 / 100.0);
                assert!(s >= last - 1e-6, "{course:?} goes back at {i}");
                last = s;
            }
        }
        assert_eq!(Course::MinJerk.progress(f32::NAN), 0.0);
    }

    #[test]
    fn a_cruise_holds_a_constant_speed_in_its_middle() {
        let speed =
            |u: f32| (Course::Cruise.progress(u + 1e-3) - Course::Cruise.progress(u)) / 1e-3;
        assert!((speed(0.4) - speed(0.6)).abs() < 1e-2);
        assert!((speed(0.5) - 1.0 / (1.0 - CRUISE_RAMP)).abs() < 1e-2);
        // A halt is fastest at its end.
        let halt = |u: f32| (Course::Halt.progress(u) - Course::Halt.progress(u - 1e-3)) / 1e-3;
        assert!(halt(1.0) > halt(0.5));
    }
}
