//! Parse + validate throughput on the hearai strings (a realistic mix of clean and
//! ungrammatical signs, tests/corpora/hearai). Target: ≥ 70,000 signs/s on one core.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use signloom::notation::parse;
use std::hint::black_box;

/// HamNoSys strings of both corpus files (the sixth space-separated field).
fn corpus() -> Vec<String> {
    ["test_source.txt", "hamnosys_example.txt"]
        .iter()
        .flat_map(|file| {
            let path = format!("{}/tests/corpora/hearai/{file}", env!("CARGO_MANIFEST_DIR"));
            std::fs::read_to_string(path)
                .expect("corpus file")
                .lines()
                .filter_map(|l| l.splitn(6, ' ').nth(5).map(str::to_string))
                .collect::<Vec<_>>()
        })
        .collect()
}

fn parse_corpus(c: &mut Criterion) {
    let signs = corpus();
    let mut group = c.benchmark_group("notation");
    group.throughput(Throughput::Elements(signs.len() as u64));
    group.bench_function("parse+validate hearai", |b| {
        b.iter(|| {
            for sign in &signs {
                black_box(parse(black_box(sign)));
            }
        })
    });
    group.finish();
}

criterion_group!(benches, parse_corpus);
criterion_main!(benches);
