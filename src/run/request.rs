//! What a run is asked to do: the preset, options and simulated time, and which of its
//! analyses to compute.

use std::sync::atomic::AtomicBool;

use super::AnalogueCache;
use crate::excitation::Excitation;
use crate::model::Preset;
use crate::sim::{SimOptions, Simulation};

/// Number of steps of `dt_s` that cover `duration_s`: the nearest whole number (at least 0).
/// The one rule of every run, so that a study's point, `simulate` and a fit's evaluation of
/// the same preset take the same steps.
pub fn steps_for(duration_s: f64, dt_s: f64) -> u64 {
    if !(duration_s > 0.0 && dt_s > 0.0) {
        return 0;
    }
    (duration_s / dt_s).round() as u64
}

/// The simulated time of a run of `preset` when none is given, s: its burst (a closed loop:
/// its setpoint's profile) plus 6 s of free decay (without end: 4 s plus 6 s).
pub fn default_duration_s(preset: &Preset) -> f64 {
    // A closed loop runs for its setpoint's profile; the excitation does not drive then.
    let end = if preset.control.is_active() {
        preset.control.profile_duration_s()
    } else {
        Excitation::from_params(&preset.excitation).end_time_s()
    };
    end.unwrap_or(4.0) + 6.0
}

/// A settle phase before the run: the mechanism comes to rest with `held_voltage_v` on both
/// MFCs, time restarts at zero there, and the run continues with `then` (None: the held step).
#[derive(Clone, Debug, PartialEq)]
pub struct Settle {
    /// Voltage held while settling, V.
    pub held_voltage_v: f64,
    /// The excitation of the run after the settle phase.
    pub then: Option<Excitation>,
}

/// Where a run's flap analogue comes from, if one is asked for.
#[derive(Clone, Copy, Debug, Default)]
pub enum AnalogueSource<'a> {
    /// Not computed.
    #[default]
    None,
    /// Computed for this run (statics and two modal analyses, ≈ 1 ms).
    Compute,
    /// Taken from (or added to) a cache shared by many runs.
    Cached(&'a AnalogueCache),
}

/// The numerical-damping meter a run reports, if any.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Meter {
    /// None.
    #[default]
    None,
    /// The shipped meter: the scheme's one-step map for the condensed model (microseconds);
    /// the full cell has none (reported as not measured).
    Default,
    /// Two free decays of the rapier model (this step and a finer one), on another thread
    /// while the run steps.
    FreeDecay,
}

/// A per-step observer: called with the number of steps taken and the simulation, once
/// before the first step (0) and after every step.
pub type Observer<'a> = &'a mut dyn FnMut(u64, &Simulation);
/// A progress callback: steps done, steps in all.
pub type Progress<'a> = &'a mut dyn FnMut(u64, u64);

/// One run and what is asked of it; [`RunRequest::run`] (in `execute.rs`) carries it out.
pub struct RunRequest<'a> {
    pub(super) preset: &'a Preset,
    pub(super) options: SimOptions,
    pub(super) duration_s: f64,
    pub(super) settle: Option<Settle>,
    pub(super) summary: bool,
    pub(super) analogue: AnalogueSource<'a>,
    pub(super) meter: Meter,
    pub(super) error_estimate: bool,
    pub(super) extrapolate: bool,
    pub(super) tolerance_deg: Option<f64>,
    pub(super) snapshot_times_s: Vec<f64>,
    pub(super) observer: Option<Observer<'a>>,
    pub(super) progress: Option<Progress<'a>>,
    pub(super) cancel: Option<&'a AtomicBool>,
}

impl<'a> RunRequest<'a> {
    /// A run of a validated `preset` with `options` for `duration_s` of simulated time; it
    /// records the preset's series and nothing else until asked.
    pub fn new(preset: &'a Preset, options: SimOptions, duration_s: f64) -> Self {
        Self {
            preset,
            options,
            duration_s,
            settle: None,
            summary: false,
            analogue: AnalogueSource::None,
            meter: Meter::None,
            error_estimate: false,
            extrapolate: false,
            tolerance_deg: None,
            snapshot_times_s: Vec::new(),
            observer: None,
            progress: None,
            cancel: None,
        }
    }

    /// A run with the preset's own options and the default duration (burst + 6 s).
    pub fn of_preset(preset: &'a Preset) -> Self {
        Self::new(
            preset,
            SimOptions::from_preset(preset),
            default_duration_s(preset),
        )
    }

