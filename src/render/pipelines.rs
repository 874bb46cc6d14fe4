//! The render pipelines: lit meshes, overlay dots, overlay segments (the overlays with and
//! without depth test), built once per sample count.

use crate::render::instances::{LineInstance, MeshInstance, PointInstance};
use crate::render::mesh::MeshVertex;
use crate::render::target::{COLOUR_FORMAT, DEPTH_FORMAT};

const MESH_SHADER: &str = concat!(
    include_str!("shaders/frame.wgsl"),
    include_str!("shaders/mesh.wgsl")
);
const OVERLAY_SHADER: &str = concat!(
    include_str!("shaders/frame.wgsl"),
    include_str!("shaders/overlay.wgsl")
);

/// The pipelines of a [`SceneRenderer`](crate::render::SceneRenderer).
pub struct Pipelines {
    /// Binds the per-frame uniform (group 0).
    pub frame_layout: wgpu::BindGroupLayout,
    /// Lit, depth-tested, depth-writing meshes.
    pub mesh: wgpu::RenderPipeline,
    /// Overlay dots: `[depth-tested, always on top]`.
    pub points: [wgpu::RenderPipeline; 2],
    /// Overlay segments: `[depth-tested, always on top]`.
    pub lines: [wgpu::RenderPipeline; 2],
}

const MESH_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
const MESH_INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 9] = wgpu::vertex_attr_array![
    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
    6 => Float32x4, 7 => Float32x4, 8 => Float32x4,
    9 => Float32x4, 10 => Float32x4
];
const POINT_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4];
const LINE_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4];

fn instance_layout<T>(attributes: &[wgpu::VertexAttribute]) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<T>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes,
    }
}

impl Pipelines {
    /// Compiles the shaders and builds every pipeline for targets with `sample_count`.
    pub fn new(device: &wgpu::Device, sample_count: u32) -> Self {
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("signloom frame"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("signloom"),
            bind_group_layouts: &[Some(&frame_layout)],
            immediate_size: 0,
        });
        let mesh_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("signloom mesh"),
            source: wgpu::ShaderSource::Wgsl(MESH_SHADER.into()),
        });
        let overlay_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("signloom overlay"),
            source: wgpu::ShaderSource::Wgsl(OVERLAY_SHADER.into()),
        });
        let multisample = wgpu::MultisampleState {
            count: sample_count,
            ..Default::default()
        };

        let mesh_vertex = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<MeshVertex>() as wgpu::BufferAddress,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &MESH_VERTEX_ATTRIBUTES,
        };
        let mesh = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("signloom mesh"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &mesh_module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[
                    Some(mesh_vertex),
                    Some(instance_layout::<MeshInstance>(&MESH_INSTANCE_ATTRIBUTES)),
                ],
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample,
            fragment: Some(wgpu::FragmentState {
                module: &mesh_module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOUR_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });

        let overlay = |label: &str,
                       vs: &str,
                       fs: &str,
                       instance: wgpu::VertexBufferLayout<'_>,
                       depth_tested: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &overlay_module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers: &[Some(instance)],
                },
                primitive: wgpu::PrimitiveState::default(),
                // Overlays never write depth: marks do not hide each other or later marks.
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(false),
                    depth_compare: Some(if depth_tested {
                        wgpu::CompareFunction::LessEqual
                    } else {
                        wgpu::CompareFunction::Always
                    }),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample,
                fragment: Some(wgpu::FragmentState {
                    module: &overlay_module,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: COLOUR_FORMAT,
                        blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let point_layout = || instance_layout::<PointInstance>(&POINT_ATTRIBUTES);
        let line_layout = || instance_layout::<LineInstance>(&LINE_ATTRIBUTES);
        let points = [
            overlay(
                "signloom points (depth-tested)",
                "vs_point",
                "fs_point",
                point_layout(),
                true,
            ),
            overlay(
                "signloom points (on top)",
                "vs_point",
                "fs_point",
                point_layout(),
                false,
            ),
        ];
        let lines = [
            overlay(
                "signloom lines (depth-tested)",
                "vs_line",
                "fs_line",
                line_layout(),
                true,
            ),
            overlay(
                "signloom lines (on top)",
                "vs_line",
                "fs_line",
                line_layout(),
                false,
            ),
        ];
        Pipelines {
            frame_layout,
            mesh,
            points,
            lines,
        }
    }
}
