//! The lab's state behind the window, independent of drawing: the applied preset, typed-in
//! values with their errors, playback, camera, overlays and the simulation worker.

use crate::i18n::{tr, tr_args};
use std::collections::BTreeMap;

use super::file_dialog::{DialogPurpose, FileDialogs};
use super::worker::Worker;
use crate::model::{self, Preset, Waveform};
use crate::render::{Camera, CameraPreset};
use crate::view::Overlays;

/// The paper's five cases (Sec. 6–7): 750 V pulsating at these frequencies.
pub const PAPER_FREQUENCIES_HZ: [f64; 5] = [0.5, 1.0, 2.0, 5.0, 10.0];

/// Playback of the recorded run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Playback {
    /// Time shown, s.
    pub time_s: f64,
    /// Advancing?
    pub playing: bool,
    /// Simulated seconds per real second (1/16 … 4).
    pub speed: f64,
    /// Start again at the end.
    pub looping: bool,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            time_s: 0.0,
            playing: true,
            speed: 0.25,
            looping: false,
        }
    }
}

/// Everything the panels read and change.
pub struct LabState {
    /// The preset in use (always valid).
    pub preset: Preset,
    /// Text being typed into a field and its error, by field key.
    pub entries: BTreeMap<String, (String, Option<String>)>,
    /// Playback.
    pub playback: Playback,
    /// Camera of the viewport.
    pub camera: Camera,
    /// Whether the camera is framed on the mechanism (and when next).
    pub framing: super::viewport::Framing,
    /// Overlays of the viewport.
    pub overlays: Overlays,
    /// Path typed for loading/saving a preset.
    pub preset_path: String,
    /// Last message for the status bar (info or error).
    pub message: Option<(String, bool)>,
    /// Share of damping in the forcing path of the analytic overlay.
    pub analytic_damping_share: f64,
    /// The simulation worker (None in UI tests that only check the parameters).
    pub worker: Option<Worker>,
    /// Number of restarts requested (tests watch it).
    pub restarts: u64,
    /// Show the analytic response split into its step, harmonic and free parts.
    pub decompose: bool,
    /// A measured flap-angle record to overlay, with its file name.
    pub measured: Option<(String, crate::analysis::measured::Measured)>,
    /// Path typed for the measurement.
    pub measured_path: String,
    /// Time shift of the measurement (measured t + offset = simulated t), s.
    pub measured_offset_s: f64,
    /// The flap's 1-DOF analogue of the current preset (flap mode at the start and at the
    /// operating point), recomputed whenever the preset changes; the error if it cannot be.
    pub analogue: Result<crate::sim::FlapAnalogue, String>,
    /// The native file dialog that is open, if one is.
    pub dialogs: FileDialogs,
    /// Whether "Advanced: every parameter" starts open (`gui --open advanced`).
    pub advanced_open: bool,
    /// A lesson waits for its prediction: what would give the answer away is not shown.
    pub hide_answers: bool,
}

impl LabState {
    /// A lab with `preset`, optionally with a running worker.
    pub fn new(preset: Preset, with_worker: bool) -> Self {
        let worker = with_worker.then(Worker::spawn);
        let mut s = Self {
            preset,
            entries: BTreeMap::new(),
            playback: Playback::default(),
            camera: Camera::preset(CameraPreset::Front),
            framing: super::viewport::Framing::default(),
            overlays: Overlays::default(),
            preset_path: "my_preset.toml".into(),
            message: None,
            analytic_damping_share: 0.02,
            worker,
            restarts: 0,
            decompose: false,
            measured: None,
            measured_path: "measured.csv".into(),
            measured_offset_s: 0.0,
            analogue: Err("not computed yet".into()),
            hide_answers: false,
            dialogs: FileDialogs::default(),
            advanced_open: false,
        };
        s.restart();
        s
    }

    /// Simulated length of a run: the burst plus 8 s of free decay (a step: 10 s).
    pub fn run_duration_s(&self) -> f64 {
        crate::excitation::Excitation::from_params(&self.preset.excitation)
            .end_time_s()
            .map_or(10.0, |e| e + 8.0)
            .min(600.0)
    }

