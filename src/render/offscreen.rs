//! Offscreen target: MSAA colour + depth, resolved into a single-sample sRGB texture, with
//! readback to CPU memory (rows padded to wgpu's 256-byte alignment).

use super::camera::Camera;
use super::gpu::{Gpu, RenderError, supported_samples};
use super::renderer::{DEPTH_FORMAT, Renderer, Target};
use super::scene::Scene;

/// Colour format of offscreen frames.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// Largest width or height accepted, pixels.
pub const MAX_SIDE: u32 = 8192;

/// Textures of one frame size.
pub struct OffscreenTarget {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Samples per pixel of the colour and depth attachments.
    pub sample_count: u32,
    /// The resolved frame (also usable as a texture, e.g. shown by the window).
    pub texture: wgpu::Texture,
    /// View of `texture`.
    pub view: wgpu::TextureView,
    msaa_view: Option<wgpu::TextureView>,
    depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

impl OffscreenTarget {
    /// Textures for `width`×`height` with up to `msaa` samples (what the adapter supports).
    pub fn new(gpu: &Gpu, width: u32, height: u32, msaa: u32) -> Self {
        Self::with_format(gpu, width, height, msaa, COLOR_FORMAT)
    }

    /// As [`OffscreenTarget::new`] with another colour format (e.g. `Rgba8Unorm` for a texture
    /// shown by egui; the shader then writes sRGB-encoded values itself).
    pub fn with_format(
        gpu: &Gpu,
        width: u32,
        height: u32,
        msaa: u32,
        color_format: wgpu::TextureFormat,
    ) -> Self {
        let device = &gpu.device;
        let sample_count = supported_samples(&gpu.adapter, color_format, msaa)
            .min(supported_samples(&gpu.adapter, DEPTH_FORMAT, msaa));
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let make = |label, samples, format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let texture = make(
            "frame",
            1,
            color_format,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let view = texture.create_view(&Default::default());
        let msaa_view = (sample_count > 1).then(|| {
            make(
                "msaa",
                sample_count,
                color_format,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&Default::default())
        });
        let depth_view = make(
            "depth",
            sample_count,
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        )
        .create_view(&Default::default());
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width * 4).div_ceil(align) * align;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Self {
            width,
            height,
            sample_count,
            texture,
            view,
            msaa_view,
            depth_view,
            readback,
            padded_row,
        }
    }

    /// The render target of this frame.
    pub fn target(&self) -> Target<'_> {
        match &self.msaa_view {
            Some(msaa) => Target {
                color: msaa,
                resolve: Some(&self.view),
                depth: &self.depth_view,
                aspect: self.width as f32 / self.height as f32,
            },
            None => Target {
                color: &self.view,
                resolve: None,
                depth: &self.depth_view,
                aspect: self.width as f32 / self.height as f32,
            },
        }
    }

    /// Renders `scene` and reads the frame back as tightly packed sRGB RGBA8 rows.
    pub fn render_rgba(
        &self,
        gpu: &Gpu,
        renderer: &mut Renderer,
        scene: &Scene,
        camera: &Camera,
    ) -> Result<image::RgbaImage, RenderError> {
        gpu.check()?;
        renderer.prepare(
            &gpu.device,
            &gpu.queue,
            scene,
            camera,
            self.width as f32 / self.height as f32,
        );
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("offscreen frame"),
            });
        renderer.encode(&mut encoder, &self.target());
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
        gpu.queue.submit([encoder.finish()]);
        let slice = self.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        gpu.check()?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let row = (self.width * 4) as usize;
        let mut pixels = Vec::with_capacity(row * self.height as usize);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for y in 0..self.height as usize {
                let start = y * self.padded_row as usize;
                pixels.extend_from_slice(&data[start..start + row]);
            }
        }
        self.readback.unmap();
        image::RgbaImage::from_raw(self.width, self.height, pixels)
            .ok_or_else(|| RenderError::Readback("frame size mismatch".into()))
    }
}
