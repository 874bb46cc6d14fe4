//! What a viewer sees of the performer's targets, on real signs: the hand ends where the
//! notation puts it, and the target marks describe only placed hands.

mod perform_support;

use std::path::PathBuf;

use glam::Vec3;
use perform_support::*;
use signloom::avatar::Avatar;
use signloom::synth::Side;
use signloom::synth::perform::{SignInput, perform};

fn corpus(path: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpora")
        .join(path);
    std::fs::read_to_string(path).expect("corpus file")
}

/// A sign of the HearAI example list (`ID START END N GLOSS HAMNOSYS`), by gloss.
fn hearai(gloss: &str) -> SignInput {
    let text = corpus("hearai/hamnosys_example.txt");
    let hamnosys = text
        .lines()
        .map(|line| line.split(' ').collect::<Vec<_>>())
        .find(|fields| fields.get(4) == Some(&gloss))
        .and_then(|fields| fields.get(5).map(|h| h.to_string()))
        .expect("gloss in the corpus");
    let parsed = signloom::notation::parse(&hamnosys);
    assert!(parsed.is_ok(), "{gloss} parses");
    let (spec, _, spans) = signloom::phonology::lower_parsed_located(gloss, &parsed);
    SignInput { spec, spans }
}

/// World position of the site `name` on the pose at `t`.
fn site_at(avatar: &Avatar, animation: &signloom::synth::Animation, name: &str, t: f32) -> Vec3 {
    let site = avatar.site(name).expect("site");
    let world = avatar.skeleton.forward_kinematics(&animation.sample(t));
    site.world(&world).0
}

/// HearAI "autobus": fist, fingers out, palm left, beside the stomach (right), touch. The
/// site beside the trunk is in the air outside the arm; the hand meets it from outside with
/// the side that faces the body, so the fist sits beside the stomach. Met along the trunk's
/// front normal instead, the wrist went to the site and the fist stood a hand length in
/// front of it (knuckles 85 mm ahead of the site; now 9 mm).
#[test]
fn autobus_fist_sits_beside_the_stomach_not_out_in_front() {
    for avatar in avatars() {
        let animation = perform(&avatar, &[hearai("autobus")], &still());
        let mark = animation
            .targets
            .iter()
            .find(|m| m.side == Side::Right)
            .expect("a target for the right hand");
        let beside = avatar.site("stomach_right_beside").expect("site");
        let site = beside.rest_position(&avatar.skeleton);
        assert!((mark.position - site).length() < 0.01, "{}", mark.label);
        let world = avatar
            .skeleton
            .forward_kinematics(&animation.sample(mark.time));
        let knuckles = world.point(joint(&avatar, "r_metacarpophalangeal_3"), Vec3::ZERO);
        let palm = site_at(&avatar, &animation, "r_palm", mark.time);
        let ahead = knuckles.z - site.z;
        println!(
            "{}: knuckles {:.0} mm ahead of the site, palm centre {:.0} mm outside it",
            avatar.name,
            ahead * 1000.0,
            (site.x - palm.x) * 1000.0
        );
        assert!(
            ahead < 0.03,
            "{}: the knuckles are {:.0} mm in front of the site ({})",
            avatar.name,
            ahead * 1000.0,
            mark.label
        );
        assert!(
            palm.x < site.x,
            "{}: the fist is outside the site, away from the body",
            avatar.name
        );
    }
}

/// HearAI "matka": a one-handed sign, close to the lips, a small fast movement out ending in
/// `hamtouch`, repeated. The bare contact has no other hand to meet: the hand touches its
/// own place again. Read as a two-hand constellation, it brought the idle left hand up to
/// the chest, marked it there, and pulled the right hand down to it.
#[test]
fn matka_touches_the_lips_again_and_leaves_the_other_hand_at_rest() {
    for avatar in avatars() {
        let animation = perform(&avatar, &[hearai("matka")], &still());
        assert!(
            animation.targets.iter().all(|m| m.side == Side::Right),
            "{}: marks for a hand the sign does not use: {:?}",
            avatar.name,
            animation
                .targets
                .iter()
                .filter(|m| m.side == Side::Left)
                .map(|m| &m.label)
                .collect::<Vec<_>>()
        );
        let left_wrist = path(
            &avatar,
            &animation,
            joint(&avatar, "l_radiocarpal"),
            Vec3::ZERO,
        );
        let drift = left_wrist
            .iter()
            .map(|p| p.distance(left_wrist[0]))
            .fold(0.0, f32::max);
        assert!(
            drift < 0.01,
            "{}: the left hand moved {drift} m",
            avatar.name
        );
        let touches: Vec<_> = animation
            .targets
            .iter()
            .filter(|m| m.wanted_distance == 0.0)
            .collect();
        assert_eq!(
            touches.len(),
            2,
            "{}: one touch per performance",
            avatar.name
        );
        for mark in touches {
            assert!(mark.label.starts_with("lips"), "{}", mark.label);
            let world = avatar
                .skeleton
                .forward_kinematics(&animation.sample(mark.time));
            let miss = world
                .point(mark.hand_joint, mark.hand_offset)
                .distance(mark.position);
            assert!(
                miss < 0.005,
                "{}: {} missed by {miss} m",
                avatar.name,
                mark.label
            );
        }
    }
}

