//! Biovision hierarchy (BVH) export: the avatar's skeleton as a BVH `HIERARCHY` with its rest
//! offsets, and the animation's joint rotations as `MOTION` frames.
//!
//! Conventions (reference `avatars-animation.md` §4.1, checked against Blender's importer):
//! every `ROOT`/`JOINT`/`End Site` line is followed by `{` on its own line, then `OFFSET`,
//! then `CHANNELS`; channels listed A B C mean the local rotation R = R_A·R_B·R_C, in degrees.
//! Every joint gets `Zrotation Xrotation Yrotation` unless its middle angle would come near
//! that order's singularity (x = ±90°, where the curves flip between frames: an elbow flexed
//! past 90° and turned does it in ordinary signing); such a joint gets, for this animation,
//! the Euler order whose middle angle stays farthest from ±90° (reference §4.1: "choose each
//! joint's Euler order to keep gimbal lock away from the working range"). Readers take the
//! order from each CHANNELS line, as the format intends. The root's OFFSET is zero and its position channels carry its
//! world position, which readers that replace and readers that add the offset agree on.
//! Lengths are in **centimetres** (the customary BVH unit of mocap tools; import into Blender
//! with Scale 0.01 for metres). Axes are H-Anim's: +Y up, the avatar faces +Z.
//!
//! H-Anim's rest frames are aligned with the world, so a joint's BVH OFFSET is simply its rest
//! centre minus its parent's, and the animation's local rotations are the BVH rotations.

use std::fmt::Write as _;

use glam::{EulerRot, Quat};

use crate::avatar::{JointId, Skeleton};
use crate::synth::Animation;

/// BVH lengths are written in centimetres.
pub const BVH_UNITS_PER_METRE: f64 = 100.0;
/// Decimals of lengths (cm): 1e-6 cm, far below anything the float positions carry.
const LENGTH_DECIMALS: usize = 6;
/// Z-X-Y is kept for a joint whose middle angle stays within this of zero (60°, i.e. 30°
/// away from the singularity, where the decomposition is still well conditioned).
const SAFE_MIDDLE_ANGLE: f64 = std::f64::consts::FRAC_PI_3;
/// Below this cos(x) the Euler decomposition is at its singularity (x = ±90°, within
/// ~0.0001°), where only the sum or difference of z and y is defined.
const GIMBAL_LOCK_COSINE: f64 = 1e-6;
/// Decimals of angles (degrees): 1e-6° moves a fingertip at arm's length by ~0.01 µm.
const ANGLE_DECIMALS: usize = 6;

/// The BVH text of `animation`, performed on `skeleton`.
pub fn write_bvh(animation: &Animation, skeleton: &Skeleton) -> String {
    let order = Hierarchy::new(skeleton, animation);
    let mut out = String::new();
    out.push_str("HIERARCHY\n");
    order.write_joint(skeleton, JointId(0), 0, &mut out);
    out.push_str("MOTION\n");
    let _ = writeln!(out, "Frames: {}", animation.frames().len());
    let _ = writeln!(out, "Frame Time: {:.7}", 1.0 / f64::from(animation.fps()));
    let mut previous: Vec<[f64; 3]> = vec![[0.0; 3]; skeleton.joints().len()];
    for pose in animation.frames() {
        let root = pose.root_position.as_dvec3() * BVH_UNITS_PER_METRE;
        let mut values = vec![root.x, root.y, root.z];
        for &joint in &order.depth_first {
            let order = order.orders[joint.0];
            let angles = order.continuous_angles(pose.rotation(joint), previous[joint.0]);
            previous[joint.0] = angles;
            values.extend(angles.iter().map(|a| a.to_degrees()));
        }
        let mut line = String::with_capacity(values.len() * 12);
        for (index, value) in values.iter().enumerate() {
            if index > 0 {
                line.push(' ');
            }
            let decimals = if index < 3 {
                LENGTH_DECIMALS
            } else {
                ANGLE_DECIMALS
            };
            // `-0.000000` reads the same but looks like a bug to a person checking the file.
            let value = if value.abs() < 0.5 * 10f64.powi(-(decimals as i32)) {
                0.0
            } else {
                *value
            };
            let _ = write!(line, "{value:.decimals$}");
        }
        out.push_str(&line);
        out.push('\n');
    }
    out
}

