//! Which side of the body an arm or hand is on.

use glam::{Quat, Vec3};

/// Left or right, in the avatar's own terms (H-Anim: +X is the avatar's left).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// The avatar's left (`l_*` joints, x > 0).
    Left,
    /// The avatar's right (`r_*` joints, x < 0).
    Right,
}

impl Side {
    /// +1 for left, −1 for right: the sign of "outward" along the body's +X (left) axis.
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

    /// Mirror a point or direction given for the right side onto this side (x → −x for left).
    pub fn from_right(self, v: Vec3) -> Vec3 {
        match self {
            Side::Left => Vec3::new(-v.x, v.y, v.z),
            Side::Right => v,
        }
    }

    /// Mirror a rotation given for the right side onto this side. Reflecting space in the
    /// YZ plane maps a rotation about axis `a` to one about `(aₓ, −a_y, −a_z)`.
    pub fn rotation_from_right(self, q: Quat) -> Quat {
        match self {
            Side::Left => Quat::from_xyzw(q.x, -q.y, -q.z, q.w),
            Side::Right => q,
        }
    }
}
