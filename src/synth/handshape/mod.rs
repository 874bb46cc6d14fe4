//! Handshapes as joint angles (Kennaway 2001; issue 5 "Static postures").
//!
//! A HamNoSys handshape is a base form × thumb position × bending × selected fingers, with
//! digit contacts, crossings and thumb specials. Each part is a row in a small table of
//! per-joint angles ([`tables`]); the pose is assembled from those rows ([`solve`]) and, for
//! pinches, cee shapes and digit contacts, the thumb is solved against the actual hand
//! [`geometry`] (`contact`) so its touching part meets (or faces, at the notated gap) the
//! finger part it names ([`digits`]: where the parts are, fingers crossed). [`spec`] gathers
//! the notation side (the phonology's `handconfig`) into one request.

mod contact;
pub mod digits;
pub mod geometry;
pub mod solve;
pub mod spec;
pub mod tables;

pub use geometry::{DIGIT_JOINTS, FingerGeometry, HandGeometry, HandGeometryError, ThumbGeometry};
pub use solve::{FingerAngles, HandPose, ThumbAngles, solve_handshape};
pub use spec::{BASE_FORMS, DigitContact, HandshapeError, HandshapeSpec};
