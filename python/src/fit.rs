//! `fit`: preset keys calibrated to measured flap curves by the library's fit, the report
//! handed over as `acmlab fit --json` writes it, with the calibrated preset's TOML.

use acmlab::analysis::measured::{Measured, load_measured};
use acmlab::fit::damping_models::{Candidate, compare, ranking_json};
use acmlab::fit::{FD_STEP, FitError, FitSpec, Loss, PATIENCE};
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::base::Base;
use crate::detached;
use crate::errors::{Kind, error};
use crate::preset::{Preset, preset_or_default};

/// One measured recording from Python: a file, or time and angle arrays with a label.
#[derive(FromPyObject)]
pub enum MeasuredArg<'py> {
    /// A CSV/TSV file of time (s) and angle (°).
    Path(std::path::PathBuf),
    /// `(t_s, angle_deg, label)` as float64 arrays.
    Arrays(
        PyReadonlyArray1<'py, f64>,
        PyReadonlyArray1<'py, f64>,
        String,
    ),
}

// The signature's literal defaults are the library's (a text signature cannot name a constant).
const _: () = assert!(FD_STEP == 0.001 && PATIENCE == 30);

fn fit_error(e: FitError) -> PyErr {
    match e {
        FitError::Input(m) => error(Kind::Spec, m),
        FitError::Failed(m) => error(Kind::Simulation, m),
    }
}

/// Fits `free` keys of `preset` (with the shared keyword arguments) to `measured`; returns
/// `{report_json, preset_toml}`.
#[pyfunction]
#[pyo3(signature = (measured, free, preset=None, base=None, bounds=None, time_shift=None, angle_offset=None, starts=1, seed=1, huber=None, fd_step=0.001, patience=30, jobs=None, progress=None, damping_model=None))]
#[allow(clippy::too_many_arguments)]
pub fn fit<'py>(
    py: Python<'py>,
    measured: MeasuredArg<'py>,
    free: Vec<String>,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    bounds: Option<Vec<(String, f64, f64)>>,
    time_shift: Option<f64>,
    angle_offset: Option<f64>,
    starts: usize,
    seed: u64,
    huber: Option<f64>,
    fd_step: f64,
    patience: usize,
    jobs: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
    damping_model: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec_err = |m: String| error(Kind::Spec, m);
    let candidates = damping_model
        .as_deref()
        .map(Candidate::named)
        .transpose()
        .map_err(|e| spec_err(format!("damping_model: {e}")))?;
    if candidates.is_none() && free.is_empty() {
        return Err(spec_err(
            "free: no keys to fit (name some, or a damping_model)".to_string(),
        ));
    }
    if !(1..=1000).contains(&starts) {
        return Err(spec_err(format!("starts = {starts}: allowed 1 … 1000")));
    }
    if !(fd_step.is_finite() && (1e-8..=0.1).contains(&fd_step)) {
        return Err(spec_err(format!(
            "fd_step = {fd_step}: must be within 1e-8 … 0.1"
        )));
    }
    if !(1..=10_000).contains(&patience) {
        return Err(spec_err(format!(
            "patience = {patience}: allowed 1 … 10000"
        )));
    }
    if let Some(k) = huber
        && !(k.is_finite() && (1e-6..=90.0).contains(&k))
    {
        return Err(spec_err(format!("huber = {k}: must be within 1e-6 … 90 °")));
    }
    for (name, v) in [("time_shift", time_shift), ("angle_offset", angle_offset)] {
        if let Some(v) = v
            && !v.is_finite()
        {
            return Err(spec_err(format!("{name} = {v}: must be a finite number")));
        }
    }
    let (measured, label, source) = match measured {
        MeasuredArg::Path(path) => {
            let m = load_measured(&path).map_err(|e| error(Kind::Measurement, e))?;
            let bytes = std::fs::read(&path).unwrap_or_default();
            let label = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            let source = format!(
                "{} (FNV-1a {:016x})",
                path.display(),
                acmlab::study::table::fnv1a(&bytes)
            );
            (m, label, source)
        }
        MeasuredArg::Arrays(t, a, label) => {
            let (t, a) = (t.as_slice()?, a.as_slice()?);
            let m = Measured::from_arrays(t, a, &label).map_err(|e| error(Kind::Measurement, e))?;
            let source = format!(
                "{label} ({} samples from Python at {} … {} s)",
                t.len(),
                t.first().copied().unwrap_or(0.0),
                t.last().copied().unwrap_or(0.0)
            );
            (m, label, source)
        }
    };
    let start = preset_or_default(preset);
    let kw = Base::extract(base, &start)?;
    let (study_base, base_preset) = kw.study_base(&start)?;
    let keys = acmlab::fit::setup::free_keys(&base_preset, &free, &bounds.unwrap_or_default())
        .map_err(fit_error)?;
    let jobs = jobs
        .unwrap_or_else(acmlab::study::session::default_jobs)
        .clamp(1, 256);
    let outcome = detached::run(py, progress, |watch| {
        let recording =
            acmlab::fit::setup::recording(&label, study_base, measured, time_shift, angle_offset)
                .map_err(FitError::Input)?;
        let spec = FitSpec {
            recordings: vec![recording],
            keys,
            loss: huber.map_or(Loss::Squares, Loss::Huber),
            jobs,
            cancel: Some(watch.cancel.clone()),
            // The model runs, counted where the calling thread reads progress (total unknown).
            progress: Some(watch.done.clone()),
            starts,
            seed,
            fd_step,
            patience,
            extrapolate: false,
        };
        let (report, fitted_preset, ranking) = match &candidates {
            None => (acmlab::fit::fit(&spec)?, base_preset.clone(), None),
            Some(candidates) => {
                let (ranking, failed) = compare(&spec, &base_preset, candidates, &mut |_, _| {})?;
                let (best, with_model) = ranking.best_preset(&base_preset)?;
                (
                    best.report.clone(),
                    with_model,
                    Some(ranking_json(&ranking, &failed)),
                )
            }
        };
        let calibrated = acmlab::fit::calibrated_preset_from(
            &fitted_preset,
            &report,
            std::slice::from_ref(&source),
            std::slice::from_ref(&label),
        )?;
        Ok::<_, FitError>((report, calibrated, ranking))
    })?;
    let (report, calibrated, ranking) = outcome.map_err(fit_error)?;
    let json = acmlab::fit::report::report_json(&report, &[]);
    let dict = PyDict::new(py);
    if let Some(r) = ranking {
        dict.set_item(
            "damping_models_json",
            serde_json::to_string(&r).map_err(|e| error(Kind::Simulation, e))?,
        )?;
    }
    dict.set_item(
        "report_json",
        serde_json::to_string(&json).map_err(|e| error(Kind::Simulation, e))?,
    )?;
    dict.set_item("preset_toml", calibrated)?;
    Ok(dict)
}
