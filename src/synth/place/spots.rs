//! Where a plan puts a hand: the spot (target, approach normal, distance, label) of a body
//! or arm place, of a site on the other hand, of each side of a constellation, and the
//! notated hand part with its warning when it cannot be found.

use glam::{Quat, Vec3};

use super::hand_frames::HandFrames;
use super::location::{self, Anchor, Place, Reading};
use super::parts::{self, HandPart};
use super::placer::{Spot, side_word};
use super::state::{HandState, PlaceWarning};
use crate::avatar::Avatar;
use crate::phonology::HandConfig;
use crate::phonology::location::{
    BodyArmLocation, BodySite, Contact, HandConstellation, HandLocation,
};
use crate::synth::WarningKind;
use crate::synth::side::Side;

/// What resolving one posture carries along.
pub(super) struct Context<'a> {
    pub avatar: &'a Avatar,
    pub left_dominant: bool,
    pub warnings: Vec<PlaceWarning>,
    /// The dominant-role hand and its configuration, for placing a base for it.
    pub partner: Option<(Side, HandConfig)>,
}

/// Neutral space as a location.
pub(super) fn neutral() -> BodyArmLocation {
    BodyArmLocation {
        site: Some(BodySite::NeutralSpace),
        ..BodyArmLocation::default()
    }
}

pub(super) fn notated(
    cx: &mut Context<'_>,
    side: Side,
    frames: &HandFrames,
    part: &HandLocation,
    mirror_lr: bool,
) -> Option<HandPart> {
    match parts::notated_part(cx.avatar, side, frames, part, mirror_lr) {
        Ok(part) => Some(part),
        Err(message) => {
            cx.warnings.push(PlaceWarning::hand(
                WarningKind::Location,
                side,
                format!("{message}; the part nearest the site is used"),
            ));
            None
        }
    }
}

/// The spot of a body/arm place: the mean of its anchors, moved out along their normal.
pub(super) fn anchor_spot(
    cx: &mut Context<'_>,
    side: Side,
    place: &Place,
    other: Option<&HandState>,
) -> Spot {
    let mut position = Vec3::ZERO;
    let mut normal = Vec3::ZERO;
    for anchor in &place.anchors {
        let (p, n) = match anchor {
            Anchor::Fixed(p, n) => (*p, *n),
            Anchor::OtherLimb(site) => {
                match other.and_then(|o| o.frames.posed_site(site, &o.arm)) {
                    Some(posed) => posed,
                    None => {
                        cx.warnings.push(PlaceWarning::hand(
                        WarningKind::Unsupported,
                        side,
                        format!(
                            "`{}` is on the other arm, which is itself placed on this one; the other arm is taken as it hangs at rest",
                            site.name
                        ),
                    ));
                        (site.rest_position(&cx.avatar.skeleton), site.normal)
                    }
                }
            }
        };
        position += p;
        normal += n;
    }
    let n = place.anchors.len().max(1) as f32;
    let normal = normal.normalize_or(Vec3::Z);
    let mut position = position / n;
    // Between two body sites: their chord's midpoint lies inside a convex body (between the
    // shoulders 1–2 cm deep in the chest), so the hand part went into the skin; the site
    // meant is the skin's point on the mean normal through it.
    if place.anchors.len() > 1
        && place
            .anchors
            .iter()
            .all(|anchor| matches!(anchor, Anchor::Fixed(..)))
    {
        position = onto_skin(cx.avatar, position, normal);
    }
    Spot {
        target: position + normal * place.distance,
        approach: normal,
        distance: place.distance,
        label: place.label.clone(),
    }
}

/// Sphere-tracing steps of [`onto_skin`]: each step moves by the signed distance, exact when
/// the normal is the skin's; 8 steps bring an oblique start within a micrometre.
const SKIN_STEPS: usize = 8;
/// [`onto_skin`] stops when the point is this near the skin (m): 0.1 mm.
const SKIN_TOLERANCE: f32 = 1e-4;

/// The point of the body's skin (the procedural body at rest, the arms and legs left out: the
/// sites are on the trunk and head) reached from `point` inside it outward along `normal`;
/// `point` itself when it is not inside (two sites in the air, as `beside` sites are, have
/// their midpoint in the air too) or the body has no parts.
fn onto_skin(avatar: &Avatar, point: Vec3, normal: Vec3) -> Vec3 {
    // An arm's or hand's part hangs from a sided joint (the ears, also sided, from the skull).
    let limb = |part: &crate::avatar::BodyPart| {
        let joint = &avatar.skeleton.get(part.joint).name;
        joint.starts_with("l_") || joint.starts_with("r_")
    };
    // Inside, the signed distance never exceeds the way out along any line, so the steps
    // stay inside and approach the skin from within.
    let mut p = point;
    for _ in 0..SKIN_STEPS {
        let Some((d, _)) = avatar.geometry.rest_nearest(p, |part| !limb(part)) else {
            break;
        };
        if !d.is_finite() || d > -SKIN_TOLERANCE {
            break;
        }
        p -= normal * d;
    }
    p
}

