//! Synthesis kernels: one controller step, one rotation-channel step, one arm IK solve,
//! one handshape solve (plain, and a pinch whose thumb is solved onto the finger); the
//! performer on a typical sign, and sampling its animation.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use signloom::avatar::default_avatar;
use signloom::metrics::Capsule;
use signloom::notation::names::from_names;
use signloom::notation::parse;
use signloom::phonology::Handshape as BaseForm;
use signloom::phonology::lower_parsed_located;
use signloom::synth::arm::{
    ArmEnvironment, ArmLengths, ArmRequest, ArmRig, BodyAxes, HandRestAxes, RestArm, solve_arm,
};
use signloom::synth::handshape::{HandGeometry, HandshapeSpec, solve_handshape};
use signloom::synth::perform::{PerformOptions, Performer, SignInput};
use signloom::synth::{ControllerParams, RotationChannel, Side, VectorState};

fn right_arm() -> ArmRig {
    let shoulder = Vec3::new(-0.1907, 1.4407, -0.0325);
    let elbow = Vec3::new(-0.1949, 1.1388, -0.0620);
    let wrist = Vec3::new(-0.1959, 0.8694, -0.0521);
    let body = BodyAxes::REST;
    ArmRig {
        side: Side::Right,
        sternoclavicular: Vec3::new(-0.0694, 1.4600, -0.0330),
        shoulder,
        lengths: ArmLengths {
            upper_arm: shoulder.distance(elbow),
            forearm: elbow.distance(wrist),
        },
        rest: RestArm::from_joint_centres(shoulder, elbow, wrist, &body),
        hand_rest: HandRestAxes::along_forearm(Side::Right, elbow, wrist),
        body,
        midline: Vec3::new(0.0, 1.45, -0.03),
        upper_arm_radius: 0.045,
        forearm_radius: 0.038,
    }
}

fn bench(c: &mut Criterion) {
    let params = ControllerParams::critical_for_duration(0.3).unwrap();
    let coeffs = params.step(1.0 / 30.0).unwrap();
    c.bench_function("controller vector step", |b| {
        let mut s = VectorState::at_rest(Vec3::ZERO);
        b.iter(|| {
            s.step(black_box(Vec3::new(0.1, 0.2, 0.3)), &coeffs);
            black_box(s.position)
        })
    });
    c.bench_function("rotation channel step + orientation", |b| {
        let mut ch = RotationChannel::at_rest(Quat::IDENTITY);
        ch.set_target(Quat::from_rotation_y(1.0));
        b.iter(|| {
            ch.step(&coeffs);
            black_box(ch.orientation())
        })
    });
    let rig = right_arm();
    let env = ArmEnvironment {
        torso: Some(Capsule::new(
            Vec3::new(0.0, 1.0, -0.04),
            Vec3::new(0.0, 1.33, -0.04),
            0.13,
        )),
        head: Some(Capsule::new(
            Vec3::new(0.005, 1.60, 0.02),
            Vec3::new(0.005, 1.69, 0.02),
            0.085,
        )),
        clearance: 0.01,
    };
    let hand = Quat::from_rotation_x(-1.2);
    c.bench_function("arm IK, neutral space", |b| {
        let req = ArmRequest {
            wrist: Vec3::new(-0.15, 1.25, 0.30),
            hand_rotation: Some(hand),
            swivel: None,
            use_clavicle: true,
        };
        b.iter(|| black_box(solve_arm(&rig, &env, black_box(&req))))
    });
    c.bench_function("arm IK, cross-body (swivel search)", |b| {
        let req = ArmRequest {
            wrist: Vec3::new(0.17, 1.40, 0.16),
            hand_rotation: Some(hand),
            swivel: None,
            use_clavicle: true,
        };
        b.iter(|| black_box(solve_arm(&rig, &env, black_box(&req))))
    });
    let geometry = HandGeometry::hanim_default();
    c.bench_function("handshape flat", |b| {
        let spec = HandshapeSpec::base(BaseForm::Flat);
        b.iter(|| black_box(solve_handshape(black_box(&spec), &geometry)))
    });
    c.bench_function("handshape fist (thumb across solved)", |b| {
        let spec = HandshapeSpec::base(BaseForm::Fist);
        b.iter(|| black_box(solve_handshape(black_box(&spec), &geometry)))
    });
    c.bench_function("handshape pinch12 (thumb contact solved)", |b| {
        let spec = HandshapeSpec::base(BaseForm::Pinch12);
        b.iter(|| black_box(solve_handshape(black_box(&spec), &geometry)))
    });
}

/// The performer on a typical sign, from HamNoSys text to frames, with a `Performer` kept
/// between runs as the editor keeps it (its placer's handshape cache warm); and sampling the
/// animation between frames, as the preview does every display frame.
fn bench_perform(c: &mut Criterion) {
    let avatar = default_avatar();
    // Flat hand, fingers up and out, palm down, at the chest, moving out: a typical sign
    // (hearai's median is 14 symbols; this one adds a repetition).
    let text =
        from_names("hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo,hamrepeatfromstart").text;
    let options = PerformOptions::default();
    let mut performer = Performer::new(&avatar).expect("the built-in avatar performs");
    c.bench_function(
        "perform typical sign (parse → lower → animate at 30 fps)",
        |b| {
            b.iter(|| {
                let parsed = parse(black_box(&text));
                let (spec, _, spans) = lower_parsed_located("SIGN", &parsed);
                let input = [SignInput { spec, spans }];
                black_box(performer.perform(&input, &options))
            })
        },
    );
    let parsed = parse(&text);
    let (spec, _, spans) = lower_parsed_located("SIGN", &parsed);
    let animation = performer.perform(&[SignInput { spec, spans }], &options);
    let mut pose = animation.frames()[0].clone();
    c.bench_function("Animation::sample (between frames)", |b| {
        let mut t = 0.0f32;
        b.iter(|| {
            t = (t + 0.0137) % animation.duration();
            animation.sample_into(black_box(t), &mut pose);
            black_box(&pose);
        })
    });
    c.bench_function("Animation::sample (allocating)", |b| {
        b.iter(|| black_box(animation.sample(black_box(0.5))))
    });
}

criterion_group!(benches, bench, bench_perform);
criterion_main!(benches);
