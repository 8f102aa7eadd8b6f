//! Which step a tolerance tries first and which next: the cheapest run expected to meet it.
//!
//! The first attempt follows a cost model known before the run: a plain condensed run's error
//! grows with f·h (f the excitation's highest frequency, taken for 1 Hz above it: driven over
//! its mode the flap moves no faster) at the measured order [`PRIOR_ORDER`], and at the step of
//! `ACCURATE_STEPS_PER_PERIOD` (`crate::sim::options::accurate_step_s`) it is about
//! [`PRIOR_TOLERANCE_DEG`]; so the step that meets a tolerance τ is that step ×
//! (τ / [`PRIOR_TOLERANCE_DEG`])^(1/[`PRIOR_ORDER`]), put on the output grid, never above the
//! default step, extrapolated where that step is within the extrapolation's range (the same cost
//! as the plain run, its error of second order). A voltage step, which excites the cells'
//! internal modes, is taken to be [`STEP_PRIOR_TOLERANCE_DEG`] off at 4 ms, first order. An attempt whose estimate misses
//! [`ACCEPT_SHARE`] of the tolerance is followed by a finer one, aimed from the estimate with
//! the order the run measured ([`next_step`]): plain, or extrapolated where that is expected to
//! meet the tolerance at less cost ([`next_attempt`]); every attempt's time counts in the run's.

use super::error_estimate::{
    ACCEPT_SHARE, EFFECTIVE_ORDER, ErrorEstimate, MAX_OVER_RMS, MIN_STEP_S, TOLERANCE_MARGIN,
};
use super::extrapolate;
use super::halving_rate::ORDER_WINDOW_SHARE;
use crate::model::{CellFidelity, Preset, Waveform};
use crate::sim::SimOptions;
use crate::sim::options::accurate_step_s;

/// Most runs a tolerance may take (the first at the asked step).
pub const MAX_ATTEMPTS: usize = 4;

/// Where the cost model does not apply (the full cell, the MFC's hysteresis), tolerances from
/// this one up are tried first with a plain run at the default step, °; a tighter one starts
/// where the run is extrapolated (the full cell at 2 ms). Over the accuracy family a plain run
/// at its default step (4–7 ms) was 0.011–0.05° off.
pub const PLAIN_FIRST_FROM_DEG: f64 = 0.03;

/// The RMS error the cost model takes a plain condensed run without hysteresis to have at the
/// step of `ACCURATE_STEPS_PER_PERIOD` (1/(250·f)), °: on the 28-s default experiment (0.5 Hz,
/// 8 ms) the plain run is 0.0133° off at 7 ms and 0.0048° at 4 ms against its 1/16-ms run, 0.017°
/// and 0.029° at 8 ms on the formula (order [`PRIOR_ORDER`]); the shipped 7-ms default was set to
/// stay within 0.03° of a 0.4-ms run. A member whose error is larger pays a second attempt, one
/// whose error is smaller runs finer than it needs: the estimate, not this number, decides what is
/// accepted.
pub const PRIOR_TOLERANCE_DEG: f64 = 0.03;
/// The order the cost model takes a plain run's error to fall with as the step shrinks: on the
/// default experiment the error falls 2.9 × from 4 to 2 ms and 2.8 × from 7 to 4 ms (orders 1.5
/// and 1.8, with the Coriolis forces explicit); the larger one, for the larger steps a tolerance
/// picks from the cost model.
pub const PRIOR_ORDER: f64 = 1.8;
/// The RMS error the cost model takes a plain condensed run under a voltage step to have at 4 ms,
/// °, falling at first order ([`STEP_PRIOR_ORDER`]): a step excites the cells' internal modes
/// (80–97 Hz), which 2–4 ms do not resolve; over the accuracy family at the default steps the step
/// inputs were 0.03–0.05° off at 4 ms, first order, and on all 32 condensed step members of seeds
/// 1–4 (`acmlab bench --accuracy`) a first attempt at 2 ms missed 0.01° and the tolerance went
/// on to 1 ms, extrapolated — where the model now starts them.
pub const STEP_PRIOR_TOLERANCE_DEG: f64 = 0.05;
/// The order of a plain run's error under a voltage step (first: see
/// [`STEP_PRIOR_TOLERANCE_DEG`]).
pub const STEP_PRIOR_ORDER: f64 = 1.0;
/// The step [`STEP_PRIOR_TOLERANCE_DEG`] is measured at, s.
const STEP_PRIOR_STEP_S: f64 = 4e-3;

