//! The frequency-response panel: a sweep of the multibody model on a background thread, its
//! points appearing as they are computed, beside the analytic 1-DOF amplitude.

use crate::i18n::{tr, tr_args};
use std::sync::{Arc, Mutex};

use egui::Ui;
use egui_plot::{Legend, Line, PlotPoints, Points, VLine};

use super::plot_style::lab_plot;

use crate::model::Preset;
use crate::sweep::{SweepPoint, log_frequencies, sweep};

/// Settings and results of the sweep panel.
pub struct SweepPanel {
    from_hz: f64,
    to_hz: f64,
    points: usize,
    results: Arc<Mutex<Vec<SweepPoint>>>,
    running: Arc<Mutex<bool>>,
    /// Set to stop a running sweep after the point it is simulating.
    cancel: Arc<std::sync::atomic::AtomicBool>,
    /// Bode curves of the linear model for a preset: (f Hz, amplitude °, lag °) at the
    /// operating point and at the start.
    bode: Option<(Preset, BodeCurves)>,
    /// Where the simulated points were drawn last frame (screen position, frequency Hz), for
    /// clicking one.
    drawn_points: Vec<(egui::Pos2, f64)>,
}

/// How close a click must be to a simulated point to run its frequency, points.
const CLICK_RADIUS: f32 = 12.0;

/// (f Hz, amplitude °, lag °) at the operating point, then at the start (0 V).
type BodeCurves = (Vec<[f64; 3]>, Vec<[f64; 3]>);

fn bode_curves(preset: &Preset) -> BodeCurves {
    let frequencies = log_frequencies(0.05, 50.0, 200);
    let half = 0.5 * preset.excitation.voltage_amplitude_v;
    let curve = |held: f64| -> Vec<[f64; 3]> {
        match crate::sim::LinearModel::condensed(preset, held) {
            Ok(lin) => frequencies
                .iter()
                .map(|&f| {
                    let (a, lag) = crate::sweep::linear_response(&lin, f, half);
                    [f, a, lag]
                })
                .collect(),
            Err(_) => Vec::new(),
        }
    };
    let mean = crate::excitation::Excitation::from_params(&preset.excitation).mean_voltage_v();
    (curve(mean), curve(0.0))
}

/// The frequencies the axis is labelled at, Hz (a 1-2-5 sequence).
const TICKS_HZ: [f64; 13] = [
    0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0,
];

