//! The sites panel's list: an avatar's sites grouped as a transcriber looks for them (head,
//! face, trunk, then each arm, hand and its fingers, dominant side first) and filtered by a
//! search on the site's name or its parent joint. Pure, so the grouping is tested without a
//! window.

use crate::avatar::{
    ArmLocation, Avatar, BodyLocation, HandLocation, Lateral, Side, Site, Skeleton,
};

/// A group of the sites list, in display order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SiteGroup {
    /// Skull, forehead, ears, cheeks.
    Head,
    /// Eyes, nose, mouth, chin.
    Face,
    /// Neck, shoulders, chest, stomach.
    Trunk,
    /// One arm (upper arm, elbow, forearm).
    Arm(Side),
    /// One hand (wrist, palm, back, edges, ball of the thumb).
    Hand(Side),
    /// One hand's digits.
    Fingers(Side),
    /// Sites an avatar file adds beyond the standard scheme.
    Custom,
}

impl SiteGroup {
    /// The group's heading.
    pub fn title(self) -> &'static str {
        match self {
            SiteGroup::Head => "Head",
            SiteGroup::Face => "Face",
            SiteGroup::Trunk => "Trunk",
            SiteGroup::Arm(Side::Right) => "Right arm",
            SiteGroup::Arm(Side::Left) => "Left arm",
            SiteGroup::Hand(Side::Right) => "Right hand",
            SiteGroup::Hand(Side::Left) => "Left hand",
            SiteGroup::Fingers(Side::Right) => "Right fingers",
            SiteGroup::Fingers(Side::Left) => "Left fingers",
            SiteGroup::Custom => "Other sites",
        }
    }

    /// The group a site name belongs to, by the naming scheme of docs/avatar.md.
    pub fn of(name: &str) -> SiteGroup {
        if let Some((side, rest)) = limb_side(name) {
            return if rest.starts_with("digit") {
                SiteGroup::Fingers(side)
            } else if HandLocation::ALL.iter().any(|h| h.word() == rest) {
                SiteGroup::Hand(side)
            } else if ArmLocation::ALL
                .iter()
                .any(|a| rest == a.word() || rest.starts_with(&format!("{}_", a.word())))
            {
                SiteGroup::Arm(side)
            } else {
                SiteGroup::Custom
            };
        }
        match BodyLocation::from_word(body_location_word(name)) {
            Some(location) => body_group(location),
            None => SiteGroup::Custom,
        }
    }
}

/// Side order of groups: the dominant (right) side of a right-handed signer first.
fn side_rank(side: Side) -> u8 {
    match side {
        Side::Right => 0,
        Side::Left => 1,
    }
}

/// Display rank of a group.
fn rank(group: SiteGroup) -> (u8, u8) {
    match group {
        SiteGroup::Head => (0, 0),
        SiteGroup::Face => (1, 0),
        SiteGroup::Trunk => (2, 0),
        SiteGroup::Arm(side) => (3, side_rank(side)),
        SiteGroup::Hand(side) => (4, side_rank(side)),
        SiteGroup::Fingers(side) => (5, side_rank(side)),
        SiteGroup::Custom => (6, 0),
    }
}

/// `l_palm` → (left, `palm`).
fn limb_side(name: &str) -> Option<(Side, &str)> {
    if let Some(rest) = name.strip_prefix(Side::Right.prefix()) {
        Some((Side::Right, rest))
    } else {
        name.strip_prefix(Side::Left.prefix())
            .map(|rest| (Side::Left, rest))
    }
}

/// `chin_right_beside` → `chin`, `chest_back` → `chest`.
fn body_location_word(name: &str) -> &str {
    Lateral::ALL
        .iter()
        .filter(|lateral| **lateral != Lateral::Centre)
        .map(|lateral| lateral.word())
        .chain(["back"])
        .find_map(|suffix| {
            name.strip_suffix(suffix)
                .and_then(|rest| rest.strip_suffix('_'))
        })
        .unwrap_or(name)
}

fn body_group(location: BodyLocation) -> SiteGroup {
    use BodyLocation::*;
    match location {
        Head | HeadTop | Forehead | Ear | Earlobe | Cheek => SiteGroup::Head,
        Eyebrows | Eyes | UpperEyelid | LowerEyelid | Nose | Nostrils | Lips | UpperLip
        | LowerLip | Tongue | Teeth | UpperTeeth | LowerTeeth | Chin | UnderChin => SiteGroup::Face,
        Neck | ShoulderTop | Shoulders | Chest | Stomach | BelowStomach => SiteGroup::Trunk,
    }
}

