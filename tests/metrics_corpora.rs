//! The performer over every real sign we have — the 2,203 gestural NGT signs and the hearai
//! HamNoSys strings — measured by `metrics::report`: no panic, no NaN anywhere, metrics for
//! every sign, and the distribution of each measure printed (`cargo test --test
//! metrics_corpora -- --nocapture`; the table is in docs/synthesis.md, "Metrics on the
//! corpora").

use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use signloom::avatar::{Avatar, default_avatar};
use signloom::metrics::report::tolerances::{LIMIT_TOLERANCE, PENETRATION_TOLERANCE};
use signloom::metrics::{MetricsReport, report};
use signloom::notation::parse;
use signloom::phonology::lower_parsed_located;
use signloom::sigml::gestural::read_sign;
use signloom::sigml::{SignBody, read};
use signloom::synth::perform::{PerformOptions, Performer, SignInput};
use signloom::synth::{Animation, WarningKind};

/// Frame rate of the run: 60 fps, the lowest rate at which LDLJ is meaningful (§5 item 10).
const CORPUS_FPS: f32 = 60.0;

fn corpus(dir: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpora")
        .join(dir)
}

/// (name, sign) for every gestural sign of the NGT corpus.
fn ngt_signs() -> Vec<(String, SignInput)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(corpus("ngt-gestural"))
        .expect("corpus directory")
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "sigml"))
        .collect();
    files.sort();
    let mut signs = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).expect("readable");
        let document = read(&text).expect("well-formed SiGML");
        for sign in document.signs() {
            if let SignBody::Gestural(element) = &sign.body {
                let (spec, _) = read_sign(element);
                let name = format!("ngt {}", path.file_stem().unwrap().to_string_lossy());
                signs.push((name, SignInput::unlocated(spec)));
            }
        }
    }
    signs
}

/// (name, sign) for every hearai string that parses (both files' HamNoSys columns).
fn hearai_signs() -> Vec<(String, SignInput)> {
    let mut signs = Vec::new();
    for (file, fields) in [("test_source.txt", 6), ("hamnosys_example.txt", 6)] {
        let text = std::fs::read_to_string(corpus("hearai").join(file)).expect("hearai corpus");
        for (line_number, line) in text.lines().enumerate() {
            let columns: Vec<&str> = line.split(' ').collect();
            if columns.len() != fields {
                continue;
            }
            let parsed = parse(columns[fields - 1]);
            if !parsed.is_ok() {
                continue;
            }
            let name = format!("hearai {file}:{} {}", line_number + 1, columns[0]);
            let (spec, _, spans) = lower_parsed_located(columns[0], &parsed);
            signs.push((name, SignInput { spec, spans }));
        }
    }
    signs
}

/// Every rotation and root position of every frame is finite.
fn first_non_finite(animation: &Animation) -> Option<usize> {
    animation.frames().iter().position(|pose| {
        !pose.root_position.is_finite() || pose.rotations().iter().any(|q| !q.is_finite())
    })
}

fn report_is_finite(metrics: &MetricsReport) -> bool {
    let finite = |v: f32| v.is_finite();
    metrics.targets.iter().all(|t| {
        finite(t.location_error)
            && t.contact.as_ref().is_none_or(|c| finite(c.gap))
            && t.palm_error.is_none_or(finite)
            && t.finger_error.is_none_or(finite)
    }) && metrics.limits.iter().all(|l| finite(l.peak.summary.max))
        && metrics
            .penetrations
            .iter()
            .all(|p| finite(p.peak.summary.max))
        && metrics
            .signs
            .iter()
            .all(|s| finite(s.duration) && s.smoothness.iter().all(|m| m.ldlj.is_none_or(finite)))
}

