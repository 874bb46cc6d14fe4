//! Anatomical joint rotation limits, stored as swing–twist: a twist range about the bone and
//! an elliptical swing cone with one half-angle per quadrant (flexion/extension ×
//! abduction/adduction). Euler limits misbehave near 90° of elevation; swing–twist does not.
//!
//! Ranges are the AAOS column of Norkin & White, *Measurement of Joint Motion*, Table A.1 and
//! the Eaton hand ranges, as summarised in `docs/avatar.md` (§ joint limits); values marked
//! *recollection* there are classic textbook figures not checked against a source.

use glam::{Quat, Vec3};

use crate::numeric::{atan2, scaled_axis};

/// An allowed range of one rotation component, radians (`min` ≤ 0 ≤ `max`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisRange {
    /// Most negative allowed angle (extension, adduction, external rotation, …).
    pub min: f32,
    /// Most positive allowed angle (flexion, abduction, internal rotation, …).
    pub max: f32,
}

impl AxisRange {
    fn degrees(min: f32, max: f32) -> AxisRange {
        AxisRange {
            min: min.to_radians(),
            max: max.to_radians(),
        }
    }

    fn symmetric(half: f32) -> AxisRange {
        AxisRange::degrees(-half, half)
    }

    fn excess(&self, angle: f32) -> f32 {
        (angle - self.max).max(self.min - angle).max(0.0)
    }

    fn limit_towards(&self, angle: f32) -> f32 {
        if angle >= 0.0 { self.max } else { -self.min }
    }
}

/// A joint rotation split into its anatomical components (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Components {
    /// Rotation about the bone (internal rotation, pronation, turn to the left: positive).
    pub twist: f32,
    /// Flexion (positive) / extension (negative).
    pub flexion: f32,
    /// Abduction, radial deviation, elevation (positive) / the opposite (negative).
    pub abduction: f32,
}

/// The rotation limits of one joint, with the anatomical axes in the joint's rest frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// True for `humanoid_root`, whose rotation is the whole body's orientation.
    pub free: bool,
    /// Unit twist axis (along the bone), signed so positive twist is internal
    /// rotation / pronation / turning to the avatar's left.
    pub twist_axis: Vec3,
    /// Unit axis of flexion (positive rotation about it flexes).
    pub flexion_axis: Vec3,
    /// Unit axis of abduction (positive rotation about it abducts).
    pub abduction_axis: Vec3,
    /// Twist range.
    pub twist: AxisRange,
    /// Flexion (max) / extension (−min) range.
    pub flexion: AxisRange,
    /// Abduction (max) / adduction (−min) range.
    pub abduction: AxisRange,
}

/// Spine joints at LOA-2 between the pelvis and the neck; the trunk's total range is shared
/// equally among them.
const SPINE_JOINT_COUNT: f32 = 6.0;
/// Neck joints at LOA-2 (vc4, vc2, skullbase); the neck's total range is shared among them.
const NECK_JOINT_COUNT: f32 = 3.0;
/// Fingers have no active axial rotation; this allows the passive play of their joints so
/// that handshape tables rounded to a degree or two are not reported as violations.
const FINGER_TWIST_PLAY_DEG: f32 = 5.0;

impl JointLimits {
    fn new(twist: AxisRange, flexion: AxisRange, abduction: AxisRange) -> JointLimits {
        JointLimits {
            free: false,
            twist_axis: Vec3::Y,
            flexion_axis: Vec3::X,
            abduction_axis: Vec3::Z,
            twist,
            flexion,
            abduction,
        }
    }

