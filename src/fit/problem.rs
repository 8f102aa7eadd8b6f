//! The fit's least-squares problem and its solution.

use std::cell::RefCell;
use std::collections::HashMap;
use std::time::Instant;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra034::{DMatrix, DVector, Dyn, Owned};

use super::report::{FitReport, summarise};
use crate::analysis::measured::{Measured, interpolate};
use crate::study::{Factor, Level, StudyBase};

/// A fit cannot start (its input) or did not produce a result (the model or the solver).
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    /// The measurement, keys or bounds do not make a fit.
    #[error("{0}")]
    Input(String),
    /// The model failed to run or the solver to finish.
    #[error("{0}")]
    Failed(String),
}

/// A preset key the fit frees, within bounds (in the key's SI unit).
#[derive(Clone, Debug, PartialEq)]
pub struct FreeKey {
    /// Dotted preset key, e.g. `actuator.passive_damping_grade`.
    pub key: String,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Start value (the base preset's).
    pub start: f64,
}

/// A nuisance parameter: estimated from `start`, or held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Nuisance {
    /// Estimated with the keys, from this start.
    Free(f64),
    /// Held at this value.
    Fixed(f64),
}

impl Nuisance {
    fn value(self) -> f64 {
        match self {
            Self::Free(v) | Self::Fixed(v) => v,
        }
    }
    fn is_free(self) -> bool {
        matches!(self, Self::Free(_))
    }
}

/// The loss on each residual.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Loss {
    /// Plain least squares.
    Squares,
    /// Huber: quadratic within `k` degrees, linear beyond (tracker outliers).
    Huber(f64),
}

/// One measured recording and the excitation it was taken with.
#[derive(Clone, Debug)]
pub struct Recording {
    /// Its name in the report (the file name).
    pub label: String,
    /// The preset, excitation and numerics of its runs (the free keys are set on top).
    pub base: StudyBase,
    /// The measurement (NaN angles are samples where the tracker lost the marker: masked).
    pub measured: Measured,
    /// Recording time at which the burst starts, s (model time = recording time − shift).
    pub time_shift_s: Nuisance,
    /// The tracker's zero error, ° (measured − model).
    pub angle_offset_deg: Nuisance,
}

impl Recording {
    /// A recording of `measured` taken with `base`'s excitation, both nuisances estimated from
    /// a shift of `time_shift_s` and an offset of 0.
    pub fn new(label: &str, base: StudyBase, measured: Measured, time_shift_s: f64) -> Self {
        Self {
            label: label.to_string(),
            base,
            measured,
            time_shift_s: Nuisance::Free(time_shift_s),
            angle_offset_deg: Nuisance::Free(0.0),
        }
    }

    fn usable_samples(&self) -> Vec<(f64, f64)> {
        self.measured
            .t_s
            .iter()
            .zip(&self.measured.angle_deg)
            .filter(|(t, y)| t.is_finite() && y.is_finite())
            .map(|(t, y)| (*t, *y))
            .collect()
    }
}

/// What to fit.
pub struct FitSpec {
    /// The recordings fitted jointly (at least one): the free keys are shared, each recording
    /// has its own time shift and angle offset.
    pub recordings: Vec<Recording>,
    /// The free keys.
    pub keys: Vec<FreeKey>,
    /// Loss on the residuals.
    pub loss: Loss,
    /// Runs of a Jacobian in parallel.
    pub jobs: usize,
    /// Set to stop the fit (the window's Cancel); checked before each model run.
    pub cancel: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
    /// Model runs so far (the window's progress).
    pub progress: Option<std::sync::Arc<std::sync::atomic::AtomicUsize>>,
    /// Solver starts: the given start, then seeded Latin-hypercube points inside the bounds.
    pub starts: usize,
    /// Seed of the extra starts.
    pub seed: u64,
    /// Relative finite-difference step in the unbounded space (default [`FD_STEP`]).
    pub fd_step: f64,
    /// The solver's budget per start: at most `patience × (parameters + 1)` evaluations of the
    /// residuals (MINPACK's `maxfev` factor, default [`PATIENCE`]); a fit that runs out of it
    /// is reported with a warning that it did not converge.
    pub patience: usize,
}

