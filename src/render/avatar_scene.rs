//! The avatar as a scene: its procedural body posed by forward kinematics, and its
//! significant sites and neutral-space grid as overlays. The one place in `render` that
//! knows the avatar types.

use crate::avatar::{Avatar, BodyPart, Pose, Shape as BodyShape, Side, WorldPose};
use crate::render::body_fillers::filler_parts;
use crate::render::camera::{CameraPreset, Framing};
use crate::render::colour::Colour;
use crate::render::scene::{OverlayLayer, Scene, Shape};
use glam::Vec3;

/// Skin colour of the hands, head and forearms: a mid skin tone (sRGB #d6a88c) that keeps
/// finger creases and shading readable under the default lights.
pub const SKIN: Colour = Colour::from_srgb8(0xd6, 0xa8, 0x8c);
/// Alternate skin shade for every other phalanx, slightly darker (#c39479), so adjacent
/// finger segments read as distinct even when a finger is straight.
pub const SKIN_ALTERNATE: Colour = Colour::from_srgb8(0xc3, 0x94, 0x79);
/// Clothing of the trunk and upper arms: a plain dark top (#2f3b52), as signers wear so that
/// the hands stand out against the body.
pub const CLOTHING: Colour = Colour::from_srgb8(0x2f, 0x3b, 0x52);
/// Site markers: bright yellow, visible on skin, clothing and background.
pub const SITE_COLOUR: Colour = Colour::from_srgb8(0xff, 0xd4, 0x1f);
/// Neutral-space grid markers: light cyan, apart from the sites' yellow.
pub const NEUTRAL_SPACE_COLOUR: Colour = Colour::from_srgb8(0x7f, 0xd8, 0xf0);
/// Site marker diameter in pixels: small, because an avatar has several hundred sites.
pub const SITE_DIAMETER_PX: f32 = 5.0;
/// Neutral-space grid marker diameter in pixels.
pub const NEUTRAL_SPACE_DIAMETER_PX: f32 = 6.0;
/// Eye colour: a dark iris/pupil tone (#2a2420); the eyes show which way the head faces.
pub const EYE_COLOUR: Colour = Colour::from_srgb8(0x2a, 0x24, 0x20);
/// Radius of the visible part of an eye, metres: the iris is about 12 mm across.
pub const EYE_RADIUS: f32 = 0.006;
/// The sites the eyes are drawn at (HamNoSys "eyes", the left and right one).
const EYE_SITES: [&str; 2] = ["eyes_left_at", "eyes_right_at"];
/// The palm's inner surface: lighter (#ecc0a4, the skin tone's warmth kept) than the back of
/// the hand, as real palms are, so which way the palm faces — half of a HamNoSys hand
/// orientation — reads at a glance from any camera.
pub const PALM_SKIN: Colour = Colour::from_srgb8(0xec, 0xc0, 0xa4);
/// Half thickness of the palm-surface plate (m): 1.5 mm, thin enough to read as skin, thick
/// enough not to fight the palm box in the depth buffer.
const PALM_SURFACE_HALF_THICKNESS: f32 = 0.0015;

/// Rounding of the palm box's edges, as a fraction of its smallest half extent (half the
/// palm's thickness): a palm has soft edges, not the box's sharp ones.
pub const PALM_ROUNDING: f32 = 0.6;

/// The colour a body part is drawn in, from its name.
fn part_colour(part: &BodyPart) -> Colour {
    let name = part.name.as_str();
    let unsided = name
        .strip_prefix("l_")
        .or_else(|| name.strip_prefix("r_"))
        .unwrap_or(name);
    match unsided {
        "chest" | "abdomen" | "pelvis" | "upperarm" | "chest_block" | "waist_block"
        | "shoulder_bar" => CLOTHING,
        _ if unsided.ends_with("_middle") => SKIN_ALTERNATE,
        _ if unsided.starts_with("digit1_proximal") => SKIN_ALTERNATE,
        _ => SKIN,
    }
}

