//! `signloom lexicon import|export|list|search --db PATH …` (docs/cli.md).
//!
//! `import` creates the database if needed and reads every INPUT (files, folders of `.sigml`
//! files, `-`) in one transaction; it prints one line per duplicate and per unreadable file and
//! a summary, and exits 1 when a file could not be read or a sign came in with errors (it is
//! still imported, as a draft). `export` writes the lexicon, or the entries a QUERY finds, as
//! one SiGML document (`-o OUT.sigml`, `-` for standard output) or, with `--each`, one file per
//! sign into the folder `-o` names. `list` and `search` write one line per entry: text
//! `ID<TAB>STATUS<TAB>GLOSS<TAB>HAMNOSYS<TAB>N diagnostics`, or the JSON objects of docs/cli.md.

use super::Status;
use super::input::{STDIO, write_output};
use anyhow::Context;
use serde::Serialize;
use signloom::lexicon::import::{self, Duplicates, ImportProgress, ImportReport};
use signloom::lexicon::{EntryId, Lexicon, Page, Query, SearchResults, Selection, export_files};
use std::io::{IsTerminal, Read, Write};
use std::path::PathBuf;

/// Arguments of `signloom lexicon`.
#[derive(Debug, clap::Args)]
pub struct LexiconArgs {
    /// What to do with the lexicon.
    #[command(subcommand)]
    pub command: LexiconCommand,
}

/// The lexicon subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum LexiconCommand {
    /// Import SiGML files, folders of them, or HamNoSys text files (creates the database).
    Import {
        /// The lexicon database.
        #[arg(long)]
        db: PathBuf,
        /// Import signs already in the lexicon (same gloss and notation) again instead of
        /// skipping them; they are reported either way.
        #[arg(long)]
        keep_duplicates: bool,
        /// .sigml files, folders of them, HamNoSys text files, or - for standard input.
        #[arg(required = true, value_name = "INPUT")]
        inputs: Vec<String>,
    },
    /// Export the lexicon, or what QUERY finds, as SiGML.
    Export {
        /// The lexicon database.
        #[arg(long)]
        db: PathBuf,
        /// Export only the entries this search finds (see `search`).
        query: Option<String>,
        /// Export only these entries (repeatable), in this order.
        #[arg(long = "id", value_name = "ID", conflicts_with = "query")]
        ids: Vec<String>,
        /// Write one .sigml file per sign into the folder OUTPUT.
        #[arg(long)]
        each: bool,
        /// Where to write (- for standard output; with --each, a folder).
        #[arg(short = 'o', long = "output", value_name = "OUTPUT")]
        output: String,
    },
    /// List every entry in gloss order.
    List {
        /// The lexicon database.
        #[arg(long)]
        db: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Search glosses, tags, notes and notation, best match first.
    Search {
        /// The lexicon database.
        #[arg(long)]
        db: PathBuf,
        /// Free text; HamNoSys characters also match notation; `handshape:NAME`,
        /// `location:NAME`, `movement:NAME`, `notation:NAME,NAME`, `status:STATUS` filter.
        query: String,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// At most this many results.
        #[arg(long)]
        limit: Option<usize>,
    },
}

/// Output formats of `list` and `search`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One tab-separated line per entry.
    Text,
    /// One JSON object per entry, one per line.
    Json,
}

/// Runs `lexicon …`.
pub fn run(args: &LexiconArgs) -> anyhow::Result<Status> {
    match &args.command {
        LexiconCommand::Import {
            db,
            keep_duplicates,
            inputs,
        } => run_import(db, *keep_duplicates, inputs),
        LexiconCommand::Export {
            db,
            query,
            ids,
            each,
            output,
        } => run_export(db, query.as_deref(), ids, *each, output),
        LexiconCommand::List { db, format } => {
            let lexicon = Lexicon::open(db)?;
            print_entries(&lexicon.list(Page::first(usize::MAX >> 1))?, *format)
        }
        LexiconCommand::Search {
            db,
            query,
            format,
            limit,
        } => {
            let lexicon = Lexicon::open(db)?;
            let query = Query::parse(query)?;
            let page = Page::first(limit.unwrap_or(usize::MAX >> 1));
            print_entries(&lexicon.search(&query, page)?, *format)
        }
    }
}