/// The skeleton's tree, in the depth-first order BVH lists joints and channels in.
struct Hierarchy {
    children: Vec<Vec<JointId>>,
    depth_first: Vec<JointId>,
    orders: Vec<ChannelOrder>,
}

impl Hierarchy {
    fn new(skeleton: &Skeleton, animation: &Animation) -> Hierarchy {
        let mut children = vec![Vec::new(); skeleton.joints().len()];
        for (index, joint) in skeleton.joints().iter().enumerate() {
            if let Some(parent) = joint.parent {
                children[parent.0].push(JointId(index));
            }
        }
        let mut depth_first = Vec::with_capacity(children.len());
        let mut stack = vec![JointId(0)];
        while let Some(joint) = stack.pop() {
            depth_first.push(joint);
            stack.extend(children[joint.0].iter().rev());
        }
        Hierarchy {
            children,
            depth_first,
            orders: (0..skeleton.joints().len())
                .map(|index| {
                    ChannelOrder::for_rotations(
                        animation
                            .frames()
                            .iter()
                            .map(|p| p.rotation(JointId(index))),
                    )
                })
                .collect(),
        }
    }

    fn write_joint(&self, skeleton: &Skeleton, joint: JointId, depth: usize, out: &mut String) {
        let indent = "\t".repeat(depth);
        let is_root = skeleton.get(joint).parent.is_none();
        let keyword = if is_root { "ROOT" } else { "JOINT" };
        let _ = writeln!(out, "{indent}{keyword} {}", skeleton.get(joint).name);
        let _ = writeln!(out, "{indent}{{");
        let offset = if is_root {
            glam::DVec3::ZERO
        } else {
            skeleton.rest_offset(joint).as_dvec3()
        };
        write_offset(out, &indent, offset);
        let rotations = self.orders[joint.0].channel_names();
        if is_root {
            let _ = writeln!(
                out,
                "{indent}\tCHANNELS 6 Xposition Yposition Zposition {rotations}"
            );
        } else {
            let _ = writeln!(out, "{indent}\tCHANNELS 3 {rotations}");
        }
        for &child in &self.children[joint.0] {
            self.write_joint(skeleton, child, depth + 1, out);
        }
        if self.children[joint.0].is_empty() {
            let _ = writeln!(out, "{indent}\tEnd Site");
            let _ = writeln!(out, "{indent}\t{{");
            write_offset(out, &format!("{indent}\t"), end_offset(skeleton, joint));
            let _ = writeln!(out, "{indent}\t}}");
        }
        let _ = writeln!(out, "{indent}}}");
    }
}

fn write_offset(out: &mut String, indent: &str, offset_m: glam::DVec3) {
    let v = offset_m * BVH_UNITS_PER_METRE;
    let _ = writeln!(
        out,
        "{indent}\tOFFSET {:.d$} {:.d$} {:.d$}",
        v.x,
        v.y,
        v.z,
        d = LENGTH_DECIMALS
    );
}

/// Where a leaf joint's bone ends (in its frame, m): its H-Anim end site (the top of the
/// head, a fingertip) when it has one; otherwise the bone continued along its rest direction
/// by its own length from its parent — a BVH leaf needs an End Site, and this is the bone
/// Blender would draw for it.
fn end_offset(skeleton: &Skeleton, joint: JointId) -> glam::DVec3 {
    match skeleton
        .end_sites()
        .iter()
        .find(|site| site.parent == joint)
    {
        Some(site) => site.offset.as_dvec3(),
        None => {
            let length = skeleton.rest_offset(joint).length();
            (skeleton.bone_direction(joint) * length).as_dvec3()
        }
    }
}

