//! The damped second-order controller of Kennaway (2001): every joint channel tracks its
//! reference as `ẍ = ω²(r − x) − 2ζω ẋ`, so motion has inertia and follow-through instead of
//! being interpolated.
//!
//! Parameters are a time constant `τ = 1/ω` and a damping ratio `ζ`. The update is the exact
//! solution of the differential equation over one step with the reference held constant
//! (zero-order hold), written as a 2×2 transition matrix: it is stable and exact for any
//! frame step, unlike explicit Euler, which diverges once `ω·Δt > 2ζ`.

use glam::Vec3;
use thiserror::Error;

/// `ω·T` at which a critically damped step response has covered 98 % of the way:
/// the root of `(1 + x)e^{−x} = 0.02` (`avatars-animation.md` §3.6, computed there).
pub const CRITICAL_ARRIVAL_98: f32 = 5.834;

/// Damping ratio of a critically damped controller: the fastest approach with no overshoot.
pub const CRITICAL_DAMPING: f32 = 1.0;

/// Damping for contact moves that should visibly "bounce" a little: ζ = 0.7 overshoots by
/// exp(−πζ/√(1−ζ²)) = 4.6 % (§3.6), close to the incumbent's "hard contact, overshoot 0.2"
/// intent while keeping the hand from passing visibly through the contact site.
pub const CONTACT_DAMPING: f32 = 0.7;

/// Time constant of the follow-through spring that sits behind a smooth (minimum-jerk)
/// reference: §3.6 recommends ω ≥ 40 rad/s so the spring only absorbs re-targeting and adds
/// a trace of inertia (lag 2ζ/ω = 50 ms) without reshaping the planned time course.
pub const FOLLOW_THROUGH_TIME_CONSTANT: f32 = 1.0 / 40.0;

/// Below this distance from 1, a damping ratio is treated as exactly critical, where the
/// underdamped and overdamped closed forms divide by √|1 − ζ²| → 0.
const CRITICAL_BAND: f32 = 1e-4;

/// Why controller parameters were refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ControllerError {
    /// The time constant must be a positive, finite number of seconds.
    #[error("controller time constant must be positive, got {0} s")]
    BadTimeConstant(f32),
    /// The damping ratio must be finite and non-negative.
    #[error("controller damping must be ≥ 0, got {0}")]
    BadDamping(f32),
    /// The wanted duration must be a positive, finite number of seconds.
    #[error("movement duration must be positive, got {0} s")]
    BadDuration(f32),
    /// The frame step must be a non-negative, finite number of seconds.
    #[error("controller step must be ≥ 0 s, got {0} s")]
    BadStep(f32),
}

/// A controller's dynamics: time constant and damping ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerParams {
    time_constant: f32,
    damping: f32,
}

impl ControllerParams {
    /// Parameters from a time constant (seconds, `1/ω`) and a damping ratio.
    pub fn new(time_constant: f32, damping: f32) -> Result<Self, ControllerError> {
        if !(time_constant > 0.0 && time_constant.is_finite()) {
            return Err(ControllerError::BadTimeConstant(time_constant));
        }
        if !(damping >= 0.0 && damping.is_finite()) {
            return Err(ControllerError::BadDamping(damping));
        }
        Ok(ControllerParams {
            time_constant,
            damping,
        })
    }

    /// A critically damped controller whose step response is 98 % of the way after
    /// `duration` seconds (`ω = 5.834 / T`, §3.6): the way a wanted move time becomes a
    /// controller setting.
    pub fn critical_for_duration(duration: f32) -> Result<Self, ControllerError> {
        if !(duration > 0.0 && duration.is_finite()) {
            return Err(ControllerError::BadDuration(duration));
        }
        ControllerParams::new(duration / CRITICAL_ARRIVAL_98, CRITICAL_DAMPING)
    }

    /// The time constant `τ = 1/ω` in seconds.
    pub fn time_constant(&self) -> f32 {
        self.time_constant
    }

    /// The damping ratio ζ.
    pub fn damping(&self) -> f32 {
        self.damping
    }

    /// The natural frequency ω in rad/s.
    pub fn natural_frequency(&self) -> f32 {
        1.0 / self.time_constant
    }

