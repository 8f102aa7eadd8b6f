//! Each candidate fitted to the same recordings, and the fits ranked.

use super::super::report::FitReport;
use super::super::solve::fit;
use super::super::spec::{FitError, FitSpec, FreeKey};
use super::candidates::{Candidate, candidate_keys};
use crate::model::Preset;

/// One candidate's fit and its information criteria.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CandidateFit {
    /// The damping law.
    pub candidate: Candidate,
    /// The fit (values with standard deviations, residuals, warnings).
    pub report: FitReport,
    /// Samples n.
    pub n: usize,
    /// Parameters estimated k (the free keys and the nuisances).
    pub k: usize,
    /// Sum of squared residuals, °².
    pub rss_deg2: f64,
    /// Akaike's criterion n·ln(RSS/n) + 2k.
    pub aic: f64,
    /// The Bayesian (Schwarz) criterion n·ln(RSS/n) + k·ln n.
    pub bic: f64,
}

/// The candidates' fits, best first by BIC (ties by AIC).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Ranking {
    /// The fits, best first.
    pub fits: Vec<CandidateFit>,
}

impl Ranking {
    /// The best candidate's fit.
    pub fn best(&self) -> Option<&CandidateFit> {
        self.fits.first()
    }

    /// BIC of `fit` minus the best's (0 for the best; above 10: very strong evidence against).
    pub fn delta_bic(&self, fit: &CandidateFit) -> f64 {
        self.best().map_or(0.0, |b| fit.bic - b.bic)
    }

    /// AIC of `fit` minus the smallest AIC.
    pub fn delta_aic(&self, fit: &CandidateFit) -> f64 {
        let least = self
            .fits
            .iter()
            .map(|f| f.aic)
            .fold(f64::INFINITY, f64::min);
        fit.aic - least
    }
}

/// The numerics every run of a candidate's fit holds, so that each law is fitted at the
/// accuracy its own scheme reaches: the step (and whether the result is extrapolated) that
/// the preset's tolerance chooses for the first recording at the keys' start values. A
/// recording whose preset fixes its step keeps it. One step for the whole fit, since a step
/// chosen per run would jump between the Jacobian's runs.
fn numerics_for(
    recordings: &[super::super::spec::Recording],
    keys: &[FreeKey],
) -> Result<(Vec<crate::model::Override>, bool), FitError> {
    let Some(first) = recordings.first() else {
        return Ok((Vec::new(), false));
    };
    let factors: Vec<crate::study::Factor> = keys
        .iter()
        .map(|k| crate::study::Factor {
            key: k.key.clone(),
            levels: crate::study::Levels::List(Vec::new()),
        })
        .collect();
    let levels: Vec<crate::study::Level> = keys
        .iter()
        .map(|k| crate::study::Level::Number(k.start))
        .collect();
    let preset = first
        .base
        .preset_at(&factors, &levels)
        .map_err(FitError::Input)?;
    let Some(tolerance) = preset.simulation.step_tolerance_deg() else {
        return Ok((Vec::new(), false));
    };
    let duration = first
        .measured
        .t_s
        .iter()
        .copied()
        .filter(|t| t.is_finite())
        .fold(1.0, f64::max);
    let run = crate::run::RunRequest::new(&preset, first.base.options(&preset), duration)
        .tolerance(tolerance)
        .run()
        .map_err(|e| FitError::Failed(format!("choosing the step: {e}")))?;
    let extrapolated = run.error_estimate.is_some_and(|e| e.extrapolated);
    Ok((
        vec![crate::model::Override::float(
            "simulation.time_step_s",
            run.options.time_step_s,
        )],
        extrapolated,
    ))
}

/// The ranking as `acmlab fit --damping-model … --json` writes it (its `damping_models`): best
/// first, each law with its criteria, their differences to the best and its fit's report (as
/// [`super::super::report::report_json`] writes one).
pub fn ranking_json(ranking: &Ranking, failed: &[(Candidate, String)]) -> serde_json::Value {
    serde_json::json!({
        "criterion": "BIC",
        "ranking": ranking.fits.iter().map(|f| serde_json::json!({
            "model": f.candidate.name(),
            "n": f.n,
            "k": f.k,
            "rss_deg2": f.rss_deg2,
            "aic": f.aic,
            "delta_aic": ranking.delta_aic(f),
            "bic": f.bic,
            "delta_bic": ranking.delta_bic(f),
            "report": super::super::report::report_json(&f.report, &[]),
        })).collect::<Vec<_>>(),
        "not_fitted": failed.iter().map(|(c, m)| serde_json::json!({"model": c.name(), "reason": m})).collect::<Vec<_>>(),
    })
}

