//! The `signloom` program: with no subcommand, the editor; otherwise the batch command line
//! whose forms are the contract in docs/cli.md.
//!
//! Exit status: 0 success (warnings allowed), 1 some input had errors (the rest was still
//! processed), 2 the command could not run.

mod cli;

use clap::Parser;
use std::path::PathBuf;
use std::process::ExitCode;

/// signloom: HamNoSys 4 and SiGML editor with a synthesized signing avatar.
#[derive(Parser)]
#[command(
    name = "signloom",
    version,
    about,
    args_conflicts_with_subcommands = true
)]
struct Args {
    /// A .sigml file, a HamNoSys text file, or a lexicon database to open in the editor.
    file: Option<PathBuf>,
    /// A batch command instead of the editor.
    #[command(subcommand)]
    command: Option<Command>,
}

/// The batch commands (docs/cli.md).
#[derive(clap::Subcommand)]
enum Command {
    /// Report every sign's errors and warnings.
    Check(cli::check::CheckArgs),
    /// Convert signs between HNS-SiGML and HamNoSys text.
    Convert(cli::convert::ConvertArgs),
    /// Show or re-derive an avatar (measurements, joints, sites, neutral space).
    Avatar(cli::avatar::AvatarArgs),
    /// Import, export, list and search lexicon databases.
    Lexicon(cli::lexicon::LexiconArgs),
    /// Render the avatar performing the signs to PNG (one time, or every frame).
    Render(cli::render::RenderArgs),
}

fn main() -> ExitCode {
    let args = Args::parse();
    let outcome = match args.command {
        None => cli::editor::run(args.file),
        Some(Command::Check(check)) => cli::check::run(&check),
        Some(Command::Convert(convert)) => cli::convert::run(&convert),
        Some(Command::Avatar(command)) => cli::avatar::run(command),
        Some(Command::Lexicon(lexicon)) => cli::lexicon::run(&lexicon),
        Some(Command::Render(render)) => cli::render::run(&render),
    };
    match outcome {
        Ok(status) => status.into(),
        Err(error) => {
            eprintln!("signloom: {error:#}");
            cli::Status::CouldNotRun.into()
        }
    }
}
