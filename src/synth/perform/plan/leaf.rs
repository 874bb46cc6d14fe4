//! Elementary movements → strokes: straight (with arcs, waves, zigzags), circles (with clock
//! positions, extra revolutions, ellipses, spirals), wrist movements and finger play, sized
//! to the avatar and timed by `timing`.

use std::f32::consts::TAU;

use glam::Vec3;

use super::Planner;
use crate::notation::Span;
use crate::phonology::direction::{Direction, PlaneDirection};
use crate::phonology::motion::{
    CircularMotion, DirectedMotion, MotionCommon, Size, SizeChange, WristMove, Zigzag, ZigzagStyle,
};
use crate::phonology::{Digits, defaults::extra_revolutions};
use crate::synth::perform::course::Course;
use crate::synth::perform::local_motion::{FingerPlay, WristOscillation};
use crate::synth::perform::path::{
    CirclePath, Oscillation, Path, clock_face, clock_vector, ellipse_axis, perpendicular,
};
use crate::synth::perform::sizes::{ARC_BULGE, ELLIPSE_RATIO, GROW_FACTOR, size_index};
use crate::synth::perform::timing::{
    CIRCLE_REVOLUTION, CURVE_FACTOR, FINGER_PLAY_STROKE, MIN_ARC_FRACTION, STRAIGHT_STROKE,
    WAVE_CYCLES, WAVE_STROKE, WRIST_STROKE, manner_factor, size_factor, with_timing,
};
use crate::synth::perform::track::{Stroke, Track};

/// Waves per revolution of a wavy or zigzag circle (my estimate: six read as a wavy rim).
const WAVES_PER_REVOLUTION: f32 = 6.0;
/// An oscillation across a path whose direction is this close to vertical (|y| of the unit
/// direction) waves in the clock face's left–right instead of its up–down.
const NEAR_VERTICAL: f32 = 0.7;

/// The unit vector of a direction, or of the direction between two.
fn between(first: Direction, second: Option<Direction>) -> Vec3 {
    let a = first.unit_vector();
    match second {
        None => a,
        Some(b) => (a + b.unit_vector()).try_normalize().unwrap_or(a),
    }
}

/// The end-to-start size factor of a growing or shrinking path.
fn growth(change: Option<SizeChange>, size: Option<Size>) -> f32 {
    let g = GROW_FACTOR[size_index(size)];
    match change {
        None => 1.0,
        Some(SizeChange::Increasing) => g,
        Some(SizeChange::Decreasing) => 1.0 / g,
    }
}

/// The course of a stroke with this manner.
fn course(common: &MotionCommon, default: Course) -> Course {
    if common.manner.halt {
        Course::Halt
    } else {
        default
    }
}

fn stroke(duration: f32, course: Course, path: Path) -> Track {
    Track::Stroke(Stroke {
        duration,
        course,
        path,
        wrist: None,
        finger_play: None,
    })
}