/// The six Euler orders (channels A B C with R = R_A·R_B·R_C): each has its singularity
/// where the middle angle reaches ±90°.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ChannelOrder {
    /// Zrotation Xrotation Yrotation: the customary order.
    Zxy,
    /// Xrotation Yrotation Zrotation.
    Xyz,
    /// Yrotation Zrotation Xrotation.
    Yzx,
    /// Zrotation Yrotation Xrotation.
    Zyx,
    /// Xrotation Zrotation Yrotation.
    Xzy,
    /// Yrotation Xrotation Zrotation.
    Yxz,
}

impl ChannelOrder {
    const ALL: [ChannelOrder; 6] = [
        ChannelOrder::Zxy,
        ChannelOrder::Xyz,
        ChannelOrder::Yzx,
        ChannelOrder::Zyx,
        ChannelOrder::Xzy,
        ChannelOrder::Yxz,
    ];

    /// Z-X-Y if its middle angle stays within [`SAFE_MIDDLE_ANGLE`] over these rotations,
    /// otherwise the order whose middle angle stays farthest from the singularity.
    fn for_rotations(rotations: impl Iterator<Item = Quat> + Clone) -> ChannelOrder {
        let worst_middle = |order: ChannelOrder| {
            rotations
                .clone()
                .map(|q| q.as_dquat().normalize().to_euler(order.euler()).1.abs())
                .fold(0.0, f64::max)
        };
        if worst_middle(ChannelOrder::Zxy) <= SAFE_MIDDLE_ANGLE {
            return ChannelOrder::Zxy;
        }
        let scored = ChannelOrder::ALL.map(|order| (worst_middle(order), order));
        scored
            .iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map_or(ChannelOrder::Zxy, |best| best.1)
    }

    /// Whether the axes follow X → Y → Z → X: then R_B(±90°)·R_C(c) = R_A(±c)·R_B(±90°),
    /// otherwise R_A(∓c)·R_B(±90°).
    fn is_cyclic(self) -> bool {
        matches!(
            self,
            ChannelOrder::Zxy | ChannelOrder::Xyz | ChannelOrder::Yzx
        )
    }

