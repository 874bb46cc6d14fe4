//! Animation out of signloom: what other tools read. [`positions`] is the JSON document of
//! world joint and site positions per frame that `signloom animate --format json` writes (the
//! contract in docs/cli.md); [`bvh`] is a Biovision hierarchy of the avatar's skeleton with
//! its joint rotations per frame, for Blender, MotionBuilder and retargeters. Both read an
//! [`Animation`](crate::synth::Animation) and its [`Avatar`](crate::avatar::Avatar) and
//! nothing else, so the editor exports exactly what the command line writes. (`animate --each`
//! writes `{"animations": [...]}` around one document per sign, streamed as they are made.)

pub mod bvh;
pub mod positions;

pub use bvh::{BVH_UNITS_PER_METRE, write_bvh};
pub use positions::{PositionsDocument, PositionsFrame, SignSpan};
