//! Path shapes: where a stroke takes the wrist, as a displacement from the stroke's start
//! for progress `s ∈ [0, 1]` (every path starts at zero displacement). Directions, planes and
//! clock positions follow the H-Anim frame seen by the signer (+X left, +Y up, +Z out).

use std::f32::consts::TAU;

use glam::Vec3;

use crate::phonology::direction::{EllipseDirection, PlaneDirection};

/// Below this length (m) a vector has no usable direction (0.01 mm).
const NEGLIGIBLE_LENGTH: f32 = 1e-5;

/// An oscillation laid over a path: wavy (sine) or zigzag (triangle) across the direction of
/// travel, its amplitude growing or shrinking linearly along the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillation {
    /// Unit direction of the excursion (across the path); `None` on a circle = radial.
    pub across: Option<Vec3>,
    /// Excursion at the start (m).
    pub amplitude: f32,
    /// Amplitude at the end, as a factor of the start's.
    pub end_factor: f32,
    /// Full waves along the path.
    pub cycles: f32,
    /// Zigzag (sharp turns) rather than wavy.
    pub sharp: bool,
}

impl Oscillation {
    /// Excursion at progress `s` (m, signed).
    fn excursion(&self, s: f32) -> f32 {
        let phase = s * self.cycles;
        let wave = if self.sharp {
            triangle(phase)
        } else {
            (phase * TAU).sin()
        };
        self.amplitude * (1.0 + (self.end_factor - 1.0) * s) * wave
    }
}

/// A triangle wave of period 1 with the sine's phase: 0 → 1 → 0 → −1 → 0.
fn triangle(phase: f32) -> f32 {
    let x = phase.rem_euclid(1.0);
    if x < 0.25 {
        4.0 * x
    } else if x < 0.75 {
        2.0 - 4.0 * x
    } else {
        4.0 * x - 4.0
    }
}

/// A circle, ellipse or spiral: the wrist starts on it and goes round its centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CirclePath {
    /// Unit vector from the centre to the start point.
    pub from_centre: Vec3,
    /// Unit tangent of the motion at the start (the sense of rotation).
    pub tangent: Vec3,
    /// Radius at the start (m).
    pub radius: f32,
    /// Radius at the end as a factor of the start's (spirals).
    pub end_factor: f32,
    /// Angle swept (radians, > 0).
    pub sweep: f32,
    /// Ellipse: unit long axis (in the plane) and long-to-short ratio (1 = circle).
    pub ellipse: Option<(Vec3, f32)>,
    /// Wave laid over the rim (radial).
    pub oscillation: Option<Oscillation>,
}

impl CirclePath {
    fn point(&self, s: f32) -> Vec3 {
        let angle = s * self.sweep;
        let mut radius = self.radius * (1.0 + (self.end_factor - 1.0) * s);
        if let Some(wave) = &self.oscillation {
            radius += wave.excursion(s);
        }
        let p = radius * (angle.cos() * self.from_centre + angle.sin() * self.tangent);
        match self.ellipse {
            None => p,
            Some((long, ratio)) => {
                // Area-preserving stretch: long axis × √ratio, short axis ÷ √ratio.
                let root = ratio.max(1.0).sqrt();
                let along = p.dot(long);
                (p - along * long) / root + along * root * long
            }
        }
    }
}

/// Where a stroke takes the wrist, relative to where it starts.
#[derive(Clone, Debug, PartialEq)]
pub enum Path {
    /// No displacement (wrist movements, finger play, holds, posture changes).
    Still,
    /// A straight line, with an optional bulge (an arc: `bulge · sin(πs)`) and wave.
    Line {
        /// Displacement at the end (m).
        delta: Vec3,
        /// Peak sideways bulge of an arc (m; zero for a straight line).
        bulge: Vec3,
        /// Wavy or zigzag excursion.
        oscillation: Option<Oscillation>,
    },
    /// Round a centre.
    Circle(CirclePath),
    /// Several paths one after the other without stopping (fused movements), each taking
    /// its share of the progress.
    Chain(Vec<(f32, Path)>),
}

impl Path {
    /// A straight line.
    pub fn line(delta: Vec3) -> Path {
        Path::Line {
            delta,
            bulge: Vec3::ZERO,
            oscillation: None,
        }
    }

