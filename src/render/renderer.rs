//! The wgpu renderer of a [`Scene`]: a shadow-map pass from the key light and a lit, MSAA main
//! pass. `render` draws into any [`Target`] (an offscreen texture for PNGs, or the texture the
//! window shows), so window and files share one code path.

use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

use super::camera::Camera;
use super::mesh::{self, MeshKind, Vertex};
use super::scene::{Instance, Scene};

/// Depth format of the main and shadow passes.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Side of the square shadow map of files and GPU windows, texels.
pub const SHADOW_SIZE: u32 = 1024;
/// Background colour (linear).
pub const CLEAR: wgpu::Color = wgpu::Color {
    r: 0.62,
    g: 0.66,
    b: 0.72,
    a: 1.0,
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuInstance {
    model: [[f32; 4]; 4],
    color: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Globals {
    view_proj: [[f32; 4]; 4],
    light_view_proj: [[f32; 4]; 4],
    key_dir: [f32; 4],
    fill_dir: [f32; 4],
    params: [f32; 4],
    eye: [f32; 4],
}

/// Where a frame goes: colour attachment (multisampled or not), optional resolve target, depth.
pub struct Target<'a> {
    /// Colour attachment.
    pub color: &'a wgpu::TextureView,
    /// Single-sample texture the MSAA colour resolves into.
    pub resolve: Option<&'a wgpu::TextureView>,
    /// Depth attachment with the same sample count as `color`.
    pub depth: &'a wgpu::TextureView,
    /// Width over height.
    pub aspect: f32,
}

/// GPU resources for drawing scenes.
pub struct Renderer {
    pipeline: wgpu::RenderPipeline,
    /// The same shading without depth writes, for translucent instances (drawn last).
    translucent_pipeline: wgpu::RenderPipeline,
    shadow_pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    /// (first index, index count) per mesh, in [`MeshKind::ALL`] order.
    ranges: Vec<(u32, u32)>,
    instances: wgpu::Buffer,
    instance_capacity: u64,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    shadow_bind_group: wgpu::BindGroup,
    shadow_view: wgpu::TextureView,
    /// (mesh, first instance, count) of the prepared frame.
    /// (mesh, translucent, first instance, count), opaque batches first.
    batches: Vec<(MeshKind, bool, u32, u32)>,
    /// Sample count of the main pass.
    pub sample_count: u32,
    /// Side of the shadow map, texels.
    pub shadow_size: u32,
    /// Colour format of the main pass.
    pub color_format: wgpu::TextureFormat,
}

fn vertex_layouts() -> [wgpu::VertexBufferLayout<'static>; 2] {
    const VERTEX: [wgpu::VertexAttribute; 2] =
        wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
    const INSTANCE: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4];
    [
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &VERTEX,
        },
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<GpuInstance>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &INSTANCE,
        },
    ]
}

impl Renderer {
    /// Pipelines for `color_format` with `sample_count` samples and a [`SHADOW_SIZE`] shadow map.
    pub fn new(
        device: &wgpu::Device,
        color_format: wgpu::TextureFormat,
        sample_count: u32,
    ) -> Self {
        Self::with_shadow_map(device, color_format, sample_count, SHADOW_SIZE)
    }