impl FitSpec {
    /// A fit of `keys` to one recording, with the defaults of the command line (least squares,
    /// one start, all cores, the default step).
    pub fn single(recording: Recording, keys: Vec<FreeKey>) -> Self {
        Self {
            recordings: vec![recording],
            keys,
            loss: Loss::Squares,
            jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
            cancel: None,
            progress: None,
            starts: 1,
            seed: 1,
            fd_step: FD_STEP,
            patience: PATIENCE,
        }
    }

    /// Names of the estimated parameters in the solver's order: the keys, then per recording
    /// its free nuisances (suffixed with the recording's label when there are several).
    pub fn parameter_names(&self) -> Vec<String> {
        let mut names: Vec<String> = self.keys.iter().map(|k| k.key.clone()).collect();
        let several = self.recordings.len() > 1;
        for r in &self.recordings {
            for (n, name) in [
                (r.time_shift_s, "time_shift_s"),
                (r.angle_offset_deg, "angle_offset_deg"),
            ] {
                if n.is_free() {
                    names.push(if several {
                        format!("{name} [{}]", r.label)
                    } else {
                        name.to_string()
                    });
                }
            }
        }
        names
    }
}

/// The model curve of one run: times, s, and flap angles, °.
#[derive(Clone, Debug)]
pub struct Curve {
    /// Times, s.
    pub t_s: Vec<f64>,
    /// Flap angle, °.
    pub flap_deg: Vec<f64>,
}

impl Curve {
    /// φ at model time `tau` (before the burst: the rest angle), °.
    pub fn at(&self, tau: f64) -> f64 {
        if tau <= 0.0 {
            return self.flap_deg.first().copied().unwrap_or(f64::NAN);
        }
        interpolate(&self.t_s, &self.flap_deg, tau)
    }

    /// dφ/dt at `tau`, °/s (central difference over neighbouring samples; 0 before the burst).
    pub fn slope(&self, tau: f64) -> f64 {
        if tau <= 0.0 || self.t_s.len() < 2 {
            return 0.0;
        }
        let h = (self.t_s[1] - self.t_s[0]).max(1e-6);
        (self.at(tau + h) - self.at((tau - h).max(0.0))) / (tau + h - (tau - h).max(0.0))
    }
}

/// The number at dotted `key` in a preset's TOML `table` (an integer read as a number).
pub fn numeric_value(table: &toml::Table, key: &str) -> Option<f64> {
    let mut parts = key.split('.');
    let mut v = table.get(parts.next()?)?;
    for p in parts {
        v = v.get(p)?;
    }
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

/// A start for the time shift (the recording time at which the burst starts), s: the shift
/// that best lays the start model of `preset` over `measured` (0 if none overlaps). From a
/// shift of 0 a recording that starts a second early can lead the solver into a wrong minimum.
pub fn initial_time_shift(
    preset: &crate::model::Preset,
    base: &StudyBase,
    measured: &Measured,
) -> f64 {
    let (Some(&first), Some(&last)) = (measured.t_s.first(), measured.t_s.last()) else {
        return 0.0;
    };
    let span = (last - first).max(1.0);
    let Ok(mut sim) = crate::sim::Simulation::with_options(preset, base.options(preset)) else {
        return 0.0;
    };
    if sim.run_until(span).is_err() {
        return 0.0;
    }
    let rec = sim.recorder();
    let (t, y) = (
        rec.series("t_s").unwrap_or_default(),
        rec.series("flap_deg").unwrap_or_default(),
    );
    // measured t + offset = model t: the shift is −offset.
    crate::analysis::measured::best_offset(measured, &t, &y, (-span - first, span - first))
        .map_or(0.0, |(o, _)| -o)
}

/// Logistic map of an unbounded u onto (lower, upper).
pub fn from_unbounded(u: f64, lower: f64, upper: f64) -> f64 {
    lower + (upper - lower) / (1.0 + (-u).exp())
}

/// The inverse of [`from_unbounded`].
pub fn to_unbounded(p: f64, lower: f64, upper: f64) -> f64 {
    let s = ((p - lower) / (upper - lower)).clamp(1e-12, 1.0 - 1e-12);
    (s / (1.0 - s)).ln()
}

/// Relative finite-difference step in the unbounded space.
pub const FD_STEP: f64 = 1e-3;

/// Default solver budget per start, in evaluations per estimated parameter plus one.
pub const PATIENCE: usize = 30;

/// Model curves already run, keyed by (recording, the free keys' bits).
type CurveCache = HashMap<(usize, Vec<u64>), Option<Curve>>;

/// The problem the LM solver sees: parameters u (keys unbounded, then each recording's free
/// nuisances); residuals of all recordings one after the other.
struct Problem<'a> {
    spec: &'a FitSpec,
    /// Measured samples used (finite angle), per recording.
    samples: Vec<Vec<(f64, f64)>>,
    u: DVector<f64>,
    cache: RefCell<CurveCache>,
    runs: RefCell<usize>,
}

