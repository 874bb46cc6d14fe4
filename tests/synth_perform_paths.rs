//! Movement paths on the avatar: a circle is a circle of the notated plane and size, a
//! repeated movement repeats, a symmetric sign mirrors, the elbow's swivel stays continuous.

mod perform_support;

use glam::{Vec2, Vec3};
use perform_support::*;
use signloom::avatar::Avatar;
use signloom::synth::Animation;
use signloom::synth::perform::sizes::CIRCLE_RADIUS_HAND_LENGTHS;
use signloom::synth::perform::timing::{CIRCLE_REVOLUTION, INITIAL_HOLD};
use signloom::synth::perform::{PerformOptions, perform};

/// Frame rate of the path tests: fine enough that the sampled path is the path.
const FPS: f32 = 120.0;

fn fine() -> PerformOptions {
    PerformOptions {
        fps: FPS,
        ..still()
    }
}

/// World positions of the first target's hand part over frames `[from, to]` (seconds).
fn part_path(avatar: &Avatar, animation: &Animation, from: f32, to: f32) -> Vec<Vec3> {
    let mark = &animation.targets[0];
    let (a, b) = (animation.nearest_frame(from), animation.nearest_frame(to));
    (a..=b)
        .map(|f| {
            avatar
                .skeleton
                .forward_kinematics(&animation.frames()[f])
                .point(mark.hand_joint, mark.hand_offset)
        })
        .collect()
}

/// Least-squares circle through 2-D points (Kåsa 1976): centre and radius.
fn fit_circle(points: &[Vec2]) -> (Vec2, f32) {
    // Minimise Σ (x² + y² + D x + E y + F)²: 3×3 normal equations, solved by Cramer's rule.
    let mut m = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    for p in points {
        let (x, y) = (p.x as f64, p.y as f64);
        let row = [x, y, 1.0];
        let rhs = -(x * x + y * y);
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += row[i] * row[j];
            }
            r[i] += row[i] * rhs;
        }
    }
    let det = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det(m);
    let solve = |k: usize| {
        let mut a = m;
        for i in 0..3 {
            a[i][k] = r[i];
        }
        det(a) / d
    };
    let (dd, ee, ff) = (solve(0), solve(1), solve(2));
    let centre = Vec2::new((-dd / 2.0) as f32, (-ee / 2.0) as f32);
    let radius = ((dd * dd + ee * ee) / 4.0 - ff).sqrt() as f32;
    (centre, radius)
}

