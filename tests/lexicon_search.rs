//! Search on real notation (324 named HamNoSys strings from the hearai project, imported as a
//! `name<TAB>hamnosys` sign list): every search is checked against an answer computed
//! independently from the corpus file.

use signloom::lexicon::import::{Duplicates, read_source};
use signloom::lexicon::{
    EntryData, Lexicon, MatchKind, NotationCriterion, Page, Query, Role, fold,
};
use std::collections::BTreeSet;

/// hearai's `NAME START END FLAG SPLIT HAMNOSYS` lines.
const CORPUS: &str = "tests/corpora/hearai/test_source.txt";

/// (name, hamnosys) of every line of the corpus.
fn fixture() -> Vec<(String, String)> {
    std::fs::read_to_string(CORPUS)
        .unwrap()
        .lines()
        .filter(|line| !line.trim().is_empty())
        .map(|line| {
            let fields: Vec<&str> = line.split(' ').collect();
            (fields[0].to_string(), fields[fields.len() - 1].to_string())
        })
        .collect()
}

/// The corpus as a sign list.
fn sign_list() -> String {
    fixture()
        .into_iter()
        .map(|(gloss, notation)| format!("{gloss}\t{notation}\n"))
        .collect()
}

fn imported() -> (tempfile::TempDir, Lexicon) {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = Lexicon::open_or_create(dir.path().join("hearai.sqlite")).unwrap();
    let report = lexicon
        .import_signs(
            read_source("hearai.txt", &sign_list()).unwrap(),
            Duplicates::Skip,
            &mut |_| {},
        )
        .unwrap();
    assert_eq!(report.imported.len(), fixture().len());
    (dir, lexicon)
}

/// Every hit of a query, all pages.
fn all_hits(lexicon: &Lexicon, query: &Query) -> Vec<signloom::lexicon::Hit> {
    lexicon.search(query, Page::first(10_000)).unwrap().hits
}

/// The (gloss, hamnosys) pairs of the hits, as a set.
fn found(lexicon: &Lexicon, query: &Query) -> BTreeSet<(String, String)> {
    all_hits(lexicon, query)
        .into_iter()
        .map(|hit| (hit.entry.gloss, hit.entry.hamnosys))
        .collect()
}

fn expected(keep: impl Fn(&str, &str) -> bool) -> BTreeSet<(String, String)> {
    fixture()
        .into_iter()
        .filter(|(gloss, notation)| keep(gloss, notation))
        .collect()
}

#[test]
fn gloss_search_finds_exactly_the_glosses_containing_the_text_ranked() {
    let (_dir, lexicon) = imported();
    let query = Query::text("domTHUMB1");
    let want = expected(|gloss, _| gloss.to_lowercase().contains("domthumb1"));
    assert!(!want.is_empty());
    assert_eq!(found(&lexicon, &query), want);
    let hits = all_hits(&lexicon, &query);
    // DomThumb1-* start with the text, NDomThumb1-* only contain it: prefixes come first.
    let split = hits
        .iter()
        .position(|hit| hit.matched == MatchKind::GlossSubstring)
        .unwrap();
    assert!(split > 0);
    assert!(
        hits[..split]
            .iter()
            .all(|h| h.matched == MatchKind::GlossPrefix && h.entry.gloss.starts_with("DomThumb1"))
    );
    assert!(
        hits[split..]
            .iter()
            .all(|h| h.matched == MatchKind::GlossSubstring
                && h.entry.gloss.starts_with("NDomThumb1"))
    );
}

#[test]
fn an_exact_gloss_ranks_first() {
    let (_dir, lexicon) = imported();
    let hits = all_hits(&lexicon, &Query::text("symclass1"));
    assert_eq!(hits[0].matched, MatchKind::GlossExact);
    let exact: Vec<_> = hits
        .iter()
        .take_while(|h| h.matched == MatchKind::GlossExact)
        .collect();
    assert_eq!(
        exact.len(),
        fixture().iter().filter(|(g, _)| g == "SymClass1").count()
    );
    assert!(exact.iter().all(|h| h.entry.gloss == "SymClass1"));
}

