//! Plots with linked time axes: flap angle with the analytic 1-DOF overlay, the input
//! (voltage, x3, x4), and the energies; the playback time is marked.

use crate::i18n::tr;
use egui::Ui;
use egui_plot::{Legend, Line, PlotUi, VLine};

use super::plot_style::{lab_plot, screen_line, series_color};

use super::worker::PlotRow;
use crate::analytic::Oscillator;
use crate::excitation::Excitation;
use crate::model::{Derived, Preset};
use crate::sim::FlapAnalogue;

/// The analytic 1-DOF flap response of a preset: φ_eq + gain·x4(t), gain from the statics at
/// the mean voltage (degrees per metre of x3). Cached per preset.
#[derive(Default)]
pub struct AnalyticOverlay {
    key: Option<(Preset, u64)>,
    points: Vec<[f64; 2]>,
    parts: [Vec<[f64; 2]>; 3],
}

impl AnalyticOverlay {
    /// The curve for `preset` (whose flap analogue is `analogue`) over `duration_s` with
    /// damping share `share`.
    pub fn points(
        &mut self,
        preset: &Preset,
        analogue: Option<&FlapAnalogue>,
        share: f64,
        duration_s: f64,
        equilibrium_deg: f64,
    ) -> &[[f64; 2]] {
        let key = (preset.clone(), share.to_bits() ^ duration_s.to_bits());
        if self.key.as_ref() != Some(&key) {
            (self.points, self.parts) = match analogue {
                Some(a) => compute(preset, a, share, duration_s, equilibrium_deg),
                None => (Vec::new(), Default::default()),
            };
            self.key = Some(key);
        }
        &self.points
    }

    /// The decomposition of the last computed curve (Eq. 16–17): step part (with the start
    /// angle), forced harmonic and free oscillation, °.
    pub fn parts(&self) -> &[Vec<[f64; 2]>; 3] {
        &self.parts
    }
}

type Curves = (Vec<[f64; 2]>, [Vec<[f64; 2]>; 3]);

fn compute(
    preset: &Preset,
    analogue: &FlapAnalogue,
    share: f64,
    duration_s: f64,
    equilibrium_deg: f64,
) -> Curves {
    // A closed loop: the setpoint, not the open loop's 1-DOF answer to the excitation.
    if preset.control.is_active()
        && let Ok(setpoint) = crate::run::closed_loop::loop_setpoint(preset)
    {
        let setpoint = crate::control::setpoint::Setpoint {
            rest_deg: equilibrium_deg,
            ..setpoint
        };
        let n = (duration_s / 0.01) as usize;
        let total = (0..=n)
            .map(|i| {
                let t = i as f64 * 0.01;
                [t, setpoint.angle_deg(t)]
            })
            .collect();
        return (total, Default::default());
    }
    // The command as the run shapes it (the oscillator is linear: a sum of delayed responses).
    let train = crate::run::shaping::shaped_command(preset)
        .ok()
        .flatten()
        .map(|c| c.train);
    let exc = Excitation::from_params(&preset.excitation).shaped(train);
    let g = Derived::new(preset)
        .first_active()
        .map_or(0.0, |e| e.stroke_per_volt_m_per_v);
    // f0, ζ and the static gain from the flap mode at the run's operating point.
    let gain = analogue.gain_deg_per_m;
    let osc = Oscillator {
        forcing_damping_share: share,
        ..analogue.oscillator()
    };
    let n = (duration_s / 0.01) as usize;
    let mut total = Vec::with_capacity(n + 1);
    let mut parts: [Vec<[f64; 2]>; 3] = Default::default();
    for i in 0..=n {
        let t = i as f64 * 0.01;
        if let Some(d) = osc.decomposition(&exc, g, t) {
            total.push([t, equilibrium_deg + gain * d.total()]);
            parts[0].push([t, equilibrium_deg + gain * d.step]);
            parts[1].push([t, gain * d.harmonic]);
            parts[2].push([t, gain * d.free]);
        }
    }
    (total, parts)
}

fn line(
    p: &PlotUi<'_>,
    name: &str,
    rows: &[PlotRow],
    f: impl Fn(&PlotRow) -> f64,
) -> Line<'static> {
    let points: Vec<[f64; 2]> = rows.iter().map(|r| [r.t, f(r)]).collect();
    screen_line(p, name, &points)
}

/// The pinned run's counterpart of a line: the same name (one legend entry) and colour, dashed.
fn pinned_line(
    p: &PlotUi<'_>,
    name: &str,
    rows: &[PlotRow],
    color: egui::Color32,
    f: impl Fn(&PlotRow) -> f64,
) -> Line<'static> {
    line(p, name, rows, f)
        .color(color)
        .style(egui_plot::LineStyle::dashed_dense())
}