impl Problem<'_> {
    fn keys_at(&self, u: &[f64]) -> Vec<f64> {
        self.spec
            .keys
            .iter()
            .zip(u)
            .map(|(k, &x)| from_unbounded(x, k.lower, k.upper))
            .collect()
    }

    /// (time shift, angle offset) of every recording at `u`.
    fn nuisances_at(&self, u: &[f64]) -> Vec<(f64, f64)> {
        let mut i = self.spec.keys.len();
        let mut take = |n: Nuisance| {
            if n.is_free() {
                i += 1;
                u[i - 1]
            } else {
                n.value()
            }
        };
        self.spec
            .recordings
            .iter()
            .map(|r| {
                let shift = take(r.time_shift_s);
                let offset = take(r.angle_offset_deg);
                (shift, offset)
            })
            .collect()
    }

    /// Column of each recording's free (shift, offset) in the Jacobian.
    fn nuisance_columns(&self) -> Vec<(Option<usize>, Option<usize>)> {
        let mut col = self.spec.keys.len();
        let mut next = |free: bool| {
            free.then(|| {
                col += 1;
                col - 1
            })
        };
        self.spec
            .recordings
            .iter()
            .map(|r| {
                let s = next(r.time_shift_s.is_free());
                let o = next(r.angle_offset_deg.is_free());
                (s, o)
            })
            .collect()
    }

    /// The model curves for several key vectors, one per recording each (runs not cached yet
    /// in parallel); `durations` per recording, s.
    fn curves(&self, key_sets: &[Vec<f64>], durations: &[f64]) -> Vec<Vec<Option<Curve>>> {
        let mut todo: Vec<(usize, &Vec<f64>)> = Vec::new();
        for k in key_sets {
            for r in 0..self.spec.recordings.len() {
                let key = (r, bits(k));
                if !self.cache.borrow().contains_key(&key) && !todo.contains(&(r, k)) {
                    todo.push((r, k));
                }
            }
        }
        let spec = self.spec;
        let jobs = spec.jobs.max(1);
        let results: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..jobs)
                .map(|j| {
                    let chunk: Vec<(usize, &Vec<f64>)> =
                        todo.iter().skip(j).step_by(jobs).copied().collect();
                    s.spawn(move || {
                        chunk
                            .into_iter()
                            .map(|(r, k)| ((r, bits(k)), run(spec, r, k, durations[r])))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().unwrap_or_default())
                .collect()
        });
        *self.runs.borrow_mut() += results.len();
        let mut cache = self.cache.borrow_mut();
        for (k, c) in results {
            cache.insert(k, c);
        }
        key_sets
            .iter()
            .map(|k| {
                (0..spec.recordings.len())
                    .map(|r| cache.get(&(r, bits(k))).cloned().flatten())
                    .collect()
            })
            .collect()
    }

    /// Simulated time each recording needs at these nuisances, s.
    fn durations_s(&self, nuisances: &[(f64, f64)]) -> Vec<f64> {
        self.samples
            .iter()
            .zip(nuisances)
            .map(|(samples, &(shift, _))| {
                let last = samples.last().map_or(1.0, |s| s.0);
                (last - shift + 0.05).max(0.1)
            })
            .collect()
    }

    /// Residuals (model + offset − measured) at `u`, with the loss applied, and the weights
    /// d(loss residual)/d(raw residual).
    fn weighted(&self, raw: &[f64]) -> (Vec<f64>, Vec<f64>) {
        match self.spec.loss {
            Loss::Squares => (raw.to_vec(), vec![1.0; raw.len()]),
            Loss::Huber(k) => raw
                .iter()
                .map(|&r| {
                    if r.abs() <= k {
                        (r, 1.0)
                    } else {
                        let t = (2.0 * k * r.abs() - k * k).sqrt();
                        (t * r.signum(), k / t)
                    }
                })
                .unzip(),
        }
    }

    /// Raw residuals of all recordings, one after the other (None if a run failed).
    fn raw_residuals(
        &self,
        curves: &[Option<Curve>],
        nuisances: &[(f64, f64)],
    ) -> Option<Vec<f64>> {
        let mut out = Vec::new();
        for ((samples, curve), &(shift, offset)) in self.samples.iter().zip(curves).zip(nuisances) {
            let curve = curve.as_ref()?;
            out.extend(
                samples
                    .iter()
                    .map(|&(t, y)| curve.at(t - shift) + offset - y),
            );
        }
        Some(out)
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// One run of the model of recording `recording` with the free keys at `values` (None once
/// cancelled).
fn run(spec: &FitSpec, recording: usize, values: &[f64], duration_s: f64) -> Option<Curve> {
    use std::sync::atomic::Ordering;
    if spec
        .cancel
        .as_ref()
        .is_some_and(|c| c.load(Ordering::Relaxed))
    {
        return None;
    }
    if let Some(p) = &spec.progress {
        p.fetch_add(1, Ordering::Relaxed);
    }
    let factors: Vec<Factor> = spec
        .keys
        .iter()
        .map(|k| Factor {
            key: k.key.clone(),
            levels: crate::study::Levels::List(Vec::new()),
        })
        .collect();
    let levels: Vec<Level> = values.iter().map(|&v| Level::Number(v)).collect();
    let base = &spec.recordings.get(recording)?.base;
    let preset = base.preset_at(&factors, &levels).ok()?;
    let options = base.options(&preset);
    let mut sim = crate::sim::Simulation::with_options(&preset, options).ok()?;
    sim.run_until(duration_s).ok()?;
    let rec = sim.recorder();
    Some(Curve {
        t_s: rec.series("t_s")?,
        flap_deg: rec.series("flap_deg")?,
    })
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, u: &DVector<f64>) {
        self.u.copy_from(u);
    }

    fn params(&self) -> DVector<f64> {
        self.u.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let u = self.u.as_slice();
        let nuisances = self.nuisances_at(u);
        let curves = self
            .curves(&[self.keys_at(u)], &self.durations_s(&nuisances))
            .pop()?;
        let raw = self.raw_residuals(&curves, &nuisances)?;
        Some(DVector::from_vec(self.weighted(&raw).0))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let u = self.u.as_slice().to_vec();
        let nuisances = self.nuisances_at(&u);
        let nk = self.spec.keys.len();
        let durations = self.durations_s(&nuisances);
        let mut sets = vec![self.keys_at(&u)];
        let steps: Vec<f64> = (0..nk)
            .map(|j| self.spec.fd_step * u[j].abs().max(1.0))
            .collect();
        for j in 0..nk {
            let mut v = u.clone();
            v[j] += steps[j];
            sets.push(self.keys_at(&v));
        }
        let curves = self.curves(&sets, &durations);
        let raw = self.raw_residuals(&curves[0], &nuisances)?;
        let (_, w) = self.weighted(&raw);
        let n = raw.len();
        let np = self.u.len();
        let mut jac = DMatrix::zeros(n, np);
        for j in 0..nk {
            let r = self.raw_residuals(&curves[j + 1], &nuisances)?;
            for i in 0..n {
                jac[(i, j)] = w[i] * (r[i] - raw[i]) / steps[j];
            }
        }
        let mut row = 0;
        for (((samples, curve), &(shift, _)), (shift_col, offset_col)) in self
            .samples
            .iter()
            .zip(&curves[0])
            .zip(&nuisances)
            .zip(self.nuisance_columns())
        {
            let curve = curve.as_ref()?;
            for (i, &(t, _)) in samples.iter().enumerate() {
                if let Some(c) = shift_col {
                    jac[(row + i, c)] = -w[row + i] * curve.slope(t - shift);
                }
                if let Some(c) = offset_col {
                    jac[(row + i, c)] = w[row + i];
                }
            }
            row += samples.len();
        }
        Some(jac)
    }
}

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
    let problem = Problem {
        spec,
        samples,
        u: DVector::from_vec(u0.clone()),
        cache: RefCell::new(HashMap::new()),
        runs: RefCell::new(0),
    };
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
    .with_starts(starts.len(), at_best))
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
