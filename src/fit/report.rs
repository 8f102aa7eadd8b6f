//! What a fit found: values with standard deviations from the Jacobian at the optimum and the
//! residual variance (infinite along a direction the data cannot see), correlations, the
//! condition number, and the warnings a careful user wants: two keys not separately
//! identifiable, a key at its bound, residuals so autocorrelated that the deviations are
//! optimistic.

use nalgebra034::{DMatrix, DVector};

use super::problem::Curve;
use super::spec::{FitSpec, Nuisance};

/// One recording's share of a fit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RecordingFit {
    /// Its name (the file name).
    pub label: String,
    /// Recording time at which its burst starts, s.
    pub time_shift_s: FittedValue,
    /// Its tracker's zero error (measured − model), °.
    pub angle_offset_deg: FittedValue,
    /// Usable samples.
    pub n: usize,
    /// RMS of its residuals at the optimum, °.
    pub rms_deg: f64,
    /// Its largest residual, °.
    pub max_abs_deg: f64,
    /// RMS at the start values, °.
    pub start_rms_deg: f64,
    /// Its measured samples (t, °), the fitted and the start model at them.
    #[serde(skip)]
    pub curves: Vec<(f64, f64, f64, f64)>,
}

/// A fitted value with its start and standard deviation (in the key's unit).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FittedValue {
    /// Preset key, or `time_shift_s` / `angle_offset_deg`.
    pub key: String,
    /// Start value.
    pub start: f64,
    /// Fitted value.
    pub value: f64,
    /// Standard deviation (infinite along a null direction; 0 if held).
    pub std: f64,
    /// Whether it was estimated (nuisances may be held).
    pub free: bool,
}

/// The result of a fit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FitReport {
    /// The free keys.
    pub parameters: Vec<FittedValue>,
    /// Recording time at which the burst starts, s (the first recording's).
    pub time_shift_s: FittedValue,
    /// The tracker's zero error (measured − model), ° (the first recording's).
    pub angle_offset_deg: FittedValue,
    /// Every recording fitted, with its own nuisances and residuals.
    pub recordings: Vec<RecordingFit>,
    /// RMS of the residuals at the optimum, °.
    pub rms_deg: f64,
    /// Largest residual, °.
    pub max_abs_deg: f64,
    /// RMS at the start values, °.
    pub start_rms_deg: f64,
    /// Names of the estimated parameters, in the correlation matrix's order.
    pub estimated: Vec<String>,
    /// Their correlation matrix.
    pub correlation: Vec<Vec<f64>>,
    /// Condition number of the Jacobian with columns scaled by the values.
    pub condition_number: f64,
    /// Lag-1 autocorrelation of the residuals.
    pub residual_autocorrelation: f64,
    /// The solver's termination reason.
    pub termination: String,
    /// Whether the solver converged.
    pub converged: bool,
    /// Samples used.
    pub n: usize,
    /// Parameters estimated.
    pub p: usize,
    /// Model runs.
    pub runs: usize,
    /// Wall time, s.
    pub wall_time_s: f64,
    /// Warnings, one line each.
    pub warnings: Vec<String>,
    /// The fitted model's own estimated error on the first recording, ° RMS (its run against a
    /// companion at twice the step; None if it could not be estimated).
    pub model_error_rms_deg: Option<f64>,
    /// Solver starts, and how many of them ended at the best optimum found.
    pub starts: (usize, usize),
    /// The first recording's measured samples (t, °), the fitted and the start model at them.
    #[serde(skip)]
    pub curves: Vec<(f64, f64, f64, f64)>,
}

/// The solver's end point and what was computed there.
pub(super) struct Optimum<'a> {
    /// Parameters in the solver's (unbounded) space.
    pub u: &'a [f64],
    /// The keys' fitted values.
    pub keys: &'a [f64],
    /// (time shift, angle offset) of each recording, fitted and at the start.
    pub nuisances: &'a [(f64, f64)],
    pub start_nuisances: &'a [(f64, f64)],
    /// Jacobian of the (loss-weighted) residuals in the solver's space.
    pub jacobian: &'a DMatrix<f64>,
    pub start_residuals: &'a DVector<f64>,
    /// Model curves of each recording with the fitted and with the start keys.
    pub fitted_curves: &'a [Option<Curve>],
    pub start_curves: &'a [Option<Curve>],
}

