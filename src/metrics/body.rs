//! The body as the collision checks see it, in any pose: capsules for each upper arm,
//! forearm and hand, the torso proxy the arm IK keeps clear of
//! (`synth::rig::arm_environment`), and the head as the renderer draws it (cranium, jaw,
//! nose and neck), all carried by their joints so they follow the spine and neck. One
//! [`BodyProxies`] is built per avatar; [`BodyProxies::pose`] places it for a frame.
//!
//! The head is its own solids, not the IK's capsule through the jaw and cranium: that
//! capsule stands 16 mm proud of the jaw and chin and lies 21 mm inside the forehead, so a
//! hand under the chin read as deep in the head and one at the forehead as clear of it.

use glam::{Quat, Vec3};

use super::capsule::{Capsule, TaperedCapsule};
use crate::avatar::{Avatar, JointId, Shape, Side, WorldPose};
use crate::synth::rig::{RigError, arm_environment, arm_rig, joint};

/// A point fixed in a joint's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Anchor {
    joint: JointId,
    offset: Vec3,
}

impl Anchor {
    /// The anchor of rest-pose world point `point` on `joint`.
    fn at_rest(avatar: &Avatar, joint: JointId, point: Vec3) -> Anchor {
        Anchor {
            joint,
            offset: point - avatar.skeleton.get(joint).rest_centre,
        }
    }

    fn world(&self, pose: &WorldPose) -> Vec3 {
        pose.point(self.joint, self.offset)
    }
}

/// A capsule whose axis ends ride on joints.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CarriedCapsule {
    a: Anchor,
    b: Anchor,
    radius: f32,
}

impl CarriedCapsule {
    fn world(&self, pose: &WorldPose) -> Capsule {
        Capsule::new(self.a.world(pose), self.b.world(pose), self.radius)
    }
}

/// The avatar's parts that make up the head proxy: the skull's solids and the neck.
pub const HEAD_PARTS: [&str; 4] = ["cranium", "jaw", "nose", "neck"];

/// One of the avatar's own solids, in its joint's rest-aligned frame.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CarriedSolid {
    joint: JointId,
    shape: Shape,
}

impl CarriedSolid {
    fn world(&self, pose: &WorldPose) -> PosedSolid {
        PosedSolid {
            shape: self.shape,
            to_local: pose.orientations[self.joint.0].inverse(),
            origin: pose.positions[self.joint.0],
        }
    }
}

/// A solid where a frame's pose puts it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosedSolid {
    shape: Shape,
    /// World → the joint's frame: the rotation …
    to_local: Quat,
    /// … about the joint's world centre.
    origin: Vec3,
}

impl PosedSolid {
    /// How deep `capsule` reaches into the solid (m; 0 when apart or touching).
    pub fn penetration(&self, capsule: &Capsule) -> f32 {
        let local = |p: Vec3| self.to_local * (p - self.origin);
        self.shape
            .capsule_penetration(local(capsule.a), local(capsule.b), capsule.radius)
    }
}

/// One arm's capsules.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ArmProxies {
    upper_arm: CarriedCapsule,
    /// Elbow → wrist, with the elbow's radius (`radius`) …
    forearm: CarriedCapsule,
    /// … tapering to this at the wrist.
    forearm_wrist_radius: f32,
    hand: CarriedCapsule,
}

/// The collision proxies of one avatar, ready to be posed.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyProxies {
    torso: Option<CarriedCapsule>,
    head: [Option<CarriedSolid>; HEAD_PARTS.len()],
    left: ArmProxies,
    right: ArmProxies,
}

/// The proxies placed for one frame (world coordinates, metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosedBody {
    /// Torso proxy, when the avatar's body has chest and abdomen.
    pub torso: Option<Capsule>,
    /// The head's solids (cranium, jaw, nose, neck), those the avatar's body has.
    pub head: [Option<PosedSolid>; HEAD_PARTS.len()],
    /// Left arm.
    pub left: PosedArm,
    /// Right arm.
    pub right: PosedArm,
}

/// One arm's capsules for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosedArm {
    /// Shoulder → elbow.
    pub upper_arm: Capsule,
    /// Elbow → wrist, tapering as the avatar's forearm does (40 → 25 mm on the default
    /// arm): with the elbow's radius all along it, a wrist near the chest read 15 mm deeper
    /// than the arm is.
    pub forearm: TaperedCapsule,
    /// Wrist → the knuckles' centre, as thick as the palm: the capsule inscribed in the
    /// palm, so any overlap it shows is a real one.
    pub hand: Capsule,
}

