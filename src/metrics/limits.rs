//! Joint ranges and the excess of an angle beyond them (§5 item 8).

/// The allowed range of one degree of freedom, in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    /// Smallest allowed angle.
    pub min: f32,
    /// Largest allowed angle.
    pub max: f32,
}

impl JointRange {
    /// A range given in degrees, as the anatomical tables give them.
    pub const fn degrees(min: f32, max: f32) -> Self {
        JointRange {
            min: min.to_radians(),
            max: max.to_radians(),
        }
    }

    /// How far `angle` lies outside the range: `max(0, θ − max, min − θ)`.
    pub fn excess(&self, angle: f32) -> f32 {
        (angle - self.max).max(self.min - angle).max(0.0)
    }

    /// `angle` brought into the range.
    pub fn clamp(&self, angle: f32) -> f32 {
        angle.clamp(self.min, self.max)
    }

    /// Whether `angle` lies within the range, allowing `tolerance` either side.
    pub fn contains(&self, angle: f32, tolerance: f32) -> bool {
        self.excess(angle) <= tolerance
    }
}

/// The §5 summary of a joint-limit excess series: worst value, how often it mattered, and
/// how much in total.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExcessSummary {
    /// Largest excess over the series (radians).
    pub max: f32,
    /// Number of samples whose excess exceeds the threshold.
    pub samples_over: usize,
    /// Time integral of the excess (radian·seconds).
    pub integral: f32,
}

/// Summarise per-frame excesses sampled every `dt` seconds, counting frames above
/// `threshold` (the §5 report uses 1°).
pub fn summarize_excess(excess: &[f32], dt: f32, threshold: f32) -> ExcessSummary {
    let max = excess.iter().copied().fold(0.0_f32, f32::max);
    let samples_over = excess.iter().filter(|e| **e > threshold).count();
    let integral = excess.iter().sum::<f32>() * dt;
    ExcessSummary {
        max,
        samples_over,
        integral,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excess_on_either_side() {
        let elbow = JointRange::degrees(0.0, 150.0);
        assert_eq!(elbow.excess(1.0), 0.0);
        assert!((elbow.excess(160f32.to_radians()) - 10f32.to_radians()).abs() < 1e-6);
        assert!((elbow.excess(-0.1) - 0.1).abs() < 1e-7);
        assert!((elbow.clamp(3.0) - 150f32.to_radians()).abs() < 1e-6);
    }

    #[test]
    fn summary_counts_and_integrates() {
        let s = summarize_excess(&[0.0, 0.02, 0.05, 0.0], 0.5, 0.03);
        assert_eq!(s.samples_over, 1);
        assert!((s.max - 0.05).abs() < 1e-7);
        assert!((s.integral - 0.035).abs() < 1e-7);
    }
}
