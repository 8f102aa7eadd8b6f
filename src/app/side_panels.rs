//! The window's two side columns: the controls with the analysis sections on the left, the
//! linked plots on the right.

use egui::Color32;

use crate::i18n::{tr, tr_args};

use super::{LabApp, MainView, export, hysteresis_panel, panels, plot_style, plots, run_view};

/// A side panel's frame without its fill: the clear colour is the background.
pub(super) fn clear_frame(style: &egui::Style) -> egui::Frame {
    egui::Frame::side_top_panel(style).fill(Color32::TRANSPARENT)
}

/// Below this width (points: a 1280-pixel window at zoom 1.5 is 853) the plots leave their
/// column for a tab beside the 3D view: three columns would leave the view too narrow for its
/// HUD line.
pub(super) const NARROW_WINDOW_PT: f32 = 1000.0;

/// Names a panel's content for assistive technology (a region of that name) and states what
/// of it is visible (its clip rectangle, the node's bounds, points like egui's own): a text
/// reaching past it is cut.
pub(super) fn name_pane(ui: &egui::Ui, name: &str) {
    let visible = ui.clip_rect();
    ui.ctx().accesskit_node_builder(ui.unique_id(), |node| {
        node.set_role(egui::accesskit::Role::Region);
        node.set_label(name);
        node.set_bounds(egui::accesskit::Rect {
            x0: f64::from(visible.min.x),
            y0: f64::from(visible.min.y),
            x1: f64::from(visible.max.x),
            y1: f64::from(visible.max.y),
        });
    });
}

impl LabApp {
    /// The context line under the title: what drives the flap against which mode, and the
    /// regime; a polite live region, so assistive technology reads it out when it changes.
    fn context_line(&self, ui: &mut egui::Ui) {
        let text = match &self.state.analogue {
            Ok(_) if self.lessons.awaiting_prediction() => tr("context-after-prediction"),
            Ok(a) => a.context_line(&crate::excitation::Excitation::from_params(
                &self.state.preset.excitation,
            )),
            Err(e) => tr_args("no-flap-mode", &[("reason", e.to_string())]),
        };
        let line = ui.label(egui::RichText::new(text).strong());
        ui.ctx().accesskit_node_builder(line.id, |node| {
            node.set_live(egui::accesskit::Live::Polite);
        });
    }

