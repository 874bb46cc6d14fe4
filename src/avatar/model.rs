//! [`Avatar`]: one signer's body — measurements, skeleton, procedural geometry, sites,
//! neutral space and contact distances — assembled from measurements and a site table.

use super::geometry::BodyGeometry;
use super::measurements::Measurements;
use super::neutral_space::{ContactDistances, NeutralSpace};
use super::sites::{Site, SiteTable};
use super::skeleton::Skeleton;

/// Everything the synthesis and renderer need to know about one avatar's body.
#[derive(Clone, Debug, PartialEq)]
pub struct Avatar {
    /// The avatar's name (`default`, `compact`).
    pub name: String,
    /// A sentence about who this avatar is.
    pub description: String,
    /// The measurements everything else is derived from.
    pub measurements: Measurements,
    /// Joints and their rest centres.
    pub skeleton: Skeleton,
    /// The procedural body's primitives.
    pub geometry: BodyGeometry,
    /// Significant sites (from the file, or derived where the file has none).
    pub sites: SiteTable,
    /// The resolved 60-point neutral-space grid.
    pub neutral_space: NeutralSpace,
    /// Touch / close / unspecified / far distances.
    pub distances: ContactDistances,
}

impl Avatar {
    /// An avatar whose every site is derived from its measurements. Measurements that fail
    /// [`Measurements::validate`] still give a finite body, but not a plausible one: check
    /// them first when they come from a user.
    pub fn from_measurements(name: &str, description: &str, measurements: Measurements) -> Avatar {
        let skeleton = Skeleton::from_measurements(&measurements);
        let geometry = BodyGeometry::build(&measurements, &skeleton);
        let sites = SiteTable::derive(&measurements, &skeleton, &geometry);
        Avatar::assemble(name, description, measurements, skeleton, geometry, sites)
    }

    /// Puts together an avatar from its parts (the neutral space and distances are computed).
    pub(crate) fn assemble(
        name: &str,
        description: &str,
        measurements: Measurements,
        skeleton: Skeleton,
        geometry: BodyGeometry,
        sites: SiteTable,
    ) -> Avatar {
        Avatar {
            name: name.to_string(),
            description: description.to_string(),
            neutral_space: NeutralSpace::new(&measurements, &skeleton),
            distances: ContactDistances::new(&measurements),
            measurements,
            skeleton,
            geometry,
            sites,
        }
    }

    /// The site called `name`.
    pub fn site(&self, name: &str) -> Option<&Site> {
        self.sites.get(name)
    }

    /// A copy with every site re-derived from the measurements (discarding calibrations):
    /// what to save after changing measurements.
    pub fn rederived(&self) -> Avatar {
        Avatar::from_measurements(&self.name, &self.description, self.measurements)
    }

    /// A copy with the site table rounded for a readable file ([`SiteTable::rounded`]).
    pub fn with_rounded_sites(&self) -> Avatar {
        Avatar {
            sites: self.sites.rounded(),
            ..self.clone()
        }
    }
}
