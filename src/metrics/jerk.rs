//! Log dimensionless jerk (LDLJ) of a sampled path (§5 item 10).
//!
//! Hogan & Sternad (2009) and Balasubramanian et al. (2015): DLJ = (T⁵/A²)·∫‖x⃛‖² dt with
//! A the movement amplitude, or the peak-speed form (T³/v_peak²)·∫‖x⃛‖² dt; LDLJ = −ln DLJ.
//! A minimum-jerk movement scores −6.58 (amplitude form) and −5.32 (peak-speed form); more
//! negative is less smooth. Computed in f64: third differences amplify rounding.

use glam::Vec3;
use thiserror::Error;

/// Which scale makes the jerk integral dimensionless.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JerkNormalisation {
    /// A = the largest distance of any sample from the first one (the movement's excursion;
    /// equal to the amplitude for a point-to-point move, still defined for a return path).
    Amplitude,
    /// The peak speed along the path (robust for closed paths such as circles).
    PeakSpeed,
}

/// Why a path has no jerk measure.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum JerkError {
    /// Third differences need at least four samples.
    #[error("a jerk measure needs at least 4 samples, got {0}")]
    TooFewSamples(usize),
    /// The sampling step must be a positive number of seconds.
    #[error("the sampling step must be positive, got {0} s")]
    BadStep(f32),
    /// A sample is NaN or infinite.
    #[error("sample {0} is not a finite position")]
    NonFinite(usize),
    /// The path does not move, so there is no scale to divide by.
    #[error("the path does not move")]
    NoMovement,
}

/// LDLJ of `path`, sampled every `dt` seconds, over its whole duration.
///
/// Jerk is the third forward difference; the sum covers the `n − 3` complete stencils, so
/// include the rest samples around a movement when its onset and stop belong to it.
/// Sample at 60–500 Hz: positions are f32, and above ≈ 1 kHz their rounding, amplified by
/// 1/dt³, swamps the jerk of a signing movement.
pub fn log_dimensionless_jerk(
    path: &[Vec3],
    dt: f32,
    normalisation: JerkNormalisation,
) -> Result<f32, JerkError> {
    if path.len() < 4 {
        return Err(JerkError::TooFewSamples(path.len()));
    }
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(JerkError::BadStep(dt));
    }
    if let Some(i) = path.iter().position(|p| !p.is_finite()) {
        return Err(JerkError::NonFinite(i));
    }
    let h = f64::from(dt);
    let p: Vec<[f64; 3]> = path
        .iter()
        .map(|v| [f64::from(v.x), f64::from(v.y), f64::from(v.z)])
        .collect();
    let mut jerk_squared = 0.0;
    for w in p.windows(4) {
        let sq: f64 = (0..3)
            .map(|k| {
                let j = (w[3][k] - 3.0 * w[2][k] + 3.0 * w[1][k] - w[0][k]) / (h * h * h);
                j * j
            })
            .sum();
        jerk_squared += sq * h;
    }
    let duration = h * (p.len() - 1) as f64;
    let dist = |a: &[f64; 3], b: &[f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    let dimensionless = match normalisation {
        JerkNormalisation::Amplitude => {
            let amplitude = p.iter().map(|q| dist(q, &p[0])).fold(0.0, f64::max);
            if amplitude <= 0.0 {
                return Err(JerkError::NoMovement);
            }
            duration.powi(5) / (amplitude * amplitude) * jerk_squared
        }
        JerkNormalisation::PeakSpeed => {
            let peak = p
                .windows(2)
                .map(|w| dist(&w[1], &w[0]) / h)
                .fold(0.0, f64::max);
            if peak <= 0.0 {
                return Err(JerkError::NoMovement);
            }
            duration.powi(3) / (peak * peak) * jerk_squared
        }
    };
    if dimensionless <= 0.0 {
        // A path with motion but zero third difference (constant velocity) has no jerk at
        // all: the log is −∞ of its inverse, i.e. +∞ smoothness. Report it as such.
        return Ok(f32::INFINITY);
    }
    Ok(-(dimensionless.ln()) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn min_jerk_path(samples: usize) -> Vec<Vec3> {
        (0..samples)
            .map(|i| {
                let tau = i as f32 / (samples - 1) as f32;
                let s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
                Vec3::new(0.3 * s, 0.1 * s, 0.0)
            })
            .collect()
    }

    #[test]
    fn minimum_jerk_scores_its_textbook_values() {
        // 480 Hz: fine enough for the differences, coarse enough that f32 rounding of the
        // positions (amplified by 1/dt³) stays negligible.
        let path = min_jerk_path(241);
        let dt = 0.5 / 240.0;
        let amp = log_dimensionless_jerk(&path, dt, JerkNormalisation::Amplitude).unwrap();
        let peak = log_dimensionless_jerk(&path, dt, JerkNormalisation::PeakSpeed).unwrap();
        assert!((amp - (-720f32.ln())).abs() < 0.02, "{amp}");
        assert!(
            (peak - (-(720.0f32 / 1.875 / 1.875).ln())).abs() < 0.02,
            "{peak}"
        );
    }

    #[test]
    fn a_wobbly_path_is_less_smooth() {
        let smooth = min_jerk_path(601);
        let wobbly: Vec<Vec3> = smooth
            .iter()
            .enumerate()
            .map(|(i, p)| *p + Vec3::Z * 0.005 * (i as f32 * 0.2).sin())
            .collect();
        let a = log_dimensionless_jerk(&smooth, 0.001, JerkNormalisation::Amplitude).unwrap();
        let b = log_dimensionless_jerk(&wobbly, 0.001, JerkNormalisation::Amplitude).unwrap();
        assert!(b < a - 1.0, "smooth {a}, wobbly {b}");
    }

    #[test]
    fn bad_input_is_an_error() {
        assert_eq!(
            log_dimensionless_jerk(&[Vec3::ZERO; 3], 0.1, JerkNormalisation::Amplitude),
            Err(JerkError::TooFewSamples(3))
        );
        assert_eq!(
            log_dimensionless_jerk(&[Vec3::ZERO; 5], 0.1, JerkNormalisation::Amplitude),
            Err(JerkError::NoMovement)
        );
        let mut p = min_jerk_path(10);
        p[4].x = f32::NAN;
        assert_eq!(
            log_dimensionless_jerk(&p, 0.1, JerkNormalisation::PeakSpeed),
            Err(JerkError::NonFinite(4))
        );
        assert_eq!(
            log_dimensionless_jerk(&min_jerk_path(10), 0.0, JerkNormalisation::PeakSpeed),
            Err(JerkError::BadStep(0.0))
        );
    }
}
