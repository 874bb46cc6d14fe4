//! Analytic two-bone IK with a swivel angle (Tolani, Goswami & Badler 2000; §3.1).
//!
//! The shoulder–wrist distance fixes the elbow flexion (law of cosines); the elbow then lies
//! on a circle around the shoulder–wrist axis, and the swivel angle ψ picks the point:
//! ψ = 0 is the lowest point (elbow below the shoulder–wrist line), +ψ swings the elbow
//! outward, away from the torso, on either side.

use std::f32::consts::PI;

use glam::{Mat3, Quat, Vec3};

use super::limits::ELBOW_FLEXION;
use crate::numeric::atan2;
use crate::synth::Side;

/// Margin (m) kept from a fully straight arm: at exactly L1 + L2 the hinge axis is undefined
/// and the elbow circle has zero radius. 0.5 mm is invisible and keeps the hinge stable.
const STRAIGHT_ARM_MARGIN: f32 = 5e-4;

/// Above this |down·n| the "lowest point" of the elbow circle is ill-defined (arm nearly
/// vertical); the reference direction is blended toward the body's forward axis (§3.1 step 4).
const VERTICAL_BLEND_START: f32 = 0.9;

/// The body's axes in world coordinates (the torso frame the swivel is measured in).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyAxes {
    /// Up (H-Anim +Y at rest).
    pub up: Vec3,
    /// The way the body faces (H-Anim +Z at rest).
    pub forward: Vec3,
    /// The body's left (H-Anim +X at rest).
    pub left: Vec3,
}

impl BodyAxes {
    /// The H-Anim rest axes.
    pub const REST: BodyAxes = BodyAxes {
        up: Vec3::Y,
        forward: Vec3::Z,
        left: Vec3::X,
    };

    /// The axes of a torso rotated by `rotation` from rest.
    pub fn rotated(rotation: Quat) -> BodyAxes {
        BodyAxes {
            up: rotation * Vec3::Y,
            forward: rotation * Vec3::Z,
            left: rotation * Vec3::X,
        }
    }

    /// "Outward" for an arm on `side`: the body's left for the left arm, right for the right.
    pub fn outward(&self, side: Side) -> Vec3 {
        self.left * side.sign()
    }
}

/// Segment lengths of one arm (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmLengths {
    /// Shoulder to elbow.
    pub upper_arm: f32,
    /// Elbow to wrist.
    pub forearm: f32,
}

impl ArmLengths {
    /// Upper arm plus forearm.
    pub fn total(&self) -> f32 {
        self.upper_arm + self.forearm
    }
}

/// The rest pose of an arm, from which joint rotations are measured.
///
/// The elbow flexes about `hinge_axis`, the avatar's own elbow flexion axis (its joint
/// limits measure flexion about it and allow no other swing). It is perpendicular to the
/// forearm but, on a rest arm that is not perfectly planar, not quite to the upper arm; the
/// solve below is exact for any hinge. Taking the hinge from the bend of a nearly straight
/// rest arm instead (upper × forearm) tilts it by degrees for a millimetre of carrying angle
/// and the avatar then reads 7–10° of forbidden elbow abduction in every bent posture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestArm {
    /// Unit direction shoulder → elbow at rest.
    pub upper_arm_axis: Vec3,
    /// Unit direction elbow → wrist at rest (the forearm's twist axis).
    pub forearm_axis: Vec3,
    /// Unit elbow hinge axis at rest: rotating the forearm about it by +θ flexes the elbow
    /// by θ from its rest flexion (the flexion the avatar's limits measure).
    pub hinge_axis: Vec3,
}

impl RestArm {
    /// The H-Anim default: arms straight down, elbow straight; flexion swings the forearm
    /// forward, i.e. about −X (the same axis on both sides).
    pub const HANGING: RestArm = RestArm {
        upper_arm_axis: Vec3::NEG_Y,
        forearm_axis: Vec3::NEG_Y,
        hinge_axis: Vec3::NEG_X,
    };

