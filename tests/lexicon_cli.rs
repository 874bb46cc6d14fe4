//! `signloom lexicon import|export|list|search` from the outside: exit statuses and the JSON
//! lines of docs/cli.md.

use std::path::Path;
use std::process::{Command, Output, Stdio};

const HNS: &str = "tests/corpora/lexicon-hearai/hearai.sigml";

fn signloom(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_signloom"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

fn signloom_with_input(args: &[&str], input: &str) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_signloom"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn json_lines(output: &Output) -> Vec<serde_json::Value> {
    String::from_utf8(output.stdout.clone())
        .unwrap()
        .lines()
        .map(|line| serde_json::from_str(line).unwrap())
        .collect()
}

fn db_arg(dir: &Path) -> String {
    dir.join("cli.sqlite").display().to_string()
}

#[test]
fn import_then_list_search_and_export() {
    let dir = tempfile::tempdir().unwrap();
    let db = db_arg(dir.path());
    let clean = signloom_with_input(
        &["lexicon", "import", "--db", &db, "-"],
        "HUIS\thamflathand,hamextfingeru,hampalml,hamchest\n",
    );
    assert_eq!(clean.status.code(), Some(0), "{clean:?}");
    let errors = signloom(&["lexicon", "import", "--db", &db, HNS]);
    // Some hearai strings do not parse: they are imported as drafts, and the status says so.
    assert_eq!(errors.status.code(), Some(1));
    let report = String::from_utf8_lossy(&errors.stdout);
    assert!(report.contains("324 signs imported"), "{report}");

    let listed = json_lines(&signloom(&[
        "lexicon", "list", "--db", &db, "--format", "json",
    ]));
    assert_eq!(listed.len(), 325);
    for line in &listed {
        let object = line.as_object().unwrap();
        let keys: Vec<&str> = object.keys().map(String::as_str).collect();
        assert_eq!(keys.len(), 5, "{line}");
        for key in ["id", "gloss", "hamnosys", "status", "diagnostics"] {
            assert!(object.contains_key(key), "{key} in {line}");
        }
        assert_eq!(line["status"], "draft");
        assert!(line["diagnostics"].is_u64());
    }

    let found = json_lines(&signloom(&[
        "lexicon", "search", "--db", &db, "huis", "--format", "json",
    ]));
    assert_eq!(found.len(), 1);
    assert_eq!(found[0]["gloss"], "HUIS");
    assert_eq!(found[0]["hamnosys"], "\u{E001}\u{E020}\u{E03E}\u{E052}");
    assert_eq!(found[0]["diagnostics"], 0);

    // A PUA query matches notation.
    let by_notation = json_lines(&signloom(&[
        "lexicon",
        "search",
        "--db",
        &db,
        "\u{E020}\u{E03E}\u{E052}",
        "--format",
        "json",
    ]));
    assert!(by_notation.iter().any(|line| line["gloss"] == "HUIS"));
    assert!(by_notation.iter().all(|line| {
        line["hamnosys"]
            .as_str()
            .unwrap()
            .contains("\u{E020}\u{E03E}\u{E052}")
    }));

    let out = dir.path().join("out.sigml");
    let export = signloom(&[
        "lexicon",
        "export",
        "--db",
        &db,
        "huis",
        "-o",
        &out.display().to_string(),
    ]);
    assert_eq!(export.status.code(), Some(0));
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(written.contains("<hns_sign gloss=\"HUIS\">"), "{written}");
    assert!(written.contains("<hamchest/>"));
    assert_eq!(written.matches("<hns_sign").count(), 1);
}

#[test]
fn a_missing_or_foreign_database_cannot_run() {
    let dir = tempfile::tempdir().unwrap();
    let missing = signloom(&["lexicon", "list", "--db", &db_arg(dir.path())]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(!dir.path().join("cli.sqlite").exists());
    let text = dir.path().join("words.txt");
    std::fs::write(&text, "not a database").unwrap();
    let foreign = signloom(&[
        "lexicon",
        "import",
        "--db",
        &text.display().to_string(),
        HNS,
    ]);
    assert_eq!(foreign.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&foreign.stderr).contains("not changed"));
    assert_eq!(std::fs::read_to_string(&text).unwrap(), "not a database");
    let bad_query = signloom(&["lexicon", "search", "--db", &db_arg(dir.path()), "x"]);
    assert_eq!(bad_query.status.code(), Some(2));
}