/// median / p90 / max of a sample, as a table row.
fn row(name: &str, unit: &str, mut values: Vec<f32>) -> String {
    if values.is_empty() {
        return format!("| {name} | {unit} | 0 | – | – | – |");
    }
    values.sort_by(f32::total_cmp);
    let at = |q: f32| values[((values.len() - 1) as f32 * q).round() as usize];
    format!(
        "| {name} | {unit} | {} | {:.2} | {:.2} | {:.2} |",
        values.len(),
        at(0.5),
        at(0.9),
        values[values.len() - 1]
    )
}

struct Collected {
    signs: usize,
    location_mm: Vec<f32>,
    contact_miss_mm: Vec<f32>,
    /// Contact misses, and those whose target itself lies outside the pass band.
    contact_misses: (usize, usize),
    penetration_mm: Vec<f32>,
    limit_deg: Vec<f32>,
    palm_deg: Vec<f32>,
    finger_deg: Vec<f32>,
    ldlj: Vec<f32>,
    movement_ldlj: Vec<f32>,
    duration_s: Vec<f32>,
    synthesis: BTreeMap<&'static str, usize>,
    checks: BTreeMap<&'static str, usize>,
    /// Signs with a joint-limit excess over tolerance, per joint.
    limit_joints: BTreeMap<&'static str, usize>,
    /// Signs with a penetration over tolerance, per body pair.
    penetration_pairs: BTreeMap<String, usize>,
}

fn run(avatar: &Avatar, signs: &[(String, SignInput)]) -> Collected {
    let mut performer = Performer::new(avatar).expect("the default avatar drives the performer");
    let options = PerformOptions {
        fps: CORPUS_FPS,
        ..PerformOptions::default()
    };
    let mut out = Collected {
        signs: 0,
        location_mm: Vec::new(),
        contact_miss_mm: Vec::new(),
        contact_misses: (0, 0),
        penetration_mm: Vec::new(),
        limit_deg: Vec::new(),
        palm_deg: Vec::new(),
        finger_deg: Vec::new(),
        ldlj: Vec::new(),
        movement_ldlj: Vec::new(),
        duration_s: Vec::new(),
        synthesis: BTreeMap::new(),
        checks: BTreeMap::new(),
        limit_joints: BTreeMap::new(),
        penetration_pairs: BTreeMap::new(),
    };
    let mut panics = Vec::new();
    let mut non_finite = Vec::new();
    for (name, sign) in signs {
        let performed = catch_unwind(AssertUnwindSafe(|| {
            let animation = performer.perform(std::slice::from_ref(sign), &options);
            let metrics = report(&animation, avatar).expect("metrics on the default avatar");
            (animation, metrics)
        }));
        let Ok((animation, metrics)) = performed else {
            panics.push(name.clone());
            continue;
        };
        if let Some(frame) = first_non_finite(&animation) {
            non_finite.push(format!("{name}: frame {frame}"));
        }
        if !report_is_finite(&metrics) {
            non_finite.push(format!("{name}: metrics"));
        }
        out.signs += 1;
        for t in &metrics.targets {
            out.location_mm.push(t.location_error * 1e3);
            if let Some(c) = &t.contact {
                out.contact_miss_mm.push(c.miss * 1e3);
                if c.miss > 0.0 {
                    out.contact_misses.0 += 1;
                    out.contact_misses.1 += usize::from(c.aimed_off_skin());
                }
            }
            out.palm_deg.extend(t.palm_error.map(f32::to_degrees));
            out.finger_deg.extend(t.finger_error.map(f32::to_degrees));
        }
        out.penetration_mm.push(metrics.worst.penetration * 1e3);
        out.limit_deg.push(metrics.worst.limit_excess.to_degrees());
        out.movement_ldlj
            .extend(metrics.movements.iter().filter_map(|m| m.ldlj));
        for s in &metrics.signs {
            out.duration_s.push(s.duration);
            out.ldlj.extend(s.smoothness.iter().filter_map(|m| m.ldlj));
        }
        for w in &animation.warnings {
            *out.synthesis.entry(w.kind.as_str()).or_default() += 1;
        }
        for w in metrics.warnings() {
            *out.checks.entry(w.kind.as_str()).or_default() += 1;
        }
        for l in metrics
            .limits
            .iter()
            .filter(|l| l.peak.summary.max > LIMIT_TOLERANCE)
        {
            *out.limit_joints.entry(l.joint_name).or_default() += 1;
        }
        for p in metrics
            .penetrations
            .iter()
            .filter(|p| p.peak.summary.max > PENETRATION_TOLERANCE)
        {
            *out.penetration_pairs.entry(p.pair.describe()).or_default() += 1;
        }
    }
    assert!(
        panics.is_empty(),
        "{} signs panicked: {panics:?}",
        panics.len()
    );
    assert!(non_finite.is_empty(), "NaN or infinity in {non_finite:?}");
    out
}