    /// The rest arm of a skeleton given by its rest joint centres and the elbow's flexion
    /// axis (`crate::avatar::JointLimits::flexion_axis` of the elbow joint).
    pub fn with_hinge(shoulder: Vec3, elbow: Vec3, wrist: Vec3, hinge: Vec3) -> Self {
        let upper = (elbow - shoulder).normalize_or(Vec3::NEG_Y);
        let fore = (wrist - elbow).normalize_or(upper);
        RestArm {
            upper_arm_axis: upper,
            forearm_axis: fore,
            hinge_axis: (hinge - fore * hinge.dot(fore)).normalize_or(Vec3::NEG_X),
        }
    }

    /// The rest arm of a skeleton given by its rest joint centres, with the hinge the avatar
    /// gives its elbow: perpendicular to the forearm and to the body's forward axis, so
    /// that flexion swings the forearm forward (`JointLimits::orient`).
    pub fn from_joint_centres(shoulder: Vec3, elbow: Vec3, wrist: Vec3, body: &BodyAxes) -> Self {
        let fore = (wrist - elbow).normalize_or(-body.up);
        let forward = (body.forward - fore * body.forward.dot(fore)).normalize_or(body.forward);
        Self::with_hinge(shoulder, elbow, wrist, fore.cross(forward))
    }

    /// The forearm's rest direction turned by elbow flexion `theta` (radians from rest).
    pub fn forearm_at(&self, theta: f32) -> Vec3 {
        Quat::from_axis_angle(self.hinge_axis, theta) * self.forearm_axis
    }

    /// Shoulder–wrist distance with the elbow flexed `theta` from rest.
    pub fn reach_at(&self, lengths: ArmLengths, theta: f32) -> f32 {
        (self.upper_arm_axis * lengths.upper_arm + self.forearm_at(theta) * lengths.forearm)
            .length()
    }

    /// Shortest shoulder–wrist distance: the elbow at its flexion limit.
    pub fn min_reach(&self, lengths: ArmLengths) -> f32 {
        self.reach_at(lengths, ELBOW_FLEXION.max)
    }

    /// Longest shoulder–wrist distance the solver uses: the elbow at its extension limit,
    /// kept just short of straight.
    pub fn max_reach(&self, lengths: ArmLengths) -> f32 {
        self.reach_at(lengths, ELBOW_FLEXION.min)
            .min(lengths.total() - STRAIGHT_ARM_MARGIN)
    }

    /// The elbow flexion (from rest, within [`ELBOW_FLEXION`]) that puts the wrist `d` from
    /// the shoulder: the root nearest `hint` when there are two, else the flexion that
    /// comes closest.
    pub fn flexion_for(&self, lengths: ArmLengths, d: f32, hint: f32) -> f32 {
        let (l1, l2) = (lengths.upper_arm, lengths.forearm);
        let (u0, h, f) = (self.upper_arm_axis, self.hinge_axis, self.forearm_axis);
        // u0 · R(θ)f = c0 + a cos θ + b sin θ (Rodrigues), and
        // d² = l1² + l2² + 2 l1 l2 (u0 · R(θ)f).
        let c0 = u0.dot(h) * h.dot(f);
        let a = u0.dot(f) - c0;
        let b = u0.dot(h.cross(f));
        let reach = |t: f32| {
            let (sin, cos) = t.sin_cos();
            (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * (c0 + a * cos + b * sin))
                .max(0.0)
                .sqrt()
        };
        let k = (d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2).max(1e-9) - c0;
        let r = a.hypot(b).max(1e-9);
        let phase = atan2(b, a);
        let (lo, hi) = (ELBOW_FLEXION.min, ELBOW_FLEXION.max);
        let near_range = |t: f32| {
            let turns = ((lo + hi) * 0.5 - t) / std::f32::consts::TAU;
            t + turns.round() * std::f32::consts::TAU
        };
        // The range's ends, the extremes of the sinusoid and, when d is attainable, the two
        // roots (no allocation: this runs for every swivel sample of every frame).
        let spread = (k / r).clamp(-1.0, 1.0).acos();
        let has_roots = (k / r).abs() <= 1.0;
        let candidates = [
            lo,
            hi,
            near_range(phase),
            near_range(phase + PI),
            near_range(phase + spread),
            near_range(phase - spread),
        ];
        let count = if has_roots { 6 } else { 4 };
        candidates[..count]
            .iter()
            .copied()
            .filter(|t| (lo..=hi).contains(t))
            .map(|t| ((reach(t) - d).abs(), (t - hint).abs(), t))
            .min_by(|x, y| {
                // Exact roots first (within 0.01 mm), then the one nearest the hint.
                let (exact_x, exact_y) = (x.0 < 1e-5, y.0 < 1e-5);
                exact_y.cmp(&exact_x).then(if exact_x && exact_y {
                    x.1.total_cmp(&y.1)
                } else {
                    x.0.total_cmp(&y.0)
                })
            })
            .map_or(lo, |(_, _, t)| t)
    }
}