impl PosedBody {
    /// The arm on `side`.
    pub fn arm(&self, side: Side) -> &PosedArm {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// How deep `capsule` reaches into the head (m): into its deepest solid.
    pub fn head_penetration(&self, capsule: &Capsule) -> f32 {
        self.head
            .iter()
            .flatten()
            .map(|solid| solid.penetration(capsule))
            .fold(0.0, f32::max)
    }
}

impl BodyProxies {
    /// The proxies of `avatar`: arm radii from the rig (the body's own capsules), the torso
    /// capsule of the IK environment, the head's own solids, the hand from the palm box.
    pub fn new(avatar: &Avatar) -> Result<BodyProxies, RigError> {
        let environment = arm_environment(avatar);
        let carried = |capsule: Capsule, low: &str, high: &str| -> Result<_, RigError> {
            Ok(CarriedCapsule {
                a: Anchor::at_rest(avatar, joint(avatar, low)?, capsule.a),
                b: Anchor::at_rest(avatar, joint(avatar, high)?, capsule.b),
                radius: capsule.radius,
            })
        };
        // The torso proxy runs from the abdomen's centre (carried by vl1) to the chest's
        // (vt6).
        let torso = environment
            .torso
            .map(|c| carried(c, "vl1", "vt6"))
            .transpose()?;
        let head = HEAD_PARTS.map(|name| {
            avatar.geometry.part(name).map(|part| CarriedSolid {
                joint: part.joint,
                shape: part.shape,
            })
        });
        Ok(BodyProxies {
            torso,
            head,
            left: arm_proxies(avatar, Side::Left)?,
            right: arm_proxies(avatar, Side::Right)?,
        })
    }

    /// The proxies where `pose` (the avatar's forward kinematics of a frame) puts them.
    pub fn pose(&self, pose: &WorldPose) -> PosedBody {
        let arm = |proxies: &ArmProxies| PosedArm {
            upper_arm: proxies.upper_arm.world(pose),
            forearm: {
                let c = proxies.forearm.world(pose);
                TaperedCapsule {
                    a: c.a,
                    b: c.b,
                    radius_a: c.radius,
                    radius_b: proxies.forearm_wrist_radius,
                }
            },
            hand: proxies.hand.world(pose),
        };
        PosedBody {
            torso: self.torso.map(|c| c.world(pose)),
            head: self.head.map(|solid| solid.map(|s| s.world(pose))),
            left: arm(&self.left),
            right: arm(&self.right),
        }
    }
}

/// A hand's proxy in its own rest frame: the capsule from the wrist's centre to the
/// knuckles' centre, as thick as the palm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandAxis {
    /// Wrist → the knuckles' centre at rest (m; world axes, which are the hand's rest frame).
    pub knuckles: Vec3,
    /// The capsule's radius: half the palm's thickness (m).
    pub radius: f32,
}

impl HandAxis {
    /// The hand on `side` of `avatar`.
    pub fn of(avatar: &Avatar, side: Side) -> Result<HandAxis, RigError> {
        let p = side.prefix();
        let centre =
            |name: String| joint(avatar, &name).map(|id| avatar.skeleton.get(id).rest_centre);
        let mut knuckles = Vec3::ZERO;
        for digit in 2..=5 {
            knuckles += centre(format!("{p}metacarpophalangeal_{digit}"))? / 4.0;
        }
        let radius = match palm_half_thickness(avatar, side) {
            Some(radius) => radius,
            None => arm_rig(avatar, side)?.forearm_radius,
        };
        Ok(HandAxis {
            knuckles: knuckles - centre(format!("{p}radiocarpal"))?,
            radius,
        })
    }

    /// The capsule of a hand whose wrist is at `wrist`, turned by `rotation` from rest.
    pub fn capsule(&self, wrist: Vec3, rotation: Quat) -> Capsule {
        Capsule::new(wrist, wrist + rotation * self.knuckles, self.radius)
    }
}

fn arm_proxies(avatar: &Avatar, side: Side) -> Result<ArmProxies, RigError> {
    let rig = arm_rig(avatar, side)?;
    let p = side.prefix();
    let shoulder = joint(avatar, &format!("{p}shoulder"))?;
    let elbow = joint(avatar, &format!("{p}elbow"))?;
    let wrist = joint(avatar, &format!("{p}radiocarpal"))?;
    let hand = HandAxis::of(avatar, side)?;
    let forearm_wrist_radius = forearm_wrist_radius(avatar, side).unwrap_or(rig.forearm_radius);
    let on = |id: JointId| Anchor {
        joint: id,
        offset: Vec3::ZERO,
    };
    Ok(ArmProxies {
        upper_arm: CarriedCapsule {
            a: on(shoulder),
            b: on(elbow),
            radius: rig.upper_arm_radius,
        },
        forearm: CarriedCapsule {
            a: on(elbow),
            b: on(wrist),
            radius: rig.forearm_radius,
        },
        forearm_wrist_radius,
        hand: CarriedCapsule {
            a: on(wrist),
            b: Anchor {
                joint: wrist,
                offset: hand.knuckles,
            },
            radius: hand.radius,
        },
    })
}

/// The avatar's forearm radius at the wrist (its forearm capsule's wrist end).
pub fn forearm_wrist_radius(avatar: &Avatar, side: Side) -> Option<f32> {
    let part = avatar.geometry.part(&format!("{}forearm", side.prefix()))?;
    match part.shape {
        crate::avatar::Shape::Capsule { radius_b, .. } => Some(radius_b),
        _ => None,
    }
}

