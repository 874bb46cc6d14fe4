//! Analytic two-bone IK with a swivel angle (Tolani, Goswami & Badler 2000; §3.1).
//!
//! The shoulder–wrist distance fixes the elbow flexion (law of cosines); the elbow then lies
//! on a circle around the shoulder–wrist axis, and the swivel angle ψ picks the point:
//! ψ = 0 is the lowest point (elbow below the shoulder–wrist line), +ψ swings the elbow
//! outward, away from the torso, on either side.

use glam::{Mat3, Quat, Vec3};

use super::limits::ELBOW_FLEXION;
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
    /// Shortest shoulder–wrist distance: the elbow at its flexion limit.
    pub fn min_reach(&self) -> f32 {
        let (a, b) = (self.upper_arm, self.forearm);
        let inner = std::f32::consts::PI - ELBOW_FLEXION.max;
        (a * a + b * b - 2.0 * a * b * inner.cos()).max(0.0).sqrt()
    }

    /// Longest shoulder–wrist distance the solver uses (just short of straight).
    pub fn max_reach(&self) -> f32 {
        self.upper_arm + self.forearm - STRAIGHT_ARM_MARGIN
    }
}

/// The rest pose of an arm, from which joint rotations are measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestArm {
    /// Unit direction shoulder → elbow at rest.
    pub upper_arm_axis: Vec3,
    /// Unit elbow hinge axis at rest: flexing about it by +φ bends the forearm forward.
    pub hinge_axis: Vec3,
    /// Elbow flexion already present at rest (radians).
    pub elbow_flexion: f32,
}

impl RestArm {
    /// The H-Anim default: arms straight down, elbow straight; flexion swings the forearm
    /// forward, i.e. about −X (the same axis on both sides).
    pub const HANGING: RestArm = RestArm {
        upper_arm_axis: Vec3::NEG_Y,
        hinge_axis: Vec3::NEG_X,
        elbow_flexion: 0.0,
    };

    /// The rest arm of a skeleton given by its rest joint centres. A nearly straight rest
    /// elbow takes its hinge from the body: perpendicular to the upper arm, about −left.
    pub fn from_joint_centres(shoulder: Vec3, elbow: Vec3, wrist: Vec3, body: &BodyAxes) -> Self {
        let upper = (elbow - shoulder).normalize_or(-body.up);
        let fore = (wrist - elbow).normalize_or(upper);
        let bent = upper.cross(fore);
        let hinge = if bent.length() > 1e-3 {
            bent.normalize()
        } else {
            (-body.left - upper * upper.dot(-body.left)).normalize_or(-body.left)
        };
        let flexion = bent.length().atan2(upper.dot(fore));
        RestArm {
            upper_arm_axis: upper,
            hinge_axis: hinge,
            elbow_flexion: flexion,
        }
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
    /// Elbow flexion (0 = straight).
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

    /// The elbow circle for a wrist target. Targets out of reach (too far, or closer than
    /// the elbow's flexion limit allows) are replaced by the closest reachable point on the
    /// same line, and the distance is reported in `shortfall`.
    pub fn new(
        shoulder: Vec3,
        lengths: ArmLengths,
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
        let d = raw.clamp(lengths.min_reach(), lengths.max_reach());
        let wrist = shoulder + axis * d;
        let cos_inner = ((l1 * l1 + l2 * l2 - d * d) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
        let elbow_flexion = std::f32::consts::PI - cos_inner.acos();
        let cos_alpha = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
        let centre = shoulder + axis * (l1 * cos_alpha);
        let radius = l1 * (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt();
        let down = -body.up;
        let vertical = down.dot(axis);
        let blend =
            ((vertical.abs() - VERTICAL_BLEND_START) / (1.0 - VERTICAL_BLEND_START)).max(0.0);
        // Arm pointing down: the elbow goes back; pointing up: forward.
        let reference = down - body.forward * (blend * vertical.signum());
        let u = (reference - axis * reference.dot(axis)).normalize_or(body.forward);
        let v = axis.cross(u) * side.sign();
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
    /// Elbow flexion, 0 = straight (radians).
    pub elbow_flexion: f32,
    /// Shoulder rotation (world axes, relative to the rest arm).
    pub shoulder_rotation: Quat,
    /// Elbow hinge rotation in the upper arm's rest frame (relative to the rest flexion).
    pub elbow_rotation: Quat,
    /// World rotation of the forearm (shoulder · elbow), before any forearm twist.
    pub forearm_rotation: Quat,
    /// World hinge axis of the elbow.
    pub hinge: Vec3,
    /// Distance from the asked target to the reached wrist (0 when reachable).
    pub shortfall: f32,
}

/// Solve the arm for swivel angle `psi` on a precomputed elbow circle.
pub fn solve_on_circle(
    circle: &ElbowCircle,
    shoulder: Vec3,
    rest: &RestArm,
    psi: f32,
) -> TwoBoneSolution {
    let elbow = circle.elbow(psi);
    let w = circle.offset_direction(psi);
    let upper = (elbow - shoulder).normalize_or(circle.axis);
    // Hinge ⟂ the arm plane, oriented so that rotating the upper arm about it bends toward
    // the wrist; equals normalise(x × f) when bent and stays defined when straight.
    let hinge = w.cross(circle.axis).normalize_or(rest.hinge_axis);
    let hinge = (hinge - upper * hinge.dot(upper)).normalize_or(hinge);
    let rest_x = rest.upper_arm_axis;
    let rest_h = (rest.hinge_axis - rest_x * rest.hinge_axis.dot(rest_x)).normalize();
    let from = Mat3::from_cols(rest_x, rest_h, rest_x.cross(rest_h));
    let to = Mat3::from_cols(upper, hinge, upper.cross(hinge));
    let shoulder_rotation = Quat::from_mat3(&(to * from.transpose())).normalize();
    let elbow_rotation = Quat::from_axis_angle(rest_h, circle.elbow_flexion - rest.elbow_flexion);
    TwoBoneSolution {
        elbow,
        wrist: circle.wrist,
        elbow_flexion: circle.elbow_flexion,
        shoulder_rotation,
        elbow_rotation,
        forearm_rotation: (shoulder_rotation * elbow_rotation).normalize(),
        hinge,
        shortfall: circle.shortfall,
    }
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
    let circle = ElbowCircle::new(shoulder, lengths, target, side, body);
    solve_on_circle(&circle, shoulder, rest, psi)
}