    /// Displacement from the start at progress `s`.
    pub fn displacement(&self, s: f32) -> Vec3 {
        match self {
            Path::Still => Vec3::ZERO,
            Path::Line {
                delta,
                bulge,
                oscillation,
            } => {
                let mut p = *delta * s + *bulge * (s * std::f32::consts::PI).sin();
                if let Some(wave) = oscillation
                    && let Some(across) = wave.across
                {
                    p += across * wave.excursion(s);
                }
                p
            }
            Path::Circle(circle) => circle.point(s) - circle.point(0.0),
            Path::Chain(parts) => {
                let mut offset = Vec3::ZERO;
                let mut begin = 0.0;
                for (index, (share, part)) in parts.iter().enumerate() {
                    let end = begin + share;
                    if s <= end || index + 1 == parts.len() {
                        let local = if *share > 0.0 {
                            ((s - begin) / share).clamp(0.0, 1.0)
                        } else {
                            1.0
                        };
                        return offset + part.displacement(local);
                    }
                    offset += part.displacement(1.0);
                    begin = end;
                }
                offset
            }
        }
    }

    /// The same path with every vector multiplied component-wise by `axes` (±1 per axis): the
    /// mirror image for the other hand of a symmetric sign.
    pub fn mirrored(&self, axes: Vec3) -> Path {
        match self {
            Path::Still => Path::Still,
            Path::Line {
                delta,
                bulge,
                oscillation,
            } => Path::Line {
                delta: *delta * axes,
                bulge: *bulge * axes,
                oscillation: oscillation.map(|mut wave| {
                    wave.across = wave.across.map(|a| a * axes);
                    wave
                }),
            },
            Path::Circle(circle) => Path::Circle(CirclePath {
                from_centre: circle.from_centre * axes,
                tangent: circle.tangent * axes,
                ellipse: circle.ellipse.map(|(long, ratio)| (long * axes, ratio)),
                ..*circle
            }),
            Path::Chain(parts) => Path::Chain(
                parts
                    .iter()
                    .map(|(share, part)| (*share, part.mirrored(axes)))
                    .collect(),
            ),
        }
    }

    /// The same path scaled by `factor` (repetitions that grow or shrink).
    pub fn scaled(&self, factor: f32) -> Path {
        match self {
            Path::Still => Path::Still,
            Path::Line {
                delta,
                bulge,
                oscillation,
            } => Path::Line {
                delta: *delta * factor,
                bulge: *bulge * factor,
                oscillation: oscillation.map(|mut wave| {
                    wave.amplitude *= factor;
                    wave
                }),
            },
            Path::Circle(circle) => Path::Circle(CirclePath {
                radius: circle.radius * factor,
                oscillation: circle.oscillation.map(|mut wave| {
                    wave.amplitude *= factor;
                    wave
                }),
                ..*circle
            }),
            Path::Chain(parts) => Path::Chain(
                parts
                    .iter()
                    .map(|(share, part)| (*share, part.scaled(factor)))
                    .collect(),
            ),
        }
    }

    /// Rough length of the path (m), for durations of fused chains.
    pub fn length(&self) -> f32 {
        const SAMPLES: usize = 16;
        let mut total = 0.0;
        let mut last = self.displacement(0.0);
        for i in 1..=SAMPLES {
            let p = self.displacement(i as f32 / SAMPLES as f32);
            total += p.distance(last);
            last = p;
        }
        total
    }
}

/// The clock face of the plane perpendicular to `normal`: the unit directions of 12 o'clock
/// ("up") and 3 o'clock ("right", the signer's right side).
///
/// 12 o'clock is world up projected into the plane; in a horizontal plane (vertical normal)
/// it is away from the signer (+Z). 3 o'clock is the signer's right (−X) projected into the
/// plane; in a sagittal plane (left–right normal) it is away from the signer. Both depend
/// only on the plane, not on the normal's sense, so clock positions mean the same for a
/// circle and its reverse.
pub fn clock_face(normal: Vec3) -> (Vec3, Vec3) {
    let n = normal.try_normalize().unwrap_or(Vec3::Z);
    let project = |v: Vec3| {
        let p = v - n * v.dot(n);
        (p.length() > 0.3).then(|| p.normalize())
    };
    let up = project(Vec3::Y).unwrap_or_else(|| project(Vec3::Z).unwrap_or(Vec3::Y));
    // Right: perpendicular to up in the plane, on the signer's right (or out, in a sagittal plane).
    let candidate = n.cross(up).normalize_or(Vec3::NEG_X);
    let preferred = if project(Vec3::NEG_X).is_some() {
        Vec3::NEG_X
    } else {
        Vec3::Z
    };
    let right = if candidate.dot(preferred) >= 0.0 {
        candidate
    } else {
        -candidate
    };
    (up, right)
}

