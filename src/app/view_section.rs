//! The *View* section: the look (standard or projector) and the zoom, kept for the next start;
//! the camera presets, what a clip records and where, the 3D view's overlays.

use super::panels::slider_keys::keyed_slider;
use super::{LabApp, recorder, theme};
use crate::render::{Camera, CameraPreset};
use crate::view::LayerColoring;

impl LabApp {
    /// The *View* section's controls.
    pub(super) fn view_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label("Look");
            let before = self.settings.look;
            ui.selectable_value(&mut self.settings.look, theme::Look::Standard, "standard");
            ui.selectable_value(&mut self.settings.look, theme::Look::Projector, "projector")
                .on_hover_text("high contrast, larger type, thicker lines: for a projector");
            if self.settings.look != before {
                theme::apply(ui.ctx(), self.settings.look);
                self.save_settings();
            }
            ui.label(format!(
                "zoom {:.0} % (Ctrl +/−/0)",
                100.0 * self.settings.zoom
            ));
        });
        ui.horizontal(|ui| {
            if ui.button("front").clicked() {
                self.state.camera = Camera::preset(CameraPreset::Front);
                self.state.framing.request();
            }
            if ui.button("perspective").clicked() {
                self.state.camera = Camera::preset(CameraPreset::Perspective);
                self.state.framing.request();
            }
        });
        ui.horizontal(|ui| {
            ui.label("Record");
            ui.selectable_value(
                &mut self.clip_source,
                recorder::ClipSource::View,
                "3D view + HUD",
            )
            .on_hover_text("the 3D view with its HUD line, rendered for the clip");
            ui.selectable_value(
                &mut self.clip_source,
                recorder::ClipSource::Window,
                "whole window",
            )
            .on_hover_text("the window as drawn: panels, plots and the 3D view");
        });
        ui.horizontal(|ui| {
            ui.label("clip file");
            ui.add(
                egui::TextEdit::singleline(&mut self.clip_path)
                    .hint_text("acmlab-clip-….mp4 / .gif")
                    .desired_width(180.0),
            );
        });
        let o = &mut self.state.overlays;
        ui.checkbox(&mut o.springs, "springs (coloured by load)");
        ui.checkbox(&mut o.trace, "flap trace");
        ui.horizontal(|ui| {
            ui.label("MFC colour");
            ui.selectable_value(&mut o.layer_coloring, LayerColoring::Material, "material");
            ui.selectable_value(&mut o.layer_coloring, LayerColoring::Voltage, "voltage");
            ui.selectable_value(&mut o.layer_coloring, LayerColoring::Strain, "strain");
        });
        keyed_slider(
            ui,
            &mut o.exaggeration,
            1.0..=2000.0,
            true,
            "x4 exaggeration",
            "",
            |s| s,
        );
        keyed_slider(
            ui,
            &mut self.state.analytic_damping_share,
            0.0..=1.0,
            false,
            "analytic: damping share σ",
            "",
            |s| s,
        );
    }

    /// Writes the look and the zoom for the next start (the status bar says if it cannot).
    pub(super) fn save_settings(&mut self) {
        if let Some(path) = &self.settings_path
            && let Err(e) = self.settings.save(path)
        {
            self.state.message = Some((format!("the window's settings: {e}"), true));
        }
    }

    /// Keeps a zoom changed by Ctrl +/−/0 (egui's own shortcuts) for the next start — once the
    /// zoom the window started with has taken effect, a pass after it was set.
    pub(super) fn keep_zoom(&mut self, ctx: &egui::Context) {
        let zoom = ctx.zoom_factor();
        if !self.zoom_applied {
            self.zoom_applied = (zoom - self.settings.zoom).abs() <= 1e-4;
        } else if (zoom - self.settings.zoom).abs() > 1e-4 {
            self.settings.zoom = zoom;
            self.save_settings();
        }
    }
}
