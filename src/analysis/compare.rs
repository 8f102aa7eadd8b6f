//! A measured flap curve against a simulated one over the burst: each reduced to its steady
//! harmonic at the excitation frequency (mean, amplitude, phase lag), side by side.

use super::harmonic::{HarmonicFit, fit_harmonic};
use super::measured::Measured;
use super::summary::input_phasor;
use crate::excitation::Excitation;

/// The burst's harmonic of a measurement and of a simulation of the same input.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BurstComparison {
    /// The excitation frequency both are fitted at, Hz.
    pub frequency_hz: f64,
    /// The measurement's harmonic (°).
    pub measured: HarmonicFit,
    /// The simulation's harmonic (°).
    pub simulated: HarmonicFit,
    /// The measurement's phase lag behind the input's harmonic, °.
    pub measured_lag_deg: f64,
    /// The simulation's phase lag, °.
    pub simulated_lag_deg: f64,
}

/// The burst (0 … its end) of `measured`, shifted by `offset_s` (measured t + offset =
/// simulated t), and of the simulated curve `t_s`, `flap_deg`, each fitted with the harmonic
/// at the excitation's frequency; None for an input without a harmonic (a step), without an
/// end, or when either fit has too little of the burst.
pub fn compare_burst(
    measured: &Measured,
    offset_s: f64,
    t_s: &[f64],
    flap_deg: &[f64],
    excitation: &Excitation,
) -> Option<BurstComparison> {
    let x = input_phasor(excitation.waveform)?;
    let burst_end = excitation.end_time_s()?;
    let window = |ts: &[f64], ys: &[f64], shift: f64| -> (Vec<f64>, Vec<f64>) {
        ts.iter()
            .zip(ys)
            .map(|(t, y)| (t + shift, *y))
            .filter(|(t, _)| *t >= 0.0 && *t <= burst_end)
            .unzip()
    };
    let (mt, my) = window(&measured.t_s, &measured.angle_deg, offset_s);
    let (st, sy) = window(t_s, flap_deg, 0.0);
    let f = excitation.frequency_hz;
    let (m, s) = (
        fit_harmonic(&mt, &my, f, None)?,
        fit_harmonic(&st, &sy, f, None)?,
    );
    Some(BurstComparison {
        frequency_hz: f,
        measured_lag_deg: m.phase_lag_rad(x).to_degrees(),
        simulated_lag_deg: s.phase_lag_rad(x).to_degrees(),
        measured: m,
        simulated: s,
    })
}
