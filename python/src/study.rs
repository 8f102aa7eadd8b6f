//! `study` and `sweep`: many runs on the library's pool, their table handed over column by
//! column with the CLI's names and values (the study's cells parsed back exactly as written).

use std::path::PathBuf;

use acmlab::study::Shard;
use acmlab::study::session::{StudyError, StudyRun, StudySpec, default_jobs};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::base::Base;
use crate::detached;
use crate::errors::{Kind, error};
use crate::preset::{Preset, preset_or_default};

/// A study's error as the Python exception a caller expects.
pub fn study_error(e: StudyError) -> PyErr {
    match e {
        StudyError::Input(m) => error(Kind::Spec, m),
        StudyError::Output(m) | StudyError::Table(m) => error(Kind::Output, m),
        StudyError::Cancelled(m) => error(Kind::Simulation, m),
    }
}

/// A table's columns as Python values: integers, numbers (NaN where a cell says so) or text —
/// the types `pandas.read_csv` gives the CLI's file.
pub fn columns<'py>(
    py: Python<'py>,
    header: &[String],
    rows: &acmlab::study::table::Rows,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (c, name) in header.iter().enumerate() {
        let cells: Vec<&str> = rows
            .values()
            .map(|r| r.get(c).map_or("", String::as_str))
            .collect();
        if let Some(ints) = cells
            .iter()
            .map(|s| s.parse::<i64>().ok())
            .collect::<Option<Vec<i64>>>()
            .filter(|v| !v.is_empty())
        {
            out.set_item(name, ints.into_pyarray(py))?;
        } else if let Some(numbers) = cells
            .iter()
            .map(|s| s.parse::<f64>().ok())
            .collect::<Option<Vec<f64>>>()
        {
            out.set_item(name, numbers.into_pyarray(py))?;
        } else {
            out.set_item(name, PyList::new(py, cells)?)?;
        }
    }
    Ok(out)
}

/// Runs a study of `vary` (`KEY=LEVELS` texts, as `--vary`) on `preset` with the shared
/// keyword arguments; writes `out` (a temporary file if None) as the CLI does and returns
/// `{header, columns}` of its table.
#[pyfunction]
#[pyo3(signature = (vary, preset=None, base=None, sample=None, method=None, seed=None, jobs=None, out=None, resume=false, plot=None, chart_output=None, progress=None, second_order=false))]
#[allow(clippy::too_many_arguments)]
pub fn study<'py>(
    py: Python<'py>,
    vary: Vec<String>,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    sample: Option<String>,
    method: Option<String>,
    seed: Option<u64>,
    jobs: Option<usize>,
    out: Option<PathBuf>,
    resume: bool,
    plot: Option<PathBuf>,
    chart_output: Option<String>,
    progress: Option<&Bound<'py, PyAny>>,
    second_order: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let start = preset_or_default(preset);
    let kw = Base::extract(base, &start)?;
    let spec = StudySpec::build(&vary, None, sample, method, seed)
        .and_then(|s| s.with_second_order(second_order))
        .map_err(study_error)?;
    let (mut study_base, base_preset) = kw.study_base(&start)?;
    let jobs = match jobs {
        Some(n) if !(1..=1024).contains(&n) => {
            return Err(error(Kind::Spec, format!("jobs = {n}: allowed 1 … 1024")));
        }
        Some(n) => n,
        None => default_jobs(),
    };
    let scratch = match &out {
        Some(_) => None,
        None => Some(tempfile::tempdir().map_err(|e| error(Kind::Output, e))?),
    };
    let out = match (&out, &scratch) {
        (Some(p), _) => p.clone(),
        (None, Some(dir)) => dir.path().join("study.csv"),
        (None, None) => unreachable!("a scratch folder is made when out is None"),
    };
    if let Some(p) = &plot {
        acmlab::io::AtomicFile::check_writable(p).map_err(|e| error(Kind::Output, e))?;
    }
    let chart_output = chart_output.unwrap_or_default();
    let result = detached::run(py, progress, |watch| {
        study_base.cancel = Some(watch.cancel.clone());
        let run = StudyRun {
            spec: &spec,
            base: &study_base,
            base_preset: &base_preset,
            shard: Shard::default(),
            jobs,
            out: &out,
            resume,
        };
        let result = run.run(|_| {}, &|d, t| watch.set(d as u64, t as u64))?;
        let whole = result
            .whole(&run)
            .finish(plot.as_deref(), &chart_output)
            .map_err(|e| StudyError::Input(e.to_string()))?;
        Ok::<_, StudyError>((result, whole))
    })?;
    let (result, _whole) = result.map_err(study_error)?;
    let dict = PyDict::new(py);
    dict.set_item("header", result.header.clone())?;
    dict.set_item("columns", columns(py, &result.header, &result.rows)?)?;
    dict.set_item("design", spec.design.label())?;
    dict.set_item(
        "keys",
        spec.factors
            .iter()
            .map(|f| f.key.clone())
            .collect::<Vec<_>>(),
    )?;
    dict.set_item(
        "outcomes",
        (
            result.outcomes.ok,
            result.outcomes.invalid,
            result.outcomes.failed,
        ),
    )?;
    if let Some(line) = result.nothing_ok(&out).filter(|_| scratch.is_none()) {
        dict.set_item("warning", line)?;
    }
    Ok(dict)
}

