//! The "Vibration control" panel: an input shaper on the command (its kind, the mode it is
//! designed for, its impulses) with its sensitivity curve, and a step's start voltage for a
//! move between two voltages. Each change re-runs the mechanism as the sliders do.

use egui::{RichText, Ui};
use egui_plot::{Legend, Line, PlotPoints, VLine};

use super::panels::slider_keys::keyed_slider;
use super::plot_style::lab_plot;
use super::state::LabState;
use crate::control::shaping::{ShaperKind, sensitivity_curve};
use crate::i18n::{num, tr, tr_args};
use crate::model::{Preset, Waveform};
use crate::run::ShapedCommand;
use crate::run::shaping::shaped_command;

fn report(s: &mut LabState, result: Result<(), String>) {
    if let Err(e) = result {
        s.message = Some((e, true));
    }
}

/// A shaper kind's name in the current language.
fn shaper_label(k: ShaperKind) -> String {
    tr(&format!("shaper-{}", k.name()))
}

/// State of the panel: the design of the last preset seen (designing `si` takes a linear
/// program per trial duration: not every frame).
#[derive(Default)]
pub struct ControlPanel {
    design: Option<(Preset, Result<Option<ShapedCommand>, String>)>,
}

impl ControlPanel {
    fn design(&mut self, preset: &Preset) -> Result<Option<ShapedCommand>, String> {
        match &self.design {
            Some((p, d)) if p == preset => d.clone(),
            _ => {
                let d = shaped_command(preset).map_err(|e| e.to_string());
                self.design = Some((preset.clone(), d.clone()));
                d
            }
        }
    }

    /// The shaper's controls, its design and its sensitivity plot; the start voltage of a step.
    pub fn ui(&mut self, ui: &mut Ui, s: &mut LabState) {
        let e = s.preset.excitation.clone();
        if e.waveform == Waveform::Step {
            let mut v0 = e.step_from_v.unwrap_or(0.0);
            if keyed_slider(
                ui,
                &mut v0,
                e.voltage_min_v..=e.voltage_max_v,
                false,
                tr("step-from"),
                " V",
                |s| s.step_by(1.0),
            )
            .changed()
            {
                let r = s.apply(|p| p.excitation.step_from_v = (v0 != 0.0).then_some(v0));
                report(s, r);
            }
        } else {
            ui.label(RichText::new(tr("step-from-only-step")).small().weak());
        }
        let table = s.preset.shaper.clone();
        let mut kind = table.kind;
        egui::ComboBox::from_label(tr("shaper"))
            .selected_text(shaper_label(kind))
            .show_ui(ui, |ui| {
                for option in ShaperKind::ALL {
                    ui.selectable_value(&mut kind, *option, shaper_label(*option));
                }
            })
            .response
            .on_hover_text(tr("shaper-hover"));
        if kind != table.kind {
            let r = s.apply(|p| p.shaper.kind = kind);
            report(s, r);
        }
        if !s.preset.shaper.is_active() {
            ui.label(RichText::new(tr("shaper-off")).small());
            return;
        }
        let preset = s.preset.clone();
        match self.design(&preset) {
            Err(e) => {
                ui.label(
                    RichText::new(tr_args("shaper-failed", &[("reason", e)]))
                        .color(egui::Color32::YELLOW),
                );
            }
            Ok(None) => {}
            Ok(Some(c)) => {
                let m = c.modes[0];
                ui.label(tr_args(
                    "shaper-design",
                    &[
                        ("frequency", num(m.natural_frequency_hz, 4)),
                        ("zeta", num(m.damping_ratio, 4)),
                        ("impulses", c.train.impulses().len().to_string()),
                        ("duration", num(c.train.duration_s(), 3)),
                    ],
                ));
                let list: Vec<String> = c
                    .train
                    .impulses()
                    .iter()
                    .map(|i| format!("{} @ {} s", num(i.amplitude, 3), num(i.time_s, 3)))
                    .collect();
                ui.label(RichText::new(list.join(", ")).small());
                let curve = sensitivity_curve(
                    c.train.impulses(),
                    m.natural_frequency_hz,
                    m.damping_ratio,
                    (0.0, 2.0),
                    201,
                );
                let line = |pick: fn(&crate::control::shaping::SensitivityPoint) -> f64| {
                    PlotPoints::from_iter(
                        curve.iter().map(|p| [p.frequency_ratio, 100.0 * pick(p)]),
                    )
                };
                let z = m.damping_ratio;
                // A fixed picture: the panel is narrow, a wheel over it scrolls the panel.
                lab_plot("shaper_sensitivity", 170.0)
                    .legend(Legend::default().text_style(egui::TextStyle::Small))
                    .x_axis_label(tr("shaper-axis-ratio"))
                    .y_axis_label(tr("shaper-axis-residual"))
                    .allow_drag(false)
                    .allow_zoom(false)
                    .allow_scroll(false)
                    .allow_boxed_zoom(false)
                    .include_x(0.0)
                    .include_x(2.0)
                    .include_y(0.0)
                    .include_y(100.0)
                    .show(ui, |plot| {
                        plot.line(Line::new(
                            format!("ζ = {}", num(z, 3)),
                            line(|p| p.residual),
                        ));
                        plot.line(Line::new(
                            format!("ζ = {}", num(0.5 * z, 3)),
                            line(|p| p.residual_half_zeta),
                        ));
                        plot.line(Line::new(
                            format!("ζ = {}", num(1.5 * z, 3)),
                            line(|p| p.residual_one_and_half_zeta),
                        ));
                        plot.vline(VLine::new(tr("shaper-design-line"), 1.0));
                    });
            }
        }
    }
}
