//! How far a run's flap angle is from the converged answer, estimated from a companion run
//! of the same model at another step.
//!
//! With an error e(h) ≈ C·h^p of a scheme of order p, a companion at r·h differs from the run by Δ
//! ≈ C·h^p·(r^p − 1), so e(h) = |Δ| / |r^p − 1|. The shipped scheme is neither first nor second
//! order (γ limited per joint, explicit gravity and Coriolis forces, velocity-level closures): with
//! the companion at 2·h the rate 2^p its error falls at per halving is measured from a run at h/2
//! over the run's start ([`super::halving_rate::plain_rate`]); where it is not (a companion at h/2:
//! hysteresis, or a step over 7 ms) p = 1 ([`EFFECTIVE_ORDER`]) is assumed, the cautious end. Where
//! the step does not resolve the internal modes (80–97 Hz, excited by a step input; ω·dt > 1)
//! neither run is in that asymptotic range: `acmlab bench --accuracy` measures how honest the
//! estimate is there.

use crate::sim::SimOptions;

/// Largest step a companion may take, s.
const MAX_STEP_S: f64 = crate::sim::options::MAX_COMPANION_STEP_S;

/// The order the estimate assumes where it is not measured ([`super::halving_rate::plain_rate`]):
/// while the condensed cells' Coriolis forces were implicit, the estimate over the accuracy family
/// (`acmlab bench --accuracy --tolerance 0.01`) with p = 1.2 came out 0.7 × the measured error
/// (median of 12 members at their chosen steps), with p = 1 0.94 ×; p = 1 is the cautious end (an
/// error falling faster is over-estimated, never hidden).
pub const EFFECTIVE_ORDER: f64 = 1.0;
/// The largest error a tolerance allows, as a multiple of its RMS.
pub const MAX_OVER_RMS: f64 = 3.0;
/// Share of the tolerance an estimate must stay under to be accepted: the estimate spreads
/// by about ×2 around the measured error over the family.
pub const ACCEPT_SHARE: f64 = 0.6;
/// Share of the tolerance a refined step aims at.
pub const TOLERANCE_MARGIN: f64 = 0.5;
/// Finest step a tolerance chooses, s.
pub const MIN_STEP_S: f64 = 5e-5;

/// What a tolerance chose.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ToleranceOutcome {
    /// The asked RMS error of the flap angle, °.
    pub tolerance_deg: f64,
    /// Whether the last run's estimate meets it (RMS ≤ tolerance, max ≤ 3 × tolerance).
    pub met: bool,
    /// The steps run, s, the last the result's.
    pub steps_tried_s: Vec<f64>,
}

/// The error estimate of one run's flap angle, °.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ErrorEstimate {
    /// RMS of the estimated error over the run, °.
    pub rms_deg: f64,
    /// Largest estimated error, °.
    pub max_deg: f64,
    /// The companion run's step, s.
    pub companion_step_s: f64,
    /// Whether the result is the Richardson extrapolation 2·y(h) − y(2h) of the run and its
    /// companion (and the estimate that of the extrapolated result, [`super::extrapolate`]).
    pub extrapolated: bool,
    /// The rate per halving of the step the result's error was taken to fall at (measured at h/2
    /// over the run's start, within first and second order's 2 … 4): of an extrapolated result its
    /// remainder's, of a plain run with a companion at twice its step its own
    /// ([`super::halving_rate::plain_rate`]). None where it was not measured — the run too short
    /// (then taken for 2), or a plain run with a companion at half its step (hysteresis, or a step
    /// over 7 ms).
    pub rate_per_halving: Option<f64>,
}

/// The step ratio r of the companion of a run of `preset` at `options`: twice the step where
/// that is allowed, else half; half with the MFC's hysteresis, whose play operators put kinks
/// into the stroke that a coarser companion meets differently (at twice the step the estimate
/// came out 0.44 × the measured error at 2 ms, `tests/accuracy.rs`).
pub fn companion_ratio(preset: &crate::model::Preset, options: &SimOptions) -> u32 {
    if 2.0 * options.time_step_s <= MAX_STEP_S && !preset.hysteresis.is_active() {
        2
    } else {
        1
    }
}

