//! The closed loop in the "Vibration control" panel: feedback or feedforward alone, the
//! setpoint and its swing, the PID's gains (typed, or tuned for a 60° phase margin), and the
//! loop linearised at the operating point — margins, bandwidth, stability and its Bode plot.

use egui::{RichText, Ui};
use egui_plot::{Legend, Line, PlotPoints};

use super::plot_style::lab_plot;
use super::state::LabState;
use crate::i18n::{num, tr, tr_args};
use crate::model::{ControlMode, Preset, SetpointKind};
use crate::run::closed_loop::report::{LoopAnalysis, analyse_loop, tune};

fn report(s: &mut LabState, result: Result<(), String>) {
    if let Err(e) = result {
        s.message = Some((e, true));
    }
}

/// Writes one gain into a preset.
type GainSetter = fn(&mut Preset, f64);

/// The loop's analysis for the last preset seen (a linearisation and a frequency scan).
#[derive(Default)]
pub struct LoopPanel {
    analysis: Option<(Preset, Result<LoopAnalysis, String>)>,
}

impl LoopPanel {
    fn analysis(&mut self, preset: &Preset) -> Result<LoopAnalysis, String> {
        match &self.analysis {
            Some((p, a)) if p == preset => a.clone(),
            _ => {
                let a = analyse_loop(preset, None)
                    .map_err(|e| e.to_string())
                    .and_then(|a| a.ok_or_else(|| tr("loop-no-linearisation")));
                self.analysis = Some((preset.clone(), a.clone()));
                a
            }
        }
    }

    /// Mode, setpoint, gains, tuning, and the linearised loop with its Bode plot.
    pub fn ui(&mut self, ui: &mut Ui, s: &mut LabState) {
        let c = s.preset.control.clone();
        let mut mode = c.mode;
        egui::ComboBox::from_label(tr("loop-mode"))
            .selected_text(tr(&format!("loop-mode-{}", mode.name())))
            .show_ui(ui, |ui| {
                for m in ControlMode::ALL {
                    ui.selectable_value(&mut mode, *m, tr(&format!("loop-mode-{}", m.name())));
                }
            });
        if mode != c.mode {
            let r = s.apply(|p| p.control.mode = mode);
            report(s, r);
        }
        if !c.is_active() {
            ui.label(RichText::new(tr("loop-off")).small());
            return;
        }
        ui.horizontal(|ui| {
            let mut kind = c.setpoint;
            egui::ComboBox::from_label(tr("loop-setpoint"))
                .selected_text(tr(&format!("setpoint-{}", kind.name())))
                .show_ui(ui, |ui| {
                    for k in [
                        SetpointKind::Step,
                        SetpointKind::Pulsating,
                        SetpointKind::Sine,
                    ] {
                        ui.selectable_value(&mut kind, k, tr(&format!("setpoint-{}", k.name())));
                    }
                });
            if kind != c.setpoint {
                let r = s.apply(|p| p.control.setpoint = kind);
                report(s, r);
            }
            let mut swing = c.setpoint_swing_deg;
            let l = ui.label(tr("loop-swing"));
            if ui
                .add(
                    egui::DragValue::new(&mut swing)
                        .range(-30.0..=30.0)
                        .suffix(" °")
                        .speed(0.1),
                )
                .labelled_by(l.id)
                .changed()
            {
                let r = s.apply(|p| p.control.setpoint_swing_deg = swing);
                report(s, r);
            }
        });
        let gains: [(&str, f64, GainSetter); 4] = [
            ("K_p V/°", c.kp_v_per_deg, |p, v| {
                p.control.kp_v_per_deg = v
            }),
            ("K_i V/(°·s)", c.ki_v_per_deg_s, |p, v| {
                p.control.ki_v_per_deg_s = v
            }),
            ("K_d V·s/°", c.kd_v_s_per_deg, |p, v| {
                p.control.kd_v_s_per_deg = v
            }),
            ("K_v V·s/°", c.velocity_gain_v_s_per_deg, |p, v| {
                p.control.velocity_gain_v_s_per_deg = v
            }),
        ];
        ui.horizontal_wrapped(|ui| {
            for (name, value, set) in gains {
                let mut v = value;
                let l = ui.label(name);
                if ui
                    .add(egui::DragValue::new(&mut v).speed((value.abs() * 0.01).max(0.01)))
                    .labelled_by(l.id)
                    .changed()
                {
                    let r = s.apply(|p| set(p, v));
                    report(s, r);
                }
            }
        });
        if ui
            .button(tr("loop-tune"))
            .on_hover_text(tr("loop-tune-hover"))
            .clicked()
        {
            match tune(&s.preset, 60.0) {
                Ok(Some((g, _))) => {
                    let r = s.apply(|p| {
                        p.control.kp_v_per_deg = g.kp;
                        p.control.ki_v_per_deg_s = g.ki;
                        p.control.kd_v_s_per_deg = g.kd;
                        p.control.derivative_filter_hz = g.derivative_filter_hz;
                    });
                    report(s, r);
                }
                Ok(None) => s.message = Some((tr("loop-tune-none"), true)),
                Err(e) => s.message = Some((e.to_string(), true)),
            }
        }
        if c.mode != ControlMode::Feedback {
            return;
        }
        let preset = s.preset.clone();
        match self.analysis(&preset) {
            Err(e) => {
                ui.label(RichText::new(e).color(egui::Color32::YELLOW));
            }
            Ok(a) => {
                let l = &a.with_delay;
                let m = &l.margins;
                ui.label(tr_args(
                    "loop-margins",
                    &[
                        ("voltage", num(l.operating_voltage_v, 0)),
                        (
                            "phase",
                            m.phase_margin_deg.map_or("–".into(), |p| num(p, 1)),
                        ),
                        (
                            "gain",
                            if m.gain_margin.is_finite() {
                                num(20.0 * m.gain_margin.log10(), 1)
                            } else {
                                "∞".into()
                            },
                        ),
                        (
                            "crossover",
                            m.gain_crossover_hz.map_or("–".into(), |f| num(f, 2)),
                        ),
                        (
                            "bandwidth",
                            m.bandwidth_hz.map_or("–".into(), |f| num(f, 2)),
                        ),
                        (
                            "stable",
                            tr(if l.stable {
                                "loop-stable"
                            } else {
                                "loop-unstable"
                            }),
                        ),
                    ],
                ));
                bode(ui, &a);
            }
        }
    }
}

