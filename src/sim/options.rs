//! Numerical options of a run: cell model, time step and the integration scheme's factors,
//! with the shipped defaults.

use crate::model::{CellFidelity, Preset};

/// Shipped time step of the condensed model at 1 Hz and above, s (see the accuracy table in
/// the book, book/src/speed.md); never coarser than 20 steps per excitation period.
pub const DEFAULT_DT_CONDENSED_S: f64 = 4.0e-3;
/// Coarsest default step of the condensed model, s, taken for slow excitations (≤ 0.57 Hz).
/// At 7 ms the 0.5-Hz burst and its free decay stay within 0.03° RMS of a 0.4-ms run and
/// within 0.05° of the MuJoCo peer; the internal modes stay stable (the centring γ limits
/// itself), and the numerical damping of the flap mode stays below 0.1 % of ζ.
pub const COARSEST_DT_CONDENSED_S: f64 = 7.0e-3;
/// Steps per excitation period the condensed model's default keeps between its 4-ms and 7-ms
/// bounds: the forced response's error grows with f·dt (0.5 Hz at 7 ms is about as accurate
/// as 1 Hz at 4 ms).
pub const ACCURATE_STEPS_PER_PERIOD: f64 = 250.0;
/// Cap of the default step (either cell model) with the MFC's hysteresis on, s: the play
/// operators put kinks into the stroke, and the energy ledger's midpoint rule needs the finer
/// step to balance to 0.1 % (0.2 % at 4 ms).
pub const DEFAULT_DT_HYSTERESIS_S: f64 = 2.0e-3;
/// Shipped time step of the full-cell model, s (never coarser than 20 steps per period). At
/// 4 ms its flap stays within 0.042° RMS of a 0.2-ms run on the 28-s experiment (0.039° at
/// 1 Hz, 0.013° at 2 and at 0.3 Hz against 0.4 ms), its internal modes stable (the centring γ
/// limits itself per joint); the energy ledger's residual is 0.38 % of the exciter's work
/// (0.18 % at 2 ms), the price of running 2× faster.
pub const DEFAULT_DT_FULL_S: f64 = 4.0e-3;
/// Largest time step a run may ask for, s.
pub const MAX_TIME_STEP_S: f64 = 1e-2;
/// Largest step an error estimate's companion (at twice the run's step) may take, s: twice the
/// coarsest default step, so that a run at 7 ms keeps its companion at 2·h. The condensed cells
/// stay stable far beyond it (the 28-s default experiment's plain runs at 14, 16, 28 and 32 ms
/// are 0.049°, 0.062°, 0.17° and 0.23° off its 1/16-ms run, against 0.013° at 7 ms).
pub const MAX_COMPANION_STEP_S: f64 = 1.4e-2;
/// Shipped damping compensation β: the dampers are set to C − β·K·dt, so that with β = 1 the
/// stiffness acts explicitly (no numerical damping) while the damping stays implicit.
pub const DEFAULT_DAMPING_COMPENSATION: f64 = 1.0;
/// Shipped damper centring γ (see [`crate::sim::integrator::Integrator`]).
pub const DEFAULT_DAMPING_CENTERING: f64 = 1.0;

/// The highest frequency of a preset's excitation, Hz (a chirp's end may be above its start).
pub fn highest_frequency_hz(preset: &Preset) -> f64 {
    let e = &preset.excitation;
    match (e.waveform, e.chirp_end_frequency_hz) {
        (crate::model::Waveform::Chirp, Some(f1)) => e.frequency_hz.max(f1),
        _ => e.frequency_hz,
    }
}

/// The condensed default step before its 7-ms cap and the 20 steps per period, s: the step of
/// [`ACCURATE_STEPS_PER_PERIOD`] at a preset's highest excitation frequency, at least
/// [`DEFAULT_DT_CONDENSED_S`] (above 1 Hz the flap, driven over its mode, moves no faster); None
/// without a positive frequency.
pub fn accurate_step_s(preset: &Preset) -> Option<f64> {
    let f = highest_frequency_hz(preset);
    (f.is_finite() && f > 0.0)
        .then(|| (1.0 / (ACCURATE_STEPS_PER_PERIOD * f)).max(DEFAULT_DT_CONDENSED_S))
}

/// Numerical options of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimOptions {
    /// Cell model.
    pub fidelity: CellFidelity,
    /// Time step, s.
    pub time_step_s: f64,
    /// Damping compensation β (0 = rapier's backward Euler springs, 1 = explicit stiffness).
    pub damping_compensation: f64,
    /// Damper centring γ (0 = implicit on the end-of-step velocity, 1 = trapezoidal).
    pub damping_centering: f64,
    /// PGS iterations for the loop closures.
    pub pgs_iterations: usize,
}

impl SimOptions {
    /// Checks the numbers a caller may have set by hand: a finite time step within
    /// 1e-6 … 0.01 s, β and γ within 0 … 1, 1 … 256 PGS iterations.
    pub fn validate(&self) -> Result<(), String> {
        self.validate_up_to(MAX_TIME_STEP_S)
    }

    /// As [`SimOptions::validate`] for an error estimate's companion, whose step may reach
    /// [`MAX_COMPANION_STEP_S`].
    pub fn validate_companion(&self) -> Result<(), String> {
        self.validate_up_to(MAX_COMPANION_STEP_S)
    }

    fn validate_up_to(&self, largest_s: f64) -> Result<(), String> {
        let dt = self.time_step_s;
        if !(dt.is_finite() && (1e-6..=largest_s).contains(&dt)) {
            return Err(format!(
                "time step = {dt} s: must be within 1e-6 … {largest_s} s"
            ));
        }
        for (name, v) in [
            ("damping compensation β", self.damping_compensation),
            ("damper centring γ", self.damping_centering),
        ] {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(format!("{name} = {v}: must be within 0 … 1"));
            }
        }
        if !(1..=256).contains(&self.pgs_iterations) {
            return Err(format!(
                "PGS iterations = {}: must be within 1 … 256",
                self.pgs_iterations
            ));
        }
        Ok(())
    }

    /// The options a preset's `[simulation]` table asks for, with the shipped defaults.
    pub fn from_preset(preset: &Preset) -> Self {
        let fidelity = preset.simulation.cells;
        let f_max = highest_frequency_hz(preset);
        let default_dt = match fidelity {
            _ if preset.hysteresis.is_active() => DEFAULT_DT_HYSTERESIS_S,
            CellFidelity::Condensed => (1.0 / (ACCURATE_STEPS_PER_PERIOD * f_max))
                .clamp(DEFAULT_DT_CONDENSED_S, COARSEST_DT_CONDENSED_S),
            CellFidelity::Full => DEFAULT_DT_FULL_S,
        };
        // Never coarser than 20 steps per period of the highest excitation frequency.
        let dt = preset
            .simulation
            .time_step_s
            .unwrap_or_else(|| default_dt.min(0.05 / f_max));
        Self {
            fidelity,
            time_step_s: dt,
            damping_compensation: DEFAULT_DAMPING_COMPENSATION,
            damping_centering: DEFAULT_DAMPING_CENTERING,
            pgs_iterations: 16,
        }
    }
}