/// How many times |Δ| a run's error is with a companion at half its step and the MFC's
/// hysteresis: its play operators switch at instants the steps meet at random, so the run at
/// h/2 is not half as far off as the run at h but off by an error of either sign of its own.
/// Over the accuracy family's condensed members with hysteresis at 1, 2 and 4 ms (each against
/// its run at h/16) the error was 0.80 … 2.85 × |Δ| — between the first order's 2 and about 1
/// for two uncorrelated errors; 1.4 puts all of them within ×2 (2 gave 2.5 × on a 380-V sine
/// at 5 Hz whose runs at 2 and 1 ms were equally far off).
pub const HYSTERESIS_HALF_STEP_FACTOR: f64 = 1.4;

/// How many times the difference |Δ| between a run of `preset` and its companion at `ratio`
/// (2: twice the step, 1: half) its error is: 1/|r^p − 1| with p = [`EFFECTIVE_ORDER`], or
/// [`HYSTERESIS_HALF_STEP_FACTOR`] with hysteresis and a finer companion.
pub fn error_factor(preset: &crate::model::Preset, ratio: u32) -> f64 {
    if ratio == 1 && preset.hysteresis.is_active() {
        return HYSTERESIS_HALF_STEP_FACTOR;
    }
    let r: f64 = if ratio == 2 { 2.0 } else { 0.5 };
    1.0 / (r.powf(EFFECTIVE_ORDER) - 1.0).abs()
}

/// How many times |Δ| a plain run's error is with a companion at twice its step whose error
/// falls `rate` × per halving ([`super::halving_rate::plain_rate`]): 1 / (rate − 1).
pub fn factor_at_rate(rate: f64) -> f64 {
    1.0 / (rate - 1.0)
}

/// The companion's options: the run's with the step `ratio`·dt (`ratio` 2) or dt/2 (1).
pub fn companion_options(options: &SimOptions, ratio: u32) -> SimOptions {
    let time_step_s = if ratio == 2 {
        2.0 * options.time_step_s
    } else {
        0.5 * options.time_step_s
    };
    SimOptions {
        time_step_s,
        ..*options
    }
}

