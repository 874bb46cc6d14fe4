//! Gestural SiGML (`hamgestural_sign`, `hamgestural_segment`) ⇄ [`phonology::SignSpec`].
//!
//! [`read_sign`] walks the element tree the SiGML reader kept and builds the sign model,
//! tolerating what real lexicons do: attributes it does not know and values it cannot read are
//! kept in the model's `unknown` lists (and written back) with a warning; `no_motion` and
//! `eye_gaze movement=` are read as `nomotion` and `direction=` with a warning. [`write_sign`]
//! writes the canonical form: known attributes in DTD order, then the kept unknown ones.
//!
//! [`phonology::SignSpec`]: crate::phonology::SignSpec

mod attributes;
mod diagnostic;
mod from_hns;
mod read_motion;
mod read_nonmanual;
mod read_posture;
mod read_sign;
mod write_motion;
mod write_posture;
mod write_sign;

pub use diagnostic::{GesturalDiagnostic, IssueKind};
pub use from_hns::{NotConvertible, from_hns};
pub use read_sign::{GesturalSegment, read_segment, read_sign};
pub use write_sign::{write_document, write_segment, write_sign};
