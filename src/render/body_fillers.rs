//! Drawn-only body parts that join the avatar's primitives where a real body is continuous:
//! torso blocks that fill the waists between the chest, abdomen and pelvis ellipsoids (which
//! alone read as a snowman), and a shoulder bar from each sternoclavicular joint to the
//! shoulder (without it the upper arms hang beside the chest, detached).
//!
//! They are not part of the avatar's geometry on purpose: sites, contact distances and the
//! collision proxies stay on the measured primitives, and the fillers are sized to lie inside
//! or just at those primitives' surfaces, so a hand touching a chest site still meets skin
//! (clothing) where the synthesis put it.

use crate::avatar::{Avatar, BodyPart, Shape, Side};
use glam::Vec3;

/// The shoulder bar's radius as a fraction of the upper arm's: a little thicker, as the
/// deltoid and the trapezius' edge are, so the arm emerges from the shoulder.
const SHOULDER_RADIUS_PER_UPPER_ARM: f32 = 1.15;
/// The chest block reaches this fraction of the chest ellipsoid's vertical semi-axis above
/// its centre: high enough to square the chest, low enough to leave the rounded top where
/// the neck and shoulders join.
const CHEST_BLOCK_TOP_PER_RADIUS: f32 = 0.5;
/// How far the torso blocks stay inside the ellipsoids' sides (m), and behind the front- or
/// backmost trunk site within their width: a box's corners stand out of an ellipse at the
/// diagonals, where the chest sites lie, so the box's depth is set by the sites it must leave
/// uncovered (a hand touching them must meet the measured body, not a filler).
const TORSO_BLOCK_INSET: f32 = 0.012;
/// Site-name prefixes of the trunk sites the torso blocks must leave uncovered.
const TRUNK_SITE_PREFIXES: [&str; 3] = ["chest", "stomach", "belowstomach"];

/// The filler parts of this avatar, in the same rest-frame convention as the avatar's own
/// parts (each shape relative to its joint's rest centre); none when the avatar lacks a part
/// they are sized from.
pub fn filler_parts(avatar: &Avatar) -> Vec<BodyPart> {
    let mut parts = Vec::new();
    if let Some(blocks) = torso_blocks(avatar) {
        parts.extend(blocks);
    }
    for side in Side::BOTH {
        if let Some(shoulder) = shoulder_bar(avatar, side) {
            parts.push(shoulder);
        }
    }
    parts
}

/// Two boxes that give the trunk a continuous outline: a chest block from the abdomen's
/// centre to halfway up the chest ellipsoid above its centre, as wide and deep as the chest
/// (carried by the thoracic joint like the chest), and a waist block from the pelvis
/// ellipsoid's centre to the abdomen's, as wide and deep as the abdomen (carried by the
/// lumbar joint) — each less the inset.
fn torso_blocks(avatar: &Avatar) -> Option<[BodyPart; 2]> {
    let chest = ellipsoid_rest(avatar, "chest")?;
    let abdomen = ellipsoid_rest(avatar, "abdomen")?;
    let pelvis = ellipsoid_rest(avatar, "pelvis")?;
    let chest_top = chest.0.y + chest.1.y * CHEST_BLOCK_TOP_PER_RADIUS;
    Some([
        block(
            avatar,
            "chest_block",
            "chest",
            chest,
            abdomen.0.y,
            chest_top,
        )?,
        block(
            avatar,
            "waist_block",
            "abdomen",
            abdomen,
            pelvis.0.y,
            abdomen.0.y,
        )?,
    ])
}

/// A box spanning `bottom..top` with the width and depth of `ellipsoid` less the inset,
/// centred under it and carried by the joint of the part named `carrier`.
fn block(
    avatar: &Avatar,
    name: &str,
    carrier: &str,
    (centre, radii): (Vec3, Vec3),
    bottom: f32,
    top: f32,
) -> Option<BodyPart> {
    let joint = avatar.geometry.part(carrier)?.joint;
    let origin = avatar.skeleton.get(joint).rest_centre;
    let centre = Vec3::new(centre.x, (bottom + top) / 2.0, centre.z);
    let half_width = radii.x - TORSO_BLOCK_INSET;
    let half_depth = (radii.z - TORSO_BLOCK_INSET).min(depth_clear_of_trunk_sites(
        avatar,
        centre,
        half_width,
        bottom..=top,
    ));
    (half_width > 0.0 && half_depth > 0.0).then(|| BodyPart {
        name: name.to_string(),
        joint,
        shape: Shape::Box {
            centre: centre - origin,
            half_extents: Vec3::new(half_width, (top - bottom) / 2.0, half_depth),
        },
    })
}

