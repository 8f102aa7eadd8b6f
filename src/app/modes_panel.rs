//! The "Modes" panel: the modes of the mechanism linearised at the start (0 V) or at the run's
//! operating point, and the animation of a selected mode in the 3D view at a stated
//! exaggeration and time scale.

use crate::i18n::{num, tr, tr_args};
use std::time::Instant;

use egui::{RichText, Ui};

use super::panels::slider_keys::keyed_slider;
use crate::excitation::Excitation;
use crate::model::Preset;
use crate::sim::{ModalAnalysis, Snapshot};

/// Where the mechanism is linearised.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OperatingPointChoice {
    /// 0 V held: the start of every run.
    Start,
    /// The excitation's mean voltage held.
    Mean,
}

/// State of the Modes panel.
pub struct ModesPanel {
    /// Linearisation point.
    pub at: OperatingPointChoice,
    /// The analysis of `key` (recomputed when the preset or the choice changes).
    analysis: Option<(Preset, OperatingPointChoice, Result<ModalAnalysis, String>)>,
    /// The mode animated in the 3D view (index into the modes), if any.
    pub selected: Option<usize>,
    /// Display amplitude: the largest joint swings ± this, °.
    pub amplitude_deg: f64,
    /// Displayed duration of one period, s.
    pub period_s: f64,
    started: Instant,
}

impl Default for ModesPanel {
    fn default() -> Self {
        Self {
            at: OperatingPointChoice::Start,
            analysis: None,
            selected: None,
            amplitude_deg: 5.0,
            period_s: 2.0,
            started: Instant::now(),
        }
    }
}

fn held_voltage(preset: &Preset, at: OperatingPointChoice) -> f64 {
    match at {
        OperatingPointChoice::Start => 0.0,
        OperatingPointChoice::Mean => Excitation::from_params(&preset.excitation).mean_voltage_v(),
    }
}

impl ModesPanel {
    /// A panel animating mode `selected` (0-based) from the start, if given.
    pub fn showing(selected: Option<usize>) -> Self {
        Self {
            selected,
            ..Self::default()
        }
    }

    /// The modal analysis for `preset` at the chosen point (cached).
    pub fn analysis(&mut self, preset: &Preset) -> Result<&ModalAnalysis, String> {
        let fresh = !matches!(&self.analysis, Some((p, at, _)) if p == preset && *at == self.at);
        if fresh {
            let v = held_voltage(preset, self.at);
            let result = ModalAnalysis::at_voltage(preset, v).map_err(|e| e.to_string());
            if let Ok(m) = &result
                && self.selected.is_some_and(|i| i >= m.modes.len())
            {
                self.selected = None;
            }
            self.analysis = Some((preset.clone(), self.at, result));
        }
        match &self.analysis {
            Some((_, _, Ok(m))) => Ok(m),
            Some((_, _, Err(e))) => Err(e.clone()),
            None => Err("no analysis".into()),
        }
    }

    /// The table of modes and the animation controls.
    pub fn ui(&mut self, ui: &mut Ui, preset: &Preset) {
        ui.horizontal(|ui| {
            ui.label(tr("modes-linearised-at"));
            ui.selectable_value(&mut self.at, OperatingPointChoice::Start, tr("modes-start"));
            let mean = held_voltage(preset, OperatingPointChoice::Mean);
            ui.selectable_value(
                &mut self.at,
                OperatingPointChoice::Mean,
                tr_args("modes-operating", &[("voltage", num(mean, 0))]),
            );
        });
        let selected = self.selected;
        let mut clicked = None;
        match self.analysis(preset) {
            Err(e) => {
                ui.label(RichText::new(e).color(egui::Color32::YELLOW));
            }
            Ok(m) => {
                ui.label(tr_args(
                    "modes-equilibrium",
                    &[
                        ("angle", num(m.equilibrium_flap_angle_rad().to_degrees(), 2)),
                        ("voltage", num(m.linear.held_voltage_v, 0)),
                        ("dof", m.linear.degrees_of_freedom().to_string()),
                    ],
                ));
                egui::Grid::new("modes").striped(true).show(ui, |ui| {
                    for h in ["#", "f_n Hz", "f_d Hz", "ζ", &tr("modes-flap-column")] {
                        ui.label(RichText::new(h).strong());
                    }
                    ui.end_row();
                    for (i, mode) in m.modes.iter().enumerate() {
                        let label = if i == m.flap_mode_index {
                            tr_args("modes-flap-row", &[("n", (i + 1).to_string())])
                        } else {
                            format!("{}", i + 1)
                        };
                        if ui.selectable_label(selected == Some(i), label).clicked() {
                            clicked = Some(i);
                        }
                        ui.label(num(mode.natural_frequency_hz, 4));
                        ui.label(if mode.damped_frequency_hz > 0.0 {
                            num(mode.damped_frequency_hz, 4)
                        } else {
                            tr("modes-over-damped")
                        });
                        ui.label(num(mode.damping_ratio, 3));
                        ui.label(num(mode.flap_participation, 3));
                        ui.end_row();
                    }
                });
            }
        }
        if let Some(i) = clicked {
            self.selected = if selected == Some(i) { None } else { Some(i) };
            self.started = Instant::now();
        }
        keyed_slider(
            ui,
            &mut self.amplitude_deg,
            0.5..=20.0,
            false,
            tr("modes-amplitude"),
            "°",
            |s| s,
        );
        keyed_slider(
            ui,
            &mut self.period_s,
            0.5..=10.0,
            false,
            tr("modes-period"),
            " s",
            |s| s,
        );
        if self.selected.is_some() && ui.button(tr("modes-stop")).clicked() {
            self.selected = None;
        }
    }

    /// While a mode is selected: the animated snapshot for the 3D view and the line that says
    /// how it is shown.
    pub fn animation(&mut self, preset: &Preset) -> Option<(Snapshot, String)> {
        let index = self.selected?;
        let amplitude = self.amplitude_deg;
        let period = self.period_s;
        let t = self.started.elapsed().as_secs_f64();
        let m = self.analysis(preset).ok()?;
        let mode = m.modes.get(index)?;
        let phase = std::f64::consts::TAU * t / period;
        let snap = m.snapshot(&m.animated(index, amplitude.to_radians(), phase));
        let slow = period * mode.natural_frequency_hz;
        let text = tr_args(
            "modes-animation",
            &[
                ("n", (index + 1).to_string()),
                ("frequency", num(mode.natural_frequency_hz, 4)),
                ("zeta", num(mode.damping_ratio, 3)),
                ("amplitude", num(amplitude, 1)),
                (
                    "speed",
                    if slow >= 1.0 {
                        tr_args("modes-slowed", &[("factor", num(slow, 1))])
                    } else {
                        tr_args("modes-sped-up", &[("factor", num(1.0 / slow, 1))])
                    },
                ),
                ("period", num(period, 1)),
            ],
        );
        Some((snap, text))
    }
}