fn circle_check(notation: &str, normal: Vec3, plane: (Vec3, Vec3)) {
    for avatar in avatars() {
        let animation = perform(&avatar, &[hamnosys(notation)], &fine());
        let start = animation.targets[0].time + INITIAL_HOLD;
        let path = part_path(&avatar, &animation, start, start + CIRCLE_REVOLUTION);
        let across: Vec<f32> = path.iter().map(|p| p.dot(normal)).collect();
        let spread = across.iter().cloned().fold(f32::MIN, f32::max)
            - across.iter().cloned().fold(f32::MAX, f32::min);
        assert!(
            spread < 2e-3,
            "{} {notation}: the path leaves its plane by {:.1} mm",
            avatar.name,
            spread * 1e3
        );
        let flat: Vec<Vec2> = path
            .iter()
            .map(|p| Vec2::new(p.dot(plane.0), p.dot(plane.1)))
            .collect();
        let (centre, radius) = fit_circle(&flat);
        let wanted = CIRCLE_RADIUS_HAND_LENGTHS * avatar.measurements.hand_length;
        assert!(
            (radius - wanted).abs() < 0.02 * wanted,
            "{} {notation}: radius {radius:.4} m, notated {wanted:.4} m",
            avatar.name
        );
        let worst = flat
            .iter()
            .map(|p| (p.distance(centre) - radius).abs())
            .fold(0.0, f32::max);
        assert!(
            worst < 1e-3,
            "{} {notation}: {:.1} mm off the fitted circle",
            avatar.name,
            worst * 1e3
        );
        eprintln!(
            "{} {notation}: off-plane {:.2} mm, radius {:.1} mm (notated {:.1}), worst off-circle {:.2} mm",
            avatar.name,
            spread * 1e3,
            radius * 1e3,
            wanted * 1e3,
            worst * 1e3
        );
        // The whole circle is travelled: the path's angular extent round the centre.
        let angles: Vec<f32> = flat
            .iter()
            .map(|p| (p.y - centre.y).atan2(p.x - centre.x))
            .collect();
        let turned: f32 = angles
            .windows(2)
            .map(|w| {
                let d = w[1] - w[0];
                (d + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI
            })
            .sum();
        assert!(
            (turned.abs() - std::f32::consts::TAU).abs() < 0.3,
            "{} {notation}: turned {turned:.2} rad",
            avatar.name
        );
    }
}

#[test]
fn a_circle_about_the_forward_axis_is_a_circle_of_the_frontal_plane_and_notated_size() {
    circle_check(
        "hamflathand,hamextfingeruo,hampalmd,hamchest,hamcircleo",
        Vec3::Z,
        (Vec3::X, Vec3::Y),
    );
}

#[test]
fn a_circle_about_the_vertical_axis_lies_in_the_horizontal_plane() {
    circle_check(
        "hamflathand,hamextfingeruo,hampalmd,hamchest,hamcircleu",
        Vec3::Y,
        (Vec3::X, Vec3::Z),
    );
}

/// Local maxima of `values` that stand at least `prominence` above the minima around them.
fn peaks(values: &[f32], prominence: f32) -> usize {
    let mut count = 0;
    let mut low = values[0];
    let mut high = f32::MIN;
    let mut rising = true;
    for &v in values {
        if rising {
            if v > high {
                high = v;
            }
            if high - v > prominence && high - low > prominence {
                count += 1;
                rising = false;
                low = v;
            }
        } else {
            if v < low {
                low = v;
            }
            if v - low > prominence {
                rising = true;
                high = v;
            }
        }
    }
    count
}

#[test]
fn a_movement_repeated_several_times_from_the_start_goes_out_three_times_and_comes_back() {
    let avatar = &avatars()[0];
    let animation = perform(
        avatar,
        &[hamnosys(
            "hamflathand,hamextfingeruo,hampalmd,hamchest,hammoveo,hamrepeatfromstartseveral",
        )],
        &fine(),
    );
    // To the end: the return to rest brings the last stroke back down.
    let start = animation.targets[0].time;
    let path = part_path(avatar, &animation, start, animation.duration());
    let out: Vec<f32> = path.iter().map(|p| p.z).collect();
    assert_eq!(peaks(&out, 0.05), 3, "three strokes out: {out:?}");
    // Each return comes back to where the first stroke began.
    let base = out[0];
    let lows: Vec<f32> = out
        .windows(3)
        .filter(|w| w[1] < w[0] && w[1] <= w[2])
        .map(|w| w[1])
        .collect();
    assert!(lows.len() >= 2, "{lows:?}");
    for low in &lows[..2] {
        assert!(
            (low - base).abs() < 0.01,
            "returned to {low:.3}, started at {base:.3}"
        );
    }
}

#[test]
fn a_continued_repetition_moves_on_and_a_reversed_one_comes_back() {
    let avatar = &avatars()[0];
    let travel = |notation: &str| {
        let animation = perform(avatar, &[hamnosys(notation)], &fine());
        let start = animation.targets[0].time;
        let path = part_path(avatar, &animation, start, animation.signs[0].end);
        path.last().unwrap().y - path[0].y
    };
    // Upward from the stomach, so twice the movement stays within reach.
    let once = travel("hamflathand,hamextfingeruo,hampalmd,hamstomach,hammoveu");
    let continued =
        travel("hamflathand,hamextfingeruo,hampalmd,hamstomach,hammoveu,hamrepeatcontinue");
    let reversed =
        travel("hamflathand,hamextfingeruo,hampalmd,hamstomach,hammoveu,hamrepeatreverse");
    assert!(once > 0.1, "moved out {once:.3} m");
    assert!(
        (continued - 2.0 * once).abs() < 0.01 * 2.0,
        "continued {continued:.3} vs 2 × {once:.3}"
    );
    assert!(
        reversed.abs() < 0.005,
        "reversed ends {reversed:.3} m from the start"
    );
}

/// The hands move apart (the right hand to the right): moving toward each other from the
/// chest they would meet, and the dominant hand keeps out of the other's palm there.
#[test]
fn a_left_right_symmetric_sign_mirrors_the_hands() {
    for avatar in avatars() {
        let animation = perform(
            &avatar,
            &[hamnosys(
                "hamsymmlr,hamflathand,hamextfingeruo,hampalmd,hamchest,hammover",
            )],
            &still(),
        );
        let (right, left) = (
            joint(&avatar, "r_radiocarpal"),
            joint(&avatar, "l_radiocarpal"),
        );
        let mut moved = 0.0f32;
        let mut worst = 0.0f32;
        let first = avatar.skeleton.forward_kinematics(&animation.frames()[0]);
        // The body's mid-sagittal plane (the H-Anim centres are not exactly symmetric about x = 0).
        let midline = 0.5
            * (first.positions[joint(&avatar, "l_shoulder").0].x
                + first.positions[joint(&avatar, "r_shoulder").0].x);
        // From the initial posture to the end of the sign (the rest pose itself follows the
        // skeleton, whose H-Anim centres are a centimetre off symmetric).
        let (from, to) = (
            animation.nearest_frame(animation.targets[0].time),
            animation.nearest_frame(animation.signs[0].end),
        );
        for pose in &animation.frames()[from..=to] {
            let world = avatar.skeleton.forward_kinematics(pose);
            let (r, l) = (world.positions[right.0], world.positions[left.0]);
            let mirrored = Vec3::new(2.0 * midline - l.x, l.y, l.z);
            assert!(
                r.distance(mirrored) < 0.002,
                "{}: right {r}, left mirrored {mirrored}",
                avatar.name
            );
            moved = moved.max(r.distance(first.positions[right.0]));
            worst = worst.max(r.distance(mirrored));
        }
        eprintln!("{}: mirror error up to {:.2} mm", avatar.name, worst * 1e3);
        assert!(moved > 0.2, "the hands moved {moved:.2} m");
    }
}