/// The step of a tolerance's first attempt, s: the cost model's (the module's header) for a
/// condensed run without hysteresis; else the largest extrapolated step for a tolerance under
/// [`PLAIN_FIRST_FROM_DEG`] where extrapolation applies, else the default step.
pub fn first_step(preset: &Preset, options: &SimOptions, tolerance_deg: f64) -> f64 {
    let interval_s = preset.simulation.output_interval_s;
    let largest = extrapolate::largest_step_s(preset, options.fidelity);
    let default_s = options.time_step_s;
    let modelled = options.fidelity == CellFidelity::Condensed && !preset.hysteresis.is_active();
    let Some(accurate_s) = accurate_step_s(preset).filter(|_| modelled) else {
        let extrapolated = SimOptions {
            time_step_s: extrapolate::extrapolation_step(default_s, interval_s, largest),
            ..*options
        };
        return if tolerance_deg < PLAIN_FIRST_FROM_DEG
            && extrapolate::applies(preset, &extrapolated)
        {
            extrapolated.time_step_s
        } else {
            default_s
        };
    };
    let (reference_s, prior_deg, order) = if preset.excitation.waveform == Waveform::Step {
        (
            STEP_PRIOR_STEP_S,
            STEP_PRIOR_TOLERANCE_DEG,
            STEP_PRIOR_ORDER,
        )
    } else {
        (accurate_s, PRIOR_TOLERANCE_DEG, PRIOR_ORDER)
    };
    let aimed = reference_s * (tolerance_deg / prior_deg).powf(1.0 / order);
    if aimed >= default_s {
        return default_s;
    }
    let mut step = nearest_on_output_grid(aimed, interval_s);
    if step > default_s {
        step = on_output_grid(default_s, interval_s);
    }
    let extrapolated = SimOptions {
        time_step_s: nearest_extrapolation_step(aimed, interval_s, largest),
        ..*options
    };
    if step <= largest * (1.0 + 1e-9) && extrapolate::applies(preset, &extrapolated) {
        extrapolated.time_step_s
    } else {
        step
    }
}

/// The step an extrapolation may take ([`extrapolate::extrapolation_step`]'s grid: the output
/// interval divided by an even number) nearest to `step_s` in ratio terms, at most `largest_s`.
fn nearest_extrapolation_step(step_s: f64, interval_s: f64, largest_s: f64) -> f64 {
    if !(interval_s.is_finite() && interval_s > 0.0) || step_s >= interval_s {
        return extrapolate::extrapolation_step(step_s, interval_s, largest_s);
    }
    let nearest = interval_s / (2.0 * (interval_s / (2.0 * step_s)).round().max(1.0));
    if nearest > largest_s * (1.0 + 1e-9) {
        extrapolate::extrapolation_step(largest_s, interval_s, largest_s)
    } else {
        nearest
    }
}

/// One run a tolerance tries: its step, and whether it is extrapolated where that is sound
/// ([`extrapolate::applies`]) or plain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attempt {
    /// The step, s.
    pub step_s: f64,
    /// Extrapolated where [`extrapolate::applies`] (else plain), or plain.
    pub extrapolated: bool,
}

