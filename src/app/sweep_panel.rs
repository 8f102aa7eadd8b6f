//! The frequency-response panel: a sweep of the multibody model on a background thread, its
//! points appearing as they are computed, beside the analytic 1-DOF amplitude.

use std::sync::{Arc, Mutex};

use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, Points, VLine};

use crate::model::Preset;
use crate::sweep::{SweepPoint, log_frequencies, sweep};

/// Settings and results of the sweep panel.
pub struct SweepPanel {
    from_hz: f64,
    to_hz: f64,
    points: usize,
    results: Arc<Mutex<Vec<SweepPoint>>>,
    running: Arc<Mutex<bool>>,
}

impl Default for SweepPanel {
    fn default() -> Self {
        Self {
            from_hz: 0.2,
            to_hz: 10.0,
            points: 16,
            results: Arc::default(),
            running: Arc::default(),
        }
    }
}

impl SweepPanel {
    /// Controls, progress and the plot (log frequency axis).
    pub fn ui(&mut self, ui: &mut Ui, preset: &Preset) {
        let running = self.running.lock().map(|r| *r).unwrap_or(false);
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut self.from_hz)
                    .range(0.05..=50.0)
                    .speed(0.01)
                    .prefix("from ")
                    .suffix(" Hz"),
            );
            ui.add(
                egui::DragValue::new(&mut self.to_hz)
                    .range(0.1..=100.0)
                    .speed(0.1)
                    .prefix("to ")
                    .suffix(" Hz"),
            );
            ui.add(
                egui::DragValue::new(&mut self.points)
                    .range(2..=60)
                    .prefix("points "),
            );
            if ui
                .add_enabled(
                    !running && self.to_hz > self.from_hz,
                    egui::Button::new("Run sweep"),
                )
                .clicked()
            {
                self.start(preset, ui.ctx().clone());
            }
        });
        let results = self.results.lock().map(|r| r.clone()).unwrap_or_default();
        if running {
            ui.label(format!(
                "simulating… {} of {} frequencies",
                results.len(),
                self.points
            ));
        }
        let log = |f: f64| f.log10();
        let f0 = crate::sim::FlapAnalogue::of(preset).map_or(f64::NAN, |a| a.natural_frequency_hz);
        Plot::new("sweep")
            .height(150.0)
            .legend(Legend::default())
            .x_axis_label("log10 f, Hz")
            .y_axis_label("±°")
            .show(ui, |p| {
                p.points(
                    Points::new(
                        "simulated amplitude",
                        PlotPoints::from(
                            results
                                .iter()
                                .map(|q| [log(q.frequency_hz), q.amplitude_deg])
                                .collect::<Vec<_>>(),
                        ),
                    )
                    .radius(3.0),
                );
                p.line(Line::new(
                    "analytic 1-DOF",
                    PlotPoints::from(
                        results
                            .iter()
                            .map(|q| [log(q.frequency_hz), q.analytic_amplitude_deg])
                            .collect::<Vec<_>>(),
                    ),
                ));
                p.line(Line::new(
                    "mean opening",
                    PlotPoints::from(
                        results
                            .iter()
                            .map(|q| [log(q.frequency_hz), q.mean_deg])
                            .collect::<Vec<_>>(),
                    ),
                ));
                p.vline(VLine::new("f0", log(f0)));
                p.vline(VLine::new("√2·f0", log(f0 * std::f64::consts::SQRT_2)));
            });
    }

    fn start(&mut self, preset: &Preset, ctx: egui::Context) {
        let frequencies = log_frequencies(self.from_hz, self.to_hz, self.points);
        let results = self.results.clone();
        let running = self.running.clone();
        if let Ok(mut r) = results.lock() {
            r.clear();
        }
        if let Ok(mut r) = running.lock() {
            *r = true;
        }
        let preset = preset.clone();
        std::thread::spawn(move || {
            for f in frequencies {
                // One point at a time so the plot fills progressively; the simulation worker keeps the other core.
                if let Ok(mut points) = sweep(&preset, &[f], 0.0, 1, &|_| {})
                    && let Ok(mut r) = results.lock()
                {
                    r.append(&mut points);
                }
                ctx.request_repaint();
            }
            if let Ok(mut r) = running.lock() {
                *r = false;
            }
            ctx.request_repaint();
        });
    }
}
