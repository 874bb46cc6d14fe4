//! The default avatar's rest pose rendered headless: the body is there, lit and readable,
//! and its significant sites land on the body parts they name.
//!
//! Set `SIGNLOOM_RENDER_OUTPUT=DIR` to also write the images as PNG files for a look.

mod render_support;

use glam::Vec3;
use render_support::{pixel_of, renderer};
use signloom::avatar::{Pose, default_avatar};
use signloom::render::avatar_scene::{SITE_COLOUR, framing, neutral_space_layer};
use signloom::render::{CameraPreset, FloorGrid, OrbitCamera, RenderStyle, scene_from_pose};

const WIDTH: u32 = 600;
const HEIGHT: u32 = 800;

fn save_if_asked(image: &image::RgbaImage, name: &str) {
    if let Some(dir) = std::env::var_os("SIGNLOOM_RENDER_OUTPUT") {
        let path = std::path::Path::new(&dir).join(name);
        image
            .save(&path)
            .unwrap_or_else(|e| panic!("writing {}: {e}", path.display()));
    }
}

fn is_site_marker(pixel: &image::Rgba<u8>) -> bool {
    let [r, g, b] = SITE_COLOUR.to_srgb8();
    let [pr, pg, pb, _] = pixel.0;
    (pr as i32 - r as i32).abs() < 30
        && (pg as i32 - g as i32).abs() < 30
        && (pb as i32 - b as i32).abs() < 40
}

#[test]
fn rest_pose_with_sites_from_the_front() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let avatar = default_avatar();
    let pose = Pose::rest(&avatar.skeleton);
    let world = avatar.skeleton.forward_kinematics(&pose);
    let scene = scene_from_pose(&avatar, &pose);
    let framing = framing(&avatar, &world, &scene).expect("the avatar has a body");
    let camera = OrbitCamera::preset(CameraPreset::Front, &framing, WIDTH as f32 / HEIGHT as f32);
    let style = RenderStyle {
        floor: Some(FloorGrid::at(0.0, [0.0, 0.0])),
        ..RenderStyle::default()
    };
    let image = renderer
        .render(&scene, &camera, &style, WIDTH, HEIGHT)
        .unwrap();
    save_if_asked(&image, "avatar-rest-sites-front.png");

    // Face sites are visible from the front, at the marker colour.
    for name in ["nose", "chin", "forehead", "lips", "eyebrows"] {
        let site = avatar
            .site(name)
            .unwrap_or_else(|| panic!("the default avatar has {name}"));
        let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, site.world(&world).0);
        assert!(
            is_site_marker(image.get_pixel(x, y)),
            "{name} at ({x}, {y}) is {:?}",
            image.get_pixel(x, y)
        );
    }
    // Left-side sites appear on the right of the image (we face the avatar).
    let left_ear = avatar
        .site("ears_left_at")
        .or_else(|| avatar.site("ear_left_at"));
    let (nose_x, _) = pixel_of(
        &camera,
        WIDTH,
        HEIGHT,
        avatar.site("nose").unwrap().world(&world).0,
    );
    if let Some(ear) = left_ear {
        let (ear_x, _) = pixel_of(&camera, WIDTH, HEIGHT, ear.world(&world).0);
        assert!(ear_x > nose_x);
    }
    // The head, the chest and both hands are drawn, not background.
    let background = style.background.to_srgb8();
    for point in [
        avatar.site("forehead").unwrap().world(&world).0 - Vec3::Z * 0.01,
        avatar
            .skeleton
            .get(avatar.skeleton.joint("vt6").unwrap())
            .rest_centre
            + Vec3::new(0.06, 0.0, 0.1),
    ] {
        let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, point);
        let [r, g, b, _] = image.get_pixel(x + 4, y).0;
        assert_ne!([r, g, b], background, "nothing drawn at {point}");
    }
}

#[test]
fn sites_on_the_back_are_hidden_from_the_front_and_shown_from_behind() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let avatar = default_avatar();
    let pose = Pose::rest(&avatar.skeleton);
    let world = avatar.skeleton.forward_kinematics(&pose);
    let mut scene = scene_from_pose(&avatar, &pose);
    let framing = framing(&avatar, &world, &scene).unwrap();
    let front = OrbitCamera::preset(CameraPreset::Front, &framing, WIDTH as f32 / HEIGHT as f32);
    let behind = OrbitCamera {
        yaw: std::f32::consts::PI,
        ..front
    };
    let back = avatar
        .site("head_back")
        .expect("the default avatar has head_back")
        .world(&world)
        .0;
    // Only this site, so that face sites in front of it cannot colour its pixel.
    scene.overlays[0]
        .points
        .retain(|point| point.position == back);
    assert_eq!(scene.overlays[0].points.len(), 1);
    let style = RenderStyle::default();
    let from_front = renderer
        .render(&scene, &front, &style, WIDTH, HEIGHT)
        .unwrap();
    let from_behind = renderer
        .render(&scene, &behind, &style, WIDTH, HEIGHT)
        .unwrap();
    save_if_asked(&from_behind, "avatar-rest-sites-back.png");
    let (x, y) = pixel_of(&front, WIDTH, HEIGHT, back);
    assert!(
        !is_site_marker(from_front.get_pixel(x, y)),
        "back-of-head site seen through the head"
    );
    let (x, y) = pixel_of(&behind, WIDTH, HEIGHT, back);
    assert!(
        is_site_marker(from_behind.get_pixel(x, y)),
        "back-of-head site hidden from behind"
    );
}

