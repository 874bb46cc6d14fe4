//! Which point of the moving hand goes to the target: the notated hand part (`location_hand`
//! inside a location: fingertip, pad, nail, knuckles, palm, back, edges, wrist), or, when
//! none is notated, the part that would meet the site first.
//!
//! **Default hand part.** HamNoSys leaves the contacting part implicit when the handshape and
//! orientation make it obvious (the index fingertip of a `finger2` hand pointing at the
//! nose, the palm of a flat hand laid on the chest). signloom makes that rule geometric: of
//! the hand's candidate parts — the tips, pads and nails of the digits that stand free of the
//! palm, the middle knuckles of the closed fingers, the palm, the back and the two edges of
//! the hand, the back and pulse side of the wrist (only for a hand pointing away from the
//! site, [`HEEL_AXIS_COS`]) — it takes the one that lies furthest toward the site when the
//! hand is shaped and turned as notated (the first to touch the site as the hand approaches
//! along the site's normal). Parts within [`TIE_DISTANCE`] of the front-most are one contact
//! face, and among them a fingertip wins over a pad, a pad over the palm, and so on
//! ([`CandidateKind`]). In neutral space, where nothing is touched, the reference point is
//! the centre of the palm (the hand is "at" a grid point).

use glam::{Quat, Vec3};

use super::hand_frames::HandFrames;
use crate::avatar::{Avatar, JointId, site_names};
use crate::phonology::location::HandLocation;
use crate::synth::side::Side;

/// Parts whose extreme points toward the site differ by less than this (m) count as one
/// contact face: 8 mm, under a finger's half-thickness, so a fingertip and the pad behind it
/// tie while a fingertip a phalanx ahead of the palm does not.
pub const TIE_DISTANCE: f32 = 0.008;
/// A digit stands free of the palm (its tip, pad and nail are candidates) when its tip is at
/// least this fraction of its rest distance from the wrist: a closed finger's tip comes back
/// to ≈ 50 % of it, a bent (`400`) one stays above 85 %.
pub const FREE_DIGIT_REACH: f32 = 0.75;
/// The heel of the hand (wrist back and pulse) is a candidate only when the hand points away
/// from the site, its axis (wrist to the middle of the hand) within 30° of the direction from
/// the site to the hand (cos 30°): the heel leads a hand pointing away, and otherwise only
/// by the tilt of the site's normal — the upper chest's leans up 37°, which took the wrist,
/// not the hand, to a site at the shoulders and held a fingerspelled hand up at the face.
pub const HEEL_AXIS_COS: f32 = 0.866;

/// A point of the hand, in the three forms the synthesis needs.
#[derive(Clone, Debug, PartialEq)]
pub struct HandPart {
    /// The joint the point is fixed in.
    pub joint: JointId,
    /// Offset from that joint's centre, rest-aligned frame (m).
    pub offset: Vec3,
    /// The point relative to the wrist centre in the hand's rest frame (m).
    pub point: Vec3,
    /// Unit outward normal of the part in the hand's rest frame.
    pub normal: Vec3,
    /// The part's name for labels ("digit2_tip").
    pub name: String,
}

/// Kinds of default candidate, in order of preference on a tie.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum CandidateKind {
    Tip,
    Pad,
    Palm,
    Nail,
    Knuckle,
    Edge,
    Back,
    Wrist,
}

/// The part called `site` on `side`'s hand, posed as `frames` say.
fn site_part(avatar: &Avatar, frames: &HandFrames, name: &str) -> Option<HandPart> {
    let site = avatar.site(name)?;
    match frames.frame(site.parent) {
        Some((position, rotation)) => Some(HandPart {
            joint: site.parent,
            offset: site.offset,
            point: position + rotation * site.offset,
            normal: rotation * site.normal,
            name: short_name(name).to_string(),
        }),
        // Sites carried by the forearm (wrist back and pulse) are taken at their rest place
        // on the hand's side of the wrist, fixed in the hand: the heel of the hand, which is
        // what meets a site when the wrist is bent (and what the metrics then measure).
        None => {
            let point = site.rest_position(&avatar.skeleton) - frames.wrist_centre();
            Some(HandPart {
                joint: frames.wrist_joint(),
                offset: point,
                point,
                normal: site.normal,
                name: short_name(name).to_string(),
            })
        }
    }
}

fn short_name(name: &str) -> &str {
    name.strip_prefix("l_")
        .or_else(|| name.strip_prefix("r_"))
        .unwrap_or(name)
}

/// The mean of several parts, expressed in the first part's joint.
fn mean_part(frames: &HandFrames, parts: Vec<HandPart>) -> Option<HandPart> {
    let first = parts.first()?.clone();
    if parts.len() == 1 {
        return Some(first);
    }
    let n = parts.len() as f32;
    let point = parts.iter().map(|p| p.point).sum::<Vec3>() / n;
    let normal = parts
        .iter()
        .map(|p| p.normal)
        .sum::<Vec3>()
        .normalize_or(first.normal);
    let offset = match frames.frame(first.joint) {
        Some((position, rotation)) => rotation.conjugate() * (point - position),
        None => first.offset + (point - first.point),
    };
    let name = parts
        .iter()
        .map(|p| p.name.as_str())
        .collect::<Vec<_>>()
        .join("+");
    Some(HandPart {
        offset,
        point,
        normal,
        name,
        ..first
    })
}