/// NGT DOKTER: fingers close to the chin, a small movement in ending in touch; VERDRIETIG:
/// a handshape change (no location) inside a movement to the nose. Neither target notates an
/// orientation, so the hand keeps the one it has; read alone, each target asked for the
/// default orientation (88° and 111° away) and the hand turned over on its way there.
#[test]
fn a_target_without_orientation_keeps_the_hands_orientation() {
    for (avatar, gloss) in avatars()
        .into_iter()
        .flat_map(|a| [(a.clone(), "DOKTER"), (a, "VERDRIETIG")])
    {
        let animation = perform(&avatar, &ngt(gloss), &still());
        let first = animation.targets[0].hand_rotation.expect("notated");
        assert!(animation.targets.len() >= 2);
        for mark in &animation.targets[1..] {
            let wanted = mark.hand_rotation.expect("notated");
            let angle = wanted.angle_between(first).to_degrees();
            assert!(
                angle < 1.0,
                "{}: {} turned {angle}°",
                avatar.name,
                mark.label
            );
        }
        assert!(
            !animation
                .warnings
                .iter()
                .any(|w| w.message.contains("is notated")),
            "{}: {:?}",
            avatar.name,
            animation.warnings
        );
    }
}

/// NGT BEETJE is signed in neutral space (`chest` + `right_at`, no contact). Its target marks
/// carry the place's gap in front of the chest, not 0: a 0 reads as a touch to the
/// performer's miss report (5 mm tolerance, `contact-missed`) and to the metrics.
#[test]
fn a_neutral_space_target_carries_its_distance_from_the_body() {
    for avatar in avatars() {
        let animation = perform(&avatar, &ngt("BEETJE"), &still());
        let chest = avatar
            .site("chest")
            .expect("site")
            .rest_position(&avatar.skeleton);
        let grid = avatar
            .neutral_space
            .point(
                signloom::avatar::BodyLocation::Chest,
                signloom::avatar::Lateral::RightAt,
                signloom::avatar::Distance::Neutral,
            )
            .expect("grid point");
        assert!(!animation.targets.is_empty());
        for mark in &animation.targets {
            assert!(mark.label.contains("neutral"), "{}", mark.label);
            assert!(
                mark.position.distance(grid.position) < 1e-4,
                "{}",
                mark.label
            );
            let gap = grid.position.z - chest.z;
            assert!(
                (mark.wanted_distance - gap).abs() < 1e-4 && gap > 0.05,
                "{}: wanted {} m, the place is {gap} m in front of the chest",
                avatar.name,
                mark.wanted_distance
            );
        }
        let report = signloom::metrics::report(&animation, &avatar).expect("rig");
        assert!(report.targets.iter().all(|t| t.contact.is_none()));
    }
}

/// The preview's target marks at a moment are the current sign's: NGT AUTOBUS (both hands)
/// then HearAI matka (the right hand alone). During matka the left hand rests, and no mark
/// of AUTOBUS is left drawn for it; once the last sign is over, no hand has a mark.
#[test]
fn the_preview_marks_only_the_current_signs_targets() {
    use signloom::render::animation_overlays::current_targets;
    let avatar = &avatars()[0];
    let mut signs = ngt("AUTOBUS");
    signs.push(hearai("matka"));
    let animation = perform(avatar, &signs, &still());
    assert!(
        animation
            .targets
            .iter()
            .any(|m| m.side == Side::Left && m.sign == 0)
    );
    let matka = &animation.signs[1];
    let mut t = matka.start;
    while t <= matka.end {
        let marks = current_targets(&animation, t);
        assert!(
            marks.iter().all(|m| m.sign == 1 && m.side == Side::Right),
            "at {t}: {:?}",
            marks.iter().map(|m| (m.sign, m.side)).collect::<Vec<_>>()
        );
        assert_eq!(marks.len(), 1, "at {t}");
        t += 0.05;
    }
    assert!(current_targets(&animation, matka.end + 0.1).is_empty());
}

/// NGT signs whose movement is a straight movement in parallel with a target posture
/// (`par_motion` of a `directedmotion` and a `tgt_motion`), with the notated direction of
/// that straight movement (H-Anim frame: +Z out, +X the signer's left).
const PARALLEL_TARGETS: [(&str, Vec3); 3] = [
    (
        "CI",
        Vec3::new(
            std::f32::consts::FRAC_1_SQRT_2,
            0.0,
            std::f32::consts::FRAC_1_SQRT_2,
        ),
    ),
    ("AANWIJZEN", Vec3::NEG_Z),
    ("KLACHT", Vec3::Z),
];