impl Planner<'_> {
    /// A straight or arced movement, possibly wavy or zigzag.
    pub(super) fn directed(
        &mut self,
        motion: &DirectedMotion,
        common: &MotionCommon,
        span: Option<Span>,
    ) -> Track {
        let Some(first) = motion.direction else {
            self.unsupported(
                span,
                "a straight movement without a direction is not performed",
            );
            return Track::hold(0.0);
        };
        let direction = between(first, motion.second_direction);
        let size = motion.size.or(motion.second_size);
        let length = if motion.second_size.is_some() && motion.size != motion.second_size {
            0.5 * (self.sizes.straight(motion.size) + self.sizes.straight(motion.second_size))
        } else {
            self.sizes.straight(size)
        };
        let delta = direction * length;
        let face = clock_face(direction);
        let bulge = motion
            .curve
            .map(|curve| {
                clock_vector(face, curve) * ARC_BULGE[size_index(motion.curve_size)] * length
            })
            .unwrap_or(Vec3::ZERO);
        let oscillation = self.wave(&motion.zigzag, motion, direction, face);
        let mut duration = STRAIGHT_STROKE * size_factor(size);
        let mut default_course = Course::MinJerk;
        if motion.curve.is_some() {
            duration *= CURVE_FACTOR;
        }
        if oscillation.is_some() {
            duration = WAVE_STROKE * size_factor(size);
            default_course = Course::Cruise;
        }
        if motion.brushing.is_some() {
            self.unsupported(
                span,
                "brushing contact on the way is not performed yet; the movement passes without touching",
            );
        }
        if motion.define_name.is_some() {
            self.unsupported(
                span,
                "naming the end location for later reference is not performed yet",
            );
        }
        let duration = with_timing(duration * manner_factor(&common.manner), &common.timing);
        stroke(
            duration,
            course(common, default_course),
            Path::Line {
                delta,
                bulge,
                oscillation,
            }
            .mirrored(self.world_axes),
        )
    }

    fn wave(
        &mut self,
        zigzag: &Zigzag,
        motion: &DirectedMotion,
        direction: Vec3,
        face: (Vec3, Vec3),
    ) -> Option<Oscillation> {
        let style = zigzag.style?;
        let across = match motion.ellipse_direction {
            Some(plane) => ellipse_axis(face, plane),
            None if direction.y.abs() > NEAR_VERTICAL => face.1,
            None => face.0,
        };
        let across = perpendicular(across, direction).unwrap_or(face.0);
        Some(Oscillation {
            across: Some(across),
            amplitude: self.sizes.wave_amplitude(zigzag.size),
            end_factor: growth(zigzag.change, zigzag.change_size),
            cycles: WAVE_CYCLES,
            sharp: style == ZigzagStyle::Zigzag,
        })
    }

    /// A circle, arc of a circle, ellipse or spiral.
    pub(super) fn circular(
        &mut self,
        motion: &CircularMotion,
        common: &MotionCommon,
        span: Option<Span>,
    ) -> Track {
        let Some(first) = motion.axis else {
            self.unsupported(span, "a circular movement without an axis is not performed");
            return Track::hold(0.0);
        };
        let axis = between(first, motion.second_axis);
        let face = clock_face(axis);
        let start = motion.start.unwrap_or(PlaneDirection::Down);
        let from_centre = clock_vector(face, start);
        let tangent = axis.cross(from_centre).normalize_or(face.1);
        let mut sweep = match motion.end {
            None => TAU,
            Some(end) => {
                let to = clock_vector(face, end);
                let angle = axis.dot(from_centre.cross(to)).atan2(from_centre.dot(to));
                let angle = angle.rem_euclid(TAU);
                if angle < 1e-3 { TAU } else { angle }
            }
        };
        sweep += TAU * extra_revolutions(motion) as f32;
        let revolutions = sweep / TAU;
        let oscillation = motion.zigzag.style.map(|style| Oscillation {
            across: None,
            amplitude: self.sizes.wave_amplitude(motion.zigzag.size),
            end_factor: growth(motion.zigzag.change, motion.zigzag.change_size),
            cycles: (WAVES_PER_REVOLUTION * revolutions).round().max(1.0),
            sharp: style == ZigzagStyle::Zigzag,
        });
        let path = Path::Circle(CirclePath {
            from_centre,
            tangent,
            radius: self.sizes.circle_radius(motion.size),
            end_factor: growth(motion.size_change, motion.size_change_size),
            sweep,
            ellipse: motion.ellipse_direction.map(|d| {
                (
                    ellipse_axis(face, d),
                    ELLIPSE_RATIO[size_index(motion.ellipse_size)],
                )
            }),
            oscillation,
        })
        .mirrored(self.world_axes);
        if motion.brushing.is_some() {
            self.unsupported(
                span,
                "brushing contact on the way is not performed yet; the circle passes without touching",
            );
        }
        if motion.define_name.is_some() {
            self.unsupported(
                span,
                "naming the end location for later reference is not performed yet",
            );
        }
        let duration =
            CIRCLE_REVOLUTION * revolutions.max(MIN_ARC_FRACTION) * size_factor(motion.size);
        let duration = with_timing(duration * manner_factor(&common.manner), &common.timing);
        let default_course = if revolutions > 1.01 {
            Course::Cruise
        } else {
            Course::MinJerk
        };
        stroke(duration, course(common, default_course), path)
    }

    /// A wrist movement in place.
    pub(super) fn wrist(
        &mut self,
        motion: Option<WristMove>,
        size: Option<Size>,
        common: &MotionCommon,
        span: Option<Span>,
    ) -> Track {
        let Some(kind) = motion else {
            self.unsupported(span, "a wrist movement without its kind is not performed");
            return Track::hold(0.0);
        };
        let duration = with_timing(WRIST_STROKE * manner_factor(&common.manner), &common.timing);
        Track::Stroke(Stroke {
            wrist: Some(WristOscillation::new(kind, size)),
            course: course(common, Course::MinJerk),
            ..Stroke::hold(duration)
        })
    }

    /// Finger play of the given digits (all fingers when none are given).
    pub(super) fn finger_play(&mut self, digits: Option<&Digits>, common: &MotionCommon) -> Track {
        let mut fingers = [digits.is_none(); 4];
        if let Some(digits) = digits {
            for d in digits.as_slice() {
                if (2..=5).contains(d) {
                    fingers[usize::from(*d) - 2] = true;
                }
            }
            if fingers.iter().all(|f| !f) {
                // Only the thumb named: the fingers next to it play.
                fingers = [true, true, false, false];
            }
        }
        let duration = with_timing(
            FINGER_PLAY_STROKE * manner_factor(&common.manner),
            &common.timing,
        );
        Track::Stroke(Stroke {
            finger_play: Some(FingerPlay { fingers }),
            ..Stroke::hold(duration)
        })
    }
}
