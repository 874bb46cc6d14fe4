//! The arms stay out of the torso in real NGT signs, on both built-in avatars, measured by
//! `metrics::report` (the same capsules as the corpus table, docs/synthesis.md §9):
//! hands meeting in front of the chest are moved out until the wrists clear it (§7), a
//! "between" place on the body is on the skin, not inside it, movements keep the wrist out
//! of the torso and the neck (§8), and the hand keeps out of the head (§7, §8).

mod perform_support;

use perform_support::{avatars, joints_at, ngt, performed, still};
use signloom::avatar::Side;
use signloom::avatar::default_avatar;
use signloom::metrics::report;
use signloom::metrics::report::collisions::BodyPair;
use signloom::metrics::report::tolerances::PENETRATION_TOLERANCE;
use signloom::synth::perform::{PerformOptions, Performer};

/// The deepest overlap of `pair` over the NGT sign `gloss` (its first sign) on every built-in
/// avatar (m), with the avatar's name.
fn deepest(gloss: &str, pair: BodyPair) -> Vec<(String, f32)> {
    deepest_with(gloss, pair, &still())
}

/// [`deepest`], performed with `options`.
fn deepest_with(gloss: &str, pair: BodyPair, options: &PerformOptions) -> Vec<(String, f32)> {
    let sign = ngt(gloss).remove(0);
    avatars()
        .iter()
        .map(|avatar| {
            let mut performer = Performer::new(avatar).expect("built-in avatar");
            let animation = performer.perform(std::slice::from_ref(&sign), options);
            let metrics = report(&animation, avatar).expect("metrics");
            let depth = metrics
                .penetrations
                .iter()
                .filter(|p| p.pair == pair)
                .map(|p| p.peak.summary.max)
                .fold(0.0, f32::max);
            (avatar.name.clone(), depth)
        })
        .collect()
}

/// Both forearms and hands of each NGT sign in `glosses` stay out of the torso on every
/// built-in avatar, within the metrics' tolerance.
fn assert_forearms_and_hands_out_of_the_torso(glosses: &[&str]) {
    for gloss in glosses {
        for side in Side::BOTH {
            for pair in [BodyPair::ForearmTorso(side), BodyPair::HandTorso(side)] {
                for (avatar, depth) in deepest(gloss, pair) {
                    assert!(
                        depth <= PENETRATION_TOLERANCE,
                        "{gloss} on {avatar}: {} {:.1} mm deep",
                        pair.describe(),
                        depth * 1e3
                    );
                }
            }
        }
    }
}

/// Two-handed signs whose hands meet close in front of the chest or between the shoulders
/// and the chest. Taken at that distance with the notated orientations, the wrists were
/// inside the chest: on the default avatar with ambient motion, AARDAPPEL 65 mm of left
/// forearm in the torso and 40 mm of right, AFWASSEN 56 mm left, AARDE-AM{GROND} 41 / 38 mm.
/// (NGT ALINEAS, hands touching between the neck and the shoulders, still has 26 mm of left
/// forearm in the torso on the default avatar: its hands pass through the chest between the
/// targets, see docs/synthesis.md §11.)
#[test]
fn hands_meeting_in_front_of_the_chest_keep_the_forearms_out_of_it() {
    assert_apart(
        &["AARDAPPEL", "AFWASSEN", "AARDE-AM{GROND}"],
        BodyPair::ForearmTorso,
    );
}

/// NGT VAREN: the middle fingertips meet close to the chest with the fingers forward, so the
/// wrists lie a hand's length behind the tips, behind the torso's axis. The place was moved
/// out along the torso's normal at the wrist, which there points backward: the hands came out
/// through the back (wrists 12 cm behind the shoulders). They are moved out on the side of
/// the place, the front, and stay in front of the chest.
#[test]
fn hands_whose_wrists_are_turned_into_the_chest_are_moved_out_in_front() {
    let sign = ngt("VAREN").remove(0);
    for avatar in avatars() {
        let animation = performed(&avatar, &sign);
        assert!(!animation.targets.is_empty(), "no target");
        for mark in &animation.targets {
            let at = joints_at(&avatar, &animation, mark.time);
            for (shoulder, wrist) in [
                ("r_shoulder", "r_radiocarpal"),
                ("l_shoulder", "l_radiocarpal"),
            ] {
                let ahead = at(wrist).z - at(shoulder).z;
                assert!(
                    ahead > 0.10,
                    "{} at {:.2} s: {wrist} {:.0} mm in front of the shoulder",
                    avatar.name,
                    mark.time,
                    ahead * 1e3
                );
            }
        }
    }
}

/// Movements that run toward the body from their place stop at it (docs/synthesis.md §8,
/// "The wrist kept out of the torso"). Before, on the default avatar without ambient motion,
/// NGT WASMACHINE's right forearm went 102 mm and its hand 86 mm into the torso after the
/// sign's target, VISSEN's 83 and 75 mm, PARK's forearm 33 mm.
#[test]
fn a_movement_toward_the_body_stops_at_it() {
    assert_forearms_and_hands_out_of_the_torso(&["PARK", "WASMACHINE", "VISSEN"]);
}

