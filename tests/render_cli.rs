//! `signloom render` run as a user would: PNGs of the avatar performing real signs (the
//! HearAI corpus, the starter lexicon's first signs), the frame sequence, errors reported with their place,
//! and the exit statuses of docs/cli.md. Without any graphics adapter the rendering tests
//! skip (CI sets SIGNLOOM_REQUIRE_ADAPTER=1 to make that a failure).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const REQUIRE_ADAPTER_VARIABLE: &str = "SIGNLOOM_REQUIRE_ADAPTER";
const STARTER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/lexicons/ngt-starter.sigml");

fn signloom(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_signloom"))
        .args(args)
        .current_dir(std::env::temp_dir())
        .output()
        .expect("the binary runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// True (after a message) when the run failed only because the machine has no adapter and
/// the environment allows skipping.
fn skipped_for_no_adapter(output: &Output) -> bool {
    let no_adapter =
        output.status.code() == Some(2) && stderr(output).contains("no graphics adapter");
    if no_adapter && std::env::var_os(REQUIRE_ADAPTER_VARIABLE).is_none() {
        eprintln!("SKIPPED: no graphics adapter (set {REQUIRE_ADAPTER_VARIABLE}=1 to fail)");
        return true;
    }
    false
}

/// The HearAI sign "autobus" as a HamNoSys text file line.
fn autobus_line() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpora/hearai/hamnosys_example.txt"
    );
    std::fs::read_to_string(path)
        .expect("the HearAI corpus")
        .lines()
        .map(|line| line.split_whitespace().collect::<Vec<_>>())
        .find(|fields| fields.get(4) == Some(&"autobus"))
        .map(|fields| format!("autobus\t{}\n", fields[5]))
        .expect("autobus is in the corpus")
}

fn write(dir: &Path, name: &str, contents: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

/// Fraction of pixels that are not the background colour (the avatar's share of the image).
fn drawn_fraction(image: &image::RgbaImage) -> f64 {
    let background = image.get_pixel(0, 0);
    let drawn = image.pixels().filter(|p| *p != background).count();
    drawn as f64 / (image.width() * image.height()) as f64
}

#[test]
fn a_time_gives_one_png_of_the_requested_size_showing_the_avatar() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "autobus.txt", &autobus_line());
    let out = dir.path().join("autobus.png");
    let output = signloom(&[
        "render",
        input.to_str().unwrap(),
        "--time",
        "0.4",
        "--size",
        "320x200",
        "-o",
        out.to_str().unwrap(),
    ]);
    if skipped_for_no_adapter(&output) {
        return;
    }
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let image = image::open(&out).expect("a PNG").to_rgba8();
    assert_eq!(image.dimensions(), (320, 200));
    let drawn = drawn_fraction(&image);
    assert!(
        (0.05..0.6).contains(&drawn),
        "the avatar covers {:.0} % of the image",
        drawn * 100.0
    );
}

/// The starter lexicon's first two signs, as a SiGML file of their own.
fn first_two_starter_signs(dir: &Path) -> PathBuf {
    let starter = std::fs::read_to_string(STARTER).unwrap();
    let third = starter
        .match_indices("<hamgestural_sign")
        .nth(2)
        .expect("the starter lexicon has more than two signs")
        .0;
    write(
        dir,
        "two.sigml",
        &format!("{}</sigml>\n", &starter[..third]),
    )
}

#[test]
fn frames_are_numbered_from_zero_and_show_the_hands_moving() {
    let dir = tempfile::tempdir().unwrap();
    let frames = dir.path().join("frames");
    let input = first_two_starter_signs(dir.path());
    let output = signloom(&[
        "render",
        input.to_str().unwrap(),
        "--frames",
        frames.to_str().unwrap(),
        "--size",
        "160x100",
        "-o",
        "starter.png",
    ]);
    if skipped_for_no_adapter(&output) {
        return;
    }
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let mut names: Vec<String> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(
        names.len() > 10,
        "a sequence of signs has many frames: {names:?}"
    );
    for (index, name) in names.iter().enumerate() {
        assert_eq!(name, &format!("starter-{index:04}.png"));
    }
    let first = image::open(frames.join(&names[0])).unwrap().to_rgba8();
    let middle = image::open(frames.join(&names[names.len() / 2]))
        .unwrap()
        .to_rgba8();
    assert_ne!(
        first, middle,
        "the avatar moves between the first and the middle frame"
    );
}

#[test]
fn a_sign_with_errors_is_reported_at_its_place_and_the_rest_still_rendered() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(
        dir.path(),
        "mixed.txt",
        &format!(
            "{}BROKEN\thamflathand,hamextfingeru,hamchest\n",
            autobus_line()
        ),
    );
    let out = dir.path().join("mixed.png");
    let output = signloom(&[
        "render",
        input.to_str().unwrap(),
        "--time",
        "0",
        "--size",
        "64x64",
        "-o",
        out.to_str().unwrap(),
    ]);
    if skipped_for_no_adapter(&output) {
        return;
    }
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    let message = stderr(&output);
    assert!(
        message.contains(":2:") && message.contains("sign 1 \"BROKEN\""),
        "{message}"
    );
    assert!(out.is_file(), "the good sign is still rendered");
}

#[test]
fn bad_arguments_and_inputs_with_nothing_to_perform_cannot_run() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "autobus.txt", &autobus_line());
    let broken = write(
        dir.path(),
        "broken.txt",
        "BROKEN\thamflathand,hamextfingeru,hamchest\n",
    );
    let out = dir.path().join("x.png");
    let (input, broken, out) = (
        input.to_str().unwrap(),
        broken.to_str().unwrap(),
        out.to_str().unwrap(),
    );
    for args in [
        vec!["render", input, "--time", "0", "--size", "0x10", "-o", out],
        vec!["render", input, "--time", "-1", "-o", out],
        vec!["render", input, "-o", out],
        vec!["render", input, "--time", "0", "--frames", "d", "-o", out],
        vec![
            "render", input, "--time", "0", "--avatar", "nobody", "-o", out,
        ],
        vec!["render", broken, "--time", "0", "-o", out],
        vec!["render", "/no/such/file.sigml", "--time", "0", "-o", out],
    ] {
        let output = signloom(&args);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{args:?}: {}",
            stderr(&output)
        );
        assert!(!stderr(&output).contains("panicked"), "{args:?}");
    }
    assert!(!Path::new(out).exists());
}
