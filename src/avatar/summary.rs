//! The avatar as plain data for `signloom avatar show --format json`: measurements, rest
//! joint centres, every site with its parent and rest position, and the resolved
//! neutral-space grid.

use super::model::Avatar;
use super::neutral_space::ContactDistances;
use serde::Serialize;
use std::collections::BTreeMap;

/// The JSON document of `avatar show`.
#[derive(Clone, Debug, Serialize)]
pub struct AvatarSummary {
    /// Avatar name.
    pub name: String,
    /// Where it was loaded from (`built-in:default` or a path).
    pub source: String,
    /// Description from the file.
    pub description: String,
    /// Measurements by field name (m).
    pub measurements: BTreeMap<&'static str, f32>,
    /// Every joint, parents first, with its rest centre.
    pub joints: Vec<JointSummary>,
    /// End sites (top of the head, fingertips) with their rest positions.
    pub end_sites: Vec<PointSummary>,
    /// Every significant site.
    pub sites: Vec<SiteSummary>,
    /// The neutral-space grid.
    pub neutral_space: NeutralSpaceSummary,
    /// Contact distances (m).
    pub distances: ContactDistances,
}

/// One joint.
#[derive(Clone, Debug, Serialize)]
pub struct JointSummary {
    /// H-Anim name.
    pub name: &'static str,
    /// Parent joint name (null for the root).
    pub parent: Option<&'static str>,
    /// Rest centre, world (m).
    pub position: [f32; 3],
}

/// One end site.
#[derive(Clone, Debug, Serialize)]
pub struct PointSummary {
    /// H-Anim site name.
    pub name: &'static str,
    /// Carrying joint.
    pub parent: &'static str,
    /// Rest position, world (m).
    pub position: [f32; 3],
}

/// One significant site.
#[derive(Clone, Debug, Serialize)]
pub struct SiteSummary {
    /// Site name.
    pub name: String,
    /// Parent joint name.
    pub parent: &'static str,
    /// Rest position, world (m).
    pub position: [f32; 3],
    /// Outward normal, world, rest pose.
    pub normal: [f32; 3],
}

/// The grid: the heights it is built from and its 60 points.
#[derive(Clone, Debug, Serialize)]
pub struct NeutralSpaceSummary {
    /// Shoulder, elbow, wrist heights (arms hanging) and the four grid heights (m).
    pub heights: BTreeMap<&'static str, f32>,
    /// Every height × left–right × distance point.
    pub points: Vec<GridPointSummary>,
}

/// One grid point.
#[derive(Clone, Debug, Serialize)]
pub struct GridPointSummary {
    /// HamNoSys height name (`shoulders`, `chest`, `stomach`, `belowstomach`).
    pub height: &'static str,
    /// Left–right position (`left_beside` … `right_beside`).
    pub lateral: &'static str,
    /// `near`, `neutral` or `far`.
    pub distance: &'static str,
    /// Rest position, world (m).
    pub position: [f32; 3],
}

impl AvatarSummary {
    /// Describes `avatar`, loaded from `source`.
    pub fn new(avatar: &Avatar, source: &str) -> AvatarSummary {
        let skeleton = &avatar.skeleton;
        let grid = &avatar.neutral_space;
        let mut heights = BTreeMap::new();
        heights.insert("shoulder_joint", grid.shoulder_height);
        heights.insert("elbow_joint", grid.elbow_height);
        heights.insert("wrist_joint", grid.wrist_height);
        for point in grid.points() {
            heights.insert(point.height.word(), point.position.y);
        }
        AvatarSummary {
            name: avatar.name.clone(),
            source: source.to_string(),
            description: avatar.description.clone(),
            measurements: avatar.measurements.fields().into_iter().collect(),
            joints: skeleton
                .joints()
                .iter()
                .map(|j| JointSummary {
                    name: j.name,
                    parent: j.parent.map(|p| skeleton.get(p).name),
                    position: j.rest_centre.to_array(),
                })
                .collect(),
            end_sites: skeleton
                .end_sites()
                .iter()
                .map(|s| PointSummary {
                    name: s.name,
                    parent: skeleton.get(s.parent).name,
                    position: skeleton.end_site_rest_position(s).to_array(),
                })
                .collect(),
            sites: avatar
                .sites
                .iter()
                .map(|s| SiteSummary {
                    name: s.name.clone(),
                    parent: skeleton.get(s.parent).name,
                    position: s.rest_position(skeleton).to_array(),
                    normal: s.normal.to_array(),
                })
                .collect(),
            neutral_space: NeutralSpaceSummary {
                heights,
                points: grid
                    .points()
                    .iter()
                    .map(|p| GridPointSummary {
                        height: p.height.word(),
                        lateral: p.lateral.word(),
                        distance: p.distance.word(),
                        position: p.position.to_array(),
                    })
                    .collect(),
            },
            distances: avatar.distances,
        }
    }
}
