//! Lowering HamNoSys to the sign model and writing it as gestural SiGML, on the real hearai
//! strings (the editor re-runs this on every edit; target ≥ 50,000 signs/s).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use signloom::notation::{Parsed, parse};
use signloom::phonology::lower_parsed;
use signloom::sigml::gestural::{read_sign, write_sign};
use signloom::sigml::tree::{self, Document};
use std::hint::black_box;

fn hearai_parsed() -> Vec<Parsed> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/hearai/test_source.txt"
    );
    std::fs::read_to_string(path)
        .expect("hearai corpus")
        .lines()
        .filter_map(|line| line.split(' ').nth(5).map(parse))
        .filter(Parsed::is_ok)
        .collect()
}

fn lower_and_write(c: &mut Criterion) {
    let signs = hearai_parsed();
    let mut group = c.benchmark_group("phonology");
    group.throughput(Throughput::Elements(signs.len() as u64));
    group.bench_function("lower", |b| {
        b.iter(|| {
            for parsed in &signs {
                black_box(lower_parsed("G", black_box(parsed)));
            }
        })
    });
    group.bench_function("lower_and_write_gestural", |b| {
        b.iter(|| {
            for parsed in &signs {
                let (spec, _) = lower_parsed("G", black_box(parsed));
                let text = tree::write(&Document {
                    doctype: None,
                    before_root: Vec::new(),
                    root: write_sign(&spec),
                    after_root: Vec::new(),
                });
                black_box(text);
            }
        })
    });
    let elements: Vec<_> = signs
        .iter()
        .map(|parsed| write_sign(&lower_parsed("G", parsed).0))
        .collect();
    group.bench_function("read_gestural", |b| {
        b.iter(|| {
            for element in &elements {
                black_box(read_sign(black_box(element)));
            }
        })
    });
    group.finish();
}

criterion_group!(benches, lower_and_write);
criterion_main!(benches);
