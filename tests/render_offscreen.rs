//! The renderer drawn headless (lavapipe in CI): depth, lighting, overlays, presets and
//! determinism checked on the pixels of known scenes.

mod render_support;

use glam::{Quat, Vec3};
use render_support::{pixel_of, renderer};
use signloom::render::camera::Framing;
use signloom::render::scene::SceneElement;
use signloom::render::{
    CameraPreset, Colour, FloorGrid, OrbitCamera, OverlayLayer, RenderError, RenderStyle, Scene,
    Shading, Shape,
};

/// Perceived brightness of an sRGB pixel (Rec. 601 weights), 0..255.
pub fn luma(pixel: &image::Rgba<u8>) -> f32 {
    let [r, g, b, _] = pixel.0;
    0.299 * r as f32 + 0.587 * g as f32 + 0.114 * b as f32
}

const WIDTH: u32 = 160;
const HEIGHT: u32 = 120;
const RED: Colour = Colour::rgb(0.85, 0.1, 0.1);
const BLUE: Colour = Colour::rgb(0.1, 0.2, 0.9);
const GREY: Colour = Colour::rgb(0.6, 0.6, 0.6);

/// Looking at the origin from the front (+Z), 2 m away.
fn front_camera() -> OrbitCamera {
    OrbitCamera {
        target: Vec3::ZERO,
        yaw: 0.0,
        pitch: 0.0,
        distance: 2.0,
        vertical_fov: 35f32.to_radians(),
    }
}

fn is_red(p: &image::Rgba<u8>) -> bool {
    let [r, g, b, _] = p.0;
    r > 60 && r as i32 > g as i32 + 40 && r as i32 > b as i32 + 40
}

fn is_blue(p: &image::Rgba<u8>) -> bool {
    let [r, g, b, _] = p.0;
    b > 60 && b as i32 > r as i32 + 40 && b as i32 > g as i32 + 20
}

#[test]
fn an_empty_scene_is_the_background_colour() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let style = RenderStyle::default();
    let image = renderer
        .render(&Scene::new(), &front_camera(), &style, WIDTH, HEIGHT)
        .unwrap();
    let [r, g, b] = style.background.to_srgb8();
    assert_eq!((image.width(), image.height()), (WIDTH, HEIGHT));
    assert!(
        image.pixels().all(|p| p.0 == [r, g, b, 255]),
        "background {:?}",
        image.get_pixel(0, 0)
    );
}

#[test]
fn a_nearer_capsule_hides_the_one_behind_it() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let camera = front_camera();
    let mut scene = Scene::new();
    // Blue, vertical, behind; red, horizontal, in front: they cross at the centre.
    scene.shapes.push(Shape::capsule(
        Vec3::new(0.0, -0.4, -0.2),
        Vec3::new(0.0, 0.4, -0.2),
        0.08,
        BLUE,
    ));
    scene.shapes.push(Shape::capsule(
        Vec3::new(-0.4, 0.0, 0.2),
        Vec3::new(0.4, 0.0, 0.2),
        0.08,
        RED,
    ));
    let image = renderer
        .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
        .unwrap();
    let (cx, cy) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::new(0.0, 0.0, 0.2));
    assert!(
        is_red(image.get_pixel(cx, cy)),
        "crossing is {:?}",
        image.get_pixel(cx, cy)
    );
    let (bx, by) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::new(0.0, 0.3, -0.2));
    assert!(
        is_blue(image.get_pixel(bx, by)),
        "blue arm is {:?}",
        image.get_pixel(bx, by)
    );

    // Drawing order does not matter: the same result with the red capsule listed first.
    scene.shapes.reverse();
    let reversed = renderer
        .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
        .unwrap();
    assert!(is_red(reversed.get_pixel(cx, cy)));
}