    /// Restarts the run from the equilibrium of the current preset.
    pub fn restart(&mut self) {
        self.playback.time_s = 0.0;
        self.analogue = crate::sim::FlapAnalogue::of(&self.preset).map_err(|e| e.to_string());
        self.restarts += 1;
        if let Some(w) = &self.worker {
            w.restart(&self.preset, self.run_duration_s());
        }
    }

    /// Applies a change if the result is valid (then restarts); else returns the problems.
    pub fn apply(&mut self, change: impl FnOnce(&mut Preset)) -> Result<(), String> {
        let mut candidate = self.preset.clone();
        change(&mut candidate);
        if candidate == self.preset {
            return Ok(());
        }
        match model::validate(&candidate) {
            Ok(()) => {
                self.preset = candidate;
                self.restart();
                Ok(())
            }
            Err(problems) => Err(problems
                .iter()
                .map(problem_text)
                .collect::<Vec<_>>()
                .join("; ")),
        }
    }

    /// Runs `frequency_hz` (a clicked sweep point): applied if valid, else the reason shown.
    pub fn set_frequency(&mut self, frequency_hz: f64) {
        if let Err(e) = self.apply(|p| p.excitation.frequency_hz = frequency_hz) {
            self.message = Some((e, true));
        }
        self.entries.clear();
    }

    /// One of the paper's cases: 750 V pulsating at `frequency_hz`, 5 cycles, default counterweight.
    pub fn paper_case(&mut self, frequency_hz: f64) {
        let default = Preset::demonstrator();
        let result = self.apply(|p| {
            p.excitation.voltage_amplitude_v = 750.0;
            p.excitation.frequency_hz = frequency_hz;
            p.excitation.cycles = 5;
            p.excitation.waveform = Waveform::Pulsating;
            p.flap.counterweight_mass_kg = default.flap.counterweight_mass_kg;
            p.flap.counterweight_position_m = default.flap.counterweight_position_m;
        });
        if let Err(e) = result {
            self.message = Some((e, true));
        }
        self.entries.clear();
    }

    /// Loads a preset file; the message says what happened.
    pub fn load_preset(&mut self, path: &std::path::Path) {
        match model::load_file(path, &[]) {
            Ok(p) => {
                self.preset = p;
                self.entries.clear();
                self.restart();
                self.message = Some((
                    tr_args("state-loaded", &[("path", path.display().to_string())]),
                    false,
                ));
            }
            Err(e) => self.message = Some((e.lines().join("; "), true)),
        }
    }

    /// Acts on the answer of a native file dialog once the user has chosen (call every frame).
    pub fn poll_dialogs(&mut self) {
        let Some((purpose, path)) = self.dialogs.poll() else {
            return;
        };
        let Some(path) = path else {
            self.message = Some((tr("state-no-file"), false));
            return;
        };
        match purpose {
            DialogPurpose::LoadPreset => {
                self.preset_path = path.display().to_string();
                self.load_preset(&path);
            }
            DialogPurpose::SavePreset => {
                self.preset_path = path.display().to_string();
                self.save_preset(&path);
            }
            DialogPurpose::ImportMeasured => {
                self.measured_path = path.display().to_string();
                self.load_measured(&path);
            }
        }
    }

    /// Loads a measured record (t_s, angle_deg) to overlay.
    pub fn load_measured(&mut self, path: &std::path::Path) {
        match crate::analysis::measured::load_measured(path) {
            Ok(m) => {
                self.message = Some((
                    tr_args(
                        "state-measurement",
                        &[
                            ("path", path.display().to_string()),
                            ("samples", m.t_s.len().to_string()),
                        ],
                    ),
                    false,
                ));
                self.measured = Some((path.display().to_string(), m));
            }
            Err(e) => self.message = Some((e.to_string(), true)),
        }
    }

    /// Saves the current preset atomically.
    pub fn save_preset(&mut self, path: &std::path::Path) {
        let result = crate::io::AtomicFile::create(path)
            .and_then(|f| f.write_all_and_commit(self.preset.to_toml_string().as_bytes()));
        self.message = Some(match result {
            Ok(()) => (
                tr_args("state-saved", &[("path", path.display().to_string())]),
                false,
            ),
            Err(e) => (e.to_string(), true),
        });
    }