/// What a plain attempt with its estimate costs, in steps of its own run per step of it: the
/// run, its companion at 2·h (½) and the order window at h/2 over
/// [`ORDER_WINDOW_SHARE`] of the run (2 × that share).
pub const PLAIN_ATTEMPT_COST: f64 = 1.0 + 0.5 + 2.0 * ORDER_WINDOW_SHARE;
/// What an extrapolated attempt costs, likewise: a plain attempt's runs and the third run at
/// 4·h (¼).
pub const EXTRAPOLATED_ATTEMPT_COST: f64 = PLAIN_ATTEMPT_COST + 0.25;
/// The least share of a plain run's error its extrapolation is taken to keep
/// ([`extrapolation_gain`]): where the plain run's error falls at first order the extrapolation
/// cancels it up to the higher-order terms, which this stands for — on the loss factor's Prony
/// series (`bench --accuracy`'s outlook member, 0.5 Hz) the plain run falls at first order's 2
/// (0.80° at 4 ms, 0.25° at 1 ms), and R(0.5 ms) is 0.0040° off where the plain run at 0.5 ms
/// is about 0.12°: 0.033. (Taken for 0.1 that member went 4 ms → 0.25 ms plain → 1/6 ms
/// extrapolated, 4.9 s, instead of 4 → 1 → 0.5 ms extrapolated, 1.5 s.)
pub const LEAST_EXTRAPOLATION_GAIN: f64 = 0.03;

/// The extrapolation's error as a share of the plain run's at the same step, from the rate `s`
/// per halving the plain run's error falls at: with e(h) = a·h + b·h², s = 2 + 2q where q is the
/// second-order share of e, and 2·y(h) − y(2h) keeps −2·b·h², that is (s − 2) × e — 0 for a
/// first-order error, twice it for a second-order one. Measured (estimates at the same step):
/// 0.69 and 0.54 at 1 and 0.5 ms on the sweep's near-resonance burst (rates 2.78 and 2.60), 0.34
/// at 1.15 Hz and 1 ms (2.26); 0.77 against the converged run on the default experiment at 1 ms
/// (2.6). At least [`LEAST_EXTRAPOLATION_GAIN`]; an unmeasured rate is taken for first order's.
pub fn extrapolation_gain(rate_per_halving: Option<f64>) -> f64 {
    (rate_per_halving.unwrap_or(2.0) - 2.0).max(LEAST_EXTRAPOLATION_GAIN)
}

/// The attempt after one at `step_s` with the estimate `e`, or None if `e` is accepted (or the
/// step at its floor): [`next_step`]'s plain step, or — after an extrapolated attempt, or where
/// an extrapolation is expected to meet the tolerance at less cost (`cheaper_extrapolation`)
/// — the extrapolated run at the step within the extrapolation's range.
pub fn next_attempt(
    preset: &Preset,
    options: &SimOptions,
    step_s: f64,
    e: &ErrorEstimate,
    tolerance_deg: f64,
) -> Option<Attempt> {
    let interval_s = preset.simulation.output_interval_s;
    let next = next_step(step_s, e, tolerance_deg, interval_s)?;
    let plain = Attempt {
        step_s: next,
        extrapolated: false,
    };
    let largest = extrapolate::largest_step_s(preset, options.fidelity);
    if next > largest * (1.0 + 1e-9) && e.extrapolated {
        return Some(plain);
    }
    let extrapolated_at = |h: f64| {
        let finer = SimOptions {
            time_step_s: extrapolate::extrapolation_step(h, interval_s, largest),
            ..*options
        };
        extrapolate::applies(preset, &finer).then_some(Attempt {
            step_s: finer.time_step_s,
            extrapolated: true,
        })
    };
    if e.extrapolated {
        return Some(extrapolated_at(next).unwrap_or(plain));
    }
    if options.fidelity == CellFidelity::Full {
        // First order: the extrapolation cancels most of its error (R(2 ms, 4 ms) 0.0002° from
        // the converged run where the plain 2-ms run is 0.0128° off).
        if next > largest * (1.0 + 1e-9) {
            return Some(plain);
        }
        return Some(extrapolated_at(largest).unwrap_or(plain));
    }
    Some(cheaper_extrapolation(step_s, e, tolerance_deg, next, extrapolated_at).unwrap_or(plain))
}