    /// How far behind a steadily moving (ramp) reference the controller settles: `2ζ/ω`.
    /// Setting references this much ahead of time absorbs the lag (Kennaway 2001).
    pub fn tracking_lag(&self) -> f32 {
        2.0 * self.damping * self.time_constant
    }

    /// The exact one-step transition for a frame step of `dt` seconds.
    pub fn step(&self, dt: f32) -> Result<StepCoefficients, ControllerError> {
        if !(dt >= 0.0 && dt.is_finite()) {
            return Err(ControllerError::BadStep(dt));
        }
        Ok(StepCoefficients::exact(self, dt))
    }

    /// Time after a step change of the reference (from rest) until the error stays below
    /// `1 − fraction` of the step for good (e.g. 0.98 → the 2 % settling time). Includes
    /// overshoot for underdamped settings. Searched on the exact response at 1/1000 of τ.
    pub fn settling_time(&self, fraction: f32) -> f32 {
        let band = (1.0 - fraction.clamp(0.0, 1.0)).max(f32::EPSILON);
        let dt = self.time_constant / 1000.0;
        let coeffs = StepCoefficients::exact(self, dt);
        // Envelope e^{−ζωt} or the slow overdamped pole bounds the response; 60 τ/ζ covers
        // any band above f32 precision.
        let slowest = if self.damping > 1.0 {
            self.damping + (self.damping * self.damping - 1.0).sqrt()
        } else {
            1.0 / self.damping.max(0.05)
        };
        let steps = (60_000.0 * slowest).min(4.0e6) as usize;
        let (mut e, mut v) = (1.0_f32, 0.0_f32);
        let mut last_outside = 0usize;
        for i in 1..=steps {
            (e, v) = coeffs.apply(e, v);
            if e.abs() > band {
                last_outside = i;
            }
        }
        last_outside as f32 * dt
    }
}

/// The exact transition over one step: with `e = x − r` and `v = ẋ`,
/// `e′ = ee·e + ev·v`, `v′ = ve·e + vv·v`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCoefficients {
    ee: f32,
    ev: f32,
    ve: f32,
    vv: f32,
}

impl StepCoefficients {
    fn exact(params: &ControllerParams, dt: f32) -> Self {
        let w = f64::from(params.natural_frequency());
        let z = f64::from(params.damping);
        let h = f64::from(dt);
        let (ee, ev, ve, vv);
        if (z - 1.0).abs() < f64::from(CRITICAL_BAND) {
            // e(t) = (e0 + (v0 + ω e0) t) e^{−ωt}
            let k = (-w * h).exp();
            ee = (1.0 + w * h) * k;
            ev = h * k;
            ve = -w * w * h * k;
            vv = (1.0 - w * h) * k;
        } else if z < 1.0 {
            // e(t) = e^{−ζωt}(e0 cos ω_d t + (v0 + ζω e0)/ω_d sin ω_d t)
            let wd = w * (1.0 - z * z).sqrt();
            let k = (-z * w * h).exp();
            let (sn, cs) = (wd * h).sin_cos();
            ee = k * (cs + z * w / wd * sn);
            ev = k * sn / wd;
            ve = -k * w * w / wd * sn;
            vv = k * (cs - z * w / wd * sn);
        } else {
            // Two real poles r1 > r2: e(t) = c1 e^{r1 t} + c2 e^{r2 t}.
            let root = w * (z * z - 1.0).sqrt();
            let (r1, r2) = (-z * w + root, -z * w - root);
            let (k1, k2) = ((r1 * h).exp(), (r2 * h).exp());
            let d = r1 - r2;
            ee = (-r2 * k1 + r1 * k2) / d;
            ev = (k1 - k2) / d;
            ve = r1 * r2 * (k2 - k1) / d;
            vv = (r1 * k1 - r2 * k2) / d;
        }
        StepCoefficients {
            ee: ee as f32,
            ev: ev as f32,
            ve: ve as f32,
            vv: vv as f32,
        }
    }

    fn apply(&self, e: f32, v: f32) -> (f32, f32) {
        (self.ee * e + self.ev * v, self.ve * e + self.vv * v)
    }

    fn apply_vec(&self, e: Vec3, v: Vec3) -> (Vec3, Vec3) {
        (e * self.ee + v * self.ev, e * self.ve + v * self.vv)
    }
}

