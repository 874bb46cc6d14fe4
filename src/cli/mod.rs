//! The subcommands of the `signloom` binary, one file each.

pub mod avatar;
pub mod check;
pub mod convert;
pub mod editor;
pub mod input;
pub mod lexicon;
pub mod render;

use std::process::ExitCode;

/// How a command ended, as the exit status documented in docs/cli.md.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Everything was processed; warnings are allowed.
    Success,
    /// Some input had errors; the rest was still processed and written.
    InputErrors,
    /// The command could not run (unreadable file, bad arguments).
    CouldNotRun,
}

impl From<Status> for ExitCode {
    fn from(status: Status) -> ExitCode {
        ExitCode::from(match status {
            Status::Success => 0,
            Status::InputErrors => 1,
            Status::CouldNotRun => 2,
        })
    }
}
