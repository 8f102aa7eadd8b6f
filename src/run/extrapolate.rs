//! Richardson extrapolation of a run with its companions: the result 2·y(h) − y(2h) and the
//! estimate of its own error from a third run at 4·h.
//!
//! The shipped scheme is first order at the steps a tolerance chooses (its error halves with
//! the step: 0.00049°, 0.00098°, 0.00203° at 1/16, 1/8, 1/4 ms on the default experiment, against
//! the extrapolated 1/16-ms run), so 2·y(h) − y(2h) cancels the leading term: on the default
//! experiment at 1 ms 0.0022° instead of 0.0077°, at the cost of the companion the plain run's
//! estimate already needed. Its own error is estimated from the next pair, R(2h, 4h): with a
//! remainder of order p, |R(h, 2h) − R(2h, 4h)| / (2^p − 1) ([`Divisors`]). Above
//! [`LARGEST_STEP_S`] a condensed pair is out of its asymptotic range (the 80–97 Hz internal
//! modes of the cell chain are not resolved at 4 ms and the γ each joint may take shrinks), and
//! so is it where its third run steps the excitation's period fewer than
//! [`THIRD_RUN_STEPS_PER_PERIOD`] times: the extrapolation is then used at a smaller step. The
//! full cell, whose dampers are not centred, is extrapolated up to [`LARGEST_FULL_STEP_S`],
//! where the step is the 2-ms output interval itself and the companion's correction is
//! interpolated on the rows it does not have.

use super::error_estimate::ErrorEstimate;
use crate::excitation::Excitation;
use crate::io::Table;
use crate::model::{CellFidelity, Preset};
use crate::sim::SimOptions;

/// What the two bounds of an extrapolated result's error are divided by. Each bounds that
/// error from above: the extrapolation's own correction |y(h) − y(2h)| (the plain run's
/// error: R is no worse than y(h)) and the change of R from the next pair,
/// |R(h, 2h) − R(2h, 4h)| (= (2^p − 1) × R's error for a remainder of order p). The estimate
/// is the smaller of the two, each divided by its own divisor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Divisors {
    /// What the correction |y(h) − y(2h)| is divided by.
    pub correction: f64,
    /// What the change |R(h, 2h) − R(2h, 4h)| is divided by.
    pub change: f64,
}

/// The condensed cells' [`Divisors`]. Over the accuracy family's 24 condensed members without
/// hysteresis (seed 1, each against the extrapolated run at h/16, at 1 ms or the step
/// [`largest_step_s`] gives): where the change was the smaller bound, R's error was 0.26 …
/// 0.76 × it (2.4: a remainder of order 1.8, within 0.55 … 1.6 ×); where the correction was
/// the smaller (the change 1.0 … 1.3 × it: R converged slowly from 2·h to h), R's error was
/// 0.35 … 0.89 × the correction (1.8: within 0.62 … 1.6 ×). One divisor of 2.6 for both, as
/// calibrated on seven mechanisms before, put an 885-V, 1.08-Hz member at 0.43 ×: its plain
/// error fell only 1.5 × from 2 ms to 1 ms, so R(1 ms, 2 ms) cancelled half of it.
pub const CONDENSED_DIVISORS: Divisors = Divisors {
    correction: 1.8,
    change: 2.4,
};
/// The full cell's [`Divisors`], whose remainder falls more slowly with the step: on the
/// family's one full-cell member whose extrapolated error lies above the estimate's floor
/// (77 GPa, grade 12 652, 993 V at 3 Hz) R fell 2.8 × from 2 ms to 1 ms and 1.3 × from 1 ms
/// to 1/2 ms, and at 2 ms the smaller bound was 1.0 × its error (0.0036°); divided by 1.5 it
/// is 0.67 × that. The other three lie at the floor either way.
pub const FULL_DIVISORS: Divisors = Divisors {
    correction: 1.5,
    change: 1.5,
};

/// The divisors of the extrapolated estimate of a run of `fidelity`.
pub fn extrapolated_divisors(fidelity: CellFidelity) -> Divisors {
    match fidelity {
        CellFidelity::Condensed => CONDENSED_DIVISORS,
        CellFidelity::Full => FULL_DIVISORS,
    }
}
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
/// on the run's output grid (every row, or every other one: [`shares_rows`]). Condensed and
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

/// The extrapolated result's error estimate from the flap angle at every step of the run at
/// h (`run_deg`), of its companion at 2·h and of the third run at 4·h, °: the smaller of the
/// two bounds of [`Divisors`], each divided by its own of `divisors` ([`extrapolated_divisors`]),
/// RMS and max each, never under [`ESTIMATE_FLOOR_DEG`] (None if the three share fewer than
/// two instants).
pub fn estimate(
    run_deg: &[f64],
    companion_deg: &[f64],
    third_deg: &[f64],
    step_s: f64,
    divisors: Divisors,
) -> Option<ErrorEstimate> {
    // At the instants of the third run (every 4th step of the run): the correction
    // y(h) − y(2h) and the change R(h, 2h) − R(2h, 4h).
    let (corrections, changes): (Vec<f64>, Vec<f64>) = third_deg
        .iter()
        .enumerate()
        .filter_map(|(k, &c)| {
            let a = *run_deg.get(4 * k)?;
            let b = *companion_deg.get(2 * k)?;
            Some((a - b, (2.0 * a - b) - (2.0 * b - c)))
        })
        .unzip();
    if changes.len() < 2 {
        return None;
    }
    let rms = |v: &[f64]| (v.iter().map(|d| d * d).sum::<f64>() / v.len() as f64).sqrt();
    let max = |v: &[f64]| v.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    Some(ErrorEstimate {
        rms_deg: (rms(&corrections) / divisors.correction)
            .min(rms(&changes) / divisors.change)
            .max(ESTIMATE_FLOOR_DEG),
        max_deg: (max(&corrections) / divisors.correction)
            .min(max(&changes) / divisors.change)
            .max(3.0 * ESTIMATE_FLOOR_DEG),
        companion_step_s: 2.0 * step_s,
        extrapolated: true,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decaying oscillation (amplitude 100°) computed with an error c1·h + c2·h^p, the
    /// first-order term the larger.
    fn curve(h: f64, p: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = k as f64 * h;
                100.0 * (-0.3 * t).exp() * (5.0 * t).sin() * (1.0 + 3e3 * h + 4e4 * h.powf(p))
            })
            .collect()
    }

    #[test]
    fn the_extrapolated_estimate_is_within_a_factor_two_for_remainders_of_order_one_and_a_half_to_two_and_a_half()
     {
        let h = 0.001;
        for p in [1.5, 2.0, 2.5] {
            let n = 8000;
            let (run, companion, third) = (
                curve(h, p, n),
                curve(2.0 * h, p, n / 2),
                curve(4.0 * h, p, n / 4),
            );
            let e = estimate(&run, &companion, &third, h, CONDENSED_DIVISORS).expect("estimate");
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
    fn the_estimate_never_claims_less_than_the_extrapolations_floor() {
        let exact: Vec<f64> = (0..400).map(|k| (k as f64 * 0.01).sin()).collect();
        let every = |n: usize| exact.iter().step_by(n).copied().collect::<Vec<_>>();
        let e = estimate(&exact, &every(2), &every(4), 1e-3, CONDENSED_DIVISORS).expect("estimate");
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