/// True when `site` matches `query`: every word of the query (case-insensitive) is part of
/// the site's name or of its parent joint's name. An empty query matches every site.
pub fn matches(site: &Site, skeleton: &Skeleton, query: &str) -> bool {
    let name = site.name.to_lowercase();
    let joint = skeleton.get(site.parent).name.to_lowercase();
    query
        .split_whitespace()
        .map(str::to_lowercase)
        .all(|word| name.contains(&word) || joint.contains(&word))
}

/// The avatar's sites matching `query`, grouped, groups in display order and sites in the
/// avatar's order within each group. Empty groups are left out.
pub fn grouped<'a>(avatar: &'a Avatar, query: &str) -> Vec<(SiteGroup, Vec<&'a Site>)> {
    let mut groups: Vec<(SiteGroup, Vec<&'a Site>)> = Vec::new();
    for site in avatar
        .sites
        .iter()
        .filter(|site| matches(site, &avatar.skeleton, query))
    {
        let group = SiteGroup::of(&site.name);
        match groups.iter_mut().find(|(g, _)| *g == group) {
            Some((_, sites)) => sites.push(site),
            None => groups.push((group, vec![site])),
        }
    }
    groups.sort_by_key(|(group, _)| rank(*group));
    groups
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;

    #[test]
    fn sites_fall_into_the_groups_a_transcriber_expects() {
        assert_eq!(SiteGroup::of("headtop"), SiteGroup::Head);
        assert_eq!(SiteGroup::of("ear_right_at"), SiteGroup::Head);
        assert_eq!(SiteGroup::of("head_back"), SiteGroup::Head);
        assert_eq!(SiteGroup::of("nose"), SiteGroup::Face);
        assert_eq!(SiteGroup::of("chin_left_beside"), SiteGroup::Face);
        assert_eq!(SiteGroup::of("chest_back"), SiteGroup::Trunk);
        assert_eq!(SiteGroup::of("shouldertop_right_at"), SiteGroup::Trunk);
        assert_eq!(
            SiteGroup::of("r_lowerarm_dorsal"),
            SiteGroup::Arm(Side::Right)
        );
        assert_eq!(SiteGroup::of("l_elbowinside"), SiteGroup::Arm(Side::Left));
        assert_eq!(SiteGroup::of("l_palm"), SiteGroup::Hand(Side::Left));
        assert_eq!(SiteGroup::of("r_thumbball"), SiteGroup::Hand(Side::Right));
        assert_eq!(
            SiteGroup::of("r_digit2_tip"),
            SiteGroup::Fingers(Side::Right)
        );
        assert_eq!(SiteGroup::of("my_marker"), SiteGroup::Custom);
    }

    #[test]
    fn every_standard_site_has_a_standard_group_and_none_is_lost() {
        let avatar = default_avatar();
        let groups = grouped(&avatar, "");
        let listed: usize = groups.iter().map(|(_, sites)| sites.len()).sum();
        assert_eq!(listed, avatar.sites.len());
        assert!(groups.iter().all(|(group, _)| *group != SiteGroup::Custom));
        let order: Vec<SiteGroup> = groups.iter().map(|(g, _)| *g).collect();
        assert_eq!(order.first(), Some(&SiteGroup::Head));
        assert_eq!(order.last(), Some(&SiteGroup::Fingers(Side::Left)));
        assert_eq!(order.len(), 9);
    }

    #[test]
    fn search_finds_by_name_and_by_parent_joint() {
        let avatar = default_avatar();
        let by_name = grouped(&avatar, "NOSE");
        let names: Vec<&str> = by_name
            .iter()
            .flat_map(|(_, sites)| sites.iter().map(|s| s.name.as_str()))
            .collect();
        assert!(names.contains(&"nose") && names.contains(&"nose_left_beside"));
        assert!(names.iter().all(|n| n.contains("nose")));
        let by_joint = grouped(&avatar, "r_carpal_distal_interphalangeal_2");
        assert!(!by_joint.is_empty());
        assert!(by_joint.iter().all(|(_, sites)| sites.iter().all(|s| {
            avatar.skeleton.get(s.parent).name == "r_carpal_distal_interphalangeal_2"
        })));
        assert!(
            grouped(&avatar, "tip r_")
                .iter()
                .all(|(g, _)| *g == SiteGroup::Fingers(Side::Right))
        );
        assert!(grouped(&avatar, "no such thing").is_empty());
    }
}