    fn channel_names(self) -> &'static str {
        match self {
            ChannelOrder::Zxy => "Zrotation Xrotation Yrotation",
            ChannelOrder::Xyz => "Xrotation Yrotation Zrotation",
            ChannelOrder::Yzx => "Yrotation Zrotation Xrotation",
            ChannelOrder::Zyx => "Zrotation Yrotation Xrotation",
            ChannelOrder::Xzy => "Xrotation Zrotation Yrotation",
            ChannelOrder::Yxz => "Yrotation Xrotation Zrotation",
        }
    }

    fn euler(self) -> EulerRot {
        match self {
            ChannelOrder::Zxy => EulerRot::ZXY,
            ChannelOrder::Xyz => EulerRot::XYZ,
            ChannelOrder::Yzx => EulerRot::YZX,
            ChannelOrder::Zyx => EulerRot::ZYX,
            ChannelOrder::Xzy => EulerRot::XZY,
            ChannelOrder::Yxz => EulerRot::YXZ,
        }
    }

    /// Angles (a, b, c) in radians, in channel order, with R_A(a)·R_B(b)·R_C(c) = `rotation`,
    /// chosen among the equivalent triples to be nearest `previous` (the same joint's angles
    /// in the frame before), so that curves stay continuous through ±180° and near the
    /// singularity instead of flipping between frames.
    fn continuous_angles(self, rotation: Quat, previous: [f64; 3]) -> [f64; 3] {
        use std::f64::consts::{PI, TAU};
        let (a, b, c) = rotation.as_dquat().normalize().to_euler(self.euler());
        let near = |angle: f64, reference: f64| angle - TAU * ((angle - reference) / TAU).round();
        if b.cos() < GIMBAL_LOCK_COSINE {
            // At b = ±90° only a ± c is determined: split it so both angles move as little
            // as possible.
            let sign = if self.is_cyclic() {
                b.signum()
            } else {
                -b.signum()
            };
            let change = near(a + sign * c - (previous[0] + sign * previous[2]), 0.0);
            return [
                previous[0] + change / 2.0,
                near(b, previous[1]),
                previous[2] + sign * change / 2.0,
            ];
        }
        // R_A(a+π)·R_B(π−b)·R_C(c+π) is the same rotation.
        let candidates = [[a, b, c], [a + PI, PI - b, c + PI]].map(|triple| {
            [
                near(triple[0], previous[0]),
                near(triple[1], previous[1]),
                near(triple[2], previous[2]),
            ]
        });
        let distance = |t: &[f64; 3]| {
            (t[0] - previous[0]).powi(2)
                + (t[1] - previous[1]).powi(2)
                + (t[2] - previous[2]).powi(2)
        };
        if distance(&candidates[1]) < distance(&candidates[0]) {
            candidates[1]
        } else {
            candidates[0]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DQuat, Vec3};

    fn rebuild(order: ChannelOrder, angles: [f64; 3]) -> DQuat {
        let about = |axis: char, angle: f64| match axis {
            'X' => DQuat::from_rotation_x(angle),
            'Y' => DQuat::from_rotation_y(angle),
            _ => DQuat::from_rotation_z(angle),
        };
        let axes: Vec<char> = order
            .channel_names()
            .split(' ')
            .map(|c| c.chars().next().unwrap())
            .collect();
        about(axes[0], angles[0]) * about(axes[1], angles[1]) * about(axes[2], angles[2])
    }

    #[test]
    fn euler_triples_rebuild_the_rotation_and_stay_continuous() {
        for order in ChannelOrder::ALL {
            let mut previous = [0.0; 3];
            // Flexing through 150° about each axis in turn passes every order's singularity.
            for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
                for step in 0..=60 {
                    let angle = (step as f32 * 2.5).to_radians();
                    let rotation = Quat::from_axis_angle(axis, -angle)
                        * Quat::from_axis_angle(Vec3::new(axis.y, axis.z, axis.x), 0.3);
                    let angles = order.continuous_angles(rotation, previous);
                    let rebuilt = rebuild(order, angles);
                    let target = rotation.as_dquat();
                    let gap = (rebuilt - target).length().min((rebuilt + target).length());
                    assert!(gap < 1e-6, "{order:?} step {step}: {angles:?}");
                    if step > 0 {
                        let jump = (0..3)
                            .map(|k| (angles[k] - previous[k]).abs())
                            .fold(0.0, f64::max);
                        assert!(jump < 0.2, "{order:?} step {step}: jumped {jump} rad");
                    }
                    previous = angles;
                }
            }
        }
    }

    #[test]
    fn a_joint_near_the_z_x_y_singularity_gets_an_order_that_is_not() {
        let quiet = [Quat::from_rotation_x(0.5), Quat::from_rotation_y(1.0)];
        assert_eq!(
            ChannelOrder::for_rotations(quiet.into_iter()),
            ChannelOrder::Zxy
        );
        // An elbow flexed 110° and pronated 40°: Z-X-Y's middle angle passes 60°.
        let elbow = [
            Quat::IDENTITY,
            Quat::from_rotation_x(-110f32.to_radians()) * Quat::from_rotation_y(0.7),
        ];
        let order = ChannelOrder::for_rotations(elbow.into_iter());
        assert_ne!(order, ChannelOrder::Zxy);
        let middle = elbow[1].as_dquat().to_euler(order.euler()).1.abs();
        assert!(middle < SAFE_MIDDLE_ANGLE, "{order:?}: {middle}");
    }
}
