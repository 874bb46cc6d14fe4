//! The phonological sign model: what gestural SiGML says, as plain Rust data with the
//! HamNoSys defaults made explicit, and the lowering from the HamNoSys AST into it.
//!
//! [`SignSpec`] is avatar-independent: hand configurations, locations, the motion tree and the
//! non-manual tiers. The synthesis reads it; the gestural SiGML reader/writer
//! (`sigml::gestural`) converts it to and from XML.

pub mod defaults;
pub mod direction;
pub mod hand;
pub mod joints;
pub mod keyword;
pub mod location;
pub mod lower;
pub mod motion;
pub mod nonmanual;
pub mod posture;
pub mod sign;
pub mod unknown;

pub use direction::{Direction, EllipseDirection, PlaneDirection};
pub use hand::{
    CeeOpening, Digits, FingerPart, HandConfig, HandConfigStep, Handshape, ThumbBetween,
};
pub use joints::{BEND_NAMES, BendCode, THUMB_NAMES, ThumbCode};
pub use location::{
    BodyArmLocation, BodySite, Contact, HandConstellation, HandLocation, HandSite, Location, Side,
};
pub use lower::{SignSpans, lower, lower_parsed, lower_parsed_located};
pub use motion::{Motion, MotionCommon, MotionKind, Repetition, RepetitionKind, Size, Timing};
pub use nonmanual::{Nonmanual, NonmanualItem, Tier, TierKind, TierStep};
pub use posture::Posture;
pub use sign::{Manual, SignFlags, SignSpec};
pub use unknown::UnknownAttributes;
