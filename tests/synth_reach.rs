//! A place near the shoulder that the arm cannot reach with the hand turned as notated is
//! moved forward until the hand reaches it, and the move is reported (docs/synthesis.md §7):
//! the arm is no longer raised over the head toward a point it cannot reach.

mod perform_support;

use perform_support::{avatars, joints_at, ngt, performed};
use signloom::avatar::Side;
use signloom::metrics::report;
use signloom::metrics::report::tolerances::LOCATION_TOLERANCE;
use signloom::synth::WarningKind;

/// NGT BELEEFD (both hands close to the shoulder tops, fingers up), ALARM and ALWEER (an
/// index up over the right shoulder top): the wrist pulse, the part that meets the site, puts
/// the wrist nearer the shoulder than the bent arm reaches. On the main before this change
/// the hands stopped 85–107 mm (BELEEFD) and 39 mm (ALARM, ALWEER) short, BELEEFD's elbows
/// raised above the shoulders.
#[test]
fn a_place_over_the_shoulder_is_reached_in_front_of_it() {
    for gloss in ["BELEEFD", "ALARM", "ALWEER"] {
        let sign = ngt(gloss).remove(0);
        for avatar in avatars() {
            let animation = performed(&avatar, &sign);
            let metrics = report(&animation, &avatar).expect("metrics");
            assert!(!metrics.targets.is_empty(), "{gloss}: no target");
            for target in &metrics.targets {
                assert!(
                    target.location_error <= LOCATION_TOLERANCE,
                    "{gloss} on {}: {} missed by {:.1} mm",
                    avatar.name,
                    target.label,
                    target.location_error * 1e3
                );
            }
            let moved = animation.warnings.iter().filter(|w| {
                matches!(
                    w.kind,
                    WarningKind::ContactMissed | WarningKind::Unreachable
                ) && w.message.contains("mm forward")
            });
            assert!(moved.count() >= 1, "{gloss}: the move is not reported");
        }
    }
}

/// BELEEFD's hands are held up in front of the shoulders on forearms that rise from elbows
/// below the shoulders, as a signer holds them.
#[test]
fn hands_over_the_shoulders_are_held_on_lowered_elbows() {
    let sign = ngt("BELEEFD").remove(0);
    for avatar in avatars() {
        let animation = performed(&avatar, &sign);
        for mark in &animation.targets {
            let at = joints_at(&avatar, &animation, mark.time);
            let (shoulder, elbow) = match mark.side {
                Side::Right => ("r_shoulder", "r_elbow"),
                Side::Left => ("l_shoulder", "l_elbow"),
            };
            let height = |name: &str| at(name).y;
            assert!(
                height(elbow) < height(shoulder),
                "BELEEFD on {}: {:?} elbow {:.0} mm above the shoulder",
                avatar.name,
                mark.side,
                (height(elbow) - height(shoulder)) * 1e3
            );
        }
    }
}
