//! The least-squares problem the solver sees: the parameters (the free keys mapped to an
//! unbounded space, then each recording's free nuisances), the residuals of every recording
//! at its measured samples, and their Jacobian — with the model runs behind them, cached.

use std::cell::RefCell;
use std::collections::HashMap;

use levenberg_marquardt::LeastSquaresProblem;
use nalgebra034::{DMatrix, DVector, Dyn, Owned};

use super::spec::{FitSpec, Loss, Nuisance};
use crate::analysis::measured::interpolate;
use crate::study::{Factor, Level};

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

/// Logistic map of an unbounded u onto (lower, upper).
pub fn from_unbounded(u: f64, lower: f64, upper: f64) -> f64 {
    lower + (upper - lower) / (1.0 + (-u).exp())
}

/// The inverse of [`from_unbounded`].
pub fn to_unbounded(p: f64, lower: f64, upper: f64) -> f64 {
    let s = ((p - lower) / (upper - lower)).clamp(1e-12, 1.0 - 1e-12);
    (s / (1.0 - s)).ln()
}

/// Model curves already run, keyed by (recording, the free keys' bits).
type CurveCache = HashMap<(usize, Vec<u64>), Option<Curve>>;

/// The problem the LM solver sees: parameters u (keys unbounded, then each recording's free
/// nuisances); residuals of all recordings one after the other.
pub(super) struct Problem<'a> {
    pub(super) spec: &'a FitSpec,
    /// Measured samples used (finite angle), per recording.
    pub(super) samples: Vec<Vec<(f64, f64)>>,
    pub(super) u: DVector<f64>,
    cache: RefCell<CurveCache>,
    pub(super) runs: RefCell<usize>,
}

impl<'a> Problem<'a> {
    /// The problem of `spec` over its usable `samples`, at the parameters `u0`.
    pub(super) fn new(spec: &'a FitSpec, samples: Vec<Vec<(f64, f64)>>, u0: &[f64]) -> Self {
        Self {
            spec,
            samples,
            u: DVector::from_vec(u0.to_vec()),
            cache: RefCell::new(HashMap::new()),
            runs: RefCell::new(0),
        }
    }

    pub(super) fn keys_at(&self, u: &[f64]) -> Vec<f64> {
        self.spec
            .keys
            .iter()
            .zip(u)
            .map(|(k, &x)| from_unbounded(x, k.lower, k.upper))
            .collect()
    }

    /// (time shift, angle offset) of every recording at `u`.
    pub(super) fn nuisances_at(&self, u: &[f64]) -> Vec<(f64, f64)> {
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
    pub(super) fn nuisance_columns(&self) -> Vec<(Option<usize>, Option<usize>)> {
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
    pub(super) fn curves(
        &self,
        key_sets: &[Vec<f64>],
        durations: &[f64],
    ) -> Vec<Vec<Option<Curve>>> {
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
        // `jobs` threads in all, the runs' companions included (`crate::run::cores`).
        let budget = crate::run::cores::CoreBudget::new(jobs);
        let budget = &budget;
        let results: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..jobs)
                .map(|j| {
                    let chunk: Vec<(usize, &Vec<f64>)> =
                        todo.iter().skip(j).step_by(jobs).copied().collect();
                    s.spawn(move || {
                        crate::run::cores::within(budget, || {
                            chunk
                                .into_iter()
                                .map(|(r, k)| ((r, bits(k)), run(spec, r, k, durations[r])))
                                .collect::<Vec<_>>()
                        })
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
    pub(super) fn durations_s(&self, nuisances: &[(f64, f64)]) -> Vec<f64> {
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
    pub(super) fn weighted(&self, raw: &[f64]) -> (Vec<f64>, Vec<f64>) {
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
    pub(super) fn raw_residuals(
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
    let (preset, options) = model_of(spec, recording, values)?;
    let mut request = crate::run::RunRequest::new(&preset, options, duration_s);
    if spec.extrapolate {
        request = request.extrapolate();
    }
    if let Some(flag) = &spec.cancel {
        request = request.cancel(flag);
    }
    let run = request.run().ok()?;
    Some(Curve {
        t_s: run.series("t_s")?,
        flap_deg: run.series("flap_deg")?,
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

/// The estimated error of the model of recording `recording` at the keys' `values` (its run
/// against a companion at twice the step): (RMS °, step s), or None if it cannot run.
pub(super) fn model_error(
    spec: &FitSpec,
    recording: usize,
    values: &[f64],
    duration_s: f64,
) -> Option<(f64, f64)> {
    let (preset, options) = model_of(spec, recording, values)?;
    let run = crate::run::RunRequest::new(&preset, options, duration_s)
        .estimate_error()
        .run()
        .ok()?;
    run.error_estimate
        .map(|e| (e.rms_deg, run.options.time_step_s))
}

/// The preset and options of recording `recording`'s model with the free keys at `values`.
fn model_of(
    spec: &FitSpec,
    recording: usize,
    values: &[f64],
) -> Option<(crate::model::Preset, crate::sim::SimOptions)> {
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
    Some((preset, options))
}
