//! "Fit…" in the measured-data section: tick the keys to free, fit them (with the recording's
//! time shift and zero error) to the imported measurement on a background thread with its
//! progress and a Cancel, see the table, and "Apply" the fitted values to the current preset.

use crate::i18n::{num, tr, tr_args};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::thread::JoinHandle;

use egui::{RichText, Ui};

use super::state::LabState;
use crate::fit::{FitReport, FitSpec, FreeKey, Loss, Recording, fit};
use crate::model::Override;
use crate::study::StudyBase;

/// The keys a user can free here: (preset key, what it is).
pub const FIT_KEYS: [(&str, &str); 6] = [
    ("actuator.passive_damping_grade", "fit-key-passive-damping"),
    ("actuator.active_damping_grade", "fit-key-active-damping"),
    ("actuator.d33_m_per_v", "fit-key-d33"),
    (
        "actuator.passive_youngs_modulus_pa",
        "fit-key-passive-modulus",
    ),
    ("flap.counterweight_mass_kg", "fit-key-counterweight"),
    ("flap.mass_kg", "fit-key-flap-mass"),
];

/// A fit running on its thread.
struct Running {
    handle: JoinHandle<Result<FitReport, String>>,
    cancel: Arc<AtomicBool>,
    runs: Arc<AtomicUsize>,
}

/// The section's state.
#[derive(Default)]
pub struct FitPanel {
    /// Which of [`FIT_KEYS`] are free.
    pub free: [bool; FIT_KEYS.len()],
    running: Option<Running>,
    /// The last result (or why there is none).
    pub result: Option<Result<FitReport, String>>,
}

impl FitPanel {
    /// Whether a fit is running.
    pub fn is_running(&self) -> bool {
        self.running.is_some()
    }

    /// Starts fitting the ticked keys of `s.preset` to its measurement.
    pub fn start(&mut self, s: &LabState) -> Result<(), String> {
        let (_, measured) = s.measured.as_ref().ok_or(tr("fit-import-first"))?;
        let table: toml::Table = s
            .preset
            .to_toml_string()
            .parse()
            .map_err(|e| format!("the preset does not serialise: {e}"))?;
        let keys: Vec<FreeKey> = FIT_KEYS
            .iter()
            .zip(self.free)
            .filter(|(_, on)| *on)
            .map(|((key, _), _)| {
                FreeKey::around(
                    key,
                    crate::fit::numeric_value(&table, key).unwrap_or(f64::NAN),
                )
            })
            .collect();
        if keys.is_empty() {
            return Err(tr("fit-tick"));
        }
        let cancel = Arc::new(AtomicBool::new(false));
        let runs = Arc::new(AtomicUsize::new(0));
        let base = StudyBase::of_preset(&s.preset);
        // The window's offset is measured t + offset = simulated t: the shift is −offset. Not
        // set yet, it is estimated like the command line's.
        let shift = if s.measured_offset_s != 0.0 {
            -s.measured_offset_s
        } else {
            crate::fit::initial_time_shift(&s.preset, &base, measured)
        };
        let spec = FitSpec {
            recordings: vec![Recording::new(
                "the imported measurement",
                base,
                measured.clone(),
                shift,
            )],
            keys,
            loss: Loss::Squares,
            jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
            cancel: Some(cancel.clone()),
            progress: Some(runs.clone()),
            starts: 1,
            seed: 1,
            fd_step: crate::fit::FD_STEP,
            patience: crate::fit::PATIENCE,
            extrapolate: false,
        };
        let handle = std::thread::Builder::new()
            .name("acmlab-fit".into())
            .spawn(move || fit(&spec).map_err(|e| e.to_string()))
            .map_err(|e| format!("cannot start the fit: {e}"))?;
        self.result = None;
        self.running = Some(Running {
            handle,
            cancel,
            runs,
        });
        Ok(())
    }