fn rms(r: &[f64]) -> f64 {
    (r.iter().map(|x| x * x).sum::<f64>() / r.len().max(1) as f64).sqrt()
}

/// Builds the report at the optimum.
pub(super) fn summarise(
    spec: &FitSpec,
    samples: &[Vec<(f64, f64)>],
    opt: Optimum<'_>,
    termination: String,
    converged: bool,
    runs: usize,
    wall_time_s: f64,
) -> FitReport {
    let (u, keys, jac_u) = (opt.u, opt.keys, opt.jacobian);
    let nk = spec.keys.len();
    let (n, p) = (jac_u.nrows(), jac_u.ncols());
    // The Jacobian in the keys' own units, then scaled by their magnitudes.
    let mut jac = jac_u.clone();
    let mut scale = vec![1.0; p];
    for (j, k) in spec.keys.iter().enumerate() {
        let s = 1.0 / (1.0 + (-u[j]).exp());
        let dtheta_du = (k.upper - k.lower) * s * (1.0 - s);
        for i in 0..n {
            jac[(i, j)] /= dtheta_du.max(1e-300);
        }
        scale[j] = keys[j].abs().max(1e-300);
    }
    // Per recording: (t, measured, fitted, start) and the raw residuals at the optimum.
    let per_recording: Vec<Vec<(f64, f64, f64, f64)>> = samples
        .iter()
        .enumerate()
        .map(|(r, samples)| {
            let (shift, offset) = opt.nuisances[r];
            let (s_shift, s_offset) = opt.start_nuisances[r];
            let fitted = opt.fitted_curves.get(r).cloned().flatten();
            let start = opt.start_curves.get(r).cloned().flatten();
            samples
                .iter()
                .map(|&(t, y)| {
                    let f = fitted
                        .as_ref()
                        .map_or(f64::NAN, |c| c.at(t - shift) + offset);
                    let s0 = start
                        .as_ref()
                        .map_or(f64::NAN, |c| c.at(t - s_shift) + s_offset);
                    (t, y, f, s0)
                })
                .collect()
        })
        .collect();
    let raw: Vec<f64> = per_recording
        .iter()
        .flatten()
        .map(|&(_, y, f, _)| f - y)
        .collect();
    let ssr: f64 = raw.iter().map(|r| r * r).sum();
    let rms_all = (ssr / raw.len().max(1) as f64).sqrt();
    let max_abs = raw.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    let Deviations {
        std,
        corr,
        condition,
    } = deviations(&jac, &scale, ssr);
    let names = spec.parameter_names();
    let mut warnings = Vec::new();
    for a in 0..p {
        for b in (a + 1)..p {
            if corr[a][b].abs() > 0.95 {
                warnings.push(format!(
                    "{} and {} are not separately identifiable from this measurement (correlation {:+.3}{})",
                    names[a],
                    names[b],
                    corr[a][b],
                    if std[a].is_infinite() || std[b].is_infinite() {
                        ": the data sees only a combination of them"
                    } else {
                        ""
                    }
                ));
            }
        }
    }
    for (j, k) in spec.keys.iter().enumerate() {
        let span = k.upper - k.lower;
        if keys[j] - k.lower < 1e-3 * span || k.upper - keys[j] < 1e-3 * span {
            warnings.push(format!(
                "{} = {} is at its bound ({} … {}): widen --bounds or fix it",
                k.key, keys[j], k.lower, k.upper
            ));
        }
    }
    // Lag-1 autocorrelation within each recording (not across their joins), the largest.
    let rho1 = per_recording
        .iter()
        .map(|rec| {
            let r: Vec<f64> = rec.iter().map(|&(_, y, f, _)| f - y).collect();
            if r.len() <= 2 {
                return 0.0;
            }
            let m = r.iter().sum::<f64>() / r.len() as f64;
            let var: f64 = r.iter().map(|x| (x - m).powi(2)).sum();
            let cov1: f64 = r.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum();
            if var > 0.0 { cov1 / var } else { 0.0 }
        })
        .fold(0.0f64, f64::max);
    if rho1 > 0.5 {
        warnings.push(format!(
            "the residuals are strongly autocorrelated (lag-1 {rho1:.2}): the model misses a systematic part and the standard deviations are optimistic"
        ));
    }
    if !converged {
        warnings.push(format!("the solver did not converge: {termination}"));
    }
    let value = |key: &str, start: f64, value: f64, std: f64, free: bool| FittedValue {
        key: key.to_string(),
        start,
        value,
        std,
        free,
    };
    let parameters = spec
        .keys
        .iter()
        .enumerate()
        .map(|(j, k)| value(&k.key, k.start, keys[j], std[j], true))
        .collect();
    let mut col = nk;
    let mut nuisance = |n: Nuisance, name: &str, v: f64| {
        if n.is_free_value() {
            col += 1;
            value(name, n.start_value(), v, std[col - 1], true)
        } else {
            value(name, v, v, 0.0, false)
        }
    };
    let mut start_row = 0;
    let recordings: Vec<RecordingFit> = spec
        .recordings
        .iter()
        .zip(per_recording)
        .enumerate()
        .map(|(r, (rec, curves))| {
            let (shift, offset) = opt.nuisances[r];
            let time_shift_s = nuisance(rec.time_shift_s, "time_shift_s", shift);
            let angle_offset_deg = nuisance(rec.angle_offset_deg, "angle_offset_deg", offset);
            let res: Vec<f64> = curves.iter().map(|&(_, y, f, _)| f - y).collect();
            let n = curves.len();
            let start: Vec<f64> = opt
                .start_residuals
                .iter()
                .skip(start_row)
                .take(n)
                .copied()
                .collect();
            start_row += n;
            RecordingFit {
                label: rec.label.clone(),
                time_shift_s,
                angle_offset_deg,
                n,
                rms_deg: rms(&res),
                max_abs_deg: res.iter().fold(0.0f64, |m, r| m.max(r.abs())),
                start_rms_deg: rms(&start),
                curves,
            }
        })
        .collect();
    let start_rms = rms(opt.start_residuals.as_slice());
    let first = recordings.first();
    let time_shift_s = first.map_or_else(
        || value("time_shift_s", 0.0, 0.0, 0.0, false),
        |r| r.time_shift_s.clone(),
    );
    let angle_offset_deg = first.map_or_else(
        || value("angle_offset_deg", 0.0, 0.0, 0.0, false),
        |r| r.angle_offset_deg.clone(),
    );
    let curves = first.map(|r| r.curves.clone()).unwrap_or_default();
    FitReport {
        parameters,
        time_shift_s,
        angle_offset_deg,
        recordings,
        rms_deg: rms_all,
        max_abs_deg: max_abs,
        start_rms_deg: start_rms,
        estimated: names,
        correlation: corr,
        condition_number: condition,
        residual_autocorrelation: rho1,
        termination,
        converged,
        n,
        p,
        runs,
        wall_time_s,
        warnings,
        model_error_rms_deg: None,
        starts: (1, 1),
        curves,
    }
}