/// After a plain condensed attempt at `step_s` whose estimate `e` missed, the extrapolated
/// attempt expected to meet the tolerance if it costs less than the plain one at `plain_s`:
/// its estimate taken for [`extrapolation_gain`] × the plain run's at its step (from `e` at the
/// order the run measured), never under the extrapolation's floor, aimed like the plain step at
/// [`TOLERANCE_MARGIN`] of the tolerance; the costs [`PLAIN_ATTEMPT_COST`] and
/// [`EXTRAPOLATED_ATTEMPT_COST`] per step.
fn cheaper_extrapolation(
    step_s: f64,
    e: &ErrorEstimate,
    tolerance_deg: f64,
    plain_s: f64,
    extrapolated_at: impl Fn(f64) -> Option<Attempt>,
) -> Option<Attempt> {
    let aim_deg = TOLERANCE_MARGIN * tolerance_deg;
    if extrapolate::ESTIMATE_FLOOR_DEG > aim_deg {
        return None;
    }
    let aimed_s = step_s
        * aimed_factor(
            e,
            TOLERANCE_MARGIN * shortfall(e, tolerance_deg) / extrapolation_gain(e.rate_per_halving),
        );
    let attempt = extrapolated_at(aimed_s.min(step_s))?;
    (EXTRAPOLATED_ATTEMPT_COST / attempt.step_s < PLAIN_ATTEMPT_COST / plain_s).then_some(attempt)
}

/// Whether an estimate is accepted for a tolerance (with the estimate's spread as margin).
pub fn accepted(e: &ErrorEstimate, tolerance_deg: f64) -> bool {
    meets(e, ACCEPT_SHARE * tolerance_deg)
}

/// Whether an estimate meets a tolerance: RMS within it, the largest error within
/// [`MAX_OVER_RMS`] × it.
pub fn meets(e: &ErrorEstimate, tolerance_deg: f64) -> bool {
    e.rms_deg <= tolerance_deg && e.max_deg <= MAX_OVER_RMS * tolerance_deg
}

/// The step of the next attempt, or None if `estimate` meets the tolerance (or the step is
/// at its floor): the error scales with dt^p (p from a plain run's measured rate, else
/// [`EFFECTIVE_ORDER`]; 2 when extrapolated), aimed at [`TOLERANCE_MARGIN`]
/// of the tolerance, never less than a sixteenth of the step, put on the output grid.
pub fn next_step(
    step_s: f64,
    e: &ErrorEstimate,
    tolerance_deg: f64,
    interval_s: f64,
) -> Option<f64> {
    if accepted(e, tolerance_deg) || step_s <= MIN_STEP_S || at_floor_within(e, tolerance_deg) {
        return None;
    }
    let factor =
        aimed_factor(e, TOLERANCE_MARGIN * shortfall(e, tolerance_deg)).clamp(1.0 / 16.0, 0.9);
    Some(on_output_grid(step_s * factor, interval_s).max(MIN_STEP_S))
}

/// How many times the tolerance the estimate `e` is off at most: the lesser of tolerance / RMS
/// and [`MAX_OVER_RMS`] × tolerance / max.
fn shortfall(e: &ErrorEstimate, tolerance_deg: f64) -> f64 {
    (tolerance_deg / e.rms_deg.max(1e-300))
        .min(MAX_OVER_RMS * tolerance_deg / e.max_deg.max(1e-300))
}

