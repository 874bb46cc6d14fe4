//! `signloom convert`: HNS-SiGML ⇄ text on the real binary.

mod common;

use common::{FLAT_AT_CHEST, element_names, hns_sign, json_lines, sigml, signloom, signloom_in};
use signloom::sigml::{self as sigml_model, SignBody};

#[test]
fn sigml_to_text_to_sigml_keeps_every_symbol() {
    let dir = tempfile::tempdir().unwrap();
    let arm = "\u{E001}\u{E020}\u{E03E}\u{E060}\u{E0D1}\u{E089}";
    let document = sigml(&[
        hns_sign("A", &element_names(FLAT_AT_CHEST)),
        hns_sign(
            "ARM",
            &[
                "hamflathand",
                "hamextfingeru",
                "hampalml",
                "hamUpperarm",
                "hamtouch",
                "hammoveo",
            ],
        ),
    ]);
    std::fs::write(dir.path().join("in.sigml"), &document).unwrap();
    let to_text = signloom_in(
        dir.path(),
        &["convert", "in.sigml", "--to", "text", "-o", "out.txt"],
        "",
    );
    assert_eq!(to_text.code, Some(0), "{}", to_text.stderr);
    let text = std::fs::read_to_string(dir.path().join("out.txt")).unwrap();
    assert_eq!(text, format!("A\t{FLAT_AT_CHEST}\nARM\t{arm}\n"));
    let back = signloom_in(
        dir.path(),
        &["convert", "out.txt", "--to", "hns", "-o", "-"],
        "",
    );
    assert_eq!(back.code, Some(0), "{}", back.stderr);
    assert!(
        back.stdout.contains("<hamUpperarm/>"),
        "CWASA spelling: {}",
        back.stdout
    );
    assert!(!back.stdout.contains("<hamupperarm/>"));
    let reread = sigml_model::read(&back.stdout).unwrap();
    let texts: Vec<String> = reread
        .signs()
        .map(|sign| match &sign.body {
            SignBody::Hns(hns) => hns.text(),
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(texts, [FLAT_AT_CHEST, arm]);
}

#[test]
fn names_text_to_sigml_writes_one_element_per_symbol() {
    let run = signloom(
        &["convert", "-", "--to", "hns", "-o", "-"],
        "HAUS\thamflathand,hamextfingeru,hampalml,hamupperarm\n",
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert_eq!(
        run.stdout,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<sigml>\n  <hns_sign gloss=\"HAUS\">\n    <hamnosys_manual>\n      <hamflathand/>\n      <hamextfingeru/>\n      <hampalml/>\n      <hamUpperarm/>\n    </hamnosys_manual>\n  </hns_sign>\n</sigml>\n"
    );
}

#[test]
fn non_manuals_survive_sigml_to_sigml_and_are_announced_for_text() {
    let source = "<sigml><hns_sign gloss=\"X\" sign_language=\"dgs\" duration=\"0.7\"><hamnosys_nonmanual><hnm_mouthpicture picture=\"vEkom\"/><hnm_eyebrows tag=\"RB\"/><hnm_head/></hamnosys_nonmanual><hamnosys_manual><hamflathand/><hamextfingeru/><hampalml/><hamchest/></hamnosys_manual></hns_sign></sigml>";
    let run = signloom(&["convert", "-", "--to", "hns", "-o", "-"], source);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    for kept in [
        "<hnm_mouthpicture picture=\"vEkom\"/>",
        "<hnm_eyebrows tag=\"RB\"/>",
        "<hnm_head/>",
        "sign_language=\"dgs\"",
        "duration=\"0.7\"",
    ] {
        assert!(run.stdout.contains(kept), "{kept} in {}", run.stdout);
    }
    let text = signloom(&["convert", "-", "--to", "text", "-o", "-"], source);
    assert_eq!(text.code, Some(0));
    assert!(text.stderr.contains("non-manual part"), "{}", text.stderr);
}

#[test]
fn errors_are_reported_and_the_output_is_still_written() {
    let dir = tempfile::tempdir().unwrap();
    let document = sigml(&[
        hns_sign("BAD", &["hamflathand", "hampinchopen", "hampalml"]),
        hns_sign("GOOD", &element_names(FLAT_AT_CHEST)),
    ]);
    std::fs::write(dir.path().join("in.sigml"), document).unwrap();
    let run = signloom_in(
        dir.path(),
        &["convert", "in.sigml", "--to", "hns", "-o", "out.sigml"],
        "",
    );
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("hampinchopen"), "{}", run.stderr);
    let written = std::fs::read_to_string(dir.path().join("out.sigml")).unwrap();
    assert!(
        written.contains("<hampinchopen/>"),
        "the unknown element is kept: {written}"
    );
    assert!(written.contains("gloss=\"GOOD\""));
    // Checking the written file reports the same problem at the same symbol.
    let check = signloom_in(dir.path(), &["check", "--format", "json", "out.sigml"], "");
    let signs = json_lines(&check.stdout);
    assert_eq!(signs[0]["diagnostics"][0]["start"], 1);
    assert_eq!(signs[1]["ok"], true);
}

#[test]
fn gestural_signs_pass_through_hns_and_cannot_become_text() {
    let gestural = "<hamgestural_sign gloss=\"EEN_1\"><sign_nonmanual><mouthing_tier><mouth_picture picture=\"en\"/></mouthing_tier></sign_nonmanual><sign_manual><handconfig handshape=\"finger2\" thumbpos=\"across\"/><location_bodyarm contact=\"close\" location=\"shoulders\"/></sign_manual></hamgestural_sign>";
    let source = sigml(&[
        gestural.to_string(),
        hns_sign("A", &element_names(FLAT_AT_CHEST)),
    ]);
    let run = signloom(&["convert", "-", "--to", "hns", "-o", "-"], &source);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let original = signloom::sigml::tree::read(&source).unwrap();
    let written = signloom::sigml::tree::read(&run.stdout).unwrap();
    let gestural_of = |document: &signloom::sigml::Document| {
        let element = document.root.element("hamgestural_sign").unwrap().clone();
        signloom::sigml::tree::write(&signloom::sigml::Document {
            doctype: None,
            before_root: Vec::new(),
            root: element,
            after_root: Vec::new(),
        })
    };
    assert_eq!(gestural_of(&written), gestural_of(&original));

    let text = signloom(&["convert", "-", "--to", "text", "-o", "-"], &source);
    assert_eq!(text.code, Some(1));
    assert!(text.stderr.contains("hamgestural_sign"), "{}", text.stderr);
    assert_eq!(text.stdout, format!("A\t{FLAT_AT_CHEST}\n"));
}

#[test]
fn bad_arguments_are_exit_two() {
    assert_eq!(
        signloom(&["convert", "-", "--to", "pdf", "-o", "-"], "").code,
        Some(2)
    );
    assert_eq!(
        signloom(&["convert", "-", "--to", "hns"], "").code,
        Some(2),
        "-o is required"
    );
}

#[test]
fn malformed_input_is_exit_one_with_a_location() {
    let run = signloom(
        &["convert", "-", "--to", "text", "-o", "-"],
        "<sigml>\n<hns_sign gloss=\"a>\n</sigml>",
    );
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.starts_with("-:2:"), "{}", run.stderr);
}
