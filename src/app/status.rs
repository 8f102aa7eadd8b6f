//! The status bar (times, speeds, the adapter, the damping meter, messages) and the
//! "Performance" section (where a frame's time goes).

use egui::{Color32, RichText};

use super::LabApp;
use super::run_view::RunView;
use super::side_panels::clear_frame;
use super::viewport::Viewport;
use crate::i18n::{num, shortest, signed_num, tr, tr_args};

impl LabApp {
    /// The "Performance" section: where a frame's time goes, and why on a software rasteriser.
    pub(super) fn performance_ui(&self, ui: &mut egui::Ui) {
        let b = &self.budget;
        ui.label(tr_args(
            "perf-rate",
            &[
                ("fps", num(self.frame_rate.recent, 0)),
                ("ms", num(b.frame_ms, 1)),
            ],
        ));
        egui::Grid::new("frame budget")
            .num_columns(3)
            .show(ui, |ui| {
                for (name, ms) in b.parts() {
                    ui.label(tr(name));
                    ui.label(format!("{} ms", num(ms, 1)));
                    ui.label(format!("{} %", num(100.0 * ms / b.frame_ms.max(1e-9), 0)));
                    ui.end_row();
                }
            });
        if let Some(floor) = self.frame_rate.floor_fps() {
            ui.label(tr_args(
                "perf-floor",
                &[
                    ("floor", num(floor, 0)),
                    (
                        "ratio",
                        num(self.frame_rate.lab_mean_fps() / floor.max(1e-9), 2),
                    ),
                ],
            ));
        }
        let software = self.viewport.as_ref().is_some_and(Viewport::is_software);
        let adapter = self
            .viewport
            .as_ref()
            .map_or(tr("no-gpu"), |v| v.adapter_name());
        ui.label(tr_args("perf-renders-on", &[("adapter", adapter)]));
        if software {
            ui.label(RichText::new(tr("perf-software")).small());
        }
    }

    /// The status bar: times, speeds, the adapter, the damping meter and messages.
    pub(super) fn status_bar(&mut self, ui: &mut egui::Ui, ctx: &egui::Context, run: &RunView) {
        egui::Panel::bottom("status")
            .frame(clear_frame(ui.style()))
            .show(ui, |ui| {
                super::side_panels::name_pane(ui, &tr("region-status"));
                // Wrapped, not cut, in a narrow window.
                ui.horizontal_wrapped(|ui| {
                    ui.label(tr_args(
                        "status-time",
                        &[
                            ("time", num(self.state.playback.time_s, 3)),
                            ("simulated", num(run.available_s, 2)),
                        ],
                    ));
                    ui.separator();
                    ui.label(tr_args(
                        "status-real-time",
                        &[("factor", num(run.real_time_factor, 0))],
                    ));
                    ui.separator();
                    ui.label(tr_args(
                        "status-frames",
                        &[("fps", num(self.frame_rate.recent, 0))],
                    ));
                    ui.separator();
                    ui.label(tr_args(
                        "status-restart",
                        &[("ms", num(run.latency_s * 1e3, 0))],
                    ));
                    ui.separator();
                    match &self.viewport {
                        Some(v) => {
                            ui.label(v.adapter_short_name())
                                .on_hover_text(v.adapter_name());
                        }
                        None => {
                            ui.label(tr("no-gpu"));
                        }
                    }
                    ui.separator();
                    // The step and the run's own error estimate; the numerical-damping meter of the
                    // flap mode is in its tooltip.
                    let meter = match self.damping_meter.reading(&self.state.preset, ctx) {
                        None => tr("meter-measuring"),
                        Some(Err(e)) => tr_args("meter-error", &[("reason", e.to_string())]),
                        Some(Ok(m)) => tr_args(
                            "meter",
                            &[
                                ("numerical", format!("{:+.1e}", m.numerical())),
                                ("zeta", num(m.zeta_reference, 3)),
                                ("share", signed_num(100.0 * m.share(), 1)),
                                (
                                    "method",
                                    match m.method {
                                        crate::sim::numerical_damping::MeterMethod::DiscreteMap => {
                                            tr_args(
                                                "meter-map",
                                                &[
                                                    ("dt", shortest(m.time_step_s)),
                                                    ("at-step", num(m.zeta_at_step, 5)),
                                                    ("reference", num(m.zeta_reference, 5)),
                                                ],
                                            )
                                        }
                                        crate::sim::numerical_damping::MeterMethod::FreeDecay => {
                                            tr_args(
                                                "meter-decay",
                                                &[
                                                    ("dt", shortest(m.time_step_s)),
                                                    ("at-step", num(m.zeta_at_step, 5)),
                                                    ("reference-dt", shortest(m.reference_step_s)),
                                                    ("reference", num(m.zeta_reference, 5)),
                                                ],
                                            )
                                        }
                                    },
                                ),
                            ],
                        ),
                    };
                    let (text, over) = accuracy_text(run);
                    let hover = format!(
                        "{}\n{meter}",
                        match run.tolerance_deg {
                            Some(t) => tr_args("status-step-chosen", &[("tolerance", shortest(t))]),
                            None => tr("status-step-fixed"),
                        }
                    );
                    if over {
                        ui.label(RichText::new(text).color(Color32::YELLOW))
                            .on_hover_text(hover);
                    } else {
                        ui.label(text).on_hover_text(hover);
                    }
                    if let Some(e) = &run.error {
                        ui.separator();
                        ui.label(RichText::new(e).color(Color32::from_rgb(240, 90, 80)));
                    }
                    if let Some((m, is_err)) = &self.state.message {
                        ui.separator();
                        ui.label(RichText::new(m).color(if *is_err {
                            Color32::from_rgb(240, 90, 80)
                        } else {
                            Color32::LIGHT_GREEN
                        }));
                    }
                });
            });
    }
}

/// The status bar's accuracy label: the step and the run's error estimate, and whether the
/// estimate exceeds the tolerance (or, with a fixed step, the shipped 0.01°).
fn accuracy_text(run: &super::run_view::RunView) -> (String, bool) {
    // To the nanosecond: 1/3 ms reads 0.333333.
    let ms = shortest((run.time_step_s * 1e9).round() / 1e6);
    let dt = match run.error_estimate {
        Some(e) if e.extrapolated => tr_args("status-dt-extrapolated", &[("ms", ms)]),
        _ => tr_args("status-dt", &[("ms", ms)]),
    };
    match run.error_estimate {
        Some(e) => {
            let target = run
                .tolerance_deg
                .unwrap_or(crate::model::DEFAULT_TOLERANCE_DEG);
            (
                tr_args(
                    "status-error",
                    &[
                        ("dt", dt),
                        ("rms", num(e.rms_deg, 4)),
                        ("max", num(e.max_deg, 3)),
                    ],
                ),
                e.rms_deg > target,
            )
        }
        None if run.done => (tr_args("status-no-estimate", &[("dt", dt)]), false),
        None => (tr_args("status-estimating", &[("dt", dt)]), false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_of_a_third_of_a_millisecond_reads_to_the_nanosecond() {
        let run = super::super::run_view::RunView {
            time_step_s: 1.0 / 3000.0,
            error_estimate: Some(crate::run::ErrorEstimate {
                rms_deg: 0.001,
                max_deg: 0.003,
                companion_step_s: 2.0 / 3000.0,
                extrapolated: true,
                rate_per_halving: None,
            }),
            ..Default::default()
        };
        let (text, over) = accuracy_text(&run);
        assert!(text.contains("0.333333 ms"), "{text}");
        assert!(!text.contains("0.3333333"), "{text}");
        assert!(!over, "{text}");
    }
}
