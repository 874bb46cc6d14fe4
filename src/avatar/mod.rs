//! The avatar: everything the synthesis needs to know about a body, for any humanoid, as data
//! the user can edit. H-Anim 2.0 LOA-2 skeleton with forward kinematics and anatomical joint
//! limits; body measurements from which joint centres, a procedural body (capsules,
//! ellipsoids, palm box), several hundred significant sites and the 60-point neutral-space
//! grid are derived (Kennaway 2001: positions come from the measurements of the avatar in
//! use); `avatars/*.toml` load/save; and the mapping from HamNoSys/SiGML locations to
//! sites. See `docs/avatar.md`.

mod error;
mod file;
mod geometry;
mod hanim;
mod library;
mod limits;
mod locations;
mod lookup;
mod measurements;
mod model;
mod neutral_space;
mod pose;
mod sites;
mod skeleton;
mod summary;

pub use error::{AvatarError, AvatarWarning, LookupError};
pub use file::{Loaded, MAX_SITE_OFFSET, load, parse, save, to_toml};
pub use geometry::{BodyGeometry, BodyPart, Shape};
pub use hanim::{END_SITES as HANIM_END_SITES, JOINTS as HANIM_JOINTS};
pub use library::{
    AvatarLibrary, AvatarSource, BUILT_IN, DEFAULT_AVATAR, default_avatar, load_source,
};
pub use limits::{AxisRange, Components, JointLimits, swing_twist};
pub use locations::{ArmLocation, BodyLocation, DigitPart, HandLocation, Lateral, Surface};
pub use lookup::site_names;
pub use measurements::{MeasurementSpec, Measurements, RANGES as MEASUREMENT_RANGES};
pub use model::Avatar;
pub use neutral_space::{
    ContactDistances, Distance, GridPoint, HEIGHTS as NEUTRAL_HEIGHTS, NeutralSpace,
};
pub use pose::{Pose, WorldPose};
pub use sites::{Site, SiteTable};
pub use skeleton::{EndSite, Joint, JointId, Side, Skeleton};
pub use summary::AvatarSummary;