    /// The anatomical ranges of the H-Anim joint called `name` (axes are set later by
    /// [`JointLimits::orient`] from the avatar's rest geometry).
    pub fn for_joint(name: &str) -> JointLimits {
        let d = AxisRange::degrees;
        let base = name
            .strip_prefix("l_")
            .or(name.strip_prefix("r_"))
            .unwrap_or(name);
        let finger_twist = AxisRange::symmetric(FINGER_TWIST_PLAY_DEG);
        let none = AxisRange::degrees(0.0, 0.0);
        match base {
            "humanoid_root" => JointLimits {
                free: true,
                ..JointLimits::new(none, none, none)
            },
            // Sacroiliac nutation is a few degrees.
            "sacroiliac" => JointLimits::new(
                AxisRange::symmetric(4.0),
                AxisRange::symmetric(4.0),
                AxisRange::symmetric(4.0),
            ),
            // Thoracolumbar totals (AAOS, recollection): flexion 80, extension 25, lateral
            // flexion 35, rotation 45.
            "vl5" | "vl3" | "vl1" | "vt10" | "vt6" | "vt1" => JointLimits::new(
                AxisRange::symmetric(45.0 / SPINE_JOINT_COUNT),
                d(-25.0 / SPINE_JOINT_COUNT, 80.0 / SPINE_JOINT_COUNT),
                AxisRange::symmetric(35.0 / SPINE_JOINT_COUNT),
            ),
            // Cervical totals (reference §3.4, recollection): flexion 45, extension 45,
            // lateral flexion 45, rotation 70 (middle of 60–80).
            "vc4" | "vc2" | "skullbase" => JointLimits::new(
                AxisRange::symmetric(70.0 / NECK_JOINT_COUNT),
                AxisRange::symmetric(45.0 / NECK_JOINT_COUNT),
                AxisRange::symmetric(45.0 / NECK_JOINT_COUNT),
            ),
            // Clavicle: protraction/retraction ±25 (flexion axis), elevation 35 / depression
            // 10 (abduction axis), axial rotation ±30 (Inman et al., recollection).
            "sternoclavicular" => JointLimits::new(
                AxisRange::symmetric(30.0),
                AxisRange::symmetric(25.0),
                d(-10.0, 35.0),
            ),
            // The acromioclavicular joint adds small adjustments only (recollection).
            "acromioclavicular" => JointLimits::new(
                AxisRange::symmetric(15.0),
                AxisRange::symmetric(10.0),
                AxisRange::symmetric(10.0),
            ),
            // AAOS: flexion 180 / extension 60, abduction 180, internal 70 / external 90.
            // Adduction 75: a cross-body reach at shoulder height (horizontal adduction 135
            // from 90° abduction, i.e. 45° past straight ahead) needs a 64° medial swing
            // component; 75 leaves room for reaches to the opposite face.
            "shoulder" => JointLimits::new(d(-90.0, 70.0), d(-60.0, 180.0), d(-75.0, 180.0)),
            // AAOS: flexion 0–150; pronation 80 / supination 80 (forearm twist lives here).
            "elbow" => JointLimits::new(d(-80.0, 80.0), d(0.0, 150.0), none),
            // AAOS: flexion 80 / extension 70, radial 20 / ulnar 30 deviation.
            "radiocarpal" => JointLimits::new(none, d(-70.0, 80.0), d(-30.0, 20.0)),
            // Thumb CMC: palmar abduction 70 (AAOS); opposition turns the first metacarpal
            // axially (≈ 45°, recollection). Flexion/extension is the sweep in the palm's
            // plane, and the rest pose is not its zero: the H-Anim rest spreads the thumb
            // metacarpal 72° from the index's (`hanim2-default`), past the full radial
            // abduction of 60° (Eaton), where AAOS measures from the thumb alongside the
            // index. Measured from the rest, extension is therefore 0 and flexion the whole
            // arc, Eaton's radial abduction 60 + AAOS flexion 15 = 75.
            "carpometacarpal_1" => JointLimits::new(d(-15.0, 45.0), d(0.0, 75.0), d(0.0, 70.0)),
            // Thumb MCP (AAOS 0–50, Eaton hyperextension 10).
            "metacarpophalangeal_1" => {
                JointLimits::new(finger_twist, d(-10.0, 50.0), AxisRange::symmetric(5.0))
            }
            // Thumb IP (AAOS): flexion 80 / hyperextension 20.
            "carpal_interphalangeal_1" => JointLimits::new(finger_twist, d(-20.0, 80.0), none),
            // Index and middle metacarpals are nearly rigid; ring and little flex 10–15° and
            // 20–30° at the CMC to cup the palm (hand-surgery figures, recollection).
            "carpometacarpal_2" | "carpometacarpal_3" => JointLimits::new(none, d(0.0, 5.0), none),
            "carpometacarpal_4" => JointLimits::new(finger_twist, d(0.0, 15.0), none),
            "carpometacarpal_5" => JointLimits::new(finger_twist, d(0.0, 30.0), none),
            // Finger MCP (AAOS): flexion 90 / hyperextension 45; abduction ≈ 20 each way.
            _ if base.starts_with("metacarpophalangeal_") => {
                JointLimits::new(finger_twist, d(-45.0, 90.0), AxisRange::symmetric(20.0))
            }
            // PIP (AAOS) 0–100.
            _ if base.starts_with("carpal_proximal_interphalangeal_") => {
                JointLimits::new(finger_twist, d(0.0, 100.0), none)
            }
            // DIP (AAOS) 0–90, hyperextension ≈ 10.
            _ if base.starts_with("carpal_distal_interphalangeal_") => {
                JointLimits::new(finger_twist, d(-10.0, 90.0), none)
            }
            _ => JointLimits::new(none, none, none),
        }
    }

