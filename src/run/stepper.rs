//! One run advanced a communication step at a time, its input voltage set between steps — the
//! loop of a system simulator that imports the mechanism (an FMU's `DoStep`), or any caller that
//! learns the input only as time goes on.
//!
//! The run takes the step the tolerance's cost model chooses before the run
//! ([`super::step_choice::first_step`]; a run that cannot see its whole input cannot try a step
//! and go back), and carries its error estimate's companion along: a second simulation at twice
//! the step, fed the same input, compared with the run at every instant both reach. The input is
//! held over each communication step (a zero-order hold); with the preset's own excitation on,
//! it adds to it, so that with a zero input the run is the CLI's plain run at the same step, bit
//! for bit.

use super::RunError;
use super::error_estimate::{EFFECTIVE_ORDER, companion_options};
use crate::model::Preset;
use crate::sim::{SimOptions, Simulation};

/// The outside input's allowed range, V (the MFC's).
pub const INPUT_RANGE_V: (f64, f64) = (-500.0, 1500.0);

/// Slack on a communication step that does not fall on the run's grid, in steps: an importer's
/// time drifts by rounding.
const GRID_SLACK: f64 = 1e-6;

/// What a stepped run shows at its current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepperOutputs {
    /// Simulated time, s.
    pub time_s: f64,
    /// Flap angle, rad (positive: opening).
    pub flap_angle_rad: f64,
    /// Flap angular rate, rad/s.
    pub flap_rate_rad_s: f64,
    /// Free stroke of each MFC (one voltage drives both), m.
    pub stroke_m: f64,
    /// Mechanical energy (kinetic, elastic and gravitational from the start), J.
    pub mechanical_energy_j: f64,
    /// The voltage on the MFCs, V.
    pub voltage_v: f64,
    /// The error estimate of the flap angle at the last instant run and companion shared, °.
    pub error_estimate_deg: f64,
    /// The RMS of the error estimate since the start, °.
    pub error_estimate_rms_deg: f64,
}

/// Why a stepped run cannot go on.
#[derive(Debug, thiserror::Error)]
pub enum StepperError {
    /// The communication step is not a whole number of the run's steps.
    #[error("{0}")]
    CommunicationStep(String),
    /// The simulation diverged (or went non-finite).
    #[error(transparent)]
    Sim(#[from] crate::sim::SimError),
}

/// A run stepped from outside; a clone steps on bit for bit like it (the FMU's in-process
/// state).
#[derive(Clone)]
pub struct Stepper {
    sim: Simulation,
    companion: Option<Simulation>,
    internal_excitation: bool,
    input_v: f64,
    factor: f64,
    last_error_deg: f64,
    error_squares: f64,
    error_samples: u64,
    steps: u64,
}

impl Stepper {
    /// A run of `preset` at the step its tolerance's cost model chooses (or its fixed
    /// `time_step_s`); with `internal_excitation` the preset's excitation drives and the input
    /// adds to it, else the input alone (0 V until set).
    pub fn new(preset: &Preset, internal_excitation: bool) -> Result<Self, RunError> {
        let mut options = SimOptions::from_preset(preset);
        if let Some(tolerance) = preset.simulation.step_tolerance_deg() {
            options.time_step_s = super::step_choice::first_step(preset, &options, tolerance);
        }
        Self::with_options(preset, options, internal_excitation)
    }

    /// A run of `preset` at `options` (the companion at twice its step where that is allowed).
    pub fn with_options(
        preset: &Preset,
        options: SimOptions,
        internal_excitation: bool,
    ) -> Result<Self, RunError> {
        let mut sim = Simulation::with_options(preset, options).map_err(RunError::Start)?;
        let ratio = super::error_estimate::companion_ratio(preset, &options);
        let mut companion = (ratio == 2)
            .then(|| Simulation::companion_with_options(preset, companion_options(&options, 2)))
            .transpose()
            .map_err(RunError::Start)?;
        if !internal_excitation {
            sim.hold_command(Some(0.0));
            if let Some(c) = companion.as_mut() {
                c.hold_command(Some(0.0));
            }
        }
        Ok(Self {
            sim,
            companion,
            internal_excitation,
            input_v: 0.0,
            factor: 1.0 / (2f64.powf(EFFECTIVE_ORDER) - 1.0),
            last_error_deg: 0.0,
            error_squares: 0.0,
            error_samples: 0,
            steps: 0,
        })
    }

    /// The run's step, s.
    pub fn time_step_s(&self) -> f64 {
        self.sim.time_step_s()
    }

    /// The run's time, s.
    pub fn time_s(&self) -> f64 {
        self.sim.time_s()
    }

    /// The outside input, V.
    pub fn input_v(&self) -> f64 {
        self.input_v
    }

    /// Sets the outside input, held from now until it is set again; refused outside
    /// [`INPUT_RANGE_V`] or not finite.
    pub fn set_input_v(&mut self, v: f64) -> Result<(), String> {
        let (lo, hi) = INPUT_RANGE_V;
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            return Err(format!("voltage = {v}: must be within {lo} … {hi} V"));
        }
        self.input_v = v;
        for sim in std::iter::once(&mut self.sim).chain(self.companion.as_mut()) {
            if self.internal_excitation {
                sim.set_input_offset_v(v);
            } else {
                sim.hold_command(Some(v));
            }
        }
        Ok(())
    }

    /// Advances by `dt_s` (a whole number of the run's steps, within rounding; at least one
    /// step's worth), the companion with it; the error estimate is updated where both meet.
    pub fn advance(&mut self, dt_s: f64) -> Result<(), StepperError> {
        let h = self.sim.time_step_s();
        let steps = dt_s / h;
        let whole = steps.round();
        if !(dt_s.is_finite() && whole >= 1.0 && (steps - whole).abs() <= GRID_SLACK * whole) {
            return Err(StepperError::CommunicationStep(format!(
                "communication step = {dt_s} s: must be a whole number (at least 1) of the run's {h} s steps"
            )));
        }
        for _ in 0..whole as u64 {
            self.sim.step()?;
            self.steps += 1;
            let Some(c) = self.companion.as_mut() else {
                continue;
            };
            // The companion takes one step for every second of the run's and is compared there.
            if self.steps.is_multiple_of(2) {
                c.step()?;
                let e = (self.sim.flap_angle_rad() - c.flap_angle_rad())
                    .abs()
                    .to_degrees()
                    * self.factor;
                self.last_error_deg = e;
                self.error_squares += e * e;
                self.error_samples += 1;
            }
        }
        Ok(())
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> StepperOutputs {
        let e = self.sim.energies();
        StepperOutputs {
            time_s: self.sim.time_s(),
            flap_angle_rad: self.sim.flap_angle_rad(),
            flap_rate_rad_s: self.sim.flap_rate_rad_s(),
            stroke_m: self.sim.free_stroke_m(),
            mechanical_energy_j: e.kinetic_j + e.elastic_j + e.gravitational_j,
            voltage_v: self.sim.command_voltage_v(),
            error_estimate_deg: self.last_error_deg,
            error_estimate_rms_deg: if self.error_samples == 0 {
                0.0
            } else {
                (self.error_squares / self.error_samples as f64).sqrt()
            },
        }
    }
}
