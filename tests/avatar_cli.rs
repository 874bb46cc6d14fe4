//! `signloom avatar show --format json` and `signloom avatar derive`, run as a user would.

use std::process::Command;

fn signloom(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_signloom"))
        .args(args)
        .current_dir(std::env::temp_dir())
        .output()
        .expect("the binary runs")
}

fn show(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["avatar", "show"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    let output = signloom(&all);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        output.stderr.is_empty(),
        "no warnings: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("one JSON document")
}

fn xyz(value: &serde_json::Value) -> [f64; 3] {
    let array = value.as_array().expect("a position is an array");
    assert_eq!(array.len(), 3);
    [
        array[0].as_f64().unwrap(),
        array[1].as_f64().unwrap(),
        array[2].as_f64().unwrap(),
    ]
}

#[test]
fn show_writes_measurements_joints_sites_and_the_grid() {
    let doc = show(&[]);
    assert_eq!(doc["name"], "default");
    assert_eq!(doc["source"], "built-in:default");
    assert!((doc["measurements"]["forearm"].as_f64().unwrap() - 0.2696).abs() < 1e-9);
    let joints = doc["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 59);
    assert_eq!(joints[0]["name"], "humanoid_root");
    assert!(joints[0]["parent"].is_null());
    let elbow = joints.iter().find(|j| j["name"] == "r_elbow").unwrap();
    assert_eq!(elbow["parent"], "r_shoulder");
    let [x, y, z] = xyz(&elbow["position"]);
    assert!((x + 0.1949).abs() < 1e-3 && (y - 1.1388).abs() < 1e-3 && (z + 0.062).abs() < 1e-3);
    let tips = doc["end_sites"].as_array().unwrap();
    assert!(
        tips.iter()
            .any(|t| t["name"] == "r_carpal_distal_phalanx_2_tip")
    );
    let sites = doc["sites"].as_array().unwrap();
    assert!(sites.len() >= 300);
    for site in sites {
        assert!(site["name"].is_string() && site["parent"].is_string());
        xyz(&site["position"]);
        xyz(&site["normal"]);
    }
    let chin = sites.iter().find(|s| s["name"] == "chin").unwrap();
    assert_eq!(chin["parent"], "skullbase");
    let points = doc["neutral_space"]["points"].as_array().unwrap();
    assert_eq!(points.len(), 60);
    let mut combinations: Vec<String> = points
        .iter()
        .map(|p| format!("{} {} {}", p["height"], p["lateral"], p["distance"]))
        .collect();
    combinations.sort();
    combinations.dedup();
    assert_eq!(
        combinations.len(),
        60,
        "every height × left-right × distance once"
    );
    assert!(points.iter().any(|p| p["height"] == "chest"
        && p["lateral"] == "right_beside"
        && p["distance"] == "far"));
    let heights = &doc["neutral_space"]["heights"];
    let s = heights["shoulders"].as_f64().unwrap();
    let e = heights["stomach"].as_f64().unwrap();
    assert!((heights["chest"].as_f64().unwrap() - (s + e) / 2.0).abs() < 1e-6);
    assert!(doc["distances"]["close"].as_f64().unwrap() > 0.0);
}

#[test]
fn avatar_takes_a_name_or_a_path() {
    let compact = show(&["--avatar", "compact"]);
    assert_eq!(compact["name"], "compact");
    let default = show(&[]);
    let chin_y = |doc: &serde_json::Value| {
        let chin = doc["sites"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["name"] == "chin")
            .unwrap();
        xyz(&chin["position"])[1]
    };
    assert!(chin_y(&compact) < chin_y(&default) - 0.15);

    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("mine.toml");
    let written = signloom(&[
        "avatar",
        "derive",
        "--avatar",
        "compact",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert!(
        written.status.success(),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    let mine = show(&["--avatar", path.to_str().unwrap()]);
    assert_eq!(mine["name"], "compact");
    assert_eq!(mine["source"], path.to_str().unwrap());
    assert_eq!(mine["sites"], compact["sites"]);
}

#[test]
fn bad_avatars_exit_2_with_a_located_message() {
    let output = signloom(&["avatar", "show", "--avatar", "nobody", "--format", "json"]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("no avatar named `nobody`"), "{stderr}");
    assert!(output.stdout.is_empty());

    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("broken.toml");
    let text = signloom::avatar::BUILT_IN[0]
        .1
        .replace("parent = \"vc4\"", "parent = \"vc9\"");
    std::fs::write(&path, &text).unwrap();
    let output = signloom(&[
        "avatar",
        "show",
        "--avatar",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    let line = text.lines().position(|l| l.contains("\"vc9\"")).unwrap() + 1;
    assert!(
        stderr.contains(&format!("broken.toml:{line}: site `")),
        "{stderr}"
    );
    assert!(
        stderr.contains("parent joint `vc9` is not a joint of this skeleton"),
        "{stderr}"
    );
}

#[test]
fn missing_sites_warn_on_stderr_but_succeed() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("partial.toml");
    let text: String = signloom::avatar::BUILT_IN[0]
        .1
        .lines()
        .filter(|l| !l.starts_with("nose = "))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(&path, text).unwrap();
    let output = signloom(&[
        "avatar",
        "show",
        "--avatar",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(output.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains(
            "warning: site `nose` is missing; using the default derived from the measurements"
        ),
        "{stderr}"
    );
    let doc: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert!(
        doc["sites"]
            .as_array()
            .unwrap()
            .iter()
            .any(|s| s["name"] == "nose")
    );
}