/// The circle the elbow can lie on for one shoulder and wrist position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElbowCircle {
    /// Centre of the circle (on the shoulder–wrist line).
    pub centre: Vec3,
    /// Radius of the circle.
    pub radius: f32,
    /// Unit shoulder → wrist direction.
    pub axis: Vec3,
    /// ψ = 0 direction: the lowest point.
    pub u: Vec3,
    /// ψ = 90° direction: outward for this side.
    pub v: Vec3,
    /// The wrist position actually reached (the target brought within reach).
    pub wrist: Vec3,
    /// Elbow flexion from the rest pose about the rest hinge (radians).
    pub elbow_flexion: f32,
    /// Distance from the target to the reached wrist (0 when reachable).
    pub shortfall: f32,
}

impl ElbowCircle {
    /// The elbow position for swivel angle `psi`.
    pub fn elbow(&self, psi: f32) -> Vec3 {
        self.centre + self.offset_direction(psi) * self.radius
    }

    fn offset_direction(&self, psi: f32) -> Vec3 {
        let (s, c) = psi.sin_cos();
        self.u * c + self.v * s
    }

    /// The directions of ψ = 0 (the lowest point) and ψ = 90° (outward for `side`) on a
    /// circle about the shoulder → wrist direction `axis`.
    pub fn swivel_axes(axis: Vec3, side: Side, body: &BodyAxes) -> (Vec3, Vec3) {
        let down = -body.up;
        let vertical = down.dot(axis);
        let blend =
            ((vertical.abs() - VERTICAL_BLEND_START) / (1.0 - VERTICAL_BLEND_START)).max(0.0);
        // Arm pointing down: the elbow goes back; pointing up: forward.
        let reference = down - body.forward * (blend * vertical.signum());
        let u = (reference - axis * reference.dot(axis)).normalize_or(body.forward);
        (u, axis.cross(u) * side.sign())
    }

    /// The elbow circle for a wrist target. Targets out of reach (too far, or closer than
    /// the elbow's flexion limit allows) are replaced by the closest reachable point on the
    /// same line, and the distance is reported in `shortfall`.
    pub fn new(
        shoulder: Vec3,
        lengths: ArmLengths,
        rest: &RestArm,
        target: Vec3,
        side: Side,
        body: &BodyAxes,
    ) -> Self {
        let (l1, l2) = (lengths.upper_arm, lengths.forearm);
        let to_target = target - shoulder;
        let raw = to_target.length();
        let axis = if raw > 1e-6 {
            to_target / raw
        } else {
            body.forward
        };
        let (near, far) = (rest.min_reach(lengths), rest.max_reach(lengths));
        let d = raw.clamp(near.min(far), far);
        let wrist = shoulder + axis * d;
        let elbow_flexion = rest.flexion_for(lengths, d, 0.0);
        let cos_alpha = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
        let centre = shoulder + axis * (l1 * cos_alpha);
        let radius = l1 * (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt();
        let (u, v) = Self::swivel_axes(axis, side, body);
        ElbowCircle {
            centre,
            radius,
            axis,
            u,
            v,
            wrist,
            elbow_flexion,
            shortfall: (raw - d).abs(),
        }
    }
}

/// One solved arm: positions and the rotations that produce them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoBoneSolution {
    /// Elbow centre.
    pub elbow: Vec3,
    /// Wrist centre reached.
    pub wrist: Vec3,
    /// Elbow flexion from the rest pose (radians).
    pub elbow_flexion: f32,
    /// Shoulder rotation (world axes, relative to the rest arm).
    pub shoulder_rotation: Quat,
    /// Elbow hinge rotation in the upper arm's rest frame (relative to the rest pose).
    pub elbow_rotation: Quat,
    /// World rotation of the forearm (shoulder · elbow), before any forearm twist.
    pub forearm_rotation: Quat,
    /// World hinge axis of the elbow.
    pub hinge: Vec3,
    /// Distance from the asked target to the reached wrist (0 when reachable).
    pub shortfall: f32,
}