    /// Advances playback by `real_dt` seconds of wall time, up to `available_s` simulated.
    pub fn advance(&mut self, real_dt: f64, available_s: f64, duration_s: f64) {
        if !self.playback.playing {
            return;
        }
        let t = self.playback.time_s + real_dt * self.playback.speed;
        if t >= duration_s - 1e-9 && self.playback.looping {
            self.playback.time_s = 0.0;
        } else {
            self.playback.time_s = t.min(available_s).min(duration_s);
        }
    }
}

/// A preset's problem in the current language: "field = value: what is allowed".
pub fn problem_text(p: &model::Problem) -> String {
    use crate::i18n::shortest;
    let allowed = match &p.rule {
        model::Rule::Finite(unit) => tr_args("problem-finite", &[("unit", unit.clone())]),
        model::Rule::Positive(unit) => tr_args("problem-positive", &[("unit", unit.clone())]),
        model::Rule::NonNegative(unit) => {
            tr_args("problem-non-negative", &[("unit", unit.clone())])
        }
        model::Rule::Within(lo, hi, unit) => tr_args(
            "problem-within",
            &[
                ("low", shortest(*lo)),
                ("high", shortest(*hi)),
                ("unit", unit.clone()),
            ],
        ),
        model::Rule::PositiveAtMost(hi, unit) => tr_args(
            "problem-positive-at-most",
            &[("high", shortest(*hi)), ("unit", unit.clone())],
        ),
        model::Rule::Cycles(hi) => tr_args("problem-cycles", &[("high", hi.to_string())]),
        model::Rule::MfcVoltage(lo, hi, span) => {
            let reach = span.map_or(String::new(), |(a, b)| {
                tr_args(
                    "problem-sine-span",
                    &[("low", shortest(a)), ("high", shortest(b))],
                )
            });
            tr_args(
                "problem-mfc-voltage",
                &[
                    ("reach", reach),
                    ("low", shortest(*lo)),
                    ("high", shortest(*hi)),
                ],
            )
        }
        model::Rule::AtMost(hi, unit) => tr_args(
            "problem-at-most",
            &[("high", shortest(*hi)), ("unit", unit.clone())],
        ),
        model::Rule::CountWithin(lo, hi) => tr_args(
            "problem-count-within",
            &[("low", lo.to_string()), ("high", hi.to_string())],
        ),
        model::Rule::CellsWithin(hi) => {
            tr_args("problem-cells-within", &[("high", hi.to_string())])
        }
        model::Rule::NoElements => tr("problem-no-elements"),
        model::Rule::OnePerElement(_, elements) => tr_args(
            "problem-one-per-element",
            &[("elements", elements.to_string())],
        ),
        model::Rule::NoActiveElement => tr("problem-no-active-element"),
        model::Rule::FlapModeIncomplete => tr("problem-flap-mode-incomplete"),
        model::Rule::ChirpEndMissing => tr("problem-chirp-end-missing"),
        model::Rule::TooCoarse(f, steps, dt_max) => tr_args(
            "problem-too-coarse",
            &[
                ("frequency", shortest(*f)),
                ("steps", shortest(*steps)),
                ("step", crate::i18n::num(*dt_max * 1e3, 3)),
            ],
        ),
        model::Rule::ActiveRunNotContiguous => tr("problem-active-run"),
        model::Rule::ThermalFactor(_, dt) => {
            tr_args("problem-thermal-factor", &[("difference", shortest(*dt))])
        }
        model::Rule::StepOnly => tr("problem-step-only"),
        model::Rule::OnePerMode(_, modes) => {
            tr_args("problem-one-per-mode", &[("modes", modes.to_string())])
        }
        model::Rule::BandIncomplete => tr("problem-band-incomplete"),
        model::Rule::BandForSiOnly => tr("problem-band-si-only"),
        model::Rule::SetpointFileMissing => tr("problem-setpoint-file"),
    };
    let value = match &p.rule {
        model::Rule::OnePerElement(given, _) => {
            tr_args("problem-value-entries", &[("count", given.to_string())])
        }
        model::Rule::NoActiveElement => tr("problem-value-no-active"),
        model::Rule::ChirpEndMissing => tr("problem-value-missing"),
        _ => p
            .value
            .parse::<f64>()
            .map_or_else(|_| p.value.clone(), shortest),
    };
    format!("{} = {value}: {allowed}", p.field)
}
