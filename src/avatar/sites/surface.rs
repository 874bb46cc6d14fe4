//! Points on the surfaces of the body's primitives, with their outward normals: the
//! analytic answers from which every derived site is built.

use crate::avatar::geometry::Shape;
use glam::Vec3;

/// A surface point and its unit outward normal.
pub(super) type SurfacePoint = (Vec3, Vec3);

/// Where the ray from an ellipsoid's centre in direction `direction` leaves its surface.
pub(super) fn ellipsoid_ray(shape: &Shape, direction: Vec3) -> SurfacePoint {
    let Shape::Ellipsoid { centre, radii } = *shape else {
        panic!("ellipsoid_ray on a non-ellipsoid");
    };
    let d = direction.normalize_or(Vec3::Z);
    let t = 1.0 / (d / radii).length();
    let point = centre + d * t;
    (point, ellipsoid_normal(centre, radii, point))
}

fn ellipsoid_normal(centre: Vec3, radii: Vec3, point: Vec3) -> Vec3 {
    ((point - centre) / (radii * radii)).normalize_or(Vec3::Z)
}

/// The front (+Z, or −Z with `front = false`) surface point of an ellipsoid at world (x, y),
/// if the ellipsoid covers that point.
pub(super) fn ellipsoid_at(shape: &Shape, x: f32, y: f32, front: bool) -> Option<SurfacePoint> {
    let Shape::Ellipsoid { centre, radii } = *shape else {
        return None;
    };
    let u = (x - centre.x) / radii.x;
    let v = (y - centre.y) / radii.y;
    let rest = 1.0 - u * u - v * v;
    if rest < 0.0 {
        return None;
    }
    let z = centre.z + radii.z * rest.sqrt() * if front { 1.0 } else { -1.0 };
    let point = Vec3::new(x, y, z);
    Some((point, ellipsoid_normal(centre, radii, point)))
}

/// The outermost front (or back) surface point at (x, y) among several ellipsoids, with the
/// index of the one it lies on.
pub(super) fn outermost_at(
    shapes: &[Shape],
    x: f32,
    y: f32,
    front: bool,
) -> Option<(SurfacePoint, usize)> {
    shapes
        .iter()
        .enumerate()
        .filter_map(|(i, s)| ellipsoid_at(s, x, y, front).map(|p| (p, i)))
        .max_by(|a, b| {
            let (za, zb) = (a.0.0.z, b.0.0.z);
            if front {
                za.total_cmp(&zb)
            } else {
                zb.total_cmp(&za)
            }
        })
}

/// A point on a capsule's side at fraction `s` (0 at `a`, 1 at `b`) along its axis, in the
/// direction `around` (made perpendicular to the axis).
pub(super) fn capsule_side(shape: &Shape, s: f32, around: Vec3) -> SurfacePoint {
    let Shape::Capsule {
        a,
        b,
        radius_a,
        radius_b,
    } = *shape
    else {
        panic!("capsule_side on a non-capsule");
    };
    let axis = (b - a).normalize_or(Vec3::NEG_Y);
    let normal = (around - axis * axis.dot(around)).normalize_or(Vec3::Z);
    let radius = radius_a + (radius_b - radius_a) * s;
    (a + (b - a) * s + normal * radius, normal)
}

/// The fraction along a capsule's axis at which the axis reaches height y (clamped to the
/// capsule).
pub(super) fn capsule_fraction_at_height(shape: &Shape, y: f32) -> f32 {
    let Shape::Capsule { a, b, .. } = *shape else {
        return 0.5;
    };
    if (b.y - a.y).abs() < f32::EPSILON {
        return 0.5;
    }
    ((y - a.y) / (b.y - a.y)).clamp(0.0, 1.0)
}

/// The centre of a box face: `face` is a unit axis direction; `shift` moves the point within
/// the face (components along the face normal are ignored).
pub(super) fn box_face(shape: &Shape, face: Vec3, shift: Vec3) -> SurfacePoint {
    let Shape::Box {
        centre,
        half_extents,
    } = *shape
    else {
        panic!("box_face on a non-box");
    };
    let along = (shift - face * face.dot(shift)).clamp(-half_extents, half_extents);
    (centre + face * face.abs().dot(half_extents) + along, face)
}

/// Moves `point` along unit `direction` until it leaves a box (unchanged if it is outside):
/// for knuckle sites, whose finger capsule starts inside the thicker palm.
pub(super) fn out_of_box(shape: &Shape, point: Vec3, direction: Vec3) -> Vec3 {
    let Shape::Box {
        centre,
        half_extents,
    } = *shape
    else {
        return point;
    };
    if shape.signed_distance(point) >= 0.0 {
        return point;
    }
    let local = point - centre;
    let exit = (0..3)
        .filter(|&axis| direction[axis].abs() > 1e-6)
        .map(|axis| (half_extents[axis] * direction[axis].signum() - local[axis]) / direction[axis])
        .fold(f32::INFINITY, f32::min);
    if exit.is_finite() {
        point + direction * exit
    } else {
        point
    }
}