/// One body part placed by the pose.
fn posed_shape(part: &BodyPart, world: &WorldPose) -> Shape {
    let colour = part_colour(part);
    let orientation = world.orientations[part.joint.0];
    match part.shape {
        BodyShape::Capsule {
            a,
            b,
            radius_a,
            radius_b,
        } => Shape::tapered_capsule(
            world.point(part.joint, a),
            world.point(part.joint, b),
            radius_a,
            radius_b,
            colour,
        ),
        BodyShape::Ellipsoid { centre, radii } => {
            Shape::ellipsoid(world.point(part.joint, centre), radii, orientation, colour)
        }
        BodyShape::Box {
            centre,
            half_extents,
        } => Shape::rounded_box(
            world.point(part.joint, centre),
            half_extents,
            orientation,
            half_extents.min_element() * PALM_ROUNDING,
            colour,
        ),
    }
}

/// The lighter plate on the inner face of a palm box (the face towards the body's midline
/// in the rest pose, where the palms face the thighs); `None` for any other part.
fn palm_surface(part: &BodyPart, world: &WorldPose) -> Option<Shape> {
    let side = if part.name == "l_palm" {
        Side::Left
    } else if part.name == "r_palm" {
        Side::Right
    } else {
        return None;
    };
    let BodyShape::Box {
        centre,
        half_extents,
    } = part.shape
    else {
        return None;
    };
    let inward = -side.lateral();
    let local_centre = centre + inward * (half_extents.x - PALM_SURFACE_HALF_THICKNESS * 0.5);
    // The plate covers the palm's flat face, up to where its rounded edges begin.
    let rounding = half_extents.min_element() * PALM_ROUNDING;
    let plate = Vec3::new(
        PALM_SURFACE_HALF_THICKNESS,
        (half_extents.y - rounding).max(PALM_SURFACE_HALF_THICKNESS),
        (half_extents.z - rounding).max(PALM_SURFACE_HALF_THICKNESS),
    );
    Some(Shape::rounded_box(
        world.point(part.joint, local_centre),
        plate,
        world.orientations[part.joint.0],
        PALM_SURFACE_HALF_THICKNESS,
        PALM_SKIN,
    ))
}

/// The posed body as shapes: one per body part, the drawn-only fillers that join them
/// (`body_fillers`), and the palm surfaces.
pub fn body_shapes(avatar: &Avatar, world: &WorldPose) -> Vec<Shape> {
    let parts = avatar.geometry.parts();
    let fillers = filler_parts(avatar);
    parts
        .iter()
        .chain(&fillers)
        .map(|part| posed_shape(part, world))
        .chain(parts.iter().filter_map(|part| palm_surface(part, world)))
        .collect()
}

/// Every significant site of the avatar as a depth-tested dot.
pub fn site_layer(avatar: &Avatar, world: &WorldPose) -> OverlayLayer {
    let mut layer = OverlayLayer::new(true);
    for site in avatar.sites.iter() {
        let (position, _) = site.world(world);
        layer.point(position, SITE_COLOUR, SITE_DIAMETER_PX);
    }
    layer
}

/// The neutral-space grid (every height × left-right × distance point) as dots on top.
pub fn neutral_space_layer(avatar: &Avatar) -> OverlayLayer {
    let mut layer = OverlayLayer::new(false);
    for point in avatar.neutral_space.points() {
        layer.point(
            point.position,
            NEUTRAL_SPACE_COLOUR,
            NEUTRAL_SPACE_DIAMETER_PX,
        );
    }
    layer
}

/// The eyes, as small dark spheres half sunk into the face at the eye sites; none for an
/// avatar file without those sites.
pub fn eye_shapes(avatar: &Avatar, world: &WorldPose) -> Vec<Shape> {
    EYE_SITES
        .iter()
        .filter_map(|name| avatar.site(name))
        .map(|site| {
            let (position, normal) = site.world(world);
            Shape::sphere(
                position - normal * (0.5 * EYE_RADIUS),
                EYE_RADIUS,
                EYE_COLOUR,
            )
        })
        .collect()
}

