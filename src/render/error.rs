//! What can go wrong while rendering.

use crate::render::scene::SceneError;

/// A failure of the renderer: no device, a bad size, a bad scene, or a failed readback.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No graphics adapter at all (not even a software one such as lavapipe).
    #[error(
        "no graphics adapter found ({0}); install Mesa's software Vulkan driver \
         (Debian: mesa-vulkan-drivers) for headless rendering"
    )]
    NoAdapter(String),
    /// The adapter refused to create a device.
    #[error("the graphics adapter could not create a device: {0}")]
    RequestDevice(#[from] wgpu::RequestDeviceError),
    /// The requested image size is empty or larger than the device allows.
    #[error("image size {width}×{height} is not possible: each side must be 1..={max} pixels")]
    InvalidSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// The device's largest texture side.
        max: u32,
    },
    /// The scene holds a shape or overlay the renderer cannot draw.
    #[error("invalid scene: {0}")]
    Scene(#[from] SceneError),
    /// The target was made for another multisample count than the renderer.
    #[error("the target has {target} samples per pixel but the renderer draws {renderer}")]
    SampleCountMismatch {
        /// The renderer's count.
        renderer: u32,
        /// The target's count.
        target: u32,
    },
    /// Copying the image back from the device failed.
    #[error("reading the rendered image back failed: {0}")]
    Readback(String),
}
