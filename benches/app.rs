//! The editor's work per keystroke: a symbol inserted into a typical sign (the HearAI
//! "autobus", 10 symbols) until the UI state is ready — the edit recorded for undo, the sign
//! re-parsed and lowered to its gestural form — and what each frame derives from it for the
//! SiGML tree (the `hns_sign` and `hamgestural_sign` elements).

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use signloom::app::{Session, SignDocument};
use signloom::phonology::SignSpec;
use std::hint::black_box;

fn autobus() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/hearai/hamnosys_example.txt"
    );
    std::fs::read_to_string(path)
        .expect("the HearAI corpus")
        .lines()
        .map(|line| line.split_whitespace().collect::<Vec<_>>())
        .find(|fields| fields.get(4) == Some(&"autobus"))
        .map(|fields| fields[5].to_owned())
        .expect("autobus is in the corpus")
}

fn keystroke(c: &mut Criterion) {
    let text = autobus();
    let sign = SignDocument::new("autobus".into(), text.clone());
    c.bench_function("keystroke: insert a symbol, re-parse, lower", |b| {
        b.iter_batched(
            || sign.clone(),
            |mut sign| {
                sign.replace_selection("\u{E0C6}");
                black_box(sign)
            },
            BatchSize::SmallInput,
        )
    });
    let mut edited = sign.clone();
    edited.replace_selection("\u{E0C6}");
    c.bench_function("undo: revert an insertion, re-parse, lower", |b| {
        b.iter_batched(
            || edited.clone(),
            |mut sign| {
                sign.undo();
                black_box(sign)
            },
            BatchSize::SmallInput,
        )
    });
    let session = Session::from_text(&format!("autobus\t{text}\n"), None);
    c.bench_function("frame: hns_sign and hamgestural_sign trees", |b| {
        b.iter(|| {
            let hns = signloom::sigml::write::hns_element(&session.current_hns());
            let doc = session.current();
            let gestural = signloom::sigml::gestural::write_sign(&SignSpec {
                gloss: doc.gloss().to_owned(),
                ..doc.analysis().gestural().0.clone()
            });
            black_box((hns, gestural))
        })
    });
}

criterion_group!(benches, keystroke);
criterion_main!(benches);
