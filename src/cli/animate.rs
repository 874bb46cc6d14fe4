//! `signloom animate INPUT [--avatar NAME|PATH] [--fps N] [--format json|bvh|summary] [--each]
//! -o OUTPUT`: performs the signs of INPUT on an avatar and writes the animation.
//!
//! json: the positions document of docs/cli.md (`export::PositionsDocument`); with `--each`,
//! `{"animations": [...]}` with one document per sign, each performed alone from rest. bvh:
//! one BVH file (`export::write_bvh`); with `--each`, OUTPUT is a folder that receives one
//! `INDEX-GLOSS.bvh` per sign. summary: one JSON object per sign, one per line, with the
//! synthesis warnings and the metrics' (`metrics::report`).
//!
//! A sign with errors is skipped with located messages on standard error, the others are
//! still performed and written (exit status 1); synthesis and metrics warnings of the json
//! and bvh formats go to standard error as located lines (status 0). An unreadable INPUT, an
//! unknown avatar or bad arguments stop the command (status 2).

use std::io::Write;
use std::path::Path;

use anyhow::{Context, bail};
use serde::Serialize;
use signloom::avatar::{Avatar, AvatarLibrary};
use signloom::export::{PositionsDocument, write_bvh};
use signloom::metrics;
use signloom::notation;
use signloom::phonology;
use signloom::sigml::{self, SigmlDocument, Sign, SignBody};
use signloom::synth::perform::options::{MAX_FPS, MIN_FPS};
use signloom::synth::perform::{PerformOptions, Performer, SignInput};
use signloom::synth::{Animation, SynthWarning};

use super::Status;
use super::check::text_line;
use super::input::{self, STDIO};

/// Output formats of `animate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// World positions of joints and sites per frame, one JSON document.
    Json,
    /// Biovision hierarchy: the skeleton and its joint rotations per frame.
    Bvh,
    /// One JSON line per sign: duration, frames, warnings.
    Summary,
}

/// Arguments of `signloom animate`.
#[derive(Debug, clap::Args)]
pub struct AnimateArgs {
    /// A .sigml file, a HamNoSys text file (one sign per line), or - for standard input.
    #[arg(value_name = "INPUT")]
    pub input: String,
    /// An avatar name (from avatars/) or the path of an avatar file.
    #[arg(long, value_name = "NAME|PATH")]
    pub avatar: Option<String>,
    /// Frames per second.
    #[arg(long, value_name = "N", default_value_t = 30.0)]
    pub fps: f32,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub format: Format,
    /// Perform every sign on its own, from the rest pose, instead of one continuous sequence.
    #[arg(long)]
    pub each: bool,
    /// Where to write (`-` = standard output; with `--each --format bvh`, a folder).
    #[arg(short, long, value_name = "OUTPUT")]
    pub output: String,
}

/// One sign of INPUT that can be performed.
struct Prepared<'a> {
    /// Its number in INPUT.
    index: usize,
    sign: &'a Sign,
    input: SignInput,
}

