//! Time courses compared: the step-driven damped controller of the seed, the minimum-jerk
//! course, and the scheme signloom uses (a minimum-jerk reference with a stiff follow-through
//! controller, the reference led by the controller's lag). The figures printed here are the
//! ones `docs/synthesis.md` quotes (`cargo test --test synth_controller -- --nocapture`).

use glam::Vec3;
use signloom::metrics::{JerkNormalisation, log_dimensionless_jerk};
use signloom::synth::controller::{CRITICAL_DAMPING, FOLLOW_THROUGH_TIME_CONSTANT};
use signloom::synth::{ControllerParams, QuinticCourse, ScalarState, VectorState};

/// The move: 0.3 s (the mean syllable, Wilbur & Nolen 1986) over 0.2 m, sampled at 240 Hz.
const DURATION: f32 = 0.3;
const AMPLITUDE: f32 = 0.2;
const RATE: f32 = 240.0;
/// Window measured: 1.5 × the duration, so the spring's tail is inside it.
const WINDOW: f32 = 1.5 * DURATION;

struct Measures {
    peak_fraction: f32,
    ldlj: f32,
    arrival: f32,
}

fn measure(path: &[f32]) -> Measures {
    let dt = 1.0 / RATE;
    let speeds: Vec<f32> = path.windows(2).map(|w| (w[1] - w[0]) / dt).collect();
    let peak = speeds
        .iter()
        .enumerate()
        .fold((0, 0.0f32), |m, (i, v)| if *v > m.1 { (i, *v) } else { m });
    let arrival = path
        .iter()
        .position(|x| *x >= 0.98 * AMPLITUDE)
        .map_or(f32::INFINITY, |i| i as f32 * dt);
    let points: Vec<Vec3> = path.iter().map(|x| Vec3::new(*x, 0.0, 0.0)).collect();
    Measures {
        peak_fraction: (peak.0 as f32 + 0.5) * dt / DURATION,
        ldlj: log_dimensionless_jerk(&points, dt, JerkNormalisation::Amplitude).unwrap(),
        arrival,
    }
}

fn samples() -> usize {
    (WINDOW * RATE) as usize + 1
}

fn step_driven_spring() -> Vec<f32> {
    let c = ControllerParams::critical_for_duration(DURATION)
        .unwrap()
        .step(1.0 / RATE)
        .unwrap();
    let mut s = ScalarState::at_rest(0.0);
    let mut out = vec![0.0];
    for _ in 1..samples() {
        s.step(AMPLITUDE, &c);
        out.push(s.position);
    }
    out
}

fn min_jerk() -> Vec<f32> {
    let c = QuinticCourse::min_jerk(0.0, AMPLITUDE, DURATION).unwrap();
    (0..samples())
        .map(|i| c.sample(i as f32 / RATE).position)
        .collect()
}

/// Minimum-jerk reference followed by the stiff spring, the reference `lead` seconds early.
fn followed_min_jerk(lead: f32) -> Vec<f32> {
    let params = ControllerParams::new(FOLLOW_THROUGH_TIME_CONSTANT, CRITICAL_DAMPING).unwrap();
    let c = params.step(1.0 / RATE).unwrap();
    let course = QuinticCourse::min_jerk(0.0, AMPLITUDE, DURATION).unwrap();
    let mut s = VectorState::at_rest(Vec3::ZERO);
    let mut out = vec![0.0];
    for i in 1..samples() {
        let t = i as f32 / RATE;
        s.step(Vec3::X * course.sample(t + lead).position, &c);
        out.push(s.position.x);
    }
    out
}

#[test]
fn time_courses_compared() {
    let lag = ControllerParams::new(FOLLOW_THROUGH_TIME_CONSTANT, CRITICAL_DAMPING)
        .unwrap()
        .tracking_lag();
    let spring = measure(&step_driven_spring());
    let quintic = measure(&min_jerk());
    let followed = measure(&followed_min_jerk(lag));
    let unled = measure(&followed_min_jerk(0.0));
    for (name, m) in [
        ("step-driven spring", &spring),
        ("minimum jerk", &quintic),
        ("min-jerk + spring, led", &followed),
        ("min-jerk + spring, not led", &unled),
    ] {
        println!(
            "{name:28} peak speed at {:.2} T, LDLJ {:.2}, 98 % at {:.3} s",
            m.peak_fraction, m.ldlj, m.arrival
        );
    }
    // Minimum jerk peaks mid-way; the step-driven spring peaks at t = 1/ω = T/5.834.
    assert!((quintic.peak_fraction - 0.5).abs() < 0.02);
    assert!((spring.peak_fraction - 1.0 / 5.834).abs() < 0.03);
    // Both arrive (98 %) at about T: the spring by construction, minimum jerk at τ = 0.865.
    assert!(
        (spring.arrival - DURATION).abs() < 0.01
            && (quintic.arrival - 0.865 * DURATION).abs() < 0.01
    );
    // The step's onset jerk makes the spring much less smooth.
    assert!(spring.ldlj < quintic.ldlj - 1.0);
    // The follow-through spring keeps minimum jerk's smoothness (the window is the same for
    // all, so the small gain is its slightly softer stop) and its mid-way speed peak.
    assert!(
        followed.ldlj > quintic.ldlj - 0.3,
        "{} vs {}",
        followed.ldlj,
        quintic.ldlj
    );
    assert!((followed.peak_fraction - 0.5).abs() < 0.04);
    // Leading the reference by the ramp lag 2ζ/ω recovers most of the delay: without it the
    // move arrives more than one lag late, with it within 35 ms of the planned course and
    // still before T.
    assert!(unled.arrival - quintic.arrival > lag);
    assert!(followed.arrival - quintic.arrival < 0.035 && followed.arrival <= DURATION);
}

#[test]
fn any_frame_rate_gives_the_same_motion() {
    let params = ControllerParams::critical_for_duration(DURATION).unwrap();
    let at = |fps: f32| {
        let c = params.step(1.0 / fps).unwrap();
        let mut s = VectorState::at_rest(Vec3::ZERO);
        for _ in 0..(fps * 0.2).round() as usize {
            s.step(Vec3::new(0.1, -0.2, 0.05), &c);
        }
        s.position
    };
    let (p25, p30, p240) = (at(25.0), at(30.0), at(240.0));
    assert!(p25.distance(p240) < 1e-5 && p30.distance(p240) < 1e-5);
}
