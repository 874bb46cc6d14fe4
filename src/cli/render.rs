//! `signloom render INPUT [--avatar NAME|PATH] (--time SECONDS | --frames DIR) [--size WxH]
//! -o OUT.png`: the avatar performing INPUT (every sign, as one continuous sequence, as in
//! the editor), drawn by the preview's renderer without a window (lavapipe on machines
//! without a GPU), from the front preset, as one PNG at a time or as every frame.
//!
//! With `--frames DIR`, frame `i` (at the animation's frame rate) is written to
//! `DIR/STEM-iiii.png`, STEM being OUT.png's file stem (`-o walk.png` → `walk-0000.png`, …).
//! A sign with errors is reported on standard error (FILE:LINE:COLUMN) and left out of the
//! sequence; the others are still rendered and the exit status is 1. No sign to perform, no
//! graphics adapter, a bad size or an unwritable output: status 2.

use super::Status;
use super::input;
use anyhow::{Context, bail};
use signloom::app::WINDOW_SIZE;
use signloom::avatar::{AvatarLibrary, Pose};
use signloom::phonology::SignSpec;
use signloom::render::avatar_scene::{body_scene, framing};
use signloom::render::{CameraPreset, HeadlessRenderer, OrbitCamera, RenderStyle};
use signloom::sigml::{self, SignBody};
use signloom::synth::perform::{PerformOptions, SignInput, perform};
use std::path::{Path, PathBuf};

/// Arguments of `signloom render`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("when").required(true).args(["time", "frames"])))]
pub struct RenderArgs {
    /// A .sigml file, a HamNoSys text file, or - for standard input.
    #[arg(value_name = "INPUT")]
    pub input: String,
    /// An avatar name (from avatars/) or the path of an avatar file.
    #[arg(long, value_name = "NAME|PATH")]
    pub avatar: Option<String>,
    /// Render the pose at this time (s) of the performance.
    #[arg(long, value_name = "SECONDS", value_parser = parse_time)]
    pub time: Option<f32>,
    /// Render every frame into this directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub frames: Option<PathBuf>,
    /// Image size in pixels (default: the editor window's, 1280x800).
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// The PNG file (with --frames: its stem names the frames).
    #[arg(short, long, value_name = "OUT.png")]
    pub output: PathBuf,
}

/// A time on the animation's axis: a finite number of seconds, not negative.
fn parse_time(text: &str) -> Result<f32, String> {
    match text.parse::<f32>() {
        Ok(t) if t.is_finite() && t >= 0.0 => Ok(t),
        _ => Err(format!("`{text}` is not a time in seconds (0 or more)")),
    }
}

/// `WIDTHxHEIGHT`, both positive whole numbers of pixels.
fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{text}` is not a size: write WIDTHxHEIGHT, e.g. 1280x800");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    match (w.trim().parse::<u32>(), h.trim().parse::<u32>()) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(bad()),
    }
}

/// Runs `render`.
pub fn run(args: &RenderArgs) -> anyhow::Result<Status> {
    let read = input::read_input(&args.input)?;
    let document = read
        .document
        .map_err(|error| anyhow::anyhow!("{}: {}", read.name, error.message()))?;
    let (signs, had_errors) = performable_signs(&read.name, &document);
    if signs.is_empty() {
        bail!("{}: no sign that can be performed", read.name);
    }
    let library = AvatarLibrary::standard();
    let (_, loaded) = library.load(args.avatar.as_deref())?;
    for warning in &loaded.warnings {
        eprintln!("avatar: {warning}");
    }
    let avatar = loaded.avatar;
    let animation = perform(&avatar, &signs, &PerformOptions::default());
    for warning in &animation.warnings {
        let when = warning
            .time
            .map_or_else(String::new, |t| format!(" at {t:.2} s"));
        eprintln!(
            "{}: sign {}{when}: warning: {}: {}",
            read.name,
            warning.sign,
            warning.kind.as_str(),
            warning.message
        );
    }

    let (width, height) = args
        .size
        .unwrap_or((WINDOW_SIZE[0] as u32, WINDOW_SIZE[1] as u32));
    let mut renderer = HeadlessRenderer::new()?;
    let rest = Pose::rest(&avatar.skeleton);
    let rest_world = avatar.skeleton.forward_kinematics(&rest);
    let framed = framing(&avatar, &rest_world, &body_scene(&avatar, &rest_world))
        .context("the avatar has no body to frame")?;
    let camera = OrbitCamera::preset(CameraPreset::Front, &framed, width as f32 / height as f32);
    let style = RenderStyle::default();
    let mut render_at = |t: f32, path: &Path| -> anyhow::Result<()> {
        let world = avatar.skeleton.forward_kinematics(&animation.sample(t));
        let image =
            renderer.render(&body_scene(&avatar, &world), &camera, &style, width, height)?;
        image
            .save(path)
            .with_context(|| format!("cannot write {}", path.display()))
    };
    match (&args.frames, args.time) {
        (Some(directory), _) => {
            std::fs::create_dir_all(directory)
                .with_context(|| format!("cannot create {}", directory.display()))?;
            let stem = args
                .output
                .file_stem()
                .map_or_else(|| "frame".into(), |s| s.to_string_lossy().into_owned());
            for index in 0..animation.frames().len() {
                let path = directory.join(format!("{stem}-{index:04}.png"));
                render_at(animation.frame_time(index), &path)?;
            }
        }
        (None, Some(time)) => {
            if time > animation.duration() {
                eprintln!(
                    "{}: {time} s is past the end of the performance ({:.2} s): the last frame",
                    read.name,
                    animation.duration()
                );
            }
            render_at(time, &args.output)?;
        }
        (None, None) => unreachable!("clap requires --time or --frames"),
    }
    Ok(if had_errors {
        Status::InputErrors
    } else {
        Status::Success
    })
}

/// The signs of `document` the synthesis can perform, and whether any sign was left out for
/// its errors (each reported on standard error with its place).
fn performable_signs(name: &str, document: &sigml::SigmlDocument) -> (Vec<SignInput>, bool) {
    let mut signs = Vec::new();
    let mut had_errors = false;
    for (index, sign) in document.signs().enumerate() {
        let diagnosed = sigml::diagnose(sign);
        for diagnostic in diagnosed.diagnostics.iter().filter(|d| d.is_error()) {
            eprintln!(
                "{name}:{}: error: sign {index} \"{}\": {}",
                diagnostic.position,
                sign.gloss(),
                diagnostic.diagnostic.message
            );
        }
        let spec = match &sign.body {
            _ if !diagnosed.is_ok() => None,
            SignBody::Hns(_) => {
                let parsed = signloom::notation::parse(&diagnosed.hamnosys);
                let (spec, _, spans) =
                    signloom::phonology::lower_parsed_located(sign.gloss(), &parsed);
                Some(SignInput { spec, spans })
            }
            SignBody::Gestural(element) => {
                let spec = sigml::gestural::read_sign(element).0;
                Some(SignInput::unlocated(SignSpec {
                    gloss: sign.gloss().to_owned(),
                    ..spec
                }))
            }
            SignBody::Other(element) => {
                eprintln!(
                    "{name}:{}: error: sign {index}: <{}> is not a sign the synthesis performs",
                    sign.position, element.name
                );
                None
            }
        };
        match spec {
            Some(input) => signs.push(input),
            None => had_errors = true,
        }
    }
    (signs, had_errors)
}
