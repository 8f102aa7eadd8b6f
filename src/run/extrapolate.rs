//! Richardson extrapolation of a run with its companions: the result 2·y(h) − y(2h) and the
//! estimate of its own error from a third run at 4·h and a fourth at h/2 over the run's start.
//!
//! The shipped scheme has a first-order term at the steps a tolerance chooses (its error falls 2.6
//! × per halving from 1 ms on the default experiment, against the extrapolated 1/16-ms run), so
//! 2·y(h) − y(2h) cancels it: on the default experiment at 1 ms 0.0005° instead of 0.00067°
//! (0.0022° instead of 0.0077° while the condensed cells' Coriolis forces were implicit), at the
//! cost of the companion the plain run's estimate already needed. Its own error is estimated from
//! the next pair, R(2h, 4h): with a remainder falling s × per halving of the step, |R(h, 2h) −
//! R(2h, 4h)| / (s − 1), s measured on the run's first [`super::halving_rate::ORDER_WINDOW_SHARE`]
//! from R(h/2, h) ([`estimate`]). Above [`LARGEST_STEP_S`] a condensed pair is out of its
//! asymptotic range (the 80–97 Hz internal modes of the cell chain are not resolved at 4 ms and the
//! γ each joint may take shrinks), and so is it where its third run steps the excitation's period
//! fewer than [`THIRD_RUN_STEPS_PER_PERIOD`] times: the extrapolation is then used at a smaller
//! step. The full cell, whose dampers are not centred, is extrapolated up to
//! [`LARGEST_FULL_STEP_S`], where the step is the 2-ms output interval itself and the companion's
//! correction is interpolated on the rows it does not have.

use super::error_estimate::ErrorEstimate;
use super::halving_rate::{FASTEST_RATE, LEAST_RATE};
use crate::excitation::Excitation;
use crate::io::Table;
use crate::model::{CellFidelity, Preset};
use crate::sim::SimOptions;

/// The least RMS error an extrapolated run's estimate states, °: the extrapolation converges
/// to within about this and no further (R(1/4 ms, 1/2 ms) lay 0.0004 … 0.0022° from
/// R(1/16 ms, 1/8 ms) over the seven mechanisms; on a 304-V sine at 2.66 Hz the two bounds
/// gave 0.0003° for a measured 0.0011°). Its largest error then at least 3 × this.
pub const ESTIMATE_FLOOR_DEG: f64 = 1e-3;
/// The order the next step of a tolerance assumes for an extrapolated run (its error fell
/// 2 … 6 × from 1 ms to 0.5 ms over those mechanisms).
pub const EXTRAPOLATED_ORDER: f64 = 2.0;
/// Largest step h a condensed run is extrapolated at, s (its third run then steps 4·h = 4 ms).
pub const LARGEST_STEP_S: f64 = 1e-3;
/// Least steps per period of the excitation's highest frequency the third run of a condensed
/// extrapolation (at 4·h) takes. At 10 Hz and 5 Hz a 4-ms third run (25 and 50 steps a period)
/// lay outside the asymptotic range (at 10 Hz its plain error no larger than the 2-ms run's),
/// R(2h, 4h) changed 2.6 and 1.6 × as much as the correction and the estimate came out 2.4
/// and 2.0 × the error of R(1 ms, 2 ms); at 0.5 ms (100 and 200 steps) both were honest, and so
/// were the members at 1.65 … 3.06 Hz at 1 ms (82 … 150 steps).
pub const THIRD_RUN_STEPS_PER_PERIOD: f64 = 75.0;
/// Largest step h a full-cell run is extrapolated at, s (its third run then steps 8 ms): its
/// error is first order up to 8 ms (0.0258°, 0.0128°, 0.0063° at 4, 2, 1 ms on the default
/// 2-Hz run against 1/16 ms) and R(2 ms, 4 ms) lies 0.0002° from that run.
pub const LARGEST_FULL_STEP_S: f64 = 2e-3;

