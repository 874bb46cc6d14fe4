//! `signloom [FILE]`: the editor, on FILE (a HamNoSys text file) or on a new, empty sign.

use super::Status;
use anyhow::Context;
use signloom::app::{self, EditorOptions, Session};
use std::path::PathBuf;

/// Hidden: close the window after this many frames (the window smoke test in `.ci/run`).
const EXIT_AFTER_FRAMES_VAR: &str = "SIGNLOOM_EXIT_AFTER_FRAMES";

/// Starts the editor on FILE (or a new sign) and returns when its window is closed.
pub fn run(file: Option<PathBuf>) -> anyhow::Result<Status> {
    let session = match &file {
        Some(path) => Session::open(path)?,
        None => Session::new(),
    };
    let exit_after_frames =
        match std::env::var(EXIT_AFTER_FRAMES_VAR) {
            Ok(value) => Some(value.parse().with_context(|| {
                format!("{EXIT_AFTER_FRAMES_VAR}={value} is not a frame count")
            })?),
            Err(_) => None,
        };
    app::run(session, EditorOptions { exit_after_frames })
        .map_err(|error| anyhow::anyhow!("the editor window failed: {error}"))?;
    Ok(Status::Success)
}