impl FitReport {
    /// Records the multistart: `starts` solver starts, `at_best` of them ending at the best.
    /// Records the fitted model's own error estimate, warning when it exceeds a tenth of the
    /// fit's RMS residual (then the step, not the data, limits the fit).
    pub(super) fn with_model_error(mut self, e: Option<(f64, f64)>) -> Self {
        if let Some((rms, dt)) = e {
            self.model_error_rms_deg = Some(rms);
            if rms > 0.1 * self.rms_deg {
                self.warnings.push(format!(
                    "the model's own estimated error ({rms:.4}° RMS at dt = {dt} s) exceeds a tenth of the fit's RMS residual ({:.4}°): the step, not the data, may limit the fit; give a finer --dt",
                    self.rms_deg
                ));
            }
        }
        self
    }

    pub(super) fn with_starts(mut self, starts: usize, at_best: usize) -> Self {
        self.starts = (starts, at_best);
        if starts > 1 && at_best < starts {
            self.warnings.push(format!(
                "{} of {starts} starts ended elsewhere (local minima): the best is reported",
                starts - at_best
            ));
        }
        self
    }
}

impl Nuisance {
    pub(super) fn is_free_value(self) -> bool {
        matches!(self, Self::Free(_))
    }
    pub(super) fn start_value(self) -> f64 {
        match self {
            Self::Free(v) | Self::Fixed(v) => v,
        }
    }
}

