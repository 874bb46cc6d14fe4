//! Shared helpers of the rendering tests: a headless renderer (or a clear skip when the
//! machine has no adapter at all), and world → pixel mapping.

use glam::Vec3;
use signloom::render::{HeadlessRenderer, OrbitCamera, RenderError};

/// When this environment variable is set (CI), a missing adapter fails the test instead
/// of skipping it, so rendering tests cannot silently stop running.
pub const REQUIRE_ADAPTER_VARIABLE: &str = "SIGNLOOM_REQUIRE_ADAPTER";

/// A headless renderer, or `None` (with a message on stderr) if no adapter exists.
pub fn renderer() -> Option<HeadlessRenderer> {
    match HeadlessRenderer::new() {
        Ok(renderer) => Some(renderer),
        Err(error @ RenderError::NoAdapter(_))
            if std::env::var_os(REQUIRE_ADAPTER_VARIABLE).is_none() =>
        {
            eprintln!("SKIPPED: {error} (set {REQUIRE_ADAPTER_VARIABLE}=1 to make this a failure)");
            None
        }
        Err(error) => panic!("cannot create the headless renderer: {error}"),
    }
}

/// The pixel (column, row) where a world point appears.
pub fn pixel_of(camera: &OrbitCamera, width: u32, height: u32, point: Vec3) -> (u32, u32) {
    let ndc = camera
        .view_projection(width as f32 / height as f32)
        .project_point3(point);
    let x = ((ndc.x + 1.0) * 0.5 * width as f32).floor();
    let y = ((1.0 - ndc.y) * 0.5 * height as f32).floor();
    (
        x.clamp(0.0, width as f32 - 1.0) as u32,
        y.clamp(0.0, height as f32 - 1.0) as u32,
    )
}
