//! Every real sign we have, performed: the NGT lexicon (2,203 gestural signs) and the hearai
//! HamNoSys strings. No panic, no NaN, every frame's joints finite, output deterministic,
//! and the distribution of durations and warnings printed for the issue note
//! (`cargo test --test synth_perform_corpus -- --nocapture`).

mod perform_support;

use std::collections::BTreeMap;
use std::path::PathBuf;

use perform_support::*;
use signloom::avatar::Avatar;
use signloom::synth::Animation;
use signloom::synth::perform::{PerformOptions, Performer, SignInput};

fn hearai_signs() -> Vec<SignInput> {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/hearai/test_source.txt");
    let text = std::fs::read_to_string(path).expect("hearai corpus");
    text.lines()
        .filter_map(|line| {
            let fields: Vec<&str> = line.split(' ').collect();
            (fields.len() == 6).then(|| fields[5].to_string())
        })
        .filter_map(|hamnosys| {
            let parsed = signloom::notation::parse(&hamnosys);
            parsed.is_ok().then(|| {
                let (spec, _, spans) = signloom::phonology::lower_parsed_located("", &parsed);
                SignInput { spec, spans }
            })
        })
        .collect()
}

fn assert_finite(animation: &Animation, what: &str) {
    if let Some(problem) = non_finite(animation) {
        panic!("{what}: {problem}");
    }
}

struct Summary {
    signs: usize,
    lengths: Vec<f32>,
    warnings: BTreeMap<&'static str, usize>,
    unsupported: BTreeMap<String, usize>,
}

fn run(avatar: &Avatar, signs: &[SignInput], name: &str) -> Summary {
    let mut performer = Performer::new(avatar).unwrap();
    let options = PerformOptions {
        seed: 3,
        ..PerformOptions::default()
    };
    let mut summary = Summary {
        signs: 0,
        lengths: Vec::new(),
        warnings: BTreeMap::new(),
        unsupported: BTreeMap::new(),
    };
    for (i, sign) in signs.iter().enumerate() {
        let animation = performer.perform(std::slice::from_ref(sign), &options);
        assert_finite(&animation, &format!("{name} #{i} {}", sign.spec.gloss));
        summary.signs += 1;
        for timing in &animation.signs {
            summary.lengths.push(timing.end - timing.start);
        }
        for w in &animation.warnings {
            *summary.warnings.entry(w.kind.as_str()).or_default() += 1;
            if w.kind == signloom::synth::WarningKind::Unsupported {
                *summary.unsupported.entry(w.message.clone()).or_default() += 1;
            }
        }
    }
    summary
}

fn report(name: &str, mut summary: Summary) {
    summary.lengths.sort_by(f32::total_cmp);
    let n = summary.lengths.len().max(1);
    let at = |q: f32| {
        summary
            .lengths
            .get(((n - 1) as f32 * q) as usize)
            .copied()
            .unwrap_or(0.0)
    };
    eprintln!(
        "{name}: {} signs; sign length s: min {:.2} median {:.2} p90 {:.2} max {:.2}",
        summary.signs,
        at(0.0),
        at(0.5),
        at(0.9),
        at(1.0)
    );
    eprintln!("{name}: warnings by kind {:?}", summary.warnings);
    let mut unsupported: Vec<_> = summary.unsupported.into_iter().collect();
    unsupported.sort_by_key(|entry| std::cmp::Reverse(entry.1));
    for (message, count) in unsupported.iter().take(12) {
        eprintln!("{name}:   {count:5} × {message}");
    }
}

#[test]
fn every_ngt_sign_performs_without_panic_or_nan() {
    let signs = ngt_all();
    assert!(signs.len() >= 2203, "{} signs", signs.len());
    let summary = run(&avatars()[0], &signs, "ngt");
    report("ngt", summary);
}

#[test]
fn every_parsing_hearai_sign_performs_without_panic_or_nan_on_both_avatars() {
    let signs = hearai_signs();
    assert!(signs.len() > 150, "{} signs", signs.len());
    for avatar in avatars() {
        let summary = run(&avatar, &signs, &format!("hearai/{}", avatar.name));
        report(&format!("hearai/{}", avatar.name), summary);
    }
}

#[test]
fn a_whole_corpus_phrase_is_deterministic_for_a_seed() {
    let signs: Vec<SignInput> = hearai_signs().into_iter().take(12).collect();
    let avatar = &avatars()[0];
    let options = PerformOptions {
        seed: 11,
        ..PerformOptions::default()
    };
    let a = signloom::synth::perform::perform(avatar, &signs, &options);
    let b = signloom::synth::perform::perform(avatar, &signs, &options);
    assert_finite(&a, "phrase");
    assert_eq!(a.frames(), b.frames());
    assert_eq!(a.targets, b.targets);
    assert_eq!(a.signs.len(), 12);
}