#[test]
fn the_side_facing_the_key_light_is_brighter() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let camera = front_camera();
    let scene = Scene {
        shapes: vec![Shape::sphere(Vec3::ZERO, 0.4, GREY)],
        overlays: vec![],
    };
    let image = renderer
        .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
        .unwrap();
    // The default key light comes from the camera's upper left.
    let offset = 0.25;
    let lit = pixel_of(&camera, WIDTH, HEIGHT, Vec3::new(-offset, offset, 0.3));
    let shadowed = pixel_of(&camera, WIDTH, HEIGHT, Vec3::new(offset, -offset, 0.3));
    let lit_luma = luma(image.get_pixel(lit.0, lit.1));
    let shadowed_luma = luma(image.get_pixel(shadowed.0, shadowed.1));
    assert!(
        lit_luma > shadowed_luma + 40.0,
        "lit {lit_luma} vs shadowed {shadowed_luma}"
    );
    // The shadowed side is still lit by the fill and ambient light: never black.
    assert!(shadowed_luma > 25.0, "shadowed side {shadowed_luma}");
}

#[test]
fn the_lights_follow_the_camera() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let scene = Scene {
        shapes: vec![Shape::sphere(Vec3::ZERO, 0.4, GREY)],
        overlays: vec![],
    };
    let front = front_camera();
    let behind = OrbitCamera {
        yaw: std::f32::consts::PI,
        ..front
    };
    let style = RenderStyle::default();
    let a = renderer
        .render(&scene, &front, &style, WIDTH, HEIGHT)
        .unwrap();
    let b = renderer
        .render(&scene, &behind, &style, WIDTH, HEIGHT)
        .unwrap();
    // A sphere looks the same from any side when the lights move with the camera.
    let differing = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (luma(p) - luma(q)).abs() > 3.0)
        .count();
    assert!(
        differing < (WIDTH * HEIGHT / 100) as usize,
        "{differing} pixels differ"
    );
}

#[test]
fn rendering_twice_gives_identical_bytes() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let mut scene = Scene::new();
    scene.shapes.push(Shape::ellipsoid(
        Vec3::new(0.0, 0.1, 0.0),
        Vec3::new(0.3, 0.4, 0.25),
        Quat::from_rotation_z(0.3),
        GREY,
    ));
    scene.shapes.push(Shape::rounded_box(
        Vec3::new(0.3, -0.3, 0.2),
        Vec3::new(0.1, 0.15, 0.03),
        Quat::from_rotation_y(0.5),
        0.02,
        BLUE,
    ));
    let mut marks = OverlayLayer::new(true);
    marks.point(Vec3::new(0.0, 0.1, 0.25), Colour::rgb(1.0, 0.9, 0.0), 8.0);
    marks.polyline(
        &[
            Vec3::new(-0.5, -0.5, 0.3),
            Vec3::new(0.0, -0.2, 0.4),
            Vec3::new(0.5, -0.4, 0.3),
        ],
        RED,
        2.0,
    );
    scene.overlays.push(marks);
    let style = RenderStyle {
        floor: Some(FloorGrid::at(-0.6, [0.0, 0.0])),
        ..RenderStyle::default()
    };
    let first = renderer
        .render(&scene, &front_camera(), &style, WIDTH, HEIGHT)
        .unwrap();
    let second = renderer
        .render(&scene, &front_camera(), &style, WIDTH, HEIGHT)
        .unwrap();
    assert!(
        first.as_raw() == second.as_raw(),
        "two renders of the same scene differ"
    );
}

