//! Synthesis kernels: one controller step, one rotation-channel step, one arm IK solve,
//! one handshape solve (plain, a pinch whose thumb is solved onto the finger, a digit contact
//! the thumb cannot quite reach); the static-posture layer: resolving a sign's posture and
//! re-solving its arm along a path; the performer on a typical sign, and sampling its
//! animation; the metrics report of that sign and its json and BVH export.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use signloom::avatar::default_avatar;
use signloom::export::{PositionsDocument, write_bvh};
use signloom::metrics::{Capsule, report};
use signloom::notation::names::from_names;
use signloom::notation::parse;
use signloom::phonology::lower_parsed_located;
use signloom::phonology::{BendCode, FingerPart, Handshape as BaseForm};
use signloom::synth::arm::{
    ArmEnvironment, ArmLengths, ArmRequest, ArmRig, BodyAxes, HandRestAxes, RestArm, solve_arm,
};
use signloom::synth::handshape::{DigitContact, HandGeometry, HandshapeSpec, solve_handshape};
use signloom::synth::perform::{PerformOptions, Performer, SignInput};
use signloom::synth::{ControllerParams, RotationChannel, Side, VectorState};

fn right_arm() -> ArmRig {
    let shoulder = Vec3::new(-0.1907, 1.4407, -0.0325);
    let elbow = Vec3::new(-0.1949, 1.1388, -0.0620);
    let wrist = Vec3::new(-0.1959, 0.8694, -0.0521);
    let knuckle = Vec3::new(-0.1972, 0.7849, -0.0468);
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
        hand_rest: HandRestAxes::from_joint_centres(Side::Right, elbow, wrist, knuckle),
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
    // NGT K: the thumb to the middle joint of a middle finger bent at the knuckle, which the
    // H-Anim thumb does not quite reach: the contact solve's three starts all run.
    c.bench_function(
        "handshape K (digit contact out of reach, three starts)",
        |b| {
            let mut spec = HandshapeSpec::base(BaseForm::Finger23Spread);
            spec.digit_bends[2] = Some(BendCode::from_units([4, 0, 0]));
            spec.contacts[0] = Some(DigitContact {
                first: 1,
                second: 3,
                part: FingerPart::MidJoint,
            });
            b.iter(|| black_box(solve_handshape(black_box(&spec), &geometry)))
        },
    );
}

/// The performer on a typical sign, a sign at the face and a two-handed sign whose hands
/// meet, from HamNoSys text to frames,
/// with a `Performer` kept between runs as the editor keeps it (its placer's handshape cache
/// warm); and sampling the animation between frames, as the preview does every display frame.
fn bench_perform(c: &mut Criterion) {
    let avatar = default_avatar();
    // Flat hand, fingers up and out, palm down, at the chest, moving out: a typical sign
    // (hearai's median is 14 symbols; this one adds a repetition).
    let text =
        from_names("hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo,hamrepeatfromstart").text;
    // An index finger up at the nose moving down past the mouth and chin: every frame near
    // the head, so the hand's keep-out of the head's solids is measured, not its early out.
    let at_face = from_names("hamfinger2,hamextfingeru,hampalml,hamnose,hamtouch,hammoved").text;
    // Both flat hands moving toward each other at the chest: they would meet, so the
    // dominant hand keeps apart from the other (both hands run, the move away planned).
    let hands_meet =
        from_names("hamsymmlr,hamflathand,hamextfingeruo,hampalmd,hamchest,hammovel").text;
    let options = PerformOptions::default();
    let mut performer = Performer::new(&avatar).expect("the built-in avatar performs");
    for (name, text) in [
        (
            "perform typical sign (parse → lower → animate at 30 fps)",
            &text,
        ),
        (
            "perform a sign at the face (head keep-out, 30 fps)",
            &at_face,
        ),
        (
            "perform a two-handed sign whose hands meet (the other palm kept out, 30 fps)",
            &hands_meet,
        ),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                let parsed = parse(black_box(text));
                let (spec, _, spans) = lower_parsed_located("SIGN", &parsed);
                let input = [SignInput { spec, spans }];
                black_box(performer.perform(&input, &options))
            })
        });
    }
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

