//! Where a body, arm or neutral-space location puts one hand's part: the avatar's sites and
//! neutral-space grid, with sides, "between", behind, approximate, and the distance the
//! contact asks for.
//!
//! Rules (sources in `docs/synthesis.md` §7):
//! * A site is found by its gestural words (`avatar::site_names`). Sides are the notation's
//!   (right = dominant) and are mirrored for a left-dominant signer and for the non-dominant
//!   hand of a symmetric sign. A sided site (ear, earlobe, cheek) without a side is the one
//!   on the side of the hand that signs; with both hands at a midline site, each hand takes
//!   its own side's `at` site (two hands cannot share one point).
//! * `behind` takes the back of the body at that level (`head_back` for face sites).
//! * Between two sites: the mean of their points and normals.
//! * A `beside` site at a trunk level is met from outside, along the outward lateral
//!   normal (it lies in the air beside the arm; the body is on its inner side).
//! * The hand part is put on the site's outward normal at the contact's distance: touch 0,
//!   close `distances.close`, arm's length `distances.far`, nothing notated
//!   `distances.unspecified` (`avatar::ContactDistances`).
//! * Neutral space, and a trunk level (shoulders, chest, stomach, below the stomach) with no
//!   contact or arm's length, is a point of the avatar's 60-point grid: that height (chest
//!   for neutral space), the notated left–right position (each hand's own `at` column when
//!   none is notated for neutral space, or both hands take part), neutral / near (close) /
//!   far (arm extended) distance. Its distance is its gap in front of the trunk at that height,
//!   never 0 (which would read as a touch). The NGT lexicon writes neutral-space signs exactly so
//!   (`chest` + `right_at`, no contact).
//! * Arm sites are on the other arm; they are returned unresolved, to be found on that arm
//!   once it is posed.

use glam::Vec3;

use crate::avatar::{Avatar, BodyLocation, Distance, Lateral, Site, site_names};
use crate::phonology::location::{BodyArmLocation, BodySite, Contact, Side as SiteSide};
use crate::synth::side::Side;

/// The neutral-space height used when only "neutral space" is notated: chest level, half-way
/// between shoulder and elbow height (my choice: where one-handed neutral-space signs are
/// seen in the NGT lexicon's `chest` placements, and inside every arm's comfortable reach).
pub const NEUTRAL_HEIGHT: BodyLocation = BodyLocation::Chest;

/// One point a location refers to.
#[derive(Clone, Debug, PartialEq)]
pub enum Anchor {
    /// A point of the body at rest or of the grid: position and outward normal.
    Fixed(Vec3, Vec3),
    /// A site on the other arm or hand, found once that limb is posed.
    OtherLimb(Site),
}

/// Where a location puts a hand part.
#[derive(Clone, Debug, PartialEq)]
pub struct Place {
    /// The points; more than one for "between" (their mean is meant).
    pub anchors: Vec<Anchor>,
    /// Distance from the anchor along its normal (m).
    pub distance: f32,
    /// True for grid points: the hand's centre is the reference, not its front-most part.
    pub grid: bool,
    /// Whether the notation asks for contact (touch or close): a miss is then a contact miss.
    pub contact: Option<Contact>,
    /// The place in words.
    pub label: String,
}

/// How one hand reads a body/arm location.
#[derive(Clone, Copy, Debug)]
pub struct Reading {
    /// The hand.
    pub side: Side,
    /// Exchange left and right in the notated sides.
    pub mirror_lr: bool,
    /// Both hands are at this location (symmetric or explicitly two-handed).
    pub both_hands: bool,
}

/// The distance a contact asks for on this avatar, and its word.
pub fn contact_distance(avatar: &Avatar, contact: Option<Contact>) -> (f32, &'static str) {
    let d = &avatar.distances;
    match contact {
        Some(Contact::Touch) => (d.touch, "touch"),
        Some(Contact::Close) => (d.close, "close"),
        Some(Contact::ArmExtended) => (d.far, "arm extended"),
        Some(Contact::Interlock) => (d.touch, "interlocked"),
        Some(Contact::Cross) => (d.touch, "crossed"),
        None => (d.unspecified, "no contact"),
    }
}

