//! Resolving one posture: which hands take part, how each reads the location, in which order
//! they are placed (a hand whose location is on the other hand or arm waits until that hand
//! is posed), and the co-reference names.

use glam::Vec3;

use super::config;
use super::location::{self, Reading};
use super::nudge::NUDGE_GAIN;
use super::parts::{self, HandPart};
use super::placer::{
    Aim, NamedPlace, Placer, PostureKind, Spot, move_kind, move_report, other_config, report_moved,
    side_word,
};
use super::spots::{
    Context, anchor_spot, neutral, notated, other_hand_spot, pair_first, pair_second_spot,
};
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

pub(super) fn resolve(
    placer: &mut Placer,
    avatar: &Avatar,
    previous: Option<&ResolvedPosture>,
    posture: &Posture,
    flags: &SignFlags,
    kind: PostureKind,
) -> ResolvedPosture {
    let mut cx = Context {
        avatar,
        left_dominant: placer.left_dominant(),
        warnings: Vec::new(),
        partner: None,
    };
    let a_side = if flags.nondominant {
        placer.dominant_side().opposite()
    } else {
        placer.dominant_side()
    };
    let b_side = a_side.opposite();
    let a_config = carried(
        previous.map(|p| &p.dominant),
        config::dominant_config(posture, cx.left_dominant),
        posture,
        kind,
    );
    cx.partner = Some((a_side, a_config.clone()));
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
    let b_own = carried(
        previous_b.as_ref(),
        other_config(posture, flags, cx.left_dominant),
        posture,
        kind,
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
            c.overlay(&b_own);
            c
        }
        _ => b_own,
    };
    let (dominant, nondominant) = match &b_plan {
        // The other hand's location is on this one: this one first.
        Some(plan) if plan.needs_other() => {
            let a = place(placer, &mut cx, a_side, a_config, None, &a_plan, None);
            let (a, b) = place_second(placer, &mut cx, (a, &a_plan), (b_side, b_config, plan));
            (a, Some(b))
        }
        _ => match b_plan.as_ref() {
            Some(plan) => {
                let b = place(placer, &mut cx, b_side, b_config, None, plan, None);
                let (b, a) = place_second(placer, &mut cx, (b, plan), (a_side, a_config, &a_plan));
                (a, Some(b))
            }
            None => (
                place(placer, &mut cx, a_side, a_config, None, &a_plan, None),
                None,
            ),
        },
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

/// Place the hand that comes second, after `first` (with its plan). When it goes onto the
/// first hand and its wrist would be inside the torso, the first hand is moved out by as much
/// (if its spot may move, [`movability`]) and the second placed again on it, so the hands
/// still meet (NGT AARDAPPEL: the right hand on the left in front of the chest had its wrist
/// 40 mm in the torso); otherwise the pair may be nudged for the hands' turn
/// ([`nudge_pair`]). The first hand's pose is what a `nondominant` handshape copies; a first
/// hand moved has its misses reported where it ends.
fn place_second(
    placer: &mut Placer,
    cx: &mut Context<'_>,
    first: (HandState, &Plan),
    second: (Side, HandConfig, &Plan),
) -> (HandState, HandState) {
    let (original, first_plan) = first;
    let (side, config, plan) = second;
    let mark = cx.warnings.len();
    let place_on = |placer: &mut Placer, cx: &mut Context<'_>, first: &HandState| {
        place(
            placer,
            cx,
            side,
            config.clone(),
            Some(&first.hand),
            plan,
            Some(first),
        )
    };
    let mut first = original.clone();
    let mut placed = place_on(placer, cx, &first);
    let (movable, body_contact) = movability(first_plan);
    if !(movable && follows_other(plan)) {
        return (first, placed);
    }
    for _ in 0..PAIR_CLEAR_ROUNDS {
        let push = placer.wrist_push(side, placed.arm.wrist, placed.target);
        if push == Vec3::ZERO {
            break;
        }
        first = placer.moved(&first, push);
        cx.warnings.truncate(mark);
        placed = place_on(placer, cx, &first);
    }
    let moved = first.target.distance(original.target);
    if moved > move_report(body_contact) {
        cx.warnings.push(PlaceWarning::hand(
            move_kind(body_contact),
            first.side,
            format!(
                "the hands are moved {:.0} mm further out: the {}'s wrist would be inside the torso",
                moved * 1e3,
                side_word(side)
            ),
        ));
    } else if let Some(nudged) = nudge_pair(placer, cx, (&first, &placed), mark, &place_on) {
        (first, placed) = nudged;
    }
    report_moved(&original, &first, &mut cx.warnings);
    (first, placed)
}

