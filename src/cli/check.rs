//! `signloom check [--format text|json] INPUT...`: every sign's diagnostics.
//!
//! Text: one line per diagnostic,
//! `FILE:LINE:COLUMN: SEVERITY: sign INDEX "GLOSS" symbols START..END: MESSAGE | near: …`,
//! then the summary `N signs: K ok, E with errors, W with warnings`, where the three counts
//! split the signs: ok = no diagnostic at all, with errors = at least one error, with warnings
//! = warnings only. JSON: one object per sign, one per line, as docs/cli.md specifies.
//! A file that is not readable SiGML (malformed XML) has no signs; it is reported on its own
//! line (text) or on standard error (json), and makes the exit status 1.

use super::Status;
use super::input::{self, Input};
use serde::Serialize;
use signloom::sigml::{self, Diagnosed, HnsSign, SigmlDiagnostic, Sign, SignBody};
use std::fmt::Write as _;

/// How many symbol names are shown on each side of a diagnostic's symbols: enough to recognise
/// the place in the sign, short enough to keep the line readable.
const CONTEXT_SYMBOLS: usize = 2;

/// Output formats of `check`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One line per diagnostic and a summary line.
    Text,
    /// One JSON object per sign, one per line.
    Json,
}

/// Arguments of `signloom check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// .sigml files, HamNoSys text files (one sign per line, optionally gloss<TAB>hamnosys), or
    /// - for standard input.
    #[arg(required = true, value_name = "INPUT")]
    pub inputs: Vec<String>,
}

/// Runs `check`.
pub fn run(args: &CheckArgs) -> anyhow::Result<Status> {
    let inputs = input::read_inputs(&args.inputs)?;
    let mut out = String::new();
    let mut summary = Summary::default();
    for input in &inputs {
        check_input(input, args.format, &mut out, &mut summary)?;
    }
    if args.format == Format::Text {
        if summary.unreadable > 0 {
            let files = if summary.unreadable == 1 {
                "file"
            } else {
                "files"
            };
            let _ = writeln!(
                out,
                "{} {files} could not be read as SiGML",
                summary.unreadable
            );
        }
        let _ = writeln!(
            out,
            "{} signs: {} ok, {} with errors, {} with warnings",
            summary.signs, summary.ok, summary.with_errors, summary.with_warnings
        );
    }
    input::write_output(input::STDIO, &out)?;
    Ok(if summary.with_errors > 0 || summary.unreadable > 0 {
        Status::InputErrors
    } else {
        Status::Success
    })
}

#[derive(Default)]
struct Summary {
    signs: usize,
    ok: usize,
    with_errors: usize,
    with_warnings: usize,
    unreadable: usize,
}

fn check_input(
    input: &Input,
    format: Format,
    out: &mut String,
    summary: &mut Summary,
) -> anyhow::Result<()> {
    let document = match &input.document {
        Ok(document) => document,
        Err(error) => {
            summary.unreadable += 1;
            let line = format!(
                "{}:{}: error: {}",
                input.name,
                error.position(),
                error.message()
            );
            match format {
                Format::Text => {
                    out.push_str(&line);
                    out.push('\n');
                }
                Format::Json => eprintln!("{line}"),
            }
            return Ok(());
        }
    };
    for remark in &document.diagnostics {
        let line = format!(
            "{}:{}: {}: {}",
            input.name,
            remark.position,
            remark.diagnostic.severity.as_str(),
            remark.diagnostic.message
        );
        match format {
            Format::Text => {
                out.push_str(&line);
                out.push('\n');
            }
            Format::Json => eprintln!("{line}"),
        }
    }
    for (index, sign) in document.signs().enumerate() {
        let diagnosed = sigml::diagnose(sign);
        summary.signs += 1;
        if diagnosed.diagnostics.is_empty() {
            summary.ok += 1;
        } else if diagnosed.is_ok() {
            summary.with_warnings += 1;
        } else {
            summary.with_errors += 1;
        }
        match format {
            Format::Text => {
                for diagnostic in &diagnosed.diagnostics {
                    out.push_str(&text_line(&input.name, index, sign, diagnostic));
                    out.push('\n');
                }
            }
            Format::Json => {
                let line = json_line(&input.name, index, sign, &diagnosed)?;
                out.push_str(&line);
                out.push('\n');
            }
        }
    }
    Ok(())
}

/// One diagnostic as a line of text (also what `convert` prints on standard error).
pub fn text_line(file: &str, index: usize, sign: &Sign, diagnostic: &SigmlDiagnostic) -> String {
    let d = &diagnostic.diagnostic;
    let mut line = format!(
        "{file}:{}: {}: sign {index} \"{}\"",
        diagnostic.position,
        d.severity.as_str(),
        sign.gloss()
    );
    if diagnostic.at_symbols {
        let _ = write!(line, " symbols {}..{}", d.span.start, d.span.end);
    }
    let _ = write!(line, ": {}", d.text());
    if let (true, SignBody::Hns(hns)) = (diagnostic.at_symbols, &sign.body) {
        let _ = write!(line, " | near: {}", context(hns, d.span));
    }
    line
}

/// The symbol names around `span`, the span's own in brackets (`^` marks a point between
/// symbols).
fn context(sign: &HnsSign, span: signloom::notation::Span) -> String {
    let names = sign.symbol_names();
    let start = span.start.min(names.len());
    let end = span.end.clamp(start, names.len());
    let before = &names[start.saturating_sub(CONTEXT_SYMBOLS)..start];
    let inside = &names[start..end];
    let after = &names[end..(end + CONTEXT_SYMBOLS).min(names.len())];
    let mut parts: Vec<String> = Vec::new();
    if start > CONTEXT_SYMBOLS {
        parts.push("…".to_string());
    }
    parts.extend(before.iter().cloned());
    if inside.is_empty() {
        parts.push("^".to_string());
    } else {
        parts.push(format!("[{}]", inside.join(" ")));
    }
    parts.extend(after.iter().cloned());
    if end + CONTEXT_SYMBOLS < names.len() {
        parts.push("…".to_string());
    }
    parts.join(" ")
}

#[derive(Serialize)]
struct JsonSign<'a> {
    file: &'a str,
    index: usize,
    gloss: &'a str,
    hamnosys: &'a str,
    ok: bool,
    diagnostics: Vec<JsonDiagnostic>,
}

#[derive(Serialize)]
struct JsonDiagnostic {
    severity: &'static str,
    start: usize,
    end: usize,
    message: String,
}

fn json_line(
    file: &str,
    index: usize,
    sign: &Sign,
    diagnosed: &Diagnosed,
) -> serde_json::Result<String> {
    let record = JsonSign {
        file,
        index,
        gloss: sign.gloss(),
        hamnosys: &diagnosed.hamnosys,
        ok: diagnosed.is_ok(),
        diagnostics: diagnosed
            .diagnostics
            .iter()
            .map(|d| JsonDiagnostic {
                severity: d.diagnostic.severity.as_str(),
                start: d.diagnostic.span.start,
                end: d.diagnostic.span.end,
                message: d.diagnostic.text(),
            })
            .collect(),
    };
    serde_json::to_string(&record)
}
