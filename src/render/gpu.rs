//! A wgpu device without a window: for `signloom render`, tests and benchmarks.
//!
//! The editor does not use this: it gets its device from eframe and hands that to the
//! same [`SceneRenderer`](crate::render::SceneRenderer).

use crate::render::error::RenderError;
use crate::render::target::{COLOUR_FORMAT, DEPTH_FORMAT};

/// The multisample count asked for when the adapter supports it: 4× is the count WebGPU
/// guarantees for renderable formats, and it smooths the thin finger silhouettes.
pub const PREFERRED_SAMPLE_COUNT: u32 = 4;

/// An adapter with its device and queue.
pub struct Gpu {
    /// The adapter the device came from (lavapipe on machines without a GPU).
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

impl Gpu {
    /// Creates a device with no display or window. The adapter follows the `WGPU_BACKEND`,
    /// `WGPU_ADAPTER_NAME` and `WGPU_POWER_PREF` environment variables when set; otherwise
    /// wgpu's default choice (Vulkan lavapipe on a machine without a GPU).
    pub fn headless() -> Result<Self, RenderError> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let adapter = pollster::block_on(wgpu::util::initialize_adapter_from_env_or_default(
            &instance, None,
        ))
        .map_err(|error| RenderError::NoAdapter(error.to_string()))?;
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
                label: Some("signloom headless device"),
                required_features: wgpu::Features::empty(),
                // The lowest common limits (so the GL fallback works too), with the adapter's
                // real texture size limits for large PNGs.
                required_limits:
                    wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
                ..Default::default()
            }))?;
        Ok(Gpu {
            adapter,
            device,
            queue,
        })
    }

    /// "backend device-type name", e.g. "Vulkan Cpu llvmpipe (LLVM 15.0.6, 256 bits)".
    pub fn adapter_summary(&self) -> String {
        let info = self.adapter.get_info();
        format!("{:?} {:?} {}", info.backend, info.device_type, info.name)
    }

    /// The multisample count to use on this adapter.
    pub fn sample_count(&self) -> u32 {
        supported_sample_count(&self.adapter)
    }
}

/// [`PREFERRED_SAMPLE_COUNT`] if the adapter can multisample both the colour and the depth
/// format at that count, else 1 (no multisampling).
pub fn supported_sample_count(adapter: &wgpu::Adapter) -> u32 {
    let supports = |format: wgpu::TextureFormat| {
        adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(PREFERRED_SAMPLE_COUNT)
    };
    if supports(COLOUR_FORMAT) && supports(DEPTH_FORMAT) {
        PREFERRED_SAMPLE_COUNT
    } else {
        1
    }
}
