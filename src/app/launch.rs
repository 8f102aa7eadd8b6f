//! Opening the window: the display check and eframe's options.

use super::{GuiOptions, LabApp};
use crate::model::Preset;

/// Whether a display is available for a window.
pub fn display_available() -> bool {
    ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()))
}

/// Opens the window and runs until it is closed.
pub fn run(preset: Preset, options: GuiOptions) -> Result<(), String> {
    let native = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("acmlab — active compliant mechanism lab")
            .with_drag_and_drop(true),
        multisampling: 1,
        depth_buffer: 0,
        // Dithering costs a noise function per pixel of the whole window on a software rasteriser.
        dithering: false,
        wgpu_options: eframe::egui_wgpu::WgpuConfiguration {
            // No vsync: on a software rasteriser the FIFO pacing alone capped the window at 10 frames/s.
            surface: eframe::egui_wgpu::SurfaceConfig {
                present_mode: wgpu::PresentMode::AutoNoVsync,
                desired_maximum_frame_latency: Some(2),
            },
            ..Default::default()
        },
        ..Default::default()
    };
    eframe::run_native(
        "acmlab",
        native,
        Box::new(move |cc| Ok(Box::new(LabApp::new(cc, preset, options)))),
    )
    .map_err(|e| e.to_string())
}
