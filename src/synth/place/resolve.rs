//! Resolving one posture: which hands take part, how each reads the location, in which order
//! they are placed (a hand whose location is on the other hand or arm waits until that hand
//! is posed), and the co-reference names.

use glam::{Quat, Vec3};

use super::config;
use super::location::{self, Anchor, Place, Reading};
use super::parts::{self, HandPart};
use super::placer::{Aim, NamedPlace, Placer, Spot, other_config, side_word};
use super::state::{HandState, PlaceWarning, ResolvedPosture};
use crate::avatar::{Avatar, Distance, Lateral};
use crate::phonology::defaults::location_or_default;
use crate::phonology::location::{
    BodyArmLocation, BodySite, Contact, HandConstellation, HandLocation, HandSite, Location,
};
use crate::phonology::{Direction, HandConfig, Posture, SignFlags};
use crate::synth::WarningKind;
use crate::synth::handshape::HandPose;
use crate::synth::side::Side;

/// How one hand is placed at this posture.
#[derive(Clone, Debug)]
enum Plan {
    /// On a body or arm site, or in neutral space.
    Body(BodyArmLocation, Reading),
    /// On a site of the other hand or arm (`location_hand`).
    OnOther(HandLocation),
    /// At a resolved spot (a co-reference name), with the notated part if any.
    AtSpot(Spot, Option<HandLocation>),
    /// Where it was at the previous posture, the same hand part, possibly a new shape.
    Same(HandState),
    /// Exactly as at the previous posture (`holdover`).
    Held(HandState),
    /// A passive base for the other hand: the site the other hand goes to is held in front
    /// of the chest.
    Base(Option<HandLocation>),
    /// The non-dominant side of a constellation: its part at the meeting point.
    PairFirst(HandConstellation),
    /// The dominant side of a constellation: its part at the other hand's part.
    PairSecond(HandConstellation),
}

impl Plan {
    /// Whether this plan needs the other hand posed first.
    fn needs_other(&self) -> bool {
        match self {
            Plan::OnOther(_) | Plan::PairSecond(_) => true,
            Plan::Body(location, _) => on_arm(location.site) || on_arm(location.second_site),
            _ => false,
        }
    }

    /// The location's co-reference tag.
    fn define_name(&self) -> Option<&str> {
        match self {
            Plan::Body(location, _) => location.define_name.as_deref(),
            Plan::OnOther(location) => location.define_name.as_deref(),
            _ => None,
        }
    }
}

fn on_arm(site: Option<BodySite>) -> bool {
    matches!(
        site,
        Some(BodySite::UpperArm | BodySite::Elbow | BodySite::ElbowInside | BodySite::LowerArm)
    )
}

/// Passive base orientation: fingers out, palm up (down when the other hand goes to its back),
/// so the site the other hand touches faces it (my choice; the notation usually gives the
/// non-dominant hand's orientation, and then it wins).
fn base_config(target: Option<&HandLocation>) -> HandConfig {
    let dorsal = target.is_some_and(|t| {
        matches!(
            t.site,
            Some(HandSite::HandBack | HandSite::WristBack | HandSite::Nail | HandSite::Elbow)
        ) || t.side == Some(crate::phonology::location::Side::Dorsal)
    });
    HandConfig {
        ext_finger_dir: Direction::parse("o").ok(),
        palm_dir: Direction::parse(if dorsal { "d" } else { "u" }).ok(),
        ..HandConfig::default()
    }
}

struct Context<'a> {
    avatar: &'a Avatar,
    left_dominant: bool,
    warnings: Vec<PlaceWarning>,
}