#[test]
fn every_preset_shows_the_avatar() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let avatar = default_avatar();
    let pose = Pose::rest(&avatar.skeleton);
    let world = avatar.skeleton.forward_kinematics(&pose);
    let mut scene = scene_from_pose(&avatar, &pose);
    scene.overlays.push(neutral_space_layer(&avatar));
    let framing = framing(&avatar, &world, &scene).unwrap();
    let style = RenderStyle::default();
    let background = style.background.to_srgb8();
    for preset in CameraPreset::ALL {
        let camera = OrbitCamera::preset(preset, &framing, WIDTH as f32 / HEIGHT as f32);
        let image = renderer
            .render(&scene, &camera, &style, WIDTH, HEIGHT)
            .unwrap();
        save_if_asked(
            &image,
            &format!("avatar-rest-{preset:?}.png").to_lowercase(),
        );
        let drawn = image.pixels().filter(|p| p.0[..3] != background).count();
        let share = drawn as f32 / (WIDTH * HEIGHT) as f32;
        // The top view sees the least of the body (head and shoulders from above, ≈ 4 %).
        // From the signer's eyes the resting hands hang out of view: what shows is the
        // neutral-space grid in front of the chest (60 dots of ≈ 28 pixels, ≈ 0.35 %).
        let least = if preset == CameraPreset::SignerView {
            0.002
        } else {
            0.02
        };
        assert!(
            share > least,
            "{preset:?}: only {:.2} % of the image is drawn",
            share * 100.0
        );
    }
}

#[test]
fn a_hand_raised_in_front_of_the_chest_hides_the_chest() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let avatar = default_avatar();
    let mut pose = Pose::rest(&avatar.skeleton);
    // Forearm forward and a little up, fingers curled: a hand in the signing space.
    let joint = |name: &str| {
        avatar
            .skeleton
            .joint(name)
            .unwrap_or_else(|| panic!("H-Anim joint {name}"))
    };
    pose.set_rotation(joint("r_shoulder"), glam::Quat::from_rotation_z(0.3));
    pose.set_rotation(joint("r_elbow"), glam::Quat::from_rotation_x(-1.7));
    for digit in 2..=5 {
        for stem in [
            "metacarpophalangeal",
            "carpal_proximal_interphalangeal",
            "carpal_distal_interphalangeal",
        ] {
            pose.set_rotation(
                joint(&format!("r_{stem}_{digit}")),
                glam::Quat::from_rotation_x(0.6),
            );
        }
    }
    let world = avatar.skeleton.forward_kinematics(&pose);
    let scene = scene_from_pose(&avatar, &pose);
    let framing = framing(&avatar, &world, &scene).unwrap();
    let camera = OrbitCamera::preset(CameraPreset::Front, &framing, WIDTH as f32 / HEIGHT as f32);
    let mut bodies_only = scene.clone();
    bodies_only.overlays.clear();
    let image = renderer
        .render(
            &bodies_only,
            &camera,
            &RenderStyle::default(),
            WIDTH,
            HEIGHT,
        )
        .unwrap();
    save_if_asked(&image, "avatar-hand-in-front.png");
    let palm = avatar.site("r_palm").or_else(|| avatar.site("r_hand_palm"));
    let palm = palm
        .expect("the default avatar has a right palm site")
        .world(&world)
        .0;
    let chest = avatar.site("chest").unwrap().world(&world).0;
    assert!(
        palm.z > chest.z + 0.1,
        "the pose puts the hand in front of the chest: {palm} {chest}"
    );
    let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, palm);
    let [r, g, b, _] = image.get_pixel(x, y).0;
    // Skin or the palm's lighter surface (warm, seen at a grazing angle here) in front of the
    // dark blue top (#2f3b52, blue well above red).
    assert!(
        r as i32 > b as i32 + 20 && r > 100,
        "at the palm: {:?}",
        (r, g, b)
    );
}