fn run_import(db: &PathBuf, keep_duplicates: bool, inputs: &[String]) -> anyhow::Result<Status> {
    let mut lexicon = Lexicon::open_or_create(db)?;
    let paths: Vec<PathBuf> = inputs
        .iter()
        .filter(|input| *input != STDIO)
        .map(PathBuf::from)
        .collect();
    let (mut signs, unreadable) = import::read_paths(&paths);
    if inputs.iter().any(|input| input == STDIO) {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .context("cannot read standard input as UTF-8 text")?;
        signs.extend(import::read_source(STDIO, &text).map_err(anyhow::Error::msg)?);
    }
    let duplicates = if keep_duplicates {
        Duplicates::Keep
    } else {
        Duplicates::Skip
    };
    let show_progress = std::io::stderr().is_terminal();
    let mut progress = |step: ImportProgress| {
        if show_progress {
            eprint!("\rimporting: {}/{} signs", step.done, step.total);
            if step.done == step.total {
                eprintln!();
            }
        }
    };
    let mut report = lexicon.import_signs(signs, duplicates, &mut progress)?;
    report.unreadable = unreadable;
    print_import_report(&report)?;
    Ok(
        if report.unreadable.is_empty() && report.with_errors() == 0 {
            Status::Success
        } else {
            Status::InputErrors
        },
    )
}

fn print_import_report(report: &ImportReport) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    for file in &report.unreadable {
        writeln!(
            out,
            "{}: not imported: {}",
            file.path.display(),
            file.reason
        )?;
    }
    for sign in report.imported.iter().filter(|sign| sign.errors > 0) {
        writeln!(
            out,
            "{}:{}: sign {} \"{}\": imported as a draft with {} error(s)",
            sign.file, sign.location, sign.index, sign.gloss, sign.errors
        )?;
    }
    for duplicate in &report.duplicates {
        let what = if duplicate.kept {
            "imported again"
        } else {
            "skipped"
        };
        writeln!(
            out,
            "{}: sign {} \"{}\": duplicate of entry {} ({what})",
            duplicate.file, duplicate.index, duplicate.gloss, duplicate.existing
        )?;
    }
    writeln!(
        out,
        "{} signs imported ({} with errors), {} duplicates, {} files not readable",
        report.imported.len(),
        report.with_errors(),
        report.duplicates.len(),
        report.unreadable.len()
    )?;
    Ok(())
}

fn run_export(
    db: &PathBuf,
    query: Option<&str>,
    ids: &[String],
    each: bool,
    output: &str,
) -> anyhow::Result<Status> {
    let lexicon = Lexicon::open(db)?;
    let selection = if !ids.is_empty() {
        let ids = ids
            .iter()
            .map(|id| id.parse::<EntryId>().map_err(anyhow::Error::msg))
            .collect::<anyhow::Result<Vec<_>>>()?;
        Selection::Entries(ids)
    } else {
        match query {
            Some(query) => Selection::Search(Query::parse(query)?),
            None => Selection::All,
        }
    };
    if each {
        let entries = lexicon.select(&selection)?;
        let files = export_files(&entries, std::path::Path::new(output))?;
        eprintln!("{} files written to {output}", files.len());
    } else {
        write_output(output, &lexicon.export_document(&selection)?)?;
    }
    Ok(Status::Success)
}

/// One entry as `list`/`search --format json` write it (docs/cli.md).
#[derive(Serialize)]
struct EntryLine<'a> {
    id: &'a str,
    gloss: &'a str,
    hamnosys: &'a str,
    status: &'a str,
    diagnostics: usize,
}

/// Writes the entries; a reader that stops early (`| head`) is not an error.
fn print_entries(results: &SearchResults, format: Format) -> anyhow::Result<Status> {
    match write_entries(results, format) {
        Err(error) if error.kind() == std::io::ErrorKind::BrokenPipe => Ok(Status::Success),
        Err(error) => Err(error).context("cannot write to standard output"),
        Ok(()) => Ok(Status::Success),
    }
}

fn write_entries(results: &SearchResults, format: Format) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    for hit in &results.hits {
        let entry = &hit.entry;
        match format {
            Format::Json => {
                let line = EntryLine {
                    id: entry.id.as_str(),
                    gloss: &entry.gloss,
                    hamnosys: &entry.hamnosys,
                    status: entry.status.as_str(),
                    diagnostics: entry.diagnostics,
                };
                writeln!(out, "{}", serde_json::to_string(&line)?)?;
            }
            Format::Text => writeln!(
                out,
                "{}\t{}\t{}\t{}\t{} diagnostics",
                entry.id,
                entry.status.as_str(),
                entry.gloss,
                entry.hamnosys,
                entry.diagnostics
            )?,
        }
    }
    out.flush()
}
