//! The accuracy table: wall time, real-time factor and the flap-angle error of a run against
//! the same scheme at a tenth of its step, for several steps and schemes (the book's, book/src/speed.md).

use crate::model::{CellFidelity, Preset};
use crate::run::{RunError, RunRequest};
use crate::sim::SimOptions;
use crate::sim::options::DEFAULT_DT_FULL_S;

/// Interval of the compared samples, s.
pub const SAMPLE_INTERVAL_S: f64 = 0.01;

/// The flap angle of a run sampled every `sample_s` (interpolated between steps), with the
/// stepping's wall time.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledRun {
    /// Flap angle at k·sample_s, °.
    pub flap_deg: Vec<f64>,
    /// Wall time of the stepping, s.
    pub wall_s: f64,
    /// The run's own error estimate, if asked.
    pub estimate: Option<crate::run::ErrorEstimate>,
    /// The step of the sampled run, s.
    pub step_s: f64,
    /// Every step run (a tolerance's attempts), s.
    pub steps_tried_s: Vec<f64>,
}

/// Runs `preset` with `options` for `duration_s`, sampling the flap angle at k·`sample_s`
/// exactly, interpolated linearly between the steps around each instant: the first step at
/// or after a sample time lies up to dt after it, which for a dt that does not divide the
/// sample interval (4 or 7 ms against 10 ms) put up to 0.4° of mere timing into the "error".
pub fn sampled_run(
    preset: &Preset,
    options: SimOptions,
    duration_s: f64,
    sample_s: f64,
) -> Result<SampledRun, RunError> {
    sampled_run_estimated(preset, options, duration_s, sample_s, Accuracy::Plain)
}

/// How a sampled run chooses its step and says how far off it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Accuracy {
    /// The options' step, no estimate.
    Plain,
    /// The options' step, with the run's error estimate.
    Estimated,
    /// The options' step, extrapolated where that is sound, with its estimate.
    Extrapolated,
    /// The step chosen for this RMS error target, °.
    Tolerance(f64),
}

/// [`sampled_run`], with the run's error estimate or a tolerance (the samples of its last
/// attempt).
pub fn sampled_run_estimated(
    preset: &Preset,
    options: SimOptions,
    duration_s: f64,
    sample_s: f64,
    accuracy: Accuracy,
) -> Result<SampledRun, RunError> {
    let mut flap_deg = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    let mut k = 0u64;
    let mut observe = |n: u64, sim: &crate::sim::Simulation| {
        if n == 0 {
            // A tolerance's next attempt starts again from t = 0.
            flap_deg.clear();
            prev = None;
            k = 0;
        }
        let now = (sim.time_s(), sim.flap_angle_rad().to_degrees());
        let before = prev.unwrap_or(now);
        while (k as f64) * sample_s <= now.0 + 1e-12 {
            let at = k as f64 * sample_s;
            let w = if now.0 > before.0 {
                (at - before.0) / (now.0 - before.0)
            } else {
                1.0
            };
            flap_deg.push(before.1 + w.clamp(0.0, 1.0) * (now.1 - before.1));
            k += 1;
        }
        prev = Some(now);
    };
    let request = RunRequest::new(preset, options, duration_s).observe(&mut observe);
    let run = match accuracy {
        Accuracy::Plain => request.run()?,
        Accuracy::Estimated => request.estimate_error().run()?,
        Accuracy::Extrapolated => request.extrapolate().run()?,
        Accuracy::Tolerance(deg) => request.tolerance(deg).run()?,
    };
    // An extrapolated result is in the table, not in the states the run stepped through.
    if run.error_estimate.is_some_and(|e| e.extrapolated) {
        let (t, flap) = run.flap_curve();
        flap_deg = sample_curve(&t, &flap, sample_s);
    }
    Ok(SampledRun {
        flap_deg,
        wall_s: run.wall_s,
        estimate: run.error_estimate,
        step_s: run.options.time_step_s,
        steps_tried_s: run
            .tolerance
            .map_or_else(|| vec![run.options.time_step_s], |t| t.steps_tried_s),
    })
}

