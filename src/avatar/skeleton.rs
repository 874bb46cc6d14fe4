//! The skeleton of one avatar: the H-Anim LOA-2 hierarchy with joint centres derived from the
//! avatar's measurements, each joint with its anatomical rotation limits.

use super::hanim::{self, Scaling};
use super::limits::JointLimits;
use super::measurements::Measurements;
use glam::Vec3;

/// A body side, in the avatar's own frame (left = +X).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Side {
    /// The avatar's left (+X).
    Left,
    /// The avatar's right (−X).
    Right,
}

impl Side {
    /// Both sides, left first (the H-Anim table order).
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];

    /// The H-Anim name prefix: `l_` or `r_`.
    pub fn prefix(self) -> &'static str {
        match self {
            Side::Left => "l_",
            Side::Right => "r_",
        }
    }

    /// +1 for left, −1 for right: the sign of x on this side.
    pub fn sign(self) -> f32 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }

    /// The other side.
    pub fn opposite(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }

    /// Unit vector pointing outward (laterally) on this side.
    pub fn lateral(self) -> Vec3 {
        Vec3::X * self.sign()
    }
}

/// Index of a joint in its [`Skeleton`] (parents always have smaller indices).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct JointId(pub usize);

/// One joint: its place in the hierarchy, rest centre and rotation limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// H-Anim 2.0 joint name (`l_elbow`).
    pub name: &'static str,
    /// H-Anim name of the segment this joint moves (`l_forearm`).
    pub segment: &'static str,
    /// Parent joint; `None` only for `humanoid_root`.
    pub parent: Option<JointId>,
    /// Centre in the rest pose, world coordinates (m). In the rest pose every joint frame is
    /// aligned with the world axes, as H-Anim specifies.
    pub rest_centre: Vec3,
    /// Anatomical rotation limits about this joint.
    pub limits: JointLimits,
}

/// An end-effector point (`skull_tip`, `l_carpal_distal_phalanx_2_tip`): not a joint, but
/// carried by the last joint of a chain and reported with the joints.
#[derive(Clone, Debug, PartialEq)]
pub struct EndSite {
    /// H-Anim site name.
    pub name: &'static str,
    /// Joint whose segment carries the point.
    pub parent: JointId,
    /// Offset from the parent's centre in the parent's frame (= rest world axes).
    pub offset: Vec3,
}

/// The joints of one avatar, parents before children.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    joints: Vec<Joint>,
    end_sites: Vec<EndSite>,
}

/// Per-segment scale factors derived from a set of measurements relative to
/// [`Measurements::HANIM_DEFAULT`].
struct Factors {
    trunk: Vec3,
    head: Vec3,
    upper_arm: f32,
    forearm: f32,
    hand_along: f32,
    hand_across: f32,
}

impl Factors {
    fn new(m: &Measurements) -> Factors {
        let d = Measurements::HANIM_DEFAULT;
        let head = Vec3::new(
            m.head_width / d.head_width,
            m.head_height / d.head_height,
            m.head_depth / d.head_depth,
        );
        // Height = (floor → skull base) × trunk factor + (skull base → top) × head factor.
        let skullbase_y = centre("skullbase").y;
        let head_rise = hanim::END_SITES[0].centre.map_or(0.0, |c| c[1]) - skullbase_y;
        let trunk_vertical = (m.height - head_rise * head.y) / skullbase_y;
        let trunk = Vec3::new(
            m.shoulder_width / d.shoulder_width,
            trunk_vertical,
            m.torso_depth / d.torso_depth,
        );
        // Hand: across-hand components scale by breadth; the along-hand factor is solved so
        // that wrist → middle fingertip is exactly `hand_length`.
        let hand_across = m.hand_breadth / d.hand_breadth;
        let middle = middle_finger_default_vector();
        let across_sq = (middle.x * middle.x + middle.z * middle.z) * hand_across * hand_across;
        let along_sq = (m.hand_length * m.hand_length - across_sq).max(0.0);
        let hand_along = along_sq.sqrt() / middle.y.abs();
        Factors {
            trunk,
            head,
            upper_arm: m.upper_arm,
            forearm: m.forearm,
            hand_along,
            hand_across,
        }
    }

    fn scale(&self, scaling: Scaling, offset: Vec3) -> Vec3 {
        match scaling {
            Scaling::Trunk => offset * self.trunk,
            Scaling::Head => offset * self.head,
            Scaling::UpperArm => offset.normalize_or_zero() * self.upper_arm,
            Scaling::Forearm => offset.normalize_or_zero() * self.forearm,
            Scaling::Hand => {
                offset * Vec3::new(self.hand_across, self.hand_along, self.hand_across)
            }
            Scaling::Thumb => offset * self.hand_along,
        }
    }
}

fn centre(name: &str) -> Vec3 {
    Vec3::from(
        hanim::joint_spec(name)
            .unwrap_or_else(|| panic!("H-Anim table names `{name}`"))
            .centre,
    )
}

/// Default left wrist → middle fingertip vector (the hand-length reference).
fn middle_finger_default_vector() -> Vec3 {
    let tip = hanim::END_SITES
        .iter()
        .find(|s| s.name == "l_carpal_distal_phalanx_3_tip")
        .and_then(|s| s.centre)
        .map(Vec3::from)
        .unwrap_or(Vec3::ZERO);
    tip - centre("l_radiocarpal")
}