#[test]
fn short_text_searches_glosses_by_prefix_and_substring() {
    let (_dir, lexicon) = imported();
    let want = expected(|gloss, _| gloss.to_lowercase().contains("tb"));
    assert_eq!(found(&lexicon, &Query::text("TB")), want);
}

#[test]
fn search_by_handshape_returns_exactly_the_signs_using_it() {
    let (_dir, lexicon) = imported();
    for (name, symbol) in [("hampinch12open", '\u{E008}'), ("hamflathand", '\u{E001}')] {
        let query = Query {
            filters: vec![NotationCriterion::uses_named(Role::Handshape, name).unwrap()],
            ..Query::default()
        };
        let want = expected(|_, notation| notation.contains(symbol));
        assert!(!want.is_empty(), "{name} occurs in the fixture");
        assert_eq!(found(&lexicon, &query), want, "{name}");
    }
}

#[test]
fn search_by_location_and_handshape_together_intersects() {
    let (_dir, lexicon) = imported();
    let query = Query::parse("handshape:hamfist location:hamhead").unwrap();
    let want = expected(|_, n| n.contains('\u{E000}') && n.contains('\u{E040}'));
    assert!(!want.is_empty());
    assert_eq!(found(&lexicon, &query), want);
    let cheek = Query::parse("location:hamcheek").unwrap();
    assert_eq!(
        found(&lexicon, &cheek),
        expected(|_, n| n.contains('\u{E049}'))
    );
}

#[test]
fn search_by_symbol_sequence_of_any_length() {
    let (_dir, lexicon) = imported();
    let notations: Vec<String> = fixture().into_iter().map(|(_, n)| n).collect();
    // Take sequences of 1 to 5 symbols from real signs, so each has at least one match.
    for (sign, length) in [(3, 1), (40, 2), (100, 3), (200, 5)] {
        let sequence: String = notations[sign].chars().skip(1).take(length).collect();
        let query = Query {
            filters: vec![NotationCriterion::Contains(sequence.clone())],
            ..Query::default()
        };
        let want = expected(|_, n| n.contains(&sequence));
        assert!(!want.is_empty());
        assert_eq!(found(&lexicon, &query), want, "sequence of {length}");
    }
}

#[test]
fn typed_notation_also_matches_and_whole_notation_ranks_first() {
    let (_dir, lexicon) = imported();
    let whole = fixture()[10].1.clone();
    let hits = all_hits(&lexicon, &Query::parse(&whole).unwrap());
    assert_eq!(hits[0].matched, MatchKind::NotationExact);
    assert_eq!(hits[0].entry.hamnosys, whole);
    assert_eq!(
        hits.iter()
            .map(|h| h.entry.hamnosys.clone())
            .collect::<BTreeSet<_>>(),
        expected(|_, n| n.contains(&whole))
            .into_iter()
            .map(|(_, n)| n)
            .collect()
    );
    // Text or notation: the CLI's single QUERY finds both kinds.
    let mixed = Query::parse(&format!("SymClass7 {whole}")).unwrap();
    let want = expected(|g, n| g.to_lowercase().contains("symclass7") || n.contains(&whole));
    assert_eq!(found(&lexicon, &mixed), want);
}

#[test]
fn pages_cover_the_results_once_in_order() {
    let (_dir, lexicon) = imported();
    let query = Query::text("dom");
    let everything = all_hits(&lexicon, &query);
    let mut paged = Vec::new();
    for page in 0.. {
        let results = lexicon
            .search(
                &query,
                Page {
                    offset: page * 7,
                    limit: 7,
                },
            )
            .unwrap();
        assert_eq!(results.total, everything.len());
        if results.hits.is_empty() {
            break;
        }
        paged.extend(results.hits);
    }
    assert_eq!(paged, everything);
}

