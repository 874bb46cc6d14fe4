//! Significant sites: the named points on the body that HamNoSys locations refer to, each
//! attached to a joint with an offset and an outward normal. This module owns the [`Site`]
//! type, the [`SiteTable`] of one avatar, and the derivation of every site from the
//! procedural body (`body.rs` for head and trunk, `limbs.rs` for arms, hands and digits).

mod body;
mod limbs;
mod surface;

use super::geometry::BodyGeometry;
use super::measurements::Measurements;
use super::pose::WorldPose;
use super::skeleton::{JointId, Skeleton};
use glam::Vec3;

/// Rounding step of site offsets in written files (m).
const OFFSET_STEP: f64 = 1e-4;
/// Rounding step of normal components in written files.
const NORMAL_STEP: f64 = 1e-4;

/// One significant site.
#[derive(Clone, Debug, PartialEq)]
pub struct Site {
    /// Site name (see `docs/avatar.md` for the scheme: `chin_right_beside`,
    /// `r_digit2_tip`, `l_lowerarm_dorsal`).
    pub name: String,
    /// The joint that carries the site.
    pub parent: JointId,
    /// Position in the parent joint's frame (m).
    pub offset: Vec3,
    /// Unit outward normal in the parent joint's frame: the direction "in front of" the site,
    /// along which "close" and "touch" distances are measured.
    pub normal: Vec3,
}

impl Site {
    /// Position and normal in world coordinates for a posed skeleton.
    pub fn world(&self, pose: &WorldPose) -> (Vec3, Vec3) {
        (
            pose.point(self.parent, self.offset),
            pose.direction(self.parent, self.normal),
        )
    }

    /// Position in the rest pose, world coordinates.
    pub fn rest_position(&self, skeleton: &Skeleton) -> Vec3 {
        skeleton.get(self.parent).rest_centre + self.offset
    }
}

/// The sites of one avatar, in a stable order (the derivation order: head, trunk, arms,
/// hands, digits; then any extra sites an avatar file defines, by name).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SiteTable {
    sites: Vec<Site>,
}

impl SiteTable {
    /// A table of these sites, in this order.
    pub fn new(sites: Vec<Site>) -> SiteTable {
        SiteTable { sites }
    }

    /// Every site derived from the procedural body: the defaults an avatar file may override.
    pub fn derive(m: &Measurements, skeleton: &Skeleton, geometry: &BodyGeometry) -> SiteTable {
        let mut out = SiteBuilder {
            skeleton,
            sites: Vec::new(),
        };
        body::derive(&mut out, m, skeleton, geometry);
        limbs::derive(&mut out, m, skeleton, geometry);
        SiteTable { sites: out.sites }
    }

    /// A copy with offsets rounded to 0.1 mm and normals to four decimals, for writing
    /// files a person can read and edit; the rounding is far below anything visible or any
    /// contact tolerance.
    pub fn rounded(&self) -> SiteTable {
        // In f64, so the result is the f32 nearest the rounded decimal (written as such).
        let round_one = |x: f32, step: f64| (((x as f64) / step).round() * step) as f32;
        let round = |v: Vec3, step: f64| {
            Vec3::new(
                round_one(v.x, step),
                round_one(v.y, step),
                round_one(v.z, step),
            )
        };
        SiteTable {
            sites: self
                .sites
                .iter()
                .map(|s| Site {
                    offset: round(s.offset, OFFSET_STEP),
                    normal: round(s.normal, NORMAL_STEP),
                    ..s.clone()
                })
                .collect(),
        }
    }

    /// The site called `name`.
    pub fn get(&self, name: &str) -> Option<&Site> {
        self.sites.iter().find(|s| s.name == name)
    }

    /// The site called `name`, to calibrate it (the editor's sites panel). The caller keeps
    /// it loadable: an offset within [`crate::avatar::MAX_SITE_OFFSET`], a unit normal.
    pub fn get_mut(&mut self, name: &str) -> Option<&mut Site> {
        self.sites.iter_mut().find(|s| s.name == name)
    }

    /// All sites.
    pub fn iter(&self) -> impl Iterator<Item = &Site> {
        self.sites.iter()
    }

    /// Number of sites.
    pub fn len(&self) -> usize {
        self.sites.len()
    }

    /// True if there are no sites.
    pub fn is_empty(&self) -> bool {
        self.sites.is_empty()
    }
}

/// Collects derived sites given in rest world coordinates.
pub(crate) struct SiteBuilder<'s> {
    skeleton: &'s Skeleton,
    sites: Vec<Site>,
}

impl SiteBuilder<'_> {
    /// Adds a site at a rest-pose world point with a world normal, attached to `parent`.
    fn push(&mut self, name: String, parent: JointId, point: Vec3, normal: Vec3) {
        let origin = self.skeleton.get(parent).rest_centre;
        self.sites.push(Site {
            name,
            parent,
            offset: point - origin,
            normal: normal.normalize_or(Vec3::Z),
        });
    }

    /// [`SiteBuilder::push`] with the parent given by H-Anim name.
    fn push_on(&mut self, name: String, parent: &str, point: Vec3, normal: Vec3) {
        let id = self
            .skeleton
            .joint(parent)
            .unwrap_or_else(|| panic!("`{parent}` is an H-Anim LOA-2 joint"));
        self.push(name, id, point, normal);
    }
}
