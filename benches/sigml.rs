//! SiGML read and write throughput (MB/s) on a realistic lexicon document: many `hns_sign`s of
//! typical length, a third with non-manuals, and some gestural signs kept as trees.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use signloom::sigml::{self, HnsSign, diagnose};
use std::hint::black_box;

/// Signs in the benchmark document: the size of a small published lexicon (the NGT set has
/// 2,203 signs, the hearai test set 323).
const SIGNS: usize = 2000;

/// Every how many signs a gestural sign is inserted (real mixed files have a few).
const GESTURAL_EVERY: usize = 10;

/// Typical HamNoSys signs as symbol names: one- and two-handed, with symmetry, movements,
/// repetitions, brackets and contact, 5 to 20 symbols long.
const SIGNS_AS_NAMES: &[&str] = &[
    "hamflathand,hamextfingeru,hampalml,hamchest,hammoveo",
    "hamsymmlr,hamflathand,hamthumboutmod,hamextfingerol,hampalmd,hamshoulders,hamclose,hamparbegin,hammoveo,hamreplace,hamextfingeru,hamparend",
    "hamfinger2,hamthumbacrossmod,hamextfingeru,hampalmul,hamforehead,hamtouch,hammovedo,hamrepeatfromstart",
    "hamceeall,hamextfingeror,hampalml,hamchin,hamclose,hamcircleo,hamrepeatcontinue",
    "hamfist,hamextfingero,hampalmd,hamneutralspace,hammoved,hamsmallmod,hamrepeatfromstart",
    "hamsymmpar,hamfinger23spread,hamfingerbendmod,hamextfingeru,hampalmul,hamlrbeside,hamshoulders,hammover,hamarcu,hamfingerplay",
    "hamfinger2,hamextfingeru,hampalmr,hamnose,hamtouch,hamseqbegin,hammoveo,hammoveu,hamseqend",
    "hamflathand,hamextfingero,hampalmd,hamplus,hampinch12,hamextfingerol,hampalmr,hambetween,hampalmu,hamstomach,hammoveo,hamwavy",
];

fn document() -> String {
    let gestural = sigml::read(
        r#"<sigml><hamgestural_sign gloss="EENENTWINTIG_21"><sign_nonmanual><mouthing_tier><mouth_picture picture="en@ntvInt@x"/></mouthing_tier></sign_nonmanual><sign_manual><handconfig handshape="finger2" thumbpos="across"/><handconfig extfidir="u"/><handconfig palmor="u"/><location_bodyarm location="shoulders" second_location="shoulders" second_side="right_at"/><tgt_motion><changeposture/><handconfig handshape="finger23spread" thumbpos="across"/><handconfig extfidir="ul" palmor="l"/></tgt_motion><par_motion><directedmotion direction="r"/><tgt_motion><changeposture/><handconfig extfidir="or"/></tgt_motion></par_motion></sign_manual></hamgestural_sign></sigml>"#,
    )
    .expect("gestural sample reads");
    let gestural_item = gestural.items[0].clone();
    let mut document = sigml::document_of((0..SIGNS).map(|i| {
        let names = SIGNS_AS_NAMES[i % SIGNS_AS_NAMES.len()];
        let read = signloom::notation::names::from_names(names);
        assert!(read.diagnostics.is_empty(), "{names}: {:?}", read.diagnostics);
        let text = read.text;
        let mut sign = HnsSign::from_text(format!("GLOSS_{i}"), &text);
        sign.sign_language = Some("dgs".to_string());
        if i % 3 == 0 {
            let nonmanual = sigml::tree::read(
                r#"<hamnosys_nonmanual><hnm_mouthpicture picture="vEkom"/><hnm_eyebrows tag="RB"/></hamnosys_nonmanual>"#,
            )
            .expect("non-manual sample reads")
            .root;
            sign.nonmanual = Some(nonmanual);
        }
        sign
    }));
    for at in (0..SIGNS).step_by(GESTURAL_EVERY).rev() {
        document.items.insert(at, gestural_item.clone());
    }
    sigml::write(&document)
}

fn benchmarks(c: &mut Criterion) {
    let source = document();
    let parsed = sigml::read(&source).expect("benchmark document reads");
    let mut group = c.benchmark_group("sigml");
    group.throughput(Throughput::Bytes(source.len() as u64));
    group.bench_function("read", |b| b.iter(|| sigml::read(black_box(&source))));
    group.bench_function("write", |b| b.iter(|| sigml::write(black_box(&parsed))));
    group.bench_function("read+diagnose", |b| {
        b.iter(|| {
            let document = sigml::read(black_box(&source)).expect("reads");
            document
                .signs()
                .map(|sign| diagnose(sign).diagnostics.len())
                .sum::<usize>()
        })
    });
    group.finish();
}

criterion_group!(benches, benchmarks);
criterion_main!(benches);
