//! Solving a fit: input checks, the Levenberg–Marquardt starts, the report at the best
//! optimum; and the prediction of a held-out recording.

use std::time::Instant;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra034::DVector;

use super::problem::{Problem, to_unbounded};
use super::report::{FitReport, summarise};
use super::spec::{FitError, FitSpec, Recording};
use crate::study::{Factor, Level};

/// Fits `spec`.
pub fn fit(spec: &FitSpec) -> Result<FitReport, FitError> {
    let started = Instant::now();
    if spec.recordings.is_empty() {
        return Err(FitError::Input("a fit needs at least one recording".into()));
    }
    let samples: Vec<Vec<(f64, f64)>> = spec
        .recordings
        .iter()
        .map(Recording::usable_samples)
        .collect();
    let np = spec.parameter_names().len();
    let n: usize = samples.iter().map(Vec::len).sum();
    if n < (4 * np).max(20) {
        return Err(FitError::Input(format!(
            "the measurement has {n} usable samples: a fit of {np} parameters needs at least {}",
            (4 * np).max(20)
        )));
    }
    if let Some((r, _)) = spec
        .recordings
        .iter()
        .zip(&samples)
        .find(|(_, s)| s.len() < 10)
    {
        return Err(FitError::Input(format!(
            "{}: fewer than 10 usable samples",
            r.label
        )));
    }
    for k in &spec.keys {
        if k.lower.partial_cmp(&k.upper) != Some(std::cmp::Ordering::Less)
            || !(k.lower..=k.upper).contains(&k.start)
        {
            return Err(FitError::Input(format!(
                "{}: the bounds {} … {} do not hold the start {}",
                k.key, k.lower, k.upper, k.start
            )));
        }
    }
    let mut u0: Vec<f64> = spec
        .keys
        .iter()
        .map(|k| to_unbounded(k.start, k.lower, k.upper))
        .collect();
    for r in &spec.recordings {
        for n in [r.time_shift_s, r.angle_offset_deg] {
            if n.is_free() {
                u0.push(n.value());
            }
        }
    }
    let problem = Problem::new(spec, samples, &u0);
    let start_residuals = problem
        .residuals()
        .ok_or_else(|| FitError::Failed("the model cannot run at the start values".into()))?;
    let start_u = u0.clone();
    let mut starts = vec![u0];
    if spec.starts > 1 && !spec.keys.is_empty() {
        let factors: Vec<Factor> = spec
            .keys
            .iter()
            .map(|k| Factor {
                key: k.key.clone(),
                levels: crate::study::Levels::Linear {
                    from: 0.0,
                    to: 1.0,
                    count: None,
                },
            })
            .collect();
        let lhs = crate::study::design::plan(
            &factors,
            crate::study::Design::Lhs { n: spec.starts - 1 },
            spec.seed,
        )
        .map_err(|e| FitError::Input(e.to_string()))?;
        for point in lhs.unit.unwrap_or_default() {
            let mut u = start_u.clone();
            for (j, k) in spec.keys.iter().enumerate() {
                // Inside the bounds, away from their edges.
                let p = k.lower + (0.05 + 0.9 * point[j]) * (k.upper - k.lower);
                u[j] = to_unbounded(p, k.lower, k.upper);
            }
            starts.push(u);
        }
    }
    let solver = LevenbergMarquardt::new()
        .with_xtol(1e-8)
        .with_ftol(1e-10)
        .with_patience(spec.patience.max(1));
    let mut problem = problem;
    let mut ends: Vec<(f64, Vec<f64>, levenberg_marquardt::TerminationReason)> = Vec::new();
    for u in &starts {
        problem.set_params(&DVector::from_vec(u.clone()));
        let (p, lm) = solver.minimize(problem);
        problem = p;
        let cost = if lm.objective_function.is_finite() {
            lm.objective_function
        } else {
            f64::INFINITY
        };
        ends.push((cost, problem.u.as_slice().to_vec(), lm.termination));
    }
    let best = ends
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.0.total_cmp(&b.1.0))
        .map_or(0, |(i, _)| i);
    let best_cost = ends[best].0;
    let at_best = ends
        .iter()
        .filter(|e| (e.0 - best_cost).abs() <= 1e-6 * best_cost.max(1e-300))
        .count();
    let best_u = ends[best].1.clone();
    let lm_termination = ends.swap_remove(best).2;
    problem.set_params(&DVector::from_vec(best_u));
    let u = problem.u.as_slice().to_vec();
    let jac = problem.jacobian();
    let residuals = problem.residuals();
    let cancelled = spec
        .cancel
        .as_ref()
        .is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed));
    if cancelled {
        return Err(FitError::Failed("the fit was cancelled".into()));
    }
    let (Some(jac), Some(_)) = (jac, residuals) else {
        return Err(FitError::Failed(format!(
            "the fit did not converge ({lm_termination:?}): the model failed to run near the optimum"
        )));
    };
    let keys = problem.keys_at(&u);
    let nuisances = problem.nuisances_at(&u);
    let start_keys = problem.keys_at(&start_u);
    let start_nuisances = problem.nuisances_at(&start_u);
    let durations: Vec<f64> = problem
        .durations_s(&nuisances)
        .into_iter()
        .zip(problem.durations_s(&start_nuisances))
        .map(|(a, b)| a.max(b))
        .collect();
    let mut curves = problem.curves(&[keys.clone(), start_keys], &durations);
    let start_curves = curves.pop().unwrap_or_default();
    let fitted_curves = curves.pop().unwrap_or_default();
    let runs = *problem.runs.borrow();
    let model_error = super::problem::model_error(spec, 0, &keys, durations[0]);
    Ok(summarise(
        spec,
        &problem.samples,
        super::report::Optimum {
            u: &u,
            keys: &keys,
            nuisances: &nuisances,
            start_nuisances: &start_nuisances,
            jacobian: &jac,
            start_residuals: &start_residuals,
            fitted_curves: &fitted_curves,
            start_curves: &start_curves,
        },
        format!("{lm_termination:?}"),
        lm_termination.was_successful(),
        runs,
        started.elapsed().as_secs_f64(),
    )
    .with_starts(starts.len(), at_best)
    .with_model_error(model_error))
}

