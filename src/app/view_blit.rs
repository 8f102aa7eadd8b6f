//! Shows the 3D view's texture in the window through an egui paint callback that copies it
//! texel for texel into egui's render pass. An `egui::Image` of the same texture samples it
//! bilinearly and blends it over the panel, which on a software rasteriser (lavapipe) cost
//! about 4 ms a frame for the view's ~360 000 pixels; the copy costs a fraction of that and
//! shows the same pixels (the texture has the view's size in pixels).

use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait};

/// The copy pipeline, created once per window and kept in egui-wgpu's callback resources.
struct BlitPipeline(wgpu::RenderPipeline);

/// Creates the copy pipeline for egui's render pass (`target_format`, one sample, no depth),
/// once per window; returns the layout the texture is bound with.
pub fn install(rs: &egui_wgpu::RenderState) -> wgpu::BindGroupLayout {
    let device = &rs.device;
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("view blit"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        }],
    });
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("view blit"),
        source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/view_blit.wgsl").into()),
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("view blit"),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("view blit"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: rs.target_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    });
    rs.renderer
        .write()
        .callback_resources
        .insert(BlitPipeline(pipeline));
    layout
}

/// The texture bound for the copy; made again whenever the view's texture is.
pub fn bind_texture(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    view: &wgpu::TextureView,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("view blit"),
        layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: wgpu::BindingResource::TextureView(view),
        }],
    })
}

/// A paint callback that copies the bound texture into its rectangle.
pub struct ViewBlit(pub wgpu::BindGroup);

impl CallbackTrait for ViewBlit {
    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(blit) = resources.get::<BlitPipeline>() else {
            return;
        };
        render_pass.set_pipeline(&blit.0);
        render_pass.set_bind_group(0, &self.0, &[]);
        render_pass.draw(0..3, 0..1);
    }
}