    /// Settles at a held voltage first (time restarts at zero there), then runs `settle.then`.
    pub fn settle(mut self, settle: Settle) -> Self {
        self.settle = Some(settle);
        self
    }

    /// Computes the response summary of the flap angle (implies the analogue, its mode hint;
    /// computed here if no source is set).
    pub fn summary(mut self) -> Self {
        self.summary = true;
        self
    }

    /// Where the flap analogue comes from (computed only if asked for, or for the summary).
    pub fn analogue(mut self, source: AnalogueSource<'a>) -> Self {
        self.analogue = source;
        self
    }

    /// Which numerical-damping meter to report.
    pub fn meter(mut self, meter: Meter) -> Self {
        self.meter = meter;
        self
    }

    /// Estimates the flap angle's error from a companion run at twice the step (half, where
    /// twice is not allowed) on another thread if the run's core budget has one free, else after
    /// the run on its own ([`super::error_estimate`], [`super::cores`]).
    pub fn estimate_error(mut self) -> Self {
        self.error_estimate = true;
        self
    }

    /// At the options' step, the result extrapolated with companions at 2 and 4 × the step
    /// where [`super::extrapolate::applies`] (with that estimate), else the plain run with its
    /// estimate: what a tolerance's runs do, at a step the caller fixes (a reference of the
    /// accuracy benchmarks). Implies [`RunRequest::estimate_error`].
    pub fn extrapolate(mut self) -> Self {
        self.extrapolate = true;
        self.error_estimate = true;
        self
    }

    /// Chooses the step for an error target: RMS of the flap angle's estimated error at most
    /// `deg`, its largest at most 3 × `deg`, the result extrapolated where that is sound
    /// ([`RunRequest::extrapolate`]). The first run takes the step the cost model of
    /// [`super::step_choice`] expects to meet it at the least cost (never above the options'
    /// step); while its estimate misses, the run is repeated at a finer step on the output grid
    /// (up to four runs; [`super::RunOutput::tolerance`] says what was tried and whether it was
    /// met).
    /// Callbacks see every attempt from its first step. Implies [`RunRequest::estimate_error`].
    pub fn tolerance(mut self, deg: f64) -> Self {
        self.tolerance_deg = Some(deg);
        self.error_estimate = true;
        self
    }

    /// The preset's error target ([`crate::model::SimulationParams::step_tolerance_deg`]:
    /// `simulation.tolerance_deg`, 0.01° unless set) chooses the step, unless the preset fixes
    /// `simulation.time_step_s`; then the run only estimates its error. What `simulate`, a
    /// study's point, a sweep's and the window do.
    pub fn preset_tolerance(self) -> Self {
        match self.preset.simulation.step_tolerance_deg() {
            Some(t) => self.tolerance(t),
            None => self.estimate_error(),
        }
    }

    /// A snapshot at each of these simulated times, s (each at the step nearest to it, by
    /// [`steps_for`]); times past the run's end are not reached.
    pub fn snapshots_at(mut self, times_s: Vec<f64>) -> Self {
        self.snapshot_times_s = times_s;
        self
    }

    /// Calls `observer` before the first step and after every step.
    pub fn observe(mut self, observer: Observer<'a>) -> Self {
        self.observer = Some(observer);
        self
    }

    /// Calls `progress(done, total)` about 200 times over the run.
    pub fn progress(mut self, progress: Progress<'a>) -> Self {
        self.progress = Some(progress);
        self
    }

    /// Stops the run (with [`crate::run::RunError::Cancelled`]) at the first step after `flag` is raised.
    pub fn cancel(mut self, flag: &'a AtomicBool) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// What `acmlab simulate` (and the Python package's `simulate`) asks of a run: the step
    /// chosen by the preset's tolerance (with `estimate`; else the options' step without an
    /// estimate), the summary with the flap analogue, and the shipped numerical-damping meter.
    pub fn simulate(
        preset: &'a Preset,
        options: SimOptions,
        duration_s: f64,
        estimate: bool,
    ) -> Self {
        let request = Self::new(preset, options, duration_s)
            .summary()
            .meter(Meter::Default);
        if estimate {
            request.preset_tolerance()
        } else {
            request
        }
    }

    /// The options the run steps with.
    pub fn options(&self) -> &SimOptions {
        &self.options
    }
}