/// The estimate from the run's flap angle at every step (`run_deg`, from t = 0) and the
/// companion's (`companion_deg`) at its step r·dt, r = 2 (`ratio` 2) or ½ (1): `factor`
/// ([`error_factor`]) × the difference between the two; None if they share no instant beyond
/// t = 0.
pub fn estimate(
    run_deg: &[f64],
    companion_deg: &[f64],
    ratio: u32,
    companion_step_s: f64,
    factor: f64,
) -> Option<ErrorEstimate> {
    // Pairs at the same instants: every 2nd run step against every companion step (r = 2), or
    // every run step against every 2nd companion step (r = ½).
    let pairs: Vec<(f64, f64)> = if ratio == 2 {
        run_deg
            .iter()
            .step_by(2)
            .zip(companion_deg)
            .map(|(a, b)| (*a, *b))
            .collect()
    } else {
        run_deg
            .iter()
            .zip(companion_deg.iter().step_by(2))
            .map(|(a, b)| (*a, *b))
            .collect()
    };
    if pairs.len() < 2 {
        return None;
    }
    let (mut sq, mut max) = (0.0, 0.0f64);
    for (a, b) in &pairs {
        let d = (a - b).abs();
        sq += d * d;
        max = max.max(d);
    }
    Some(ErrorEstimate {
        rms_deg: factor * (sq / pairs.len() as f64).sqrt(),
        max_deg: factor * max,
        companion_step_s,
        extrapolated: false,
        rate_per_halving: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::halving_rate::plain_rate;

    /// A decaying oscillation computed with an error c·h^p.
    fn curve(h: f64, p: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = k as f64 * h;
                (-0.3 * t).exp() * (5.0 * t).sin() * (1.0 + 0.5 * h.powf(p))
            })
            .collect()
    }

    /// RMS of `run` − `exact`.
    fn rms_error(run: &[f64], exact: &[f64]) -> f64 {
        let sq: f64 = run.iter().zip(exact).map(|(a, b)| (a - b).powi(2)).sum();
        (sq / run.len() as f64).sqrt()
    }

    #[test]
    fn the_estimate_is_within_a_factor_two_for_orders_one_to_one_and_a_half() {
        let h = 0.004;
        for p in [1.0, 1.2, 1.5] {
            let exact: Vec<f64> = curve(h, 30.0, 2000); // h^30: no error
            let run = curve(h, p, 2000);
            let companion = curve(2.0 * h, p, 1000);
            let e = estimate(&run, &companion, 2, 2.0 * h, 1.0).expect("estimate");
            let truth = rms_error(&run, &exact);
            let ratio = e.rms_deg / truth;
            assert!(
                (0.5..=2.0).contains(&ratio),
                "p = {p}: estimate {} against {truth}",
                e.rms_deg
            );
        }
    }

    #[test]
    fn a_measured_rate_keeps_the_estimate_within_a_quarter_from_first_to_second_order() {
        let h = 0.004;
        for p in [1.0, 1.5, 2.0] {
            let exact: Vec<f64> = curve(h, 30.0, 2000);
            let run = curve(h, p, 2000);
            let companion = curve(2.0 * h, p, 1000);
            // Over the first eighth, as the run layer steps it.
            let half = curve(0.5 * h, p, 500);
            let rate = plain_rate(&run, &companion, &half).expect("a rate");
            assert!(
                (rate.log2() - p).abs() < 0.05,
                "p = {p}: measured rate {rate}"
            );
            let e = estimate(&run, &companion, 2, 2.0 * h, factor_at_rate(rate)).expect("estimate");
            let truth = rms_error(&run, &exact);
            let ratio = e.rms_deg / truth;
            assert!(
                (0.8..=1.25).contains(&ratio),
                "p = {p}: estimate {} against {truth}",
                e.rms_deg
            );
        }
        // Faster than second order is taken for it; nothing to compare, no rate.
        let (run, companion) = (curve(h, 3.0, 2000), curve(2.0 * h, 3.0, 1000));
        let rate = plain_rate(&run, &companion, &curve(0.5 * h, 3.0, 500));
        assert_eq!(rate, Some(4.0));
        assert_eq!(plain_rate(&run, &companion, &[]), None);
        let same: Vec<f64> = run.iter().step_by(2).copied().collect();
        assert_eq!(plain_rate(&run, &same, &run), None, "no difference");
    }

    #[test]
    fn a_finer_companion_with_hysteresis_is_not_taken_for_half_the_error() {
        let plain = crate::model::Preset::demonstrator();
        let mut kinked = plain.clone();
        kinked.hysteresis.model = crate::model::HysteresisKind::PrandtlIshlinskii;
        assert!(kinked.hysteresis.is_active());
        assert_eq!(error_factor(&plain, 2), 1.0);
        assert_eq!(error_factor(&plain, 1), 2.0);
        assert_eq!(error_factor(&kinked, 1), HYSTERESIS_HALF_STEP_FACTOR);
    }

    #[test]
    fn a_finer_companion_pairs_every_second_of_its_steps() {
        let h = 0.008;
        let run = curve(h, 1.0, 500);
        let companion = curve(0.5 * h, 1.0, 1000);
        let e = estimate(&run, &companion, 1, 0.5 * h, 2.0).expect("estimate");
        let exact = curve(h, 30.0, 500);
        let truth = run
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let ratio = e.max_deg / truth;
        assert!((0.5..=2.0).contains(&ratio), "{ratio}");
        assert!(estimate(&run[..1], &companion, 1, 0.004, 2.0).is_none());
    }
}
