//! One point of a study: the preset it runs (the base with the point's values applied through
//! the same typed path as `--set`, validated), the run — through the run layer, as
//! `acmlab simulate`'s — and its results as named numbers.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use super::factor::{Factor, Level};
use crate::analytic::Regime;
use crate::model::{self, ModelError, Override, Preset};
use crate::run::{AnalogueCache, AnalogueSource, RunRequest, default_duration_s};
use crate::sim::SimOptions;

/// The numeric results of a run, in their column order; each name carries its unit.
pub const OUTPUTS: [&str; 17] = [
    "mean_opening_deg",
    "amplitude_deg",
    "phase_lag_deg",
    "peak_deg",
    "final_deg",
    "rest_deg",
    "flap_mode_start_hz",
    "zeta_start",
    "flap_mode_operating_hz",
    "zeta_operating",
    "r_start",
    "r_operating",
    "exciter_work_mj",
    "energy_residual_mj",
    "error_estimate_rms_deg",
    "error_estimate_max_deg",
    "time_step_s",
];

/// What a study point did.
#[derive(Clone, Debug, PartialEq)]
pub struct PointOutcome {
    /// The results in [`OUTPUTS`] order (NaN where a run failed or a value does not exist,
    /// e.g. the amplitude of a step).
    pub values: [f64; OUTPUTS.len()],
    /// The regime against the operating-point flap mode (empty if the run failed).
    pub regime: String,
    /// "ok", or the one-line reason the point has no results.
    pub status: String,
    /// Wall time of the run, s (the only column that differs between machines and runs).
    pub wall_time_s: f64,
}

impl PointOutcome {
    /// A point without results: NaN values, no regime, the reason as its status.
    pub fn failed(status: String, wall_time_s: f64) -> Self {
        Self {
            values: [f64::NAN; OUTPUTS.len()],
            regime: String::new(),
            status,
            wall_time_s,
        }
    }
}

/// The type of a preset key in the base preset, so that a varied number becomes the TOML value
/// the schema expects (an integer for `excitation.cycles`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum KeyType {
    Float,
    Integer,
    Text,
    Boolean,
}

/// What every point of a study shares: where the base preset comes from, the `--set` texts
/// and typed overrides (the excitation and numerics flags), the integrator's β and γ, and the
/// simulated duration.
#[derive(Clone, Debug)]
pub struct StudyBase {
    /// The base preset file (None: the built-in demonstrator).
    pub preset_path: Option<PathBuf>,
    /// `--set table.key=value` texts.
    pub set: Vec<String>,
    /// Typed overrides from the flags (applied after `set`, before the point's values).
    pub typed: Vec<Override>,
    /// Damping compensation β of the integrator (None: the preset's default).
    pub beta: Option<f64>,
    /// Damping centring γ (None: the default).
    pub gamma: Option<f64>,
    /// Simulated time of each run, s (None: the burst plus 6 s, as `simulate`).
    pub duration_s: Option<f64>,
    /// Write each run's time series to `point_NNNNNN.csv` in this folder.
    pub keep_series: Option<PathBuf>,
    /// Stops the point running when raised (its outcome is then "failed: … cancelled", which
    /// the study does not write).
    pub cancel: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
    /// The base preset's own text, for a base that is not a file (the window's preset).
    base_text: Option<String>,
    key_types: BTreeMap<String, KeyType>,
    analogues: AnalogueCache,
}

fn key_types(table: &toml::Table, prefix: &str, out: &mut BTreeMap<String, KeyType>) {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        let t = match v {
            toml::Value::Table(t) => {
                key_types(t, &key, out);
                continue;
            }
            toml::Value::Integer(_) => KeyType::Integer,
            toml::Value::String(_) => KeyType::Text,
            toml::Value::Boolean(_) => KeyType::Boolean,
            _ => KeyType::Float,
        };
        out.insert(key, t);
    }
}

impl StudyBase {
    /// The base of a study; fails (naming the field) if the base preset itself is invalid.
    pub fn new(
        preset_path: Option<PathBuf>,
        set: Vec<String>,
        typed: Vec<Override>,
        beta: Option<f64>,
        gamma: Option<f64>,
        duration_s: Option<f64>,
    ) -> Result<(Self, Preset), ModelError> {
        let base = model::load_with(preset_path.as_deref(), &set, &typed)?;
        let mut types = BTreeMap::new();
        if let Ok(table) = base.to_toml_string().parse::<toml::Table>() {
            key_types(&table, "", &mut types);
        }
        Ok((
            Self {
                preset_path,
                set,
                typed,
                beta,
                gamma,
                duration_s,
                keep_series: None,
                cancel: None,
                base_text: None,
                key_types: types,
                analogues: AnalogueCache::default(),
            },
            base,
        ))
    }