pub(super) fn resolve(
    placer: &mut Placer,
    avatar: &Avatar,
    previous: Option<&ResolvedPosture>,
    posture: &Posture,
    flags: &SignFlags,
) -> ResolvedPosture {
    let mut cx = Context {
        avatar,
        left_dominant: placer.left_dominant(),
        warnings: Vec::new(),
    };
    let a_side = if flags.nondominant {
        placer.dominant_side().opposite()
    } else {
        placer.dominant_side()
    };
    let b_side = a_side.opposite();
    let a_config = config::dominant_config(posture, cx.left_dominant);
    let previous_a = previous.map(|p| p.dominant.clone());
    let previous_b = previous.and_then(|p| p.nondominant.clone());

    let (a_plan, mut b_plan) = plans(
        placer,
        &mut cx,
        posture,
        flags,
        a_side,
        previous_a,
        previous_b.clone(),
    );
    if flags.holdover {
        b_plan = match previous_b {
            Some(state) => Some(Plan::Held(state)),
            None => {
                cx.warnings.push(PlaceWarning::hand(
                    WarningKind::Location,
                    b_side,
                    "the other hand is to keep the previous sign's posture, but there is none; it rests",
                ));
                None
            }
        };
    }
    let b_config = match &b_plan {
        Some(Plan::Base(target)) => {
            let mut c = base_config(target.as_ref());
            c.overlay(&other_config(posture, flags, cx.left_dominant));
            c
        }
        _ => other_config(posture, flags, cx.left_dominant),
    };
    let (dominant, nondominant) = match &b_plan {
        // The other hand's location is on this one: this one first.
        Some(plan) if plan.needs_other() => {
            let a = place(placer, &mut cx, a_side, a_config, None, &a_plan, None);
            let b = place(
                placer,
                &mut cx,
                b_side,
                b_config,
                Some(&a.hand),
                plan,
                Some(&a),
            );
            (a, Some(b))
        }
        _ => {
            let b = b_plan
                .as_ref()
                .map(|plan| place(placer, &mut cx, b_side, b_config, None, plan, None));
            let copy = b.as_ref().map(|state| &state.hand);
            let a = place(placer, &mut cx, a_side, a_config, copy, &a_plan, b.as_ref());
            (a, b)
        }
    };
    if let Some(name) = a_plan.define_name() {
        let named = NamedPlace {
            dominant: spot_of(&dominant),
            nondominant: nondominant.as_ref().map(spot_of),
        };
        placer.names.retain(|(n, _)| n != name);
        placer.names.push((name.to_string(), named));
    }
    ResolvedPosture {
        dominant,
        nondominant,
        warnings: cx.warnings,
    }
}

fn spot_of(state: &HandState) -> Spot {
    Spot {
        target: state.target,
        approach: state.approach,
        distance: state.wanted_distance,
        label: state.label.clone(),
    }
}

/// The plans of both hands for this posture.
fn plans(
    placer: &Placer,
    cx: &mut Context<'_>,
    posture: &Posture,
    flags: &SignFlags,
    a_side: Side,
    previous_a: Option<HandState>,
    previous_b: Option<HandState>,
) -> (Plan, Option<Plan>) {
    let b_side = a_side.opposite();
    let two_handed = flags.both_hands || config::has_split(posture);
    let location = match (&posture.location, previous_a) {
        (Some(location), _) => location.clone(),
        (None, Some(previous)) => {
            // A target that says nothing about the location keeps both hands where they are.
            let b = previous_b
                .map(Plan::Same)
                .or_else(|| two_handed.then_some(Plan::Base(None)));
            return (Plan::Same(previous), b);
        }
        (None, None) => location_or_default(posture),
    };
    let a_reading = Reading {
        side: a_side,
        mirror_lr: cx.left_dominant,
        both_hands: two_handed,
    };
    let b_reading = Reading {
        side: b_side,
        mirror_lr: !cx.left_dominant,
        both_hands: two_handed,
    };
    match location {
        Location::BodyArm(body) => {
            let b = if two_handed {
                Some(Plan::Body(body.clone(), b_reading))
            } else if on_arm(body.site) || on_arm(body.second_site) {
                Some(Plan::Base(None))
            } else {
                None
            };
            (Plan::Body(body, a_reading), b)
        }
        Location::Hand(hand) => (Plan::OnOther(hand.clone()), Some(Plan::Base(Some(hand)))),
        Location::Constellation(pair) => {
            (Plan::PairSecond(pair.clone()), Some(Plan::PairFirst(pair)))
        }
        Location::Split(pair) => {
            let (a_location, b_location) = *pair;
            let split_b_reading = Reading {
                mirror_lr: cx.left_dominant,
                ..b_reading
            };
            let a = single_plan(placer, cx, a_location, a_reading, a_side, true);
            let b = match b_location {
                Some(location) => single_plan(placer, cx, location, split_b_reading, b_side, false),
                None => previous_b.map(Plan::Same).unwrap_or(Plan::Base(None)),
            };
            (a, Some(b))
        }
        Location::UseName(name) => match placer.names.iter().find(|(n, _)| *n == name) {
            Some((_, named)) => {
                let b = named
                    .nondominant
                    .clone()
                    .map(|spot| Plan::AtSpot(spot, None))
                    .or_else(|| two_handed.then_some(Plan::Base(None)));
                (Plan::AtSpot(named.dominant.clone(), None), b)
            }
            None => {
                cx.warnings.push(PlaceWarning {
                    kind: WarningKind::Location,
                    side: None,
                    message: format!(
                        "location {name} is used but was never tagged; neutral space is used"
                    ),
                });
                let default = neutral();
                let b = two_handed.then(|| Plan::Body(default.clone(), b_reading));
                (Plan::Body(default, a_reading), b)
            }
        },
    }
}

