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

fn ngt_signs() -> Vec<SignInput> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/ngt-gestural");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("corpus directory")
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "sigml"))
        .collect();
    files.sort();
    files
        .iter()
        .flat_map(|path| gestural(&std::fs::read_to_string(path).expect("readable")))
        .map(SignInput::unlocated)
        .collect()
}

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
    for (i, pose) in animation.frames().iter().enumerate() {
        assert!(pose.root_position.is_finite(), "{what}: frame {i} root");
        for q in pose.rotations() {
            assert!(
                q.is_finite() && (q.length() - 1.0).abs() < 1e-3,
                "{what}: frame {i}: {q}"
            );
        }
    }
    for m in &animation.targets {
        assert!(
            m.position.is_finite() && m.time.is_finite(),
            "{what}: mark {m:?}"
        );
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
    let signs = ngt_signs();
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