/// What the camera presets frame for this pose: the posed body, with the eyes where the
/// avatar's eye sites are (midway between them).
pub fn framing(avatar: &Avatar, world: &WorldPose, scene: &Scene) -> Option<Framing> {
    let (min, max) = scene.shape_bounds()?;
    let mut framing = Framing::from_bounds(min, max);
    let eyes: Vec<Vec3> = EYE_SITES
        .iter()
        .filter_map(|name| avatar.site(name))
        .map(|site| site.world(world).0)
        .collect();
    if eyes.len() == EYE_SITES.len() {
        framing.signer_eyes = (eyes[0] + eyes[1]) * 0.5;
    }
    Some(framing)
}

/// The posed body and its eyes, with no overlays: what `signloom render` draws and what the
/// preview draws its overlays over.
pub fn body_scene(avatar: &Avatar, world: &WorldPose) -> Scene {
    Scene {
        shapes: body_shapes(avatar, world)
            .into_iter()
            .chain(eye_shapes(avatar, world))
            .collect(),
        overlays: Vec::new(),
    }
}

/// The joint that carries the head's parts (cranium, jaw, nose, ears) and the eyes.
const HEAD_JOINT: &str = "skullbase";
/// The neck's part, left out with the head in the signer's view (it is right under the eye).
const NECK_PART: &str = "neck";

/// The body as seen from `preset`: in the signer's own view the head and neck are left out
/// — the signer does not see them, and the eye of that view is inside the head — otherwise
/// [`body_scene`].
pub fn body_scene_for(avatar: &Avatar, world: &WorldPose, preset: CameraPreset) -> Scene {
    if preset != CameraPreset::SignerView {
        return body_scene(avatar, world);
    }
    let head = avatar.skeleton.joint(HEAD_JOINT);
    Scene {
        shapes: avatar
            .geometry
            .parts()
            .iter()
            .filter(|part| Some(part.joint) != head && part.name != NECK_PART)
            .map(|part| posed_shape(part, world))
            .chain(
                avatar
                    .geometry
                    .parts()
                    .iter()
                    .filter_map(|part| palm_surface(part, world)),
            )
            .collect(),
        overlays: Vec::new(),
    }
}

