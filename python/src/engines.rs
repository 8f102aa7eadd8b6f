//! What the Python package needs to run a study on an engine of the user's (a dask cluster,
//! a process or thread pool, a Ray pool): the study described as plain text, rebuilt in a
//! worker and run there chunk by chunk, each chunk kept as a part file and the parts merged —
//! the library's `study::task`, converted.

use std::path::PathBuf;

use acmlab::study::Shard;
use acmlab::study::session::{StudyRun, StudySpec};
use acmlab::study::task::{self, StudyTask as Task};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::base::Base;
use crate::detached;
use crate::preset::{Preset, preset_or_default};
use crate::study::{columns, study_error};

/// Describes the study of `vary` on `preset` (checked as `study` checks it) as plain data:
/// `{spec, spec_hash, total_points, columns, manifest}`.
#[pyfunction]
#[pyo3(signature = (vary, preset=None, base=None, sample=None, method=None, seed=None, second_order=false))]
#[allow(clippy::too_many_arguments)]
pub fn study_task<'py>(
    py: Python<'py>,
    vary: Vec<String>,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    sample: Option<String>,
    method: Option<String>,
    seed: Option<u64>,
    second_order: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let start = preset_or_default(preset);
    let kw = Base::extract(base, &start)?;
    let spec = StudySpec::build(&vary, None, sample, method, seed)
        .and_then(|s| s.with_second_order(second_order))
        .map_err(study_error)?;
    let (study_base, base_preset) = kw.study_base(&start)?;
    let run = StudyRun {
        spec: &spec,
        base: &study_base,
        base_preset: &base_preset,
        shard: Shard::default(),
        jobs: 1,
        out: std::path::Path::new(""),
        resume: false,
    };
    let text = task::describe(&run).map_err(study_error)?;
    let out = PyDict::new(py);
    out.set_item("spec", text.spec)?;
    out.set_item("spec_hash", text.spec_hash)?;
    out.set_item("total_points", text.total_points)?;
    out.set_item("columns", text.columns)?;
    out.set_item("manifest", text.manifest)?;
    out.set_item("design", spec.design.label())?;
    out.set_item(
        "keys",
        spec.factors
            .iter()
            .map(|f| f.key.clone())
            .collect::<Vec<_>>(),
    )?;
    Ok(out)
}

/// A study rebuilt from its spec text in this process, to run its points.
#[pyclass(frozen, module = "acmlab._acmlab")]
pub struct StudyTask {
    task: Task,
}

#[pymethods]
impl StudyTask {
    /// Rebuilds the study of `spec` (the text `study_task` gave).
    #[new]
    fn new(py: Python<'_>, spec: String) -> PyResult<Self> {
        let task = py
            .detach(|| Task::from_spec_text(&spec))
            .map_err(study_error)?;
        Ok(Self { task })
    }

    /// The spec's hash.
    #[getter]
    fn spec_hash(&self) -> String {
        self.task.spec_hash.clone()
    }

    /// Runs the points `indices` at one thread, the GIL released (Ctrl-C stops it); returns
    /// their rows, the table's cells as text.
    fn run(&self, py: Python<'_>, indices: Vec<usize>) -> PyResult<Vec<Vec<String>>> {
        detached::run(py, None, |watch| {
            self.task.run(&indices, Some(watch.cancel.clone()))
        })?
        .map_err(study_error)
    }

    /// Rows for points an engine could not run, `reason` their status ("failed: …").
    fn failed_rows(&self, indices: Vec<usize>, reason: &str) -> Vec<Vec<String>> {
        self.task.failed_rows(&indices, reason)
    }

    /// Points of the study.
    #[getter]
    fn total_points(&self) -> usize {
        self.task.total_points()
    }
}

/// Writes one chunk's rows as a part file `path` (its manifest beside), atomically.
#[pyfunction]
pub fn write_part(
    py: Python<'_>,
    manifest: String,
    rows: Vec<Vec<String>>,
    path: PathBuf,
) -> PyResult<()> {
    py.detach(|| task::write_part(&manifest, &rows, &path))
        .map_err(study_error)
}

/// Merges the part files `parts` into `out` (refusing missing or doubled points) and writes
/// what a complete study writes; returns `{header, columns, outcomes}` of the table.
#[pyfunction]
#[pyo3(signature = (parts, out, plot=None, chart_output=None))]
pub fn merge_parts<'py>(
    py: Python<'py>,
    parts: Vec<PathBuf>,
    out: PathBuf,
    plot: Option<PathBuf>,
    chart_output: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let chart_output = chart_output.unwrap_or_default();
    let merged = py
        .detach(|| task::merge_parts(&parts, &out, plot.as_deref(), &chart_output))
        .map_err(study_error)?;
    let dict = PyDict::new(py);
    dict.set_item("header", merged.header.clone())?;
    dict.set_item("columns", columns(py, &merged.header, &merged.rows)?)?;
    let o = merged.manifest.outcomes.unwrap_or_default();
    dict.set_item("outcomes", (o.ok, o.invalid, o.failed))?;
    Ok(dict)
}
