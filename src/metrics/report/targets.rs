//! The notated target moments, measured: where the notated hand part is against where it
//! should be (§5 item 4), how far it is from the skin for touch and close (item 5), and how
//! far the palm and extended fingers are turned from the notated directions (item 6).

use glam::Vec3;

use super::tolerances::{
    CLOSE_BAND, CLOSE_MAX_WANTED, CONTACT_TARGET_MAX_GAP, TOUCH_BAND, TOUCH_MAX_WANTED,
};
use crate::avatar::{Avatar, JointId, Side, WorldPose};
use crate::metrics::angle::angle_between;
use crate::metrics::surface::nearest_skin;
use crate::synth::TargetMark;
use crate::synth::orientation::HandFrame;

/// Which contact a target asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactKind {
    /// `hamtouch`: skin on skin.
    Touch,
    /// `hamclose`: near without touching.
    Close,
}

impl ContactKind {
    /// The contact a wanted gap means, if any.
    pub fn for_wanted_gap(wanted: f32) -> Option<ContactKind> {
        if wanted <= TOUCH_MAX_WANTED {
            Some(ContactKind::Touch)
        } else if wanted <= CLOSE_MAX_WANTED {
            Some(ContactKind::Close)
        } else {
            None
        }
    }

    /// The skin gaps (m) that pass.
    pub fn band(self) -> (f32, f32) {
        match self {
            ContactKind::Touch => TOUCH_BAND,
            ContactKind::Close => CLOSE_BAND,
        }
    }

    /// Lower-case name for messages.
    pub fn as_str(self) -> &'static str {
        match self {
            ContactKind::Touch => "touch",
            ContactKind::Close => "close",
        }
    }
}

/// The contact check of one touch/close target.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactMetrics {
    /// What the notation asks for.
    pub kind: ContactKind,
    /// The gap the synthesis aimed at (m).
    pub wanted: f32,
    /// The signed gap between the hand part and the nearest skin of the body or other hand
    /// (m; negative: the hand part is inside).
    pub gap: f32,
    /// The body part whose skin is nearest.
    pub part: String,
    /// How far the gap lies outside the kind's pass band (m; 0 when it passes).
    pub miss: f32,
    /// The signed gap between the target position itself and the nearest skin (m). A target
    /// resolved between two skin sites (the midpoint of a chord across the cheek, 5–14 mm
    /// inside it) or beside one can lie off the skin: a hand placed exactly there misses
    /// the contact by the placement's aim, not by the performance.
    pub target_gap: f32,
}

impl ContactMetrics {
    /// Whether the target position itself lies outside the kind's pass band, so a miss is
    /// (at least partly) where the contact was resolved to, not how the hand got there.
    pub fn aimed_off_skin(&self) -> bool {
        let (low, high) = self.kind.band();
        self.target_gap < low || self.target_gap > high
    }
}

/// One target moment, measured.
#[derive(Clone, Debug, PartialEq)]
pub struct TargetMetrics {
    /// Index in the animation's `targets`.
    pub target: usize,
    /// The sign it belongs to.
    pub sign: usize,
    /// Which hand.
    pub side: Side,
    /// When (s).
    pub time: f32,
    /// The target's label ("nose, touch").
    pub label: String,
    /// Distance between the notated hand part and the target position (m).
    pub location_error: f32,
    /// The contact check, for touch and close targets.
    pub contact: Option<ContactMetrics>,
    /// Angle between the palm normal and the notated one (rad), when the notation fixes the
    /// hand's rotation.
    pub palm_error: Option<f32>,
    /// Angle between the extended-finger direction and the notated one (rad), likewise.
    pub finger_error: Option<f32>,
}

/// What measuring targets needs from the avatar: each hand's wrist joint and rest frame.
pub struct HandReference {
    /// The radiocarpal joint: its world orientation is the hand's rotation from rest.
    pub wrist: JointId,
    /// The hand's rest finger and palm directions.
    pub rest: HandFrame,
}

/// The contact `mark` asks for and its position's own skin gap: by its wanted gap, provided
/// its position lies on or near the skin (within [`CONTACT_TARGET_MAX_GAP`]). A position out
/// in front of the body is a place in signing space whatever gap the mark carries, and has
/// no contact to check.
fn contact_kind(
    avatar: &Avatar,
    world: &WorldPose,
    mark: &TargetMark,
) -> Option<(ContactKind, f32)> {
    let kind = ContactKind::for_wanted_gap(mark.wanted_distance)?;
    let (gap, _) = nearest_skin(avatar, world, mark.position, mark.side)?;
    (gap <= CONTACT_TARGET_MAX_GAP).then_some((kind, gap))
}

/// Measures `mark` (the animation's target number `index`) in the pose `world` at its moment.
pub fn measure_target(
    avatar: &Avatar,
    hand: &HandReference,
    world: &WorldPose,
    index: usize,
    mark: &TargetMark,
) -> TargetMetrics {
    let point = world.point(mark.hand_joint, mark.hand_offset);
    let contact = contact_kind(avatar, world, mark).and_then(|(kind, target_gap)| {
        let (gap, part) = nearest_skin(avatar, world, point, mark.side)?;
        let (low, high) = kind.band();
        Some(ContactMetrics {
            kind,
            wanted: mark.wanted_distance,
            gap,
            part: part.name.clone(),
            miss: (low - gap).max(gap - high).max(0.0),
            target_gap,
        })
    });
    let actual = world.orientations[hand.wrist.0];
    let errors = mark.hand_rotation.map(|wanted| {
        let error = |rest: Vec3| angle_between(actual * rest, wanted * rest);
        (error(hand.rest.palm), error(hand.rest.fingers))
    });
    TargetMetrics {
        target: index,
        sign: mark.sign,
        side: mark.side,
        time: mark.time,
        label: mark.label.clone(),
        location_error: point.distance(mark.position),
        contact,
        palm_error: errors.and_then(|e| e.0),
        finger_error: errors.and_then(|e| e.1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wanted_gaps_map_to_contact_kinds_and_bands() {
        assert_eq!(ContactKind::for_wanted_gap(0.0), Some(ContactKind::Touch));
        assert_eq!(ContactKind::for_wanted_gap(0.019), Some(ContactKind::Close));
        assert_eq!(ContactKind::for_wanted_gap(0.097), None);
        let (low, high) = ContactKind::Close.band();
        assert!(low < 0.019 && 0.019 < high);
    }
}