/// The unit vector of a clock position (or arc direction) on a clock face.
pub fn clock_vector(face: (Vec3, Vec3), position: PlaneDirection) -> Vec3 {
    let (up, right) = face;
    let diagonal = std::f32::consts::FRAC_1_SQRT_2;
    let (a, b) = match position {
        PlaneDirection::Up => (1.0, 0.0),
        PlaneDirection::UpRight => (diagonal, diagonal),
        PlaneDirection::Right => (0.0, 1.0),
        PlaneDirection::DownRight => (-diagonal, diagonal),
        PlaneDirection::Down => (-1.0, 0.0),
        PlaneDirection::DownLeft => (-diagonal, -diagonal),
        PlaneDirection::Left => (0.0, -1.0),
        PlaneDirection::UpLeft => (diagonal, -diagonal),
    };
    up * a + right * b
}

/// The long axis of an ellipse on a clock face: horizontal = 3 o'clock, vertical = 12.
pub fn ellipse_axis(face: (Vec3, Vec3), direction: EllipseDirection) -> Vec3 {
    let (up, right) = face;
    match direction {
        EllipseDirection::Horizontal => right,
        EllipseDirection::Vertical => up,
        EllipseDirection::UpRight => (up + right).normalize(),
        EllipseDirection::UpLeft => (up - right).normalize(),
    }
}

/// `v` with its component along `axis` removed and normalised, if anything is left.
pub fn perpendicular(v: Vec3, axis: Vec3) -> Option<Vec3> {
    let a = axis.try_normalize()?;
    let p = v - a * v.dot(a);
    (p.length() > NEGLIGIBLE_LENGTH).then(|| p.normalize())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_starts_at_zero() {
        let circle = Path::Circle(CirclePath {
            from_centre: Vec3::NEG_Y,
            tangent: Vec3::NEG_X,
            radius: 0.1,
            end_factor: 1.0,
            sweep: TAU,
            ellipse: Some((Vec3::X, 2.0)),
            oscillation: None,
        });
        assert!(circle.displacement(0.0).length() < 1e-6);
        assert!(
            circle.displacement(1.0).length() < 1e-5,
            "a full circle closes"
        );
        let chain = Path::Chain(vec![(0.5, Path::line(Vec3::X)), (0.5, Path::line(Vec3::Y))]);
        assert!((chain.displacement(1.0) - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-6);
        assert!((chain.displacement(0.5) - Vec3::X).length() < 1e-6);
    }

    #[test]
    fn the_frontal_clock_face_has_up_and_the_signers_right() {
        let (up, right) = clock_face(Vec3::Z);
        assert!((up - Vec3::Y).length() < 1e-6 && (right - Vec3::NEG_X).length() < 1e-6);
        // Same face for the opposite normal.
        assert_eq!(clock_face(Vec3::NEG_Z), (up, right));
        let (up, right) = clock_face(Vec3::Y);
        assert!((up - Vec3::Z).length() < 1e-6 && (right - Vec3::NEG_X).length() < 1e-6);
        let (up, right) = clock_face(Vec3::X);
        assert!((up - Vec3::Y).length() < 1e-6 && (right - Vec3::Z).length() < 1e-6);
    }

    #[test]
    fn a_wave_returns_to_its_line_at_whole_cycles() {
        let wave = Path::Line {
            delta: Vec3::X,
            bulge: Vec3::ZERO,
            oscillation: Some(Oscillation {
                across: Some(Vec3::Y),
                amplitude: 0.05,
                end_factor: 1.0,
                cycles: 3.0,
                sharp: true,
            }),
        };
        assert!((wave.displacement(1.0) - Vec3::X).length() < 1e-5);
        assert!((wave.displacement(1.0 / 12.0).y - 0.05).abs() < 1e-5);
    }
}