/// A cross-fade between two arm solutions keeps the arms out of the torso (docs/synthesis.md
/// §8, Arm continuity). Its bridge solved with the clearance off: at 60 fps on the default
/// avatar NGT BIJVOORBEELD's and PRIJS's arms went 32 mm into the torso, ZWEMBAND's 27 mm.
/// A fade out of an elbow tucked in front of the sternum swung the upper arm through the
/// chest: VERVANGEN's 154 mm, VERPLEEGKUNDIGE's 114 mm (the elbow's cost, §7).
#[test]
fn a_cross_fade_keeps_the_arms_out_of_the_torso() {
    let options = PerformOptions {
        fps: 60.0,
        ..still()
    };
    let avatar = default_avatar();
    for gloss in [
        "BIJVOORBEELD",
        "PRIJS",
        "ZWEMBAND",
        "VERVANGEN",
        "VERPLEEGKUNDIGE",
    ] {
        let sign = ngt(gloss).remove(0);
        let mut performer = Performer::new(&avatar).expect("built-in avatar");
        let animation = performer.perform(std::slice::from_ref(&sign), &options);
        let metrics = report(&animation, &avatar).expect("metrics");
        for penetration in &metrics.penetrations {
            let arm = matches!(
                penetration.pair,
                BodyPair::UpperArmTorso(_) | BodyPair::ForearmTorso(_)
            );
            assert!(
                !arm || penetration.peak.summary.max <= PENETRATION_TOLERANCE,
                "{gloss}: {} {:.1} mm deep at {:.2} s",
                penetration.pair.describe(),
                penetration.peak.summary.max * 1e3,
                penetration.peak.time
            );
        }
    }
}

/// "Between the shoulders and the chest, close" (NGT ACHTERUITGAAN-AM{GEZONDHEID}) and
/// "between the chin and the chin left, touch" (AFSPREKEN): the midpoint of the two sites lies
/// inside the body; the target is on the skin point over it, so the target itself is within
/// the contact's pass band (ACHTERUITGAAN's close target lay 4 mm from the skin, below the
/// 5–30 mm band, its midpoint inside the chest).
#[test]
fn a_place_between_two_body_sites_is_on_the_skin() {
    for gloss in ["ACHTERUITGAAN-AM{GEZONDHEID}", "AFSPREKEN"] {
        let sign = ngt(gloss).remove(0);
        for avatar in avatars() {
            let animation = performed(&avatar, &sign);
            let metrics = report(&animation, &avatar).expect("metrics");
            let between: Vec<_> = metrics
                .targets
                .iter()
                .filter(|t| t.label.starts_with("between"))
                .filter_map(|t| t.contact.as_ref().map(|c| (t, c)))
                .collect();
            assert!(!between.is_empty(), "{gloss}: no between contact target");
            for (target, contact) in between {
                assert!(
                    !contact.aimed_off_skin(),
                    "{gloss} on {}: {} aimed {:.1} mm from the skin",
                    avatar.name,
                    target.label,
                    contact.target_gap * 1e3
                );
            }
        }
    }
}

/// Where the wrist cannot turn the hand as planned, the arm solve keeps the notated hand part
/// on its path and turns the hand about it, and the solved wrist is not the planned one that
/// was kept out of the torso (docs/synthesis.md §8, "The wrist kept out of the torso"). Before,
/// without ambient motion, NGT OPEN-CL{OGEN}'s right hand went 117 mm into the torso and its
/// forearm 109 mm on the way back to rest on the default avatar (the left 95 and 86 mm);
/// BRUID's right hand 51 mm (default) and 41 mm (compact).
#[test]
fn a_hand_turned_about_its_part_keeps_the_arm_out_of_the_torso() {
    assert_forearms_and_hands_out_of_the_torso(&["OPEN-CL{OGEN}", "BRUID"]);
}

/// A hand reaching across to the other side of the body close in front of it, where no elbow
/// keeps the arm clear of the torso within the shoulder's limits, is placed further forward
/// (docs/synthesis.md §7, "Moved out of the torso"), and the move is reported. Before, NGT
/// MAAG's right forearm went 8.7 mm into the torso (default avatar, no ambient motion); with
/// ambient motion at 30 fps BOODSCHAPPEN's 7.8 mm and VOORSTELLEN-CL{PERSOON}'s 34.8 mm.
#[test]
fn a_hand_whose_arm_cannot_clear_the_body_is_placed_further_forward() {
    let glosses = ["MAAG", "BOODSCHAPPEN", "VOORSTELLEN-CL{PERSOON}"];
    assert_forearms_and_hands_out_of_the_torso(&glosses);
    for gloss in glosses {
        let animation = performed(&default_avatar(), &ngt(gloss).remove(0));
        assert!(
            animation
                .warnings
                .iter()
                .any(|w| w.message.contains("mm forward: there, no elbow position")),
            "{gloss}: the move is not reported"
        );
    }
}