/// The pair of `hands` (the first hand, the second placed on it by `place_on`) moved as one
/// for the hands' turn, as a single hand's place in space is: each of the moves
/// `Placer::pair_nudges` proposes placed again in full, and the one that turns the two
/// furthest kept, if each hand keeps as clear of the body as before (`Placer::keeps_clear`)
/// and the two turn at least the single hand's gain closer.
/// The second hand is placed on the moved first, so the hands still meet; the choice is
/// kept, so the pair asked again places only the move chosen. `None` when no move does; the
/// pair's placement warnings are then as they were (those after `mark`).
fn nudge_pair(
    placer: &mut Placer,
    cx: &mut Context<'_>,
    hands: (&HandState, &HandState),
    mark: usize,
    place_on: &impl Fn(&mut Placer, &mut Context<'_>, &HandState) -> HandState,
) -> Option<(HandState, HandState)> {
    let (first, second) = hands;
    let moves = placer.pair_nudges(first, second);
    // No move gains by the quick measure: the pair stays.
    moves[0]?;
    let kept = cx.warnings.split_off(mark);
    let error = |a: &HandState, b: &HandState| a.arm.orientation_error + b.arm.orientation_error;
    let mut best: Option<(f32, Vec3, HandState, HandState, Vec<PlaceWarning>)> = None;
    for offset in moves.into_iter().flatten() {
        let moved = placer.moved(first, offset);
        let on_it = place_on(placer, cx, &moved);
        let warnings = cx.warnings.split_off(mark);
        let turned = error(&moved, &on_it);
        let acceptable = placer.keeps_clear(first, &moved.arm, moved.target)
            && placer.keeps_clear(second, &on_it.arm, on_it.target)
            && error(first, second) - turned >= NUDGE_GAIN;
        if acceptable && best.as_ref().is_none_or(|b| turned < b.0) {
            best = Some((turned, offset, moved, on_it, warnings));
        }
    }
    placer.settle_pair_nudge(first, second, best.as_ref().map(|b| b.1));
    match best {
        Some((_, _, moved, on_it, warnings)) => {
            cx.warnings.extend(warnings);
            Some((moved, on_it))
        }
        None => {
            cx.warnings.extend(kept);
            None
        }
    }
}

/// Rounds of moving a pair out of the torso ([`place_second`]): the second hand follows the
/// first exactly when both reach their rotations; a second round absorbs a change of held
/// rotation.
const PAIR_CLEAR_ROUNDS: usize = 2;

/// The configuration a posture gives a hand that was already placed. A target posture
/// (`tgt_motion`, a movement ending somewhere) notates only what changes, and keeps the
/// hand's shape and each orientation it does not notate (finger direction, palm), as
/// performed at the previous posture: read alone, it turned the hand to the default
/// orientation at every target (NGT DOKTER: 88° off at the chin; VERDRIETIG's handshape
/// change: 111°; OPEN-CL{OGEN}'s new handshape at the forehead, fingers out with the index
/// nail at the skin, put the hand inside the head and the elbow over it). A sign's start
/// with both a handshape and a location is taken as written; without one of them (the second
/// sign of a sequence notating only a new location) it keeps the rest from the sign before.
/// A new handshape comes with its own modifiers only.
fn carried(
    previous: Option<&HandState>,
    own: HandConfig,
    posture: &Posture,
    kind: PostureKind,
) -> HandConfig {
    let Some(previous) = previous.map(|p| &p.config) else {
        return own;
    };
    if kind == PostureKind::Start && own.handshape.is_some() && posture.location.is_some() {
        return own;
    }
    let mut config = previous.clone();
    config.overlay(&own);
    if own.handshape.is_some() {
        config.take_shape_of(&own);
    }
    // A newly notated direction replaces the old one with its qualifiers (overlay would
    // keep the old second direction and or the flags).
    if own.ext_finger_dir.is_some() {
        config.second_ext_finger_dir = own.second_ext_finger_dir;
        config.abs_ext_finger_dir = own.abs_ext_finger_dir;
        config.rel_ext_finger_dir = own.rel_ext_finger_dir;
        config.approx_ext_finger_dir = own.approx_ext_finger_dir;
    }
    if own.palm_dir.is_some() {
        config.second_palm_dir = own.second_palm_dir;
        config.abs_palm_dir = own.abs_palm_dir;
        config.rel_palm_dir = own.rel_palm_dir;
        config.approx_palm_dir = own.approx_palm_dir;
    }
    config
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
        (Some(Location::Constellation(pair)), Some(previous))
            if !two_handed && pair.pair.is_none() && pair.at.is_none() =>
        {
            return (
                Plan::Same(retouched(cx.avatar, previous, pair.contact)),
                None,
            );
        }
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
            // Each hand has its own location: neither shares a midline site with the other.
            let split_b_reading = Reading {
                mirror_lr: cx.left_dominant,
                both_hands: false,
                ..b_reading
            };
            let split_a_reading = Reading {
                both_hands: false,
                ..a_reading
            };
            let a = single_plan(placer, cx, a_location, split_a_reading, a_side, true);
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

/// A one-handed sign's movement ending in a bare contact (`hammoveo … hamtouch`, gestural
/// `<tgt_motion>…<handconstellation contact="touch"/>`): there is no other hand to meet, so
/// the moving hand meets its own place again, at the contact's distance from its site (NGT
/// DOKTER taps the chin it started close to). Read as a constellation, it brought the idle
/// hand up to the chest and the moving hand down to it.
fn retouched(avatar: &Avatar, previous: HandState, contact: Option<Contact>) -> HandState {
    let (distance, word) = location::contact_distance(avatar, contact);
    let site = previous.target - previous.approach * previous.wanted_distance;
    let (place, part) = previous
        .label
        .rsplit_once("; ")
        .unwrap_or((previous.label.as_str(), ""));
    let label = format!("{place}, then {word}; {part}");
    HandState {
        target: site + previous.approach * distance,
        wanted_distance: distance,
        label,
        ..previous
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
            // The other hand's wrist, not the site, goes to the neutral-space point: a hand
            // touching the base with its fingers pointing forward then has room in front of
            // the body (the site alone there would put that wrist against the chest).
            let normal = (*rotation * part.normal).normalize_or(Vec3::Z);
            let offset = match (target, cx.partner.clone()) {
                (Some(t), Some((partner_side, partner_config))) => {
                    let (_, partner_frames, partner_rotation) =
                        placer.shape_hand(partner_side, &partner_config, None, &mut Vec::new());
                    let partner_part = t
                        .hand_part
                        .as_ref()
                        .and_then(|h| {
                            parts::notated_part(avatar, partner_side, &partner_frames, h, mirror_lr)
                                .ok()
                        })
                        .or_else(|| {
                            parts::default_part(
                                avatar,
                                partner_side,
                                &partner_frames,
                                partner_rotation,
                                -normal,
                            )
                        });
                    let (gap, _) = location::contact_distance(avatar, t.contact);
                    partner_part.map_or(Vec3::ZERO, |p| partner_rotation * p.point - normal * gap)
                }
                _ => Vec3::ZERO,
            };
            let spot = Spot {
                target: point + offset,
                approach: *rotation * part.normal,
                distance: location::trunk_gap(avatar, location::NEUTRAL_HEIGHT, point + offset),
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
    let (movable, body_contact) = movability(plan);
    let with_other_hand = follows_other(plan) || matches!(plan, Plan::PairFirst(_));
    placer.finish_hand(
        side,
        config,
        shaped,
        Aim {
            part,
            spot,
            contact,
            movable,
            body_contact,
            with_other_hand,
        },
        &mut cx.warnings,
    )
}

/// Whether a hand's spot may move out when its wrist would be inside the torso, and whether
/// the notation asks for the hand close to the body there. A place near the body that is not
/// a touch may; so may the first hand of a pair and a base, which the other hand follows.
fn movability(plan: &Plan) -> (bool, bool) {
    let near = |contact: Option<Contact>| matches!(contact, Some(Contact::Touch | Contact::Close));
    match plan {
        Plan::Body(location, _) => {
            let on_the_other_arm = on_arm(location.site) || on_arm(location.second_site);
            let touching = matches!(
                location.contact,
                Some(Contact::Touch | Contact::Interlock | Contact::Cross)
            );
            (!(on_the_other_arm || touching), near(location.contact))
        }
        Plan::PairFirst(pair) => (true, pair.at.as_ref().is_some_and(|at| near(at.contact))),
        Plan::Base(_) => (true, false),
        _ => (false, false),
    }
}

/// Whether `plan` puts the hand on the other hand (which is placed first).
fn follows_other(plan: &Plan) -> bool {
    matches!(plan, Plan::OnOther(_) | Plan::PairSecond(_))
}

fn contact_kind(plan: &Plan) -> Option<Contact> {
    match plan {
        Plan::OnOther(location) => location.contact,
        Plan::PairSecond(pair) => pair.contact,
        _ => None,
    }
}