fn print_table(corpus: &str, c: &Collected) {
    println!("\n### {corpus}: {} signs at {CORPUS_FPS} fps\n", c.signs);
    println!("| measure | unit | n | median | p90 | max |\n|---|---|---|---|---|---|");
    println!(
        "{}",
        row("location error (per target)", "mm", c.location_mm.clone())
    );
    println!(
        "{}",
        row(
            "contact miss (touch/close targets)",
            "mm",
            c.contact_miss_mm.clone()
        )
    );
    println!("{}", row("palm direction error", "°", c.palm_deg.clone()));
    println!(
        "{}",
        row("finger direction error", "°", c.finger_deg.clone())
    );
    println!(
        "{}",
        row(
            "worst penetration (per sign)",
            "mm",
            c.penetration_mm.clone()
        )
    );
    println!(
        "{}",
        row(
            "worst joint-limit excess (per sign)",
            "°",
            c.limit_deg.clone()
        )
    );
    println!(
        "{}",
        row("LDLJ, wrist, per sign and hand", "", c.ldlj.clone())
    );
    println!(
        "{}",
        row(
            "LDLJ, wrist, per movement (target to target)",
            "",
            c.movement_ldlj.clone()
        )
    );
    println!("{}", row("sign duration", "s", c.duration_s.clone()));
    let kinds = [
        WarningKind::Unreachable,
        WarningKind::OrientationMissed,
        WarningKind::ConflictingOrientation,
        WarningKind::ContactMissed,
        WarningKind::Penetration,
        WarningKind::JointLimit,
        WarningKind::Unsupported,
        WarningKind::Location,
    ];
    println!("\n| warning | from the performer | from the metrics |\n|---|---|---|");
    for kind in kinds {
        let name = kind.as_str();
        println!(
            "| {name} | {} | {} |",
            c.synthesis.get(name).copied().unwrap_or(0),
            c.checks.get(name).copied().unwrap_or(0)
        );
    }
    let top = |counts: Vec<(String, usize)>| {
        let mut counts = counts;
        counts.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        counts
            .iter()
            .take(8)
            .map(|(name, n)| format!("{name} {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "\njoint-limit warnings by joint (signs): {}",
        top(c
            .limit_joints
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect())
    );
    println!(
        "penetration warnings by pair (signs): {}",
        top(c.penetration_pairs.clone().into_iter().collect())
    );
    println!(
        "contact misses (targets): {}, of which the target itself lies outside the band: {}",
        c.contact_misses.0, c.contact_misses.1
    );
}

#[test]
fn every_corpus_sign_performs_without_panic_or_nan_and_is_measured() {
    let avatar = default_avatar();
    let ngt = ngt_signs();
    assert!(ngt.len() > 2000, "{} NGT signs", ngt.len());
    let hearai = hearai_signs();
    assert!(hearai.len() > 150, "{} hearai signs", hearai.len());
    let ngt_run = run(&avatar, &ngt);
    let hearai_run = run(&avatar, &hearai);
    assert_eq!(ngt_run.signs, ngt.len());
    assert_eq!(hearai_run.signs, hearai.len());
    print_table("NGT (gestural SiGML)", &ngt_run);
    print_table("hearai (HamNoSys)", &hearai_run);
}
