//! What a closed-loop run reports: how well the flap tracked its setpoint (RMS and largest
//! error, in ° and in % of the commanded swing; a step's overshoot and 2 % settling time),
//! how often the output hit the MFC's limits, and the loop linearised at the operating point:
//! gain and phase margins, bandwidth, stability.

use serde::Serialize;

use super::{LoopPlan, StaticMap};
use crate::control::linear::{Margins, closed_loop, margins};
use crate::control::setpoint::Setpoint;
use crate::model::{ControlMode, Preset, SetpointKind};
use crate::sim::LinearModel;

/// How the flap followed its setpoint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tracking {
    /// The commanded swing, °.
    pub swing_deg: f64,
    /// RMS of angle − setpoint over the profile (a step: the whole run), °.
    pub rms_error_deg: f64,
    /// Largest |angle − setpoint| there, °.
    pub max_error_deg: f64,
    /// RMS error, % of the swing.
    pub rms_error_pct: f64,
    /// Largest error, % of the swing.
    pub max_error_pct: f64,
    /// A step's overshoot past its target, % of the swing.
    pub overshoot_pct: Option<f64>,
    /// A step's 2 % settling time: after it the angle stays within 2 % of the swing of the
    /// target, s.
    pub settling_time_s: Option<f64>,
}

/// The loop linearised at the operating point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LinearLoop {
    /// The voltage held for the linearisation (the static map's at the setpoint's mean), V.
    pub operating_voltage_v: f64,
    /// The plant's static gain there, °/V.
    pub static_gain_deg_per_v: f64,
    /// The delay the margins count (the sensor's plus half a sample for the hold), s.
    pub loop_delay_s: f64,
    /// Margins and bandwidth.
    pub margins: Margins,
    /// Whether the closed loop (the delay as a first-order Padé) has all poles in the left half plane.
    pub stable: bool,
    /// Its largest pole's real part, 1/s (> 0: unstable).
    pub spectral_abscissa_per_s: f64,
}

/// A closed-loop run's figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ControlReport {
    /// Feedback or feedforward alone.
    pub mode: ControlMode,
    /// The setpoint's shape.
    pub setpoint: SetpointKind,
    /// The rest angle the setpoint is about, °.
    pub rest_deg: f64,
    /// The tracking.
    pub tracking: Tracking,
    /// Samples at which the output was at a voltage limit.
    pub saturated_samples: u64,
    /// The linear loop (feedback only; None if the linearisation failed).
    pub linear: Option<LinearLoop>,
}

/// The tracking of the flap curve `t`, `flap` (°) against `setpoint`.
pub fn tracking(setpoint: &Setpoint, t: &[f64], flap: &[f64]) -> Tracking {
    let swing = setpoint.commanded_swing_deg().max(1e-12);
    let end = setpoint.end_s().unwrap_or(f64::INFINITY);
    let errors: Vec<(f64, f64)> = t
        .iter()
        .zip(flap)
        .filter(|(t, _)| **t <= end + 1e-9)
        .map(|(&t, &y)| (t, y - setpoint.angle_deg(t)))
        .collect();
    let n = errors.len().max(1) as f64;
    let rms = (errors.iter().map(|e| e.1 * e.1).sum::<f64>() / n).sqrt();
    let max = errors.iter().map(|e| e.1.abs()).fold(0.0, f64::max);
    let (overshoot_pct, settling_time_s) = if setpoint.kind == SetpointKind::Step {
        let target = setpoint.rest_deg + setpoint.swing_deg;
        let sign = setpoint.swing_deg.signum();
        let beyond = flap.iter().map(|y| sign * (y - target)).fold(0.0, f64::max);
        let band = 0.02 * swing;
        let last_out = flap.iter().rposition(|y| (y - target).abs() > band);
        let settling = match last_out {
            Some(i) if i + 1 < t.len() => Some(t[i + 1]),
            Some(_) => None,
            None => t.first().copied(),
        };
        (Some(100.0 * beyond / swing), settling)
    } else {
        (None, None)
    };
    Tracking {
        swing_deg: setpoint.commanded_swing_deg(),
        rms_error_deg: rms,
        max_error_deg: max,
        rms_error_pct: 100.0 * rms / swing,
        max_error_pct: 100.0 * max / swing,
        overshoot_pct,
        settling_time_s,
    }
}

