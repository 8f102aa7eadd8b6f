//! A run with its loop closed: the `[control]` table resolved against the mechanism (the
//! setpoint about the rest angle, the static map for the feedforward, the sensor), the
//! controller sampled at its own rate between the simulation's steps, and the figures of the
//! tracking and of the loop linearised at the operating point.
//!
//! Every sample instant k·T_s lies on the grid of the run and of its estimate's companions
//! (the step is chosen so that four steps divide T_s), so that each of them runs the same
//! discrete controller and the estimate's extrapolation keeps its order.

pub mod report;
mod static_map;

use std::collections::VecDeque;

pub use report::{ControlReport, LinearLoop, Tracking, control_report};
pub use static_map::StaticMap;

use crate::control::pid::{Pid, PidGains};
use crate::control::sensor::{Sensor, SensorSpec};
use crate::control::setpoint::Setpoint;
use crate::model::{ControlMode, Preset, SetpointKind};
use crate::sim::Simulation;

/// Why a loop could not be set up.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ClosedLoopError {
    /// The static map for the feedforward failed.
    #[error("the static map for the feedforward: {0}")]
    StaticMap(String),
    /// The sensor's delay is as long as the run or longer: nothing it reads would act.
    #[error("control.delay_s = {delay_s}: must be shorter than the run ({duration_s} s)")]
    DelayBeyondRun {
        /// The delay, s.
        delay_s: f64,
        /// The run's duration, s.
        duration_s: f64,
    },
    /// The setpoint table could not be read.
    #[error("control.setpoint_csv = {path}: {reason}")]
    SetpointFile {
        /// The file.
        path: String,
        /// What was wrong.
        reason: String,
    },
}

/// The loop of a run, resolved once (the companions share it).
#[derive(Clone, Debug, PartialEq)]
pub struct LoopPlan {
    /// Feedback or feedforward alone.
    pub mode: ControlMode,
    /// The setpoint's shape and swing; its rest angle is the run's own start.
    pub setpoint: Setpoint,
    /// The static map voltage ↔ angle (for the feedforward).
    pub map: Option<StaticMap>,
    /// The controller's gains.
    pub gains: PidGains,
    /// The sensor.
    pub sensor: SensorSpec,
    /// The sample period, s.
    pub sample_period_s: f64,
    /// The MFC's voltage range, V.
    pub limits: (f64, f64),
}

/// The loop of `preset` (None: open loop).
pub fn loop_plan(preset: &Preset) -> Result<Option<LoopPlan>, ClosedLoopError> {
    let t = &preset.control;
    if !t.is_active() {
        return Ok(None);
    }
    let map = t
        .feedforward
        .then(|| StaticMap::of(preset))
        .transpose()
        .map_err(ClosedLoopError::StaticMap)?;
    Ok(Some(LoopPlan {
        mode: t.mode,
        setpoint: loop_setpoint(preset)?,
        map,
        gains: PidGains {
            kp: t.kp_v_per_deg,
            ki: t.ki_v_per_deg_s,
            kd: t.kd_v_s_per_deg,
            derivative_filter_hz: t.derivative_filter_hz,
            velocity_gain: t.velocity_gain_v_s_per_deg,
        },
        sensor: SensorSpec {
            delay_s: t.delay_s,
            quantisation_deg: t.quantisation_deg,
            noise_deg: t.noise_deg,
            seed: t.noise_seed as u64,
        },
        sample_period_s: t.sample_period_s(),
        limits: (
            preset.excitation.voltage_min_v,
            preset.excitation.voltage_max_v,
        ),
    }))
}

/// The setpoint of `preset`'s `[control]` table about a rest angle of 0° (a run puts its own
/// rest angle in), its csv table read — without the static map a loop's feedforward needs.
pub fn loop_setpoint(preset: &Preset) -> Result<Setpoint, ClosedLoopError> {
    let t = &preset.control;
    let table = match (&t.setpoint, &t.setpoint_csv) {
        (SetpointKind::Csv, Some(path)) => read_table(path)?,
        _ => Vec::new(),
    };
    Ok(Setpoint {
        kind: t.setpoint,
        rest_deg: 0.0,
        swing_deg: t.setpoint_swing_deg,
        frequency_hz: t.setpoint_frequency_hz,
        cycles: t.setpoint_cycles.clamp(1, i64::from(u32::MAX)) as u32,
        table,
    })
}