/// Runs `animate`.
pub fn run(args: &AnimateArgs) -> anyhow::Result<Status> {
    // The performer's own range: below it a movement is not seen, above it a typo would
    // allocate millions of poses. Refused rather than clamped, so the output's fps is the one
    // asked for.
    if !(args.fps.is_finite() && (MIN_FPS..=MAX_FPS).contains(&args.fps)) {
        bail!(
            "--fps {} is not a frame rate between {MIN_FPS} and {MAX_FPS}",
            args.fps
        );
    }
    if args.each && args.format == Format::Bvh && args.output == STDIO {
        bail!("--each --format bvh writes one file per sign: give a folder with -o, not -");
    }
    let (_, loaded) = AvatarLibrary::standard().load(args.avatar.as_deref())?;
    for warning in &loaded.warnings {
        eprintln!("{warning}");
    }
    let avatar = loaded.avatar;
    let input = input::read_input(&args.input)?;
    let document = match &input.document {
        Ok(document) => document,
        Err(error) => {
            eprintln!(
                "{}:{}: error: {}",
                input.name,
                error.position(),
                error.message()
            );
            return Ok(Status::InputErrors);
        }
    };
    let (prepared, had_errors) = prepare(document, &input.name);
    let mut performer = Performer::new(&avatar)
        .with_context(|| format!("avatar \"{}\" cannot be animated", avatar.name))?;
    let options = PerformOptions {
        fps: args.fps,
        ..PerformOptions::default()
    };
    let context = Session {
        file: &input.name,
        avatar: &avatar,
        options: &options,
    };
    // Each performance is written as soon as it is made: a whole lexicon with --each needs
    // the memory of one sign, not of all of them.
    let mut sink = if args.each && args.format == Format::Bvh {
        let folder = Path::new(&args.output);
        std::fs::create_dir_all(folder)
            .with_context(|| format!("cannot create folder {}", args.output))?;
        Sink::Folder(folder)
    } else {
        Sink::Stream(Output::open(&args.output)?)
    };
    let batches: Vec<&[Prepared]> = if args.each {
        prepared.chunks(1).collect()
    } else {
        vec![&prepared[..]]
    };
    let collection = args.each && args.format == Format::Json;
    if let (Sink::Stream(out), true) = (&mut sink, collection) {
        out.write("{\"animations\":[")?;
    }
    for (k, batch) in batches.iter().enumerate() {
        let performance = context.perform(&mut performer, batch)?;
        if args.format != Format::Summary {
            context.report_warnings(&performance, &prepared);
        }
        match &mut sink {
            Sink::Folder(folder) => write_sign_bvh(folder, &performance, &avatar)?,
            Sink::Stream(out) => match args.format {
                Format::Json => {
                    if collection && k > 0 {
                        out.write(",")?;
                    }
                    let document = PositionsDocument::new(&performance.animation, &avatar);
                    out.write(&document.to_json())?;
                }
                Format::Bvh => out.write(&write_bvh(&performance.animation, &avatar.skeleton))?,
                Format::Summary => {
                    for line in summary_lines(&performance) {
                        out.write(&line?)?;
                        out.write("\n")?;
                    }
                }
            },
        }
    }
    if let Sink::Stream(mut out) = sink {
        if collection {
            out.write("]}")?;
        }
        if args.format == Format::Json {
            out.write("\n")?;
        }
        out.finish()?;
    }
    Ok(if had_errors {
        Status::InputErrors
    } else {
        Status::Success
    })
}

/// Where the performances go: OUTPUT as one stream, or (`--each --format bvh`) a folder that
/// receives one file per sign.
enum Sink<'a> {
    Stream(Output),
    Folder(&'a Path),
}

/// OUTPUT (a file, or `-` for standard output), written piece by piece. A reader that stops
/// early (`| head`) is not an error of ours: the rest is then not written.
struct Output {
    name: String,
    sink: Box<dyn Write>,
    closed: bool,
}

impl Output {
    fn open(name: &str) -> anyhow::Result<Output> {
        let sink: Box<dyn Write> = if name == STDIO {
            Box::new(std::io::stdout().lock())
        } else {
            let file =
                std::fs::File::create(name).with_context(|| format!("cannot write {name}"))?;
            Box::new(std::io::BufWriter::new(file))
        };
        Ok(Output {
            name: name.to_string(),
            sink,
            closed: false,
        })
    }

    fn write(&mut self, text: &str) -> anyhow::Result<()> {
        let written = self.sink.write_all(text.as_bytes());
        self.settle(written)
    }

    fn finish(mut self) -> anyhow::Result<()> {
        let flushed = self.sink.flush();
        self.settle(flushed)
    }

