use signloom::avatar::default_avatar;
use signloom::metrics::report;
use signloom::sigml::gestural::read_sign;
use signloom::sigml::{SignBody, read};
use signloom::synth::perform::{PerformOptions, Performer, SignInput};
use std::path::PathBuf;

#[test]
fn ngt_ori() {
    let avatar = default_avatar();
    let mut performer = Performer::new(&avatar).unwrap();
    let options = PerformOptions {
        fps: 60.0,
        ..PerformOptions::default()
    };
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/ngt-gestural");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "sigml"))
        .collect();
    files.sort();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let doc = read(&text).unwrap();
        for sign in doc.signs() {
            if let SignBody::Gestural(el) = &sign.body {
                let (spec, _) = read_sign(el);
                eprintln!("SIGN {}", path.file_stem().unwrap().to_string_lossy());
                let a = performer.perform(&[SignInput::unlocated(spec)], &options);
                let m = report(&a, &avatar).unwrap();
                let name = path.file_stem().unwrap().to_string_lossy().to_string();
                for p in &m.penetrations {
                    if p.peak.summary.max > 0.005 {
                        println!(
                            "PEN {name} [{}] {:.1}mm at {:.2}s",
                            p.pair.describe(),
                            p.peak.summary.max * 1e3,
                            p.peak.time
                        );
                    }
                }
                for t in &m.targets {
                    let p = t.palm_error.unwrap_or(0.0).to_degrees();
                    let f = t.finger_error.unwrap_or(0.0).to_degrees();
                    println!(
                        "ORI {name} t{} {:?} {:.2}s palm {p:.0} finger {f:.0} [{}]",
                        t.target, t.side, t.time, t.label
                    );
                }
                for w in &a.warnings {
                    if w.message.contains("wrist cannot") {
                        println!("WRI {name} {}", w.message);
                    }
                }
            }
        }
    }
}