/// Standard deviations, correlations and condition number of least-squares estimates.
pub(super) struct Deviations {
    /// One standard deviation per parameter, in its unit (∞ along a direction the data does
    /// not see).
    pub std: Vec<f64>,
    /// Correlations.
    pub corr: Vec<Vec<f64>>,
    /// Condition number of the scaled Jacobian.
    pub condition: f64,
}

/// The deviations of the estimates from the residuals' Jacobian `jac` (n × p, in the
/// parameters' own units) and the residual sum of squares `ssr`: covariance s²·(JᵀJ)⁻¹ with
/// s² = ssr / (n − p), over the directions the data sees; `scale` (the parameters'
/// magnitudes) scales the columns for the decomposition only.
pub(super) fn deviations(jac: &DMatrix<f64>, scale: &[f64], ssr: f64) -> Deviations {
    let (n, p) = (jac.nrows(), jac.ncols());
    let s2 = ssr / (n.saturating_sub(p)).max(1) as f64;

    let mut scaled = jac.clone();
    for j in 0..p {
        for i in 0..n {
            scaled[(i, j)] *= scale[j];
        }
    }
    let svd = scaled.svd(false, true);
    let sv = svd.singular_values.clone();
    let v_t = svd.v_t.clone().unwrap_or_else(|| DMatrix::identity(p, p));
    let smax = sv.iter().fold(0.0f64, |m, s| m.max(*s));
    let smin = sv.iter().fold(f64::INFINITY, |m, s| m.min(*s));
    let condition = if smin > 0.0 {
        smax / smin
    } else {
        f64::INFINITY
    };
    let null_tol = 1e-7 * smax;
    // Covariance of the scaled parameters: V Σ⁻² Vᵀ s², over the directions the data sees.
    let mut cov = DMatrix::<f64>::zeros(p, p);
    let mut null: Vec<Vec<f64>> = Vec::new();
    for k in 0..sv.len() {
        let v: Vec<f64> = (0..p).map(|j| v_t[(k, j)]).collect();
        if sv[k] <= null_tol {
            null.push(v);
            continue;
        }
        for a in 0..p {
            for b in 0..p {
                cov[(a, b)] += s2 * v[a] * v[b] / (sv[k] * sv[k]);
            }
        }
    }
    let mut std: Vec<f64> = (0..p).map(|j| cov[(j, j)].sqrt() * scale[j]).collect();
    let mut corr = vec![vec![0.0; p]; p];
    for a in 0..p {
        for b in 0..p {
            let d = (cov[(a, a)] * cov[(b, b)]).sqrt();
            corr[a][b] = if d > 0.0 { cov[(a, b)] / d } else { 0.0 };
        }
    }
    for v in &null {
        for a in 0..p {
            if v[a].abs() > 1e-3 {
                std[a] = f64::INFINITY;
                for b in 0..p {
                    if b != a && v[b].abs() > 1e-3 {
                        // Along a null direction the estimates move together as v does.
                        corr[a][b] = (v[a] * v[b]).signum();
                    }
                }
            }
        }
    }
    Deviations {
        std,
        corr,
        condition,
    }
}

fn finite_or_null(v: f64) -> serde_json::Value {
    if v.is_finite() {
        serde_json::json!(v)
    } else {
        serde_json::Value::Null
    }
}