/// The setpoint's mean angle over its profile (a step: its target), °.
fn mean_angle_deg(s: &Setpoint) -> f64 {
    match s.kind {
        SetpointKind::Step => s.rest_deg + s.swing_deg,
        SetpointKind::Pulsating => s.rest_deg + 0.5 * s.swing_deg,
        SetpointKind::Sine => s.rest_deg,
        SetpointKind::Csv => {
            let n = s.table.len().max(1) as f64;
            s.table.iter().map(|r| r.1).sum::<f64>() / n
        }
    }
}

/// The loop of `plan` on `preset` linearised about the setpoint's mean (`setpoint` with the
/// run's rest angle).
pub fn linear_loop(preset: &Preset, plan: &LoopPlan, setpoint: &Setpoint) -> Option<LinearLoop> {
    let map = match &plan.map {
        Some(m) => m.clone(),
        None => StaticMap::of(preset).ok()?,
    };
    let angle = mean_angle_deg(setpoint) - setpoint.rest_deg + map.angle_at_zero_deg();
    let v = map.voltage_for(angle);
    let plant = LinearModel::condensed(preset, v).ok()?.state_space_deg()?;
    let delay = plan.sensor.delay_s + 0.5 * plan.sample_period_s;
    let margins = margins(&plant, &plan.gains, delay)?;
    let cl = closed_loop(&plant.with_input_delay(delay), &plan.gains);
    Some(LinearLoop {
        operating_voltage_v: v,
        static_gain_deg_per_v: plant.dc_gain().unwrap_or(f64::NAN),
        loop_delay_s: delay,
        margins,
        stable: cl.is_stable(),
        spectral_abscissa_per_s: cl.spectral_abscissa(),
    })
}

/// The report of a closed-loop run of `preset` under `plan`: `setpoint` with the run's rest
/// angle, the run's flap curve, the saturated samples.
pub fn control_report(
    _preset: &Preset,
    plan: &LoopPlan,
    setpoint: &Setpoint,
    (t, flap): (&[f64], &[f64]),
    saturated_samples: u64,
) -> ControlReport {
    ControlReport {
        mode: plan.mode,
        setpoint: setpoint.kind,
        rest_deg: setpoint.rest_deg,
        tracking: tracking(setpoint, t, flap),
        saturated_samples,
        // Filled in once per run by the run layer (companions need none).
        linear: None,
    }
}

/// The loop of `preset` closed for analysis: its plan, the setpoint about the static rest,
/// and the mechanism linearised at the setpoint's mean (None if it has no loop or cannot be
/// linearised there).
struct AtOperatingPoint {
    preset: Preset,
    plan: LoopPlan,
    setpoint: Setpoint,
    voltage_v: f64,
    linear: LinearModel,
}

fn at_operating_point(preset: &Preset) -> Result<Option<AtOperatingPoint>, super::ClosedLoopError> {
    let mut p = preset.clone();
    p.control.mode = ControlMode::Feedback;
    let Some(plan) = super::loop_plan(&p)? else {
        return Ok(None);
    };
    let map = match &plan.map {
        Some(m) => m.clone(),
        None => StaticMap::of(&p).map_err(super::ClosedLoopError::StaticMap)?,
    };
    let setpoint = Setpoint {
        rest_deg: map.angle_at_zero_deg(),
        ..plan.setpoint.clone()
    };
    let voltage_v = map.voltage_for(mean_angle_deg(&setpoint));
    let Ok(linear) = LinearModel::condensed(&p, voltage_v) else {
        return Ok(None);
    };
    Ok(Some(AtOperatingPoint {
        preset: p,
        plan,
        setpoint,
        voltage_v,
        linear,
    }))
}

/// PID gains for the loop of `preset` (its sensor, its setpoint's operating point) that give
/// the linearised loop the phase margin `phase_margin_deg` (the delay counted), with the
/// loop's figures at those gains. None if no crossover gives it with a stable loop and a gain
/// margin of 2.
pub fn tune(
    preset: &Preset,
    phase_margin_deg: f64,
) -> Result<Option<(crate::control::pid::PidGains, LinearLoop)>, super::ClosedLoopError> {
    let Some(AtOperatingPoint {
        preset: p,
        plan,
        setpoint,
        linear,
        ..
    }) = at_operating_point(preset)?
    else {
        return Ok(None);
    };
    let Some(plant) = linear.state_space_deg() else {
        return Ok(None);
    };
    let delay = plan.sensor.delay_s + 0.5 * plan.sample_period_s;
    // The derivative filter below a fifth of the sample rate.
    let max_filter_hz = 0.2 * plan.control_rate_hz();
    let Some(gains) = crate::control::linear::tune(&plant, phase_margin_deg, delay, max_filter_hz)
    else {
        return Ok(None);
    };
    let tuned = LoopPlan { gains, ..plan };
    Ok(linear_loop(&p, &tuned, &setpoint).map(|l| (gains, l)))
}

