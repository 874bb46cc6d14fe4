//! Lowering real HamNoSys (the hearai test strings): every string that parses lowers to a
//! sign that survives writing as gestural SiGML and reading back unchanged.

use signloom::notation::parse;
use signloom::phonology::{SignSpec, lower_parsed};
use signloom::sigml::gestural::{read_sign, write_document};
use signloom::sigml::{Item, SignBody, read};
use std::path::PathBuf;

/// The hamnosys column of `NAME START END FLAG SPLIT HAMNOSYS` lines.
fn hearai_strings() -> Vec<(String, String)> {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/hearai/test_source.txt");
    let text = std::fs::read_to_string(path).expect("hearai corpus");
    text.lines()
        .filter_map(|line| {
            let fields: Vec<&str> = line.split(' ').collect();
            (fields.len() == 6).then(|| (fields[0].to_string(), fields[5].to_string()))
        })
        .collect()
}

fn reread(text: &str) -> SignSpec {
    let document = read(text).expect("written SiGML is well-formed");
    let element = document
        .items
        .iter()
        .find_map(|item| match item {
            Item::Sign(sign) => match &sign.body {
                SignBody::Gestural(element) => Some(element),
                _ => None,
            },
            _ => None,
        })
        .expect("one gestural sign");
    let (sign, diagnostics) = read_sign(element);
    assert!(
        diagnostics.is_empty(),
        "writer output must read back without remarks: {diagnostics:?}\n{text}"
    );
    sign
}

#[test]
fn every_parsing_hearai_sign_lowers_writes_and_reads_back_unchanged() {
    let strings = hearai_strings();
    assert!(strings.len() > 300, "{} lines", strings.len());
    let mut lowered = 0;
    for (name, hamnosys) in &strings {
        let parsed = parse(hamnosys);
        if !parsed.is_ok() {
            continue;
        }
        let (sign, _remarks) = lower_parsed(name, &parsed);
        let manual = sign
            .manual
            .as_ref()
            .expect("a parsed sign has a manual part");
        assert!(
            !manual.posture.hands.is_empty() || !manual.parts.is_empty(),
            "{name}: no hands lowered"
        );
        let written = write_document([&sign]);
        assert_eq!(reread(&written), sign, "{name} {hamnosys}\n{written}");
        lowered += 1;
    }
    eprintln!(
        "{lowered} of {} hearai strings parse and round-trip",
        strings.len()
    );
    assert!(lowered > strings.len() / 2, "only {lowered} lowered");
}
