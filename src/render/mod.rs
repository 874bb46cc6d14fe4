//! The wgpu renderer shared by the editor's live preview and `signloom render`.
//!
//! It owns headless device creation ([`gpu`]), offscreen render targets with readback
//! ([`target`]), a plain input description ([`scene`]: shapes and overlays, independent of
//! the avatar types), the one mapping from an avatar pose to a scene ([`avatar_scene`]),
//! the orbit camera ([`camera`]), lighting ([`lighting`]) and the [`SceneRenderer`] that
//! draws a scene into a target. Nothing here knows about egui: the
//! editor shows [`OffscreenTarget::colour_view`] with `register_native_texture`.
//! `docs/rendering.md` describes the pipeline, the colour handling and lavapipe.

pub mod animation_overlays;
pub mod avatar_scene;
mod body_fillers;
pub mod camera;
pub mod colour;
mod error;
pub mod gpu;
mod headless;
mod instances;
pub mod lighting;
mod mesh;
mod pipelines;
mod renderer;
pub mod scene;
pub mod target;

pub use avatar_scene::scene_from_pose;
pub use camera::{CameraPreset, Framing, OrbitCamera};
pub use colour::Colour;
pub use error::RenderError;
pub use gpu::Gpu;
pub use headless::HeadlessRenderer;
pub use lighting::{FloorGrid, Lighting, RenderStyle};
pub use renderer::SceneRenderer;
pub use scene::{
    Geometry, OverlayLayer, OverlayLine, OverlayPoint, Scene, SceneError, Shading, Shape,
};
pub use target::OffscreenTarget;
