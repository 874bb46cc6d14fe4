//! The live 3D preview: the avatar performing the current sign, re-synthesized on every edit.
//! [`performance`] decides what to perform and keeps the animation (the last good one while
//! the notation has errors) and [`synthesizer`] keeps the `synth::perform::Performer` that
//! makes it; [`transport`] is the playhead; [`overlays`] composes a frame's
//! scene; [`viewport`] renders it with the shared `render::SceneRenderer` on eframe's wgpu
//! device; [`transport_bar`] and [`panel`] are the controls around it.

pub mod overlays;
pub mod panel;
pub mod performance;
pub mod synthesizer;
pub mod transport;
pub mod transport_bar;
pub mod viewport;

pub use overlays::Overlays;
pub use panel::{Preview, PreviewAction};
pub use performance::{Freshness, Performable, Performance, PreviewSource};
pub use synthesizer::Synthesizer;
pub use transport::Transport;