fn body_location(site: BodySite) -> Option<BodyLocation> {
    BodyLocation::from_word(site.as_str())
}

fn lateral_of(side: SiteSide) -> Option<Lateral> {
    Lateral::from_word(side.as_str())
}

/// The place of a body/arm location for one hand. Errors are messages for a `Location`
/// warning.
pub fn body_place(
    avatar: &Avatar,
    location: &BodyArmLocation,
    reading: Reading,
) -> Result<Place, String> {
    let site = location
        .site
        .ok_or_else(|| "the location names no site".to_string())?;
    let side = location.side.map(|s| {
        if reading.mirror_lr {
            s.mirrored_lr()
        } else {
            s
        }
    });
    let approx = if location.approx {
        "approximately "
    } else {
        ""
    };
    if site == BodySite::NeutralSpace || grid_level(site, location) {
        return grid_place(avatar, site, side, location, reading, approx);
    }
    let mut anchors = vec![anchor(avatar, site, side, location.behind, reading)?];
    let mut words = describe(site, side, location.behind);
    if let Some(second) = location.second_site {
        let second_side = location.second_side.map(|s| {
            if reading.mirror_lr {
                s.mirrored_lr()
            } else {
                s
            }
        });
        anchors.push(anchor(
            avatar,
            second,
            second_side,
            location.behind,
            reading,
        )?);
        words = format!(
            "between {words} and {}",
            describe(second, second_side, location.behind)
        );
    }
    let (distance, contact_word) = contact_distance(avatar, location.contact);
    Ok(Place {
        anchors,
        distance,
        grid: false,
        contact: location
            .contact
            .filter(|c| matches!(c, Contact::Touch | Contact::Close)),
        label: format!("{approx}{words}, {contact_word}"),
    })
}

/// Trunk levels without contact are neutral space at that height.
fn grid_level(site: BodySite, location: &BodyArmLocation) -> bool {
    let level = body_location(site).is_some_and(|l| crate::avatar::NEUTRAL_HEIGHTS.contains(&l));
    level
        && location.second_site.is_none()
        && !location.behind
        && matches!(location.contact, None | Some(Contact::ArmExtended))
        && location
            .side
            .is_none_or(|s| lateral_of(s).is_some_and(|l| l != Lateral::Centre))
}

fn grid_place(
    avatar: &Avatar,
    site: BodySite,
    side: Option<SiteSide>,
    location: &BodyArmLocation,
    reading: Reading,
    approx: &str,
) -> Result<Place, String> {
    let height = body_location(site).unwrap_or(NEUTRAL_HEIGHT);
    let own_column = site == BodySite::NeutralSpace || reading.both_hands;
    let lateral = match side.and_then(lateral_of) {
        Some(lateral) => lateral,
        None if own_column => Lateral::on(reading.side, false),
        None => Lateral::Centre,
    };
    let distance = match location.contact {
        Some(Contact::ArmExtended) => Distance::Far,
        Some(Contact::Close) => Distance::Near,
        _ => Distance::Neutral,
    };
    if matches!(
        location.contact,
        Some(Contact::Touch | Contact::Interlock | Contact::Cross)
    ) {
        return Err(format!(
            "neutral space cannot be touched (contact `{}`)",
            location.contact.map_or("", |c| c.as_str())
        ));
    }
    let point = avatar
        .neutral_space
        .point(height, lateral, distance)
        .ok_or_else(|| format!("no neutral-space point at {}", height.word()))?;
    let words = if site == BodySite::NeutralSpace {
        "neutral space".to_string()
    } else {
        format!("in front of the {}", height.word())
    };
    let gap = trunk_gap(avatar, height, point.position);
    Ok(Place {
        anchors: vec![Anchor::Fixed(point.position - Vec3::Z * gap, Vec3::Z)],
        distance: gap,
        grid: true,
        contact: None,
        label: format!(
            "{approx}{words}, {} {}, {}",
            height.word(),
            lateral.word().replace('_', " "),
            point.distance.word()
        ),
    })
}

