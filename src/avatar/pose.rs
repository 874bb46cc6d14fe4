//! Poses and forward kinematics: joint rotations (relative to the rest pose) in, world
//! transforms of every joint, end site and body site out.

use super::skeleton::{JointId, Skeleton};
use glam::{Affine3A, Quat, Vec3};

/// Local joint rotations of one skeleton, relative to the rest pose (identity = rest), plus
/// the position of `humanoid_root`. Indexed by [`JointId`].
#[derive(Clone, Debug, PartialEq)]
pub struct Pose {
    /// World position of `humanoid_root`.
    pub root_position: Vec3,
    rotations: Vec<Quat>,
}

impl Pose {
    /// The rest pose of `skeleton` (every rotation identity, root at its rest centre).
    pub fn rest(skeleton: &Skeleton) -> Pose {
        Pose {
            root_position: skeleton.joints()[0].rest_centre,
            rotations: vec![Quat::IDENTITY; skeleton.joints().len()],
        }
    }

    /// The local rotation of a joint.
    pub fn rotation(&self, joint: JointId) -> Quat {
        self.rotations[joint.0]
    }

    /// Sets the local rotation of a joint (normalised, so callers may compose freely).
    pub fn set_rotation(&mut self, joint: JointId, rotation: Quat) {
        self.rotations[joint.0] = rotation.normalize();
    }

    /// Sets every rotation to the shortest-arc interpolation from `a` (fraction 0) to `b`
    /// (fraction 1), two poses of the same skeleton; the root position is left alone.
    pub fn blend_from(&mut self, a: &Pose, b: &Pose, fraction: f32) {
        for ((out, from), to) in self
            .rotations
            .iter_mut()
            .zip(&a.rotations)
            .zip(&b.rotations)
        {
            *out = from.slerp(*to, fraction);
        }
    }

    /// All local rotations, in joint order.
    pub fn rotations(&self) -> &[Quat] {
        &self.rotations
    }
}

/// World transforms of every joint of one pose: the output of forward kinematics.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldPose {
    /// World orientation of each joint's frame, by [`JointId`].
    pub orientations: Vec<Quat>,
    /// World position of each joint's centre, by [`JointId`].
    pub positions: Vec<Vec3>,
    /// World positions of the skeleton's end sites, in [`Skeleton::end_sites`] order.
    pub end_sites: Vec<Vec3>,
}

impl WorldPose {
    /// The full world transform of a joint's frame.
    pub fn transform(&self, joint: JointId) -> Affine3A {
        Affine3A::from_rotation_translation(self.orientations[joint.0], self.positions[joint.0])
    }

    /// A point given in a joint's frame, in world coordinates.
    pub fn point(&self, joint: JointId, local: Vec3) -> Vec3 {
        self.positions[joint.0] + self.orientations[joint.0] * local
    }

    /// A direction given in a joint's frame, in world coordinates.
    pub fn direction(&self, joint: JointId, local: Vec3) -> Vec3 {
        self.orientations[joint.0] * local
    }
}

impl Skeleton {
    /// Forward kinematics: world transforms of every joint and end site for `pose`. A joint's
    /// rotation turns its own segment (and everything below it) about its centre.
    pub fn forward_kinematics(&self, pose: &Pose) -> WorldPose {
        let mut world = WorldPose {
            orientations: Vec::with_capacity(self.joints().len()),
            positions: Vec::with_capacity(self.joints().len()),
            end_sites: Vec::with_capacity(self.end_sites().len()),
        };
        self.forward_kinematics_into(pose, &mut world);
        world
    }

    /// [`Skeleton::forward_kinematics`] into an existing buffer, to avoid allocating once per
    /// frame in the synthesiser and renderer.
    pub fn forward_kinematics_into(&self, pose: &Pose, world: &mut WorldPose) {
        world.orientations.clear();
        world.positions.clear();
        world.end_sites.clear();
        for (index, joint) in self.joints().iter().enumerate() {
            let local = pose.rotations[index];
            match joint.parent {
                None => {
                    world.orientations.push(local);
                    world.positions.push(pose.root_position);
                }
                Some(parent) => {
                    let parent_orientation = world.orientations[parent.0];
                    let offset = self.rest_offset(JointId(index));
                    let position = world.positions[parent.0] + parent_orientation * offset;
                    world.orientations.push(parent_orientation * local);
                    world.positions.push(position);
                }
            }
        }
        for site in self.end_sites() {
            let position = world.point(site.parent, site.offset);
            world.end_sites.push(position);
        }
    }
}
