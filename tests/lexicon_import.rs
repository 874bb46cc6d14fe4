//! Import and export on real data: the NGT gestural corpus (2,203 files) and a 324-sign HNS
//! document survive import → export with every sign, gloss and symbol; duplicates are found;
//! broken signs come in as drafts with their diagnostics and go out again unchanged.

use signloom::lexicon::import::{Duplicates, ImportProgress};
use signloom::lexicon::{Lexicon, Selection, Status, export_files};
use signloom::sigml::{self, SignBody};
use std::path::{Path, PathBuf};

const NGT: &str = "tests/corpora/ngt-gestural";
const HNS: &str = "tests/corpora/lexicon-hearai/hearai.sigml";

fn lexicon(dir: &Path) -> Lexicon {
    Lexicon::open_or_create(dir.join("lexicon.sqlite")).unwrap()
}

/// (gloss, canonical XML of the sign's element, HamNoSys) of every sign in a SiGML text.
fn signs_of(text: &str) -> Vec<(String, String, String)> {
    let document = sigml::read(text).unwrap();
    document
        .signs()
        .map(|sign| {
            let element = match &sign.body {
                SignBody::Hns(hns) => sigml::write::hns_element(hns),
                SignBody::Gestural(e) | SignBody::Other(e) => e.clone(),
            };
            let mut xml = String::new();
            sigml::tree::write_element(&element, 0, &mut xml);
            let hamnosys = match &sign.body {
                SignBody::Hns(hns) => hns.text(),
                _ => String::new(),
            };
            (sign.gloss().to_string(), xml, hamnosys)
        })
        .collect()
}

fn sorted<T: Ord>(mut items: Vec<T>) -> Vec<T> {
    items.sort();
    items
}

#[test]
fn the_ngt_corpus_round_trips_through_a_lexicon() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = lexicon(dir.path());
    let report = lexicon
        .import_paths(&[PathBuf::from(NGT)], Duplicates::Skip, &mut |_| {})
        .unwrap();
    let mut originals = Vec::new();
    for file in std::fs::read_dir(NGT).unwrap() {
        let path = file.unwrap().path();
        if path.extension().is_some_and(|e| e == "sigml") {
            originals.extend(signs_of(&std::fs::read_to_string(&path).unwrap()));
        }
    }
    assert_eq!(originals.len(), 2203);
    assert!(report.unreadable.is_empty(), "{:?}", report.unreadable);
    assert_eq!(
        report.imported.len() + report.duplicates.len(),
        originals.len()
    );
    assert_eq!(lexicon.count().unwrap(), report.imported.len());
    // Duplicates are signs whose gloss and element are both already there; keep them to
    // compare everything.
    let dir2 = tempfile::tempdir().unwrap();
    let mut everything = self::lexicon(dir2.path());
    everything
        .import_paths(&[PathBuf::from(NGT)], Duplicates::Keep, &mut |_| {})
        .unwrap();
    let exported = everything.export_document(&Selection::All).unwrap();
    assert_eq!(sorted(signs_of(&exported)), sorted(originals));
}

#[test]
fn a_multi_sign_hns_document_round_trips_with_every_symbol() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = lexicon(dir.path());
    let original = std::fs::read_to_string(HNS).unwrap();
    let report = lexicon
        .import_paths(&[PathBuf::from(HNS)], Duplicates::Skip, &mut |_| {})
        .unwrap();
    assert_eq!(report.imported.len(), 324);
    assert!(report.duplicates.is_empty());
    let exported = lexicon.export_document(&Selection::All).unwrap();
    let before = signs_of(&original);
    let after = signs_of(&exported);
    assert_eq!(sorted(after.clone()), sorted(before));
    // Every symbol: the notation of each sign is unchanged, element for element.
    assert!(after.iter().all(|(_, _, hamnosys)| !hamnosys.is_empty()));
}

#[test]
fn importing_the_same_signs_again_reports_every_duplicate() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = lexicon(dir.path());
    let paths = [PathBuf::from(HNS)];
    let first = lexicon
        .import_paths(&paths, Duplicates::Skip, &mut |_| {})
        .unwrap();
    let again = lexicon
        .import_paths(&paths, Duplicates::Skip, &mut |_| {})
        .unwrap();
    assert!(again.imported.is_empty());
    assert_eq!(again.duplicates.len(), 324);
    let ids: Vec<_> = first.imported.iter().map(|s| s.id.clone()).collect();
    assert!(
        again
            .duplicates
            .iter()
            .all(|d| ids.contains(&d.existing) && !d.kept)
    );
    assert_eq!(lexicon.count().unwrap(), 324);
    let kept = lexicon
        .import_paths(&paths, Duplicates::Keep, &mut |_| {})
        .unwrap();
    assert_eq!(kept.imported.len(), 324);
    assert!(kept.duplicates.iter().all(|d| d.kept));
}