/// How far `point` (a grid point at `height`) stands in front of the trunk's front at that
/// height (m): the distance a neutral-space place asks for. It is what the target marks
/// carry as `wanted_distance`; a gap of 0 there would read as a touch. Without the trunk
/// site, measured from the body's frontal plane.
pub fn trunk_gap(avatar: &Avatar, height: BodyLocation, point: Vec3) -> f32 {
    let front = avatar
        .site(&height.site_name(Lateral::Centre))
        .map_or(0.0, |site| site.rest_position(&avatar.skeleton).z);
    (point.z - front).max(0.0)
}

fn describe(site: BodySite, side: Option<SiteSide>, behind: bool) -> String {
    let mut words = site.as_str().to_string();
    if let Some(side) = side {
        words = format!("{words} {}", side.as_str().replace('_', " "));
    }
    if behind {
        words = format!("behind the {words}");
    }
    words
}

/// The back site a `behind` location means for `location`.
fn behind_site(location: BodyLocation) -> BodyLocation {
    if location.has_back() {
        return location;
    }
    match location {
        BodyLocation::ShoulderTop => BodyLocation::Shoulders,
        _ => BodyLocation::Head,
    }
}

fn anchor(
    avatar: &Avatar,
    site: BodySite,
    side: Option<SiteSide>,
    behind: bool,
    reading: Reading,
) -> Result<Anchor, String> {
    let name = match body_location(site) {
        Some(location) if behind => behind_site(location).back_site_name(),
        Some(location) => {
            let default_side = if location.is_sided() || reading.both_hands {
                Some(Lateral::on(reading.side, false).word())
            } else {
                None
            };
            let word = side.map(|s| s.as_str()).or(default_side);
            single(site_names(Some(site.as_str()), word, None, reading.side))?
        }
        // Arm sites are on the other arm.
        None => single(site_names(
            Some(site.as_str()),
            side.map(|s| s.as_str()),
            None,
            reading.side.opposite(),
        ))?,
    };
    let found = avatar
        .site(&name)
        .ok_or_else(|| format!("this avatar has no site `{name}`"))?;
    Ok(match body_location(site) {
        Some(location) => {
            let normal =
                trunk_beside_side(location, side, behind).map_or(found.normal, |s| s.lateral());
            Anchor::Fixed(found.rest_position(&avatar.skeleton), normal)
        }
        None => Anchor::OtherLimb(found.clone()),
    })
}

/// The side of a trunk-level `beside` site (shoulders … below the stomach, not behind). Such
/// a site lies in the air outside the hanging upper arm, level with the trunk's front: the
/// body is on its inner side, so the hand meets it from outside, along the outward lateral
/// normal, with the side of the hand that faces the body. Along the trunk's front normal
/// instead, the part "first to touch" is the one furthest back (the wrist of a hand pointing
/// forward), and the hand ended a hand length out in front of the site (HearAI "autobus").
fn trunk_beside_side(location: BodyLocation, side: Option<SiteSide>, behind: bool) -> Option<Side> {
    let lateral = side.and_then(lateral_of)?;
    (crate::avatar::NEUTRAL_HEIGHTS.contains(&location) && lateral.is_beside() && !behind)
        .then(|| lateral.side())
        .flatten()
}

fn single(names: Result<Vec<String>, crate::avatar::LookupError>) -> Result<String, String> {
    names
        .map_err(|e| e.to_string())?
        .into_iter()
        .next()
        .ok_or_else(|| "the location names no site".to_string())
}
