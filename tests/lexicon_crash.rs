//! A writer killed with SIGKILL in the middle of its writes leaves a sound lexicon holding
//! every entry it had committed, and no part of the batch it was in.
//!
//! The test runs this test binary again as the child (`CRASH_CHILD_DB` names the lexicon): the
//! child imports batches of signs, one transaction each, and prints a line after each commit.
//! The parent kills it while it is writing, then checks the file.

use signloom::lexicon::import::{Duplicates, IncomingSign};
use signloom::lexicon::{EntryData, Lexicon, Page, Query, Source};
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

const CHILD_ENV: &str = "CRASH_CHILD_DB";
const BATCH: usize = 200;
/// Commits the parent waits for before killing: enough that the child is well into its work.
const COMMITS_BEFORE_KILL: usize = 5;

fn batch(number: usize) -> Vec<IncomingSign> {
    (0..BATCH)
        .map(|i| IncomingSign {
            data: EntryData {
                source: Some(Source {
                    file: format!("batch{number}"),
                    index: i,
                    original: None,
                }),
                ..EntryData::new(
                    format!("B{number}-S{i}"),
                    "\u{E001}\u{E020}\u{E03E}\u{E052}",
                )
            },
            location: format!("sign {i}"),
        })
        .collect()
}

/// The child's work: batches of imports and single edits, forever, until killed.
#[test]
fn child_writer() {
    let Ok(path) = std::env::var(CHILD_ENV) else {
        return; // run as an ordinary test: nothing to do
    };
    let mut lexicon = Lexicon::open_or_create(&path).unwrap();
    let mut stdout = std::io::stdout();
    for number in 0.. {
        let report = lexicon
            .import_signs(batch(number), Duplicates::Skip, &mut |_| {})
            .unwrap();
        let mut first = lexicon.get(&report.imported[0].id).unwrap();
        first.data.notes = format!("edited after batch {number}");
        lexicon.update(&first).unwrap();
        writeln!(stdout, "COMMITTED {number}").unwrap();
        stdout.flush().unwrap();
    }
}

#[test]
fn a_writer_killed_mid_batch_leaves_every_committed_entry_and_a_sound_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("crash.sqlite");
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "child_writer", "--nocapture", "--test-threads=1"])
        .env(CHILD_ENV, &path)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut committed: Vec<usize> = Vec::new();
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    while committed.len() < COMMITS_BEFORE_KILL {
        let line = lines
            .next()
            .expect("the child writes until killed")
            .unwrap();
        if let Some(number) = line.strip_prefix("COMMITTED ") {
            committed.push(number.parse().unwrap());
        }
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    // Commits the child reported after the last line we read are in the pipe still.
    for line in lines.map_while(Result::ok) {
        if let Some(number) = line.strip_prefix("COMMITTED ") {
            committed.push(number.parse().unwrap());
        }
    }

    let connection = rusqlite::Connection::open(&path).unwrap();
    let check: String = connection
        .query_row("PRAGMA integrity_check", [], |row| row.get(0))
        .unwrap();
    assert_eq!(check, "ok");
    drop(connection);

    let lexicon = Lexicon::open(&path).unwrap();
    lexicon.integrity_check().unwrap();
    let last = *committed.last().unwrap();
    for number in &committed {
        let found = lexicon
            .search(
                &Query::text(format!("B{number}-S")),
                Page::first(10 * BATCH),
            )
            .unwrap();
        let prefixed = found
            .hits
            .iter()
            .filter(|hit| hit.entry.gloss.starts_with(&format!("B{number}-S")))
            .count();
        assert_eq!(prefixed, BATCH, "batch {number} complete");
    }
    // The batch being written when the kill came is all there or not there at all.
    let total = lexicon.count().unwrap();
    assert!(
        total == (last + 1) * BATCH || total == (last + 2) * BATCH,
        "{total} entries after {} committed batches",
        last + 1
    );
    let edited = lexicon
        .search(
            &Query::text(format!("edited after batch {last}")),
            Page::first(5),
        )
        .unwrap();
    assert_eq!(edited.total, 1, "the committed edit is there");
}