/// What `acmlab fit --json` writes: the fitted keys with their starts and deviations, the
/// nuisances, the fit's quality, each recording's part and the held-out validations (a
/// deviation that is not finite is null).
pub fn report_json(report: &FitReport, validations: &[super::Validation]) -> serde_json::Value {
    serde_json::json!({
        "parameters": report.parameters.iter().map(|p| (p.key.clone(), serde_json::json!({"start": p.start, "value": p.value, "std": finite_or_null(p.std)}))).collect::<serde_json::Map<_, _>>(),
        "time_shift_s": report.time_shift_s.value,
        "time_shift_std_s": finite_or_null(report.time_shift_s.std),
        "angle_offset_deg": report.angle_offset_deg.value,
        "angle_offset_std_deg": finite_or_null(report.angle_offset_deg.std),
        "rms_deg": report.rms_deg,
        "max_abs_deg": report.max_abs_deg,
        "start_rms_deg": report.start_rms_deg,
        "estimated": report.estimated,
        "correlation": report.correlation,
        "condition_number": finite_or_null(report.condition_number),
        "residual_autocorrelation": report.residual_autocorrelation,
        "termination": report.termination,
        "converged": report.converged,
        "n": report.n,
        "p": report.p,
        "runs": report.runs,
        "starts": report.starts.0,
        "starts_at_best": report.starts.1,
        "wall_time_s": report.wall_time_s,
        "warnings": report.warnings,
        "model_error_rms_deg": report.model_error_rms_deg,
        "recordings": report.recordings.iter().map(|r| serde_json::json!({
            "label": r.label,
            "n": r.n,
            "time_shift_s": r.time_shift_s.value,
            "time_shift_std_s": finite_or_null(r.time_shift_s.std),
            "angle_offset_deg": r.angle_offset_deg.value,
            "angle_offset_std_deg": finite_or_null(r.angle_offset_deg.std),
            "rms_deg": r.rms_deg,
            "max_abs_deg": r.max_abs_deg,
            "start_rms_deg": r.start_rms_deg,
        })).collect::<Vec<_>>(),
        "validation": validations.iter().map(|v| serde_json::json!({
            "label": v.label,
            "n": v.n,
            "rms_deg": v.rms_deg,
            "start_rms_deg": v.start_rms_deg,
            "max_abs_deg": v.max_abs_deg,
            "time_shift_s": v.time_shift_s,
            "angle_offset_deg": v.angle_offset_deg,
        })).collect::<Vec<_>>(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviations_of_a_straight_line_fit_are_the_textbook_ones() {
        // y = a + b·x at x = 0 … 9: the residuals' Jacobian is [1, x]; with the residual sum
        // of squares S, cov = S/(n − 2)·(XᵀX)⁻¹, solved here by hand.
        let x: Vec<f64> = (0..10).map(f64::from).collect();
        let n = x.len() as f64;
        let jac = DMatrix::from_fn(x.len(), 2, |i, j| if j == 0 { 1.0 } else { x[i] });
        let ssr = 0.37;
        let (sx, sxx) = (x.iter().sum::<f64>(), x.iter().map(|v| v * v).sum::<f64>());
        let det = n * sxx - sx * sx;
        let s2 = ssr / (n - 2.0);
        let (var_a, var_b, cov_ab) = (s2 * sxx / det, s2 * n / det, -s2 * sx / det);
        for scale in [[1.0, 1.0], [3.0, 0.01]] {
            let d = deviations(&jac, &scale, ssr);
            assert!(
                (d.std[0] - var_a.sqrt()).abs() < 1e-12 * var_a.sqrt(),
                "{:?}",
                d.std
            );
            assert!(
                (d.std[1] - var_b.sqrt()).abs() < 1e-12 * var_b.sqrt(),
                "{:?}",
                d.std
            );
            let rho = cov_ab / (var_a * var_b).sqrt();
            assert!(
                (d.corr[0][1] - rho).abs() < 1e-12,
                "{} against {rho}",
                d.corr[0][1]
            );
        }
        // A column the data cannot tell from another: infinite deviations.
        let twin = DMatrix::from_fn(x.len(), 2, |_, _| 1.0);
        assert!(
            deviations(&twin, &[1.0, 1.0], ssr)
                .std
                .iter()
                .all(|s| s.is_infinite())
        );
    }
}
