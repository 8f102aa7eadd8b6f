//! The keyword arguments every run shares (`frequency=`, `voltage=`, `dt=`, `set=`, …) as the
//! typed overrides and settings the library takes, named as the user typed them.

use acmlab::model::{self, Override, Preset};
use acmlab::sim::SimOptions;
use acmlab::study::StudyBase;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};

use crate::errors::{Kind, error, model_error};
use crate::values::from_py;

/// Preset keys the keyword arguments stand for, so messages name what the user typed.
pub const NAMES: [(&str, &str); 24] = [
    ("control.mode", "control="),
    ("control.setpoint", "setpoint="),
    ("control.setpoint_swing_deg", "swing="),
    ("control.kp_v_per_deg", "kp="),
    ("control.ki_v_per_deg_s", "ki="),
    ("control.kd_v_s_per_deg", "kd="),
    ("control.velocity_gain_v_s_per_deg", "velocity_gain="),
    ("excitation.frequency_hz", "frequency="),
    ("excitation.step_from_v", "step_from="),
    ("shaper.kind", "shaper="),
    ("shaper.mode_hz", "shaper_mode_hz="),
    ("shaper.zeta", "shaper_zeta="),
    ("shaper.vibration_tolerance", "shaper_tolerance="),
    ("shaper.band_low_hz", "shaper_band="),
    ("shaper.band_high_hz", "shaper_band="),
    ("excitation.cycles", "cycles="),
    ("excitation.voltage_amplitude_v", "voltage="),
    ("excitation.waveform", "waveform="),
    ("excitation.chirp_end_frequency_hz", "chirp_to="),
    ("simulation.time_step_s", "dt="),
    ("simulation.tolerance_deg", "tolerance="),
    ("simulation.cells", "cells="),
    ("simulation.active_cells", "active_cells="),
    ("simulation.output_interval_s", "output_interval="),
];

/// Keyword arguments that are not preset keys.
const SETTINGS: [&str; 4] = ["duration", "beta", "gamma", "set"];

/// What the shared keyword arguments ask.
#[derive(Clone, Debug, Default)]
pub struct Base {
    /// The typed overrides of the named arguments and of a `set` dict.
    pub typed: Vec<Override>,
    /// `set` given as `["table.key=value", …]` (the CLI's `--set` texts).
    pub set: Vec<String>,
    /// Simulated time, s.
    pub duration_s: Option<f64>,
    /// Damping compensation β.
    pub beta: Option<f64>,
    /// Damper centring γ.
    pub gamma: Option<f64>,
}

fn range(name: &str, v: f64, lo: f64, hi: f64, unit: &str) -> PyResult<f64> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(error(
            Kind::Preset,
            format!("{name} = {v}: must be within {lo} … {hi} {unit}").trim_end(),
        ))
    }
}

fn number(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    v.extract::<f64>().map_err(|_| {
        error(
            Kind::Preset,
            format!(
                "{name} = {}: must be a number",
                v.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ),
        )
    })
}

