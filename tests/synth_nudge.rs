//! A place out in space is moved a little, within what its location means, to where the
//! wrist can turn the hand as notated (docs/synthesis.md §7, "Places nudged for the hand's
//! turn"): a signer holds the hand a few centimetres off the grid point rather than 90° off
//! the notated turn.

mod perform_support;

use perform_support::{avatars, ngt, performed};
use signloom::metrics::report;
use signloom::metrics::report::tolerances::{LOCATION_TOLERANCE, ORIENTATION_TOLERANCE};

/// NGT ALARM, ALWEER and EERSTE (an index up beside the shoulder), VOORAL (the same with the
/// palm turned) and VERLEDEN (a flat hand over the shoulder, fingers back): on the main before
/// this change the default avatar's hand was turned 92° (ALARM, ALWEER, EERSTE, VOORAL) and
/// 109° (VERLEDEN) from the notated rotation at the first target (ALARM's palm 78° off);
/// 2–3 cm forward and out it is turned as notated.
#[test]
fn a_hand_beside_the_shoulder_is_turned_as_notated() {
    for gloss in ["ALARM", "ALWEER", "EERSTE", "VOORAL", "VERLEDEN"] {
        let sign = ngt(gloss).remove(0);
        for avatar in avatars() {
            let animation = performed(&avatar, &sign);
            let metrics = report(&animation, &avatar).expect("metrics");
            let first = metrics.targets.first().expect("a target");
            assert!(
                first.location_error <= LOCATION_TOLERANCE,
                "{gloss} on {}: {} missed by {:.1} mm",
                avatar.name,
                first.label,
                first.location_error * 1e3
            );
            for (what, error) in [("palm", first.palm_error), ("fingers", first.finger_error)] {
                let error = error.expect("an orientation is notated");
                assert!(
                    error <= ORIENTATION_TOLERANCE,
                    "{gloss} on {}: {what} {:.0}° off at {}",
                    avatar.name,
                    error.to_degrees(),
                    first.label
                );
            }
        }
    }
}

/// A pair of hands meeting in front of the body is moved as one (docs/synthesis.md §7,
/// "Pairs nudged"): NGT PAPRIKA (the right wrist on the left one, tapped) and
/// KLETSEN-AM{SPREKEN} (the right pinky side close at the left hand) had a hand 22–28° off
/// at every target before (PAPRIKA's left 22–24°, KLETSEN's right 26–28°); a few
/// centimetres off, both hands are turned within the tolerance at every target, on both
/// avatars, and the hands still meet as notated.
#[test]
fn a_pair_of_hands_is_moved_as_one_to_where_both_turn_as_notated() {
    for gloss in ["PAPRIKA", "KLETSEN-AM{SPREKEN}"] {
        let sign = ngt(gloss).remove(0);
        for avatar in avatars() {
            let animation = performed(&avatar, &sign);
            let metrics = report(&animation, &avatar).expect("metrics");
            assert!(metrics.targets.len() >= 2, "{gloss}: both hands' targets");
            for target in &metrics.targets {
                let context = format!("{gloss} on {}: {}", avatar.name, target.label);
                let contact = target.contact.as_ref().expect("a contact is notated");
                assert!(
                    contact.miss <= 1e-3,
                    "{context}: the contact is missed by {:.1} mm",
                    contact.miss * 1e3
                );
                for (what, error) in [
                    ("palm", target.palm_error),
                    ("fingers", target.finger_error),
                ] {
                    let error = error.expect("an orientation is notated");
                    assert!(
                        error <= ORIENTATION_TOLERANCE,
                        "{context}: {what} {:.0}° off",
                        error.to_degrees()
                    );
                }
            }
        }
    }
}
