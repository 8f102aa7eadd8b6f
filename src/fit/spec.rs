//! What a fit is asked: the free keys with their bounds, the recordings with their nuisances,
//! the loss and the solver's settings; and the start values a caller derives them from.

use crate::analysis::measured::Measured;
use crate::study::StudyBase;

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

impl FreeKey {
    /// `key` freed from `start` within the default bounds: a factor 3 either side of a
    /// non-zero start, −1 … 1 about zero.
    pub fn around(key: &str, start: f64) -> Self {
        let (lower, upper) = if start > 0.0 {
            (start / 3.0, start * 3.0)
        } else if start < 0.0 {
            (start * 3.0, start / 3.0)
        } else {
            (-1.0, 1.0)
        };
        Self {
            key: key.to_string(),
            lower,
            upper,
            start,
        }
    }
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
    pub(super) fn value(self) -> f64 {
        match self {
            Self::Free(v) | Self::Fixed(v) => v,
        }
    }
    pub(super) fn is_free(self) -> bool {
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

    pub(super) fn usable_samples(&self) -> Vec<(f64, f64)> {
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
    /// Each model run extrapolated with companions at 2 and 4 × its step where that is sound
    /// (what a tolerance's runs do), at the recording's fixed step: for a law whose scheme is
    /// first order at any affordable step (a loss factor, Rayleigh without β:
    /// [`super::damping_models`] sets it from the step a tolerance chose).
    pub extrapolate: bool,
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
            extrapolate: false,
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
    let Ok(run) = crate::run::RunRequest::new(preset, base.options(preset), span).run() else {
        return 0.0;
    };
    let (t, y) = run.flap_curve();
    // measured t + offset = model t: the shift is −offset.
    crate::analysis::measured::best_offset(measured, &t, &y, (-span - first, span - first))
        .map_or(0.0, |(o, _)| -o)
}

/// Relative finite-difference step in the unbounded space.
pub const FD_STEP: f64 = 1e-3;

/// Default solver budget per start, in evaluations per estimated parameter plus one.
pub const PATIENCE: usize = 30;
