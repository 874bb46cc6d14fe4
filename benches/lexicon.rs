//! Lexicon speed (issue 7 targets): import 10,000 signs (≤ 1 s), search a 100,000-entry
//! lexicon (≤ 10 ms per query, first page of 50 with the total count), open a 100,000-entry
//! lexicon (≤ 200 ms, including the integrity quick check).
//!
//! The signs are generated: glosses of two or three syllables from a fixed table (so prefixes
//! and substrings repeat as in real glosses), notation cycled from the 324 real hearai strings
//! in tests/corpora, tags from a small vocabulary, with a fixed-seed generator.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use signloom::lexicon::import::{Duplicates, IncomingSign};
use signloom::lexicon::{EntryData, Lexicon, NotationCriterion, Page, Query, Role};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

const SYLLABLES: &[&str] = &[
    "ba", "ko", "mi", "tur", "sen", "da", "lo", "ve", "rak", "ni", "pe", "sto", "ga", "hu", "il",
    "zan", "or", "fe", "ka", "mun", "te", "bri", "so", "ja",
];
const TAGS: &[&str] = &[
    "family", "food", "colour", "number", "time", "place", "verb", "school",
];
const IMPORT_SIGNS: usize = 10_000;
const BIG_LEXICON: usize = 100_000;
const RESULTS_PAGE: usize = 50;

/// xorshift64*: deterministic, good enough to spread glosses.
struct Generator(u64);

impl Generator {
    fn next(&mut self) -> usize {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 33) as usize
    }
}

fn real_notations() -> Vec<String> {
    std::fs::read_to_string("tests/corpora/hearai/test_source.txt")
        .unwrap()
        .lines()
        .filter_map(|line| line.split(' ').next_back().map(str::to_string))
        .filter(|notation| !notation.is_empty())
        .collect()
}

fn signs(count: usize, seed: u64) -> Vec<IncomingSign> {
    let notations = real_notations();
    let mut random = Generator(seed);
    (0..count)
        .map(|i| {
            let syllables = 2 + random.next() % 2;
            let gloss: String = (0..syllables)
                .map(|_| SYLLABLES[random.next() % SYLLABLES.len()].to_uppercase())
                .collect();
            IncomingSign {
                data: EntryData {
                    tags: vec![TAGS[random.next() % TAGS.len()].to_string()],
                    notes: format!("generated sign {i} for the benchmark"),
                    ..EntryData::new(
                        format!("{gloss}-{i}"),
                        notations[random.next() % notations.len()].clone(),
                    )
                },
                location: format!("sign {i}"),
            }
        })
        .collect()
}

fn build_big_lexicon(path: &Path) {
    let mut lexicon = Lexicon::open_or_create(path).unwrap();
    for chunk in 0..BIG_LEXICON / IMPORT_SIGNS {
        lexicon
            .import_signs(
                signs(IMPORT_SIGNS, 7 + chunk as u64),
                Duplicates::Keep,
                &mut |_| {},
            )
            .unwrap();
    }
}

fn import(c: &mut Criterion) {
    let mut group = c.benchmark_group("lexicon");
    group.sample_size(10);
    group.bench_function("import 10,000 signs", |b| {
        b.iter_batched(
            || {
                let dir = tempfile::tempdir().unwrap();
                let lexicon = Lexicon::open_or_create(dir.path().join("import.sqlite")).unwrap();
                (dir, lexicon, signs(IMPORT_SIGNS, 1))
            },
            |(dir, mut lexicon, signs)| {
                lexicon
                    .import_signs(signs, Duplicates::Skip, &mut |_| {})
                    .unwrap();
                (dir, lexicon)
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

fn big(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.sqlite");
    build_big_lexicon(&path);
    let lexicon = Lexicon::open(&path).unwrap();
    assert_eq!(lexicon.count().unwrap(), BIG_LEXICON);
    let notation = real_notations()[100].clone();
    let sequence: String = notation.chars().skip(1).take(3).collect();
    let queries: Vec<(&str, Query)> = vec![
        ("search text 1 char", Query::text("k")),
        ("search text 2 chars", Query::text("ko")),
        ("search text prefix", Query::text("kotur")),
        ("search text substring", Query::text("urse")),
        ("search tag", Query::text("colour")),
        (
            "search handshape",
            Query {
                filters: vec![
                    NotationCriterion::uses_named(Role::Handshape, "hamflathand").unwrap(),
                ],
                ..Query::default()
            },
        ),
        (
            "search handshape + location",
            Query::parse("handshape:hamfist location:hamhead").unwrap(),
        ),
        ("search notation sequence", Query::parse(&sequence).unwrap()),
        ("list first page", Query::default()),
    ];
    let mut group = c.benchmark_group("lexicon 100k");
    for (name, query) in &queries {
        let results = lexicon.search(query, Page::first(RESULTS_PAGE)).unwrap();
        eprintln!("{name}: {} matches", results.total);
        group.bench_function(*name, |b| {
            b.iter(|| black_box(lexicon.search(query, Page::first(RESULTS_PAGE)).unwrap()))
        });
    }
    drop(lexicon);
    group.sample_size(20);
    group.bench_function("open", |b| {
        b.iter(|| black_box(Lexicon::open(&path).unwrap()))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(3));
    targets = import, big
}
criterion_main!(benches);
