//! Scene → image in one call, on a headless device: what `signloom render`, the tests and
//! the benchmark use.

use crate::render::camera::OrbitCamera;
use crate::render::error::RenderError;
use crate::render::gpu::Gpu;
use crate::render::lighting::RenderStyle;
use crate::render::renderer::SceneRenderer;
use crate::render::scene::Scene;
use crate::render::target::OffscreenTarget;

/// A headless device with a renderer and a target kept for the last image size.
pub struct HeadlessRenderer {
    gpu: Gpu,
    renderer: SceneRenderer,
    target: Option<OffscreenTarget>,
}

impl HeadlessRenderer {
    /// Creates the device (see [`Gpu::headless`]) and the renderer, multisampling as much
    /// as the adapter allows (see [`Gpu::sample_count`]).
    pub fn new() -> Result<Self, RenderError> {
        let gpu = Gpu::headless()?;
        let sample_count = gpu.sample_count();
        Ok(Self::on(gpu, sample_count))
    }

    /// Like [`HeadlessRenderer::new`] but without multisampling: about 4× less fill work
    /// on a software rasteriser, with jagged silhouettes.
    pub fn without_multisampling() -> Result<Self, RenderError> {
        Ok(Self::on(Gpu::headless()?, 1))
    }

    fn on(gpu: Gpu, sample_count: u32) -> Self {
        let renderer = SceneRenderer::new(&gpu.device, sample_count);
        HeadlessRenderer {
            gpu,
            renderer,
            target: None,
        }
    }

    /// Samples per pixel of the images this renderer makes.
    pub fn sample_count(&self) -> u32 {
        self.renderer.sample_count()
    }

    /// The device in use.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// Renders `scene` into a `width`×`height` image and reads it back.
    pub fn render(
        &mut self,
        scene: &Scene,
        camera: &OrbitCamera,
        style: &RenderStyle,
        width: u32,
        height: u32,
    ) -> Result<image::RgbaImage, RenderError> {
        let target = match self.target.take() {
            Some(target) if target.size() == (width, height) => target,
            _ => self
                .renderer
                .create_target(&self.gpu.device, width, height)?,
        };
        let target = self.target.insert(target);
        self.renderer.render(
            &self.gpu.device,
            &self.gpu.queue,
            target,
            scene,
            camera,
            style,
        )?;
        target.read_rgba(&self.gpu.device, &self.gpu.queue)
    }
}