/// Half the palm box's thickness (its smallest half extent).
fn palm_half_thickness(avatar: &Avatar, side: Side) -> Option<f32> {
    let part = avatar.geometry.part(&format!("{}palm", side.prefix()))?;
    match part.shape {
        crate::avatar::Shape::Box { half_extents, .. } => Some(half_extents.min_element()),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{Pose, default_avatar};
    use glam::Quat;

    #[test]
    fn at_rest_nothing_touches_and_the_proxies_follow_the_spine() {
        let avatar = default_avatar();
        let proxies = BodyProxies::new(&avatar).unwrap();
        let rest = Pose::rest(&avatar.skeleton);
        let body = proxies.pose(&avatar.skeleton.forward_kinematics(&rest));
        let torso = body.torso.unwrap();
        for side in Side::BOTH {
            let arm = body.arm(side);
            assert!(arm.upper_arm.surface_distance(&torso) > 0.01, "{side:?}");
            assert!(arm.forearm.surface_distance(&torso) > 0.01, "{side:?}");
            assert!(arm.hand.radius > 0.01 && arm.hand.radius < 0.02);
        }
        // Bending forward at the lower back carries the chest end forward and down.
        let mut bowed = rest.clone();
        bowed.set_rotation(
            avatar.skeleton.joint("vl5").unwrap(),
            Quat::from_rotation_x(0.4),
        );
        let bent = proxies.pose(&avatar.skeleton.forward_kinematics(&bowed));
        let chest_end = bent.torso.unwrap().b;
        assert!(chest_end.z > torso.b.z + 0.05, "{chest_end} vs {}", torso.b);
    }

    /// The point `out` metres beyond the rest surface of ellipsoid `name`, along the normal
    /// where the direction `toward` from its centre meets the surface.
    fn beside(avatar: &Avatar, name: &str, toward: Vec3, out: f32) -> Vec3 {
        let part = avatar.geometry.part(name).unwrap();
        let Shape::Ellipsoid { centre, radii } = avatar.geometry.rest_shape(part) else {
            panic!("{name} is an ellipsoid");
        };
        let on = centre + toward / (toward / radii).length();
        let normal = ((on - centre) / (radii * radii)).normalize();
        on + normal * out
    }

    #[test]
    fn the_head_is_measured_by_its_own_solids() {
        let avatar = default_avatar();
        let proxies = BodyProxies::new(&avatar).unwrap();
        let rest = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        let body = proxies.pose(&rest);
        let ik_head = arm_environment(&avatar).head.unwrap();
        // A palm-thick capsule lying across, centred at `centre`.
        let hand =
            |centre: Vec3| Capsule::new(centre - Vec3::X * 0.03, centre + Vec3::X * 0.03, 0.015);
        // 5 mm in front of the chin, below the nose: clear of the head, where the IK's
        // jaw–cranium capsule (16 mm proud of the jaw) would have it 10 mm deep.
        let chin = hand(beside(&avatar, "jaw", Vec3::new(0.0, -1.0, 1.0), 0.020));
        assert_eq!(body.head_penetration(&chin), 0.0);
        assert!(
            chin.penetration(&ik_head) > 0.008,
            "{}",
            chin.penetration(&ik_head)
        );
        // 10 mm into the forehead: as deep in the head, where the capsule (21 mm inside
        // the forehead) had it clear.
        let forehead = hand(beside(&avatar, "cranium", Vec3::new(0.0, 0.3, 1.0), 0.005));
        let depth = body.head_penetration(&forehead);
        assert!((depth - 0.010).abs() < 1e-3, "{depth}");
        assert_eq!(forehead.penetration(&ik_head), 0.0);
        // The neck is part of it: a hand at the throat's skin centre is in.
        let neck = avatar.geometry.part("neck").unwrap();
        let Shape::Capsule { a, b, .. } = avatar.geometry.rest_shape(neck) else {
            panic!("the neck is a capsule");
        };
        assert!(body.head_penetration(&hand(a.lerp(b, 0.5))) > 0.05);
        // Turning the head carries its solids: a hand turned with it about the skull base
        // is as deep as before.
        let skullbase = avatar.skeleton.joint("skullbase").unwrap();
        let turn = Quat::from_rotation_y(std::f32::consts::FRAC_PI_2);
        let mut turned = Pose::rest(&avatar.skeleton);
        turned.set_rotation(skullbase, turn);
        let body = proxies.pose(&avatar.skeleton.forward_kinematics(&turned));
        let pivot = rest.positions[skullbase.0];
        let about = |p: Vec3| pivot + turn * (p - pivot);
        let turned_hand = Capsule::new(about(forehead.a), about(forehead.b), forehead.radius);
        let depth = body.head_penetration(&turned_hand);
        assert!((depth - 0.010).abs() < 1e-3, "{depth}");
    }
}
