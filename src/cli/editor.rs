//! `signloom [FILE]`: the editor. Until the editor lands this prints what the program can do.

use super::Status;
use std::path::PathBuf;

/// Starts the editor on FILE (or the starter lexicon).
pub fn run(_file: Option<PathBuf>) -> anyhow::Result<Status> {
    use clap::CommandFactory;
    crate::Args::command().print_help()?;
    Ok(Status::Success)
}