/// A plot whose x axis is log10 f, labelled and gridded in Hz.
fn hz_axis(plot: egui_plot::Plot<'static>) -> egui_plot::Plot<'static> {
    plot.x_axis_label(tr("sweep-axis"))
        .x_grid_spacer(|input| {
            let (lo, hi) = input.bounds;
            TICKS_HZ
                .iter()
                .map(|f| f.log10())
                .filter(|x| (lo..=hi).contains(x))
                .map(|value| egui_plot::GridMark {
                    value,
                    step_size: 1.0,
                })
                .collect()
        })
        .x_axis_formatter(|mark, _| {
            let f = 10f64.powf(mark.value);
            if f >= 1.0 {
                format!("{f:.0}")
            } else {
                format!("{f:.2}").trim_end_matches('0').to_string()
            }
        })
}

/// The regimes against the operating-point flap mode `f0_hz` shaded (under-critical below f0,
/// the amplified over-critical band up to √2·f0), and the run's excitation `current_hz`.
fn regions(p: &mut egui_plot::PlotUi<'_>, f0_hz: f64, current_hz: f64) {
    if f0_hz.is_finite() && f0_hz > 0.0 {
        let (f0, f1) = (f0_hz.log10(), (f0_hz * std::f64::consts::SQRT_2).log10());
        p.span(
            egui_plot::Span::new(tr("sweep-under"), -3.0..=f0)
                .fill(egui::Color32::from_rgba_unmultiplied(80, 160, 255, 18)),
        );
        p.span(
            egui_plot::Span::new(tr("sweep-amplified-band"), f0..=f1)
                .fill(egui::Color32::from_rgba_unmultiplied(255, 170, 60, 24)),
        );
        p.vline(VLine::new(tr("sweep-f0"), f0));
        p.vline(VLine::new("√2·f0", f1));
    }
    if current_hz.is_finite() && current_hz > 0.0 {
        p.vline(
            VLine::new(tr("sweep-this-run"), current_hz.log10())
                .color(egui::Color32::WHITE)
                .width(2.0),
        );
    }
}

impl Default for SweepPanel {
    fn default() -> Self {
        Self {
            from_hz: 0.2,
            to_hz: 10.0,
            points: 16,
            results: Arc::default(),
            running: Arc::default(),
            cancel: Arc::default(),
            bode: None,
            drawn_points: Vec::new(),
        }
    }
}

impl SweepPanel {
    /// Where the simulated points were drawn in the last frame: (screen position, frequency Hz).
    pub fn drawn_points(&self) -> &[(egui::Pos2, f64)] {
        &self.drawn_points
    }

    /// Whether a sweep is running.
    pub fn is_running(&self) -> bool {
        self.running.lock().map(|r| *r).unwrap_or(false)
    }

    /// The simulated points so far.
    pub fn results(&self) -> Vec<SweepPoint> {
        self.results.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// Sets the sweep's range and number of points.
    pub fn set_range(&mut self, from_hz: f64, to_hz: f64, points: usize) {
        (self.from_hz, self.to_hz, self.points) = (from_hz, to_hz, points);
    }

    /// Controls, progress and the plots (amplitude `height` points tall, the phase 0.6 of it)
    /// on a logarithmic frequency axis labelled in Hz. `f0_hz` is the analogue's flap mode
    /// at the operating point (the under-critical region below it and √2·f0 are shaded),
    /// `current_hz` the run's excitation (marked). Returns the frequency of a simulated point
    /// the user clicked, Hz: the caller runs it.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        preset: &Preset,
        f0_hz: f64,
        current_hz: f64,
        height: f32,
    ) -> Option<f64> {
        let running = self.running.lock().map(|r| *r).unwrap_or(false);
        ui.horizontal_wrapped(|ui| {
            ui.add(crate::app::panels::slider_keys::localized_drag(
                egui::DragValue::new(&mut self.from_hz)
                    .range(0.05..=50.0)
                    .speed(0.01)
                    .prefix(format!("{} ", tr("sweep-from")))
                    .suffix(" Hz"),
            ));
            ui.add(crate::app::panels::slider_keys::localized_drag(
                egui::DragValue::new(&mut self.to_hz)
                    .range(0.1..=100.0)
                    .speed(0.1)
                    .prefix(format!("{} ", tr("sweep-to")))
                    .suffix(" Hz"),
            ));
            ui.add(
                egui::DragValue::new(&mut self.points)
                    .range(2..=60)
                    .prefix(format!("{} ", tr("sweep-points"))),
            );
            if ui
                .add_enabled(
                    !running && self.to_hz > self.from_hz,
                    egui::Button::new(tr("sweep-run")),
                )
                .clicked()
            {
                self.start(preset, ui.ctx().clone());
            }
            if running && ui.button(tr("sweep-cancel")).clicked() {
                self.cancel
                    .store(true, std::sync::atomic::Ordering::Relaxed);
            }
        });
        let results = self.results.lock().map(|r| r.clone()).unwrap_or_default();
        if running {
            ui.label(tr_args(
                "sweep-progress",
                &[
                    ("done", results.len().to_string()),
                    ("of", self.points.to_string()),
                ],
            ));
        }
        let log = |f: f64| f.log10();
        if self.bode.as_ref().is_none_or(|(p, _)| p != preset) {
            self.bode = Some((preset.clone(), bode_curves(preset)));
        }
        let (bode_op, bode_start) = self
            .bode
            .as_ref()
            .map(|(_, b)| b.clone())
            .unwrap_or_default();
        let bode_line = |name: &str, c: &[[f64; 3]], k: usize| {
            Line::new(
                name.to_string(),
                PlotPoints::from(c.iter().map(|p| [log(p[0]), p[k]]).collect::<Vec<_>>()),
            )
        };
        let f0 = f0_hz;
        let shown = hz_axis(lab_plot("sweep", height))
            .legend(Legend::default())
            .y_axis_label(tr("sweep-amplitude-axis"))
            .show(ui, |p| {
                p.points(
                    Points::new(
                        tr("sweep-simulated-amplitude"),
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
                    tr("plot-analytic"),
                    PlotPoints::from(
                        results
                            .iter()
                            .map(|q| [log(q.frequency_hz), q.analytic_amplitude_deg])
                            .collect::<Vec<_>>(),
                    ),
                ));
                p.line(Line::new(
                    tr("sweep-mean-opening"),
                    PlotPoints::from(
                        results
                            .iter()
                            .map(|q| [log(q.frequency_hz), q.mean_deg])
                            .collect::<Vec<_>>(),
                    ),
                ));
                p.line(bode_line(&tr("sweep-linear-operating"), &bode_op, 1));
                p.line(bode_line(&tr("sweep-linear-start"), &bode_start, 1));
                regions(p, f0, current_hz);
            });
        self.drawn_points = results
            .iter()
            .map(|q| {
                let at = egui_plot::PlotPoint::new(log(q.frequency_hz), q.amplitude_deg);
                (shown.transform.position_from_point(&at), q.frequency_hz)
            })
            .collect();
        let mut clicked = None;
        if shown.response.clicked()
            && let Some(pos) = shown.response.interact_pointer_pos()
        {
            clicked = self
                .drawn_points
                .iter()
                .map(|(p, f)| (p.distance(pos), *f))
                .filter(|(d, _)| *d <= CLICK_RADIUS)
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, f)| f);
        }
        if !results.is_empty() {
            ui.label(egui::RichText::new(tr("sweep-click")).small().weak());
        }
        hz_axis(lab_plot("sweep-phase", 0.6 * height))
            .legend(Legend::default().position(egui_plot::Corner::RightBottom))
            .y_axis_label(tr("sweep-lag-axis"))
            .show(ui, |p| {
                p.points(
                    Points::new(
                        tr("sweep-simulated-lag"),
                        PlotPoints::from(
                            results
                                .iter()
                                .map(|q| [log(q.frequency_hz), q.phase_lag_deg])
                                .collect::<Vec<_>>(),
                        ),
                    )
                    .radius(3.0),
                );
                p.line(bode_line(&tr("sweep-linear-operating"), &bode_op, 2));
                p.line(bode_line(&tr("sweep-linear-start"), &bode_start, 2));
                regions(p, f0, current_hz);
            });
        clicked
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
        let cancel = self.cancel.clone();
        cancel.store(false, std::sync::atomic::Ordering::Relaxed);
        std::thread::spawn(move || {
            for f in frequencies {
                if cancel.load(std::sync::atomic::Ordering::Relaxed) {
                    break;
                }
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