/// A curve (`t` ascending, s) sampled every `sample_s` from t = 0 to its end, linearly
/// interpolated.
pub fn sample_curve(t: &[f64], y: &[f64], sample_s: f64) -> Vec<f64> {
    let end = t.last().copied().unwrap_or(0.0);
    let mut out = Vec::new();
    let mut j = 0;
    let mut k = 0u64;
    while (k as f64) * sample_s <= end + 1e-12 {
        let at = k as f64 * sample_s;
        while j + 1 < t.len() && t[j + 1] < at {
            j += 1;
        }
        let v = if j + 1 < t.len() && t[j + 1] > t[j] {
            let w = ((at - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
            y[j] + w * (y[j + 1] - y[j])
        } else {
            y[j]
        };
        out.push(v);
        k += 1;
    }
    out
}

/// Largest and RMS difference of two sampled curves over their common length, °.
pub fn errors(a: &[f64], reference: &[f64]) -> (f64, f64) {
    let n = a.len().min(reference.len());
    let (mut max, mut sq) = (0.0f64, 0.0);
    for i in 0..n {
        let e = (a[i] - reference[i]).abs();
        max = max.max(e);
        sq += e * e;
    }
    (max, (sq / n.max(1) as f64).sqrt())
}

/// One row of the accuracy table.
#[derive(Clone, Debug, PartialEq)]
pub struct AccuracyRow {
    /// Cell model.
    pub fidelity: CellFidelity,
    /// Time step, s.
    pub dt_s: f64,
    /// Damping compensation β.
    pub beta: f64,
    /// Damper centring γ.
    pub gamma: f64,
    /// Wall time of the run, s.
    pub wall_s: f64,
    /// Simulated over wall time.
    pub real_time_factor: f64,
    /// Largest flap-angle error against dt/10, °.
    pub max_error_deg: f64,
    /// RMS flap-angle error against dt/10, °.
    pub rms_error_deg: f64,
}

impl AccuracyRow {
    /// The row as a line of the Markdown table of [`TABLE_HEADER`].
    pub fn markdown(&self) -> String {
        format!(
            "| {} | {} | ({}, {}) | {:.3} | {:.1}× | {:.4} | {:.4} |",
            self.fidelity,
            self.dt_s * 1e3,
            self.beta,
            self.gamma,
            self.wall_s,
            self.real_time_factor,
            self.max_error_deg,
            self.rms_error_deg
        )
    }
}

/// The Markdown table's header lines.
pub const TABLE_HEADER: &str = "| cells | dt (ms) | scheme (β, γ) | wall (s) | real-time factor | max error (°) | RMS error (°) |\n|---|---|---|---|---|---|---|";

/// The table for `preset` over `duration_s`: the condensed model at each of `dts` with the
/// schemes (β, γ) = (0, 0), (1, 0), (1, 1), and (unless `condensed_only`) the full cell at its
/// shipped step with (1, 1); `on_row` sees each row as it is measured.
pub fn accuracy_table(
    preset: &Preset,
    duration_s: f64,
    dts: &[f64],
    condensed_only: bool,
    on_row: &mut dyn FnMut(&AccuracyRow),
) -> Result<Vec<AccuracyRow>, RunError> {
    let fidelities: &[CellFidelity] = if condensed_only {
        &[CellFidelity::Condensed]
    } else {
        &[CellFidelity::Condensed, CellFidelity::Full]
    };
    let mut rows = Vec::new();
    for &fidelity in fidelities {
        let schemes: &[(f64, f64)] = match fidelity {
            CellFidelity::Condensed => &[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)],
            CellFidelity::Full => &[(1.0, 1.0)],
        };
        let dts: Vec<f64> = match fidelity {
            CellFidelity::Condensed => dts.to_vec(),
            CellFidelity::Full => vec![DEFAULT_DT_FULL_S],
        };
        for &(beta, gamma) in schemes {
            for &dt in &dts {
                let base = SimOptions {
                    fidelity,
                    time_step_s: dt,
                    damping_compensation: beta,
                    damping_centering: gamma,
                    ..SimOptions::from_preset(preset)
                };
                let run = sampled_run(preset, base, duration_s, SAMPLE_INTERVAL_S)?;
                let fine = SimOptions {
                    time_step_s: dt / 10.0,
                    ..base
                };
                let reference = sampled_run(preset, fine, duration_s, SAMPLE_INTERVAL_S)?;
                let (max, rms) = errors(&run.flap_deg, &reference.flap_deg);
                let row = AccuracyRow {
                    fidelity,
                    dt_s: dt,
                    beta,
                    gamma,
                    wall_s: run.wall_s,
                    real_time_factor: duration_s / run.wall_s,
                    max_error_deg: max,
                    rms_error_deg: rms,
                };
                on_row(&row);
                rows.push(row);
            }
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_fall_on_the_sampling_grid_whatever_the_step() {
        // 7 ms does not divide 10 ms: the samples are still at k·10 ms, one per interval, up
        // to the run's end at round(0.5 / 0.007) = 71 steps = 0.497 s.
        let mut p = Preset::demonstrator();
        p.excitation.frequency_hz = 2.0;
        let o = SimOptions {
            time_step_s: 7e-3,
            ..SimOptions::from_preset(&p)
        };
        let run = sampled_run(&p, o, 0.5, 0.01).expect("run");
        assert_eq!(run.flap_deg.len(), 50);
        let fine = SimOptions {
            time_step_s: 0.7e-3,
            ..o
        };
        let reference = sampled_run(&p, fine, 0.5, 0.01).expect("run");
        let (max, _) = errors(&run.flap_deg, &reference.flap_deg);
        assert!(max < 0.05, "max {max}°");
    }
}
