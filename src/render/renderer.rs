//! Draws a [`Scene`] into an [`OffscreenTarget`]: meshes first, then depth-tested
//! overlays, then always-on-top overlays, in one render pass.

use crate::render::camera::OrbitCamera;
use crate::render::error::RenderError;
use crate::render::instances::{
    FrameInstances, MESH_KINDS, MeshKind, frame_instances, frame_uniform,
};
use crate::render::lighting::RenderStyle;
use crate::render::mesh::{
    CAPSULE_DIVISIONS, ELLIPSOID_DIVISIONS, ROUNDED_BOX_DIVISIONS, octant_sphere,
};
use crate::render::pipelines::Pipelines;
use crate::render::scene::Scene;
use crate::render::target::OffscreenTarget;
use wgpu::util::DeviceExt;

/// A procedural mesh on the device.
struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

/// A vertex buffer of instances that grows (doubling) when a frame needs more room.
struct InstanceBuffer {
    label: &'static str,
    buffer: Option<wgpu::Buffer>,
}

impl InstanceBuffer {
    fn new(label: &'static str) -> Self {
        InstanceBuffer {
            label,
            buffer: None,
        }
    }

    /// Uploads `bytes`, reallocating when they do not fit; returns the buffer if non-empty.
    fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        bytes: &[u8],
    ) -> Option<&wgpu::Buffer> {
        if bytes.is_empty() {
            return None;
        }
        let needed = bytes.len() as u64;
        if self
            .buffer
            .as_ref()
            .is_none_or(|buffer| buffer.size() < needed)
        {
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(self.label),
                size: needed.next_power_of_two(),
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        let buffer = self.buffer.as_ref()?;
        queue.write_buffer(buffer, 0, bytes);
        Some(buffer)
    }
}

/// The scene renderer: pipelines, meshes and buffers, reused from frame to frame.
pub struct SceneRenderer {
    sample_count: u32,
    pipelines: Pipelines,
    meshes: [GpuMesh; MESH_KINDS],
    frame_buffer: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    mesh_instances: [InstanceBuffer; MESH_KINDS],
    point_instances: InstanceBuffer,
    line_instances: InstanceBuffer,
}

/// Quad corners drawn per overlay dot or segment (two triangles).
const QUAD_VERTICES: u32 = 6;

