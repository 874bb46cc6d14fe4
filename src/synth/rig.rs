//! The avatar, seen by the kernels: an [`ArmRig`], the [`ArmEnvironment`] to keep clear of and
//! the [`HandGeometry`], all filled from one avatar's skeleton and procedural body.

use glam::Vec3;
use thiserror::Error;

use super::arm::{ArmEnvironment, ArmLengths, ArmRig, BodyAxes, HandRestAxes, RestArm};
use super::handshape::{FingerGeometry, HandGeometry, HandGeometryError, ThumbGeometry};
use super::side::{MirrorFromRight, Side};
use crate::avatar::{Avatar, JointId, Shape};
use crate::metrics::Capsule;

/// Clearance kept between the arm and torso/head surfaces (m): 10 mm, the smallest gap that
/// reads as "not touching" at signing distance (my estimate; §5 penetration checks flag > 5 mm).
pub const ARM_CLEARANCE: f32 = 0.01;

/// Upper-arm radius per upper-arm length when the body has no upper-arm capsule: 45 mm on
/// the 0.303 m default arm (§5 item 9).
const UPPER_ARM_RADIUS_PER_LENGTH: f32 = 0.045 / 0.303;
/// Forearm radius per forearm length when the body has no forearm capsule: 38 mm on the
/// 0.270 m default forearm (§5 item 9).
const FOREARM_RADIUS_PER_LENGTH: f32 = 0.038 / 0.270;

/// Why an avatar cannot drive the kernels.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum RigError {
    /// The skeleton lacks a joint the arm or hand needs.
    #[error("avatar \"{avatar}\" has no joint \"{joint}\"")]
    MissingJoint {
        /// Avatar name.
        avatar: String,
        /// H-Anim joint name.
        joint: String,
    },
    /// The skeleton lacks a fingertip end site.
    #[error("avatar \"{avatar}\" has no end site \"{site}\"")]
    MissingEndSite {
        /// Avatar name.
        avatar: String,
        /// H-Anim site name.
        site: String,
    },
    /// The hand's joint centres do not make a usable hand.
    #[error("avatar \"{avatar}\": {source}")]
    Hand {
        /// Avatar name.
        avatar: String,
        /// What is wrong with the hand.
        source: HandGeometryError,
    },
}

/// Joint id of `name` on `avatar`, or a located error.
pub fn joint(avatar: &Avatar, name: &str) -> Result<JointId, RigError> {
    avatar
        .skeleton
        .joint(name)
        .ok_or_else(|| RigError::MissingJoint {
            avatar: avatar.name.clone(),
            joint: name.to_string(),
        })
}

fn centre(avatar: &Avatar, name: &str) -> Result<Vec3, RigError> {
    Ok(avatar.skeleton.get(joint(avatar, name)?).rest_centre)
}

fn end_site(avatar: &Avatar, name: &str) -> Result<Vec3, RigError> {
    avatar
        .skeleton
        .end_sites()
        .iter()
        .find(|s| s.name == name)
        .map(|s| avatar.skeleton.end_site_rest_position(s))
        .ok_or_else(|| RigError::MissingEndSite {
            avatar: avatar.name.clone(),
            site: name.to_string(),
        })
}

fn capsule_radius(avatar: &Avatar, part: &str) -> Option<f32> {
    match avatar.geometry.part(part)?.shape {
        Shape::Capsule { radius_a, .. } => Some(radius_a),
        _ => None,
    }
}

