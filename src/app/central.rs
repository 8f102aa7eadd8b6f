//! The main area: the 3D view (the run, or an animated mode) or the frequency-response tab.

use egui::{Color32, RichText};

use super::run_view::RunView;
use super::{LabApp, MainView};
use crate::sim::Snapshot;

impl LabApp {
    /// The central panel with its tab row. `mode_animation`: a mode being animated (its
    /// snapshot and the line that states its exaggeration), shown instead of the run.
    pub(super) fn central_ui(
        &mut self,
        ui: &mut egui::Ui,
        run: &RunView,
        mode_animation: Option<&(Snapshot, String)>,
    ) {
        let (snap, rows, error) = (&run.snapshot, &run.rows, &run.error);
        egui::CentralPanel::default()
            .frame(egui::Frame::central_panel(ui.style()).fill(Color32::TRANSPARENT))
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.selectable_value(&mut self.main_view, MainView::Mechanism, "3D view");
                    ui.selectable_value(
                        &mut self.main_view,
                        MainView::FrequencyResponse,
                        "Frequency response",
                    );
                });
                if self.main_view == MainView::FrequencyResponse {
                    let f0 = self
                        .state
                        .analogue
                        .as_ref()
                        .map_or(f64::NAN, |a| a.natural_frequency_hz);
                    let current = self.state.preset.excitation.frequency_hz;
                    let height = ((ui.available_height() - 120.0) / 1.6).max(120.0);
                    if let Some(f) = self.sweep.ui(ui, &self.state.preset, f0, current, height) {
                        self.state.set_frequency(f);
                    }
                    return;
                }
                match (&mut self.viewport, &snap) {
                    (Some(v), _) if mode_animation.is_some() => {
                        if let Some((mode_snap, text)) = mode_animation {
                            ui.label(RichText::new(text).strong());
                            v.ui(
                                ui,
                                &self.state.preset,
                                &self.layout,
                                mode_snap,
                                &[],
                                &mut self.state.camera,
                                &self.state.overlays,
                            );
                        }
                    }
                    (Some(v), Some(snap)) => {
                        // The rows up to the playback time (found by time: their spacing follows
                        // the time step), the last 200 of them.
                        let t = self.state.playback.time_s;
                        let i = rows.partition_point(|r| r.t <= t).saturating_sub(1);
                        let trace: Vec<f64> = rows
                            [i.saturating_sub(200).min(rows.len())..(i + 1).min(rows.len())]
                            .iter()
                            .map(|r| r.flap_deg.to_radians())
                            .collect();
                        v.ui(
                            ui,
                            &self.state.preset,
                            &self.layout,
                            snap,
                            &trace,
                            &mut self.state.camera,
                            &self.state.overlays,
                        );
                    }
                    (None, _) => {
                        ui.label("no wgpu renderer");
                    }
                    (_, None) => {
                        ui.label(
                            error
                                .clone()
                                .unwrap_or_else(|| "starting the simulation…".into()),
                        );
                    }
                }
            });
    }
}