/// |L| in dB and ∠L in degrees over 0.01 … 100 Hz.
fn bode(ui: &mut Ui, a: &LoopAnalysis) {
    use crate::control::linear::{StateSpace, loop_gain};
    let n = a.plant_b.len();
    let plant = StateSpace {
        a: nalgebra::DMatrix::from_fn(n, n, |i, j| a.plant_a[i][j]),
        b: nalgebra::DVector::from_column_slice(&a.plant_b),
        c: nalgebra::DVector::from_column_slice(&a.plant_c),
        d: 0.0,
    };
    let delay = a.with_delay.loop_delay_s;
    let points: Vec<(f64, num_complex::Complex64)> = (0..200)
        .filter_map(|k| {
            let f = 0.01 * 10f64.powf(4.0 * k as f64 / 199.0);
            loop_gain(&plant, &a.gains, delay, f).map(|l| (f.log10(), l))
        })
        .collect();
    let mut phase = Vec::with_capacity(points.len());
    let mut last = 0.0;
    for (x, l) in &points {
        // Unwrapped: continuous through −180°.
        let mut p = l.arg().to_degrees();
        while p - last > 180.0 {
            p -= 360.0;
        }
        while p - last < -180.0 {
            p += 360.0;
        }
        last = p;
        phase.push([*x, p]);
    }
    let gain: Vec<[f64; 2]> = points
        .iter()
        .map(|(x, l)| [*x, 20.0 * l.norm().log10()])
        .collect();
    let x_axis = |mark: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| {
        format!("{} Hz", num(10f64.powf(mark.value), 2))
    };
    for (id, label, data) in [
        ("loop_bode_gain", tr("loop-bode-gain"), gain),
        ("loop_bode_phase", tr("loop-bode-phase"), phase),
    ] {
        lab_plot(id, 110.0)
            .legend(Legend::default().text_style(egui::TextStyle::Small))
            .x_axis_formatter(x_axis)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .show(ui, |plot| {
                plot.line(Line::new(label, PlotPoints::from(data)))
            });
    }
}
