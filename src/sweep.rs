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
use crate::run::{RunError, RunRequest};
use crate::sim::{FlapAnalogue, LinearModel};
use crate::sim::{SimError, SimOptions};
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
    /// The run's estimated RMS error of the flap angle, °.
    pub error_estimate_rms_deg: f64,
    /// The run's estimated largest error of the flap angle, °.
    pub error_estimate_max_deg: f64,
    /// The step the run took (chosen for the preset's tolerance), s.
    pub time_step_s: f64,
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
    sweep_cancellable(
        preset,
        frequencies,
        decay_s,
        threads,
        progress,
        &std::sync::atomic::AtomicBool::new(false),
    )
}

/// As [`sweep`], stopped when `cancel` is raised: no point starts after it and the runs in
/// flight stop at their next step (the sweep then fails with the cancellation).
pub fn sweep_cancellable(
    preset: &Preset,
    frequencies: &[f64],
    decay_s: f64,
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &std::sync::atomic::AtomicBool,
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
    // `threads` in all, the runs' companions included (`crate::run::cores`).
    let budget = crate::run::cores::CoreBudget::new(threads);
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                crate::run::cores::within(&budget, || {
                    loop {
                        if cancel.load(Ordering::Relaxed) {
                            break;
                        }
                        let i = next.fetch_add(1, Ordering::SeqCst);
                        let Some(&f) = frequencies.get(i) else { break };
                        let point =
                            run_one(preset, f, decay_s, gain, stroke, &osc, &linear, cancel);
                        if let Ok(mut r) = results.lock() {
                            r[i] = Some(point);
                        }
                        progress(done.fetch_add(1, Ordering::SeqCst) + 1);
                    }
                });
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

#[allow(clippy::too_many_arguments)]
fn run_one(
    preset: &Preset,
    f: f64,
    decay_s: f64,
    gain: f64,
    stroke: f64,
    osc: &Oscillator,
    linear: &LinearModel,
    cancel: &std::sync::atomic::AtomicBool,
) -> Result<SweepPoint, SimError> {
    let mut p = preset.clone();
    p.excitation.frequency_hz = f;
    p.simulation.time_step_s = None; // the default, refined for high frequencies
    let exc = Excitation::from_params(&p.excitation);
    let end = exc.end_time_s().unwrap_or(5.0);
    let run = RunRequest::new(&p, SimOptions::from_preset(&p), end + decay_s)
        .preset_tolerance()
        .cancel(cancel)
        .run()
        .map_err(RunError::into_sim)?;
    let (t, y) = run.flap_curve();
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
        error_estimate_rms_deg: run.error_estimate.map_or(f64::NAN, |e| e.rms_deg),
        error_estimate_max_deg: run.error_estimate.map_or(f64::NAN, |e| e.max_deg),
        time_step_s: run.options.time_step_s,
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
        "error_estimate_rms_deg",
        "error_estimate_max_deg",
        "time_step_s",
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
            p.error_estimate_rms_deg,
            p.error_estimate_max_deg,
            p.time_step_s,
        ]);
    }
    t
}

