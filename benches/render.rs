//! Frame time of the renderer at the editor's preview size (1280×800), including the
//! readback to an image, on whatever adapter `Gpu::headless` finds (lavapipe on machines
//! without a GPU). The scene is the default avatar as the preview shows it: its body
//! (47 shapes), all 308 sites, the 60-point neutral-space grid and a path for each hand
//! (two 30-segment polylines), with the floor grid.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use signloom::avatar::{Pose, default_avatar};
use signloom::render::avatar_scene::{framing, neutral_space_layer};
use signloom::render::{
    CameraPreset, Colour, FloorGrid, HeadlessRenderer, OrbitCamera, OverlayLayer, RenderStyle,
    scene_from_pose,
};

const WIDTH: u32 = 1280;
const HEIGHT: u32 = 800;
/// Segments per hand path: a one-second movement sampled at 30 fps.
const PATH_SEGMENTS: usize = 30;

fn frame_time(c: &mut Criterion) {
    let renderers = match (
        HeadlessRenderer::new(),
        HeadlessRenderer::without_multisampling(),
    ) {
        (Ok(multisampled), Ok(single)) => [multisampled, single],
        (Err(error), _) | (_, Err(error)) => {
            eprintln!("render bench skipped: {error}");
            return;
        }
    };
    eprintln!("adapter: {}", renderers[0].gpu().adapter_summary());
    let avatar = default_avatar();
    let pose = Pose::rest(&avatar.skeleton);
    let world = avatar.skeleton.forward_kinematics(&pose);
    let mut scene = scene_from_pose(&avatar, &pose);
    scene.overlays.push(neutral_space_layer(&avatar));
    // A hand path in front of the chest for each hand, as the preview overlays them.
    let mut paths = OverlayLayer::new(false);
    let chest = avatar
        .site("chest")
        .expect("the default avatar has a chest site")
        .world(&world)
        .0;
    for side in [-1.0f32, 1.0] {
        let path: Vec<Vec3> = (0..=PATH_SEGMENTS)
            .map(|i| {
                let t = i as f32 / PATH_SEGMENTS as f32;
                chest + Vec3::new(side * (0.05 + 0.2 * t), 0.15 * (t * 3.0).sin(), 0.3)
            })
            .collect();
        paths.polyline(&path, Colour::rgb(0.2, 1.0, 0.4), 2.5);
    }
    scene.overlays.push(paths);
    let camera = OrbitCamera::preset(
        CameraPreset::Front,
        &framing(&avatar, &world, &scene).expect("the avatar has a body"),
        WIDTH as f32 / HEIGHT as f32,
    );
    let style = RenderStyle {
        floor: Some(FloorGrid::at(0.0, [0.0, 0.0])),
        ..RenderStyle::default()
    };
    eprintln!(
        "scene: {} shapes, {} overlay points, {} overlay lines",
        scene.shapes.len(),
        scene
            .overlays
            .iter()
            .map(|layer| layer.points.len())
            .sum::<usize>(),
        scene
            .overlays
            .iter()
            .map(|layer| layer.lines.len())
            .sum::<usize>()
    );
    let mut group = c.benchmark_group("render");
    group.throughput(Throughput::Elements(1));
    group.sample_size(10);
    for mut renderer in renderers {
        let name = format!(
            "default_avatar_1280x800_readback_{}x_msaa",
            renderer.sample_count()
        );
        group.bench_function(name, |b| {
            b.iter(|| {
                renderer
                    .render(&scene, &camera, &style, WIDTH, HEIGHT)
                    .expect("renders")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, frame_time);
criterion_main!(benches);
