//! The residual vibration a shaper leaves on the rapier model, measured: the same run shaped
//! and unshaped at the preset's tolerance, each flap curve's peak-to-peak over equally long
//! windows that start where each command ends (the unshaped step at once, the shaped one
//! after its last impulse) — Singer & Seering's V, measured instead of predicted. The curves
//! are first freed of what is not vibration: a centred running mean over one damped period
//! of the design mode is taken off (a slow drift, the MFC's creep, is not counted), so each
//! window starts half a period after its command's end and ends half a period before the run's.

use serde::Serialize;

use super::super::{RunError, RunOutput, RunRequest, default_duration_s};
use crate::excitation::Excitation;
use crate::model::{Preset, ShaperKind};
use crate::sim::SimOptions;

/// Simulated time after the shaped command's end when no duration is given, s.
pub const SETTLE_AFTER_S: f64 = 6.0;

/// The flap's vibration after one run's command.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RunResidual {
    /// Time the command reaches its final value, s.
    pub command_end_s: f64,
    /// Peak-to-peak of the flap angle (less its running mean) over the window from half a
    /// period after there, °.
    pub peak_to_peak_deg: f64,
    /// Flap angle at the end of the run, °.
    pub final_deg: f64,
}

/// A shaped run against the same run unshaped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ResidualMeasurement {
    /// The shaped run.
    pub shaped: RunResidual,
    /// The unshaped run.
    pub unshaped: RunResidual,
    /// Length of both windows, s.
    pub window_s: f64,
    /// The running mean's span (the design mode's damped period), s.
    pub period_s: f64,
    /// Shaped over unshaped peak-to-peak.
    pub ratio: f64,
}

/// Peak-to-peak of `run`'s flap angle less its centred running mean over `period_s`, over
/// [`from_s` + period/2, `from_s` + period/2 + `window_s`], °, and its last value.
pub fn residual_after(run: &RunOutput, from_s: f64, window_s: f64, period_s: f64) -> RunResidual {
    let (t, flap) = run.flap_curve();
    let dt = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
    let half = ((0.5 * period_s / dt).round() as usize).max(1);
    let mut prefix = Vec::with_capacity(flap.len() + 1);
    prefix.push(0.0);
    for y in &flap {
        prefix.push(prefix.last().copied().unwrap_or(0.0) + y);
    }
    let start = from_s + 0.5 * period_s;
    let (lo, hi) = (half..flap.len().saturating_sub(half))
        .filter(|&i| t[i] >= start - 1e-9 && t[i] <= start + window_s + 1e-9)
        .map(|i| flap[i] - (prefix[i + half + 1] - prefix[i - half]) / (2 * half + 1) as f64)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
    RunResidual {
        command_end_s: from_s,
        peak_to_peak_deg: if hi >= lo { hi - lo } else { f64::NAN },
        final_deg: flap.last().copied().unwrap_or(f64::NAN),
    }
}

/// Runs `preset` (which has a shaper) shaped and with its shaper off, each at the preset's
/// tolerance for `duration_s` (None: the burst, the shaper and 6 s more), and measures both
/// residuals; with the two runs.
pub fn measure_residual(
    preset: &Preset,
    duration_s: Option<f64>,
) -> Result<(ResidualMeasurement, RunOutput, RunOutput), RunError> {
    let mut unshaped_preset = preset.clone();
    unshaped_preset.shaper.kind = ShaperKind::None;
    let design = super::shaped_command(preset)?;
    let delay_s = design.as_ref().map_or(0.0, |d| d.train.duration_s());
    let unshaped_end_s = Excitation::from_params(&preset.excitation).command_end_s();
    let shaped_end_s = unshaped_end_s + delay_s;
    let duration_s =
        duration_s.unwrap_or_else(|| default_duration_s(preset).max(shaped_end_s + SETTLE_AFTER_S));
    let period_s = design.as_ref().map_or(1.0, |d| {
        let m = d.modes[0];
        crate::control::shaping::closed_form::damped_period_s(
            m.natural_frequency_hz,
            m.damping_ratio,
        )
    });
    let window_s = duration_s - shaped_end_s - period_s;
    let run =
        |p: &Preset| RunRequest::simulate(p, SimOptions::from_preset(p), duration_s, true).run();
    let shaped = run(preset)?;
    let unshaped = run(&unshaped_preset)?;
    let s = residual_after(&shaped, shaped_end_s, window_s, period_s);
    let u = residual_after(&unshaped, unshaped_end_s, window_s, period_s);
    Ok((
        ResidualMeasurement {
            shaped: s,
            unshaped: u,
            window_s,
            period_s,
            ratio: s.peak_to_peak_deg / u.peak_to_peak_deg,
        },
        shaped,
        unshaped,
    ))
}