    /// The base of a study on preset text (a notebook's preset, `origin` naming it in
    /// messages) with `set` texts, typed overrides, β, γ and the duration, as [`StudyBase::new`].
    pub fn from_text(
        text: &str,
        origin: &str,
        set: Vec<String>,
        typed: Vec<Override>,
        beta: Option<f64>,
        gamma: Option<f64>,
        duration_s: Option<f64>,
    ) -> Result<(Self, Preset), ModelError> {
        let base = model::load::from_text_with(text, origin, &set, &typed)?;
        let mut b = Self::of_preset(&model::load::from_text_with(text, origin, &[], &[])?);
        b.set = set;
        b.typed = typed;
        b.beta = beta;
        b.gamma = gamma;
        b.duration_s = duration_s;
        let mut types = BTreeMap::new();
        if let Ok(table) = base.to_toml_string().parse::<toml::Table>() {
            key_types(&table, "", &mut types);
        }
        b.key_types = types;
        Ok((b, base))
    }

    /// The base of runs of an in-memory `preset` (the window's), with nothing else set.
    pub fn of_preset(preset: &Preset) -> Self {
        let text = preset.to_toml_string();
        let mut types = BTreeMap::new();
        if let Ok(table) = text.parse::<toml::Table>() {
            key_types(&table, "", &mut types);
        }
        Self {
            preset_path: None,
            set: Vec::new(),
            typed: Vec::new(),
            beta: None,
            gamma: None,
            duration_s: None,
            keep_series: None,
            cancel: None,
            base_text: Some(text),
            key_types: types,
            analogues: AnalogueCache::default(),
        }
    }

    /// The typed override that sets `key` to `level`, or why it cannot be.
    pub fn override_for(&self, key: &str, level: &Level) -> Result<Override, String> {
        let t = self.key_types.get(key).copied();
        match (level, t) {
            (Level::Number(v), Some(KeyType::Integer)) => {
                if v.fract() != 0.0 || v.abs() > 9.0e15 {
                    return Err(format!("{key}: {v} is not a whole number"));
                }
                Ok(Override::integer(key, *v as i64))
            }
            (Level::Number(v), Some(KeyType::Text | KeyType::Boolean)) => {
                Err(format!("{key}: expects a name, not the number {v}"))
            }
            (Level::Number(v), _) => Ok(Override::float(key, *v)),
            (Level::Text(s), Some(KeyType::Boolean)) => match s.as_str() {
                "true" => Ok(Override::boolean(key, true)),
                "false" => Ok(Override::boolean(key, false)),
                _ => Err(format!("{key}: '{s}' is not true or false")),
            },
            (Level::Text(s), _) => Ok(Override::text(key, s)),
        }
    }

    /// The preset of one point: the base with `levels` of `factors` applied, validated; the
    /// one-line reason if the combination is invalid.
    pub fn preset_at(&self, factors: &[Factor], levels: &[Level]) -> Result<Preset, String> {
        let mut typed = self.typed.clone();
        for (f, l) in factors.iter().zip(levels) {
            typed.push(self.override_for(&f.key, l)?);
        }
        match &self.base_text {
            Some(text) => {
                model::load::from_text_with(text, "<the window's preset>", &self.set, &typed)
            }
            None => model::load_with(self.preset_path.as_deref(), &self.set, &typed),
        }
        .map_err(|e| {
            // The varied keys are the user's --vary, not a --set.
            let e = match e {
                ModelError::Invalid(problems) => ModelError::Invalid(
                    problems
                        .into_iter()
                        .map(|mut p| {
                            if factors.iter().any(|f| f.key == p.field) {
                                p.field = format!("{} (--vary)", p.field);
                            }
                            p
                        })
                        .collect(),
                ),
                other => other,
            };
            let mut text = e.lines().join("; ");
            for f in factors {
                text = text.replace(&format!("--set {}", f.key), &format!("--vary {}", f.key));
            }
            text
        })
    }

