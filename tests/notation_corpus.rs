//! The parser on real data: the hearai/parse-hamnosys test strings and examples
//! (tests/corpora/hearai, MIT). Every string parses without panic, the grammatical ones
//! print back unchanged, and the ungrammatical ones say where and why.

use signloom::notation::{parse, print};

/// One corpus string with the name the corpus gives it.
struct Entry {
    name: String,
    hamnosys: String,
}

/// `test_source.txt`: `NAME START END FLAG SPLIT HAMNOSYS`; `hamnosys_example.txt`:
/// `ID START END N GLOSS HAMNOSYS`. HamNoSys is the sixth space-separated field in both.
fn corpus() -> Vec<Entry> {
    let mut entries = Vec::new();
    for file in ["test_source.txt", "hamnosys_example.txt"] {
        let path = format!("{}/tests/corpora/hearai/{file}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).expect("corpus file");
        for line in text.lines().filter(|l| !l.trim().is_empty()) {
            let fields: Vec<&str> = line.splitn(6, ' ').collect();
            assert_eq!(fields.len(), 6, "{file}: {line}");
            entries.push(Entry {
                name: format!("{file}:{}", fields[0]),
                hamnosys: fields[5].to_string(),
            });
        }
    }
    entries
}

/// Strings of the corpus that parse without error (252 of 324 test strings, 15 of 15
/// examples, on the day this was written). The rest are deliberately ungrammatical test
/// inputs of the hearai parser: doubled bendings, doubled directions without `hambetween`,
/// `hamplus` outside brackets, unclosed brackets, a sign starting with
/// `hamalternatingmotion`, hand-only contacts after a body site.
const CLEAN_FLOOR: usize = 267;

#[test]
fn corpus_has_the_expected_size() {
    assert_eq!(corpus().len(), 324 + 15);
}

#[test]
fn clean_strings_parse_and_print_back() {
    let mut clean = 0;
    for entry in corpus() {
        let parsed = parse(&entry.hamnosys);
        if parsed.is_ok() {
            clean += 1;
            assert!(!parsed.signs.is_empty(), "{}", entry.name);
            assert_eq!(print(&parsed), entry.hamnosys, "{}", entry.name);
        }
    }
    assert!(clean >= CLEAN_FLOOR, "only {clean} clean strings");
}

#[test]
fn all_polish_examples_parse() {
    for entry in corpus()
        .iter()
        .filter(|e| e.name.starts_with("hamnosys_example"))
    {
        let parsed = parse(&entry.hamnosys);
        assert!(parsed.is_ok(), "{}: {:?}", entry.name, parsed.diagnostics);
    }
}

#[test]
fn rejected_strings_say_where_and_why() {
    for entry in corpus() {
        let parsed = parse(&entry.hamnosys);
        let length = entry.hamnosys.chars().count();
        for d in &parsed.diagnostics {
            assert!(d.span.end <= length, "{}: {d}", entry.name);
            assert!(!d.message.is_empty());
        }
        if !parsed.is_ok() {
            let first = parsed.diagnostics.iter().find(|d| d.is_error()).unwrap();
            assert!(!first.span.is_empty(), "{}: {first}", entry.name);
            assert_eq!(print(&parsed), entry.hamnosys, "{}", entry.name);
        }
    }
}

#[test]
fn doubled_bendings_are_reported_as_doubled() {
    let doubled: Vec<Entry> = corpus()
        .into_iter()
        .filter(|e| e.name.contains("HanBF2") || e.name.contains("DupBend1"))
        .filter(|e| e.name.contains(":Dom") || e.name.contains("DupBend1"))
        .collect();
    assert!(!doubled.is_empty());
    for entry in doubled {
        let parsed = parse(&entry.hamnosys);
        let first = parsed.diagnostics.iter().find(|d| d.is_error()).unwrap();
        assert!(
            first.message.contains("given twice"),
            "{}: {first}",
            entry.name
        );
    }
}
