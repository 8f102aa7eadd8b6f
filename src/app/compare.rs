//! A/B comparison: a finished run pinned as B is kept — its own preset, layout, snapshots and
//! plot rows — while the user changes parameters; it is drawn as a translucent ghost in the 3D
//! view and dashed in the plots, and summarised beside the current run (A).

use crate::i18n::{tr, tr_args};
use egui::{RichText, Ui};

use super::run_view::nearest_snapshot;
use super::state::LabState;
use super::worker::PlotRow;
use crate::lessons::LessonRun;
use crate::model::Preset;
use crate::sim::Snapshot;
use crate::sim::layout::Layout;

/// A run kept for comparison.
pub struct PinnedRun {
    /// The preset it ran.
    pub preset: Preset,
    /// Its layout (B keeps its own when the current preset has another one).
    pub layout: Layout,
    /// Its plot rows.
    pub rows: Vec<PlotRow>,
    /// Its snapshots, in time order.
    pub snapshots: Vec<Snapshot>,
    /// Its summary and flap modes, or why they could not be found.
    pub analysis: Result<LessonRun, String>,
}

impl PinnedRun {
    /// The current run of `state`, once it is complete; else why it cannot be pinned yet.
    pub fn take(state: &LabState) -> Result<Self, String> {
        let worker = state.worker.as_ref().ok_or(tr("compare-no-run"))?;
        let record = worker.record.lock().unwrap_or_else(|p| p.into_inner());
        if record.preset.as_deref() != Some(&state.preset) || !record.done {
            return Err(tr("compare-wait-current"));
        }
        Ok(Self {
            preset: state.preset.clone(),
            layout: Layout::new(&state.preset),
            rows: record.rows.clone(),
            snapshots: record.snapshots.clone(),
            analysis: analyse(&state.preset, &record.rows),
        })
    }

    /// B's snapshot at playback time `t_s`, s.
    pub fn snapshot_at(&self, t_s: f64) -> Option<&Snapshot> {
        nearest_snapshot(&self.snapshots, t_s)
    }

    /// What B ran, in a few words: "750 V pulsating 2 Hz × 5, 48.3 g".
    pub fn label(&self) -> String {
        settings_label(&self.preset)
    }
}

/// A preset's excitation and counterweight in a few words.
pub fn settings_label(p: &Preset) -> String {
    let e = &p.excitation;
    format!(
        "{:.0} V {} {:.3} Hz × {}, {:.1} g",
        e.voltage_amplitude_v,
        e.waveform.name(),
        e.frequency_hz,
        e.cycles,
        p.flap.counterweight_mass_kg * 1e3
    )
}

fn analyse(preset: &Preset, rows: &[PlotRow]) -> Result<LessonRun, String> {
    if rows.len() < 10 {
        return Err(tr("compare-too-short"));
    }
    let t: Vec<f64> = rows.iter().map(|r| r.t).collect();
    let y: Vec<f64> = rows.iter().map(|r| r.flap_deg).collect();
    LessonRun::analyse(preset, &t, &y).map_err(|e| e.to_string())
}

/// The comparison section's state: B, and the summary of A computed once per finished run.
#[derive(Default)]
pub struct AbCompare {
    /// The pinned run, B.
    pub pinned: Option<PinnedRun>,
    /// A's preset and analysis, for the last finished run.
    current: Option<(Preset, Result<LessonRun, String>)>,
}

/// One line of the side-by-side table: name, value of A, value of B.
pub type SummaryLine = (String, String, String);

impl AbCompare {
    /// Pins the current run of `s` as B (the message says why not, if it cannot be).
    pub fn pin(&mut self, s: &mut LabState) {
        match PinnedRun::take(s) {
            Ok(b) => {
                s.message = Some((tr_args("compare-pinned", &[("run", b.label())]), false));
                self.pinned = Some(b);
            }
            Err(e) => s.message = Some((e, true)),
        }
    }

    /// A's analysis for its finished run in `rows`; `None` while it runs.
    fn current(
        &mut self,
        preset: &Preset,
        rows: &[PlotRow],
        done: bool,
    ) -> Option<&Result<LessonRun, String>> {
        if self.current.as_ref().is_none_or(|(p, _)| p != preset) {
            if !done {
                return None;
            }
            self.current = Some((preset.clone(), analyse(preset, rows)));
        }
        self.current.as_ref().map(|(_, a)| a)
    }

    /// The side-by-side table of A (`preset`, its `rows`, `done`) and B, once both are analysed.
    pub fn summary_lines(
        &mut self,
        preset: &Preset,
        rows: &[PlotRow],
        done: bool,
    ) -> Option<Vec<SummaryLine>> {
        let b = self.pinned.as_ref()?.analysis.clone();
        let a = self.current(preset, rows, done)?.clone();
        let cells = |run: &Result<LessonRun, String>| -> Vec<String> {
            match run {
                Ok(r) => {
                    let s = &r.summary;
                    let opt = |v: Option<f64>, unit: &str| {
                        v.map_or("—".to_string(), |v| format!("{v:.2}{unit}"))
                    };
                    vec![
                        format!("{:.2}°", s.mean),
                        opt(s.amplitude, "°"),
                        opt(s.phase_lag_deg, "°"),
                        format!("{:.2}°", s.peak),
                        format!("{:.2}°", s.final_value),
                        format!("{:.3} Hz", r.analogue.natural_frequency_hz),
                    ]
                }
                Err(e) => vec![e.clone(); 6],
            }
        };
        let names = [
            tr("sweep-mean-opening"),
            tr("compare-amplitude"),
            tr("compare-phase-lag"),
            tr("compare-peak"),
            tr("compare-final"),
            tr("compare-flap-mode"),
        ];
        Some(
            names
                .iter()
                .zip(cells(&a).into_iter().zip(cells(&b)))
                .map(|(n, (a, b))| (n.clone(), a, b))
                .collect(),
        )
    }

    /// The section: Pin as B / clear B and the table of A beside B.
    /// `rows` are the run of `s.preset` as far as simulated, `done` whether it is complete.
    pub fn ui(&mut self, ui: &mut Ui, s: &mut LabState, rows: &[PlotRow], done: bool) {
        ui.horizontal(|ui| {
            if ui
                .add_enabled(done, egui::Button::new(tr("compare-pin")))
                .on_hover_text(tr("compare-pin-hover"))
                .on_disabled_hover_text(tr("compare-wait"))
                .clicked()
            {
                self.pin(s);
            }
            if ui
                .add_enabled(
                    self.pinned.is_some(),
                    egui::Button::new(tr("compare-clear")),
                )
                .clicked()
            {
                self.pinned = None;
            }
        });
        let Some(b) = &self.pinned else {
            ui.label(RichText::new(tr("compare-hint")).weak());
            return;
        };
        ui.label(tr_args("compare-a", &[("run", settings_label(&s.preset))]));
        ui.label(tr_args("compare-b", &[("run", b.label())]));
        match self.summary_lines(&s.preset, rows, done) {
            None => {
                ui.label(RichText::new(tr("compare-simulating")).weak());
            }
            Some(lines) => {
                egui::Grid::new("ab summary")
                    .striped(true)
                    .num_columns(3)
                    .show(ui, |ui| {
                        ui.label("");
                        ui.label(RichText::new("A").strong());
                        ui.label(RichText::new("B").strong());
                        ui.end_row();
                        for (name, a, b) in lines {
                            ui.label(name);
                            ui.label(a);
                            ui.label(b);
                            ui.end_row();
                        }
                    });
            }
        }
    }
}
