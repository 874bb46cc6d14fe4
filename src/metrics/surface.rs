//! Signed distance from a point to the posed body's skin: the §5 item 5 contact measure, on
//! the avatar's own procedural primitives (the shapes the renderer draws and the sites lie on).

use glam::Vec3;

use crate::avatar::{Avatar, BodyPart, Side, WorldPose};

/// The nearest skin to `point` in pose `world`, leaving out the arm and hand on `own_side`
/// (the hand cannot touch itself, and its own skin is always at distance zero from a hand
/// point). Returns the signed distance (negative inside) and the part it belongs to, or
/// `None` when the body has no other parts.
pub fn nearest_skin<'a>(
    avatar: &'a Avatar,
    world: &WorldPose,
    point: Vec3,
    own_side: Side,
) -> Option<(f32, &'a BodyPart)> {
    let own_prefix = own_side.prefix();
    avatar
        .geometry
        .parts()
        .iter()
        .filter(|part| !avatar.skeleton.get(part.joint).name.starts_with(own_prefix))
        .map(|part| {
            // Parts are given in their joint's rest-aligned frame, centred on the joint.
            let local = world.orientations[part.joint.0].inverse()
                * (point - world.positions[part.joint.0]);
            (part.shape.signed_distance(local), part)
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{Pose, default_avatar};

    #[test]
    fn a_site_is_on_the_skin_and_a_point_in_front_of_it_is_that_far_out() {
        let avatar = default_avatar();
        let world = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        let nose = avatar.site("nose").unwrap();
        let (position, normal) = nose.world(&world);
        let (on, part) = nearest_skin(&avatar, &world, position, Side::Right).unwrap();
        assert!(on.abs() < 1e-3, "nose site {on} m from the skin");
        assert_eq!(part.name, "nose");
        let (out, _) =
            nearest_skin(&avatar, &world, position + normal * 0.02, Side::Right).unwrap();
        assert!((out - 0.02).abs() < 2e-3, "{out}");
        // The right hand's own skin does not count for the right hand.
        let tip = avatar
            .skeleton
            .end_sites()
            .iter()
            .position(|s| s.name == "r_carpal_distal_phalanx_2_tip")
            .unwrap();
        let (d, part) = nearest_skin(&avatar, &world, world.end_sites[tip], Side::Right).unwrap();
        assert!(
            d > 0.05 && !part.name.starts_with("r_"),
            "{d} {}",
            part.name
        );
    }
}
