//! `signloom convert --to gestural` and `signloom check` on gestural signs, on the real binary.

mod common;

use common::{FLAT_AT_CHEST, element_names, hns_sign, json_lines, sigml, signloom};

#[test]
fn hns_and_text_input_convert_to_gestural_sigml() {
    let input = sigml(&[hns_sign("AT_CHEST", &element_names(FLAT_AT_CHEST))]);
    let run = signloom(&["convert", "-", "--to", "gestural", "-o", "-"], &input);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        run.stdout.contains(
            "<hamgestural_sign gloss=\"AT_CHEST\">\n    <sign_manual>\n      <handconfig handshape=\"flat\"/>\n      <handconfig extfidir=\"u\"/>\n      <handconfig palmor=\"l\"/>\n      <location_bodyarm location=\"chest\"/>\n      <directedmotion direction=\"o\"/>"
        ),
        "{}",
        run.stdout
    );
    let text = signloom(
        &["convert", "-", "--to", "gestural", "-o", "-"],
        &format!("AT_CHEST\t{FLAT_AT_CHEST}\n"),
    );
    assert_eq!(text.stdout, run.stdout);
}

#[test]
fn non_manual_hns_elements_become_tiers() {
    let sign = "<hns_sign gloss=\"X\"><hamnosys_nonmanual><hnm_mouthpicture picture=\"vEkom\"/><hnm_eyebrows tag=\"RB\"/><hnm_head tag=\"NO|SH\"/></hamnosys_nonmanual><hamnosys_manual><hamflathand/><hamextfingeru/><hampalml/></hamnosys_manual></hns_sign>";
    let run = signloom(
        &["convert", "-", "--to", "gestural", "-o", "-"],
        &sigml(&[sign.to_string()]),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    for fragment in [
        "<head_tier>\n        <head_par>\n          <head_movement movement=\"NO\"/>\n          <head_movement movement=\"SH\"/>",
        "<facialexpr_tier>\n        <eye_brows movement=\"RB\"/>",
        "<mouthing_tier>\n        <mouth_picture picture=\"vEkom\"/>",
    ] {
        assert!(run.stdout.contains(fragment), "{fragment}\n{}", run.stdout);
    }
}

#[test]
fn a_sign_that_does_not_parse_is_kept_and_is_exit_one() {
    let input = sigml(&[
        hns_sign("BROKEN", &["hamextfingeru"]),
        hns_sign("GOOD", &element_names(FLAT_AT_CHEST)),
    ]);
    let run = signloom(&["convert", "-", "--to", "gestural", "-o", "-"], &input);
    assert_eq!(run.code, Some(1));
    assert!(
        run.stderr.contains("\"BROKEN\" is kept as hns_sign"),
        "{}",
        run.stderr
    );
    assert!(
        run.stdout.contains("<hns_sign gloss=\"BROKEN\">"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("<hamgestural_sign gloss=\"GOOD\">"),
        "{}",
        run.stdout
    );
}

#[test]
fn check_reports_gestural_problems_with_their_position() {
    let sign = "<hamgestural_sign gloss=\"G\">\n<sign_manual>\n<handconfig handshape=\"flat\" colour=\"red\"/>\n<split_motion><directedmotion direction=\"u\"/></split_motion>\n</sign_manual>\n</hamgestural_sign>";
    let run = signloom(
        &["check", "--format", "json", "-"],
        &sigml(&[sign.to_string()]),
    );
    assert_eq!(run.code, Some(1), "{}", run.stdout);
    let lines = json_lines(&run.stdout);
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0]["ok"], false);
    let messages: Vec<&str> = lines[0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["message"].as_str().unwrap())
        .collect();
    assert!(
        messages.iter().any(|m| m.contains("'colour'")),
        "{messages:?}"
    );
    assert!(
        messages
            .iter()
            .any(|m| m.contains("<split_motion> needs exactly two")),
        "{messages:?}"
    );
}

#[test]
fn check_accepts_the_ngt_lexicon_without_errors() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/ngt-gestural");
    let run = signloom(
        &[
            "check",
            dir.join("UITLEG.sigml").to_str().unwrap(),
            dir.join("1.sigml").to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(run.code, Some(0), "{}", run.stdout);
    assert!(
        run.stdout
            .contains("2 signs: 1 ok, 0 with errors, 1 with warnings"),
        "{}",
        run.stdout
    );
}