/// Solve the arm for swivel angle `psi` on a precomputed elbow circle: the elbow flexes
/// about the rest hinge by the circle's flexion, and the shoulder rotation takes the rest
/// upper arm onto the elbow and the flexed rest forearm onto the wrist (exact, since the
/// flexion was chosen for this shoulder–wrist distance).
pub fn solve_on_circle(
    circle: &ElbowCircle,
    shoulder: Vec3,
    rest: &RestArm,
    psi: f32,
) -> TwoBoneSolution {
    let elbow = circle.elbow(psi);
    // Normal of the arm plane when the arm is (nearly) straight: the elbow's offset from
    // the shoulder–wrist line says which way it bends.
    let normal = circle
        .offset_direction(psi)
        .cross(circle.axis)
        .normalize_or(rest.hinge_axis);
    let elbow_rotation = Quat::from_axis_angle(rest.hinge_axis, circle.elbow_flexion);
    let shoulder_rotation = frame_rotation(
        (
            rest.upper_arm_axis,
            elbow_rotation * rest.forearm_axis,
            rest.hinge_axis,
        ),
        (elbow - shoulder, circle.wrist - elbow, normal),
    );
    TwoBoneSolution {
        elbow,
        wrist: circle.wrist,
        elbow_flexion: circle.elbow_flexion,
        shoulder_rotation,
        elbow_rotation,
        forearm_rotation: (shoulder_rotation * elbow_rotation).normalize(),
        hinge: shoulder_rotation * rest.hinge_axis,
        shortfall: circle.shortfall,
    }
}

/// An arm solved once on its elbow circle, from which the solution at any swivel angle is
/// one rotation away: swivelling turns the whole arm rigidly about the shoulder–wrist axis
/// (shoulder and wrist stay put), so the swivel search costs a quaternion per sample instead
/// of a frame-to-frame rotation fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwivelFamily {
    base: TwoBoneSolution,
    shoulder: Vec3,
    axis: Vec3,
    /// +ψ turns the elbow from `u` towards `v` = `axis × u · side`: about `axis` by
    /// `sign · ψ`.
    sign: f32,
}

impl SwivelFamily {
    /// The family of arms on `circle` (the solution at ψ = 0 computed here).
    pub fn new(circle: &ElbowCircle, shoulder: Vec3, rest: &RestArm) -> Self {
        let sign = if circle.axis.cross(circle.u).dot(circle.v) < 0.0 {
            -1.0
        } else {
            1.0
        };
        SwivelFamily {
            base: solve_on_circle(circle, shoulder, rest, 0.0),
            shoulder,
            axis: circle.axis,
            sign,
        }
    }

    /// The arm at swivel angle `psi` (as [`solve_on_circle`] would solve it).
    pub fn at(&self, psi: f32) -> TwoBoneSolution {
        let turn = Quat::from_axis_angle(self.axis, self.sign * psi);
        let base = &self.base;
        TwoBoneSolution {
            elbow: self.shoulder + turn * (base.elbow - self.shoulder),
            shoulder_rotation: (turn * base.shoulder_rotation).normalize(),
            forearm_rotation: (turn * base.forearm_rotation).normalize(),
            hinge: turn * base.hinge,
            ..*base
        }
    }
}