impl SceneRenderer {
    /// Builds the renderer for targets with `sample_count` samples per pixel.
    pub fn new(device: &wgpu::Device, sample_count: u32) -> Self {
        let pipelines = Pipelines::new(device, sample_count);
        let upload_mesh = |label: &str, divisions: u32| {
            let data = octant_sphere(divisions);
            GpuMesh {
                vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytemuck::cast_slice(&data.vertices),
                    usage: wgpu::BufferUsages::VERTEX,
                }),
                indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytemuck::cast_slice(&data.indices),
                    usage: wgpu::BufferUsages::INDEX,
                }),
                index_count: data.indices.len() as u32,
            }
        };
        // Order as in `MeshKind`.
        let meshes = [
            upload_mesh("signloom ellipsoid mesh", ELLIPSOID_DIVISIONS),
            upload_mesh("signloom capsule mesh", CAPSULE_DIVISIONS),
            upload_mesh("signloom rounded box mesh", ROUNDED_BOX_DIVISIONS),
        ];
        debug_assert_eq!(MeshKind::RoundedBox as usize, MESH_KINDS - 1);
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("signloom frame"),
            size: std::mem::size_of::<crate::render::instances::FrameUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("signloom frame"),
            layout: &pipelines.frame_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: frame_buffer.as_entire_binding(),
            }],
        });
        SceneRenderer {
            sample_count,
            pipelines,
            meshes,
            frame_buffer,
            frame_bind_group,
            mesh_instances: [
                InstanceBuffer::new("signloom ellipsoid instances"),
                InstanceBuffer::new("signloom capsule instances"),
                InstanceBuffer::new("signloom rounded box instances"),
            ],
            point_instances: InstanceBuffer::new("signloom point instances"),
            line_instances: InstanceBuffer::new("signloom line instances"),
        }
    }

    /// Samples per pixel of the targets this renderer draws into.
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// A target of the given size that this renderer can draw into.
    pub fn create_target(
        &self,
        device: &wgpu::Device,
        width: u32,
        height: u32,
    ) -> Result<OffscreenTarget, RenderError> {
        OffscreenTarget::new(device, width, height, self.sample_count)
    }

    /// Draws `scene` seen by `camera` into `target` and submits the work (it does not wait
    /// for it; [`OffscreenTarget::read_rgba`] does). A scene element the renderer cannot
    /// draw is reported by index and nothing is drawn.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &OffscreenTarget,
        scene: &Scene,
        camera: &OrbitCamera,
        style: &RenderStyle,
    ) -> Result<(), RenderError> {
        scene.validate()?;
        if target.sample_count() != self.sample_count {
            return Err(RenderError::SampleCountMismatch {
                renderer: self.sample_count,
                target: target.sample_count(),
            });
        }
        let (width, height) = target.size();
        queue.write_buffer(
            &self.frame_buffer,
            0,
            bytemuck::bytes_of(&frame_uniform(camera, style, width, height)),
        );
        let frame = frame_instances(scene, style);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("signloom frame"),
        });
        self.encode_pass(device, queue, &mut encoder, target, &frame, style);
        queue.submit([encoder.finish()]);
        Ok(())
    }

    fn encode_pass(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &OffscreenTarget,
        frame: &FrameInstances,
        style: &RenderStyle,
    ) {
        let mut mesh_buffers = Vec::with_capacity(MESH_KINDS);
        for (buffer, instances) in self.mesh_instances.iter_mut().zip(&frame.meshes) {
            mesh_buffers.push(
                buffer
                    .upload(device, queue, bytemuck::cast_slice(instances))
                    .map(|b| (b.clone(), instances.len() as u32)),
            );
        }
        let points = self
            .point_instances
            .upload(device, queue, bytemuck::cast_slice(&frame.points))
            .cloned();
        let lines = self
            .line_instances
            .upload(device, queue, bytemuck::cast_slice(&frame.lines))
            .cloned();

        let [r, g, b] = style.background.to_srgb_f64();
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("signloom scene"),
            // The clear colour is written as is into the Unorm target: sRGB-encoded values.
            color_attachments: &[Some(target.colour_attachment(wgpu::Color {
                r,
                g,
                b,
                a: 1.0,
            }))],
            depth_stencil_attachment: Some(target.depth_attachment()),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.frame_bind_group, &[]);

        pass.set_pipeline(&self.pipelines.mesh);
        for (mesh, instances) in self.meshes.iter().zip(&mesh_buffers) {
            if let Some((buffer, count)) = instances {
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_vertex_buffer(1, buffer.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..*count);
            }
        }

        let line_count = frame.lines.len() as u32;
        let point_count = frame.points.len() as u32;
        // Depth-tested marks (lines under points), then marks on top of everything.
        for (overlay, depth_tested) in [(0, true), (1, false)] {
            let (line_range, point_range) = if depth_tested {
                (0..frame.lines_depth_tested, 0..frame.points_depth_tested)
            } else {
                (
                    frame.lines_depth_tested..line_count,
                    frame.points_depth_tested..point_count,
                )
            };
            if let Some(buffer) = lines.as_ref().filter(|_| !line_range.is_empty()) {
                pass.set_pipeline(&self.pipelines.lines[overlay]);
                pass.set_vertex_buffer(0, buffer.slice(..));
                pass.draw(0..QUAD_VERTICES, line_range);
            }
            if let Some(buffer) = points.as_ref().filter(|_| !point_range.is_empty()) {
                pass.set_pipeline(&self.pipelines.points[overlay]);
                pass.set_vertex_buffer(0, buffer.slice(..));
                pass.draw(0..QUAD_VERTICES, point_range);
            }
        }
    }
}
