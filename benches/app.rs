//! The editor's work per keystroke: a symbol inserted into a typical sign (the HearAI
//! "autobus", 10 symbols) until the UI state is ready — the edit recorded for undo, the sign
//! re-parsed and lowered to its gestural form — and what each frame derives from it for the
//! SiGML tree (the `hns_sign` and `hamgestural_sign` elements). Then the preview: keystroke →
//! new animation ready (the edit, then the preview's re-synthesis and hand trajectories), and
//! one preview frame at 1280×800 (pose sampled, scene with the default overlays, rendered on
//! the headless adapter and waited for, as the editor's texture is).

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use signloom::app::preview::Synthesizer;
use signloom::app::preview::overlays::{FrameContent, Overlays};
use signloom::app::preview::performance::{Performance, PreviewSource, performable};
use signloom::app::{Session, SignDocument};
use signloom::avatar::{Pose, default_avatar};
use signloom::phonology::SignSpec;
use signloom::render::animation_overlays::HandTrajectories;
use signloom::render::avatar_scene::{body_scene, framing};
use signloom::render::{CameraPreset, Gpu, OrbitCamera, RenderStyle, SceneRenderer};
use std::hint::black_box;

/// The preview's size in the benchmark: the whole editor window, the largest it can be.
const PREVIEW_SIZE: (u32, u32) = (1280, 800);

fn autobus() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/hearai/hamnosys_example.txt"
    );
    std::fs::read_to_string(path)
        .expect("the HearAI corpus")
        .lines()
        .map(|line| line.split_whitespace().collect::<Vec<_>>())
        .find(|fields| fields.get(4) == Some(&"autobus"))
        .map(|fields| fields[5].to_owned())
        .expect("autobus is in the corpus")
}

fn keystroke(c: &mut Criterion) {
    let text = autobus();
    let sign = SignDocument::new("autobus".into(), text.clone());
    c.bench_function("keystroke: insert a symbol, re-parse, lower", |b| {
        b.iter_batched(
            || sign.clone(),
            |mut sign| {
                sign.replace_selection("\u{E0C6}");
                black_box(sign)
            },
            BatchSize::SmallInput,
        )
    });
    let mut edited = sign.clone();
    edited.replace_selection("\u{E0C6}");
    c.bench_function("undo: revert an insertion, re-parse, lower", |b| {
        b.iter_batched(
            || edited.clone(),
            |mut sign| {
                sign.undo();
                black_box(sign)
            },
            BatchSize::SmallInput,
        )
    });
    let session = Session::from_text(&format!("autobus\t{text}\n"), None);
    c.bench_function("frame: hns_sign and hamgestural_sign trees", |b| {
        b.iter(|| {
            let hns = signloom::sigml::write::hns_element(&session.current_hns());
            let doc = session.current();
            let gestural = signloom::sigml::gestural::write_sign(&SignSpec {
                gloss: doc.gloss().to_owned(),
                ..doc.analysis().gestural().0.clone()
            });
            black_box((hns, gestural))
        })
    });
}

/// `hamrepeatfromstart`, typed after autobus's own repetition: the sign stays well-formed
/// and gets one more repetition, so the keystroke really re-synthesizes (the insertion of
/// `keystroke` above makes the sign an error, which the preview would not perform).
const ANOTHER_REPETITION: &str = "\u{E0D8}";

/// Keystroke → new animation ready: a well-formed edit, then what the preview does with it
/// in the same frame (performer input from the session, synthesis, hand trajectories).
fn keystroke_to_animation(c: &mut Criterion) {
    let text = autobus();
    let avatar = default_avatar();
    let source = format!("autobus\t{text}\n");
    c.bench_function(
        "keystroke: insert a symbol until the new animation is ready",
        |b| {
            b.iter_batched(
                || {
                    let session = Session::from_text(&source, None);
                    let mut performance = Performance::new(&avatar);
                    let mut synthesizer = Synthesizer::default();
                    let input = performable(&session, &PreviewSource::CurrentSign);
                    performance.update(&avatar, 0, input, |a, s| synthesizer.perform(a, 0, s));
                    (session, performance, synthesizer)
                },
                |(mut session, mut performance, mut synthesizer)| {
                    session.current_mut().replace_selection(ANOTHER_REPETITION);
                    let input = performable(&session, &PreviewSource::CurrentSign);
                    let replaced =
                        performance.update(&avatar, 0, input, |a, s| synthesizer.perform(a, 0, s));
                    assert!(replaced, "the edit is well-formed and re-synthesized");
                    let trajectories = HandTrajectories::of(&avatar, performance.animation());
                    black_box((performance.generation(), trajectories))
                },
                BatchSize::SmallInput,
            )
        },
    );
}

/// One preview frame at 1280×800 on the headless adapter (lavapipe without a GPU), at the
/// adapter's multisampling and at 1×, waited for but not read back.
fn preview_frame(c: &mut Criterion) {
    let gpu = match Gpu::headless() {
        Ok(gpu) => gpu,
        Err(error) => {
            eprintln!("preview frame bench skipped: {error}");
            return;
        }
    };
    eprintln!("adapter: {}", gpu.adapter_summary());
    let avatar = default_avatar();
    let session = Session::from_text(&format!("autobus\t{}\n", autobus()), None);
    let mut performance = Performance::new(&avatar);
    let mut synthesizer = Synthesizer::default();
    performance.update(
        &avatar,
        0,
        performable(&session, &PreviewSource::CurrentSign),
        |a, s| synthesizer.perform(a, 0, s),
    );
    let animation = performance.animation();
    let trajectories = HandTrajectories::of(&avatar, animation);
    let rest = avatar
        .skeleton
        .forward_kinematics(&Pose::rest(&avatar.skeleton));
    let framed = framing(&avatar, &rest, &body_scene(&avatar, &rest)).expect("a body");
    let (width, height) = PREVIEW_SIZE;
    let camera = OrbitCamera::preset(CameraPreset::Front, &framed, width as f32 / height as f32);
    let mut group = c.benchmark_group("preview");
    group.sample_size(10);
    for samples in [gpu.sample_count(), 1] {
        let mut renderer = SceneRenderer::new(&gpu.device, samples);
        let target = renderer
            .create_target(&gpu.device, width, height)
            .expect("a 1280x800 target");
        let mut frame = 0usize;
        group.bench_function(format!("frame_1280x800_{samples}x_msaa"), |b| {
            b.iter(|| {
                frame = (frame + 1) % animation.frames().len();
                let time = animation.frame_time(frame);
                let world = avatar.skeleton.forward_kinematics(&animation.sample(time));
                let content = FrameContent {
                    avatar: &avatar,
                    world: &world,
                    animation,
                    trajectories: &trajectories,
                    time,
                    overlays: Overlays::default(),
                    highlighted_site: Some("nose"),
                };
                renderer
                    .render(
                        &gpu.device,
                        &gpu.queue,
                        &target,
                        &content.scene(),
                        &camera,
                        &RenderStyle::default(),
                    )
                    .expect("renders");
                gpu.device
                    .poll(wgpu::PollType::wait_indefinitely())
                    .expect("the frame completes");
            })
        });
    }
    group.finish();
}

criterion_group!(benches, keystroke, keystroke_to_animation, preview_frame);
criterion_main!(benches);
