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

/// What to fit.
pub struct FitSpec {
    /// The preset, excitation and numerics every run shares.
    pub base: StudyBase,
    /// The free keys.
    pub keys: Vec<FreeKey>,
    /// Recording time at which the burst starts, s (model time = recording time − shift).
    pub time_shift_s: Nuisance,
    /// The tracker's zero error, ° (measured − model).
    pub angle_offset_deg: Nuisance,
    /// The measurement (NaN angles are samples where the tracker lost the marker: masked).
    pub measured: Measured,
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

/// The problem the LM solver sees: parameters u (keys unbounded, then the free nuisances).
struct Problem<'a> {
    spec: &'a FitSpec,
    /// Measured samples used (finite angle).
    samples: Vec<(f64, f64)>,
    u: DVector<f64>,
    cache: RefCell<HashMap<Vec<u64>, Option<Curve>>>,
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

    fn nuisances_at(&self, u: &[f64]) -> (f64, f64) {
        let mut i = self.spec.keys.len();
        let mut take = |n: Nuisance| {
            if n.is_free() {
                i += 1;
                u[i - 1]
            } else {
                n.value()
            }
        };
        let shift = take(self.spec.time_shift_s);
        let offset = take(self.spec.angle_offset_deg);
        (shift, offset)
    }

    /// The model curves for several key vectors (runs not cached yet in parallel).
    fn curves(&self, key_sets: &[Vec<f64>], duration_s: f64) -> Vec<Option<Curve>> {
        let todo: Vec<&Vec<f64>> = key_sets
            .iter()
            .filter(|k| !self.cache.borrow().contains_key(&bits(k)))
            .collect();
        let spec = self.spec;
        let results: Vec<(Vec<u64>, Option<Curve>)> = std::thread::scope(|s| {
            let chunks: Vec<Vec<&Vec<f64>>> = (0..spec.jobs.max(1))
                .map(|j| {
                    todo.iter()
                        .skip(j)
                        .step_by(spec.jobs.max(1))
                        .copied()
                        .collect()
                })
                .collect();
            let handles: Vec<_> = chunks
                .into_iter()
                .map(|chunk| {
                    s.spawn(move || {
                        chunk
                            .into_iter()
                            .map(|k| (bits(k), run(spec, k, duration_s)))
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
            .map(|k| cache.get(&bits(k)).cloned().flatten())
            .collect()
    }

    fn duration_s(&self, shift: f64) -> f64 {
        let last = self.samples.last().map_or(1.0, |s| s.0);
        (last - shift + 0.05).max(0.1)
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

    fn raw_residuals(&self, curve: &Curve, shift: f64, offset: f64) -> Vec<f64> {
        self.samples
            .iter()
            .map(|&(t, y)| curve.at(t - shift) + offset - y)
            .collect()
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// One run of the model with the free keys at `values` (None once cancelled).
fn run(spec: &FitSpec, values: &[f64], duration_s: f64) -> Option<Curve> {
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
    let preset = spec.base.preset_at(&factors, &levels).ok()?;
    let options = spec.base.options(&preset);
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
        let (shift, offset) = self.nuisances_at(u);
        let curve = self
            .curves(&[self.keys_at(u)], self.duration_s(shift))
            .pop()??;
        let raw = self.raw_residuals(&curve, shift, offset);
        Some(DVector::from_vec(self.weighted(&raw).0))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let u = self.u.as_slice().to_vec();
        let (shift, offset) = self.nuisances_at(&u);
        let nk = self.spec.keys.len();
        let duration = self.duration_s(shift);
        let mut sets = vec![self.keys_at(&u)];
        let steps: Vec<f64> = (0..nk)
            .map(|j| self.spec.fd_step * u[j].abs().max(1.0))
            .collect();
        for j in 0..nk {
            let mut v = u.clone();
            v[j] += steps[j];
            sets.push(self.keys_at(&v));
        }
        let curves = self.curves(&sets, duration);
        let base = curves[0].as_ref()?;
        let raw = self.raw_residuals(base, shift, offset);
        let (_, w) = self.weighted(&raw);
        let n = self.samples.len();
        let np = self.u.len();
        let mut jac = DMatrix::zeros(n, np);
        for j in 0..nk {
            let c = curves[j + 1].as_ref()?;
            let r = self.raw_residuals(c, shift, offset);
            for i in 0..n {
                jac[(i, j)] = w[i] * (r[i] - raw[i]) / steps[j];
            }
        }
        let mut col = nk;
        if self.spec.time_shift_s.is_free() {
            for (i, &(t, _)) in self.samples.iter().enumerate() {
                jac[(i, col)] = -w[i] * base.slope(t - shift);
            }
            col += 1;
        }
        if self.spec.angle_offset_deg.is_free() {
            for i in 0..n {
                jac[(i, col)] = w[i];
            }
        }
        Some(jac)
    }
}

/// Fits `spec`.
pub fn fit(spec: &FitSpec) -> Result<FitReport, FitError> {
    let started = Instant::now();
    let samples: Vec<(f64, f64)> = spec
        .measured
        .t_s
        .iter()
        .zip(&spec.measured.angle_deg)
        .filter(|(t, y)| t.is_finite() && y.is_finite())
        .map(|(t, y)| (*t, *y))
        .collect();
    let np = spec.keys.len()
        + usize::from(spec.time_shift_s.is_free())
        + usize::from(spec.angle_offset_deg.is_free());
    if samples.len() < (4 * np).max(20) {
        return Err(FitError::Input(format!(
            "the measurement has {} usable samples: a fit of {np} parameters needs at least {}",
            samples.len(),
            (4 * np).max(20)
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
    if spec.time_shift_s.is_free() {
        u0.push(spec.time_shift_s.value());
    }
    if spec.angle_offset_deg.is_free() {
        u0.push(spec.angle_offset_deg.value());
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
    if spec.starts > 1 {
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
        .with_patience(30);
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
    let (Some(jac), Some(residuals)) = (jac, residuals) else {
        return Err(FitError::Failed(format!(
            "the fit did not converge ({lm_termination:?}): the model failed to run near the optimum"
        )));
    };
    let keys = problem.keys_at(&u);
    let (shift, offset) = problem.nuisances_at(&u);
    let start_keys = problem.keys_at(&start_u);
    let (start_shift, _) = problem.nuisances_at(&start_u);
    let duration = problem.duration_s(shift.min(start_shift));
    let curves = problem.curves(&[keys.clone(), start_keys], duration);
    let runs = *problem.runs.borrow();
    Ok(summarise(
        spec,
        &problem.samples,
        &u,
        &keys,
        (shift, offset),
        &jac,
        &residuals,
        &start_residuals,
        &curves,
        format!("{lm_termination:?}"),
        lm_termination.was_successful(),
        runs,
        started.elapsed().as_secs_f64(),
    )
    .with_starts(starts.len(), at_best))
}
