//! The summary printed after a run: mean opening, oscillation amplitude and phase lag of the
//! burst, peak, final value, the free oscillation after the burst and the regime.

use num_complex::Complex64;

use super::harmonic::fit_harmonic;
use super::identify::{FreeDecay, identify_free_decay_near};
use crate::analytic::{Oscillator, Regime};
use crate::excitation::Excitation;
use crate::model::Waveform;

/// What a response did, in the unit of the signal it was computed from.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ResponseSummary {
    /// Excitation frequency, Hz (None for a step, which has none, and for a chirp, which
    /// sweeps [`ResponseSummary::excitation_frequency_range_hz`]).
    pub excitation_frequency_hz: Option<f64>,
    /// Frequency ratio r = f_e/f0 (f0 identified from the free decay if possible, else the
    /// hint's); None for a step and a chirp.
    pub frequency_ratio: Option<f64>,
    /// Under- or over-critical (None for a step: its response is the static gain and the free
    /// oscillation; None for a chirp, which may pass through both).
    pub regime: Option<Regime>,
    /// A chirp's start and end frequency, Hz (None for the other waveforms).
    pub excitation_frequency_range_hz: Option<[f64; 2]>,
    /// A chirp's start and end frequency ratio against f0 (None for the other waveforms).
    pub frequency_ratio_range: Option<[f64; 2]>,
    /// Mean of the response during the burst, after its transient (fitted).
    pub mean: f64,
    /// Amplitude of the forced harmonic at the excitation frequency (fitted); `None` for a step
    /// and a chirp (no single frequency).
    pub amplitude: Option<f64>,
    /// Phase lag of the forced harmonic behind the input's, degrees; `None` for a step and a
    /// chirp.
    pub phase_lag_deg: Option<f64>,
    /// Largest value reached.
    pub peak: f64,
    /// Last value of the record.
    pub final_value: f64,
    /// The free oscillation after the burst, if the record holds enough of it.
    pub free_oscillation: Option<FreeDecay>,
}

/// Input harmonic phasor X (input's harmonic = Re{X e^{iωt}}) of a waveform, if it has one.
pub fn input_phasor(waveform: Waveform) -> Option<Complex64> {
    match waveform {
        Waveform::Pulsating | Waveform::Chirp => Some(Complex64::new(-1.0, 0.0)),
        Waveform::Sine => Some(Complex64::new(0.0, -1.0)),
        Waveform::Step => None,
    }
}

/// Summarises a sampled response `y(t)` to `excitation`. `mode_hint` (the flap mode's 1-DOF
/// analogue) is used when the record has too little free decay to identify the mode itself.
pub fn summarize(
    t: &[f64],
    y: &[f64],
    excitation: &Excitation,
    mode_hint: &Oscillator,
) -> ResponseSummary {
    let n = t.len().min(y.len());
    let (t, y) = (&t[..n], &y[..n]);
    let t_last = t.last().copied().unwrap_or(0.0);
    // A step's whole record after its first instant is its free oscillation about the new
    // equilibrium; a burst's begins at its end.
    let end = match excitation.waveform {
        Waveform::Step => 0.0,
        _ => excitation.end_time_s().unwrap_or(t_last).min(t_last),
    };
    let split = t.partition_point(|&ti| ti <= end);
    let hint_fd = mode_hint.damped_frequency_hz();
    // The drop right after the burst is the largest, most nonlinear swing: the fit starts at
    // its first turning point, where the free oscillation proper begins.
    let turn = first_extremum(&y[split..]).map_or(split, |i| split + i);
    let free_oscillation =
        if hint_fd > 0.0 && t_last - t.get(turn).copied().unwrap_or(t_last) >= 1.5 / hint_fd {
            identify_free_decay_near(&t[turn..], &y[turn..], Some(hint_fd)).ok()
        } else {
            None
        };

    let (f0, sigma, fd) = match &free_oscillation {
        Some(f) => (
            f.natural_frequency_hz(),
            f.decay_rate_per_s(),
            f.damped_frequency_hz,
        ),
        None => (
            mode_hint.natural_frequency_hz(),
            mode_hint.damping_ratio * mode_hint.omega0_rad_s,
            hint_fd,
        ),
    };
    let free_mode = (fd > 0.0).then_some((sigma, fd));
    let phasor = input_phasor(excitation.waveform);
    let (burst_t, burst_y) = (&t[..split], &y[..split]);
    let chirp = excitation.waveform == Waveform::Chirp;
    let (mean, amplitude, phase_lag_deg) = match phasor {
        // A chirp has no one frequency to fit a harmonic at: the mean over its burst.
        Some(_) if chirp => (
            burst_y.iter().sum::<f64>() / burst_y.len().max(1) as f64,
            None,
            None,
        ),
        Some(x) => match fit_harmonic(burst_t, burst_y, excitation.frequency_hz, free_mode) {
            Some(fit) => (
                fit.mean,
                Some(fit.amplitude),
                Some(fit.phase_lag_rad(x).to_degrees()),
            ),
            None => (f64::NAN, None, None),
        },
        None => (y.last().copied().unwrap_or(f64::NAN), None, None),
    };
    let frequency = phasor.filter(|_| !chirp).map(|_| excitation.frequency_hz);
    let frequency_ratio = frequency.map(|f| f / f0);
    let range = chirp.then_some([excitation.frequency_hz, excitation.chirp_end_frequency_hz]);
    ResponseSummary {
        excitation_frequency_hz: frequency,
        frequency_ratio,
        regime: frequency_ratio.map(Regime::of_ratio),
        excitation_frequency_range_hz: range,
        frequency_ratio_range: range.map(|[a, b]| [a / f0, b / f0]),
        mean,
        amplitude,
        phase_lag_deg,
        peak: y.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        final_value: y.last().copied().unwrap_or(f64::NAN),
        free_oscillation,
    }
}

/// Index of the first turning point (sign change of the slope) of `y`.
fn first_extremum(y: &[f64]) -> Option<usize> {
    (1..y.len().saturating_sub(1)).find(|&i| (y[i] - y[i - 1]) * (y[i + 1] - y[i]) < 0.0)
}
