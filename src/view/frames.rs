//! Frames of a run: a GPU, a renderer, a target and the HUD, turning snapshots into images.

use super::mechanism_scene::build_scene;
use super::overlays::Overlays;
use crate::model::Preset;
use crate::render::camera::Camera;
use crate::render::gpu::{Gpu, RenderError};
use crate::render::hud::Hud;
use crate::render::offscreen::OffscreenTarget;
use crate::render::renderer::Renderer;
use crate::render::scene::Scene;
use crate::sim::Snapshot;
use crate::sim::layout::Layout;

/// Renders snapshots of one mechanism to RGBA images of a fixed size.
pub struct FrameRenderer {
    /// The device.
    pub gpu: Gpu,
    renderer: Renderer,
    target: OffscreenTarget,
    hud: Option<Hud>,
}

impl FrameRenderer {
    /// A headless renderer for `width`×`height` frames with up to `msaa` samples.
    pub fn new(width: u32, height: u32, msaa: u32) -> Result<Self, RenderError> {
        let gpu = Gpu::headless()?;
        Ok(Self::with_gpu(gpu, width, height, msaa))
    }

    /// As [`FrameRenderer::new`] on an existing device.
    pub fn with_gpu(gpu: Gpu, width: u32, height: u32, msaa: u32) -> Self {
        let target = OffscreenTarget::new(&gpu, width, height, msaa);
        let renderer = Renderer::new(
            &gpu.device,
            crate::render::offscreen::COLOR_FORMAT,
            target.sample_count,
        );
        Self {
            gpu,
            renderer,
            target,
            hud: Hud::new(),
        }
    }

    /// Samples per pixel actually used.
    pub fn sample_count(&self) -> u32 {
        self.target.sample_count
    }

    /// One frame of `snap` (with the flap trace of earlier angles) and, if `with_hud`, the HUD band.
    #[allow(clippy::too_many_arguments)]
    pub fn frame(
        &mut self,
        preset: &Preset,
        layout: &Layout,
        snap: &Snapshot,
        trace: &[f64],
        camera: &Camera,
        overlays: &Overlays,
        with_hud: bool,
    ) -> Result<image::RgbaImage, RenderError> {
        let scene = build_scene(preset, layout, snap, trace, overlays);
        self.scene_frame(&scene, camera, with_hud)
    }

    /// One frame of a built `scene` (e.g. with a ghost added) and, if `with_hud`, its HUD band.
    pub fn scene_frame(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        with_hud: bool,
    ) -> Result<image::RgbaImage, RenderError> {
        let mut img = self
            .target
            .render_rgba(&self.gpu, &mut self.renderer, scene, camera)?;
        if with_hud && let Some(hud) = &self.hud {
            hud.draw(&mut img, &scene.hud, scene.legend.as_ref());
        }
        Ok(img)
    }

    /// As [`FrameRenderer::frame`] with the HUD band holding `hud_lines` instead of the run's
    /// time, voltage and angle (e.g. a mode's frequency and the exaggeration shown).
    #[allow(clippy::too_many_arguments)]
    pub fn frame_labelled(
        &mut self,
        preset: &Preset,
        layout: &Layout,
        snap: &Snapshot,
        camera: &Camera,
        overlays: &Overlays,
        hud_lines: &[String],
    ) -> Result<image::RgbaImage, RenderError> {
        let scene = build_scene(preset, layout, snap, &[], overlays);
        let mut img = self
            .target
            .render_rgba(&self.gpu, &mut self.renderer, &scene, camera)?;
        if let Some(hud) = &self.hud {
            hud.draw(&mut img, hud_lines, scene.legend.as_ref());
        }
        Ok(img)
    }
}