/// The rotation taking the first bone `a0` onto the direction of `a1` and the plane of
/// (`a0`, `b0`) onto that of (`a1`, `b1`), keeping the side of each plane its `normal`
/// (used when the two bones are in line) points to.
pub fn frame_rotation(from: (Vec3, Vec3, Vec3), to: (Vec3, Vec3, Vec3)) -> Quat {
    let frame = |(a, b, normal): (Vec3, Vec3, Vec3)| {
        let x = a.normalize_or(Vec3::NEG_Y);
        let y = (b - x * b.dot(x))
            .try_normalize()
            .filter(|_| x.cross(b).length() > 1e-5 * b.length())
            .unwrap_or_else(|| normal.cross(x).normalize_or(x.any_orthonormal_vector()));
        Mat3::from_cols(x, y, x.cross(y))
    };
    Quat::from_mat3(&(frame(to) * frame(from).transpose())).normalize()
}

/// Solve one arm: shoulder centre, segment lengths, wrist target, swivel angle `psi`.
pub fn solve_two_bone(
    shoulder: Vec3,
    lengths: ArmLengths,
    target: Vec3,
    psi: f32,
    side: Side,
    body: &BodyAxes,
    rest: &RestArm,
) -> TwoBoneSolution {
    let circle = ElbowCircle::new(shoulder, lengths, rest, target, side, body);
    solve_on_circle(&circle, shoulder, rest, psi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The H-Anim default right arm, slightly bent at rest as real avatars are.
    fn rest_arm() -> (Vec3, ArmLengths, RestArm) {
        let shoulder = Vec3::new(-0.1907, 1.4407, -0.0325);
        let elbow = Vec3::new(-0.1949, 1.1388, -0.0620);
        let wrist = Vec3::new(-0.1959, 0.8694, -0.0521);
        let lengths = ArmLengths {
            upper_arm: shoulder.distance(elbow),
            forearm: elbow.distance(wrist),
        };
        let rest = RestArm::from_joint_centres(shoulder, elbow, wrist, &BodyAxes::REST);
        (shoulder, lengths, rest)
    }

    #[test]
    fn the_flexion_found_gives_the_asked_reach() {
        let (_, lengths, rest) = rest_arm();
        let (near, far) = (rest.min_reach(lengths), rest.max_reach(lengths));
        for k in 0..=20 {
            let d = near + (far - near) * k as f32 / 20.0;
            let theta = rest.flexion_for(lengths, d, 0.0);
            assert!((ELBOW_FLEXION.min..=ELBOW_FLEXION.max).contains(&theta));
            assert!(
                (rest.reach_at(lengths, theta) - d).abs() < 1e-5,
                "d = {d}: θ = {theta} reaches {}",
                rest.reach_at(lengths, theta)
            );
        }
        // Beyond reach: the nearest end of the range.
        let theta = rest.flexion_for(lengths, far + 0.2, 1.0);
        assert!((theta - ELBOW_FLEXION.min).abs() < 1e-3, "{theta}");
    }

    #[test]
    fn a_swivel_family_solves_like_the_circle_on_both_sides() {
        let (shoulder, lengths, rest) = rest_arm();
        for side in [Side::Right, Side::Left] {
            for target in [
                Vec3::new(-0.15, 1.25, 0.30),
                Vec3::new(0.17, 1.40, 0.16),
                Vec3::new(-0.25, 1.75, 0.10),
            ] {
                let circle =
                    ElbowCircle::new(shoulder, lengths, &rest, target, side, &BodyAxes::REST);
                let family = SwivelFamily::new(&circle, shoulder, &rest);
                for degrees in [-150.0f32, -60.0, 0.0, 15.0, 65.0, 120.0] {
                    let psi = degrees.to_radians();
                    let (a, b) = (
                        family.at(psi),
                        solve_on_circle(&circle, shoulder, &rest, psi),
                    );
                    assert!(a.elbow.distance(b.elbow) < 1e-5, "{side:?} {degrees}°");
                    assert!(a.shoulder_rotation.angle_between(b.shoulder_rotation) < 1e-3);
                    assert!(a.forearm_rotation.angle_between(b.forearm_rotation) < 1e-3);
                    assert!(a.hinge.distance(b.hinge) < 1e-5);
                }
            }
        }
    }
}