impl Skeleton {
    /// The skeleton of an avatar with these measurements: every H-Anim default offset
    /// (child − parent) is scaled by its segment's factor (see [`Scaling`]), so the default
    /// measurements reproduce the H-Anim default humanoid.
    pub fn from_measurements(measurements: &Measurements) -> Skeleton {
        let factors = Factors::new(measurements);
        let mut joints: Vec<Joint> = Vec::with_capacity(hanim::JOINTS.len());
        for spec in &hanim::JOINTS {
            let default = Vec3::from(spec.centre);
            let (parent, rest_centre) = match spec.parent {
                None => (None, factors.scale(spec.scaling, default)),
                Some(parent_name) => {
                    let index = joints
                        .iter()
                        .position(|j| j.name == parent_name)
                        .expect("H-Anim table lists parents first");
                    let offset = default - centre(parent_name);
                    (
                        Some(JointId(index)),
                        joints[index].rest_centre + factors.scale(spec.scaling, offset),
                    )
                }
            };
            joints.push(Joint {
                name: spec.name,
                segment: spec.segment,
                parent,
                rest_centre,
                limits: JointLimits::for_joint(spec.name),
            });
        }
        let mut skeleton = Skeleton {
            joints,
            end_sites: Vec::new(),
        };
        let end_sites = hanim::END_SITES
            .iter()
            .map(|spec| EndSite {
                name: spec.name,
                parent: skeleton
                    .joint(spec.parent)
                    .expect("end-site parents are joints"),
                offset: factors.scale(spec.scaling, hanim::default_tip_offset(spec)),
            })
            .collect();
        skeleton.end_sites = end_sites;
        skeleton.assign_limit_axes();
        skeleton
    }

    /// Orients each joint's limit axes from the rest geometry (bone direction, palm normal).
    fn assign_limit_axes(&mut self) {
        for index in 0..self.joints.len() {
            let bone = self.bone_direction(JointId(index));
            let name = self.joints[index].name;
            self.joints[index].limits.orient(name, bone);
        }
    }

    /// Unit direction from a joint's centre towards its (main) child in the rest pose: the
    /// twist axis of its limits. Spine and neck point up; a wrist points to its middle
    /// finger; a last finger joint points to its tip.
    pub fn bone_direction(&self, id: JointId) -> Vec3 {
        let joint = &self.joints[id.0];
        let target = if joint.name.ends_with("radiocarpal") {
            let side = &joint.name[..2];
            self.joint(&format!("{side}metacarpophalangeal_3"))
                .map(|m| self.joints[m.0].rest_centre)
        } else {
            let child = self
                .joints
                .iter()
                .filter(|c| c.parent == Some(id))
                .find(|c| {
                    // The spine continues up the spine, not into a clavicle.
                    !c.name.contains("sternoclavicular") && c.name != "sacroiliac"
                })
                .map(|c| c.rest_centre);
            child.or_else(|| {
                self.end_sites
                    .iter()
                    .find(|s| s.parent == id)
                    .map(|s| joint.rest_centre + s.offset)
            })
        };
        match target {
            Some(point) => (point - joint.rest_centre).normalize_or(Vec3::Y),
            None if joint.name == "sacroiliac" => Vec3::NEG_Y,
            None => Vec3::Y,
        }
    }

    /// All joints, parents before children.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The end-effector sites (top of the head, fingertips).
    pub fn end_sites(&self) -> &[EndSite] {
        &self.end_sites
    }

    /// The joint with this H-Anim name.
    pub fn joint(&self, name: &str) -> Option<JointId> {
        self.joints.iter().position(|j| j.name == name).map(JointId)
    }

    /// The joint with this id.
    pub fn get(&self, id: JointId) -> &Joint {
        &self.joints[id.0]
    }

    /// Rest centre of the joint called `name` (m). Panics on a name that is not in the
    /// H-Anim table: for internal derivations whose names are fixed.
    pub(crate) fn centre_of(&self, name: &str) -> Vec3 {
        let id = self
            .joint(name)
            .unwrap_or_else(|| panic!("`{name}` is an H-Anim LOA-2 joint"));
        self.joints[id.0].rest_centre
    }

    /// Rest offset of a joint from its parent, in the parent's frame (the root's offset is
    /// its centre).
    pub fn rest_offset(&self, id: JointId) -> Vec3 {
        let joint = &self.joints[id.0];
        match joint.parent {
            Some(parent) => joint.rest_centre - self.joints[parent.0].rest_centre,
            None => joint.rest_centre,
        }
    }

    /// Rest position of an end site, world coordinates.
    pub fn end_site_rest_position(&self, site: &EndSite) -> Vec3 {
        self.joints[site.parent.0].rest_centre + site.offset
    }

    /// Names of all joints, in order.
    pub fn joint_names(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.joints.iter().map(|j| j.name)
    }

    /// Up to three joint names closest to `name`, for "did you mean" hints.
    pub fn similar_names(&self, name: &str) -> Vec<&'static str> {
        let mut scored: Vec<(usize, &'static str)> = self
            .joint_names()
            .map(|candidate| {
                // A truncated name (`skul` for `skullbase`) is as good as a one-letter typo.
                let distance = if candidate.starts_with(name) && !name.is_empty() {
                    1
                } else {
                    edit_distance(name, candidate)
                };
                (distance, candidate)
            })
            .filter(|&(distance, candidate)| distance <= candidate.len().max(name.len()) / 2)
            .collect();
        scored.sort();
        scored.into_iter().take(3).map(|(_, n)| n).collect()
    }
}

/// Levenshtein distance over bytes (joint names are ASCII).
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    for (i, &ca) in a.iter().enumerate() {
        let mut current = vec![i + 1; b.len() + 1];
        for (k, &cb) in b.iter().enumerate() {
            let substitution = previous[k] + usize::from(ca != cb);
            current[k + 1] = substitution.min(previous[k + 1] + 1).min(current[k] + 1);
        }
        previous = current;
    }
    previous[b.len()]
}
