//! Avatar costs the editor pays on every edit or frame: forward kinematics of a full pose
//! (target ≤ 5 µs), world positions of every site, loading / deriving an avatar, and a site
//! edit in the sites panel up to the updated avatar the preview re-synthesizes with.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use signloom::app::{CurrentAvatar, site_list};
use signloom::avatar::{self, Avatar, AvatarSource, BUILT_IN, Measurements, Pose, WorldPose};
use std::hint::black_box;

/// A non-trivial pose: every joint turned a little about a different axis.
fn full_pose(avatar: &Avatar) -> Pose {
    let skeleton = &avatar.skeleton;
    let mut pose = Pose::rest(skeleton);
    for (index, joint) in skeleton.joints().iter().enumerate() {
        let angle = 0.05 + 0.01 * index as f32;
        let axis = glam::Vec3::new((index % 3) as f32, 1.0, (index % 5) as f32).normalize();
        pose.set_rotation(
            skeleton.joint(joint.name).expect("own joint"),
            Quat::from_axis_angle(axis, angle),
        );
    }
    pose
}

fn bench(c: &mut Criterion) {
    let avatar = avatar::default_avatar();
    let pose = full_pose(&avatar);
    c.bench_function("avatar_fk_full_pose", |b| {
        b.iter(|| black_box(avatar.skeleton.forward_kinematics(black_box(&pose))))
    });
    let mut world = WorldPose {
        orientations: Vec::new(),
        positions: Vec::new(),
        end_sites: Vec::new(),
    };
    c.bench_function("avatar_fk_full_pose_into_buffer", |b| {
        b.iter(|| {
            avatar
                .skeleton
                .forward_kinematics_into(black_box(&pose), &mut world);
            black_box(&world);
        })
    });
    let posed = avatar.skeleton.forward_kinematics(&pose);
    c.bench_function("avatar_all_site_positions", |b| {
        b.iter(|| {
            for site in avatar.sites.iter() {
                black_box(site.world(black_box(&posed)));
            }
        })
    });
    c.bench_function("avatar_load_builtin_default", |b| {
        b.iter(|| {
            black_box(avatar::load_source(&AvatarSource::BuiltIn(BUILT_IN[0].0)).expect("valid"))
        })
    });
    c.bench_function("avatar_derive_from_measurements", |b| {
        b.iter(|| {
            black_box(Avatar::from_measurements(
                "bench",
                "",
                black_box(Measurements::HANIM_DEFAULT),
            ))
        })
    });
}

/// A site edit in the sites panel: a nudge button (its own undo step, which copies the site
/// table), one frame of a drag (merged into the open undo step), and the unsaved-edits check
/// the panel and the title make every frame, and the grouped, searched list. The preview's re-synthesis is measured by the
/// synthesis benches.
fn site_edit(c: &mut Criterion) {
    let mut current = CurrentAvatar::default();
    let step = Vec3::new(0.0, 0.0, 1e-4);
    c.bench_function("avatar_site_nudge_as_undo_step", |b| {
        b.iter(|| {
            current.seal_edits();
            current
                .nudge_site(black_box("nose"), black_box(step))
                .expect("the nose stays within reach of the skull base");
            current.undo();
            black_box(current.avatar());
        })
    });
    let mut current = CurrentAvatar::default();
    let mut sign = 1.0;
    c.bench_function("avatar_site_drag_frame", |b| {
        b.iter(|| {
            sign = -sign;
            current
                .nudge_site(black_box("r_digit2_tip"), black_box(step * sign))
                .expect("a 0.1 mm move is always within reach");
            black_box((current.revision(), current.avatar()));
        })
    });
    c.bench_function("avatar_is_modified_check", |b| {
        b.iter(|| black_box(black_box(&current).is_modified()))
    });
    // The sites panel groups and filters the list every frame it is shown.
    c.bench_function("avatar_sites_list_all", |b| {
        b.iter(|| black_box(site_list::grouped(current.avatar(), black_box(""))))
    });
    c.bench_function("avatar_sites_list_search", |b| {
        b.iter(|| black_box(site_list::grouped(current.avatar(), black_box("tip r_"))))
    });
}

criterion_group!(benches, bench, site_edit);
criterion_main!(benches);
