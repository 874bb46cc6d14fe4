//! Real data through the real binary: the hearai HamNoSys strings as HNS-SiGML and as text,
//! and the NGT gestural lexicon through `convert --to hns`.
//!
//! The corpora live in `tests/corpora/` (copied there, with their licences, by the notation
//! and phonology work); the SiGML fixtures are generated from them here, at test time.

mod common;

use common::{element_names, json_lines, signloom_in};
use signloom::sigml::{self, Element, Node, Position, SignBody, tree};
use std::path::{Path, PathBuf};

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpora")
        .join(name)
}

/// (gloss, HamNoSys) of every line of the hearai files: `test_source.txt` is
/// `NAME START END FLAG SPLIT HAMNOSYS`, `hamnosys_example.txt` is `ID START END N GLOSS
/// HAMNOSYS`; the HamNoSys string is the last space-separated field.
fn hearai_signs() -> Vec<(String, String)> {
    let mut signs = Vec::new();
    for (file, gloss_field) in [("test_source.txt", 0), ("hamnosys_example.txt", 4)] {
        let text = std::fs::read_to_string(corpus("hearai").join(file))
            .unwrap_or_else(|e| panic!("hearai/{file}: {e}"));
        for line in text.lines().filter(|line| !line.trim().is_empty()) {
            let fields: Vec<&str> = line.split(' ').filter(|f| !f.is_empty()).collect();
            let hamnosys = fields.last().expect("a HamNoSys field").to_string();
            signs.push((fields[gloss_field].to_string(), hamnosys));
        }
    }
    signs
}

/// The hearai strings as an HNS-SiGML document, one `hns_sign` per string.
fn hearai_sigml(signs: &[(String, String)]) -> String {
    let units: Vec<String> = signs
        .iter()
        .map(|(gloss, hamnosys)| common::hns_sign(gloss, &element_names(hamnosys)))
        .collect();
    common::sigml(&units)
}

#[test]
fn hearai_strings_check_the_same_from_sigml_and_from_text() {
    let signs = hearai_signs();
    // 324 lines in test_source.txt, 15 in hamnosys_example.txt.
    assert_eq!(signs.len(), 324 + 15);
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("hearai.sigml"), hearai_sigml(&signs)).unwrap();
    let text: String = signs.iter().map(|(g, h)| format!("{g}\t{h}\n")).collect();
    std::fs::write(dir.path().join("hearai.txt"), text).unwrap();

    let from_sigml = signloom_in(
        dir.path(),
        &["check", "--format", "json", "hearai.sigml"],
        "",
    );
    let from_text = signloom_in(dir.path(), &["check", "--format", "json", "hearai.txt"], "");
    assert!(
        matches!(from_sigml.code, Some(0 | 1)),
        "{}",
        from_sigml.stderr
    );
    assert_eq!(from_sigml.code, from_text.code);
    let sigml_signs = json_lines(&from_sigml.stdout);
    let text_signs = json_lines(&from_text.stdout);
    assert_eq!(sigml_signs.len(), signs.len());
    assert_eq!(text_signs.len(), signs.len());
    for (((gloss, hamnosys), a), b) in signs.iter().zip(&sigml_signs).zip(&text_signs) {
        assert_eq!(a["hamnosys"], hamnosys.as_str());
        assert_eq!(a["gloss"], gloss.as_str());
        assert_eq!(a["ok"], b["ok"], "{gloss}");
        assert_eq!(a["diagnostics"], b["diagnostics"], "{gloss}");
    }
}

