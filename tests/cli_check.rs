//! `signloom check`: the forms, outputs and exit statuses of docs/cli.md, on the real binary.

mod common;

use common::{FLAT_AT_CHEST, element_names, hns_sign, json_lines, sigml, signloom, signloom_in};

fn good_sign(gloss: &str) -> String {
    hns_sign(gloss, &element_names(FLAT_AT_CHEST))
}

#[test]
fn json_has_one_object_per_sign_with_the_documented_fields() {
    let dir = tempfile::tempdir().unwrap();
    let mut bad = element_names(FLAT_AT_CHEST);
    bad.insert(2, "hampinchopen");
    let document = sigml(&[good_sign("A"), hns_sign("B", &bad), good_sign("C")]);
    std::fs::write(dir.path().join("lex.sigml"), document).unwrap();
    let run = signloom_in(dir.path(), &["check", "--format", "json", "lex.sigml"], "");
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    let signs = json_lines(&run.stdout);
    assert_eq!(signs.len(), 3);
    for (index, sign) in signs.iter().enumerate() {
        let keys: Vec<&str> = sign
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(keys.len(), 6, "{sign}");
        assert_eq!(sign["file"], "lex.sigml");
        assert_eq!(sign["index"], index);
        let has_error = sign["diagnostics"]
            .as_array()
            .unwrap()
            .iter()
            .any(|d| d["severity"] == "error");
        assert_eq!(sign["ok"], !has_error, "{sign}");
    }
    assert_eq!(signs[0]["gloss"], "A");
    assert_eq!(signs[0]["hamnosys"], FLAT_AT_CHEST);
    assert_eq!(signs[0]["ok"], true);
    // The bad sign: the unknown element is an error at its element position, and the other
    // two signs are still checked.
    let error = &signs[1]["diagnostics"][0];
    assert_eq!(error["severity"], "error");
    assert_eq!(
        (error["start"].as_u64(), error["end"].as_u64()),
        (Some(2), Some(3))
    );
    assert!(error["message"].as_str().unwrap().contains("hampinchopen"));
    assert_eq!(signs[2]["ok"], true);
}

#[test]
fn json_field_order_is_the_documented_one() {
    let run = signloom(
        &["check", "--format", "json", "-"],
        &format!("X\t{FLAT_AT_CHEST}\n"),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let line = run.stdout.lines().next().unwrap();
    let positions: Vec<usize> = [
        "\"file\"",
        "\"index\"",
        "\"gloss\"",
        "\"hamnosys\"",
        "\"ok\"",
        "\"diagnostics\"",
    ]
    .iter()
    .map(|key| line.find(key).unwrap_or_else(|| panic!("{key} in {line}")))
    .collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{line}");
}

#[test]
fn text_output_names_file_sign_gloss_position_and_neighbouring_symbols() {
    let dir = tempfile::tempdir().unwrap();
    let document = sigml(&[
        good_sign("GOOD"),
        hns_sign(
            "TYPO",
            &["hamflathand", "hamextfingeru", "hamindxfinger", "hampalml"],
        ),
        hns_sign(
            "ALIAS",
            &[
                "hamceeopen",
                "hamextfingeru",
                "hampalml",
                "hamchest",
                "hammoveo",
            ],
        ),
    ]);
    std::fs::write(dir.path().join("lex.sigml"), document).unwrap();
    let run = signloom_in(dir.path(), &["check", "lex.sigml"], "");
    assert_eq!(run.code, Some(1));
    let error = run
        .stdout
        .lines()
        .find(|line| line.contains("hamindxfinger"))
        .unwrap_or_else(|| panic!("{}", run.stdout));
    assert!(error.starts_with("lex.sigml:4:"), "{error}");
    assert!(
        error.contains("error: sign 1 \"TYPO\" symbols 2..3"),
        "{error}"
    );
    assert!(error.contains("hamindexfinger"), "suggestion: {error}");
    assert!(
        error.contains("near: hamflathand hamextfingeru [hamindxfinger] hampalml"),
        "{error}"
    );
    assert_eq!(
        run.stdout.lines().last(),
        Some("3 signs: 2 ok, 1 with errors, 0 with warnings"),
        "{}",
        run.stdout
    );
}

#[test]
fn warnings_alone_exit_zero_and_are_counted() {
    let document = sigml(&[hns_sign(
        "ALIAS",
        &[
            "hamcee12open",
            "hamextfingeru",
            "hampalml",
            "hamchest",
            "hammoveo",
        ],
    )]);
    let run = signloom(&["check", "-"], &document);
    assert_eq!(run.code, Some(0), "{}", run.stdout);
    assert!(
        run.stdout
            .contains("warning: sign 0 \"ALIAS\" symbols 0..1"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout
            .ends_with("1 signs: 0 ok, 0 with errors, 1 with warnings\n")
    );
}

#[test]
fn text_files_with_names_or_pua_and_several_inputs() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("names.txt"),
        "A\thamflathand,hamextfingeru,hampalml,hamchest,hammoveo\n\nB\thamflathand hamwrong\n",
    )
    .unwrap();
    std::fs::write(dir.path().join("pua.txt"), format!("{FLAT_AT_CHEST}\n")).unwrap();
    let run = signloom_in(
        dir.path(),
        &["check", "--format", "json", "names.txt", "pua.txt"],
        "",
    );
    assert_eq!(run.code, Some(1));
    let signs = json_lines(&run.stdout);
    assert_eq!(signs.len(), 3);
    assert_eq!(signs[0]["hamnosys"], FLAT_AT_CHEST);
    assert_eq!(signs[0]["ok"], true);
    assert_eq!(signs[1]["gloss"], "B");
    assert_eq!(signs[1]["diagnostics"][0]["start"], 1);
    assert_eq!(signs[2]["file"], "pua.txt");
    assert_eq!(signs[2]["index"], 0, "numbering starts again in each file");
    assert_eq!(signs[2]["gloss"], "");
}