    /// Simulation options of `preset` with this base's β and γ.
    pub fn options(&self, preset: &Preset) -> SimOptions {
        let mut o = SimOptions::from_preset(preset);
        if let Some(b) = self.beta {
            o.damping_compensation = b;
        }
        if let Some(g) = self.gamma {
            o.damping_centering = g;
        }
        o
    }

    /// Simulated time of a run of `preset`, s: the burst plus 6 s unless set.
    pub fn duration_of(&self, preset: &Preset) -> f64 {
        self.duration_s
            .unwrap_or_else(|| default_duration_s(preset))
    }

    /// Runs point `index`; never fails: an invalid point or a failed run is an outcome with
    /// its reason.
    pub fn run(&self, index: usize, factors: &[Factor], levels: &[Level]) -> PointOutcome {
        let started = Instant::now();
        let preset = match self.preset_at(factors, levels) {
            Ok(p) => p,
            Err(e) => return PointOutcome::failed(format!("invalid: {e}"), 0.0),
        };
        let series = self
            .keep_series
            .as_ref()
            .map(|dir| dir.join(format!("point_{index:06}.csv")));
        match run_preset(
            &preset,
            self.options(&preset),
            self.duration_of(&preset),
            series.as_deref(),
            &self.analogues,
            self.cancel.as_deref(),
        ) {
            Ok(mut o) => {
                o.wall_time_s = started.elapsed().as_secs_f64();
                o
            }
            Err(e) => PointOutcome::failed(
                format!("failed: {}", e.replace('\n', " ")),
                started.elapsed().as_secs_f64(),
            ),
        }
    }
}

/// The regime's column value.
pub fn regime_name(r: Regime) -> &'static str {
    match r {
        Regime::UnderCritical => "under_critical",
        Regime::OverCriticalAmplified => "over_critical_amplified",
        Regime::OverCriticalAttenuated => "over_critical_attenuated",
    }
}

/// Runs `preset` for `duration_s` through the one run layer (the steps `simulate` takes) and
/// reduces it to its outcome; with `series`, writes the recorded time series there (CSV); its
/// flap analogue comes from `analogues`.
pub fn run_preset(
    preset: &Preset,
    options: SimOptions,
    duration_s: f64,
    series: Option<&std::path::Path>,
    analogues: &AnalogueCache,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<PointOutcome, String> {
    let mut request = RunRequest::new(preset, options, duration_s)
        .preset_tolerance()
        .summary()
        .analogue(AnalogueSource::Cached(analogues));
    if let Some(flag) = cancel {
        request = request.cancel(flag);
    }
    let run = request.run().map_err(|e| e.to_string())?;
    if let Some(path) = series {
        crate::io::AtomicFile::create(path)
            .and_then(|f| run.table.save_csv(f))
            .map_err(|e| e.to_string())?;
    }
    let (Some(s), Some(analogue)) = (&run.summary, run.analogue) else {
        return Err("the run has no summary".into());
    };
    let residual = run.energy_residual_j();
    // A step has no frequency: no ratios and no regime of one, "step_response" instead; a
    // chirp sweeps a range of them: "chirp_sweep".
    let waveform = preset.excitation.waveform;
    let step = waveform == crate::model::Waveform::Step;
    let chirp = waveform == crate::model::Waveform::Chirp;
    let f = if step || chirp {
        f64::NAN
    } else {
        preset.excitation.frequency_hz
    };
    let r_start = f / analogue.start.natural_frequency_hz;
    let r_operating = f / analogue.natural_frequency_hz;
    Ok(PointOutcome {
        values: [
            s.mean,
            s.amplitude.unwrap_or(f64::NAN),
            s.phase_lag_deg.unwrap_or(f64::NAN),
            s.peak,
            s.final_value,
            analogue.start.equilibrium_flap_deg,
            analogue.start.natural_frequency_hz,
            analogue.start.damping_ratio,
            analogue.natural_frequency_hz,
            analogue.damping_ratio,
            r_start,
            r_operating,
            run.energies.exciter_work_j * 1e3,
            residual * 1e3,
            run.error_estimate.map_or(f64::NAN, |e| e.rms_deg),
            run.error_estimate.map_or(f64::NAN, |e| e.max_deg),
            run.options.time_step_s,
        ],
        regime: if step {
            "step_response".to_string()
        } else if chirp {
            "chirp_sweep".to_string()
        } else {
            regime_name(Regime::of_ratio(r_operating)).to_string()
        },
        status: "ok".into(),
        wall_time_s: 0.0,
    })
}
