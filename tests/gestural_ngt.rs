//! The NGT lexicon (2,203 real gestural SiGML signs): every sign reads without error, and
//! reading, writing and reading again gives the same sign model.

use signloom::phonology::SignSpec;
use signloom::sigml::gestural::{GesturalDiagnostic, IssueKind, read_sign, write_document};
use signloom::sigml::{SignBody, read};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Number of signs in the corpus (tests/corpora/ngt-gestural/PROVENANCE.md).
const NGT_SIGNS: usize = 2203;

fn corpus_files() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/ngt-gestural");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("corpus directory")
        .map(|entry| entry.expect("directory entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "sigml"))
        .collect();
    files.sort();
    files
}

/// Every gestural sign of a SiGML text, read into the model.
fn gestural_signs(text: &str) -> Vec<(SignSpec, Vec<GesturalDiagnostic>)> {
    let document = read(text).expect("well-formed SiGML");
    document
        .items
        .iter()
        .filter_map(|item| match item {
            signloom::sigml::Item::Sign(sign) => match &sign.body {
                SignBody::Gestural(element) => Some(read_sign(element)),
                _ => None,
            },
            _ => None,
        })
        .collect()
}

#[test]
fn every_ngt_sign_reads_without_error_and_round_trips() {
    let files = corpus_files();
    let mut signs = 0;
    let mut warnings: BTreeMap<IssueKind, usize> = BTreeMap::new();
    for path in &files {
        let text = std::fs::read_to_string(path).expect("readable file");
        for (sign, diagnostics) in gestural_signs(&text) {
            signs += 1;
            let errors: Vec<&GesturalDiagnostic> =
                diagnostics.iter().filter(|d| d.is_error()).collect();
            assert!(errors.is_empty(), "{}: {errors:?}", path.display());
            for diagnostic in &diagnostics {
                *warnings.entry(diagnostic.kind).or_default() += 1;
                if std::env::var("SHOWW").is_ok() {
                    eprintln!("W {} {}", path.display(), diagnostic);
                }
            }
            let written = write_document([&sign]);
            let reread = gestural_signs(&written);
            assert_eq!(reread.len(), 1, "{}", path.display());
            assert_eq!(
                reread[0].0,
                sign,
                "{}: round trip changed the sign",
                path.display()
            );
            let rewritten = write_document([&reread[0].0]);
            assert_eq!(
                rewritten,
                written,
                "{}: writing is not stable",
                path.display()
            );
        }
    }
    assert_eq!(signs, NGT_SIGNS);
    eprintln!("NGT warnings by kind: {warnings:?}");
    // The lexicon's quirks, counted (docs/phonology.md lists what each one is).
    let expected = BTreeMap::from([
        (IssueKind::UnknownAttribute, 10),
        (IssueKind::InvalidValue, 7),
        (IssueKind::NonstandardSpelling, 55),
        (IssueKind::UnexpectedElement, 79),
        (IssueKind::Missing, 6),
        (IssueKind::UnexpectedText, 1),
    ]);
    assert_eq!(warnings, expected);
}

fn corpus_sign(name: &str) -> (SignSpec, Vec<GesturalDiagnostic>) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpora/ngt-gestural")
        .join(name);
    let text = std::fs::read_to_string(path).expect("readable file");
    gestural_signs(&text).remove(0)
}

#[test]
fn player_extensions_are_reported_and_written_back() {
    // A body movement with amount= (not in the DTD) keeps it on write.
    let files = corpus_files();
    let with_amount = files
        .iter()
        .find(|path| {
            std::fs::read_to_string(path)
                .unwrap()
                .contains("<body_movement movement=\"TR\" amount=")
        })
        .expect("a sign with body_movement amount=");
    let name = with_amount.file_name().unwrap().to_str().unwrap();
    let (sign, diagnostics) = corpus_sign(name);
    assert!(
        diagnostics
            .iter()
            .any(|d| d.kind == IssueKind::UnknownAttribute && d.message.contains("amount"))
    );
    let written = write_document([&sign]);
    assert!(written.contains("amount=\""), "{written}");
}

#[test]
fn eye_gaze_movement_is_read_as_direction_and_no_motion_as_nomotion() {
    let (sign, diagnostics) = corpus_sign("AUTOMATISCHE.sigml");
    assert!(
        diagnostics
            .iter()
            .any(|d| d.kind == IssueKind::NonstandardSpelling)
    );
    let written = write_document([&sign]);
    assert!(
        written.contains("<nomotion/>") && !written.contains("no_motion"),
        "{written}"
    );

    let files = corpus_files();
    let gaze = files
        .iter()
        .find(|path| {
            std::fs::read_to_string(path)
                .unwrap()
                .contains("<eye_gaze movement=\"DN\"")
        })
        .expect("a sign with eye_gaze movement=");
    let (sign, _) = corpus_sign(gaze.file_name().unwrap().to_str().unwrap());
    let written = write_document([&sign]);
    assert!(written.contains("<eye_gaze direction=\"DN\""), "{written}");
}

#[test]
fn unreadable_values_are_kept_verbatim() {
    let files = corpus_files();
    let odd = files
        .iter()
        .find(|path| {
            std::fs::read_to_string(path)
                .unwrap()
                .contains("extfidir=\"uuo\"")
        })
        .expect("a sign with extfidir=uuo");
    let (sign, diagnostics) = corpus_sign(odd.file_name().unwrap().to_str().unwrap());
    assert!(
        diagnostics
            .iter()
            .any(|d| d.kind == IssueKind::InvalidValue)
    );
    assert!(write_document([&sign]).contains("extfidir=\"uuo\""));
}
