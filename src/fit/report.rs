//! What a fit found: values with standard deviations from the Jacobian at the optimum and the
//! residual variance (infinite along a direction the data cannot see), correlations, the
//! condition number, and the warnings a careful user wants: two keys not separately
//! identifiable, a key at its bound, residuals so autocorrelated that the deviations are
//! optimistic.

use nalgebra034::{DMatrix, DVector};

use super::problem::{Curve, FitSpec, Nuisance};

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
    /// Recording time at which the burst starts, s.
    pub time_shift_s: FittedValue,
    /// The tracker's zero error (measured − model), °.
    pub angle_offset_deg: FittedValue,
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
    /// Solver starts, and how many of them ended at the best optimum found.
    pub starts: (usize, usize),
    /// The measured samples used (t, °), the fitted and the start model at them.
    #[serde(skip)]
    pub curves: Vec<(f64, f64, f64, f64)>,
}

/// Builds the report at the optimum.
#[allow(clippy::too_many_arguments)]
pub(super) fn summarise(
    spec: &FitSpec,
    samples: &[(f64, f64)],
    u: &[f64],
    keys: &[f64],
    (shift, offset): (f64, f64),
    jac_u: &DMatrix<f64>,
    _residuals: &DVector<f64>,
    start_residuals: &DVector<f64>,
    curves: &[Option<Curve>],
    termination: String,
    converged: bool,
    runs: usize,
    wall_time_s: f64,
) -> FitReport {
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
    let mut scaled = jac.clone();
    for j in 0..p {
        for i in 0..n {
            scaled[(i, j)] *= scale[j];
        }
    }
    let fitted = curves.first().cloned().flatten();
    let start = curves.get(1).cloned().flatten();
    let raw: Vec<f64> = fitted.as_ref().map_or(Vec::new(), |c| {
        samples
            .iter()
            .map(|&(t, y)| c.at(t - shift) + offset - y)
            .collect()
    });
    let ssr: f64 = raw.iter().map(|r| r * r).sum();
    let rms = (ssr / raw.len().max(1) as f64).sqrt();
    let max_abs = raw.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    let s2 = ssr / (n.saturating_sub(p)).max(1) as f64;

    let svd = scaled.clone().svd(false, true);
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
    let mut names: Vec<String> = spec.keys.iter().map(|k| k.key.clone()).collect();
    if spec.time_shift_s.is_free_value() {
        names.push("time_shift_s".into());
    }
    if spec.angle_offset_deg.is_free_value() {
        names.push("angle_offset_deg".into());
    }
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
    let rho1 = if raw.len() > 2 {
        let m = raw.iter().sum::<f64>() / raw.len() as f64;
        let var: f64 = raw.iter().map(|r| (r - m).powi(2)).sum();
        let cov1: f64 = raw.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum();
        if var > 0.0 { cov1 / var } else { 0.0 }
    } else {
        0.0
    };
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
    let time_shift_s = nuisance(spec.time_shift_s, "time_shift_s", shift);
    let angle_offset_deg = nuisance(spec.angle_offset_deg, "angle_offset_deg", offset);
    let start_rms = (start_residuals.iter().map(|r| r * r).sum::<f64>()
        / start_residuals.len().max(1) as f64)
        .sqrt();
    let curves = samples
        .iter()
        .map(|&(t, y)| {
            let f = fitted
                .as_ref()
                .map_or(f64::NAN, |c| c.at(t - shift) + offset);
            let s0 = start.as_ref().map_or(f64::NAN, |c| {
                c.at(t - spec.time_shift_s.start_value()) + spec.angle_offset_deg.start_value()
            });
            (t, y, f, s0)
        })
        .collect();
    FitReport {
        parameters,
        time_shift_s,
        angle_offset_deg,
        rms_deg: rms,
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
        starts: (1, 1),
        curves,
    }
}

impl FitReport {
    /// Records the multistart: `starts` solver starts, `at_best` of them ending at the best.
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