/// The loop linearised for an outside check: the plant as state space, the gains, the
/// figures acmlab gives with and without the delay, and the integral-only gain limit of the
/// flap mode's second-order picture, k_i·K_s < 2ζω_n.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LoopAnalysis {
    /// Voltage held for the linearisation, V.
    pub operating_voltage_v: f64,
    /// A (rows), B, C of the plant voltage → flap angle (°/V); D = 0.
    pub plant_a: Vec<Vec<f64>>,
    /// B.
    pub plant_b: Vec<f64>,
    /// C.
    pub plant_c: Vec<f64>,
    /// The gains analysed.
    pub gains: crate::control::pid::PidGains,
    /// The loop with the sensor's delay and the hold.
    pub with_delay: LinearLoop,
    /// The continuous loop without delay: margins (python-control's `stability_margins`).
    pub margins_no_delay: crate::control::linear::Margins,
    /// Its setpoint step response's figures (python-control's `step_info`, 2 %).
    pub step_info_no_delay: Option<crate::control::linear::StepInfo>,
    /// Whether that loop is stable.
    pub stable_no_delay: bool,
    /// The flap mode there: undamped f_n, Hz, and ζ.
    pub flap_mode_hz: f64,
    /// ζ of the flap mode.
    pub flap_mode_zeta: f64,
    /// 2ζω_n/K_s, V/(°·s): an integral-only loop is stable below it (second-order picture).
    pub integral_gain_limit: f64,
}

/// The analysis of `preset`'s loop with its own gains (or `gains`), at the setpoint's
/// operating point.
pub fn analyse_loop(
    preset: &Preset,
    gains: Option<crate::control::pid::PidGains>,
) -> Result<Option<LoopAnalysis>, super::ClosedLoopError> {
    use crate::control::linear::{margins, step_info};
    let Some(AtOperatingPoint {
        preset: p,
        mut plan,
        setpoint,
        voltage_v: v,
        linear,
    }) = at_operating_point(preset)?
    else {
        return Ok(None);
    };
    if let Some(g) = gains {
        plan.gains = g;
    }
    let Some(plant) = linear.state_space_deg() else {
        return Ok(None);
    };
    let Ok(modal) = crate::sim::ModalAnalysis::of(linear) else {
        return Ok(None);
    };
    let Some(with_delay) = linear_loop(&p, &plan, &setpoint) else {
        return Ok(None);
    };
    let Some(margins_no_delay) = margins(&plant, &plan.gains, 0.0) else {
        return Ok(None);
    };
    let cl = closed_loop(&plant, &plan.gains);
    let stable_no_delay = cl.is_stable();
    let step_info_no_delay = if stable_no_delay {
        cl.dc_gain().map(|fin| {
            let (t, y) = cl.step_response(1e-3, 20_000);
            step_info(&t, &y, fin)
        })
    } else {
        None
    };
    let f = modal.flap_mode();
    let ks = plant.dc_gain().unwrap_or(f64::NAN);
    let rows = plant.a.nrows();
    Ok(Some(LoopAnalysis {
        operating_voltage_v: v,
        plant_a: (0..rows)
            .map(|i| plant.a.row(i).iter().copied().collect())
            .collect(),
        plant_b: plant.b.iter().copied().collect(),
        plant_c: plant.c.iter().copied().collect(),
        gains: plan.gains,
        with_delay,
        margins_no_delay,
        step_info_no_delay,
        stable_no_delay,
        flap_mode_hz: f.natural_frequency_hz,
        flap_mode_zeta: f.damping_ratio,
        integral_gain_limit: 2.0 * f.damping_ratio * std::f64::consts::TAU * f.natural_frequency_hz
            / ks,
    }))
}