/// A frequency sweep of `preset` (with the shared keyword arguments): `points` frequencies
/// from `start` to `stop`, Hz, log-spaced; returns `{header, columns}` of `sweep --csv`.
#[pyfunction]
#[pyo3(signature = (preset=None, base=None, start=0.1, stop=20.0, points=40, decay=4.0, jobs=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    start: f64,
    stop: f64,
    points: usize,
    decay: f64,
    jobs: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let check = |name: &str, v: f64, lo: f64, hi: f64, unit: &str| {
        if v.is_finite() && (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(error(
                Kind::Spec,
                format!("{name} = {v}: must be within {lo} … {hi} {unit}"),
            ))
        }
    };
    check("start", start, 1e-3, 200.0, "Hz")?;
    check("stop", stop, start, 200.0, "Hz")?;
    check("decay", decay, 0.0, 60.0, "s")?;
    if !(1..=500).contains(&points) {
        return Err(error(
            Kind::Spec,
            format!("points = {points}: must be within 1 … 500"),
        ));
    }
    let first = preset_or_default(preset);
    let mut kw = Base::extract(base, &first)?;
    // As `acmlab sweep`: 750 V and 10 cycles unless given.
    for (key, value) in [
        ("excitation.voltage_amplitude_v", toml::Value::Float(750.0)),
        ("excitation.cycles", toml::Value::Integer(10)),
    ] {
        if !kw.typed.iter().any(|o| o.key == key) {
            kw.typed.insert(
                0,
                acmlab::model::Override {
                    key: key.into(),
                    value,
                },
            );
        }
    }
    kw.typed.push(acmlab::model::Override::float(
        "excitation.frequency_hz",
        stop,
    ));
    let preset = kw.preset(&first)?;
    let frequencies = acmlab::sweep::log_frequencies(start, stop, points);
    let threads = jobs.unwrap_or_else(default_jobs).clamp(1, 1024);
    let total = frequencies.len() as u64;
    let swept = detached::run(py, progress, |watch| {
        acmlab::sweep::sweep_cancellable(
            &preset,
            &frequencies,
            decay,
            threads,
            &|done| watch.set(done as u64, total),
            &watch.cancel,
        )
    })?
    .map_err(|e| error(Kind::Simulation, e))?;
    let table = acmlab::sweep::to_table(&swept);
    let dict = PyDict::new(py);
    dict.set_item("header", table.columns.clone())?;
    dict.set_item("columns", crate::simulate::columns(py, &table)?)?;
    Ok(dict)
}