    fn settle(&mut self, result: std::io::Result<()>) -> anyhow::Result<()> {
        match result {
            _ if self.closed => Ok(()),
            Err(error) if error.kind() == std::io::ErrorKind::BrokenPipe => {
                self.closed = true;
                Ok(())
            }
            other => other.with_context(|| format!("cannot write {}", self.name)),
        }
    }
}

/// The performable signs of `document`, and whether any sign had to be skipped. Skipped
/// signs are reported on standard error where they are.
fn prepare<'a>(document: &'a SigmlDocument, file: &str) -> (Vec<Prepared<'a>>, bool) {
    let mut prepared = Vec::new();
    let mut had_errors = false;
    for remark in &document.diagnostics {
        eprintln!(
            "{file}:{}: {}: {}",
            remark.position,
            remark.diagnostic.severity.as_str(),
            remark.diagnostic.message
        );
    }
    for (index, sign) in document.signs().enumerate() {
        let diagnosed = sigml::diagnose(sign);
        for diagnostic in &diagnosed.diagnostics {
            eprintln!("{}", text_line(file, index, sign, diagnostic));
        }
        if !diagnosed.is_ok() {
            eprintln!(
                "{file}:{}: error: sign {index} \"{}\" is not animated (see the errors above)",
                sign.position,
                sign.gloss()
            );
            had_errors = true;
            continue;
        }
        match sign_input(sign) {
            Some(input) => prepared.push(Prepared { index, sign, input }),
            None => {
                eprintln!(
                    "{file}:{}: error: sign {index} \"{}\" is neither HamNoSys nor gestural SiGML and cannot be animated",
                    sign.position,
                    sign.gloss()
                );
                had_errors = true;
            }
        }
    }
    (prepared, had_errors)
}

/// What the performer needs of one error-free sign: for HamNoSys, the sign model as
/// `convert --to gestural` makes it (with the sign's timing and non-manual tiers) and where
/// each part is in the notation, so synthesis warnings are located on the symbols.
fn sign_input(sign: &Sign) -> Option<SignInput> {
    match &sign.body {
        SignBody::Hns(hns) => {
            let (spec, _) = sigml::gestural::from_hns(hns, sign.position).ok()?;
            let parsed = notation::parse(&hns.text());
            let spans = parsed
                .signs
                .iter()
                .map(phonology::lower::sign_spans)
                .collect();
            Some(SignInput { spec, spans })
        }
        SignBody::Gestural(element) => {
            let (spec, _) = sigml::gestural::read_sign(element);
            Some(SignInput::unlocated(spec))
        }
        SignBody::Other(_) => None,
    }
}

/// What every performance of one run shares.
struct Session<'a> {
    file: &'a str,
    avatar: &'a Avatar,
    options: &'a PerformOptions,
}

/// One performed animation and what the metrics found in it, with sign numbers as in INPUT.
struct Performance {
    animation: Animation,
    metrics: metrics::MetricsReport,
    /// The metrics' warnings.
    checks: Vec<SynthWarning>,
}

impl Session<'_> {
    /// Performs `signs` as one sequence and measures it; the animation's sign numbers (its
    /// own positions in `signs`) become the signs' numbers in INPUT.
    fn perform(
        &self,
        performer: &mut Performer,
        signs: &[Prepared],
    ) -> anyhow::Result<Performance> {
        let inputs: Vec<SignInput> = signs.iter().map(|p| p.input.clone()).collect();
        let mut animation = performer.perform(&inputs, self.options);
        let number = |position: usize| signs.get(position).map_or(position, |p| p.index);
        for timing in &mut animation.signs {
            timing.index = number(timing.index);
        }
        for target in &mut animation.targets {
            target.sign = number(target.sign);
        }
        for warning in &mut animation.warnings {
            warning.sign = number(warning.sign);
        }
        let metrics = metrics::report(&animation, self.avatar)
            .with_context(|| format!("avatar \"{}\" cannot be measured", self.avatar.name))?;
        let checks = metrics.warnings();
        Ok(Performance {
            animation,
            metrics,
            checks,
        })
    }

    /// Synthesis and metrics warnings as located lines on standard error.
    fn report_warnings(&self, performance: &Performance, signs: &[Prepared]) {
        let warnings = performance
            .animation
            .warnings
            .iter()
            .chain(&performance.checks);
        for warning in warnings {
            let Some(prepared) = signs.iter().find(|p| p.index == warning.sign) else {
                continue;
            };
            eprintln!("{}", warning_line(self.file, prepared, warning));
        }
    }
}