/// How the fitted keys predict a recording the fit did not see: the RMS with the start keys
/// and with the fitted ones, each with that recording's own best time shift and angle offset
/// (estimated, the keys held).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Validation {
    /// The recording's name.
    pub label: String,
    /// Usable samples.
    pub n: usize,
    /// RMS residual with the start keys, °.
    pub start_rms_deg: f64,
    /// RMS residual with the fitted keys, °.
    pub rms_deg: f64,
    /// Largest residual with the fitted keys, °.
    pub max_abs_deg: f64,
    /// Its time shift with the fitted keys, s.
    pub time_shift_s: f64,
    /// Its angle offset with the fitted keys, °.
    pub angle_offset_deg: f64,
    /// Measured samples (t, °), the fitted and the start model at them.
    #[serde(skip)]
    pub curves: Vec<(f64, f64, f64, f64)>,
}

/// Predicts `holdout` with the keys of `spec` at their start values and at the values `report`
/// fitted: only the recording's time shift and angle offset are estimated.
pub fn validate(
    spec: &FitSpec,
    report: &FitReport,
    holdout: &Recording,
) -> Result<Validation, FitError> {
    let held = |values: &[f64]| -> Result<FitReport, FitError> {
        let mut r = holdout.clone();
        for (k, &v) in spec.keys.iter().zip(values) {
            let o = r
                .base
                .override_for(&k.key, &Level::Number(v))
                .map_err(FitError::Input)?;
            r.base.typed.push(o);
        }
        fit(&FitSpec {
            recordings: vec![r],
            keys: Vec::new(),
            loss: spec.loss,
            jobs: spec.jobs,
            cancel: spec.cancel.clone(),
            progress: spec.progress.clone(),
            starts: 1,
            seed: spec.seed,
            fd_step: spec.fd_step,
            patience: spec.patience,
            extrapolate: spec.extrapolate,
        })
    };
    let starts: Vec<f64> = spec.keys.iter().map(|k| k.start).collect();
    let fitted: Vec<f64> = report.parameters.iter().map(|p| p.value).collect();
    let at_start = held(&starts)?;
    let at_fit = held(&fitted)?;
    let curves = at_fit
        .curves
        .iter()
        .zip(&at_start.curves)
        .map(|(f, s)| (f.0, f.1, f.2, s.2))
        .collect();
    Ok(Validation {
        label: holdout.label.clone(),
        n: at_fit.n,
        start_rms_deg: at_start.rms_deg,
        rms_deg: at_fit.rms_deg,
        max_abs_deg: at_fit.max_abs_deg,
        time_shift_s: at_fit.time_shift_s.value,
        angle_offset_deg: at_fit.angle_offset_deg.value,
        curves,
    })
}
