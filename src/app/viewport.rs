//! The 3D viewport: the renderer draws into an offscreen texture (the same code path as the
//! PNG frames) that a paint callback copies into the window; mouse input orbits, pans and
//! zooms the camera.

use egui::{Sense, Ui};

use crate::render::renderer::Renderer;
use crate::render::{Camera, CameraPreset, Gpu, OffscreenTarget, Scene};

/// Whether the camera follows the mechanism: framed to fill the view on start, when the
/// layout changes, when the view is resized and on double-click, until the user moves it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Framing {
    /// Reframe whenever the view's size changes (off once the user orbits, pans or zooms).
    pub auto: bool,
    /// Reframe on the next frame.
    pub pending: bool,
}

impl Default for Framing {
    fn default() -> Self {
        Self {
            auto: true,
            pending: true,
        }
    }
}

impl Framing {
    /// Asks for the camera to be framed again and to follow the view's size.
    pub fn request(&mut self) {
        *self = Self::default();
    }
}

/// GPU resources of the viewport.
pub struct Viewport {
    gpu: Gpu,
    renderer: Renderer,
    /// The view's texture and its binding for the copy into the window.
    target: Option<(OffscreenTarget, wgpu::BindGroup)>,
    blit_layout: wgpu::BindGroupLayout,
    /// What the texture shows now: the scene and camera it was last rendered with.
    shown: Option<(crate::render::Scene, Camera)>,
}

/// Side of the window's shadow map on a software rasteriser, texels: about one texel per pixel
/// of the view, where the files' 1024 would cost a third of the frame to clear and fill.
const SOFTWARE_SHADOW_SIZE: u32 = 512;

/// Colour format of the viewport texture (egui samples native textures as Rgba8Unorm).
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

impl Viewport {
    /// On eframe's device.
    pub fn new(rs: &eframe::egui_wgpu::RenderState) -> Self {
        let gpu = Gpu::shared(rs.adapter.clone(), rs.device.clone(), rs.queue.clone());
        // 2× MSAA keeps a software rasteriser above 20 frames/s; files use 4×.
        let samples = crate::render::gpu::supported_samples(&gpu.adapter, FORMAT, 2);
        let software = gpu.adapter.get_info().device_type == wgpu::DeviceType::Cpu;
        let shadow_size = if software {
            SOFTWARE_SHADOW_SIZE
        } else {
            crate::render::renderer::SHADOW_SIZE
        };
        let renderer = Renderer::with_shadow_map(&gpu.device, FORMAT, samples, shadow_size);
        Self {
            gpu,
            renderer,
            target: None,
            blit_layout: super::view_blit::install(rs),
            shown: None,
        }
    }

    /// Whether the adapter is a software rasteriser (lavapipe, llvmpipe).
    pub fn is_software(&self) -> bool {
        self.gpu.adapter.get_info().device_type == wgpu::DeviceType::Cpu
    }

    /// Another handle on the window's device (for the recorder's offscreen frames).
    pub fn shared_gpu(&self) -> Gpu {
        Gpu::shared(
            self.gpu.adapter.clone(),
            self.gpu.device.clone(),
            self.gpu.queue.clone(),
        )
    }

    /// Size of the view's texture, px (once it has been drawn).
    pub fn view_px(&self) -> Option<(u32, u32)> {
        self.target.as_ref().map(|(t, _)| (t.width, t.height))
    }

    /// Adapter description.
    pub fn adapter_name(&self) -> String {
        self.gpu.adapter_name()
    }

    /// The adapter's own name only, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub fn adapter_short_name(&self) -> String {
        self.gpu.adapter.get_info().name
    }

    /// Draws `scene` into the available space and handles camera input; frames the camera
    /// on the scene's framing box when `framing` asks for it.
    pub fn ui(&mut self, ui: &mut Ui, scene: &Scene, camera: &mut Camera, framing: &mut Framing) {
        let size = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        let (w, h) = (
            ((size.x * ppp) as u32).clamp(16, 4096),
            ((size.y * ppp) as u32).clamp(16, 4096),
        );
        if self
            .target
            .as_ref()
            .is_none_or(|(t, _)| t.width != w || t.height != h)
        {
            let target =
                OffscreenTarget::with_format(&self.gpu, w, h, self.renderer.sample_count, FORMAT);
            let binding =
                super::view_blit::bind_texture(&self.gpu.device, &self.blit_layout, &target.view);
            self.target = Some((target, binding));
            self.shown = None;
            framing.pending |= framing.auto;
        }
        let Some((target, binding)) = &self.target else {
            return;
        };
        if framing.pending {
            if let Some((lo, hi)) = scene.framing_box() {
                *camera = camera.framing(lo, hi, w as f32 / h as f32);
            }
            framing.pending = false;
        }
        // Playing slowly, or paused, most frames show the snapshot the texture already holds.
        let unchanged = self
            .shown
            .as_ref()
            .is_some_and(|(s, c)| s == scene && c == camera);
        if !unchanged {
            self.renderer.render(
                &self.gpu.device,
                &self.gpu.queue,
                scene,
                camera,
                &target.target(),
            );
            self.shown = Some((scene.clone(), *camera));
        }
        let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
        ui.painter()
            .add(eframe::egui_wgpu::Callback::new_paint_callback(
                rect,
                super::view_blit::ViewBlit(binding.clone()),
            ));
        let delta = response.drag_delta();
        if response.dragged() && delta != egui::Vec2::ZERO {
            framing.auto = false;
        }
        if response.dragged_by(egui::PointerButton::Primary) {
            camera.orbit(-delta.x * 0.01, delta.y * 0.01);
        } else if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
        {
            camera.pan(delta.x / size.y.max(1.0), delta.y / size.y.max(1.0));
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                framing.auto = false;
                camera.zoom((scroll * 0.003).exp());
            }
        }
        if response.double_clicked() {
            let preset = if camera.projection == crate::render::camera::Projection::Orthographic {
                CameraPreset::Front
            } else {
                CameraPreset::Perspective
            };
            *camera = Camera::preset(preset);
            framing.request();
        }
        // HUD line over the image: a label (assistive technology reads the run's time, voltage
        // and angle), wrapped to the view's width, which does not take the camera's drags.
        let hud = scene.hud.join("   ");
        let area = response.rect.shrink2(egui::vec2(8.0, 6.0));
        ui.scope_builder(egui::UiBuilder::new().max_rect(area), |ui| {
            ui.add(
                egui::Label::new(
                    egui::RichText::new(hud)
                        .font(egui::FontId::monospace(13.0))
                        .color(egui::Color32::from_rgb(20, 22, 28)),
                )
                .wrap()
                .selectable(false),
            );
        });
    }
}