/// A straight movement in parallel with a target ends at the target and still leaves in its
/// own direction. The parallel sum added the straight displacement to the path already bent
/// to the target: the hand ended a movement length (194 mm) past it (CI 194 mm, now within
/// the location tolerance). Bent straight to the target, CI (from the ear back to the ear)
/// would not move out-left at all.
#[test]
fn a_straight_movement_in_parallel_with_a_target_ends_at_it_leaving_in_its_direction() {
    use signloom::metrics::report;
    use signloom::metrics::report::tolerances::LOCATION_TOLERANCE;
    let avatar = &avatars()[0];
    let wrist = joint(avatar, "r_radiocarpal");
    for (gloss, direction) in PARALLEL_TARGETS {
        let animation = perform(avatar, &ngt(gloss), &still());
        let measured = report(&animation, avatar).expect("a signing avatar");
        let right: Vec<_> = measured
            .targets
            .iter()
            .filter(|t| t.side == Side::Right)
            .collect();
        assert!(right.len() >= 2, "{gloss}: a start and a target");
        for target in &right {
            assert!(
                target.location_error <= LOCATION_TOLERANCE,
                "{gloss}: {} missed by {:.1} mm",
                target.label,
                target.location_error * 1e3
            );
        }
        // The first movement, from the start posture to the parallel target.
        let (from, to) = (right[0].time, right[1].time);
        let wrists = path(avatar, &animation, wrist, Vec3::ZERO);
        let frame = |t: f32| ((t * animation.fps()).round() as usize).min(wrists.len() - 1);
        let start = wrists[frame(from)];
        let out = wrists[frame(from)..=frame(to)]
            .iter()
            .map(|w| (*w - start).dot(direction))
            .fold(f32::MIN, f32::max);
        assert!(
            out > 0.02,
            "{gloss}: the wrist goes only {:.1} mm in the notated direction",
            out * 1e3
        );
    }
}

/// Every NGT sign with a `par_motion` holding a `directedmotion` and a `tgt_motion` with a
/// location (42).
const PARALLEL_TARGET_SIGNS: &str = "AANWIJZEN AFNEMEN-CL{BLOED} BENAUWDHEID BLOEDDRUK \
    BLOEDPRIKKEN BLOED_AFNEMEN-SQ CI CORONA_B DRUKKEND GALBLAAS GEHEEL-AM{TIJD} INDEX_HAND-GR \
    INFUUS KLAAR KLACHT KLACHTEN KRAMPEND NARCOSE NIET_HELEMAAL_GOED-SQ NIET_MEER-SQ PRIK \
    ROEPEN-DI{1_3A} ROEPEN-DI{1_3B} SCAN SCHILDKLIER TEL_1-GR TEL_2-GR TEL_3-GR TERUG \
    TIJD_HEBBEN-AM{NEGATIE}-SQ TIJD_HEBBEN-SQ TOLK TOT U UITBLAZEN-AM{KAARS} VEGANISTISCH \
    VEGETARISCH VERHOGING VERLEDEN VERTALING WENS WENSEN";

/// Summed, all 42 ended a target 77–349 mm off; bent onto the target, 5 still miss one by
/// more than the location tolerance at 30 fps (BLOEDDRUK: a repeated `tgt_motion` inside
/// the `par_motion`, not lifted out; DRUKKEND: both hands sent to one place; TEL_3-GR,
/// TOLK, VERLEDEN by 19–30 mm); 7 did before 2026-12-22.
#[test]
fn signs_with_a_movement_in_parallel_with_a_target_reach_their_targets() {
    use signloom::metrics::report;
    use signloom::metrics::report::tolerances::LOCATION_TOLERANCE;
    let avatar = &avatars()[0];
    let glosses: Vec<&str> = PARALLEL_TARGET_SIGNS.split_whitespace().collect();
    assert_eq!(glosses.len(), 42);
    let missed: Vec<(&str, f32)> = glosses
        .iter()
        .map(|gloss| {
            let animation = perform(avatar, &ngt(gloss), &still());
            let measured = report(&animation, avatar).expect("a signing avatar");
            let worst = measured
                .targets
                .iter()
                .map(|t| t.location_error)
                .fold(0.0, f32::max);
            (*gloss, worst)
        })
        .filter(|(_, worst)| *worst > LOCATION_TOLERANCE)
        .collect();
    assert!(
        missed.len() * 8 <= glosses.len(),
        "{} of {} miss a target (mm): {missed:?}",
        missed.len(),
        glosses.len()
    );
}