/// Largest jump of an elbow between two frames beyond what its wrist moved (m), over the
/// animation: the swivel stays continuous when the elbow only moves with the wrist.
fn worst_elbow_jump(avatar: &Avatar, animation: &Animation) -> f32 {
    let joints: Vec<_> = ["r_elbow", "r_radiocarpal", "l_elbow", "l_radiocarpal"]
        .iter()
        .map(|n| avatar.skeleton.joint(n).unwrap())
        .collect();
    let positions: Vec<Vec<glam::Vec3>> = animation
        .frames()
        .iter()
        .map(|pose| {
            let world = avatar.skeleton.forward_kinematics(pose);
            joints.iter().map(|j| world.positions[j.0]).collect()
        })
        .collect();
    positions
        .windows(2)
        .flat_map(|w| {
            [(0, 1), (2, 3)].map(|(elbow, wrist)| {
                w[1][elbow].distance(w[0][elbow]) - w[1][wrist].distance(w[0][wrist])
            })
        })
        .fold(0.0, f32::max)
}

#[test]
fn elbows_move_continuously_through_real_signs() {
    let signs: Vec<SignInput> = hearai_signs().into_iter().step_by(4).collect();
    let avatar = &avatars()[0];
    let mut performer = Performer::new(avatar).unwrap();
    let options = PerformOptions {
        fps: 60.0,
        ambient: false,
        ..PerformOptions::default()
    };
    let mut jumps: Vec<(f32, usize)> = signs
        .iter()
        .enumerate()
        .map(|(i, sign)| {
            let animation = performer.perform(std::slice::from_ref(sign), &options);
            (worst_elbow_jump(avatar, &animation), i)
        })
        .collect();
    jumps.sort_by(|a, b| b.0.total_cmp(&a.0));
    eprintln!(
        "worst elbow jumps beyond the wrist's (mm, sign): {:?}",
        &jumps[..5.min(jumps.len())]
    );
    // Without the continuity layer the worst is 485 mm; what remains are branch changes of
    // the placement within a frame of a target moment, where exact placement wins. The worst
    // (127 mm: hearai `hamfist,hamextfingeru,hampalml,hamfingermidjoint`, the base hand's
    // elbow rising to reach its orientation in the last frame of its approach) is a known gap
    // (docs/synthesis.md §11): the bound keeps it from growing.
    assert!(
        jumps[0].0 < 0.13,
        "an elbow jumps {:.0} mm in one frame",
        jumps[0].0 * 1e3
    );
    let bad = jumps.iter().filter(|(j, _)| *j > 0.02).count();
    // Branch changes of the placement become cross-fades that must end before the next target
    // moment, so some are quick (≈ 3 cm per frame at 60 fps); a jump right before a target
    // moment is left as it is (the hand is placed exactly there), but never a throw.
    assert!(
        bad * 3 <= jumps.len(),
        "{bad} of {} signs jerk an elbow by more than 2 cm in one frame: {:?}",
        jumps.len(),
        &jumps[..5.min(jumps.len())]
    );
}

/// Worst excess of either elbow beyond the avatar's limits over an animation (rad), from the
/// performance report.
fn worst_elbow_excess(avatar: &Avatar, animation: &Animation) -> f32 {
    signloom::metrics::report(animation, avatar)
        .expect("a signing avatar")
        .limits
        .iter()
        .filter(|l| l.joint_name.ends_with("_elbow"))
        .map(|l| l.peak.summary.max)
        .fold(0.0, f32::max)
}

/// The elbow is a hinge with a twist, and stays one while the arm cross-fades between two
/// solutions. Slerping the forearm's world rotation took it off its hinge mid-movement: NGT
/// BELEEFD 43°, CIJFER 164° past the avatar's elbow limits, and 90 of every tenth NGT sign
/// (221) past the 2° gate; now none of them.
#[test]
fn elbows_stay_hinges_through_real_signs() {
    use signloom::metrics::report::tolerances::LIMIT_TOLERANCE;
    let avatar = &avatars()[0];
    let mut performer = Performer::new(avatar).unwrap();
    let options = PerformOptions {
        fps: 60.0,
        ..PerformOptions::default()
    };
    for gloss in ["BELEEFD", "CIJFER"] {
        let signs = ngt(gloss);
        let worst = worst_elbow_excess(avatar, &performer.perform(&signs, &options));
        assert!(
            worst <= LIMIT_TOLERANCE,
            "{gloss}: an elbow {:.1}° past its limits",
            worst.to_degrees()
        );
    }
    let sample: Vec<SignInput> = ngt_all().into_iter().step_by(10).collect();
    let over: Vec<(usize, f32)> = sample
        .iter()
        .enumerate()
        .map(|(i, sign)| {
            let animation = performer.perform(std::slice::from_ref(sign), &options);
            (i * 10, worst_elbow_excess(avatar, &animation).to_degrees())
        })
        .filter(|(_, excess)| *excess > LIMIT_TOLERANCE.to_degrees())
        .collect();
    eprintln!(
        "elbows past their limits: {} of {} NGT signs: {over:?}",
        over.len(),
        sample.len()
    );
    // A bridge (the hand part kept on its path) solves the arm afresh and so keeps the
    // hinge too; a few percent leaves room for the solver's own clamping at the range's end.
    assert!(
        over.len() * 50 <= sample.len(),
        "{} of {} NGT signs take an elbow past its limits: {over:?}",
        over.len(),
        sample.len()
    );
}

