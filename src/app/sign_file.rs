//! HamNoSys text files (docs/cli.md): one sign per line, either the bare notation or
//! `gloss<TAB>notation`, the notation as private-use characters or as comma-separated symbol
//! names. Reading never drops a sign: a name that is not a symbol is reported with its line.

use crate::notation::names;

/// One sign read from a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileSign {
    /// The gloss, empty if the line had none.
    pub gloss: String,
    /// The notation as private-use text.
    pub text: String,
}

/// A problem found while reading a file, with the line it is on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileProblem {
    /// Line number, from 1.
    pub line: usize,
    /// What is wrong, in words.
    pub message: String,
}

/// Reads a HamNoSys text file. Blank lines separate nothing and are skipped; every other line
/// is one sign, in file order.
pub fn read(source: &str) -> (Vec<FileSign>, Vec<FileProblem>) {
    let mut signs = Vec::new();
    let mut problems = Vec::new();
    for (index, line) in source.lines().enumerate() {
        let line = line.trim_end_matches('\r');
        if line.trim().is_empty() {
            continue;
        }
        let (gloss, notation) = match line.split_once('\t') {
            Some((gloss, notation)) => (gloss.trim().to_owned(), notation),
            None => (String::new(), line),
        };
        let text = if names::looks_like_names(notation) {
            let read = names::from_names(notation);
            problems.extend(read.diagnostics.iter().map(|d| FileProblem {
                line: index + 1,
                message: d.to_string(),
            }));
            read.text
        } else {
            notation.trim().to_owned()
        };
        signs.push(FileSign { gloss, text });
    }
    (signs, problems)
}

/// Writes signs as a HamNoSys text file, `gloss<TAB>notation` (bare notation when there is
/// no gloss), one per line.
pub fn write(signs: &[FileSign]) -> String {
    signs
        .iter()
        .map(|sign| {
            if sign.gloss.is_empty() {
                format!("{}\n", sign.text)
            } else {
                format!("{}\t{}\n", sign.gloss, sign.text)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_bare_glossed_and_named_lines() {
        let (signs, problems) =
            read("\u{E001}\u{E020}\nHOUSE\t\u{E009}\n\nTREE\thamflathand,hamextfingeru\n");
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(signs.len(), 3);
        assert_eq!(signs[0].gloss, "");
        assert_eq!(signs[1].gloss, "HOUSE");
        assert_eq!(signs[2].text, "\u{E001}\u{E020}");
    }

    #[test]
    fn unknown_names_are_reported_with_their_line() {
        let (signs, problems) = read("A\thamflathand\nB\thamflathand,hamwrong\n");
        assert_eq!(signs.len(), 2);
        assert_eq!(problems.len(), 1);
        assert_eq!(problems[0].line, 2);
        assert!(problems[0].message.contains("hamwrong"));
    }

    #[test]
    fn write_then_read_gives_the_same_signs() {
        let signs = vec![
            FileSign {
                gloss: "HOUSE".into(),
                text: "\u{E009}\u{E0E9}".into(),
            },
            FileSign {
                gloss: String::new(),
                text: "\u{E001}".into(),
            },
        ];
        assert_eq!(read(&write(&signs)).0, signs);
    }
}
