//! Helpers shared by the integration tests: run the real binary, build SiGML fixtures.

#![allow(
    dead_code,
    reason = "each test file uses a different subset of the helpers"
)]

use std::io::Write;
use std::process::{Command, Stdio};

/// What a run of `signloom` produced.
pub struct Run {
    /// Exit status (None if killed by a signal, which a test treats as a failure).
    pub code: Option<i32>,
    /// Standard output, as text.
    pub stdout: String,
    /// Standard error, as text.
    pub stderr: String,
}

/// Runs the binary with `args`, feeding `stdin`, in directory `dir`.
pub fn signloom_in(dir: &std::path::Path, args: &[&str], stdin: &str) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_signloom"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start signloom");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("write stdin");
    let output = child.wait_with_output().expect("run signloom");
    Run {
        code: output.status.code(),
        stdout: String::from_utf8(output.stdout).expect("stdout is UTF-8"),
        stderr: String::from_utf8(output.stderr).expect("stderr is UTF-8"),
    }
}

/// Runs the binary in the current directory.
pub fn signloom(args: &[&str], stdin: &str) -> Run {
    signloom_in(&std::env::current_dir().expect("cwd"), args, stdin)
}

/// A well-formed one-handed sign: flat hand, fingers up, palm left, at the chest, moving out.
pub const FLAT_AT_CHEST: &str = "\u{E001}\u{E020}\u{E03E}\u{E052}\u{E089}";

/// An `hns_sign` element for a gloss and a list of element names.
pub fn hns_sign(gloss: &str, elements: &[&str]) -> String {
    let manual: String = elements.iter().map(|name| format!("<{name}/>")).collect();
    format!("<hns_sign gloss=\"{gloss}\"><hamnosys_manual>{manual}</hamnosys_manual></hns_sign>")
}

/// A `<sigml>` document around some units.
pub fn sigml(units: &[String]) -> String {
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<sigml>\n{}\n</sigml>\n",
        units.join("\n")
    )
}

/// The element names of a PUA string, as signloom writes them (`hamUpperarm`).
pub fn element_names(text: &str) -> Vec<&'static str> {
    text.chars()
        .map(|c| {
            let symbol = signloom::notation::symbols::by_char(c).expect("a HamNoSys symbol");
            signloom::sigml::names::written_name(symbol)
        })
        .collect()
}

/// Parses check's JSON lines.
pub fn json_lines(stdout: &str) -> Vec<serde_json::Value> {
    stdout
        .lines()
        .map(|line| serde_json::from_str(line).unwrap_or_else(|e| panic!("{e}: {line}")))
        .collect()
}
