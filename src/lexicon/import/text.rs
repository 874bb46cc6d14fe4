//! Reading a HamNoSys text file: one sign per line, either the bare notation or
//! `gloss<TAB>notation`, the notation as private-use characters or as comma-separated symbol
//! names. Blank lines separate nothing and are skipped; every other line is a sign, numbered
//! from 0.

use super::IncomingSign;
use crate::lexicon::entry::{EntryData, Source, StoredDiagnostic};
use crate::notation::names;

/// The signs of a text file, `file` being how the file is named in reports.
pub fn read_text(file: &str, text: &str) -> Vec<IncomingSign> {
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(number, line)| (number + 1, line.trim_end_matches('\r')))
        .filter(|(_, line)| !line.trim().is_empty())
        .collect();
    let count = lines.len();
    lines
        .into_iter()
        .enumerate()
        .map(|(index, (line_number, line))| read_line(file, index, count, line_number, line))
        .collect()
}

fn read_line(
    file: &str,
    index: usize,
    count: usize,
    line_number: usize,
    line: &str,
) -> IncomingSign {
    let (gloss, notation) = match line.split_once('\t') {
        Some((gloss, notation)) if !gloss.trim().is_empty() => {
            (gloss.trim().to_string(), notation.trim())
        }
        Some((_, notation)) => (super::fallback_gloss(file, index, count), notation.trim()),
        None => (super::fallback_gloss(file, index, count), line.trim()),
    };
    let mut import_diagnostics: Vec<StoredDiagnostic> = Vec::new();
    let hamnosys = if names::looks_like_names(notation) {
        let read = names::from_names(notation);
        import_diagnostics.extend(read.diagnostics.iter().map(StoredDiagnostic::from));
        read.text
    } else {
        notation.to_string()
    };
    let lossy = import_diagnostics.iter().any(|d| d.error);
    IncomingSign {
        data: EntryData {
            gloss,
            hamnosys,
            source: Some(Source {
                file: file.to_string(),
                index,
                original: lossy.then(|| line.to_string()),
            }),
            import_diagnostics,
            ..EntryData::default()
        },
        location: format!("line {line_number}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gloss_tab_notation_in_both_spellings() {
        let signs = read_text(
            "words.txt",
            "HOUSE\t\u{E001}\u{E020}\n\nTREE\thamfinger2,hamextfingeru\r\n",
        );
        assert_eq!(signs.len(), 2);
        assert_eq!(signs[0].data.gloss, "HOUSE");
        assert_eq!(signs[0].data.hamnosys, "\u{E001}\u{E020}");
        assert_eq!(signs[1].data.gloss, "TREE");
        assert_eq!(signs[1].data.hamnosys, "\u{E002}\u{E020}");
        assert_eq!(signs[1].location, "line 3");
        assert_eq!(signs[1].data.source.as_ref().unwrap().index, 1);
    }

    #[test]
    fn unknown_names_keep_the_original_line() {
        let signs = read_text("words.txt", "BAD\thamflathand,hampinchopen\n");
        let data = &signs[0].data;
        assert_eq!(data.hamnosys, "\u{E001}");
        assert!(data.import_diagnostics.iter().any(|d| d.error));
        assert_eq!(
            data.source.as_ref().unwrap().original.as_deref(),
            Some("BAD\thamflathand,hampinchopen")
        );
    }

    #[test]
    fn bare_lines_are_named_after_the_file() {
        let signs = read_text("dir/words.txt", "\u{E001}\n\u{E002}\n");
        assert_eq!(signs[0].data.gloss, "words #0");
        assert_eq!(signs[1].data.gloss, "words #1");
    }
}
