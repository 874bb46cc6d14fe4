//! Minimum-jerk time courses (Flash & Hogan 1985): the alternative to a step-driven
//! controller, and the smooth reference the controller follows in signloom's chosen scheme
//! (see `docs/synthesis.md`).
//!
//! A quintic polynomial meets position, velocity and acceleration at both ends; with zero
//! end velocities and accelerations it is the minimum-jerk point-to-point movement
//! `x₀ + Δ(10τ³ − 15τ⁴ + 6τ⁵)`. The general boundary form re-plans a move that is
//! already under way without a jump in velocity or acceleration.

use thiserror::Error;

/// Peak speed of a minimum-jerk move, in units of Δ/T (at τ = ½; §3.6).
pub const MIN_JERK_PEAK_SPEED: f32 = 1.875;

/// Why a time course was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TimeCourseError {
    /// The duration must be a positive, finite number of seconds.
    #[error("time course duration must be positive, got {0} s")]
    BadDuration(f32),
    /// A boundary value is NaN or infinite.
    #[error("time course boundary values must be finite")]
    NonFinite,
}

/// Position, velocity and acceleration of a scalar channel at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// Value.
    pub position: f32,
    /// First time derivative (per second).
    pub velocity: f32,
    /// Second time derivative (per second²).
    pub acceleration: f32,
}

impl Kinematics {
    /// At rest at `position`.
    pub fn at_rest(position: f32) -> Self {
        Kinematics {
            position,
            velocity: 0.0,
            acceleration: 0.0,
        }
    }
}

/// A quintic time course over `[0, duration]` between two boundary states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuinticCourse {
    coefficients: [f64; 6],
    duration: f32,
    end: Kinematics,
}

impl QuinticCourse {
    /// The minimum-jerk move from rest at `from` to rest at `to` in `duration` seconds.
    pub fn min_jerk(from: f32, to: f32, duration: f32) -> Result<Self, TimeCourseError> {
        QuinticCourse::between(Kinematics::at_rest(from), Kinematics::at_rest(to), duration)
    }

    /// The quintic that leaves `start` and arrives at `end` after `duration` seconds
    /// (minimum jerk for those boundary conditions).
    pub fn between(
        start: Kinematics,
        end: Kinematics,
        duration: f32,
    ) -> Result<Self, TimeCourseError> {
        if !(duration > 0.0 && duration.is_finite()) {
            return Err(TimeCourseError::BadDuration(duration));
        }
        let values = [
            start.position,
            start.velocity,
            start.acceleration,
            end.position,
            end.velocity,
            end.acceleration,
        ];
        if values.iter().any(|v| !v.is_finite()) {
            return Err(TimeCourseError::NonFinite);
        }
        let t = f64::from(duration);
        let (x0, v0, a0) = (
            f64::from(start.position),
            f64::from(start.velocity),
            f64::from(start.acceleration),
        );
        let (x1, v1, a1) = (
            f64::from(end.position),
            f64::from(end.velocity),
            f64::from(end.acceleration),
        );
        let (t2, t3, t4, t5) = (t * t, t * t * t, t.powi(4), t.powi(5));
        let c3 =
            (20.0 * (x1 - x0) - (8.0 * v1 + 12.0 * v0) * t - (3.0 * a0 - a1) * t2) / (2.0 * t3);
        let c4 = (30.0 * (x0 - x1) + (14.0 * v1 + 16.0 * v0) * t + (3.0 * a0 - 2.0 * a1) * t2)
            / (2.0 * t4);
        let c5 = (12.0 * (x1 - x0) - 6.0 * (v1 + v0) * t - (a0 - a1) * t2) / (2.0 * t5);
        Ok(QuinticCourse {
            coefficients: [x0, v0, a0 / 2.0, c3, c4, c5],
            duration,
            end,
        })
    }

    /// The course's duration in seconds.
    pub fn duration(&self) -> f32 {
        self.duration
    }

    /// The state at time `t` seconds after the start. Before the start the course holds its
    /// start state; after the end it continues the end state at constant velocity.
    pub fn sample(&self, t: f32) -> Kinematics {
        if t >= self.duration {
            let over = t - self.duration;
            return Kinematics {
                position: self.end.position + self.end.velocity * over,
                velocity: self.end.velocity,
                acceleration: 0.0,
            };
        }
        let t = f64::from(t.max(0.0));
        let c = &self.coefficients;
        let position = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
        let velocity =
            c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
        let acceleration = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
        Kinematics {
            position: position as f32,
            velocity: velocity as f32,
            acceleration: acceleration as f32,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_jerk_has_its_textbook_shape() {
        let c = QuinticCourse::min_jerk(0.0, 2.0, 0.4).unwrap();
        let mid = c.sample(0.2);
        assert!((mid.position - 1.0).abs() < 1e-6);
        assert!((mid.velocity - MIN_JERK_PEAK_SPEED * 2.0 / 0.4).abs() < 1e-4);
        assert!(c.sample(0.0).velocity.abs() < 1e-6 && c.sample(0.4).acceleration.abs() < 1e-3);
        // 2 %→98 % of the way takes τ ∈ [0.135, 0.865].
        assert!((c.sample(0.135 * 0.4).position / 2.0 - 0.02).abs() < 0.002);
    }

    #[test]
    fn general_boundaries_are_met() {
        let start = Kinematics {
            position: 0.3,
            velocity: 1.2,
            acceleration: -4.0,
        };
        let end = Kinematics {
            position: -0.5,
            velocity: 0.0,
            acceleration: 0.0,
        };
        let c = QuinticCourse::between(start, end, 0.35).unwrap();
        let s = c.sample(0.0);
        assert!((s.position - 0.3).abs() < 1e-6 && (s.velocity - 1.2).abs() < 1e-5);
        assert!((s.acceleration + 4.0).abs() < 1e-4);
        let e = c.sample(0.35 - 1e-6);
        assert!((e.position + 0.5).abs() < 1e-4 && e.velocity.abs() < 1e-3);
    }

    #[test]
    fn bad_durations_are_refused() {
        assert!(QuinticCourse::min_jerk(0.0, 1.0, 0.0).is_err());
        assert!(QuinticCourse::min_jerk(f32::NAN, 1.0, 1.0).is_err());
    }
}
