//! `signloom avatar show [--avatar NAME|PATH] --format json`: the avatar's measurements, rest
//! joint centres, sites and neutral-space grid as one JSON document.
//! `signloom avatar derive [--avatar NAME|PATH] -o OUTPUT`: writes the avatar with every site
//! re-derived from its measurements (after editing measurements, or to start calibrating).

use super::Status;
use anyhow::Context;
use clap::{Args, Subcommand, ValueEnum};
use signloom::avatar::{self, AvatarLibrary, AvatarSummary};
use std::io::Write;
use std::path::PathBuf;

/// `signloom avatar …`
#[derive(Args)]
pub struct AvatarArgs {
    #[command(subcommand)]
    command: AvatarCommand,
}

#[derive(Subcommand)]
enum AvatarCommand {
    /// Print the avatar's measurements, joints, sites and neutral-space grid.
    Show {
        /// An avatar name (from avatars/) or the path of an avatar file.
        #[arg(long, value_name = "NAME|PATH")]
        avatar: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
    },
    /// Write the avatar with every site re-derived from its measurements.
    Derive {
        /// An avatar name (from avatars/) or the path of an avatar file.
        #[arg(long, value_name = "NAME|PATH")]
        avatar: Option<String>,
        /// The file to write (`-` = standard output).
        #[arg(short, long, value_name = "OUTPUT")]
        output: PathBuf,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Json,
}

/// Runs `signloom avatar …`.
pub fn run(args: AvatarArgs) -> anyhow::Result<Status> {
    let library = AvatarLibrary::standard();
    match args.command {
        AvatarCommand::Show {
            avatar,
            format: Format::Json,
        } => {
            let (source, loaded) = library.load(avatar.as_deref())?;
            report_warnings(&loaded.warnings);
            let summary = AvatarSummary::new(&loaded.avatar, &source.to_string());
            let mut stdout = std::io::stdout().lock();
            let written = serde_json::to_writer(&mut stdout, &summary)
                .map_err(std::io::Error::from)
                .and_then(|()| writeln!(stdout));
            match written {
                // A reader that stops early (`| head`) is not an error of ours.
                Err(error) if error.kind() == std::io::ErrorKind::BrokenPipe => Ok(Status::Success),
                other => other
                    .map(|()| Status::Success)
                    .context("writing the avatar description"),
            }
        }
        AvatarCommand::Derive { avatar, output } => {
            let (_, loaded) = library.load(avatar.as_deref())?;
            report_warnings(&loaded.warnings);
            let rederived = loaded.avatar.rederived().with_rounded_sites();
            if output.as_os_str() == "-" {
                print!("{}", avatar::to_toml(&rederived));
            } else {
                avatar::save(&rederived, &output)
                    .with_context(|| format!("writing {}", output.display()))?;
            }
            Ok(Status::Success)
        }
    }
}

fn report_warnings(warnings: &[avatar::AvatarWarning]) {
    for warning in warnings {
        eprintln!("{warning}");
    }
}