/// The avatar in `pose` with its sites: the body lit and depth-tested, the sites as
/// depth-tested dots.
pub fn scene_from_pose(avatar: &Avatar, pose: &Pose) -> Scene {
    let world = avatar.skeleton.forward_kinematics(pose);
    let mut scene = body_scene(avatar, &world);
    scene.overlays.push(site_layer(avatar, &world));
    scene
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;

    #[test]
    fn every_body_part_becomes_one_valid_shape() {
        let avatar = default_avatar();
        let scene = scene_from_pose(&avatar, &Pose::rest(&avatar.skeleton));
        assert_eq!(
            scene.shapes.len(),
            avatar.geometry.parts().len() + filler_parts(&avatar).len() + 2 + EYE_SITES.len(),
            "every part, every filler, two palm surfaces, two eyes"
        );
        assert_eq!(scene.overlays[0].points.len(), avatar.sites.len());
        scene.validate().expect("the default avatar is drawable");
    }

    #[test]
    fn each_palm_surface_lies_on_the_inner_face_of_its_palm() {
        let avatar = default_avatar();
        let world = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        let shapes = body_shapes(&avatar, &world);
        let plates: Vec<&Shape> = shapes.iter().filter(|s| s.colour == PALM_SKIN).collect();
        assert_eq!(plates.len(), 2);
        for (side, name) in [(Side::Left, "l_palm"), (Side::Right, "r_palm")] {
            let index = avatar
                .geometry
                .parts()
                .iter()
                .position(|p| p.name == name)
                .unwrap();
            let (palm_min, palm_max) = shapes[index].bounds();
            let palm_centre = (palm_min + palm_max) * 0.5;
            let plate = plates
                .iter()
                .find(|p| {
                    let (min, max) = p.bounds();
                    ((min + max) * 0.5 - palm_centre).length() < 0.03
                })
                .expect("a plate on this palm");
            let (min, max) = plate.bounds();
            let towards_midline = ((min + max) * 0.5 - palm_centre).dot(-side.lateral());
            assert!(towards_midline > 0.01, "{name}: {towards_midline}");
        }
    }

    #[test]
    fn the_signers_view_leaves_the_head_out() {
        let avatar = default_avatar();
        let world = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        let front = body_scene_for(&avatar, &world, CameraPreset::Front);
        let own = body_scene_for(&avatar, &world, CameraPreset::SignerView);
        let head_parts = avatar
            .geometry
            .parts()
            .iter()
            .filter(|p| p.name == "cranium" || p.name == "jaw" || p.name == "nose")
            .count();
        assert_eq!(head_parts, 3);
        assert!(own.shapes.len() + head_parts + EYE_SITES.len() <= front.shapes.len());
        let top_of = |scene: &Scene| scene.shape_bounds().unwrap().1.y;
        assert!(
            top_of(&own) < top_of(&front) - 0.1,
            "no head above the shoulders"
        );
    }

    #[test]
    fn rest_pose_shapes_match_the_rest_geometry() {
        let avatar = default_avatar();
        let world = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        for (part, shape) in avatar
            .geometry
            .parts()
            .iter()
            .zip(body_shapes(&avatar, &world))
        {
            let rest = avatar.geometry.rest_shape(part);
            // A point on the rest shape's surface is on the posed shape's surface too.
            let (min, max) = shape.bounds();
            let centre = match rest {
                BodyShape::Capsule { a, b, .. } => (a + b) * 0.5,
                BodyShape::Ellipsoid { centre, .. } | BodyShape::Box { centre, .. } => centre,
            };
            assert!(
                centre.cmpge(min).all() && centre.cmple(max).all(),
                "{}",
                part.name
            );
        }
    }

    #[test]
    fn adjacent_phalanges_differ_in_shade_and_clothing_differs_from_skin() {
        let avatar = default_avatar();
        let colour_of = |name: &str| {
            let part = avatar
                .geometry
                .part(name)
                .unwrap_or_else(|| panic!("{name} exists"));
            part_colour(part)
        };
        assert_ne!(colour_of("r_digit2_proximal"), colour_of("r_digit2_middle"));
        assert_ne!(colour_of("r_digit2_middle"), colour_of("r_digit2_distal"));
        assert_ne!(colour_of("l_digit1_proximal"), colour_of("l_digit1_distal"));
        assert_eq!(colour_of("chest"), CLOTHING);
        assert_eq!(colour_of("l_forearm"), SKIN);
    }

    #[test]
    fn a_bent_elbow_moves_the_forearm_and_its_sites() {
        let avatar = default_avatar();
        let rest = Pose::rest(&avatar.skeleton);
        let mut bent = rest.clone();
        let elbow = avatar.skeleton.joint("r_elbow").expect("H-Anim joint");
        bent.set_rotation(elbow, glam::Quat::from_rotation_x(-1.2));
        let forearm = |pose: &Pose| {
            let scene = scene_from_pose(&avatar, pose);
            let index = avatar
                .geometry
                .parts()
                .iter()
                .position(|p| p.name == "r_forearm")
                .unwrap();
            (scene.shapes[index], scene.overlays[0].points.clone())
        };
        let (rest_forearm, rest_sites) = forearm(&rest);
        let (bent_forearm, bent_sites) = forearm(&bent);
        assert_ne!(rest_forearm, bent_forearm);
        let moved = rest_sites
            .iter()
            .zip(&bent_sites)
            .filter(|(a, b)| a.position != b.position)
            .count();
        assert!(moved > 10, "{moved} sites moved with the forearm and hand");
    }
}