/// The sweep's figure (1000 × 960 px): the forced amplitude and the mean opening beside the
/// analytic 1-DOF curve, the linear model's Bode curves at the operating point and at the
/// start, and the paper's Sec. 7 values; below, the phase lags.
pub fn response_figure(
    preset: &Preset,
    points: &[SweepPoint],
    analogue: &FlapAnalogue,
    (from_hz, to_hz): (f64, f64),
    voltage_v: f64,
    cycles: i64,
) -> Result<image::RgbaImage, SimError> {
    use crate::view::sweep_chart::{Series, SweepChart};
    let top = points
        .iter()
        .flat_map(|p| [p.amplitude_deg, p.mean_deg, p.analytic_amplitude_deg])
        .filter(|v| v.is_finite())
        .fold(5.0f64, f64::max);
    // Bode curves of the linear model on a fine grid: at the operating point (the mean
    // voltage held) and at the start (0 V); their gap at high voltage is the softening.
    let fine = log_frequencies(from_hz, to_hz, 300);
    let half = 0.5 * voltage_v;
    let bode = |held: f64| -> Result<Vec<(f64, f64, f64)>, SimError> {
        let lin = LinearModel::condensed(preset, held)?;
        Ok(fine
            .iter()
            .map(|&f| {
                let (a, lag) = linear_response(&lin, f, half);
                (f, a, lag)
            })
            .collect())
    };
    let op = bode(analogue.operating.held_voltage_v)?;
    let start = bode(0.0)?;
    let op_name = format!(
        "linear model, {:.0} V held (f0 {:.3} Hz)",
        analogue.operating.held_voltage_v, analogue.operating.natural_frequency_hz
    );
    let start_name = format!(
        "linear model, 0 V (f0 {:.3} Hz)",
        analogue.start.natural_frequency_hz
    );
    let top = op
        .iter()
        .chain(&start)
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .fold(top, f64::max)
        .min(3.0 * top);
    let chart = SweepChart {
        title: format!(
            "frequency response, {} V pulsating, {} cycles (rapier3d multibody)",
            voltage_v, cycles
        ),
        series: vec![
            Series {
                name: "forced amplitude ±°",
                points: points
                    .iter()
                    .map(|p| (p.frequency_hz, p.amplitude_deg))
                    .collect(),
                color: [200, 60, 40],
                markers: false,
            },
            Series {
                name: "analytic 1-DOF amplitude",
                points: points
                    .iter()
                    .map(|p| (p.frequency_hz, p.analytic_amplitude_deg))
                    .collect(),
                color: [40, 90, 200],
                markers: false,
            },
            Series {
                name: &op_name,
                points: op.iter().map(|p| (p.0, p.1)).collect(),
                color: [230, 140, 20],
                markers: false,
            },
            Series {
                name: &start_name,
                points: start.iter().map(|p| (p.0, p.1)).collect(),
                color: [150, 110, 200],
                markers: false,
            },
            Series {
                name: "mean opening °",
                points: points
                    .iter()
                    .map(|p| (p.frequency_hz, p.mean_deg))
                    .collect(),
                color: [40, 150, 70],
                markers: false,
            },
            Series {
                name: "paper Sec. 7: sim ±4° at 1 Hz, ±1.5° at 2 Hz",
                points: vec![(1.0, 4.0), (2.0, 1.5)],
                color: [0, 0, 0],
                markers: true,
            },
            Series {
                name: "paper Sec. 7: exp ±2° at 1 Hz, ±0.5° at 2 Hz",
                points: vec![(1.0, 2.0), (2.0, 0.5)],
                color: [150, 150, 150],
                markers: true,
            },
        ],
        f0_hz: analogue.oscillator().natural_frequency_hz(),
        x_range: (from_hz, to_hz),
        y_range: (0.0, (top * 1.1).ceil()),
    };
    let simulated_lags = unwrapped(
        points
            .iter()
            .map(|p| (p.frequency_hz, p.phase_lag_deg))
            .collect(),
    );
    let lag_top = simulated_lags.iter().map(|p| p.1).fold(200.0f64, f64::max);
    let phase = SweepChart {
        title: "phase lag behind the input's harmonic, °".into(),
        series: vec![
            Series {
                name: "simulated lag °",
                points: simulated_lags.clone(),
                color: [200, 60, 40],
                markers: true,
            },
            Series {
                name: "analytic 1-DOF lag °",
                points: points
                    .iter()
                    .map(|p| (p.frequency_hz, p.analytic_phase_lag_deg))
                    .collect(),
                color: [40, 90, 200],
                markers: false,
            },
            Series {
                name: &op_name,
                points: op.iter().map(|p| (p.0, p.2)).collect(),
                color: [230, 140, 20],
                markers: false,
            },
            Series {
                name: &start_name,
                points: start.iter().map(|p| (p.0, p.2)).collect(),
                color: [150, 110, 200],
                markers: false,
            },
        ],
        f0_hz: analogue.oscillator().natural_frequency_hz(),
        x_range: (from_hz, to_hz),
        // Room above the lags for the legend, which covers the chart's top right.
        y_range: (0.0, ((lag_top + 60.0) / 20.0).ceil() * 20.0),
    };
    let upper = chart.draw(1000, 600);
    let lower = phase.draw(1000, 360);
    let mut img = image::RgbaImage::new(1000, 960);
    image::imageops::replace(&mut img, &upper, 0, 0);
    image::imageops::replace(&mut img, &lower, 0, 600);
    Ok(img)
}

/// Phase lags along a sweep, °, each moved by whole turns to lie within 180° of the one before
/// it: the harmonic fit gives a lag in (−180, 180], so a lag just past 180° (a small harmonic
/// far above the mode) came out as −173° and was drawn at the chart's floor.
fn unwrapped(mut lags: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    for k in 1..lags.len() {
        let previous = lags[k - 1].1;
        let lag = &mut lags[k].1;
        if lag.is_finite() && previous.is_finite() {
            *lag -= 360.0 * ((*lag - previous) / 360.0).round();
        }
    }
    lags
}

#[cfg(test)]
mod tests {
    use super::unwrapped;

    #[test]
    fn a_lag_past_half_a_turn_stays_beside_its_neighbours() {
        let got = unwrapped(vec![
            (5.1, 171.9),
            (5.9, -172.8),
            (6.7, 115.1),
            (8.0, f64::NAN),
            (9.0, 100.0),
        ]);
        let lags: Vec<f64> = got.iter().map(|p| p.1).collect();
        assert!((lags[1] - 187.2).abs() < 1e-9, "{lags:?}");
        assert!((lags[2] - 115.1).abs() < 1e-9, "{lags:?}");
        assert!(
            lags[3].is_nan() && (lags[4] - 100.0).abs() < 1e-9,
            "{lags:?}"
        );
    }
}