/// A touch-nose sign, a two-handed sign with a location on the other hand and a pair of
/// palms touching in front of the chest (which the pair's nudge moves for both hands'
/// turn), parsed and lowered, resolved on the default avatar (shapes, placements and nudges
/// kept after the first call, as when the editor re-synthesizes on every keystroke, and on a
/// new placer); and one arm re-solved for a target moved 5 mm, warm-started from the
/// resolved arm (what the performer does per frame).
fn bench_place(c: &mut Criterion) {
    use signloom::avatar::default_avatar;
    use signloom::notation::names::from_names;
    use signloom::notation::parse;
    use signloom::phonology::lower_parsed;
    use signloom::synth::place::Placer;
    let avatar = default_avatar();
    let manual = |names: &str| {
        let parsed = parse(&from_names(names).text);
        lower_parsed("bench", &parsed)
            .0
            .manual
            .expect("a manual part")
    };
    let nose = manual("hamfinger2,hamextfingeril,hampalmdr,hamnose,hamtouch");
    let on_hand = manual("hamfinger2,hamextfingerd,hampalmd,hampalm,hamtouch");
    let pair = manual(
        "hamsymmlr,hamflathand,hamextfingero,hampalml,hamparbegin,hampalm,hamplus,hampalm,hamparend,hamtouch",
    );
    let mut placer = Placer::new(&avatar, Side::Right).expect("rig");
    c.bench_function("place: resolve touch-nose posture", |b| {
        b.iter(|| black_box(placer.resolve(&avatar, None, &nose.posture, &nose.flags)))
    });
    c.bench_function("place: resolve two-handed posture on the other hand", |b| {
        b.iter(|| black_box(placer.resolve(&avatar, None, &on_hand.posture, &on_hand.flags)))
    });
    c.bench_function("place: resolve a pair nudged for both hands' turn", |b| {
        b.iter(|| black_box(placer.resolve(&avatar, None, &pair.posture, &pair.flags)))
    });
    // The first resolve on a new placer: handshape solved and placement searched (the rows
    // above reuse both, as the editor does for every posture but the edited one).
    let fresh = || Placer::new(&avatar, Side::Right).expect("rig");
    c.bench_function("place: resolve touch-nose posture, first time", |b| {
        b.iter_batched(
            fresh,
            |mut placer| black_box(placer.resolve(&avatar, None, &nose.posture, &nose.flags)),
            criterion::BatchSize::SmallInput,
        )
    });
    c.bench_function(
        "place: resolve two-handed posture on the other hand, first time",
        |b| {
            b.iter_batched(
                fresh,
                |mut placer| {
                    black_box(placer.resolve(&avatar, None, &on_hand.posture, &on_hand.flags))
                },
                criterion::BatchSize::SmallInput,
            )
        },
    );
    c.bench_function(
        "place: resolve a pair nudged for both hands' turn, first time",
        |b| {
            b.iter_batched(
                fresh,
                |mut placer| black_box(placer.resolve(&avatar, None, &pair.posture, &pair.flags)),
                criterion::BatchSize::SmallInput,
            )
        },
    );
    let resolved = placer.resolve(&avatar, None, &nose.posture, &nose.flags);
    let state = &resolved.dominant;
    c.bench_function("place: solve_arm_at, warm, target moved 5 mm", |b| {
        let target = state.target + Vec3::new(0.005, 0.0, 0.0);
        b.iter(|| black_box(placer.solve_arm_at(state, black_box(target), Some(&state.arm))))
    });
}

/// What `signloom animate` does after performing: the metrics report of a typical performed
/// sign (FK every frame, limits, capsules, targets, LDLJ), and its json and BVH writers.
fn bench_metrics_and_export(c: &mut Criterion) {
    let avatar = default_avatar();
    let text =
        from_names("hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo,hamrepeatfromstart").text;
    let parsed = parse(&text);
    let (spec, _, spans) = lower_parsed_located("SIGN", &parsed);
    let mut performer = Performer::new(&avatar).expect("the built-in avatar performs");
    let animation = performer.perform(&[SignInput { spec, spans }], &PerformOptions::default());
    c.bench_function("metrics::report, typical sign at 30 fps", |b| {
        b.iter(|| black_box(report(black_box(&animation), &avatar)))
    });
    c.bench_function(
        "animate json document (positions + to_json), typical sign",
        |b| b.iter(|| black_box(PositionsDocument::new(black_box(&animation), &avatar).to_json())),
    );
    c.bench_function("animate bvh, typical sign", |b| {
        b.iter(|| black_box(write_bvh(black_box(&animation), &avatar.skeleton)))
    });
}

criterion_group!(
    benches,
    bench,
    bench_place,
    bench_perform,
    bench_metrics_and_export
);
criterion_main!(benches);