/// The least rate per halving a plain condensed run's error fell at from 1 to 0.5 ms and from 2
/// to 1 ms over eight members of the sweep's range (0.3 … 5 Hz, 400 … 1200 V: 2.26 … 2.78, the
/// least at 1.15 Hz): the rate falls as the step shrinks (on the default experiment 3.8, 3.2,
/// 2.6 at 4, 2, 1 ms; on the near-resonance burst at 0.67 Hz 2.9, 2.5, 2.6 from 4 to 0.5 ms),
/// so the rate a run measured at its step holds for one halving below it and this one beyond.
pub const FINE_RATE: f64 = 2.26;

/// The factor on the step that takes the estimate `e` down by `reduction` (< 1): a plain run's
/// error falls at the rate it measured for the first halving and at no more than [`FINE_RATE`]
/// beyond (at [`EFFECTIVE_ORDER`] where it measured none); an extrapolated run's remainder at
/// second order (its measured rate is the estimate's, often capped at 4).
fn aimed_factor(e: &ErrorEstimate, reduction: f64) -> f64 {
    if e.extrapolated {
        return reduction.powf(1.0 / extrapolate::EXTRAPOLATED_ORDER);
    }
    let first = e.rate_per_halving.map_or(EFFECTIVE_ORDER, f64::log2);
    let fine = first.min(FINE_RATE.log2());
    let one_halving = 0.5f64.powf(first);
    if reduction >= one_halving {
        reduction.powf(1.0 / first)
    } else {
        0.5 * (reduction / one_halving).powf(1.0 / fine)
    }
}

/// Whether an extrapolated estimate stands at its floor
/// ([`extrapolate::ESTIMATE_FLOOR_DEG`]) and meets the tolerance itself: a finer run would
/// state the same floor (the extrapolation converges to about it and no further), so refining
/// would only cost — a tolerance of 0.001° once took four runs down to 0.2 ms for it.
fn at_floor_within(e: &ErrorEstimate, tolerance_deg: f64) -> bool {
    e.extrapolated
        && e.rms_deg <= extrapolate::ESTIMATE_FLOOR_DEG * (1.0 + 1e-9)
        && meets(e, tolerance_deg)
}

/// The largest step not above `step_s` that keeps the output grid: a whole fraction of the
/// output interval, or a whole multiple of it.
pub fn on_output_grid(step_s: f64, interval_s: f64) -> f64 {
    if interval_s.is_nan() || interval_s <= 0.0 {
        return step_s;
    }
    if step_s < interval_s {
        interval_s / (interval_s / step_s).ceil()
    } else {
        interval_s * (step_s / interval_s).floor()
    }
}