    /// Pipelines for `color_format` with `sample_count` samples and a square shadow map of
    /// `shadow_size` texels a side (clearing and filling it is a fixed cost of every frame).
    pub fn with_shadow_map(
        device: &wgpu::Device,
        color_format: wgpu::TextureFormat,
        sample_count: u32,
        shadow_size: u32,
    ) -> Self {
        let scene_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/scene.wgsl").into()),
        });
        let shadow_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("shadow.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/shadow.wgsl").into()),
        });
        let globals_size = wgpu::BufferSize::new(std::mem::size_of::<Globals>() as u64);
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("globals"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: globals_size,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Depth,
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
                    count: None,
                },
            ],
        });
        let shadow_bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("shadow globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: globals_size,
                },
                count: None,
            }],
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let shadow_tex = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("shadow map"),
            size: wgpu::Extent3d {
                width: shadow_size,
                height: shadow_size,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        });
        let shadow_view = shadow_tex.create_view(&Default::default());
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow sampler"),
            compare: Some(wgpu::CompareFunction::LessEqual),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("globals"),
            layout: &bgl,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: globals.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&shadow_view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&sampler),
                },
            ],
        });
        let shadow_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("shadow globals"),
            layout: &shadow_bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let shadow_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("shadow"),
            bind_group_layouts: &[Some(&shadow_bgl)],
            immediate_size: 0,
        });
        let buffers = vertex_layouts().map(Some);
        let primitive = wgpu::PrimitiveState {
            cull_mode: None,
            ..Default::default()
        };
        let scene_pipeline = |depth_write: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(if depth_write {
                    "scene"
                } else {
                    "scene, translucent"
                }),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &scene_shader,
                    entry_point: Some("vs_main"),
                    buffers: &buffers,
                    compilation_options: Default::default(),
                },
                fragment: Some(wgpu::FragmentState {
                    module: &scene_shader,
                    entry_point: Some("fs_main"),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: color_format,
                        blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                    compilation_options: Default::default(),
                }),
                primitive,
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: sample_count,
                    ..Default::default()
                },
                multiview_mask: None,
                cache: None,
            })
        };
        let pipeline = scene_pipeline(true);
        let translucent_pipeline = scene_pipeline(false);
        let shadow_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("shadow"),
            layout: Some(&shadow_layout),
            vertex: wgpu::VertexState {
                module: &shadow_shader,
                entry_point: Some("vs_shadow"),
                buffers: &buffers,
                compilation_options: Default::default(),
            },
            fragment: None,
            primitive,
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: wgpu::DepthBiasState {
                    constant: 2,
                    slope_scale: 2.0,
                    clamp: 0.0,
                },
            }),
            multisample: Default::default(),
            multiview_mask: None,
            cache: None,
        });
        let mut all_vertices = Vec::new();
        let mut all_indices = Vec::new();
        let mut ranges = Vec::new();
        for kind in MeshKind::ALL {
            let m = match kind {
                MeshKind::Cube => mesh::cube(),
                MeshKind::Cylinder => mesh::cylinder(24),
                MeshKind::Sphere => mesh::sphere(10, 16),
            };
            let base = all_vertices.len() as u32;
            ranges.push((all_indices.len() as u32, m.indices.len() as u32));
            all_indices.extend(m.indices.iter().map(|i| i + base));
            all_vertices.extend(m.vertices);
        }
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("vertices"),
            contents: bytemuck::cast_slice(&all_vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("indices"),
            contents: bytemuck::cast_slice(&all_indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let instance_capacity = 256;
        let instances = Self::instance_buffer(device, instance_capacity);
        Self {
            pipeline,
            translucent_pipeline,
            shadow_pipeline,
            vertices,
            indices,
            ranges,
            instances,
            instance_capacity,
            globals,
            bind_group,
            shadow_bind_group,
            shadow_view,
            batches: Vec::new(),
            sample_count,
            shadow_size,
            color_format,
        }
    }

    fn instance_buffer(device: &wgpu::Device, capacity: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("instances"),
            size: capacity * std::mem::size_of::<GpuInstance>() as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Uploads the scene's instances and the camera and light matrices.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        camera: &Camera,
        aspect: f32,
    ) {
        // Opaque first, then the translucent ones (a ghost) over them without writing depth.
        let translucent = |i: &Instance| i.color[3] < 1.0;
        let mut sorted: Vec<&Instance> = scene.instances.iter().collect();
        sorted.sort_by_key(|i| (translucent(i), i.mesh));
        self.batches.clear();
        for (i, inst) in sorted.iter().enumerate() {
            let key = (inst.mesh, translucent(inst));
            match self.batches.last_mut() {
                Some((mesh, t, _, count)) if (*mesh, *t) == key => *count += 1,
                _ => self.batches.push((key.0, key.1, i as u32, 1)),
            }
        }
        let data: Vec<GpuInstance> = sorted
            .iter()
            .map(|i| GpuInstance {
                model: i.model.to_cols_array_2d(),
                color: i.color,
            })
            .collect();
        if data.len() as u64 > self.instance_capacity {
            self.instance_capacity = (data.len() as u64).next_power_of_two();
            self.instances = Self::instance_buffer(device, self.instance_capacity);
        }
        queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&data));
        // Key light from above, front-left; the shadow map covers the whole rig.
        let key_dir = Vec3::new(0.35, -1.0, -0.45).normalize();
        let centre = super::camera::MECHANISM_CENTRE;
        let light_view =
            glam::camera::rh::view::look_at_mat4(centre - key_dir * 1.0, centre, Vec3::Z);
        let light_proj =
            glam::camera::rh::proj::directx::orthographic(-0.38, 0.38, -0.38, 0.38, 0.2, 2.0);
        let encode = !self.color_format.is_srgb();
        let globals = Globals {
            view_proj: camera.view_proj(aspect).to_cols_array_2d(),
            light_view_proj: (light_proj * light_view).to_cols_array_2d(),
            key_dir: [key_dir.x, key_dir.y, key_dir.z, 0.75],
            fill_dir: [-0.6, -0.3, 0.8, 0.35],
            params: [
                0.22,
                if encode { 1.0 } else { 0.0 },
                1.0 / self.shadow_size as f32,
                0.0,
            ],
            eye: camera.eye().extend(1.0).to_array(),
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
    }

    /// Draws the batches that are (`translucent`) or are not translucent.
    fn draw_batches(&self, pass: &mut wgpu::RenderPass<'_>, translucent: bool) {
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_vertex_buffer(1, self.instances.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        for &(mesh, _, first, count) in self.batches.iter().filter(|b| b.1 == translucent) {
            let (start, len) =
                self.ranges[MeshKind::ALL.iter().position(|m| *m == mesh).unwrap_or(0)];
            pass.draw_indexed(start..start + len, 0, first..first + count);
        }
    }

    /// Encodes the shadow pass and the main pass of the prepared scene into `target`.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, target: &Target<'_>) {
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("shadow"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.shadow_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.shadow_pipeline);
            pass.set_bind_group(0, &self.shadow_bind_group, &[]);
            // A translucent ghost casts no shadow.
            self.draw_batches(&mut pass, false);
        }
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target.color,
                depth_slice: None,
                resolve_target: target.resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(CLEAR),
                    store: if target.resolve.is_some() {
                        wgpu::StoreOp::Discard
                    } else {
                        wgpu::StoreOp::Store
                    },
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: target.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        self.draw_batches(&mut pass, false);
        if self.batches.iter().any(|b| b.1) {
            pass.set_pipeline(&self.translucent_pipeline);
            self.draw_batches(&mut pass, true);
        }
    }

    /// Prepares and renders `scene` into `target`, submitting the work.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        camera: &Camera,
        target: &Target<'_>,
    ) {
        self.prepare(device, queue, scene, camera, target.aspect);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        self.encode(&mut encoder, target);
        queue.submit([encoder.finish()]);
    }
}