/// Largest turn of a hand (its wrist joint `name`) from one frame to the next (rad), and
/// the frame it starts from.
fn worst_turn(avatar: &Avatar, animation: &Animation, name: &str) -> (f32, usize) {
    let hand = avatar.skeleton.joint(name).unwrap();
    let turns: Vec<glam::Quat> = animation
        .frames()
        .iter()
        .map(|pose| avatar.skeleton.forward_kinematics(pose).orientations[hand.0])
        .collect();
    turns
        .windows(2)
        .enumerate()
        .map(|(i, w)| (w[1].angle_between(w[0]), i))
        .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
}

/// Largest turn of the right hand from one frame to the next (rad).
fn worst_hand_turn(avatar: &Avatar, animation: &Animation) -> (f32, usize) {
    worst_turn(avatar, animation, "r_radiocarpal")
}

/// A hand whose point solve switches between held wrist angles turns over a cross-fade, not
/// at once: at 60 fps NGT TECHNIEK's hand turned 162° from one frame to the next,
/// VERPLEEGKUNDIGE's 158°, YY-SP's 115°, because the continuity layer bridged only elbow
/// jumps (then 30°, 47°, 33°; now 30°, 43°, 38°, bounded at 45°).
#[test]
fn a_hand_does_not_flip_between_frames() {
    let avatar = &avatars()[0];
    let mut performer = Performer::new(avatar).unwrap();
    let options = PerformOptions {
        fps: 60.0,
        ..PerformOptions::default()
    };
    for gloss in ["TECHNIEK", "VERPLEEGKUNDIGE", "YY-SP"] {
        let signs = ngt(gloss);
        let (turn, frame) = worst_hand_turn(avatar, &performer.perform(&signs, &options));
        eprintln!(
            "{gloss}: worst turn {:.0}° at frame {frame}",
            turn.to_degrees()
        );
        assert!(
            turn < 45f32.to_radians(),
            "{gloss}: the hand turns {:.0}° between frames {frame} and {}",
            turn.to_degrees(),
            frame + 1
        );
    }
}

/// Every fifth NGT sign at 60 fps: how many turn a hand more than 20° from one frame to the
/// next, and the worst turn. Before the cross-fade kept its far ends' quaternion signs,
/// checked a bridge's hand turn and blended on from the arm last shown, 112 of the 441 signs
/// turned a hand more than 20° in a frame (97 the right hand), up to 177° (NGT
/// VERJAARDAGSFEEST half-way through a bridge, BROODTROMMEL 174°, UITBLAZEN 167°); now 96,
/// up to 126° (BELEEFD). What remains is mostly cross-fades that must end at a target moment
/// a few frames away (docs/synthesis.md §11).
#[test]
fn hands_turn_continuously_through_real_signs() {
    let avatar = &avatars()[0];
    let mut performer = Performer::new(avatar).unwrap();
    let options = PerformOptions {
        fps: 60.0,
        ..PerformOptions::default()
    };
    let sample: Vec<SignInput> = ngt_all().into_iter().step_by(5).collect();
    let mut turns: Vec<(f32, String)> = sample
        .iter()
        .map(|sign| {
            let animation = performer.perform(std::slice::from_ref(sign), &options);
            let turn = ["r_radiocarpal", "l_radiocarpal"]
                .map(|hand| worst_turn(avatar, &animation, hand).0)
                .into_iter()
                .fold(0.0, f32::max);
            (turn.to_degrees(), sign.spec.gloss.clone())
        })
        .collect();
    turns.sort_by(|a, b| b.0.total_cmp(&a.0));
    let over = turns.iter().filter(|(turn, _)| *turn > 20.0).count();
    eprintln!(
        "{over} of {} NGT signs turn a hand more than 20° in one frame; worst (°, sign): {:?}",
        turns.len(),
        &turns[..8.min(turns.len())]
    );
    // The bounds are the measured figures with a little room for changes elsewhere in the
    // placement: they keep the count and the worst turn from growing back.
    assert!(
        over <= 100,
        "{over} of {} NGT signs turn a hand more than 20° in one frame: {:?}",
        turns.len(),
        &turns[..8.min(turns.len())]
    );
    assert!(
        turns[0].0 < 130.0,
        "a hand turns {:.0}° in one frame ({})",
        turns[0].0,
        turns[0].1
    );
}
