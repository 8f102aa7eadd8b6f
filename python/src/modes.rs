//! `modes`: the mechanism linearised at an operating point (the full cell's flap mode
//! identified from a free decay), handed over as `acmlab modes --json` writes it.

use acmlab::run::modes::{ModesError, modes_report};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::base::Base;
use crate::detached;
use crate::errors::{Kind, error};
use crate::preset::{Preset, preset_or_default};

/// The modes of `preset` (with the shared keyword arguments) with `held_voltage` V on both
/// MFCs (default 0: the start); the JSON text of `acmlab modes --json`.
#[pyfunction]
#[pyo3(signature = (preset=None, held_voltage=None, base=None))]
pub fn modes<'py>(
    py: Python<'py>,
    preset: Option<&Bound<'py, Preset>>,
    held_voltage: Option<f64>,
    base: Option<&Bound<'py, PyDict>>,
) -> PyResult<String> {
    let start = preset_or_default(preset);
    let preset = Base::extract(base, &start)?.preset(&start)?;
    let held = held_voltage.unwrap_or(0.0);
    let (lo, hi) = (
        preset.excitation.voltage_min_v,
        preset.excitation.voltage_max_v,
    );
    if !(held.is_finite() && (lo..=hi).contains(&held)) {
        return Err(error(
            Kind::Preset,
            format!("held_voltage = {held}: must be within {lo} … {hi} V"),
        ));
    }
    let report =
        detached::run(py, None, |_| modes_report(&preset, held))?.map_err(|e| match e {
            e @ ModesError::NoRoomForStep { .. } => error(Kind::Preset, e),
            other => error(Kind::Simulation, other),
        })?;
    serde_json::to_string(&report.to_json()).map_err(|e| error(Kind::Simulation, e))
}