#[test]
fn camera_presets_show_different_views() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    // An asymmetric object: a long capsule pointing forward (+Z) and a ball on the left (+X).
    let mut scene = Scene::new();
    scene.shapes.push(Shape::capsule(
        Vec3::ZERO,
        Vec3::new(0.0, 0.0, 0.5),
        0.05,
        RED,
    ));
    scene
        .shapes
        .push(Shape::sphere(Vec3::new(0.3, 0.0, 0.0), 0.1, BLUE));
    let (min, max) = scene.shape_bounds().unwrap();
    let framing = Framing::from_bounds(min, max);
    let aspect = WIDTH as f32 / HEIGHT as f32;
    let images: Vec<_> = [CameraPreset::Front, CameraPreset::Side, CameraPreset::Top]
        .into_iter()
        .map(|preset| {
            let camera = OrbitCamera::preset(preset, &framing, aspect);
            let image = renderer
                .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
                .unwrap();
            (preset, camera, image)
        })
        .collect();
    for (i, (preset_a, _, a)) in images.iter().enumerate() {
        for (preset_b, _, b) in &images[i + 1..] {
            let differing = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
            assert!(
                differing > 500,
                "{preset_a:?} and {preset_b:?} differ in only {differing} pixels"
            );
        }
    }
    // From the front the capsule points at the camera: its red end cap is at the centre,
    // and the blue ball (the object's left) is on the right of the image.
    let (_, front, front_image) = &images[0];
    let (x, y) = pixel_of(front, WIDTH, HEIGHT, Vec3::new(0.0, 0.0, 0.55));
    assert!(is_red(front_image.get_pixel(x, y)));
    let (x, y) = pixel_of(front, WIDTH, HEIGHT, Vec3::new(0.3, 0.0, 0.1));
    assert!(x > WIDTH / 2 && is_blue(front_image.get_pixel(x, y)));
    // From the side the capsule is seen along its length.
    let (_, side, side_image) = &images[1];
    let red_pixels = side_image.pixels().filter(|p| is_red(p)).count();
    let front_red = front_image.pixels().filter(|p| is_red(p)).count();
    assert!(
        red_pixels > 2 * front_red,
        "side {red_pixels} vs front {front_red} red pixels"
    );
    let (x, y) = pixel_of(side, WIDTH, HEIGHT, Vec3::new(0.0, 0.0, 0.3));
    assert!(is_red(side_image.get_pixel(x, y)));
}

#[test]
fn depth_tested_overlays_hide_behind_shapes_and_on_top_overlays_do_not() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let camera = front_camera();
    let yellow = Colour::rgb(1.0, 0.9, 0.0);
    let green = Colour::rgb(0.0, 0.9, 0.2);
    let mut scene = Scene::new();
    scene.shapes.push(Shape::sphere(Vec3::ZERO, 0.3, GREY));
    let mut tested = OverlayLayer::new(true);
    tested.point(Vec3::new(0.0, 0.0, -0.3), yellow, 12.0); // behind the sphere
    let on_surface = Vec3::new(0.0, 1.0, 1.0).normalize() * 0.3;
    tested.point(on_surface, yellow, 12.0);
    let mut on_top = OverlayLayer::new(false);
    on_top.point(Vec3::new(0.1, -0.1, -0.35), green, 12.0); // behind, but always shown
    scene.overlays = vec![tested, on_top];
    let image = renderer
        .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
        .unwrap();

    let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::ZERO);
    let centre = image.get_pixel(x, y).0;
    assert!(
        centre[2] as i32 > centre[0] as i32 - 30,
        "hidden site shows: {centre:?}"
    );
    let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::new(0.1, -0.1, -0.35));
    let [r, g, b, _] = image.get_pixel(x, y).0;
    assert!(
        g > 150 && r < 100 && b < 120,
        "on-top site is {:?}",
        (r, g, b)
    );
    // A site on the visible surface shows whole although it lies exactly on the sphere.
    let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, on_surface);
    let [r, g, b, _] = image.get_pixel(x, y).0;
    assert!(
        r > 180 && g > 160 && b < 100,
        "surface site is {:?}",
        (r, g, b)
    );
}

#[test]
fn overlay_lines_are_drawn_with_their_width() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let camera = front_camera();
    let mut layer = OverlayLayer::new(false);
    layer.line(
        Vec3::new(-0.5, 0.0, 0.0),
        Vec3::new(0.5, 0.0, 0.0),
        RED,
        5.0,
    );
    let scene = Scene {
        shapes: vec![],
        overlays: vec![layer],
    };
    let image = renderer
        .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
        .unwrap();
    let (x, y) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::ZERO);
    let red_rows = (0..HEIGHT)
        .filter(|&row| is_red(image.get_pixel(x, row)))
        .count();
    assert!(
        (4..=6).contains(&red_rows),
        "{red_rows} red rows for a 5 px line"
    );
    assert!(is_red(image.get_pixel(x, y)) || is_red(image.get_pixel(x, y.saturating_sub(1))));
}

