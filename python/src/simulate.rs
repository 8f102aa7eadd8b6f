//! `simulate`: one run through the library's run layer, as `acmlab simulate` makes it; its
//! series handed to numpy without a copy beyond one transpose of the recording.

use acmlab::excitation::Excitation;
use acmlab::run::{RunError, RunRequest};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::base::Base;
use crate::detached;
use crate::errors::{Kind, error};
use crate::preset::{Preset, preset_or_default};

/// A run's error as the Python exception: a start that fails on the input is a
/// `PresetError`, a failed step a `SimulationError`.
pub fn run_error(e: RunError) -> PyErr {
    match e {
        RunError::Start(e @ acmlab::sim::SimError::Geometry { .. }) => {
            error(Kind::Preset, format!("cannot start the simulation: {e}"))
        }
        RunError::Start(e) => error(
            Kind::Simulation,
            format!("cannot start the simulation: {e}"),
        ),
        other => error(Kind::Simulation, other),
    }
}

/// A table's columns as float64 arrays by name: the one transpose (the recording is
/// row-major, numpy wants columns), each handed over without a copy.
pub fn columns<'py>(py: Python<'py>, table: &acmlab::io::Table) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (i, name) in table.columns.iter().enumerate() {
        let column: Vec<f64> = table.rows.iter().map(|r| r[i]).collect();
        out.set_item(name, column.into_pyarray(py))?;
    }
    Ok(out)
}

/// Runs `preset` with the shared keyword arguments `base`; returns a dict: `columns` (the
/// CSV's names), `series` (name → float64 array), `summary_json` (what `simulate --json`
/// writes) and `regime` (the sentence `simulate` prints).
#[pyfunction]
#[pyo3(signature = (preset=None, base=None, estimate=true, progress=None))]
pub fn simulate<'py>(
    py: Python<'py>,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    estimate: bool,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let start = preset_or_default(preset);
    let base = Base::extract(base, &start)?;
    let preset = base.preset(&start)?;
    let options = base.options(&preset);
    let duration = base.duration_of(&preset);
    let run = detached::run(py, progress, |watch| {
        let mut report = |done: u64, total: u64| watch.set(done, total);
        RunRequest::simulate(&preset, options, duration, estimate)
            .progress(&mut report)
            .cancel(&watch.cancel)
            .run()
    })?
    .map_err(run_error)?;
    let sentence = run.analogue.as_ref().map_or_else(String::new, |a| {
        a.input_sentence(&Excitation::from_params(&preset.excitation))
    });
    let out = PyDict::new(py);
    let summary = serde_json::to_string(&run.simulate_json()).map_err(|e| {
        error(
            Kind::Simulation,
            format!("the summary does not serialise: {e}"),
        )
    })?;
    out.set_item("columns", run.table.columns.clone())?;
    out.set_item("series", columns(py, &run.table)?)?;
    out.set_item("summary_json", summary)?;
    out.set_item("regime", sentence)?;
    Ok(out)
}