/// The playback time: a marker line, not a series (no legend entry).
fn now_marker(now_s: f64) -> VLine {
    VLine::new("", now_s).color(egui::Color32::from_gray(160))
}

/// The three plots, `height` each; `pinned` (the rows of run B) adds B's lines dashed in the
/// colours of the current run's; `parts` adds the decomposition of the analytic response.
/// `stroke_um_per_v` (the MFC's free stroke per volt, µm/V) scales the voltage onto the strokes'
/// axis, so the input plot has one quantity per axis: strokes in µm on the left, the voltage
/// in V on the right.
#[allow(clippy::too_many_arguments)]
pub fn plots_ui(
    ui: &mut Ui,
    rows: &[PlotRow],
    pinned: Option<&[PlotRow]>,
    analytic: &[[f64; 2]],
    parts: Option<&[Vec<[f64; 2]>; 3]>,
    measured: Option<&[[f64; 2]]>,
    now_s: f64,
    height: f32,
    stroke_um_per_v: f64,
    analytic_label: &str,
) {
    let k = if stroke_um_per_v.is_finite() && stroke_um_per_v > 0.0 {
        stroke_um_per_v
    } else {
        1.0 / 50.0
    };
    let link = ui.scope_id().with("time axis");
    lab_plot("flap", height)
        .link_axis(link, [true, false])
        .legend(Legend::default().text_style(egui::TextStyle::Small))
        .y_axis_label(tr("plot-flap-axis"))
        .show(ui, |p| {
            let phi = &tr("plot-simulated");
            p.line(line(p, phi, rows, |r| r.flap_deg).color(series_color(0)));
            if let Some(b) = pinned {
                p.line(pinned_line(p, phi, b, series_color(0), |r| r.flap_deg));
            }
            p.line(
                screen_line(p, analytic_label, analytic)
                    .color(series_color(1))
                    .style(egui_plot::LineStyle::dashed_loose()),
            );
            if let Some(points) = measured {
                p.line(screen_line(p, &tr("plot-measured"), points).color(egui::Color32::BLACK));
            }
            if let Some(parts) = parts {
                let names = [
                    tr("plot-step-part"),
                    tr("plot-forced-harmonic"),
                    tr("plot-free-oscillation"),
                ];
                for (i, (name, points)) in names.iter().zip(parts).enumerate() {
                    p.line(screen_line(p, name, points).color(series_color(2 + i)));
                }
            }
            p.vline(now_marker(now_s));
        });
    lab_plot("input", height)
        .link_axis(link, [true, false])
        .legend(Legend::default().text_style(egui::TextStyle::Small))
        .custom_y_axes(vec![
            egui_plot::AxisHints::new_y()
                .label(tr("plot-stroke-axis"))
                .formatter(|mark, _| super::plot_style::tick_label(mark.value, mark.step_size)),
            egui_plot::AxisHints::new_y()
                .label(tr("plot-voltage-axis"))
                .placement(egui_plot::HPlacement::Right)
                .formatter(move |mark, _| format!("{:.0}", mark.value / k)),
        ])
        .show(ui, |p| {
            p.line(
                line(p, &tr("plot-voltage"), rows, |r| r.voltage_v * k)
                    .color(series_color(0))
                    .style(egui_plot::LineStyle::dashed_dense()),
            );
            let (x3, x4) = (&tr("plot-x3"), &tr("plot-x4"));
            p.line(line(p, x3, rows, |r| r.x3_um).color(series_color(1)));
            p.line(line(p, x4, rows, |r| r.x4_um).color(series_color(2)));
            if let Some(b) = pinned {
                p.line(pinned_line(p, x3, b, series_color(1), |r| r.x3_um));
                p.line(pinned_line(p, x4, b, series_color(2), |r| r.x4_um));
            }
            p.vline(now_marker(now_s));
        });
    lab_plot("energy", height)
        .link_axis(link, [true, false])
        .legend(Legend::default().text_style(egui::TextStyle::Small))
        .y_axis_label("mJ")
        .x_axis_label(tr("plot-time-axis"))
        .show(ui, |p| {
            for (i, name) in [
                tr("plot-kinetic"),
                tr("plot-elastic"),
                tr("plot-gravitational"),
                tr("plot-dissipated"),
                tr("plot-exciter-work"),
            ]
            .iter()
            .enumerate()
            {
                p.line(line(p, name, rows, |r| r.energies_mj[i]).color(series_color(i)));
                if let Some(b) = pinned {
                    p.line(pinned_line(p, name, b, series_color(i), |r| {
                        r.energies_mj[i]
                    }));
                }
            }
            p.vline(now_marker(now_s));
        });
}