/// Neutral space as a location.
fn neutral() -> BodyArmLocation {
    BodyArmLocation {
        site: Some(BodySite::NeutralSpace),
        ..BodyArmLocation::default()
    }
}

/// One hand's plan from one location of a split.
fn single_plan(
    placer: &Placer,
    cx: &mut Context<'_>,
    location: Location,
    reading: Reading,
    side: Side,
    dominant_role: bool,
) -> Plan {
    match location {
        Location::BodyArm(body) => Plan::Body(body, reading),
        Location::Hand(hand) => Plan::OnOther(hand),
        Location::UseName(name) => match placer.names.iter().find(|(n, _)| *n == name) {
            Some((_, named)) if dominant_role => Plan::AtSpot(named.dominant.clone(), None),
            Some((_, named)) if named.nondominant.is_some() => {
                Plan::AtSpot(named.nondominant.clone().expect("checked"), None)
            }
            _ => {
                cx.warnings.push(PlaceWarning::hand(
                    WarningKind::Location,
                    side,
                    format!("location {name} is used but was never tagged for this hand; neutral space is used"),
                ));
                Plan::Body(neutral(), reading)
            }
        },
        Location::Constellation(pair) => {
            cx.warnings.push(PlaceWarning::hand(
                WarningKind::Unsupported,
                side,
                "a hand constellation inside a split location has no meaning for one hand; its body location is used",
            ));
            Plan::Body(pair.at.unwrap_or_else(neutral), reading)
        }
        Location::Split(inner) => {
            cx.warnings.push(PlaceWarning::hand(
                WarningKind::Unsupported,
                side,
                "a split location inside a split location: its first location is used",
            ));
            single_plan(placer, cx, inner.0, reading, side, dominant_role)
        }
    }
}

