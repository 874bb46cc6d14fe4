//! Objective checks of synthesized signing (reference: `avatars-animation.md` §5).
//!
//! The kernels are measures, not tied to the data they are applied to: smoothness of a
//! sampled path ([`jerk`]), joint-limit excess ([`limits`]), capsule distance and penetration
//! ([`capsule`]) and the angle between two directions ([`angle`]). The arm IK uses the same
//! capsule distance for its torso clearance, so what the solver avoids is what the check flags.
//! On top of them, [`report`] measures a performed animation on its avatar — using the
//! posed collision proxies of [`body`] and the skin distance of [`surface`] — and turns what
//! it finds into warnings.

pub mod angle;
pub mod body;
pub mod capsule;
pub mod jerk;
pub mod limits;
pub mod report;
pub mod surface;

pub use angle::angle_between;
pub use capsule::{Capsule, SegmentClosest, TaperedCapsule, closest_points_on_segments};
pub use jerk::{JerkError, JerkNormalisation, log_dimensionless_jerk};
pub use limits::{ExcessSummary, JointRange, summarize_excess};
pub use report::{MetricsReport, SignMetrics, Worst, report};