#[test]
fn flat_shading_shows_facets() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let camera = front_camera();
    let smooth = Scene {
        shapes: vec![Shape::sphere(Vec3::ZERO, 0.4, GREY)],
        overlays: vec![],
    };
    let flat = Scene {
        shapes: vec![Shape::sphere(Vec3::ZERO, 0.4, GREY).with_shading(Shading::Flat)],
        overlays: vec![],
    };
    let style = RenderStyle::default();
    let smooth_image = renderer
        .render(&smooth, &camera, &style, WIDTH, HEIGHT)
        .unwrap();
    let flat_image = renderer
        .render(&flat, &camera, &style, WIDTH, HEIGHT)
        .unwrap();
    // Across a facet the brightness is constant and jumps at its edges; smooth shading
    // changes by small steps. The same total change in fewer, bigger steps has a larger
    // sum of squared steps, measured along the middle row of the sphere's right half.
    let step_energy = |image: &image::RgbaImage| -> f32 {
        let (centre, y) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::ZERO);
        let (right, _) = pixel_of(&camera, WIDTH, HEIGHT, Vec3::new(0.33, 0.0, 0.0));
        (centre..right)
            .map(|x| (luma(image.get_pixel(x + 1, y)) - luma(image.get_pixel(x, y))).powi(2))
            .sum()
    };
    let (flat_energy, smooth_energy) = (step_energy(&flat_image), step_energy(&smooth_image));
    assert!(
        flat_energy > 1.5 * smooth_energy,
        "flat {flat_energy} smooth {smooth_energy}"
    );
}

#[test]
fn silhouettes_are_antialiased() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    if renderer.gpu().sample_count() == 1 {
        eprintln!(
            "SKIPPED: the adapter cannot multisample ({})",
            renderer.gpu().adapter_summary()
        );
        return;
    }
    let scene = Scene {
        shapes: vec![Shape::sphere(Vec3::ZERO, 0.4, Colour::rgb(1.0, 1.0, 1.0))],
        overlays: vec![],
    };
    let style = RenderStyle {
        background: Colour::rgb(0.0, 0.0, 0.0),
        ..RenderStyle::default()
    };
    let image = renderer
        .render(&scene, &front_camera(), &style, WIDTH, HEIGHT)
        .unwrap();
    // Along the silhouette, pixels the sphere only partly covers take an in-between value:
    // count pixels much darker than the body next to them but not background.
    let partly_covered = (1..HEIGHT - 1)
        .filter(|&y| {
            let row: Vec<f32> = (0..WIDTH).map(|x| luma(image.get_pixel(x, y))).collect();
            let Some(edge) = row.iter().position(|&l| l > 0.0) else {
                return false;
            };
            edge + 3 < row.len() && row[edge] < 0.7 * row[edge + 3]
        })
        .count();
    let rows_with_sphere = (0..HEIGHT)
        .filter(|&y| (0..WIDTH).any(|x| luma(image.get_pixel(x, y)) > 0.0))
        .count();
    assert!(
        partly_covered * 2 > rows_with_sphere,
        "{partly_covered} of {rows_with_sphere} rows have a soft edge"
    );
}

#[test]
fn bad_scenes_and_sizes_are_reported_not_drawn() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let scene = Scene {
        shapes: vec![
            Shape::sphere(Vec3::ZERO, 0.3, GREY),
            Shape::capsule(Vec3::ZERO, Vec3::new(f32::INFINITY, 0.0, 0.0), 0.1, RED),
        ],
        overlays: vec![],
    };
    match renderer.render(
        &scene,
        &front_camera(),
        &RenderStyle::default(),
        WIDTH,
        HEIGHT,
    ) {
        Err(RenderError::Scene(error)) => assert_eq!(error.element, SceneElement::Shape(1)),
        other => panic!("expected a scene error, got {other:?}"),
    }
    for (width, height) in [(0, 100), (100, 0), (1_000_000, 10)] {
        let result = renderer.render(
            &Scene::new(),
            &front_camera(),
            &RenderStyle::default(),
            width,
            height,
        );
        assert!(
            matches!(result, Err(RenderError::InvalidSize { .. })),
            "{width}×{height}: {result:?}"
        );
    }
}

