//! `signloom animate`, run as a user would: the json document of docs/cli.md, `--each`, the
//! summary lines, BVH (single file and one per sign), and the exit statuses for bad signs,
//! unreadable files and bad arguments.

mod common;

use common::{Run, json_lines, signloom_in};
use serde_json::Value;
use signloom::avatar::default_avatar;
use std::path::Path;

/// Two good signs around one that does not parse (a location before the handshape).
const THREE_SIGNS: &str = "FLAT\thamflathand,hamextfingeru,hampalml,hamchest,hammoveo\n\
NONSENSE\thamchest,hamflathand\n\
NOSE\thamfinger2,hamextfingeru,hampalml,hamnose,hamtouch\n";

fn animate(dir: &Path, extra: &[&str], input: &str) -> Run {
    std::fs::write(dir.join("signs.txt"), input).unwrap();
    let mut args = vec!["animate", "signs.txt"];
    args.extend_from_slice(extra);
    signloom_in(dir, &args, "")
}

fn good_signs() -> String {
    THREE_SIGNS
        .lines()
        .filter(|l| !l.starts_with("NONSENSE"))
        .map(|l| format!("{l}\n"))
        .collect()
}

#[test]
fn json_lists_every_joint_tip_and_site_of_the_avatar_for_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    let run = animate(dir.path(), &["--format", "json", "-o", "-"], &good_signs());
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let doc: Value = serde_json::from_str(&run.stdout).expect("one JSON document");
    assert_eq!(doc["fps"], 30.0);
    assert_eq!(doc["avatar"], "default");
    let signs = doc["signs"].as_array().unwrap();
    assert_eq!(signs.len(), 2);
    assert_eq!(signs[0]["index"], 0);
    assert_eq!(signs[1]["gloss"], "NOSE");
    let (first_end, second_start) = (
        signs[0]["end"].as_f64().unwrap(),
        signs[1]["start"].as_f64().unwrap(),
    );
    assert!(second_start >= first_end - 1e-6 || second_start > signs[0]["start"].as_f64().unwrap());
    let joints: Vec<&str> = doc["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j.as_str().unwrap())
        .collect();
    for side in ["l_", "r_"] {
        for joint in [
            "shoulder",
            "elbow",
            "radiocarpal",
            "carpal_distal_interphalangeal_3",
        ] {
            assert!(
                joints.contains(&format!("{side}{joint}").as_str()),
                "{side}{joint}"
            );
        }
        for digit in 1..=5 {
            let tip = format!("{side}carpal_distal_phalanx_{digit}_tip");
            assert!(joints.contains(&tip.as_str()), "{tip}");
        }
    }
    assert!(joints.contains(&"skullbase") && joints.contains(&"skull_tip"));
    let avatar = default_avatar();
    let sites: Vec<&str> = doc["sites"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    let expected: Vec<&str> = avatar.sites.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        sites, expected,
        "every site of the avatar file, in its order"
    );
    let frames = doc["frames"].as_array().unwrap();
    assert!(frames.len() > 20);
    let last_t = frames.last().unwrap()["t"].as_f64().unwrap();
    assert!(last_t >= signs[1]["end"].as_f64().unwrap() - 1e-3);
    for frame in frames {
        assert_eq!(frame["joints"].as_array().unwrap().len(), joints.len());
        assert_eq!(frame["sites"].as_array().unwrap().len(), sites.len());
    }
    // The right hand moves; its positions are numbers in metres near the body.
    let wrist = joints.iter().position(|j| *j == "r_radiocarpal").unwrap();
    let at = |f: &Value| -> Vec<f64> {
        f["joints"][wrist]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let moved = frames
        .iter()
        .map(|f| {
            let p = at(f);
            let q = at(&frames[0]);
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max);
    assert!(moved > 0.1 && moved < 1.5, "{moved}");
}

#[test]
fn each_performs_every_sign_from_rest_on_its_own_time_axis() {
    let dir = tempfile::tempdir().unwrap();
    let run = animate(
        dir.path(),
        &["--each", "--fps", "25", "-o", "out.json"],
        &good_signs(),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let doc: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("out.json")).unwrap())
            .unwrap();
    let animations = doc["animations"].as_array().unwrap();
    assert_eq!(animations.len(), 2);
    for (k, animation) in animations.iter().enumerate() {
        assert_eq!(animation["fps"], 25.0);
        assert_eq!(animation["signs"].as_array().unwrap().len(), 1);
        assert_eq!(animation["signs"][0]["index"], k);
        assert_eq!(animation["frames"][0]["t"], 0.0);
    }
    // From rest: both performances start in the same pose.
    assert_eq!(
        animations[0]["frames"][0]["joints"],
        animations[1]["frames"][0]["joints"]
    );
}

#[test]
fn a_sign_that_does_not_parse_is_skipped_with_a_located_error_and_the_rest_written() {
    let dir = tempfile::tempdir().unwrap();
    let run = animate(dir.path(), &["--format", "summary", "-o", "-"], THREE_SIGNS);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(run.stderr.contains("signs.txt:2:"), "{}", run.stderr);
    assert!(run.stderr.contains("sign 1 \"NONSENSE\""), "{}", run.stderr);
    let lines = json_lines(&run.stdout);
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[0]["index"], 0);
    assert_eq!(
        lines[1]["index"], 2,
        "signs keep their numbers in the input"
    );
    assert_eq!(lines[1]["gloss"], "NOSE");
    for line in &lines {
        assert!(line["duration"].as_f64().unwrap() > 0.2);
        assert!(line["frames"].as_u64().unwrap() > 5);
        for warning in line["warnings"].as_array().unwrap() {
            assert!(
                warning["kind"].is_string() && warning["message"].is_string(),
                "{warning}"
            );
        }
    }
}