/// Largest step h a run of `preset` with cells of `fidelity` is extrapolated at, s: condensed
/// [`LARGEST_STEP_S`], or less where its third run would step the excitation's highest
/// frequency fewer than [`THIRD_RUN_STEPS_PER_PERIOD`] times a period; full cells
/// [`LARGEST_FULL_STEP_S`].
pub fn largest_step_s(preset: &Preset, fidelity: CellFidelity) -> f64 {
    match fidelity {
        CellFidelity::Condensed => {
            let f = Excitation::from_params(&preset.excitation).highest_frequency_hz();
            if f > 0.0 {
                LARGEST_STEP_S.min(1.0 / (4.0 * THIRD_RUN_STEPS_PER_PERIOD * f))
            } else {
                LARGEST_STEP_S
            }
        }
        CellFidelity::Full => LARGEST_FULL_STEP_S,
    }
}

/// Whether a run of `preset` at `options` is extrapolated when its error is estimated: without
/// the MFC's hysteresis (whose play operators put kinks into the stroke that no power series
/// in h describes), at a step no coarser than [`largest_step_s`] whose companion at 2·h records
/// on the run's output grid (every row, or every other one: `shares_rows`). Condensed and
/// full cells alike: the full cell is first order since its dampers are not centred
/// (`SpringDof::centred`) and its Coriolis forces explicit (`src/sim/build.rs`).
pub fn applies(preset: &Preset, options: &SimOptions) -> bool {
    let h = options.time_step_s;
    !preset.hysteresis.is_active()
        && h <= largest_step_s(preset, options.fidelity) * (1.0 + 1e-9)
        && shares_rows(h, preset.simulation.output_interval_s)
}

/// Whether a run at `step_s` and one at twice the step record on the same grid for an output
/// interval `interval_s`: the interval a whole multiple of 2·`step_s` (they share every row),
/// or equal to `step_s` (the companion has every other row; [`extrapolate_table`]
/// interpolates its correction between them).
fn shares_rows(step_s: f64, interval_s: f64) -> bool {
    let n = interval_s / (2.0 * step_s);
    (n >= 1.0 - 1e-9 && (n - n.round()).abs() < 1e-6)
        || (step_s - interval_s).abs() < 1e-9 * interval_s
}

/// The largest step not above `step_s` nor `largest_s` that [`applies`] may extrapolate at for
/// an output interval `interval_s`: the interval itself, or interval / (2·m).
pub fn extrapolation_step(step_s: f64, interval_s: f64, largest_s: f64) -> f64 {
    let step = step_s.min(largest_s);
    if !(interval_s.is_finite() && interval_s > 0.0) {
        return step;
    }
    if step >= interval_s * (1.0 - 1e-9) {
        return interval_s;
    }
    interval_s / (2.0 * (interval_s / (2.0 * step) - 1e-9).ceil().max(1.0))
}

/// The table 2·`fine` − `coarse`, row by row, for every column but the time (`t_s`): on the
/// rows the two share; on a row of `fine` between two shared ones, `fine` plus the correction
/// fine − coarse interpolated linearly in time between them (held after the last). None if the
/// two do not share their columns, or a row of `coarse` is not one of `fine`'s.
pub fn extrapolate_table(fine: &Table, coarse: &Table) -> Option<Table> {
    if fine.columns != coarse.columns {
        return None;
    }
    let t = fine.column_index("t_s")?;
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(1.0);
    let mut out = Table::new(fine.columns.clone());
    out.rows.reserve(fine.rows.len());
    // The last shared row's time and correction, and the fine rows since it.
    let mut last: Option<(f64, Vec<f64>)> = None;
    let mut pending: Vec<&Vec<f64>> = Vec::new();
    let mut next_coarse = coarse.rows.iter().peekable();
    for a in &fine.rows {
        let Some(b) = next_coarse.peek() else {
            // After the companion's last row: the last correction held.
            let (_, c) = last.as_ref()?;
            out.rows.push(corrected(a, c, t));
            continue;
        };
        if b[t] < a[t] && !same(a[t], b[t]) {
            return None; // a companion row between two of the run's
        }
        if !same(a[t], b[t]) {
            pending.push(a);
            continue;
        }
        let correction: Vec<f64> = a.iter().zip(b.iter()).map(|(&x, &y)| x - y).collect();
        if !pending.is_empty() {
            let (t0, c0) = last.as_ref()?;
            for p in pending.drain(..) {
                let w = (p[t] - t0) / (a[t] - t0);
                let c: Vec<f64> = c0
                    .iter()
                    .zip(&correction)
                    .map(|(u, v)| u + w * (v - u))
                    .collect();
                out.rows.push(corrected(p, &c, t));
            }
        }
        // 2·x − y, not x + (x − y): the same bits as before the odd rows were interpolated.
        out.rows.push(
            a.iter()
                .zip(b.iter())
                .enumerate()
                .map(|(k, (&x, &y))| if k == t { x } else { 2.0 * x - y })
                .collect(),
        );
        last = Some((a[t], correction));
        next_coarse.next();
    }
    // The run's last rows before a companion row beyond its end: the last correction held.
    if !pending.is_empty() {
        let (_, c) = last.as_ref()?;
        for p in pending {
            out.rows.push(corrected(p, c, t));
        }
    }
    Some(out)
}

