//! Capsules (a segment swept by a sphere) and exact segment–segment closest points.
//!
//! The procedural avatar's limbs and torso are capsules, so contact, clearance and
//! penetration are exact distances between segments, no mesh needed (§2.2, §5 item 9).

use glam::Vec3;

use crate::numeric::convex_minimum;

/// Squared lengths below this (m²) count as a degenerate (point) segment: 1e-12 m² is a
/// 1 µm segment, far below any body part and above f32 noise at body scale.
const DEGENERATE_SEGMENT_SQUARED: f32 = 1e-12;

/// A capsule: every point within `radius` of the segment `a`–`b` (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capsule {
    /// One end of the axis segment.
    pub a: Vec3,
    /// The other end of the axis segment.
    pub b: Vec3,
    /// Radius of the swept sphere.
    pub radius: f32,
}

/// The closest points of two segments, with their parameters along each segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentClosest {
    /// Parameter in `[0, 1]` along the first segment.
    pub s: f32,
    /// Parameter in `[0, 1]` along the second segment.
    pub t: f32,
    /// Closest point on the first segment.
    pub on_first: Vec3,
    /// Closest point on the second segment.
    pub on_second: Vec3,
    /// Distance between the two closest points.
    pub distance: f32,
}

/// Closest points between segments `p1`–`q1` and `p2`–`q2`.
///
/// Ericson, *Real-Time Collision Detection* (2005) §5.1.9, including the degenerate cases
/// where either segment is a point and the parallel case (any closest pair is returned).
pub fn closest_points_on_segments(p1: Vec3, q1: Vec3, p2: Vec3, q2: Vec3) -> SegmentClosest {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.length_squared();
    let e = d2.length_squared();
    let f = d2.dot(r);
    let (s, t);
    if a <= DEGENERATE_SEGMENT_SQUARED && e <= DEGENERATE_SEGMENT_SQUARED {
        s = 0.0;
        t = 0.0;
    } else if a <= DEGENERATE_SEGMENT_SQUARED {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(r);
        if e <= DEGENERATE_SEGMENT_SQUARED {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > DEGENERATE_SEGMENT_SQUARED * a.max(e) {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    let on_first = p1 + d1 * s;
    let on_second = p2 + d2 * t;
    SegmentClosest {
        s,
        t,
        on_first,
        on_second,
        distance: on_first.distance(on_second),
    }
}

/// Parameter in `[0, 1]` and point of the segment `a`–`b` closest to `p`.
pub fn closest_point_on_segment(p: Vec3, a: Vec3, b: Vec3) -> (f32, Vec3) {
    let d = b - a;
    let len2 = d.length_squared();
    if len2 <= DEGENERATE_SEGMENT_SQUARED {
        return (0.0, a);
    }
    let t = ((p - a).dot(d) / len2).clamp(0.0, 1.0);
    (t, a + d * t)
}

impl Capsule {
    /// A capsule from its axis ends and radius.
    pub fn new(a: Vec3, b: Vec3, radius: f32) -> Self {
        Capsule { a, b, radius }
    }

    /// Signed distance between the two surfaces: positive is a gap, negative is the depth
    /// of interpenetration (the §5 contact measure `d`).
    pub fn surface_distance(&self, other: &Capsule) -> f32 {
        closest_points_on_segments(self.a, self.b, other.a, other.b).distance
            - self.radius
            - other.radius
    }

    /// Penetration depth `max(0, r_a + r_b − dist)` (§5 item 9); 0 when apart or touching.
    pub fn penetration(&self, other: &Capsule) -> f32 {
        (-self.surface_distance(other)).max(0.0)
    }

    /// Signed distance from a point to this capsule's surface (negative inside).
    pub fn point_distance(&self, p: Vec3) -> f32 {
        closest_point_on_segment(p, self.a, self.b).1.distance(p) - self.radius
    }

    /// Signed distance from segment `p`–`q` (a zero-radius bone axis) to this surface.
    pub fn segment_distance(&self, p: Vec3, q: Vec3) -> f32 {
        closest_points_on_segments(self.a, self.b, p, q).distance - self.radius
    }

    /// The direction from the axis to `p` (the surface normal there); `None` on the axis
    /// itself or for a point that is not finite.
    pub fn outward(&self, p: Vec3) -> Option<Vec3> {
        (p - closest_point_on_segment(p, self.a, self.b).1).try_normalize()
    }

    /// The move along `out` (a unit vector pointing out of the capsule) that takes `p` to the
    /// surface: zero when `p` is not inside, or cannot be measured. Exact where the move keeps
    /// `p` beside the same stretch of the axis (any move across a side, perpendicular to it).
    pub fn exit_along(&self, p: Vec3, out: Vec3) -> Vec3 {
        let from_axis = p - closest_point_on_segment(p, self.a, self.b).1;
        let distance = from_axis.length();
        if !out.is_finite() || distance.is_nan() || distance >= self.radius {
            return Vec3::ZERO;
        }
        // The smallest d ≥ 0 with |from_axis + out·d| = radius.
        let along = from_axis.dot(out);
        let d = -along + (along * along - distance * distance + self.radius * self.radius).sqrt();
        out * d
    }
}

/// Ternary-search steps of [`TaperedCapsule::surface_distance`]: (2/3)⁶⁰ of the axis, far
/// below a micrometre.
const TAPER_SEARCH_STEPS: usize = 60;

/// A capsule whose radius varies linearly along its axis (a rounded cone: the union of the
/// balls of radius `radius_a … radius_b` centred along `a … b`), like the avatar's forearm,
/// 40 mm at the elbow and 25 mm at the wrist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaperedCapsule {
    /// One end of the axis.
    pub a: Vec3,
    /// The other end of the axis.
    pub b: Vec3,
    /// Radius at `a`.
    pub radius_a: f32,
    /// Radius at `b`.
    pub radius_b: f32,
}

impl TaperedCapsule {
    /// The radius at `s` of the way from `a` to `b`.
    pub fn radius_at(&self, s: f32) -> f32 {
        self.radius_a + (self.radius_b - self.radius_a) * s.clamp(0.0, 1.0)
    }

    /// Signed distance between this surface and `other`'s (negative: the depth of
    /// interpenetration). Over the axis it is `dist(axis point, other's axis) − radius −
    /// other's radius`, convex in the axis parameter (a distance to a segment minus a linear
    /// radius), so a ternary search finds its least value.
    pub fn surface_distance(&self, other: &Capsule) -> f32 {
        let at = |s: f32| {
            let point = self.a.lerp(self.b, s);
            closest_point_on_segment(point, other.a, other.b)
                .1
                .distance(point)
                - self.radius_at(s)
                - other.radius
        };
        convex_minimum(at, TAPER_SEARCH_STEPS).1
    }

    /// Penetration depth into `other` (0 when apart or touching).
    pub fn penetration(&self, other: &Capsule) -> f32 {
        (-self.surface_distance(other)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tapered_capsule_is_as_thick_as_its_radius_where_it_touches() {
        let torso = Capsule::new(Vec3::ZERO, Vec3::Y, 0.1);
        // Parallel to the torso's axis 0.13 m away, 40 mm thick at the bottom, 25 at the top:
        // the bottom end reaches into the torso by 10 mm.
        let forearm = TaperedCapsule {
            a: Vec3::new(0.13, 0.0, 0.0),
            b: Vec3::new(0.13, 1.0, 0.0),
            radius_a: 0.04,
            radius_b: 0.025,
        };
        assert!((forearm.penetration(&torso) - 0.01).abs() < 1e-5);
        // Turned round, the thin end is the one at the bottom: the thick end still is
        // the deepest point.
        let turned = TaperedCapsule {
            a: forearm.b,
            b: forearm.a,
            radius_a: 0.025,
            radius_b: 0.04,
        };
        assert!((turned.penetration(&torso) - 0.01).abs() < 1e-5);
        // Crossing the torso's axis at its thin end: that end's radius counts.
        let crossing = TaperedCapsule {
            a: Vec3::new(0.5, 0.5, 0.0),
            b: Vec3::new(0.12, 0.5, 0.0),
            radius_a: 0.04,
            radius_b: 0.025,
        };
        assert!((crossing.surface_distance(&torso) - (0.12 - 0.1 - 0.025)).abs() < 1e-5);
        let uniform = Capsule::new(crossing.a, crossing.b, 0.025);
        assert!(
            (crossing.surface_distance(&torso) - uniform.surface_distance(&torso)).abs() < 1e-5
        );
    }

    #[test]
    fn crossing_segments_meet_at_their_crossing() {
        let c = closest_points_on_segments(
            Vec3::new(-1.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.5, -1.0, 0.3),
            Vec3::new(0.5, 1.0, 0.3),
        );
        assert!((c.distance - 0.3).abs() < 1e-6);
        assert!((c.s - 0.75).abs() < 1e-6 && (c.t - 0.5).abs() < 1e-6);
    }

    #[test]
    fn parallel_and_point_segments() {
        let c = closest_points_on_segments(Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Y + Vec3::X);
        assert!((c.distance - 1.0).abs() < 1e-6);
        let p = closest_points_on_segments(Vec3::Z, Vec3::Z, Vec3::ZERO, Vec3::X * 2.0);
        assert!((p.distance - 1.0).abs() < 1e-6);
        // Beyond the end: the clamped end point is closest.
        let e = closest_points_on_segments(
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(3.0, 0.0, 0.0),
            Vec3::new(4.0, 1.0, 0.0),
        );
        assert!((e.distance - 2.0).abs() < 1e-6);
    }

    #[test]
    fn penetration_of_overlapping_capsules() {
        let arm = Capsule::new(Vec3::ZERO, Vec3::X, 0.04);
        let torso = Capsule::new(Vec3::new(0.5, -1.0, 0.1), Vec3::new(0.5, 1.0, 0.1), 0.15);
        assert!((arm.surface_distance(&torso) - (0.1 - 0.19)).abs() < 1e-6);
        assert!((arm.penetration(&torso) - 0.09).abs() < 1e-6);
        let far = Capsule::new(Vec3::new(0.0, 0.0, 1.0), Vec3::new(1.0, 0.0, 1.0), 0.1);
        assert_eq!(arm.penetration(&far), 0.0);
    }

    /// A point inside leaves along the given direction exactly onto the surface, also when
    /// that direction is not the normal at the point; a point outside stays.
    #[test]
    fn a_point_inside_exits_along_the_asked_direction_onto_the_surface() {
        let torso = Capsule::new(Vec3::ZERO, Vec3::Y, 0.1);
        let p = Vec3::new(0.0, 0.5, 0.03);
        let moved = p + torso.exit_along(p, Vec3::Z);
        assert!(
            (moved - Vec3::new(0.0, 0.5, 0.1)).length() < 1e-6,
            "{moved}"
        );
        // Behind the axis, sent out in front: across the axis to the front surface.
        let behind = Vec3::new(0.02, 0.5, -0.05);
        let moved = behind + torso.exit_along(behind, Vec3::Z);
        assert!(
            moved.z > 0.0 && (torso.point_distance(moved)).abs() < 1e-6,
            "{moved}"
        );
        assert_eq!(
            torso.exit_along(Vec3::new(0.0, 0.5, 0.2), Vec3::Z),
            Vec3::ZERO
        );
        assert_eq!(torso.outward(Vec3::new(0.0, 0.5, 0.2)), Some(Vec3::Z));
        assert_eq!(torso.outward(Vec3::new(0.0, 0.5, 0.0)), None);
    }
}