#[test]
fn bvh_is_one_file_or_one_file_per_sign() {
    let dir = tempfile::tempdir().unwrap();
    let run = animate(
        dir.path(),
        &["--format", "bvh", "-o", "all.bvh"],
        &good_signs(),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let text = std::fs::read_to_string(dir.path().join("all.bvh")).unwrap();
    assert!(text.starts_with("HIERARCHY\nROOT humanoid_root\n{\n"));
    assert!(text.contains("\nMOTION\nFrames: "));
    assert!(text.contains("\nFrame Time: 0.0333333\n"));
    let run = animate(
        dir.path(),
        &["--format", "bvh", "--each", "-o", "per-sign"],
        &good_signs(),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let mut names: Vec<String> = std::fs::read_dir(dir.path().join("per-sign"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["0-FLAT.bvh", "1-NOSE.bvh"]);
    let run = animate(
        dir.path(),
        &["--format", "bvh", "--each", "-o", "-"],
        &good_signs(),
    );
    assert_eq!(
        run.code,
        Some(2),
        "one file per sign cannot go to standard output"
    );
}

#[test]
fn unreadable_input_unknown_avatar_and_bad_frame_rates_stop_the_command() {
    let dir = tempfile::tempdir().unwrap();
    let run = signloom_in(dir.path(), &["animate", "missing.txt", "-o", "-"], "");
    assert_eq!(run.code, Some(2));
    assert!(run.stderr.contains("missing.txt"), "{}", run.stderr);
    let run = animate(
        dir.path(),
        &["--avatar", "nobody", "-o", "-"],
        &good_signs(),
    );
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    for fps in ["0", "-5", "2", "NaN", "100000"] {
        let run = animate(dir.path(), &["--fps", fps, "-o", "-"], &good_signs());
        assert_eq!(run.code, Some(2), "--fps {fps}: {}", run.stderr);
    }
    let run = animate(
        dir.path(),
        &["--avatar", "compact", "--format", "summary", "-o", "-"],
        &good_signs(),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
}