/// Place one hand by its plan. `copy` is the other hand's shape (for the `nondominant`
/// handshape), `other` the other hand when it is already placed.
fn place(
    placer: &mut Placer,
    cx: &mut Context<'_>,
    side: Side,
    config: HandConfig,
    copy: Option<&HandPose>,
    plan: &Plan,
    other: Option<&HandState>,
) -> HandState {
    if let Plan::Held(state) = plan {
        return state.clone();
    }
    let shaped = placer.shape_hand(side, &config, copy, &mut cx.warnings);
    let (_, frames, rotation) = &shaped;
    let avatar = cx.avatar;
    let mirror_lr = cx.left_dominant;
    let default_part = |toward: Vec3| {
        parts::default_part(avatar, side, frames, *rotation, toward)
            .expect("every hand has a palm site")
    };
    let (part, spot, contact) = match plan {
        Plan::Held(_) => unreachable!("returned above"),
        Plan::Body(location, reading) => {
            let place = match location::body_place(avatar, location, *reading) {
                Ok(place) => place,
                Err(message) => {
                    cx.warnings.push(PlaceWarning::hand(
                        WarningKind::Location,
                        side,
                        format!("{message}; neutral space is used"),
                    ));
                    location::body_place(avatar, &neutral(), *reading)
                        .expect("neutral space always resolves")
                }
            };
            let spot = anchor_spot(cx, side, &place, other);
            let part = match &location.hand_part {
                Some(hand_part) => notated(cx, side, frames, hand_part, mirror_lr),
                None => None,
            };
            let part = part.unwrap_or_else(|| {
                if place.grid {
                    parts::palm_centre(avatar, side, frames).expect("every hand has a palm site")
                } else {
                    default_part(-spot.approach)
                }
            });
            (part, spot, place.contact.is_some())
        }
        Plan::OnOther(location) => {
            let spot = other_hand_spot(cx, side, location, other);
            let part = location
                .hand_part
                .as_ref()
                .and_then(|hand_part| notated(cx, side, frames, hand_part, mirror_lr))
                .unwrap_or_else(|| default_part(-spot.approach));
            let contact = matches!(location.contact, Some(Contact::Touch | Contact::Close));
            (part, spot, contact)
        }
        Plan::AtSpot(spot, hand_part) => {
            let part = hand_part
                .as_ref()
                .and_then(|hand_part| notated(cx, side, frames, hand_part, mirror_lr))
                .unwrap_or_else(|| default_part(-spot.approach));
            (part, spot.clone(), false)
        }
        Plan::Same(previous) => {
            let point = frames
                .point(previous.hand_joint, previous.hand_offset)
                .unwrap_or(previous.hand_point);
            let part = HandPart {
                joint: previous.hand_joint,
                offset: previous.hand_offset,
                point,
                normal: Vec3::ZERO,
                name: previous.label.rsplit("; ").next().unwrap_or("").to_string(),
            };
            let spot = Spot {
                target: previous.target,
                approach: previous.approach,
                distance: previous.wanted_distance,
                label: previous.label.split("; ").next().unwrap_or("").to_string(),
            };
            (part, spot, false)
        }
        Plan::Base(target) => {
            let part = target
                .as_ref()
                .and_then(|t| {
                    let bare = HandLocation {
                        hand_part: None,
                        ..t.clone()
                    };
                    notated(cx, side, frames, &bare, mirror_lr)
                })
                .unwrap_or_else(|| {
                    parts::palm_centre(avatar, side, frames).expect("every hand has a palm site")
                });
            let point = avatar
                .neutral_space
                .point(location::NEUTRAL_HEIGHT, Lateral::Centre, Distance::Neutral)
                .map_or(Vec3::ZERO, |p| p.position);
            let spot = Spot {
                target: point,
                approach: *rotation * part.normal,
                distance: 0.0,
                label: "base for the other hand, in front of the chest".to_string(),
            };
            (part, spot, false)
        }
        Plan::PairFirst(pair) => pair_first(cx, side, frames, *rotation, pair, mirror_lr),
        Plan::PairSecond(pair) => {
            let spot = pair_second_spot(cx, side, pair, other);
            let part = pair
                .pair
                .as_ref()
                .and_then(|p| notated(cx, side, frames, &p.0, mirror_lr))
                .unwrap_or_else(|| default_part(-spot.approach));
            let contact = matches!(pair.contact, Some(Contact::Touch | Contact::Close));
            (part, spot, contact)
        }
    };
    if let Some(c) = contact_kind(plan)
        && matches!(c, Contact::Interlock | Contact::Cross)
    {
        cx.warnings.push(PlaceWarning::hand(
            WarningKind::Unsupported,
            side,
            format!(
                "`{}`: the hands are placed touching; the fingers are not interleaved or crossed",
                c.as_str()
            ),
        ));
    }
    placer.finish_hand(
        side,
        config,
        shaped,
        Aim {
            part,
            spot,
            contact,
        },
        &mut cx.warnings,
    )
}

fn contact_kind(plan: &Plan) -> Option<Contact> {
    match plan {
        Plan::OnOther(location) => location.contact,
        Plan::PairSecond(pair) => pair.contact,
        _ => None,
    }
}

fn notated(
    cx: &mut Context<'_>,
    side: Side,
    frames: &super::hand_frames::HandFrames,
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
fn anchor_spot(cx: &mut Context<'_>, side: Side, place: &Place, other: Option<&HandState>) -> Spot {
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
    Spot {
        target: position / n + normal * place.distance,
        approach: normal,
        distance: place.distance,
        label: place.label.clone(),
    }
}

/// The spot on the other hand's posed site for a `location_hand`.
fn other_hand_spot(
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

fn neutral_spot(cx: &mut Context<'_>, side: Side) -> Spot {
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
fn meeting_point(cx: &mut Context<'_>, side: Side, pair: &HandConstellation) -> Spot {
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
fn pair_first(
    cx: &mut Context<'_>,
    side: Side,
    frames: &super::hand_frames::HandFrames,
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
fn pair_second_spot(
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