/// A scalar channel (one joint angle, a path parameter): position and velocity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ScalarState {
    /// Current value.
    pub position: f32,
    /// Current rate of change per second.
    pub velocity: f32,
}

impl ScalarState {
    /// A channel at rest at `position`.
    pub fn at_rest(position: f32) -> Self {
        ScalarState {
            position,
            velocity: 0.0,
        }
    }

    /// Advance one step towards `reference` (held constant over the step).
    pub fn step(&mut self, reference: f32, coeffs: &StepCoefficients) {
        let (e, v) = coeffs.apply(self.position - reference, self.velocity);
        self.position = reference + e;
        self.velocity = v;
    }
}

/// A 3-vector channel (hand location, a rotation residual): each axis evolves independently
/// with the same dynamics, so the path towards a fixed target is a straight line.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VectorState {
    /// Current value.
    pub position: Vec3,
    /// Current rate of change per second.
    pub velocity: Vec3,
}

impl VectorState {
    /// A channel at rest at `position`.
    pub fn at_rest(position: Vec3) -> Self {
        VectorState {
            position,
            velocity: Vec3::ZERO,
        }
    }

    /// Advance one step towards `reference` (held constant over the step).
    pub fn step(&mut self, reference: Vec3, coeffs: &StepCoefficients) {
        let (e, v) = coeffs.apply_vec(self.position - reference, self.velocity);
        self.position = reference + e;
        self.velocity = v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn critically_damped_step_matches_the_closed_form() {
        let p = ControllerParams::new(0.05, 1.0).unwrap();
        let c = p.step(1.0 / 30.0).unwrap();
        let mut s = ScalarState::at_rest(0.0);
        for frame in 1..=15 {
            s.step(1.0, &c);
            let wt = frame as f32 / 30.0 / 0.05;
            let expected = 1.0 - (1.0 + wt) * (-wt).exp();
            assert!((s.position - expected).abs() < 1e-5, "frame {frame}");
        }
    }

    #[test]
    fn one_big_step_equals_many_small_steps() {
        for zeta in [0.3, 1.0, 2.5] {
            let p = ControllerParams::new(0.04, zeta).unwrap();
            let mut big = ScalarState {
                position: 0.2,
                velocity: -1.0,
            };
            let mut small = big;
            big.step(1.0, &p.step(0.1).unwrap());
            let c = p.step(0.001).unwrap();
            for _ in 0..100 {
                small.step(1.0, &c);
            }
            assert!((big.position - small.position).abs() < 1e-4, "ζ {zeta}");
            assert!((big.velocity - small.velocity).abs() < 1e-3, "ζ {zeta}");
        }
    }

    #[test]
    fn stable_where_euler_would_explode() {
        // ω·Δt = 20: explicit Euler multiplies the error by ~ −19 per step.
        let p = ControllerParams::new(0.005, 1.0).unwrap();
        let c = p.step(0.1).unwrap();
        let mut s = VectorState::at_rest(Vec3::splat(3.0));
        for _ in 0..50 {
            s.step(Vec3::ZERO, &c);
            assert!(s.position.is_finite() && s.position.abs().max_element() <= 3.0);
        }
        assert!(s.position.length() < 1e-6);
    }

    #[test]
    fn settling_times_are_the_documented_ones() {
        let p = ControllerParams::critical_for_duration(0.3).unwrap();
        assert!((p.settling_time(0.98) - 0.3).abs() < 0.002);
        // ζ = 0.7 overshoots 4.6 %, so it is never within a 1 % band before settling late.
        let under = ControllerParams::new(0.05, CONTACT_DAMPING).unwrap();
        assert!(under.settling_time(0.99) > under.settling_time(0.9));
    }

    #[test]
    fn bad_parameters_are_refused() {
        assert!(ControllerParams::new(0.0, 1.0).is_err());
        assert!(ControllerParams::new(0.1, -1.0).is_err());
        assert!(ControllerParams::new(f32::NAN, 1.0).is_err());
        assert!(ControllerParams::critical_for_duration(-1.0).is_err());
        assert!(
            ControllerParams::new(0.1, 1.0)
                .unwrap()
                .step(f32::INFINITY)
                .is_err()
        );
    }
}
