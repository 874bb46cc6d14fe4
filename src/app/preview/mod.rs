//! The live 3D preview: the avatar performing the current sign, re-synthesized on every edit.
//! [`performance`] decides what to perform and keeps the animation (the last good one while
//! the notation has errors); [`transport`] is the playhead. Both are plain state, tested on
//! their own.

pub mod performance;
pub mod transport;

pub use performance::{Freshness, Performable, Performance, PreviewSign, PreviewSource};
pub use transport::Transport;