/// Rows `t_s,flap_deg` of a setpoint table (a header line allowed), ascending in time.
fn read_table(path: &str) -> Result<Vec<(f64, f64)>, ClosedLoopError> {
    let fail = |reason: String| ClosedLoopError::SetpointFile {
        path: path.to_string(),
        reason,
    };
    let text = std::fs::read_to_string(path).map_err(|e| fail(e.to_string()))?;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed = match cells[..] {
            [a, b, ..] => a.parse::<f64>().ok().zip(b.parse::<f64>().ok()),
            _ => None,
        };
        match parsed {
            Some((t, y)) if t.is_finite() && y.is_finite() => rows.push((t, y)),
            _ if i == 0 => {}
            _ => {
                return Err(fail(format!(
                    "line {}: not two numbers t_s,flap_deg",
                    i + 1
                )));
            }
        }
    }
    if rows.len() < 2 || rows.windows(2).any(|w| w[1].0 <= w[0].0) {
        return Err(fail("needs at least two rows with rising t_s".into()));
    }
    Ok(rows)
}

impl LoopPlan {
    /// The sample rate, Hz.
    pub fn control_rate_hz(&self) -> f64 {
        1.0 / self.sample_period_s
    }
}

/// The largest step at or below `step_s` of which four divide the loop's sample period.
pub fn fit_step(plan: &LoopPlan, step_s: f64) -> f64 {
    let quarter = 0.25 * plan.sample_period_s;
    quarter / (quarter / step_s).ceil().max(1.0)
}

/// The loop while a simulation steps: the controller, the sensor and the outputs on their way.
pub struct LoopState<'a> {
    plan: &'a LoopPlan,
    setpoint: Setpoint,
    pid: Pid,
    sensor: Sensor,
    next_sample: u64,
    pending: VecDeque<(f64, f64)>,
    rest_v: f64,
}

impl<'a> LoopState<'a> {
    /// The loop of `plan` on `sim` at its start: the setpoint about its rest angle, the
    /// MFCs held at the voltage the run rests at.
    pub fn start(plan: &'a LoopPlan, sim: &mut Simulation) -> Self {
        let rest_deg = sim.equilibrium_flap_angle_rad().to_degrees();
        let rest_v = sim.excitation().start_voltage_v();
        sim.hold_command(Some(rest_v));
        Self {
            plan,
            setpoint: Setpoint {
                rest_deg,
                ..plan.setpoint.clone()
            },
            pid: Pid::new(plan.gains, plan.sample_period_s, plan.limits),
            sensor: Sensor::new(plan.sensor),
            next_sample: 0,
            pending: VecDeque::new(),
            rest_v,
        }
    }

    /// The setpoint with the run's rest angle.
    pub fn setpoint(&self) -> &Setpoint {
        &self.setpoint
    }

    /// Samples at which the controller's output was at a voltage limit.
    pub fn saturated_samples(&self) -> u64 {
        self.pid.saturated_samples()
    }

    fn feedforward_v(&self, angle_deg: f64) -> f64 {
        self.plan.map.as_ref().map_or(self.rest_v, |m| {
            m.voltage_for(angle_deg - self.setpoint.rest_deg + m.angle_at_zero_deg())
        })
    }

    /// Before the step from the simulation's time: samples if a sample instant has come,
    /// applies the outputs whose delay is over.
    pub fn before_step(&mut self, sim: &mut Simulation) {
        let t = sim.time_s();
        let ts = self.plan.sample_period_s;
        // Half a step of slack: the sample instants are on the step grid.
        let slack = 0.5 * sim.options().time_step_s;
        while (self.next_sample as f64) * ts <= t + slack {
            let at = self.next_sample as f64 * ts;
            let reference = self.setpoint.angle_deg(at);
            let ff = self.feedforward_v(reference);
            let u = match self.plan.mode {
                ControlMode::Feedforward | ControlMode::Off => {
                    ff.clamp(self.plan.limits.0, self.plan.limits.1)
                }
                ControlMode::Feedback => {
                    let measured = self.sensor.read(sim.flap_angle_rad().to_degrees());
                    let ff = if self.plan.map.is_some() { ff } else { 0.0 };
                    self.pid.update(reference, measured, ff)
                }
            };
            self.pending.push_back((at + self.sensor.delay_s(), u));
            self.next_sample += 1;
        }
        let mut latest = None;
        while self.pending.front().is_some_and(|(at, _)| *at <= t + slack) {
            latest = self.pending.pop_front().map(|(_, u)| u);
        }
        if let Some(u) = latest {
            sim.hold_command(Some(u));
        }
    }
}