/// The spot on the other hand's posed site for a `location_hand`.
pub(super) fn other_hand_spot(
    cx: &mut Context<'_>,
    side: Side,
    location: &HandLocation,
    other: Option<&HandState>,
) -> Spot {
    let (distance, contact_word) = location::contact_distance(cx.avatar, location.contact);
    let Some(other) = other else {
        cx.warnings.push(PlaceWarning::hand(
            WarningKind::Location,
            side,
            "the location is on the other hand, which takes no part; neutral space is used",
        ));
        return neutral_spot(cx, side);
    };
    // The other hand's sides are read as written for it (no symmetry mirroring).
    let bare = HandLocation {
        hand_part: None,
        ..location.clone()
    };
    match parts::notated_part(
        cx.avatar,
        other.side,
        &other.frames,
        &bare,
        cx.left_dominant,
    ) {
        Ok(part) => {
            let wrist = other.arm.wrist;
            let rotation = other.arm.hand_rotation;
            let site = wrist + rotation * part.point;
            let normal = (rotation * part.normal).normalize_or(Vec3::Z);
            Spot {
                target: site + normal * distance,
                approach: normal,
                distance,
                label: format!(
                    "{} of the {}, {contact_word}",
                    part.name,
                    side_word(other.side)
                ),
            }
        }
        Err(message) => {
            cx.warnings.push(PlaceWarning::hand(
                WarningKind::Location,
                side,
                format!("{message}; the other hand's palm is used"),
            ));
            let site = other.reached_point();
            Spot {
                target: site,
                approach: other.arm.hand_rotation * Vec3::Z,
                distance,
                label: format!("the {}, {contact_word}", side_word(other.side)),
            }
        }
    }
}

pub(super) fn neutral_spot(cx: &mut Context<'_>, side: Side) -> Spot {
    let reading = Reading {
        side,
        mirror_lr: false,
        both_hands: false,
    };
    let place =
        location::body_place(cx.avatar, &neutral(), reading).expect("neutral space resolves");
    anchor_spot(cx, side, &place, None)
}

/// The meeting point of a constellation (its body location, or neutral space on the midline).
pub(super) fn meeting_point(cx: &mut Context<'_>, side: Side, pair: &HandConstellation) -> Spot {
    let reading = Reading {
        side,
        mirror_lr: cx.left_dominant,
        both_hands: false,
    };
    let location = pair.at.clone().unwrap_or_else(|| BodyArmLocation {
        site: Some(BodySite::Chest),
        ..BodyArmLocation::default()
    });
    let place = match location::body_place(cx.avatar, &location, reading) {
        Ok(place) => place,
        Err(message) => {
            cx.warnings.push(PlaceWarning::hand(
                WarningKind::Location,
                side,
                format!("{message}; the hands meet in front of the chest"),
            ));
            location::body_place(cx.avatar, &neutral(), reading).expect("neutral space resolves")
        }
    };
    anchor_spot(cx, side, &place, None)
}

/// The non-dominant hand of a constellation: its part half the gap from the meeting point.
pub(super) fn pair_first(
    cx: &mut Context<'_>,
    side: Side,
    frames: &HandFrames,
    rotation: Quat,
    pair: &HandConstellation,
    mirror_lr: bool,
) -> (HandPart, Spot, bool) {
    let toward_other = side.opposite().lateral();
    let part = pair
        .pair
        .as_ref()
        .and_then(|p| notated(cx, side, frames, &p.1, mirror_lr))
        .unwrap_or_else(|| {
            parts::default_part(cx.avatar, side, frames, rotation, toward_other)
                .expect("every hand has a palm site")
        });
    let meeting = meeting_point(cx, side, pair);
    let (gap, contact_word) = location::contact_distance(cx.avatar, pair.contact);
    let facing = (rotation * part.normal).normalize_or(toward_other);
    let spot = Spot {
        target: meeting.target - facing * (gap * 0.5),
        approach: facing,
        distance: gap,
        label: format!("{}, hands {contact_word}", meeting.label),
    };
    let contact = matches!(pair.contact, Some(Contact::Touch | Contact::Close));
    (part, spot, contact)
}

/// The dominant hand of a constellation: at the other hand's posed part, the gap out along
/// that part's normal.
pub(super) fn pair_second_spot(
    cx: &mut Context<'_>,
    side: Side,
    pair: &HandConstellation,
    other: Option<&HandState>,
) -> Spot {
    let (gap, contact_word) = location::contact_distance(cx.avatar, pair.contact);
    let Some(other) = other else {
        return neutral_spot(cx, side);
    };
    let site = other.reached_point();
    let facing = other.approach;
    Spot {
        target: site + facing * gap,
        approach: facing,
        distance: gap,
        label: format!("at the {}, {contact_word}", side_word(other.side)),
    }
}