#[test]
fn broken_signs_come_in_as_drafts_with_diagnostics_and_go_out_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("broken.sigml");
    std::fs::write(
        &file,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<sigml>
  <hns_sign gloss="TYPO" duration="0.8">
    <hamnosys_manual>
      <hamflathand/>
      <hampinchopen/>
      <hamchest/>
    </hamnosys_manual>
  </hns_sign>
  <hns_sign gloss="EMPTY">
    <hamnosys_manual/>
  </hns_sign>
  <hns_sign gloss="">
    <hamnosys_manual><hamfist/></hamnosys_manual>
  </hns_sign>
</sigml>
"#,
    )
    .unwrap();
    let mut lexicon = lexicon(dir.path());
    let report = lexicon
        .import_paths(std::slice::from_ref(&file), Duplicates::Skip, &mut |_| {})
        .unwrap();
    assert_eq!(report.imported.len(), 3, "nothing is dropped");
    assert!(report.imported[0].errors > 0);
    assert!(report.imported[1].errors > 0);
    assert_eq!(report.imported[2].gloss, "broken #2");
    assert!(
        report.imported[2].diagnostics > 0,
        "the missing gloss is noted"
    );
    for sign in &report.imported {
        assert_eq!(lexicon.get(&sign.id).unwrap().data.status, Status::Draft);
    }
    let typo = lexicon.get(&report.imported[0].id).unwrap();
    assert!(
        typo.diagnostics
            .iter()
            .any(|d| d.message.contains("hampinchopen"))
    );
    let exported = lexicon
        .export_document(&Selection::Entries(vec![typo.id.clone()]))
        .unwrap();
    assert!(exported.contains("<hampinchopen/>"), "{exported}");
    assert!(exported.contains("duration=\"0.8\""), "{exported}");
}

#[test]
fn progress_is_reported_and_unreadable_files_do_not_stop_the_rest() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("latin1.txt");
    std::fs::write(&bad, b"HUIS\t\xE9\n").unwrap();
    let not_sigml = dir.path().join("html.sigml");
    std::fs::write(&not_sigml, "<html><body/></html>").unwrap();
    let mut lexicon = lexicon(dir.path());
    let mut seen: Vec<ImportProgress> = Vec::new();
    let report = lexicon
        .import_paths(
            &[bad.clone(), PathBuf::from(HNS), not_sigml.clone()],
            Duplicates::Skip,
            &mut |progress| seen.push(progress),
        )
        .unwrap();
    assert_eq!(report.imported.len(), 324);
    let unreadable: Vec<_> = report.unreadable.iter().map(|u| u.path.clone()).collect();
    assert_eq!(unreadable, [bad, not_sigml]);
    assert!(report.unreadable[0].reason.contains("UTF-8"));
    assert!(report.unreadable[1].reason.contains("<html>"));
    let done: Vec<usize> = seen.iter().map(|p| p.done).collect();
    assert_eq!(done, [100, 200, 300, 324]);
    assert!(seen.iter().all(|p| p.total == 324));
}

#[test]
fn one_file_per_sign_with_safe_unique_names() {
    let dir = tempfile::tempdir().unwrap();
    let mut lexicon = lexicon(dir.path());
    lexicon
        .import_paths(&[PathBuf::from(HNS)], Duplicates::Skip, &mut |_| {})
        .unwrap();
    let entries = lexicon.select(&Selection::All).unwrap();
    let out = dir.path().join("out");
    let files = export_files(&entries, &out).unwrap();
    assert_eq!(files.len(), 324);
    let names: std::collections::HashSet<_> = files
        .iter()
        .map(|f| f.file_name().unwrap().to_owned())
        .collect();
    assert_eq!(names.len(), 324);
    for (file, entry) in files.iter().zip(&entries) {
        let signs = signs_of(&std::fs::read_to_string(file).unwrap());
        assert_eq!(signs.len(), 1);
        assert_eq!(signs[0].0, entry.data.gloss);
        assert_eq!(signs[0].2, entry.data.hamnosys);
    }
}
