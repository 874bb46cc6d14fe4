//! Property tests: the parser never panics, never loses a symbol, and accepted signs survive
//! print → parse unchanged; on random strings over the HamNoSys alphabet and on mutations of
//! real corpus strings.

use proptest::prelude::*;
use signloom::notation::{parse, print, symbols};

/// Every symbol of the table plus two characters that are not HamNoSys.
fn alphabet() -> Vec<char> {
    let mut chars: Vec<char> = symbols::all().iter().map(|s| s.code).collect();
    chars.extend(['A', '\u{E0FF}']);
    chars
}

/// Real strings to mutate.
fn corpus() -> Vec<Vec<char>> {
    let path = format!(
        "{}/tests/corpora/hearai/hamnosys_example.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| l.splitn(6, ' ').nth(5))
        .map(|s| s.chars().collect())
        .collect()
}

/// One edit of a string.
#[derive(Clone, Debug)]
enum Mutation {
    Insert(usize, char),
    Delete(usize),
    Swap(usize, usize),
}

fn apply(mut text: Vec<char>, mutations: &[Mutation]) -> String {
    for m in mutations {
        let len = text.len();
        match *m {
            Mutation::Insert(at, c) => text.insert(at % (len + 1), c),
            Mutation::Delete(at) if len > 0 => {
                text.remove(at % len);
            }
            Mutation::Swap(a, b) if len > 0 => text.swap(a % len, b % len),
            _ => {}
        }
    }
    text.into_iter().collect()
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let alphabet = alphabet();
    prop_oneof![
        (any::<usize>(), proptest::sample::select(alphabet))
            .prop_map(|(a, c)| Mutation::Insert(a, c)),
        any::<usize>().prop_map(Mutation::Delete),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
    ]
}

/// The parse invariants every input must satisfy.
fn check(text: &str) -> Result<(), TestCaseError> {
    let parsed = parse(text);
    let length = text.chars().count();
    prop_assert_eq!(print(&parsed), text);
    for d in &parsed.diagnostics {
        prop_assert!(d.span.start <= d.span.end && d.span.end <= length, "{}", d);
    }
    if parsed.is_ok() {
        let again = parse(&print(&parsed));
        prop_assert_eq!(again.signs, parsed.signs);
    } else {
        prop_assert!(parsed.diagnostics.iter().any(|d| d.is_error()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn random_symbol_strings(text in proptest::collection::vec(proptest::sample::select(alphabet()), 0..40)) {
        check(&text.into_iter().collect::<String>())?;
    }

    #[test]
    fn mutated_corpus_strings(
        index in 0usize..15,
        mutations in proptest::collection::vec(mutation(), 1..4),
    ) {
        let corpus = corpus();
        let original = corpus[index % corpus.len()].clone();
        check(&apply(original, &mutations))?;
    }
}