#[test]
fn case_and_accents_do_not_matter_and_tags_and_notes_are_searched() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = Lexicon::open_or_create(dir.path().join("x.sqlite")).unwrap();
    let ecole = lexicon.create(EntryData::new("École", "\u{E001}")).unwrap();
    let arger = lexicon
        .create(EntryData {
            tags: vec!["Gefühl".into()],
            ..EntryData::new("ÄRGER", "\u{E002}")
        })
        .unwrap();
    let note = lexicon
        .create(EntryData {
            notes: "Regional variant from Łódź".into(),
            ..EntryData::new("STAD", "\u{E003}")
        })
        .unwrap();
    let ids = |q: &str| -> Vec<_> {
        all_hits(&lexicon, &Query::text(q))
            .into_iter()
            .map(|h| (h.entry.id, h.matched))
            .collect()
    };
    assert_eq!(ids("ecole"), [(ecole.id.clone(), MatchKind::GlossExact)]);
    assert_eq!(ids("e\u{301}co"), [(ecole.id, MatchKind::GlossPrefix)]);
    assert_eq!(ids("arg"), [(arger.id.clone(), MatchKind::GlossPrefix)]);
    assert_eq!(ids("GEFUHL"), [(arger.id, MatchKind::Tag)]);
    assert_eq!(ids("lodz"), [(note.id, MatchKind::Notes)]);
    assert!(ids("zzz").is_empty());
    assert_eq!(fold("Łódź"), "lodz");
}

#[test]
fn an_empty_query_lists_everything_in_gloss_order() {
    let (_dir, lexicon) = imported();
    let listed = lexicon.list(Page::first(10_000)).unwrap();
    assert_eq!(listed.total, fixture().len());
    let glosses: Vec<String> = listed.hits.iter().map(|h| fold(&h.entry.gloss)).collect();
    let mut sorted = glosses.clone();
    sorted.sort();
    assert_eq!(glosses, sorted);
}

#[test]
fn search_syntax_characters_are_plain_text() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = Lexicon::open_or_create(dir.path().join("x.sqlite")).unwrap();
    let quoted = lexicon
        .create(EntryData::new("SAY \"HI\" (NEAR)", "\u{E001}"))
        .unwrap();
    for text in [
        "\"",
        "\"hi\"",
        "(near)",
        "*",
        "near(",
        "{gloss}",
        "a:b",
        "' OR 1=1 --",
        "%",
        "_",
    ] {
        let results = lexicon.search(&Query::text(text), Page::first(10)).unwrap();
        let expected = fold(&quoted.data.gloss).contains(&fold(text));
        assert_eq!(results.total, usize::from(expected), "{text:?}");
    }
}

#[test]
fn handshape_and_location_filters_find_gestural_signs() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = Lexicon::open_or_create(dir.path().join("ngt.sqlite")).unwrap();
    let corpus = std::path::PathBuf::from("tests/corpora/ngt-gestural");
    lexicon
        .import_paths(std::slice::from_ref(&corpus), Duplicates::Keep, &mut |_| {})
        .unwrap();
    // The oracle reads the raw files: `handshape="flat"` also covers `second_handshape`.
    let files: Vec<String> = std::fs::read_dir(&corpus)
        .unwrap()
        .map(|f| f.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "sigml"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let gloss_of = |text: &str| -> String {
        let start = text.find("gloss=\"").unwrap() + 7;
        let end = start + text[start..].find('"').unwrap();
        text[start..end].replace("&amp;", "&")
    };
    for (query, attribute) in [
        ("handshape:hamflathand", "handshape=\"flat\""),
        ("location:hamchest", "location=\"chest\""),
        ("handshape:hamfinger2 location:hamforehead", ""),
    ] {
        let mut want: Vec<String> = files
            .iter()
            .filter(|text| {
                if attribute.is_empty() {
                    text.contains("handshape=\"finger2\"") && text.contains("location=\"forehead\"")
                } else {
                    text.contains(attribute)
                }
            })
            .map(|text| gloss_of(text))
            .collect();
        want.sort();
        let mut got: Vec<String> = all_hits(&lexicon, &Query::parse(query).unwrap())
            .into_iter()
            .map(|hit| hit.entry.gloss)
            .collect();
        got.sort();
        assert!(!want.is_empty(), "{query}");
        assert_eq!(got, want, "{query}");
    }
}