/// `FILE:LINE:COLUMN: warning: sign INDEX "GLOSS" [symbols START..END]: KIND: MESSAGE`, at the
/// first symbol concerned when the warning has a span and the sign is HamNoSys.
fn warning_line(file: &str, prepared: &Prepared, warning: &SynthWarning) -> String {
    let sign = prepared.sign;
    let mut position = sign.position;
    let mut symbols = String::new();
    if let Some(span) = warning.span {
        symbols = format!(" symbols {}..{}", span.start, span.end);
        if let SignBody::Hns(hns) = &sign.body
            && let Some(symbol) = hns.manual.get(span.start)
        {
            position = symbol.position;
        }
    }
    format!(
        "{file}:{position}: warning: sign {} \"{}\"{symbols}: {}: {}",
        prepared.index,
        sign.gloss(),
        warning.kind.as_str(),
        warning.message
    )
}

/// One `--format summary` record.
#[derive(Serialize)]
struct SummaryLine<'a> {
    index: usize,
    gloss: &'a str,
    duration: f32,
    frames: usize,
    warnings: Vec<SummaryWarning<'a>>,
}

/// One warning in a summary record.
#[derive(Serialize)]
struct SummaryWarning<'a> {
    kind: &'static str,
    message: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    time: Option<f32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    start: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    end: Option<usize>,
}

/// A summary line per sign of `performance`: its duration (end − start), the frames in that
/// span, and its synthesis and metrics warnings.
fn summary_lines(performance: &Performance) -> Vec<serde_json::Result<String>> {
    let animation = &performance.animation;
    animation
        .signs
        .iter()
        .map(|sign| {
            let frames = performance
                .metrics
                .signs
                .iter()
                .find(|s| s.index == sign.index)
                .map_or(0, |s| s.frames);
            let warnings = animation
                .warnings
                .iter()
                .chain(&performance.checks)
                .filter(|w| w.sign == sign.index)
                .map(|w| SummaryWarning {
                    kind: w.kind.as_str(),
                    message: &w.message,
                    time: w.time,
                    start: w.span.map(|s| s.start),
                    end: w.span.map(|s| s.end),
                })
                .collect();
            serde_json::to_string(&SummaryLine {
                index: sign.index,
                gloss: &sign.gloss,
                duration: sign.end - sign.start,
                frames,
                warnings,
            })
        })
        .collect()
}

/// `--each --format bvh`: the sign's `INDEX-GLOSS.bvh` in `folder`.
fn write_sign_bvh(folder: &Path, performance: &Performance, avatar: &Avatar) -> anyhow::Result<()> {
    let Some(sign) = performance.animation.signs.first() else {
        return Ok(());
    };
    let path = folder.join(format!("{}-{}.bvh", sign.index, file_stem(&sign.gloss)));
    std::fs::write(&path, write_bvh(&performance.animation, &avatar.skeleton))
        .with_context(|| format!("cannot write {}", path.display()))
}

/// A gloss as part of a file name: letters, digits, `-` and `_` kept, anything else `_`
/// (glosses such as `AANKOMEN-CL{RIJTUIG}` or `HOE_LAAT?` stay recognisable).
fn file_stem(gloss: &str) -> String {
    let stem: String = gloss
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if stem.is_empty() {
        "sign".to_string()
    } else {
        stem
    }
}