/// `row` plus `correction`, column by column, its time (column `t`) kept.
fn corrected(row: &[f64], correction: &[f64], t: usize) -> Vec<f64> {
    row.iter()
        .zip(correction)
        .enumerate()
        .map(|(k, (&x, &c))| if k == t { x } else { x + c })
        .collect()
}

/// The extrapolated result's error estimate from the flap angle at every step of the run at h
/// (`run_deg`), of its companion at 2·h, of the third run at 4·h and of the fourth at h/2
/// (`half_deg`, over the run's first [`super::halving_rate::ORDER_WINDOW_SHARE`]), °, RMS and max
/// each: the change |R(h, 2h) − R(2h, 4h)| divided by s − 1, where s = |R(h, 2h) − R(2h, 4h)| /
/// |R(h/2, h) − R(h, 2h)| (RMS over the fourth run's span) is the rate R's error falls at per
/// halving of the step ([`LEAST_RATE`] … [`FASTEST_RATE`]); never more than the extrapolation's own
/// correction |y(h) − y(2h)| (R is no worse than the plain run) nor less than
/// [`ESTIMATE_FLOOR_DEG`]. None if the three whole runs share fewer than two instants.
///
/// Why the measured rate: with two bounds of fixed divisors (the correction / 1.8, the change /
/// 2.4, calibrated on seed 1) the family's unseen seeds 2 and 3 had 7 of 70 estimates off by
/// more than × 2 — members whose plain error fell 1.6 … 1.8 × per halving down to 1/64 ms, or
/// that were still pre-asymptotic at 1 … 2 ms, share the bounds' values with members that
/// converge cleanly; only a finer run tells them apart.
pub fn estimate(
    run_deg: &[f64],
    companion_deg: &[f64],
    third_deg: &[f64],
    half_deg: &[f64],
    step_s: f64,
) -> Option<ErrorEstimate> {
    // At the instants of the third run (every 4th step of the run): the correction
    // y(h) − y(2h), the change R(h, 2h) − R(2h, 4h) and, where the fourth run reaches, the
    // finer change R(h/2, h) − R(h, 2h).
    let mut corrections = Vec::with_capacity(third_deg.len());
    let mut changes = Vec::with_capacity(third_deg.len());
    let (mut window_sq, mut finer_sq) = (0.0, 0.0);
    for (k, &c) in third_deg.iter().enumerate() {
        let (Some(&a), Some(&b)) = (run_deg.get(4 * k), companion_deg.get(2 * k)) else {
            break;
        };
        let change = (2.0 * a - b) - (2.0 * b - c);
        if let Some(&d) = half_deg.get(8 * k) {
            window_sq += change * change;
            finer_sq += ((2.0 * d - a) - (2.0 * a - b)).powi(2);
        }
        corrections.push(a - b);
        changes.push(change);
    }
    if changes.len() < 2 {
        return None;
    }
    // 0/0 (no finer run, or a window without any change) leaves the rate unmeasured, taken
    // for the least.
    let measured = (window_sq / finer_sq).sqrt();
    let rate = (!measured.is_nan()).then(|| measured.clamp(LEAST_RATE, FASTEST_RATE));
    let divisor = rate.unwrap_or(LEAST_RATE) - 1.0;
    let rms = |v: &[f64]| (v.iter().map(|d| d * d).sum::<f64>() / v.len() as f64).sqrt();
    let max = |v: &[f64]| v.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    Some(ErrorEstimate {
        rms_deg: (rms(&changes) / divisor)
            .min(rms(&corrections))
            .max(ESTIMATE_FLOOR_DEG),
        max_deg: (max(&changes) / divisor)
            .min(max(&corrections))
            .max(3.0 * ESTIMATE_FLOOR_DEG),
        companion_step_s: 2.0 * step_s,
        extrapolated: true,
        rate_per_halving: rate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::halving_rate::ORDER_WINDOW_SHARE;

    /// A decaying oscillation (amplitude 100°) computed with an error c1·h + c2·h^p: 10 % and
    /// 0.1 % of it at h = 1 ms.
    fn curve(h: f64, p: f64, n: usize) -> Vec<f64> {
        let at_ms = h / 1e-3;
        (0..n)
            .map(|k| {
                let t = k as f64 * h;
                100.0
                    * (-0.3 * t).exp()
                    * (5.0 * t).sin()
                    * (1.0 + 0.1 * at_ms + 1e-3 * at_ms.powf(p))
            })
            .collect()
    }

    #[test]
    fn the_extrapolated_estimate_is_within_a_factor_two_for_remainders_of_order_one_and_a_tenth_to_two_and_a_half()
     {
        let h = 0.001;
        for p in [1.1, 1.5, 2.0, 2.5] {
            let n = 8000;
            let window = (ORDER_WINDOW_SHARE * 2.0 * n as f64) as usize;
            let (run, companion, third, half) = (
                curve(h, p, n),
                curve(2.0 * h, p, n / 2),
                curve(4.0 * h, p, n / 4),
                curve(0.5 * h, p, window),
            );
            let e = estimate(&run, &companion, &third, &half, h).expect("estimate");
            // The truth at the instants the estimate sees: R(h, 2h) against the exact curve.
            let exact = |k: usize| {
                let t = k as f64 * h;
                100.0 * (-0.3 * t).exp() * (5.0 * t).sin()
            };
            let errors: Vec<f64> = (0..n / 4)
                .map(|k| 2.0 * run[4 * k] - companion[2 * k] - exact(4 * k))
                .collect();
            let truth = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
            let ratio = e.rms_deg / truth;
            assert!(
                (0.5..=2.0).contains(&ratio),
                "p = {p}: estimate {} against {truth}",
                e.rms_deg
            );
        }
    }

    #[test]
    fn the_measured_rate_is_taken_within_first_and_second_orders() {
        let h = 0.001;
        let n = 4000;
        let (run, companion, third) = (
            curve(h, 3.0, n),
            curve(2.0 * h, 3.0, n / 2),
            curve(4.0 * h, 3.0, n / 4),
        );
        let without = estimate(&run, &companion, &third, &[], h).expect("estimate");
        let with =
            estimate(&run, &companion, &third, &curve(0.5 * h, 3.0, n), h).expect("estimate");
        // A remainder of order 3 falls 8 × per halving, taken for the fastest rate 4 (divided by
        // 3); without the finer run for the least rate 2 (divided by 1).
        assert!(
            (without.rms_deg / with.rms_deg - 3.0).abs() < 1e-9,
            "{without:?} {with:?}"
        );
        assert_eq!(with.rate_per_halving, Some(FASTEST_RATE));
        assert_eq!(without.rate_per_halving, None, "not measured");
    }

    #[test]
    fn the_estimate_never_claims_less_than_the_extrapolations_floor() {
        let exact: Vec<f64> = (0..800).map(|k| (k as f64 * 0.005).sin()).collect();
        let every = |n: usize| exact.iter().step_by(n).copied().collect::<Vec<_>>();
        let e = estimate(&every(2), &every(4), &every(8), &exact[..100], 1e-3).expect("estimate");
        assert_eq!(e.rms_deg, ESTIMATE_FLOOR_DEG);
        assert_eq!(e.max_deg, 3.0 * ESTIMATE_FLOOR_DEG);
        assert!(e.extrapolated && e.companion_step_s == 2e-3);
    }

    #[test]
    fn a_table_is_extrapolated_column_by_column_but_its_time() {
        let mut fine = Table::new(["t_s", "flap_deg", "voltage_v"]);
        fine.rows = vec![vec![0.0, 1.0, 5.0], vec![0.002, 2.0, 6.0]];
        let mut coarse = fine.clone();
        coarse.rows[1][1] = 2.5;
        let r = extrapolate_table(&fine, &coarse).expect("same instants");
        assert_eq!(r.rows[1], vec![0.002, 1.5, 6.0]);
        coarse.rows[1][0] = 0.001;
        assert!(
            extrapolate_table(&fine, &coarse).is_none(),
            "a companion row between two of the run's"
        );
    }

    #[test]
    fn a_companion_on_every_other_row_has_its_correction_interpolated_between_them() {
        let mut fine = Table::new(["t_s", "flap_deg"]);
        fine.rows = (0..6).map(|k| vec![0.002 * k as f64, k as f64]).collect();
        let mut coarse = Table::new(["t_s", "flap_deg"]);
        // At 0, 4, 8 ms, corrections fine − coarse of 0, 0.2, 0.6.
        coarse.rows = vec![vec![0.0, 0.0], vec![0.004, 1.8], vec![0.008, 3.4]];
        let r = extrapolate_table(&fine, &coarse).expect("every other row shared");
        let flap: Vec<f64> = r.rows.iter().map(|row| row[1]).collect();
        let expected = [0.0, 1.1, 2.2, 3.4, 4.6, 5.6];
        for (got, want) in flap.iter().zip(expected) {
            assert!((got - want).abs() < 1e-12, "{flap:?}");
        }
        assert_eq!(
            r.rows.len(),
            6,
            "the last row with the last correction held"
        );
        assert_eq!(r.rows[5][0], 0.010, "times kept");
    }

    #[test]
    fn a_fast_excitation_lowers_the_condensed_cells_largest_step() {
        let mut p = Preset::demonstrator();
        let at = |p: &Preset, f: f64, waveform| {
            let mut p = p.clone();
            p.excitation.frequency_hz = f;
            p.excitation.waveform = waveform;
            largest_step_s(&p, CellFidelity::Condensed)
        };
        use crate::model::Waveform;
        assert_eq!(at(&p, 2.0, Waveform::Pulsating), LARGEST_STEP_S);
        assert_eq!(
            at(&p, 10.0, Waveform::Step),
            LARGEST_STEP_S,
            "a step has no period"
        );
        let f = 10.0;
        let h = at(&p, f, Waveform::Sine);
        assert!(
            (4.0 * h * THIRD_RUN_STEPS_PER_PERIOD * f - 1.0).abs() < 1e-12,
            "{h}"
        );
        p.excitation.chirp_end_frequency_hz = Some(10.0);
        assert_eq!(at(&p, 1.0, Waveform::Chirp), h, "a chirp's upper end");
        p.excitation.frequency_hz = 10.0;
        assert_eq!(largest_step_s(&p, CellFidelity::Full), LARGEST_FULL_STEP_S);
    }

    #[test]
    fn the_step_keeps_both_tables_on_the_output_grid() {
        assert_eq!(extrapolation_step(7e-3, 2e-3, LARGEST_STEP_S), 1e-3);
        assert_eq!(extrapolation_step(4e-3, 2e-3, LARGEST_FULL_STEP_S), 2e-3);
        assert_eq!(extrapolation_step(1.5e-3, 2e-3, LARGEST_FULL_STEP_S), 1e-3);
        assert!((extrapolation_step(0.9e-3, 2e-3, LARGEST_STEP_S) - 0.5e-3).abs() < 1e-15);
        assert!((extrapolation_step(0.4e-3, 2e-3, LARGEST_STEP_S) - 2e-3 / 6.0).abs() < 1e-15);
        assert_eq!(extrapolation_step(4e-3, 5e-3, LARGEST_FULL_STEP_S), 1.25e-3);
        assert!(shares_rows(1e-3, 2e-3) && shares_rows(2e-3, 2e-3) && !shares_rows(1.5e-3, 2e-3));
        assert!(shares_rows(2e-3 / 6.0, 2e-3) && !shares_rows(2e-3 / 5.0, 2e-3));
    }
}