    /// The left column: controls and the analysis sections.
    pub(super) fn controls_panel(
        &mut self,
        ui: &mut egui::Ui,
        ctx: &egui::Context,
        run: &run_view::RunView,
    ) {
        // A third of a narrow window at most, so that the 3D view keeps the rest.
        let width = ctx.content_rect().width();
        egui::Panel::left("controls")
            .frame(clear_frame(ui.style()))
            .default_size(330.0_f32.min(0.38 * width))
            .size_range(200.0..=(0.45 * width).max(200.0))
            .show(ui, |ui| {
                name_pane(ui, &tr("region-controls"));
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.heading(tr("app-title"));
                    self.context_line(ui);
                    egui::CollapsingHeader::new(tr("section-lessons"))
                        .default_open(
                            self.options.lesson.is_some() || self.options.opens("lessons"),
                        )
                        .show(ui, |ui| {
                            let done = run.complete_for(&self.state.preset);
                            self.lessons.ui(ui, &mut self.state, &run.rows, done);
                        });
                    self.state.hide_answers = self.lessons.awaiting_prediction();
                    egui::CollapsingHeader::new(tr("section-scene"))
                        .default_open(self.options.opens("scene"))
                        .show(ui, |ui| {
                            self.scene.ui(ui, &mut self.state, &mut self.lessons)
                        });
                    panels::controls_ui(ui, &mut self.state);
                    egui::CollapsingHeader::new(tr("section-compare"))
                        .default_open(self.options.opens("compare"))
                        .show(ui, |ui| {
                            let done = run.complete_for(&self.state.preset);
                            self.compare.ui(ui, &mut self.state, &run.rows, done);
                        });
                    ui.horizontal(|ui| {
                        ui.label(tr("response-in-main"));
                        if ui
                            .selectable_label(
                                self.main_view == MainView::FrequencyResponse,
                                tr("response-show"),
                            )
                            .clicked()
                        {
                            self.main_view = MainView::FrequencyResponse;
                        }
                    });
                    egui::CollapsingHeader::new(tr("section-control"))
                        .default_open(self.options.opens("control"))
                        .show(ui, |ui| {
                            self.control.ui(ui, &mut self.state);
                            ui.separator();
                            self.control_loop.ui(ui, &mut self.state);
                        });
                    egui::CollapsingHeader::new(tr("section-hysteresis"))
                        .default_open(self.options.opens("hysteresis"))
                        .show(ui, |ui| {
                            let t = self.state.playback.time_s;
                            hysteresis_panel::hysteresis_ui(ui, &mut self.state, &run.rows, t);
                        });
                    egui::CollapsingHeader::new(tr("section-modes"))
                        .default_open(self.options.opens("modes"))
                        .show(ui, |ui| self.modes.ui(ui, &self.state.preset));
                    egui::CollapsingHeader::new(tr("section-measured"))
                        .default_open(self.options.opens("measured"))
                        .show(ui, |ui| {
                            let t: Vec<f64> = run.rows.iter().map(|r| r.t).collect();
                            let y: Vec<f64> = run.rows.iter().map(|r| r.flap_deg).collect();
                            panels::measured_ui(ui, &mut self.state, &t, &y);
                            if self.state.measured.is_some() {
                                ui.separator();
                                self.fit.ui(ui, &mut self.state);
                            }
                        });
                    egui::CollapsingHeader::new(tr("section-study"))
                        .default_open(self.options.opens("study"))
                        .show(ui, |ui| self.study.ui(ui));
                    egui::CollapsingHeader::new(tr("section-view"))
                        .default_open(self.options.opens("view"))
                        .show(ui, |ui| self.view_ui(ui));
                    egui::CollapsingHeader::new(tr("section-performance"))
                        .default_open(self.options.opens("performance"))
                        .show(ui, |ui| self.performance_ui(ui));
                    ui.horizontal_wrapped(|ui| {
                        export::csv_ui(
                            ui,
                            &mut self.csv_style,
                            &mut self.state,
                            self.lessons.current,
                            run,
                        );
                        if ui
                            .button(tr("button-screenshot"))
                            .on_hover_text("Ctrl+P")
                            .clicked()
                        {
                            self.request_screenshot(ctx);
                        }
                    });
                });
            });
    }

    /// The right column: the linked plots with the analytic overlay and a measurement.
    pub(super) fn plots_panel(&mut self, ui: &mut egui::Ui, run: &run_view::RunView) {
        egui::Panel::right("plots")
            .frame(clear_frame(ui.style()))
            .default_size(420.0)
            .show(ui, |ui| {
                name_pane(ui, &tr("region-plots"));
                self.plots_ui(ui, run);
            });
    }

    /// The linked plots (in their column, or in the central tab of a narrow window).
    pub(super) fn plots_ui(&mut self, ui: &mut egui::Ui, run: &run_view::RunView) {
        let analytic = self
            .overlay
            .points(
                &self.state.preset,
                self.state.analogue.as_ref().ok(),
                self.state.analytic_damping_share,
                run.duration_s.max(1.0),
                run.equilibrium_deg,
            )
            .to_vec();
        ui.checkbox(&mut self.state.decompose, tr("decompose"));
        // While a lesson waits for its prediction the curves would give the answer away.
        if self.lessons.awaiting_prediction() {
            ui.label(egui::RichText::new(tr("plots-after-prediction")).weak());
            return;
        }
        let h = ((ui.available_height() - 30.0) / 3.0).max(80.0);
        let parts = self.state.decompose.then(|| self.overlay.parts());
        let measured: Option<Vec<[f64; 2]>> = self.state.measured.as_ref().map(|(_, m)| {
            m.t_s
                .iter()
                .zip(&m.angle_deg)
                .map(|(t, a)| [t + self.state.measured_offset_s, *a])
                .collect()
        });
        let pinned = self.compare.pinned.as_ref();
        if let Some(b) = pinned {
            ui.label(
                egui::RichText::new(format!("dashed: B = {}", b.label()))
                    .color(plot_style::GHOST_COLOR),
            );
        }
        plots::plots_ui(
            ui,
            &run.rows,
            pinned.map(|b| b.rows.as_slice()),
            &analytic,
            parts,
            measured.as_deref(),
            self.state.playback.time_s,
            h,
            crate::model::Derived::new(&self.state.preset)
                .first_active()
                .map_or(f64::NAN, |e| e.stroke_per_volt_m_per_v * 1e6),
            &tr(if self.state.preset.control.is_active() {
                "plot-setpoint"
            } else {
                "plot-analytic"
            }),
        );
    }
}