/// The step on the output grid (a whole fraction or multiple of the interval) nearest to
/// `step_s` in ratio terms of the interval: the cost model's aim is no sharper than that.
pub fn nearest_on_output_grid(step_s: f64, interval_s: f64) -> f64 {
    if interval_s.is_nan() || interval_s <= 0.0 {
        return step_s;
    }
    if step_s < interval_s {
        interval_s / (interval_s / step_s).round().max(1.0)
    } else {
        interval_s * (step_s / interval_s).round().max(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn estimate(rms_deg: f64, rate: Option<f64>) -> ErrorEstimate {
        ErrorEstimate {
            rms_deg,
            max_deg: 2.0 * rms_deg,
            companion_step_s: 0.008,
            extrapolated: false,
            rate_per_halving: rate,
        }
    }

    fn default_experiment() -> (Preset, SimOptions) {
        let mut p = Preset::demonstrator();
        p.excitation.frequency_hz = 0.5;
        p.excitation.cycles = 10;
        p.excitation.voltage_amplitude_v = 750.0;
        let o = SimOptions::from_preset(&p);
        (p, o)
    }

    #[test]
    fn the_cost_model_picks_seven_four_and_two_ms_and_the_extrapolation_below() {
        let (p, o) = default_experiment();
        assert_eq!(o.time_step_s, 7e-3);
        let first = |tol| first_step(&p, &o, tol);
        assert_eq!(first(0.1), 7e-3);
        assert_eq!(first(0.03), 7e-3);
        assert!((first(0.01) - 4e-3).abs() < 1e-12, "{}", first(0.01));
        assert!((first(0.003) - 2e-3).abs() < 1e-12, "{}", first(0.003));
        let tight = SimOptions {
            time_step_s: first(0.001),
            ..o
        };
        assert!((tight.time_step_s - 1e-3).abs() < 1e-12);
        assert!(extrapolate::applies(&p, &tight), "extrapolated at 1 ms");
    }

    #[test]
    fn a_voltage_step_starts_where_its_first_order_error_meets_the_tolerance() {
        let (mut p, _) = default_experiment();
        p.excitation.waveform = Waveform::Step;
        let o = SimOptions::from_preset(&p);
        let first = |tol| SimOptions {
            time_step_s: first_step(&p, &o, tol),
            ..o
        };
        // 0.01°: 4 ms × 0.2 = 0.8 ms, on the grid 1 ms, extrapolated.
        assert!((first(0.01).time_step_s - 1e-3).abs() < 1e-12);
        assert!(extrapolate::applies(&p, &first(0.01)));
        // 0.03°: 2.4 ms → 2 ms, plain.
        assert!((first(0.03).time_step_s - 2e-3).abs() < 1e-12);
        assert!(!extrapolate::applies(&p, &first(0.03)));
    }

    #[test]
    fn without_the_cost_model_a_tight_tolerance_starts_extrapolated() {
        let (mut p, _) = default_experiment();
        p.simulation.cells = CellFidelity::Full;
        let o = SimOptions::from_preset(&p);
        assert_eq!(first_step(&p, &o, 0.03), o.time_step_s);
        assert!((first_step(&p, &o, 0.01) - 2e-3).abs() < 1e-12);
    }

    #[test]
    fn a_missed_plain_attempt_refines_with_its_measured_order() {
        let (p, o) = default_experiment();
        // 0.008° at 4 ms falling 3.5 × per halving: 2 ms plain, not the 1-ms extrapolation.
        let plain = |step_s| Attempt {
            step_s,
            extrapolated: false,
        };
        let next = next_attempt(&p, &o, 4e-3, &estimate(0.008, Some(3.5)), 0.01);
        assert_eq!(next, Some(plain(2e-3)));
        // Just off at 2 ms, as the sweep's 1.15-Hz burst: plain at 1 ms (1.75 per step of it)
        // is cheaper than the 1-ms extrapolation (2.0).
        let next = next_attempt(&p, &o, 2e-3, &estimate(0.012, Some(3.0)), 0.01);
        assert_eq!(next, Some(plain(1e-3)), "{next:?}");
        // Far off at 4 ms: the rate measured there for one halving, FINE_RATE beyond. Falling
        // 3.5 × per halving the error is mostly of second order, which the extrapolation does
        // not cancel: plain at 0.4 ms. Falling 2.9 ×, as the sweep's near-resonance burst, the
        // extrapolation at 0.5 ms (4.0 per ms of it) is expected to meet the tolerance where a
        // plain run would need 0.4 ms (4.4). At first order (a loss factor's Prony series) the
        // extrapolation cancels most of it: the largest extrapolated step, 1 ms.
        let extrapolated = |step_s| Attempt {
            step_s,
            extrapolated: true,
        };
        for (rms, rate, next) in [
            (0.1, 3.5, plain(0.4e-3)),
            (0.0816, 2.9, extrapolated(0.5e-3)),
            (0.05, 2.0, extrapolated(1e-3)),
        ] {
            let got = next_attempt(&p, &o, 4e-3, &estimate(rms, Some(rate)), 0.01);
            assert_eq!(got, Some(next), "{rms} at {rate}");
        }
        assert!((extrapolation_gain(Some(2.6)) - 0.6).abs() < 1e-12);
        assert_eq!(extrapolation_gain(None), LEAST_EXTRAPOLATION_GAIN);
        // Under twice the extrapolation's floor it is never expected to meet the aim.
        let next = next_attempt(&p, &o, 4e-3, &estimate(0.02, Some(2.0)), 0.0015);
        assert!(next.is_some_and(|a| !a.extrapolated), "{next:?}");
        assert_eq!(
            next_attempt(&p, &o, 4e-3, &estimate(0.005, None), 0.01),
            None
        );
    }

    #[test]
    fn the_full_cell_goes_on_extrapolated_after_a_plain_miss() {
        let (mut p, _) = default_experiment();
        p.simulation.cells = CellFidelity::Full;
        let o = SimOptions::from_preset(&p);
        let next = next_attempt(&p, &o, 4e-3, &estimate(0.05, Some(2.0)), 0.03);
        assert_eq!(
            next,
            Some(Attempt {
                step_s: 2e-3,
                extrapolated: true
            })
        );
    }

    #[test]
    fn an_attempt_costs_its_runs_steps() {
        // The run, the companion at 2·h, the order window at h/2 over an eighth; + 4·h.
        assert!((PLAIN_ATTEMPT_COST - 1.75).abs() < 1e-12);
        assert!((EXTRAPOLATED_ATTEMPT_COST - 2.0).abs() < 1e-12);
    }

    #[test]
    fn an_extrapolated_estimate_at_its_floor_is_not_refined_for_nothing() {
        let (p, o) = default_experiment();
        let floor = ErrorEstimate {
            rms_deg: extrapolate::ESTIMATE_FLOOR_DEG,
            max_deg: 3.0 * extrapolate::ESTIMATE_FLOOR_DEG,
            extrapolated: true,
            ..estimate(0.001, Some(4.0))
        };
        assert_eq!(next_attempt(&p, &o, 1e-3, &floor, 0.001), None);
        // Above the tolerance it is refined (the floor does not meet 0.0008°).
        assert!(next_attempt(&p, &o, 1e-3, &floor, 0.0008).is_some());
        // A plain estimate of the same size is refined.
        assert!(next_attempt(&p, &o, 4e-3, &estimate(0.001, Some(3.5)), 0.001).is_some());
    }

    #[test]
    fn acceptance_keeps_its_margin() {
        // An estimate at 0.59 × the tolerance passes, at 0.61 × not: a looser ACCEPT_SHARE
        // fails here.
        assert!(accepted(&estimate(0.0059, None), 0.01));
        assert!(!accepted(&estimate(0.0061, None), 0.01));
        let e = ErrorEstimate {
            max_deg: 0.0181,
            ..estimate(0.001, None)
        };
        assert!(
            !accepted(&e, 0.01),
            "the largest error within 3 × the accepted RMS"
        );
    }

    #[test]
    fn steps_stay_on_the_output_grid() {
        assert_eq!(on_output_grid(7e-3, 2e-3), 6e-3);
        assert!((on_output_grid(1.5e-3, 2e-3) - 1e-3).abs() < 1e-15);
        assert_eq!(nearest_on_output_grid(4.35e-3, 2e-3), 4e-3);
        assert_eq!(nearest_on_output_grid(2.23e-3, 2e-3), 2e-3);
        assert!((nearest_on_output_grid(1.2e-3, 2e-3) - 1e-3).abs() < 1e-15);
        assert!((nearest_on_output_grid(0.6e-3, 2e-3) - 2e-3 / 3.0).abs() < 1e-15);
        assert!((nearest_extrapolation_step(0.8e-3, 2e-3, 1e-3) - 1e-3).abs() < 1e-15);
        assert!((nearest_extrapolation_step(0.6e-3, 2e-3, 1e-3) - 0.5e-3).abs() < 1e-15);
        assert!((nearest_extrapolation_step(0.9e-3, 2e-3, 0.5e-3) - 0.5e-3).abs() < 1e-15);
    }
}