#[test]
fn malformed_xml_is_located_and_the_other_inputs_are_still_checked() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("broken.sigml"),
        "<sigml>\n  <hns_sign gloss=\"x\">\n    <hamnosys_manual>\n  </hns_sign>\n</sigml>\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("fine.txt"),
        format!("OK\t{FLAT_AT_CHEST}\n"),
    )
    .unwrap();
    let run = signloom_in(dir.path(), &["check", "broken.sigml", "fine.txt"], "");
    assert_eq!(run.code, Some(1));
    let error = run.stdout.lines().next().unwrap();
    assert!(
        error.starts_with("broken.sigml:4:3: error: not well-formed XML:"),
        "{error}"
    );
    assert!(
        error.contains("</hns_sign>") && error.contains("<hamnosys_manual>"),
        "{error}"
    );
    assert!(
        run.stdout.ends_with(
            "1 file could not be read as SiGML\n1 signs: 1 ok, 0 with errors, 0 with warnings\n"
        ),
        "{}",
        run.stdout
    );

    let json = signloom_in(
        dir.path(),
        &["check", "--format", "json", "broken.sigml", "fine.txt"],
        "",
    );
    assert_eq!(json.code, Some(1));
    assert_eq!(
        json_lines(&json.stdout).len(),
        1,
        "stdout stays one object per sign"
    );
    assert!(
        json.stderr.contains("broken.sigml:4:3: error:"),
        "{}",
        json.stderr
    );
}

#[test]
fn command_could_not_run_is_exit_two() {
    let missing = signloom(&["check", "no-such-file.sigml"], "");
    assert_eq!(missing.code, Some(2));
    assert!(
        missing.stderr.contains("no-such-file.sigml"),
        "{}",
        missing.stderr
    );
    assert!(missing.stdout.is_empty());
    assert_eq!(signloom(&["check"], "").code, Some(2));
    assert_eq!(
        signloom(&["check", "--format", "yaml", "-"], "").code,
        Some(2)
    );
    let empty = signloom(&["check", "-"], "");
    assert_eq!(empty.code, Some(0), "empty input has no signs");
}

#[test]
fn input_that_is_not_utf8_cannot_be_read() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("latin1.txt"), b"GLOSS\t\xe9\n").unwrap();
    let run = signloom_in(dir.path(), &["check", "latin1.txt"], "");
    assert_eq!(run.code, Some(2));
    assert!(run.stderr.contains("not UTF-8"), "{}", run.stderr);
}
