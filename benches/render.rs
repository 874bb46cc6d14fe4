//! Frame time of the renderer at the editor's preview size (1280×800) on whatever adapter
//! `Gpu::headless` finds (lavapipe on machines without a GPU), for an avatar-sized scene:
//! 61 shapes (head, neck, torso, arms, palms, three capsules per digit) plus overlays
//! (60 neutral-space points, 40 sites, two 30-segment hand paths, the floor grid).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use signloom::render::camera::Framing;
use signloom::render::{
    CameraPreset, Colour, FloorGrid, HeadlessRenderer, OrbitCamera, OverlayLayer, RenderStyle,
    Scene, Shape,
};

const WIDTH: u32 = 1280;
const HEIGHT: u32 = 800;

/// A body-shaped scene with as many shapes and marks as the avatar's.
fn avatar_sized_scene() -> Scene {
    let skin = Colour::from_srgb8(0xd9, 0xae, 0x94);
    let shirt = Colour::from_srgb8(0x3f, 0x5f, 0x8a);
    let mut scene = Scene::new();
    scene.shapes.push(Shape::ellipsoid(
        Vec3::new(0.0, 1.62, 0.02),
        Vec3::new(0.078, 0.11, 0.095),
        Quat::IDENTITY,
        skin,
    ));
    scene.shapes.push(Shape::capsule(
        Vec3::new(0.0, 1.45, 0.0),
        Vec3::new(0.0, 1.53, 0.01),
        0.055,
        skin,
    ));
    for (y, half) in [
        (1.32, Vec3::new(0.165, 0.1, 0.12)),
        (1.12, Vec3::new(0.145, 0.1, 0.105)),
        (0.95, Vec3::new(0.17, 0.08, 0.11)),
    ] {
        scene.shapes.push(Shape::rounded_box(
            Vec3::new(0.0, y, 0.0),
            half,
            Quat::IDENTITY,
            0.06,
            shirt,
        ));
    }
    for side in [-1.0f32, 1.0] {
        let shoulder = Vec3::new(0.19 * side, 1.42, 0.0);
        let elbow = Vec3::new(0.24 * side, 1.16, 0.08);
        let wrist = Vec3::new(0.12 * side, 1.08, 0.32);
        scene.shapes.push(Shape::tapered_capsule(
            Vec3::new(0.07 * side, 1.43, 0.0),
            shoulder,
            0.05,
            0.05,
            shirt,
        ));
        scene
            .shapes
            .push(Shape::capsule(shoulder, elbow, 0.045, shirt));
        scene
            .shapes
            .push(Shape::tapered_capsule(elbow, wrist, 0.04, 0.025, skin));
        let palm_centre = wrist + Vec3::new(-0.01 * side, 0.0, 0.05);
        scene.shapes.push(Shape::rounded_box(
            palm_centre,
            Vec3::new(0.038, 0.015, 0.045),
            Quat::from_rotation_y(0.2 * side),
            0.006,
            skin,
        ));
        for digit in 0..5 {
            let mut joint =
                palm_centre + Vec3::new((digit as f32 - 2.0) * 0.018 * side, 0.0, 0.045);
            for segment in 0..3 {
                let next =
                    joint + Vec3::new(0.0, -0.004 * segment as f32, 0.024 - 0.004 * segment as f32);
                scene.shapes.push(Shape::capsule(joint, next, 0.0085, skin));
                joint = next;
            }
        }
    }
    let mut grid = OverlayLayer::new(true);
    for height in 0..5 {
        for lateral in 0..4 {
            for distance in 0..3 {
                let point = Vec3::new(
                    -0.3 + 0.2 * lateral as f32,
                    0.9 + 0.18 * height as f32,
                    0.2 + 0.15 * distance as f32,
                );
                grid.point(point, Colour::rgb(0.5, 0.8, 1.0), 5.0);
            }
        }
    }
    let mut sites = OverlayLayer::new(true);
    for i in 0..40 {
        let angle = i as f32 / 40.0 * std::f32::consts::TAU;
        sites.point(
            Vec3::new(0.08 * angle.cos(), 1.62 + 0.1 * angle.sin(), 0.1),
            Colour::rgb(1.0, 0.85, 0.1),
            8.0,
        );
    }
    let mut paths = OverlayLayer::new(false);
    for side in [-1.0f32, 1.0] {
        let path: Vec<Vec3> = (0..=30)
            .map(|i| {
                let t = i as f32 / 30.0;
                Vec3::new(side * (0.1 + 0.15 * t), 1.1 + 0.2 * (t * 3.0).sin(), 0.35)
            })
            .collect();
        paths.polyline(&path, Colour::rgb(0.2, 1.0, 0.4), 2.5);
    }
    scene.overlays = vec![grid, sites, paths];
    scene
}

fn frame_time(c: &mut Criterion) {
    let mut renderer = match HeadlessRenderer::new() {
        Ok(renderer) => renderer,
        Err(error) => {
            eprintln!("render bench skipped: {error}");
            return;
        }
    };
    eprintln!(
        "adapter: {}, {} samples per pixel",
        renderer.gpu().adapter_summary(),
        renderer.gpu().sample_count()
    );
    let scene = avatar_sized_scene();
    assert_eq!(scene.shapes.len(), 61);
    let (min, max) = scene.shape_bounds().expect("the scene has shapes");
    let camera = OrbitCamera::preset(
        CameraPreset::Front,
        &Framing::from_bounds(min, max),
        WIDTH as f32 / HEIGHT as f32,
    );
    let style = RenderStyle {
        floor: Some(FloorGrid::at(min.y, [0.0, 0.0])),
        ..RenderStyle::default()
    };
    let mut group = c.benchmark_group("render");
    group.throughput(Throughput::Elements(1));
    group.sample_size(20);
    group.bench_function("avatar_sized_scene_1280x800_with_readback", |b| {
        b.iter(|| {
            renderer
                .render(&scene, &camera, &style, WIDTH, HEIGHT)
                .expect("renders")
        })
    });
    group.finish();
}

criterion_group!(benches, frame_time);
criterion_main!(benches);