/// The largest half-depth a box centred at `centre`, `half_width` wide and spanning
/// `heights`, may have and still leave every trunk site inside its footprint at least the
/// inset outside its front and back faces.
fn depth_clear_of_trunk_sites(
    avatar: &Avatar,
    centre: Vec3,
    half_width: f32,
    heights: std::ops::RangeInclusive<f32>,
) -> f32 {
    avatar
        .sites
        .iter()
        .filter(|site| {
            TRUNK_SITE_PREFIXES
                .iter()
                .any(|prefix| site.name.starts_with(prefix))
        })
        .map(|site| site.rest_position(&avatar.skeleton))
        .filter(|p| (p.x - centre.x).abs() < half_width && heights.contains(&p.y))
        .map(|p| (p.z - centre.z).abs() - TORSO_BLOCK_INSET)
        .fold(f32::INFINITY, f32::min)
}

/// A capsule from the sternoclavicular joint to the shoulder joint, carried by the clavicle
/// so it follows a shrug or a reach.
fn shoulder_bar(avatar: &Avatar, side: Side) -> Option<BodyPart> {
    let skeleton = &avatar.skeleton;
    let p = side.prefix();
    let clavicle = skeleton.joint(&format!("{p}sternoclavicular"))?;
    let shoulder = skeleton.joint(&format!("{p}shoulder"))?;
    let upper_arm_radius = match avatar.geometry.part(&format!("{p}upperarm"))?.shape {
        Shape::Capsule { radius_a, .. } => radius_a,
        _ => return None,
    };
    let origin = skeleton.get(clavicle).rest_centre;
    let radius = upper_arm_radius * SHOULDER_RADIUS_PER_UPPER_ARM;
    Some(BodyPart {
        name: format!("{p}shoulder_bar"),
        joint: clavicle,
        shape: Shape::Capsule {
            a: Vec3::ZERO,
            b: skeleton.get(shoulder).rest_centre - origin,
            radius_a: radius,
            radius_b: radius,
        },
    })
}

/// Rest-world centre and semi-axes of the named ellipsoid part.
fn ellipsoid_rest(avatar: &Avatar, name: &str) -> Option<(Vec3, Vec3)> {
    let part = avatar.geometry.part(name)?;
    match avatar.geometry.rest_shape(part) {
        Shape::Ellipsoid { centre, radii } => Some((centre, radii)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{AvatarLibrary, BUILT_IN};

    fn built_in_avatars() -> Vec<Avatar> {
        let library = AvatarLibrary::standard();
        BUILT_IN
            .iter()
            .map(|(name, _)| library.load(Some(name)).expect("built-in loads").1.avatar)
            .collect()
    }

    #[test]
    fn every_built_in_avatar_gets_torso_blocks_and_two_shoulders() {
        for avatar in built_in_avatars() {
            let names: Vec<String> = filler_parts(&avatar).into_iter().map(|p| p.name).collect();
            assert_eq!(
                names,
                [
                    "chest_block",
                    "waist_block",
                    "l_shoulder_bar",
                    "r_shoulder_bar"
                ]
            );
        }
    }

    #[test]
    fn the_fillers_do_not_cover_the_trunk_sites() {
        // Every chest, stomach and belly site stays on or outside the fillers, so a hand
        // touching it is seen touching, not sunk into clothing.
        for avatar in built_in_avatars() {
            let fillers = filler_parts(&avatar);
            for site in avatar.sites.iter() {
                let trunk = TRUNK_SITE_PREFIXES
                    .iter()
                    .any(|prefix| site.name.starts_with(prefix));
                if !trunk {
                    continue;
                }
                let position = site.rest_position(&avatar.skeleton);
                for part in &fillers {
                    let depth = -avatar.geometry.rest_shape(part).signed_distance(position);
                    assert!(
                        depth < 0.003,
                        "{}: site {} is {depth} m inside {}",
                        avatar.name,
                        site.name,
                        part.name
                    );
                }
            }
        }
    }
}
