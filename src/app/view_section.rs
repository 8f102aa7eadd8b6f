//! The *View* section: the look (standard or projector) and the zoom, kept for the next start;
//! the camera presets, what a clip records and where, the 3D view's overlays.

use super::panels::slider_keys::keyed_slider;
use super::{LabApp, recorder, theme};
use crate::i18n::{num, tr, tr_args};
use crate::render::{Camera, CameraPreset};
use crate::view::LayerColoring;

impl LabApp {
    /// The *View* section's controls.
    pub(super) fn view_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label(tr("view-look"));
            let before = self.settings.look;
            ui.selectable_value(
                &mut self.settings.look,
                theme::Look::Standard,
                tr("view-look-standard"),
            );
            ui.selectable_value(
                &mut self.settings.look,
                theme::Look::Projector,
                tr("view-look-projector"),
            )
            .on_hover_text(tr("view-look-projector-hover"));
            if self.settings.look != before {
                theme::apply(ui.ctx(), self.settings.look);
                self.save_settings();
            }
            ui.label(tr_args(
                "view-zoom",
                &[("percent", num(100.0 * f64::from(self.settings.zoom), 0))],
            ));
        });
        ui.horizontal(|ui| {
            if ui.button(tr("view-front")).clicked() {
                self.state.camera = Camera::preset(CameraPreset::Front);
                self.state.framing.request();
            }
            if ui.button(tr("view-perspective")).clicked() {
                self.state.camera = Camera::preset(CameraPreset::Perspective);
                self.state.framing.request();
            }
        });
        ui.horizontal(|ui| {
            ui.label(tr("view-record"));
            ui.selectable_value(
                &mut self.clip_source,
                recorder::ClipSource::View,
                tr("view-record-view"),
            )
            .on_hover_text(tr("view-record-view-hover"));
            ui.selectable_value(
                &mut self.clip_source,
                recorder::ClipSource::Window,
                tr("view-record-window"),
            )
            .on_hover_text(tr("view-record-window-hover"));
        });
        ui.horizontal(|ui| {
            ui.label(tr("view-clip-file"));
            ui.add(
                egui::TextEdit::singleline(&mut self.clip_path)
                    .hint_text("acmlab-clip-….mp4 / .gif")
                    .desired_width(180.0),
            );
        });
        let o = &mut self.state.overlays;
        ui.checkbox(&mut o.springs, tr("view-springs"));
        ui.checkbox(&mut o.trace, tr("view-trace"));
        ui.horizontal(|ui| {
            ui.label(tr("view-mfc-colour"));
            ui.selectable_value(
                &mut o.layer_coloring,
                LayerColoring::Material,
                tr("view-colour-material"),
            );
            ui.selectable_value(
                &mut o.layer_coloring,
                LayerColoring::Voltage,
                tr("view-colour-voltage"),
            );
            ui.selectable_value(
                &mut o.layer_coloring,
                LayerColoring::Strain,
                tr("view-colour-strain"),
            );
        });
        keyed_slider(
            ui,
            &mut o.exaggeration,
            1.0..=2000.0,
            true,
            tr("view-exaggeration"),
            "",
            |s| s,
        );
        keyed_slider(
            ui,
            &mut self.state.analytic_damping_share,
            0.0..=1.0,
            false,
            tr("view-damping-share"),
            "",
            |s| s,
        );
    }

    /// Writes the look and the zoom for the next start (the status bar says if it cannot).
    pub(super) fn save_settings(&mut self) {
        if let Some(path) = &self.settings_path
            && let Err(e) = self.settings.save(path)
        {
            self.state.message = Some((
                tr_args("view-settings-error", &[("reason", e.to_string())]),
                true,
            ));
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