#[test]
fn hearai_strings_survive_sigml_to_text_to_sigml() {
    let signs = hearai_signs();
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("hearai.sigml"), hearai_sigml(&signs)).unwrap();
    let to_text = signloom_in(
        dir.path(),
        &[
            "convert",
            "hearai.sigml",
            "--to",
            "text",
            "-o",
            "hearai.txt",
        ],
        "",
    );
    assert!(matches!(to_text.code, Some(0 | 1)), "{}", to_text.stderr);
    let text = std::fs::read_to_string(dir.path().join("hearai.txt")).unwrap();
    let expected: String = signs.iter().map(|(g, h)| format!("{g}\t{h}\n")).collect();
    assert_eq!(text, expected);
    let back = signloom_in(
        dir.path(),
        &["convert", "hearai.txt", "--to", "hns", "-o", "back.sigml"],
        "",
    );
    assert_eq!(back.code, to_text.code, "{}", back.stderr);
    let document = sigml::read(&std::fs::read_to_string(dir.path().join("back.sigml")).unwrap())
        .expect("our own output reads");
    let texts: Vec<String> = document
        .signs()
        .map(|sign| match &sign.body {
            SignBody::Hns(hns) => hns.text(),
            other => panic!("{other:?}"),
        })
        .collect();
    let originals: Vec<&String> = signs.iter().map(|(_, h)| h).collect();
    assert_eq!(texts.iter().collect::<Vec<_>>(), originals);
}

fn ngt_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(corpus("ngt-gestural"))
        .expect("tests/corpora/ngt-gestural")
        .map(|entry| entry.expect("directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "sigml"))
        .collect();
    files.sort();
    files
}

/// An element with the positions it was read at removed, for comparing trees.
fn without_positions(mut element: Element) -> Element {
    element.position = Position::default();
    element.children = element
        .children
        .into_iter()
        .map(|node| match node {
            Node::Element(child) => Node::Element(without_positions(child)),
            Node::Comment { content, .. } => Node::Comment {
                content,
                position: Position::default(),
            },
            Node::Text { content, .. } => Node::Text {
                content,
                position: Position::default(),
            },
            other => other,
        })
        .collect();
    element
}

fn gestural_elements(source: &str) -> Vec<Element> {
    let document = tree::read(source).expect("well-formed");
    document
        .root
        .elements()
        .filter(|e| e.name == "hamgestural_sign")
        .cloned()
        .map(without_positions)
        .collect()
}

#[test]
fn every_ngt_gestural_sign_survives_a_read_write_unchanged() {
    let files = ngt_files();
    assert_eq!(files.len(), 2203);
    for file in &files {
        let source = std::fs::read_to_string(file).unwrap();
        let document = sigml::read(&source).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        assert!(
            document
                .signs()
                .all(|s| matches!(s.body, SignBody::Gestural(_))),
            "{}",
            file.display()
        );
        let written = sigml::write(&document);
        assert_eq!(
            gestural_elements(&written),
            gestural_elements(&source),
            "{}",
            file.display()
        );
    }
}

#[test]
fn ngt_lexicon_through_convert_to_hns_and_check() {
    let files = ngt_files();
    // One collection of all 2,203 signs, as a lexicon export would have them.
    let units: Vec<String> = files
        .iter()
        .flat_map(|file| {
            let source = std::fs::read_to_string(file).unwrap();
            let document = tree::read(&source).unwrap();
            document
                .root
                .elements()
                .map(|element| {
                    let mut out = String::new();
                    tree::write_element(element, 1, &mut out);
                    out
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let source = common::sigml(&units);
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("ngt.sigml"), &source).unwrap();
    let run = signloom_in(
        dir.path(),
        &["convert", "ngt.sigml", "--to", "hns", "-o", "out.sigml"],
        "",
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let written = std::fs::read_to_string(dir.path().join("out.sigml")).unwrap();
    let original = gestural_elements(&source);
    assert_eq!(original.len(), files.len());
    assert_eq!(gestural_elements(&written), original);

    // check takes every file as its own INPUT and numbers each file's signs from 0.
    let mut args = vec!["check".to_string(), "--format".into(), "json".into()];
    args.extend(files.iter().map(|f| f.display().to_string()));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let check = signloom_in(dir.path(), &args, "");
    assert_eq!(check.code, Some(0), "{}", check.stderr);
    let signs = json_lines(&check.stdout);
    assert_eq!(signs.len(), files.len());
    assert!(
        signs
            .iter()
            .all(|s| s["index"] == 0 && s["ok"] == true && s["hamnosys"] == "")
    );
    assert_eq!(signs[0]["gloss"], "EEN_1");
}