/// A movement from a place at the shoulder or beside the head that runs across at its depth
/// passes the neck, which the torso proxy does not cover (it ends at the chest): the wrist
/// keeps out of the neck as it does out of the torso, round in front of it, and the hand out
/// of the head's solids (docs/synthesis.md §8). Before the neck's keep-out, without ambient
/// motion, NGT ALWEER's right hand went 71 / 72 mm into the old jaw–cranium capsule
/// (default / compact avatar) and HERFST's 79 / 76 mm; before the head's, 27 / 25 mm and
/// 5.5 / 8.6 mm into the head's solids.
/// The palm between the wrist and the notated part keeps out of the torso as they do
/// (`synth::palm_zone`). Before, with only the wrist and the part kept out, NGT AUGUSTUS's
/// right hand went 45 mm into the torso, BEHA's two hands 30 mm, KNIPPEN's 24, PAPA's 22 (60 fps,
/// ambient motion on, default avatar).
#[test]
fn the_palm_keeps_out_of_the_torso_as_the_wrist_and_the_part_do() {
    assert_apart(
        &["AUGUSTUS", "BEHA", "KNIPPEN", "PAPA"],
        BodyPair::HandTorso,
    );
}

/// The dominant hand's palm keeps out of the other hand's where the notation does not put
/// the hands together (`synth::palm_zone::OtherPalm`). Before, NGT WELKOM's two hands, both
/// sent close to the left of the chest, went 28.5 mm through each other, KOFFER's 29 mm on
/// its circles after the hands' touch, OORLOG's 26, BRANDEN's 26, VIS-AM{ETEN}'s 24 and
/// KNUFFELEN's 16 (60 fps, ambient motion on, default avatar).
#[test]
fn the_hands_keep_out_of_each_other_where_the_notation_does_not_join_them() {
    assert_apart(
        &[
            "WELKOM",
            "KOFFER",
            "OORLOG",
            "BRANDEN",
            "VIS-AM{ETEN}",
            "KNUFFELEN",
        ],
        |_| BodyPair::HandHand,
    );
}

/// A left-handed signer's dominant hand is the left one, which then keeps out of the right
/// hand's palm (the hands are run the other way round).
#[test]
fn a_left_handed_signer_keeps_the_hands_apart_too() {
    let options = PerformOptions {
        dominant: Side::Left,
        ..still()
    };
    for gloss in ["WELKOM", "KOFFER"] {
        for (avatar, depth) in deepest_with(gloss, BodyPair::HandHand, &options) {
            assert!(
                depth <= PENETRATION_TOLERANCE,
                "{gloss} left-handed on {avatar}: the hands {:.1} mm deep",
                depth * 1e3
            );
        }
    }
}

#[test]
fn a_hand_passing_the_neck_goes_round_in_front_of_it() {
    assert_hands_out_of_the_head(&["ALWEER", "HERFST"]);
}

/// Both hands of each NGT sign in `glosses` stay out of the head's solids (cranium, jaw,
/// nose, neck) on every built-in avatar, within the metrics' tolerance.
fn assert_hands_out_of_the_head(glosses: &[&str]) {
    assert_apart(glosses, BodyPair::HandHead);
}

/// For each NGT sign in `glosses`, the pair `pair` of each side stays apart on every
/// built-in avatar, within the metrics' tolerance.
fn assert_apart(glosses: &[&str], pair: fn(Side) -> BodyPair) {
    for gloss in glosses {
        for side in Side::BOTH {
            for (avatar, depth) in deepest(gloss, pair(side)) {
                assert!(
                    depth <= PENETRATION_TOLERANCE,
                    "{gloss} on {avatar}: {} {:.1} mm deep",
                    pair(side).describe(),
                    depth * 1e3
                );
            }
        }
    }
}

/// A hand keeps out of the head as it does out of the torso (docs/synthesis.md §7, §8): a
/// place close to the face or neck where the hand, turned as notated, would be inside moves
/// out (reported), a movement from or past the face is pushed out of the head's solids as
/// far as its targets allow, and so is a cross-fade between two arm solutions. Before,
/// without ambient motion (default / compact avatar), the palm went into the head by:
/// OLIEBOL 49 / 44 mm (the hand moving down from the nose), KAPPER 48 / 47 (over the
/// forehead), SCHITTEREND's left hand 47 / 40 (placed in the neck), BENZINE 31 / 42,
/// VERZINNEN 35 / 33, GEDULD 31 / 27, KASTANJE 30 / 27, MILIEU 24 / 27, SIMPEL 23 / 22.
#[test]
fn a_hand_keeps_out_of_the_head() {
    assert_hands_out_of_the_head(&[
        "OLIEBOL",
        "KAPPER",
        "SCHITTEREND",
        "BENZINE",
        "VERZINNEN",
        "GEDULD",
        "KASTANJE",
        "MILIEU",
        "SIMPEL",
    ]);
    let sign = ngt("SCHITTEREND").remove(0);
    for avatar in avatars() {
        let animation = performed(&avatar, &sign);
        assert!(
            animation
                .warnings
                .iter()
                .any(|w| w.message.contains("mm out from the head")),
            "SCHITTEREND on {}: the left hand's move out of the neck is not reported",
            avatar.name
        );
    }
}
