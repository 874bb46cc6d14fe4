//! Body sides for the synthesis: the avatar's [`Side`] plus the mirroring the hand tables
//! need (they are written once, for the right hand).

use glam::{Quat, Vec3};

pub use crate::avatar::Side;

/// Mirroring of right-hand data onto either side.
pub trait MirrorFromRight {
    /// Mirror a point or direction given for the right side onto this side (x → −x for left).
    fn mirror_right(self, v: Vec3) -> Vec3;
    /// Mirror a rotation given for the right side onto this side. Reflecting space in the
    /// YZ plane maps a rotation about axis `a` to one about `(aₓ, −a_y, −a_z)`.
    fn mirror_right_rotation(self, q: Quat) -> Quat;
}

impl MirrorFromRight for Side {
    fn mirror_right(self, v: Vec3) -> Vec3 {
        match self {
            Side::Left => Vec3::new(-v.x, v.y, v.z),
            Side::Right => v,
        }
    }

    fn mirror_right_rotation(self, q: Quat) -> Quat {
        match self {
            Side::Left => Quat::from_xyzw(q.x, -q.y, -q.z, q.w),
            Side::Right => q,
        }
    }
}