    /// Collects a finished fit (call every frame).
    pub fn poll(&mut self) {
        if self
            .running
            .as_ref()
            .is_some_and(|r| r.handle.is_finished())
            && let Some(r) = self.running.take()
        {
            self.result = Some(
                r.handle
                    .join()
                    .unwrap_or_else(|_| Err("the fit thread panicked".into())),
            );
        }
    }

    /// Puts the fitted values into `s`'s preset (validated; the run restarts).
    pub fn apply(&self, s: &mut LabState) {
        let Some(Ok(r)) = &self.result else { return };
        let typed: Vec<Override> = r
            .parameters
            .iter()
            .map(|p| Override::float(&p.key, p.value))
            .collect();
        let text = s.preset.to_toml_string();
        match crate::model::load::from_text_with(&text, "<fitted>", &[], &typed) {
            Ok(p) => {
                if let Err(e) = s.apply(|q| *q = p) {
                    s.message = Some((e, true));
                } else {
                    s.measured_offset_s = -r.time_shift_s.value;
                    s.entries.clear();
                    s.message =
                        Some((tr_args("fit-applied", &[("rms", num(r.rms_deg, 3))]), false));
                }
            }
            Err(e) => s.message = Some((e.lines().join("; "), true)),
        }
    }

    /// The section.
    pub fn ui(&mut self, ui: &mut Ui, s: &mut LabState) {
        self.poll();
        ui.label(RichText::new(tr("fit-title")).strong());
        ui.horizontal_wrapped(|ui| {
            for (i, (_, name)) in FIT_KEYS.iter().enumerate() {
                ui.checkbox(&mut self.free[i], tr(name));
            }
        });
        ui.horizontal(|ui| {
            if let Some(r) = &self.running {
                ui.spinner();
                ui.label(tr_args(
                    "fit-runs",
                    &[("runs", r.runs.load(Ordering::Relaxed).to_string())],
                ));
                if ui.button(tr("sweep-cancel")).clicked() {
                    r.cancel.store(true, Ordering::Relaxed);
                }
                ui.ctx().request_repaint();
            } else if ui
                .add_enabled(s.measured.is_some(), egui::Button::new(tr("fit-button")))
                .on_disabled_hover_text(tr("fit-import-first"))
                .on_hover_text(tr("fit-hover"))
                .clicked()
                && let Err(e) = self.start(s)
            {
                s.message = Some((e, true));
            }
            if matches!(self.result, Some(Ok(_))) && ui.button(tr("fit-apply")).clicked() {
                self.apply(s);
            }
        });
        match &self.result {
            Some(Ok(r)) => {
                egui::Grid::new("fit table").striped(true).show(ui, |ui| {
                    for t in ["fit-parameter", "fit-start", "fit-fitted", "fit-std"] {
                        ui.label(RichText::new(tr(t)).strong());
                    }
                    ui.end_row();
                    for p in r
                        .parameters
                        .iter()
                        .chain([&r.time_shift_s, &r.angle_offset_deg])
                    {
                        ui.label(&p.key);
                        ui.label(format!("{:.4e}", p.start));
                        ui.label(format!("{:.4e}", p.value));
                        ui.label(if p.std.is_finite() {
                            format!("{:.2e}", p.std)
                        } else {
                            "∞".into()
                        });
                        ui.end_row();
                    }
                });
                ui.label(tr_args(
                    "fit-summary",
                    &[
                        ("rms", num(r.rms_deg, 3)),
                        ("start", num(r.start_rms_deg, 3)),
                        ("runs", r.runs.to_string()),
                        ("seconds", num(r.wall_time_s, 1)),
                    ],
                ));
                for w in &r.warnings {
                    ui.label(RichText::new(w).color(egui::Color32::from_rgb(200, 120, 0)));
                }
            }
            Some(Err(e)) => {
                ui.label(RichText::new(e).color(egui::Color32::from_rgb(200, 60, 50)));
            }
            None => {}
        }
    }
}
