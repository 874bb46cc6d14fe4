//! Property tests of the performer on what a transcriber types: real hearai strings with
//! symbols swapped for others of the same class (another handshape, location, movement…),
//! symbols repeated or dropped, performed on both avatars at random frame rates, speeds,
//! dominant hands, in sequences of one to three signs. Whatever parses must perform without
//! a panic or a NaN, within the timing the sign reports, and every warning must point into
//! the sign it is about.

mod perform_support;

use std::sync::OnceLock;

use perform_support::{avatars, non_finite};
use proptest::prelude::*;
use signloom::avatar::Avatar;
use signloom::notation::symbols::Category;
use signloom::notation::{parse, symbols};
use signloom::phonology::lower_parsed_located;
use signloom::synth::Side;
use signloom::synth::perform::{PerformOptions, Performer, SignInput};

/// The hearai strings that parse, as symbol sequences.
fn corpus() -> &'static [Vec<char>] {
    static CORPUS: OnceLock<Vec<Vec<char>>> = OnceLock::new();
    CORPUS.get_or_init(|| {
        let path = format!(
            "{}/tests/corpora/hearai/test_source.txt",
            env!("CARGO_MANIFEST_DIR")
        );
        std::fs::read_to_string(path)
            .expect("hearai corpus")
            .lines()
            .filter_map(|line| line.split(' ').nth(5))
            .filter(|text| parse(text).is_ok())
            .map(|text| text.chars().collect())
            .collect()
    })
}

fn performers() -> &'static [Avatar] {
    static AVATARS: OnceLock<Vec<Avatar>> = OnceLock::new();
    AVATARS.get_or_init(avatars)
}

/// The symbols of `category`, to substitute one for another.
fn of_category(category: Category) -> Vec<char> {
    symbols::all()
        .iter()
        .filter(|s| s.category == category)
        .map(|s| s.code)
        .collect()
}

/// One edit a transcriber might make.
#[derive(Clone, Debug)]
enum Edit {
    /// The symbol at this position replaced by the n-th symbol of its own class.
    Substitute(usize, usize),
    /// The symbol at this position typed twice.
    Repeat(usize),
    /// The symbol at this position deleted.
    Delete(usize),
}

/// `text` with `edit` made, if there is a symbol to edit.
fn edited(text: &[char], edit: &Edit) -> Vec<char> {
    let mut text = text.to_vec();
    let len = text.len();
    if len == 0 {
        return text;
    }
    match *edit {
        Edit::Substitute(at, n) => {
            let at = at % len;
            if let Some(symbol) = symbols::by_char(text[at]) {
                let class = of_category(symbol.category);
                text[at] = class[n % class.len()];
            }
        }
        Edit::Repeat(at) => {
            let c = text[at % len];
            text.insert(at % len, c);
        }
        Edit::Delete(at) => {
            text.remove(at % len);
        }
    }
    text
}

/// `text` with each of `edits` that leaves it parsing (as the editor re-synthesizes only
/// what parses, keeping the last good animation otherwise).
fn apply(text: &[char], edits: &[Edit]) -> String {
    let mut text = text.to_vec();
    for edit in edits {
        let candidate = edited(&text, edit);
        if parse(&candidate.iter().collect::<String>()).is_ok() {
            text = candidate;
        }
    }
    text.into_iter().collect()
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        6 => (any::<usize>(), any::<usize>()).prop_map(|(a, n)| Edit::Substitute(a, n)),
        1 => any::<usize>().prop_map(Edit::Repeat),
        1 => any::<usize>().prop_map(Edit::Delete),
    ]
}

/// One sign to perform: a corpus string with edits.
fn sign() -> impl Strategy<Value = (usize, Vec<Edit>)> {
    (any::<usize>(), proptest::collection::vec(edit(), 1..4))
}

/// Perform `texts` (each a sign that parses) and check the invariants.
fn check(texts: &[String], options: &PerformOptions) -> Result<(), TestCaseError> {
    let inputs: Vec<SignInput> = texts
        .iter()
        .map(|text| {
            let (spec, _, spans) = lower_parsed_located("SIGN", &parse(text));
            SignInput { spec, spans }
        })
        .collect();
    for avatar in performers() {
        let mut performer = Performer::new(avatar).expect("built-in avatars perform");
        let animation = performer.perform(&inputs, options);
        let duration = animation.duration();
        prop_assert!(
            duration.is_finite() && duration >= 0.0,
            "duration {duration}"
        );
        let problem = non_finite(&animation);
        prop_assert!(problem.is_none(), "{problem:?}");
        prop_assert_eq!(animation.signs.len(), inputs.len());
        for timing in &animation.signs {
            prop_assert!(
                timing.start.is_finite() && timing.start <= timing.end + 1e-6,
                "{timing:?}"
            );
            prop_assert!(timing.end <= duration + 1e-3, "{timing:?} past {duration}");
        }
        for warning in &animation.warnings {
            prop_assert!(warning.sign < inputs.len(), "{warning:?}");
            if let Some(span) = warning.span {
                let length = texts[warning.sign].chars().count();
                prop_assert!(
                    span.start <= span.end && span.end <= length,
                    "{warning:?} outside {length} symbols"
                );
            }
            if let Some(t) = warning.time {
                prop_assert!(t.is_finite() && t <= duration + 1e-3, "{warning:?}");
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn edited_real_signs_perform_without_panic_or_nan(
        signs in proptest::collection::vec(sign(), 1..4),
        fps in 10.0f32..90.0,
        speed in 0.25f32..2.0,
        left_handed in any::<bool>(),
        ambient in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let corpus = corpus();
        let texts: Vec<String> = signs
            .iter()
            .map(|(index, edits)| apply(&corpus[index % corpus.len()], edits))
            .collect();
        let options = PerformOptions {
            fps,
            speed,
            ambient,
            seed,
            dominant: if left_handed { Side::Left } else { Side::Right },
        };
        check(&texts, &options)?;
    }
}

/// The edits keep enough signs parsable for the property above to test something: of 200
/// single substitutions, most still parse (and those that do differ from the original).
#[test]
fn most_class_preserving_substitutions_still_parse() {
    let corpus = corpus();
    assert!(
        corpus.len() > 200,
        "{} parsing hearai strings",
        corpus.len()
    );
    let changed = (0..200)
        .filter(|&k| {
            let original = &corpus[k * 7 % corpus.len()];
            let text = apply(original, &[Edit::Substitute(k * 13, k * 31)]);
            text != original.iter().collect::<String>()
        })
        .count();
    assert!(changed > 100, "{changed} of 200 substitutions kept");
}