    /// Sets the anatomical axes from the rest geometry: `bone` is the unit direction from
    /// the joint towards its child. Positive flexion moves the bone towards the flexion
    /// target (forward for spine and arm, towards the palm for wrist and fingers), positive
    /// abduction towards the abduction target, positive twist turns the reference side
    /// towards the medial side.
    pub fn orient(&mut self, name: &str, bone: Vec3) {
        let side = if name.starts_with("l_") {
            1.0
        } else if name.starts_with("r_") {
            -1.0
        } else {
            0.0
        };
        let lateral = Vec3::X * side;
        let medial = -lateral;
        let palm_normal = medial;
        let base = name.get(2..).filter(|_| side != 0.0).unwrap_or(name);
        // (flexion target, abduction hint, twist reference, twist towards)
        let (flex_target, abduction_hint, twist_ref, twist_towards) = if side == 0.0 {
            (Vec3::Z, Vec3::X, Vec3::Z, Vec3::X)
        } else if base.contains("clavicular") {
            (Vec3::Z, Vec3::Y, Vec3::Z, Vec3::Y)
        } else if base == "shoulder" || base == "elbow" {
            (Vec3::Z, lateral, Vec3::Z, medial)
        } else if base == "carpometacarpal_1" {
            (Vec3::NEG_Z, palm_normal, palm_normal, Vec3::NEG_Z)
        } else if base.ends_with("_1") {
            (
                (palm_normal - Vec3::Z).normalize(),
                Vec3::Y,
                Vec3::Y,
                palm_normal,
            )
        } else {
            (palm_normal, Vec3::Z, Vec3::Z, palm_normal)
        };
        let (bone, flexion_axis) = match digit_hinge_axis(base, palm_normal) {
            // A digit's hinge: its flexion axis is the hand's, and the twist axis is the
            // bone's part across that hinge (see `digit_hinge_axis`).
            Some(hinge) if side != 0.0 => {
                ((bone - hinge * bone.dot(hinge)).normalize_or(bone), hinge)
            }
            _ => {
                let flex_dir = (flex_target - bone * bone.dot(flex_target)).normalize_or(Vec3::Z);
                (bone, bone.cross(flex_dir).normalize_or(Vec3::X))
            }
        };
        self.flexion_axis = flexion_axis;
        let abduction_dir = self.flexion_axis * self.flexion_axis.dot(abduction_hint).signum();
        self.abduction_axis = bone.cross(abduction_dir).normalize_or(Vec3::Z);
        let twist_sign = bone.cross(twist_ref).dot(twist_towards).signum();
        self.twist_axis = bone * if twist_sign == 0.0 { 1.0 } else { twist_sign };
    }

    /// Splits a joint rotation (relative to rest) into twist, flexion and abduction.
    pub fn components(&self, rotation: Quat) -> Components {
        let (swing, twist) = swing_twist(rotation, self.twist_axis);
        let swing_vector = scaled_axis(swing);
        Components {
            twist,
            flexion: swing_vector.dot(self.flexion_axis),
            abduction: swing_vector.dot(self.abduction_axis),
        }
    }

    /// How far (radians) a rotation lies outside the limits: the larger of the twist excess
    /// and the swing's excess beyond its elliptical cone. Zero inside the limits.
    pub fn excess(&self, rotation: Quat) -> f32 {
        if self.free {
            return 0.0;
        }
        self.excess_of(self.components(rotation))
    }

