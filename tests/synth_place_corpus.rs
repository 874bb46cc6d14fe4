//! The initial posture of every real sign we have (the NGT gestural lexicon and the hearai
//! HamNoSys strings) resolved and posed on both built-in avatars: no panic, no NaN, and a
//! count of what the placement had to report (`--nocapture` prints the table).

mod perform_support;
use perform_support::{avatars, ngt_all};
use signloom::avatar::{Avatar, Pose};
use signloom::notation::parse;
use signloom::phonology::{Manual, SignSpec, lower_parsed};
use signloom::synth::Side;
use signloom::synth::place::{Placer, ResolvedPosture};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn corpus(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpora")
        .join(name)
}

fn ngt_signs() -> Vec<SignSpec> {
    ngt_all().into_iter().map(|sign| sign.spec).collect()
}

fn hearai_signs() -> Vec<SignSpec> {
    let text = std::fs::read_to_string(corpus("hearai/test_source.txt")).expect("hearai corpus");
    text.lines()
        .filter_map(|line| {
            let fields: Vec<&str> = line.split(' ').collect();
            (fields.len() == 6).then(|| (fields[0], fields[5]))
        })
        .filter_map(|(name, hamnosys)| {
            let parsed = parse(hamnosys);
            parsed.is_ok().then(|| lower_parsed(name, &parsed).0)
        })
        .collect()
}

/// The first manual part that has a posture (compounds start with their first part).
fn first_manual(manual: &Manual) -> &Manual {
    match manual.parts.first() {
        Some(part) => first_manual(part),
        None => manual,
    }
}

fn all_finite(resolved: &ResolvedPosture, pose: &Pose) -> bool {
    resolved.hands().all(|hand| {
        hand.target.is_finite()
            && hand.rotation.is_finite()
            && hand.hand_point.is_finite()
            && hand.arm.wrist.is_finite()
            && hand.arm.hand_rotation.is_finite()
    }) && pose.rotations().iter().all(|q| q.is_finite())
}

fn run(name: &str, signs: &[SignSpec], avatars: &[Avatar]) -> usize {
    let mut counts: BTreeMap<(&str, &'static str), usize> = BTreeMap::new();
    let mut signs_with: BTreeMap<(&str, &'static str), usize> = BTreeMap::new();
    let mut resolved_count = 0;
    // Orientation miss of every placed hand, in degrees: ≤ 1, ≤ 10, ≤ 22.5, ≤ 45, more.
    let mut misses = [0usize; 5];
    for avatar in avatars {
        let mut placer = Placer::new(avatar, Side::Right).expect("rig");
        for sign in signs {
            let Some(manual) = sign.manual.as_ref() else {
                continue;
            };
            let manual = first_manual(manual);
            let resolved = placer.resolve(avatar, None, &manual.posture, &manual.flags);
            let mut pose = Pose::rest(&avatar.skeleton);
            let write = placer.write_pose(avatar, &resolved, &mut pose);
            assert!(write.is_empty(), "{}: {write:?}", sign.gloss);
            assert!(
                all_finite(&resolved, &pose),
                "{} on {}: not finite",
                sign.gloss,
                avatar.name
            );
            resolved_count += 1;
            for hand in resolved.hands() {
                let miss = hand
                    .arm
                    .hand_rotation
                    .angle_between(hand.rotation)
                    .to_degrees();
                let bucket = [1.0, 10.0, 22.5, 45.0]
                    .iter()
                    .position(|limit| miss <= *limit)
                    .unwrap_or(4);
                misses[bucket] += 1;
                if bucket == 4 && std::env::var("SHOW_BIG").is_ok() {
                    eprintln!(
                        "BIG {:?} {:?} {:?} {:?} {}",
                        hand.side,
                        hand.config.ext_finger_dir.map(|d| d.as_sigml()),
                        hand.config.palm_dir.map(|d| d.as_sigml()),
                        hand.config.handshape,
                        hand.label
                    );
                }
            }
            let mut kinds: Vec<&'static str> =
                resolved.warnings.iter().map(|w| w.kind.as_str()).collect();
            for kind in &kinds {
                *counts.entry((avatar.name.as_str(), kind)).or_default() += 1;
            }
            kinds.sort();
            kinds.dedup();
            for kind in kinds {
                *signs_with.entry((avatar.name.as_str(), kind)).or_default() += 1;
            }
            if std::env::var("SHOW_PLACE")
                .is_ok_and(|v| resolved.warnings.iter().any(|w| w.kind.as_str() == v))
            {
                for w in &resolved.warnings {
                    eprintln!("{} | {} | {}", sign.gloss, w.kind.as_str(), w.message);
                }
            }
        }
        eprintln!(
            "{name} on {}: {} shapes cached",
            avatar.name,
            placer.cached_shapes()
        );
    }
    eprintln!("{name}: {} postures resolved", resolved_count);
    eprintln!(
        "{name}: hand orientation miss ≤1° {} | ≤10° {} | ≤22.5° {} | ≤45° {} | >45° {}",
        misses[0], misses[1], misses[2], misses[3], misses[4]
    );
    eprintln!("| corpus | avatar | warning kind | warnings | signs with it |");
    eprintln!("|---|---|---|---|---|");
    for ((avatar, kind), n) in &counts {
        eprintln!(
            "| {name} | {avatar} | {kind} | {n} | {} |",
            signs_with[&(*avatar, *kind)]
        );
    }
    resolved_count
}

#[test]
fn every_ngt_initial_posture_resolves_on_both_avatars() {
    let signs = ngt_signs();
    assert_eq!(signs.len(), 2203);
    let resolved = run("ngt", &signs, &avatars());
    assert!(resolved >= 2 * 2200, "{resolved}");
}

#[test]
fn every_hearai_initial_posture_resolves_on_both_avatars() {
    let signs = hearai_signs();
    assert!(signs.len() > 250, "{}", signs.len());
    let resolved = run("hearai", &signs, &avatars());
    assert_eq!(resolved, 2 * signs.len());
}