impl Base {
    /// Reads the keyword arguments of `kw` for a run of `preset` (unknown ones are refused).
    pub fn extract(kw: Option<&Bound<'_, PyDict>>, preset: &Preset) -> PyResult<Self> {
        let mut base = Base::default();
        let Some(kw) = kw else {
            return Ok(base);
        };
        let mut dt_and_tolerance = (false, false);
        for (k, v) in kw.iter() {
            let name: String = k.extract()?;
            if v.is_none() {
                continue;
            }
            if let Some((key, _)) = NAMES.iter().find(|(_, n)| n.trim_end_matches('=') == name) {
                // An unset optional key takes its type from the schema (active cells count).
                let like = preset
                    .value_of(key)
                    .map_err(model_error)?
                    .or((*key == "simulation.active_cells").then_some(toml::Value::Integer(0)));
                if key.starts_with("shaper.band_") {
                    let (lo, hi): (f64, f64) = v.extract().map_err(|_| {
                        error(Kind::Preset, "shaper_band = … : a pair (low_hz, high_hz)")
                    })?;
                    base.typed.push(Override::float("shaper.band_low_hz", lo));
                    base.typed.push(Override::float("shaper.band_high_hz", hi));
                    continue;
                }
                let value = if v.is_instance_of::<PyString>() {
                    toml::Value::String(v.extract()?)
                } else {
                    from_py(&v, like.as_ref(), &name)?
                };
                // A list key given one number: a list of one.
                let value = match (&like, value) {
                    (Some(toml::Value::Array(_)), v @ toml::Value::Array(_)) => v,
                    (Some(toml::Value::Array(_)), v) => toml::Value::Array(vec![v]),
                    (_, v) => v,
                };
                base.typed.push(Override {
                    key: key.to_string(),
                    value,
                });
                dt_and_tolerance.0 |= name == "dt";
                dt_and_tolerance.1 |= name == "tolerance";
                continue;
            }
            match name.as_str() {
                "duration" => {
                    base.duration_s = Some(range(
                        "duration",
                        number("duration", &v)?,
                        1e-3,
                        3600.0,
                        "s",
                    )?)
                }
                "beta" => base.beta = Some(range("beta", number("beta", &v)?, 0.0, 1.0, "")?),
                "gamma" => base.gamma = Some(range("gamma", number("gamma", &v)?, 0.0, 1.0, "")?),
                "set" => base.read_set(&v, preset)?,
                other => {
                    let mut known: Vec<&str> =
                        NAMES.iter().map(|(_, n)| n.trim_end_matches('=')).collect();
                    known.extend(SETTINGS);
                    return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                        "unexpected keyword argument '{other}' (allowed: {})",
                        known.join(", ")
                    )));
                }
            }
        }
        if dt_and_tolerance == (true, true) {
            return Err(error(
                Kind::Preset,
                "dt= and tolerance= are two ways to set the step: give one (dt fixes it, tolerance chooses it)",
            ));
        }
        Ok(base)
    }

    /// `set=` as a dict `{"table.key": value}` or a list of `"table.key=value"` texts.
    fn read_set(&mut self, v: &Bound<'_, PyAny>, preset: &Preset) -> PyResult<()> {
        if let Ok(d) = v.cast::<PyDict>() {
            for (k, value) in d.iter() {
                let key: String = k.extract()?;
                let like = preset.value_of(&key).map_err(model_error)?;
                self.typed.push(Override {
                    value: from_py(&value, like.as_ref(), &key)?,
                    key,
                });
            }
            return Ok(());
        }
        if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
            self.set.extend(v.extract::<Vec<String>>()?);
            return Ok(());
        }
        if v.is_instance_of::<PyString>() {
            self.set.push(v.extract()?);
            return Ok(());
        }
        Err(pyo3::exceptions::PyTypeError::new_err(
            "set= takes a dict {'table.key': value} or a list of 'table.key=value' texts",
        ))
    }

    /// `preset` with these overrides, validated (messages name the keyword arguments).
    pub fn preset(&self, preset: &Preset) -> PyResult<Preset> {
        model::load::from_text_with(&preset.to_toml_string(), "<preset>", &self.set, &self.typed)
            .map_err(|e| model_error(e.naming(&NAMES)))
    }

    /// The simulation options of `preset` with β and γ.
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

    /// The simulated time of a run of `preset`: as given, else its burst plus 6 s.
    pub fn duration_of(&self, preset: &Preset) -> f64 {
        self.duration_s
            .unwrap_or_else(|| acmlab::run::default_duration_s(preset))
    }

    /// The base of many runs (a study's points, a fit's evaluations) on `preset`.
    pub fn study_base(&self, preset: &Preset) -> PyResult<(StudyBase, Preset)> {
        StudyBase::from_text(
            &preset.to_toml_string(),
            "<preset>",
            self.set.clone(),
            self.typed.clone(),
            self.beta,
            self.gamma,
            self.duration_s,
        )
        .map_err(|e| model_error(e.naming(&NAMES)))
    }
}