impl Ranking {
    /// The best law's fit and `base` with that law switched on and its fitted values set (the
    /// law alone may be one that damps nothing, which a preset refuses).
    pub fn best_preset(&self, base: &Preset) -> Result<(&CandidateFit, Preset), FitError> {
        let best = self
            .best()
            .ok_or_else(|| FitError::Failed("no damping model was fitted".into()))?;
        let changes: Vec<crate::model::KeyChange> = best
            .candidate
            .overrides()
            .into_iter()
            .map(|o| (o.key, Some(o.value)))
            .chain(
                best.report
                    .parameters
                    .iter()
                    .map(|p| (p.key.clone(), Some(toml::Value::Float(p.value)))),
            )
            .collect();
        let preset = base
            .with_keys(&changes)
            .map_err(|e| FitError::Failed(e.to_string()))?;
        Ok((best, preset))
    }
}

/// AIC and BIC of a fit of k parameters to n samples with residual sum of squares `rss`.
pub fn criteria(n: usize, k: usize, rss: f64) -> (f64, f64) {
    let nf = n as f64;
    let fit = nf * (rss / nf).max(1e-300).ln();
    (fit + 2.0 * k as f64, fit + k as f64 * nf.ln())
}

/// Fits each of `candidates` to `spec`'s recordings — its law switched on in every
/// recording's base, its keys (from `preset`, the base preset) freed beside `spec.keys` — and
/// ranks them. A candidate whose fit fails is left out with its reason in `failed`; none
/// fitting is an error.
pub fn compare(
    spec: &FitSpec,
    preset: &Preset,
    candidates: &[Candidate],
    on_start: &mut dyn FnMut(Candidate, &[FreeKey]),
) -> Result<(Ranking, Vec<(Candidate, String)>), FitError> {
    let mut fits = Vec::new();
    let mut failed = Vec::new();
    for &candidate in candidates {
        let own = candidate_keys(preset, candidate)?;
        let mut keys: Vec<FreeKey> = spec
            .keys
            .iter()
            .filter(|k| !own.iter().any(|o| o.key == k.key))
            .cloned()
            .collect();
        keys.extend(own);
        on_start(candidate, &keys);
        let mut recordings = spec.recordings.clone();
        for r in &mut recordings {
            r.base.typed.extend(candidate.overrides());
        }
        let (numerics, extrapolate) = numerics_for(&recordings, &keys)?;
        for r in &mut recordings {
            r.base.typed.extend(numerics.iter().cloned());
        }
        let one = FitSpec {
            recordings,
            keys,
            loss: spec.loss,
            jobs: spec.jobs,
            cancel: spec.cancel.clone(),
            progress: spec.progress.clone(),
            starts: spec.starts,
            seed: spec.seed,
            fd_step: spec.fd_step,
            patience: spec.patience,
            extrapolate: extrapolate || spec.extrapolate,
        };
        match fit(&one) {
            Ok(report) => {
                let n = report.n;
                let k = report.p;
                let rss = report.rms_deg * report.rms_deg * n as f64;
                let (aic, bic) = criteria(n, k, rss);
                fits.push(CandidateFit {
                    candidate,
                    report,
                    n,
                    k,
                    rss_deg2: rss,
                    aic,
                    bic,
                });
            }
            Err(FitError::Input(m)) => return Err(FitError::Input(m)),
            Err(FitError::Failed(m)) => failed.push((candidate, m)),
        }
    }
    if fits.is_empty() {
        return Err(FitError::Failed(format!(
            "no damping model could be fitted: {}",
            failed
                .iter()
                .map(|(c, m)| format!("{c}: {m}"))
                .collect::<Vec<_>>()
                .join("; ")
        )));
    }
    fits.sort_by(|a, b| a.bic.total_cmp(&b.bic).then(a.aic.total_cmp(&b.aic)));
    Ok((Ranking { fits }, failed))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_criteria_penalise_parameters_as_akaike_and_schwarz_do() {
        let (aic, bic) = criteria(100, 3, 100.0 * 0.01);
        let base = 100.0 * 0.01f64.ln();
        assert!((aic - (base + 6.0)).abs() < 1e-12);
        assert!((bic - (base + 3.0 * 100f64.ln())).abs() < 1e-12);
    }
}