#[test]
fn a_tapered_capsule_narrows_towards_its_thin_end() {
    let Some(mut renderer) = renderer() else {
        return;
    };
    let camera = front_camera();
    let (a, b) = (Vec3::new(-0.4, 0.0, 0.0), Vec3::new(0.4, 0.0, 0.0));
    let scene = Scene {
        shapes: vec![Shape::tapered_capsule(a, b, 0.12, 0.04, RED)],
        overlays: vec![],
    };
    let image = renderer
        .render(&scene, &camera, &RenderStyle::default(), WIDTH, HEIGHT)
        .unwrap();
    let red_rows = |x: u32| {
        (0..HEIGHT)
            .filter(|&y| is_red(image.get_pixel(x, y)))
            .count() as f32
    };
    let pixels_per_metre = {
        let (x0, _) = pixel_of(&camera, WIDTH, HEIGHT, a);
        let (x1, _) = pixel_of(&camera, WIDTH, HEIGHT, b);
        (x1 - x0) as f32 / 0.8
    };
    let thick = red_rows(pixel_of(&camera, WIDTH, HEIGHT, a).0) / pixels_per_metre;
    let thin = red_rows(pixel_of(&camera, WIDTH, HEIGHT, b).0) / pixels_per_metre;
    assert!((thick - 0.24).abs() < 0.03, "thick end {thick} m across");
    assert!((thin - 0.08).abs() < 0.03, "thin end {thin} m across");
}

#[test]
fn a_renderer_draws_into_its_own_targets_and_refuses_others() {
    // The editor's path: its own device, a SceneRenderer and targets it re-renders into.
    let gpu = match signloom::render::Gpu::headless() {
        Ok(gpu) => gpu,
        Err(error) => {
            assert!(render_support::renderer().is_none(), "{error}");
            return;
        }
    };
    let mut scene_renderer = signloom::render::SceneRenderer::new(&gpu.device, gpu.sample_count());
    let target = scene_renderer.create_target(&gpu.device, 64, 48).unwrap();
    let scene = Scene {
        shapes: vec![Shape::sphere(Vec3::ZERO, 0.5, RED)],
        overlays: vec![],
    };
    let style = RenderStyle::default();
    scene_renderer
        .render(
            &gpu.device,
            &gpu.queue,
            &target,
            &scene,
            &front_camera(),
            &style,
        )
        .unwrap();
    let image = target.read_rgba(&gpu.device, &gpu.queue).unwrap();
    assert!(is_red(image.get_pixel(32, 24)));
    assert_eq!(
        target.colour_texture().format(),
        wgpu::TextureFormat::Rgba8Unorm
    );
    assert!(
        target
            .colour_texture()
            .usage()
            .contains(wgpu::TextureUsages::TEXTURE_BINDING)
    );

    // Re-rendering an empty scene into the same target clears it.
    scene_renderer
        .render(
            &gpu.device,
            &gpu.queue,
            &target,
            &Scene::new(),
            &front_camera(),
            &style,
        )
        .unwrap();
    let cleared = target.read_rgba(&gpu.device, &gpu.queue).unwrap();
    assert_eq!(
        cleared.get_pixel(32, 24).0[..3],
        style.background.to_srgb8()
    );

    // A target without multisampling does not fit a multisampling renderer.
    if gpu.sample_count() > 1 {
        let foreign = signloom::render::OffscreenTarget::new(&gpu.device, 64, 48, 1).unwrap();
        let result = scene_renderer.render(
            &gpu.device,
            &gpu.queue,
            &foreign,
            &scene,
            &front_camera(),
            &style,
        );
        assert!(
            matches!(result, Err(RenderError::SampleCountMismatch { .. })),
            "{result:?}"
        );
    }
}