/// The arm on `side` of `avatar`.
pub fn arm_rig(avatar: &Avatar, side: Side) -> Result<ArmRig, RigError> {
    let p = side.prefix();
    let shoulder = centre(avatar, &format!("{p}shoulder"))?;
    let elbow = centre(avatar, &format!("{p}elbow"))?;
    let wrist = centre(avatar, &format!("{p}radiocarpal"))?;
    // The avatar's own limits (axes oriented from its rest geometry): the synthesis
    // measures elbow flexion, forearm twist and wrist swing about the same axes, so that
    // what it keeps within range is within the avatar's range.
    let limits = |name: &str| -> Result<_, RigError> {
        Ok(avatar.skeleton.get(joint(avatar, name)?).limits)
    };
    let elbow_limits = limits(&format!("{p}elbow"))?;
    let wrist_limits = limits(&format!("{p}radiocarpal"))?;
    let body = BodyAxes::REST;
    let sc_left = centre(avatar, "l_sternoclavicular")?;
    let sc_right = centre(avatar, "r_sternoclavicular")?;
    let m = &avatar.measurements;
    Ok(ArmRig {
        side,
        sternoclavicular: centre(avatar, &format!("{p}sternoclavicular"))?,
        shoulder,
        lengths: ArmLengths {
            upper_arm: shoulder.distance(elbow),
            forearm: elbow.distance(wrist),
        },
        rest: RestArm::with_hinge(shoulder, elbow, wrist, elbow_limits.flexion_axis),
        hand_rest: HandRestAxes::new(side, elbow, wrist, elbow_limits, wrist_limits),
        body,
        midline: (sc_left + sc_right) * 0.5,
        upper_arm_radius: capsule_radius(avatar, &format!("{p}upperarm"))
            .unwrap_or(m.upper_arm * UPPER_ARM_RADIUS_PER_LENGTH),
        forearm_radius: capsule_radius(avatar, &format!("{p}forearm"))
            .unwrap_or(m.forearm * FOREARM_RADIUS_PER_LENGTH),
    })
}

/// Torso and head proxies for the swivel search: a vertical capsule through the abdomen and
/// chest ellipsoid centres with the chest's half-depth as radius (so the front, where
/// cross-body reaches pass, is exact; at the sides it is a little narrower than the chest),
/// and a capsule through the jaw and cranium centres with the cranium's half-width.
pub fn arm_environment(avatar: &Avatar) -> ArmEnvironment {
    let ellipsoid = |name: &str| {
        let part = avatar.geometry.part(name)?;
        match avatar.geometry.rest_shape(part) {
            Shape::Ellipsoid { centre, radii } => Some((centre, radii)),
            _ => None,
        }
    };
    let torso = match (ellipsoid("abdomen"), ellipsoid("chest")) {
        (Some((low, _)), Some((high, radii))) => Some(Capsule::new(low, high, radii.z)),
        _ => None,
    };
    let head = match (ellipsoid("jaw"), ellipsoid("cranium")) {
        (Some((low, _)), Some((high, radii))) => Some(Capsule::new(low, high, radii.x)),
        _ => None,
    };
    ArmEnvironment {
        torso,
        head,
        clearance: ARM_CLEARANCE,
    }
}

/// The hand on `side` of `avatar`, in the right-hand frame the handshape tables use.
pub fn hand_geometry(avatar: &Avatar, side: Side) -> Result<HandGeometry, RigError> {
    let p = side.prefix();
    let wrist = centre(avatar, &format!("{p}radiocarpal"))?;
    // Relative to the wrist, mirrored into the right hand's frame (mirroring is its own inverse).
    let local = |v: Vec3| side.mirror_right(v - wrist);
    let at = |name: String| centre(avatar, &name).map(local);
    let tip =
        |digit: u8| end_site(avatar, &format!("{p}carpal_distal_phalanx_{digit}_tip")).map(local);
    let thumb = ThumbGeometry {
        cmc: at(format!("{p}carpometacarpal_1"))?,
        mcp: at(format!("{p}metacarpophalangeal_1"))?,
        ip: at(format!("{p}carpal_interphalangeal_1"))?,
        tip: tip(1)?,
    };
    let mut fingers = Vec::with_capacity(4);
    for d in 2..=5u8 {
        fingers.push(FingerGeometry {
            cmc: at(format!("{p}carpometacarpal_{d}"))?,
            mcp: at(format!("{p}metacarpophalangeal_{d}"))?,
            pip: at(format!("{p}carpal_proximal_interphalangeal_{d}"))?,
            dip: at(format!("{p}carpal_distal_interphalangeal_{d}"))?,
            tip: tip(d)?,
        });
    }
    let geometry = HandGeometry {
        thumb,
        fingers: [fingers[0], fingers[1], fingers[2], fingers[3]],
    };
    geometry.validate().map_err(|source| RigError::Hand {
        avatar: avatar.name.clone(),
        source,
    })?;
    Ok(geometry)
}