    /// [`JointLimits::excess`] of a rotation already split into its components.
    fn excess_of(&self, c: Components) -> f32 {
        let twist_excess = self.twist.excess(c.twist);
        let swing_excess = match self.swing_scale(c) {
            Some(scale) => (c.flexion.hypot(c.abduction)) * (1.0 - scale),
            None => self
                .flexion
                .excess(c.flexion)
                .hypot(self.abduction.excess(c.abduction)),
        };
        twist_excess.max(swing_excess)
    }

    /// The nearest rotation within the limits (twist clamped, swing pulled radially back to
    /// the cone's edge). Rotations already inside are returned unchanged.
    pub fn clamp(&self, rotation: Quat) -> Quat {
        if self.free {
            return rotation;
        }
        let c = self.components(rotation);
        if self.excess_of(c) == 0.0 {
            return rotation;
        }
        let twist = c.twist.clamp(self.twist.min, self.twist.max);
        let (flexion, abduction) = match self.swing_scale(c) {
            Some(scale) => (c.flexion * scale, c.abduction * scale),
            None => (
                c.flexion.clamp(self.flexion.min, self.flexion.max),
                c.abduction.clamp(self.abduction.min, self.abduction.max),
            ),
        };
        let swing =
            Quat::from_scaled_axis(self.flexion_axis * flexion + self.abduction_axis * abduction);
        (swing * Quat::from_axis_angle(self.twist_axis, twist)).normalize()
    }

    /// For an elliptical cone (both half-angles of the swing's quadrant non-zero): the factor
    /// (≤ 1) that brings the swing back onto the cone. `None` when a half-angle is zero (a
    /// hinge), where the two components are limited separately.
    fn swing_scale(&self, c: Components) -> Option<f32> {
        let flex_limit = self.flexion.limit_towards(c.flexion);
        let abd_limit = self.abduction.limit_towards(c.abduction);
        if flex_limit <= 0.0 || abd_limit <= 0.0 {
            return None;
        }
        let r = (c.flexion / flex_limit).hypot(c.abduction / abd_limit);
        Some(if r <= 1.0 { 1.0 } else { 1.0 / r })
    }
}

/// The flexion axis of a finger joint (MCP, PIP, DIP of digits 2–5) or of the thumb's MCP
/// and IP, in the rest frame: the axis that takes the digit's nominal direction (distal for
/// the fingers, radial — forward, `+Z` on both sides — for the thumb, which the rest pose
/// spreads out to the side) towards the palm. Anatomically these are hinges across the
/// digit (Kapandji; the AAOS goniometer is aligned on the digit's dorsum). The line between
/// two rest joint centres is not exactly across the hinge (the H-Anim finger centres tilt
/// 2–3° palmar and radial, the thumb's point 18° distal of radial); taking the twist axis
/// along that line would read a pure 100° PIP flexion as 6° of twist and 5° of abduction
/// (and a 75° thumb IP flexion as 25° of twist), so the twist axis is the bone's part across
/// the hinge instead. `None` for every other joint (the thumb's CMC is a saddle, not a hinge).
fn digit_hinge_axis(base: &str, palm_normal: Vec3) -> Option<Vec3> {
    let finger = |prefix: &str| {
        base.strip_prefix(prefix)
            .is_some_and(|digit| matches!(digit, "2" | "3" | "4" | "5"))
    };
    let thumb = base == "metacarpophalangeal_1" || base == "carpal_interphalangeal_1";
    let nominal = if thumb {
        Vec3::Z
    } else if finger("metacarpophalangeal_")
        || finger("carpal_proximal_interphalangeal_")
        || finger("carpal_distal_interphalangeal_")
    {
        Vec3::NEG_Y
    } else {
        return None;
    };
    Some(nominal.cross(palm_normal).normalize())
}

/// Splits `rotation` into swing · twist, with the twist about `axis`; returns the swing and
/// the twist angle in (−π, π].
pub fn swing_twist(rotation: Quat, axis: Vec3) -> (Quat, f32) {
    let q = if rotation.w < 0.0 {
        -rotation
    } else {
        rotation
    };
    let projection = Vec3::new(q.x, q.y, q.z).dot(axis);
    let twist_angle = 2.0 * atan2(projection, q.w);
    let twist = Quat::from_axis_angle(axis, twist_angle);
    let swing = q * twist.conjugate();
    let twist_angle = if twist_angle > std::f32::consts::PI {
        twist_angle - std::f32::consts::TAU
    } else {
        twist_angle
    };
    (swing, twist_angle)
}
