//! Frequency-response sweep of the multibody model: one simulated burst per frequency (in
//! parallel across cores), identified mean opening, forced amplitude and phase lag, beside the
//! analytic 1-DOF curve scaled by the mechanism's static gain.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::analysis::summarize;
use crate::analytic::Oscillator;
use crate::excitation::Excitation;
use crate::io::Table;
use crate::model::{Derived, Preset};
use crate::sim::{FlapAnalogue, LinearModel};
use crate::sim::{SimError, SimOptions, Simulation};
use num_complex::Complex64;

/// One frequency of a sweep.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SweepPoint {
    /// Excitation frequency, Hz.
    pub frequency_hz: f64,
    /// Mean opening during the burst, °.
    pub mean_deg: f64,
    /// Forced amplitude at the excitation frequency, °.
    pub amplitude_deg: f64,
    /// Phase lag behind the input's harmonic, °.
    pub phase_lag_deg: f64,
    /// Analytic 1-DOF amplitude (static gain × A/2 × |H|), °.
    pub analytic_amplitude_deg: f64,
    /// Analytic phase lag, °.
    pub analytic_phase_lag_deg: f64,
    /// Amplitude of the mechanism's linear model at the operating point (Bode), °.
    pub linear_amplitude_deg: f64,
    /// Phase lag of the linear model at the operating point, °.
    pub linear_phase_lag_deg: f64,
    /// Free-oscillation frequency identified after the burst, Hz (NaN if none).
    pub free_frequency_hz: f64,
}

/// Static gain of the flap, ° per metre of exciter stroke, from the statics at the mean voltage.
pub fn static_gain_deg_per_m(preset: &Preset) -> Result<f64, SimError> {
    Ok(FlapAnalogue::of(preset)?.gain_deg_per_m)
}

/// Logarithmically spaced frequencies from `from` to `to`, Hz.
pub fn log_frequencies(from: f64, to: f64, points: usize) -> Vec<f64> {
    if points <= 1 {
        return vec![from];
    }
    (0..points)
        .map(|i| from * (to / from).powf(i as f64 / (points - 1) as f64))
        .collect()
}

/// Simulates every frequency (`threads` at a time); `progress` is called with the number done.
pub fn sweep(
    preset: &Preset,
    frequencies: &[f64],
    decay_s: f64,
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<SweepPoint>, SimError> {
    let analogue = FlapAnalogue::of(preset)?;
    let gain = analogue.gain_deg_per_m;
    let linear = LinearModel::condensed(preset, analogue.operating.held_voltage_v)?;
    let stroke = Derived::new(preset)
        .first_active()
        .map_or(0.0, |e| e.stroke_per_volt_m_per_v)
        * preset.excitation.voltage_amplitude_v;
    let osc = analogue.oscillator();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<SweepPoint, SimError>>>> =
        Mutex::new(vec![None; frequencies.len()]);
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(&f) = frequencies.get(i) else { break };
                    let point = run_one(preset, f, decay_s, gain, stroke, &osc, &linear);
                    if let Ok(mut r) = results.lock() {
                        r[i] = Some(point);
                    }
                    progress(done.fetch_add(1, Ordering::SeqCst) + 1);
                }
            });
        }
    });
    let results = results.into_inner().unwrap_or_else(|p| p.into_inner());
    results
        .into_iter()
        .map(|r| {
            r.unwrap_or(Err(SimError::Internal(
                "a sweep point was not computed".into(),
            )))
        })
        .collect()
}

fn run_one(
    preset: &Preset,
    f: f64,
    decay_s: f64,
    gain: f64,
    stroke: f64,
    osc: &Oscillator,
    linear: &LinearModel,
) -> Result<SweepPoint, SimError> {
    let mut p = preset.clone();
    p.excitation.frequency_hz = f;
    p.simulation.time_step_s = None; // the default, refined for high frequencies
    let mut sim = Simulation::with_options(&p, SimOptions::from_preset(&p))?;
    let exc = Excitation::from_params(&p.excitation);
    let end = exc.end_time_s().unwrap_or(5.0);
    sim.run_until(end + decay_s)?;
    let r = sim.recorder();
    let (t, y) = (
        r.series("t_s").unwrap_or_default(),
        r.series("flap_deg").unwrap_or_default(),
    );
    let s = summarize(&t, &y, &exc, osc);
    let (ratio, lag) = osc.transmissibility(f);
    let (linear_amplitude_deg, linear_phase_lag_deg) =
        linear_response(linear, f, 0.5 * preset.excitation.voltage_amplitude_v);
    Ok(SweepPoint {
        frequency_hz: f,
        mean_deg: s.mean,
        amplitude_deg: s.amplitude.unwrap_or(f64::NAN),
        phase_lag_deg: s.phase_lag_deg.unwrap_or(f64::NAN),
        analytic_amplitude_deg: gain * 0.5 * stroke * ratio,
        analytic_phase_lag_deg: lag.to_degrees(),
        linear_amplitude_deg,
        linear_phase_lag_deg,
        free_frequency_hz: s
            .free_oscillation
            .map_or(f64::NAN, |d| d.damped_frequency_hz),
    })
}

/// Amplitude (°) and phase lag (°, 0…360) of the linear model's flap response to a harmonic
/// voltage of amplitude `voltage_amplitude_v` at `frequency_hz`.
pub fn linear_response(
    linear: &LinearModel,
    frequency_hz: f64,
    voltage_amplitude_v: f64,
) -> (f64, f64) {
    let g = linear
        .frequency_response(frequency_hz)
        .unwrap_or(Complex64::new(f64::NAN, 0.0));
    let lag = (-g.arg()).rem_euclid(std::f64::consts::TAU);
    (
        (g.norm() * voltage_amplitude_v).to_degrees(),
        lag.to_degrees(),
    )
}

/// The sweep as a table (header `frequency_hz,mean_deg,amplitude_deg,phase_lag_deg,analytic_amplitude_deg,…`).
pub fn to_table(points: &[SweepPoint]) -> Table {
    let mut t = Table::new([
        "frequency_hz",
        "mean_deg",
        "amplitude_deg",
        "phase_lag_deg",
        "analytic_amplitude_deg",
        "analytic_phase_lag_deg",
        "linear_amplitude_deg",
        "linear_phase_lag_deg",
        "free_frequency_hz",
    ]);
    for p in points {
        t.rows.push(vec![
            p.frequency_hz,
            p.mean_deg,
            p.amplitude_deg,
            p.phase_lag_deg,
            p.analytic_amplitude_deg,
            p.analytic_phase_lag_deg,
            p.linear_amplitude_deg,
            p.linear_phase_lag_deg,
            p.free_frequency_hz,
        ]);
    }
    t
}