/// The notated part of the moving hand. `mirror_lr` exchanges left and right sides (a
/// left-dominant signer). Errors are messages for a `Location` warning.
pub fn notated_part(
    avatar: &Avatar,
    side: Side,
    frames: &HandFrames,
    part: &HandLocation,
    mirror_lr: bool,
) -> Result<HandPart, String> {
    let mut groups = Vec::new();
    let firsts = [(part.site, &part.digits, part.side)];
    let seconds = part.second_site.map(|site| {
        (
            Some(site),
            &part.second_digits,
            part.second_side.or(part.side),
        )
    });
    for (site, digits, site_side) in firsts.into_iter().chain(seconds) {
        let site_side = site_side.map(|s| if mirror_lr { s.mirrored_lr() } else { s });
        let digits = digits.as_ref().map(|d| d.to_string());
        let names = site_names(
            site.map(|s| s.as_str()),
            site_side.map(|s| s.as_str()),
            digits.as_deref(),
            side,
        )
        .map_err(|e| format!("the hand part cannot be found: {e}"))?;
        let parts: Vec<HandPart> = names
            .iter()
            .map(|name| {
                site_part(avatar, frames, name)
                    .ok_or_else(|| format!("the hand part `{name}` is not a site of this hand"))
            })
            .collect::<Result<_, _>>()?;
        groups.extend(mean_part(frames, parts));
    }
    mean_part(frames, groups).ok_or_else(|| "no hand part is named".to_string())
}

/// The hand's centre as seen from outside the palm: the reference point in neutral space.
pub fn palm_centre(avatar: &Avatar, side: Side, frames: &HandFrames) -> Option<HandPart> {
    site_part(avatar, frames, &format!("{}palm", side.prefix()))
}

/// The default part: the candidate furthest along `toward` (world, from the hand toward the
/// site) with the hand turned by `rotation`; see the module comment.
pub fn default_part(
    avatar: &Avatar,
    side: Side,
    frames: &HandFrames,
    rotation: Quat,
    toward: Vec3,
) -> Option<HandPart> {
    let p = side.prefix();
    let mut candidates: Vec<(CandidateKind, String)> = Vec::with_capacity(20);
    for digit in 1..=5u8 {
        let tip = avatar.site(&format!("{p}digit{digit}_tip"))?;
        let reach = frames
            .point(tip.parent, tip.offset)
            .map_or(0.0, |point| point.length());
        let rest_reach = (tip.rest_position(&avatar.skeleton) - frames.wrist_centre()).length();
        let free = reach >= FREE_DIGIT_REACH * rest_reach;
        if free {
            candidates.push((CandidateKind::Tip, format!("{p}digit{digit}_tip")));
            candidates.push((CandidateKind::Pad, format!("{p}digit{digit}_pad")));
            candidates.push((CandidateKind::Nail, format!("{p}digit{digit}_nail")));
        } else if digit > 1 {
            candidates.push((
                CandidateKind::Knuckle,
                format!("{p}digit{digit}_midjoint_dorsal"),
            ));
        }
    }
    candidates.push((CandidateKind::Palm, format!("{p}palm")));
    candidates.push((CandidateKind::Back, format!("{p}handback")));
    candidates.push((CandidateKind::Edge, format!("{p}thumbside")));
    candidates.push((CandidateKind::Edge, format!("{p}pinkyside")));
    // The heel of the hand: what meets a site behind a hand whose fingers point away from it.
    let palm = site_part(avatar, frames, &format!("{p}palm"))?;
    let back = site_part(avatar, frames, &format!("{p}handback"))?;
    let axis = (rotation * (palm.point + back.point)).normalize_or_zero();
    if axis.dot(toward.normalize_or_zero()) <= -HEEL_AXIS_COS {
        candidates.push((CandidateKind::Wrist, format!("{p}wristback")));
        candidates.push((CandidateKind::Wrist, format!("{p}wristpulse")));
    }
    let scored: Vec<(CandidateKind, HandPart, f32)> = candidates
        .into_iter()
        .filter_map(|(kind, name)| {
            let part = site_part(avatar, frames, &name)?;
            let score = (rotation * part.point).dot(toward);
            Some((kind, part, score))
        })
        .collect();
    let best = scored
        .iter()
        .map(|(_, _, score)| *score)
        .fold(f32::NEG_INFINITY, f32::max);
    scored
        .into_iter()
        .filter(|(_, _, score)| *score >= best - TIE_DISTANCE)
        .min_by(|a, b| a.0.cmp(&b.0).then(b.2.total_cmp(&a.2)))
        .map(|(_, part, _)| part)
}
