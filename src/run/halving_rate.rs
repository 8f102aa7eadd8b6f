//! The rate a run's error falls at per halving of the step, measured where it is cheap: a run
//! at h/2 over the run's first [`ORDER_WINDOW_SHARE`], beside the run at h and its companion at
//! 2·h. An extrapolated run's estimate takes its remainder's rate from it
//! ([`super::extrapolate::estimate`]), a plain run's its own ([`plain_rate`]); both within first
//! and second order's [`LEAST_RATE`] … [`FASTEST_RATE`].

/// Share of the run's duration the run at h/2 steps (from t = 0; an extrapolation's fourth run, a
/// plain run's second companion): on it R(h/2, h) gives the rate R's error falls at per halving of
/// the step, the one number the other three runs cannot tell (see
/// [`super::extrapolate::estimate`]). Its 2 × the steps per simulated second over an eighth of the
/// run take a quarter of the run's own steps, so the companion thread (2·h, 4·h, then this) is no
/// longer than the run. Over the accuracy family's condensed members without hysteresis at 1 ms and
/// 0.5 ms (seed 1's 24, and seed 2's two whose estimate had been under half the error; each against
/// R at h/16, from plain ladders down to 1/16 ms) a sixteenth of the run put the estimate at 0.38 …
/// 2.0 × the error, an eighth at 0.60 … 1.80 ×, a quarter at 0.71 … 1.86 ×.
pub const ORDER_WINDOW_SHARE: f64 = 0.125;

/// The run at h/2 beside a run at `step_s` over `duration_s` (an extrapolation's fourth run, a
/// plain run's second companion): its step and how long it runs from t = 0
/// ([`ORDER_WINDOW_SHARE`] of the run), s.
pub fn order_run(step_s: f64, duration_s: f64) -> (f64, f64) {
    (0.5 * step_s, ORDER_WINDOW_SHARE * duration_s)
}
/// The least rate s per halving of the step the estimate takes R's error to fall at (R
/// cancels the first-order term, so no rate under first order's 2 is trusted): a rate measured
/// under it (R pre-asymptotic at h, or its start too quiet to tell) is taken for it. On the
/// full cell's 77-GPa, 993-V member at 2 ms the start measured 0.69 (R(1 ms) was 9 × closer to
/// the converged answer than R(2 ms) over the whole run, but not over its start); taken for
/// 1.5 the estimate was 2.1 × the error, for 2 1.06 ×. The condensed members above are the
/// same either way.
pub const LEAST_RATE: f64 = 2.0;
/// The fastest rate per halving the estimate takes R's error to fall at: second order's 4, the
/// best the remainder of a first-order scheme's extrapolation does unless its second-order
/// term vanishes. A faster measured rate is R(h/2, h) lying near R(h, 2h) by chance: on two
/// step responses of the family's seed 2 (807 V and 754 V, at 1/3 ms) R's error stood at
/// 0.0036° and 0.0037°, 0.0033° and 0.0038° at h and h/2 before it fell to 0.0020° at h/4; the
/// start measured 20 and 12, and the estimate was 0.28 and 0.31 × the error (0.79 and 0.88 ×
/// taken for 4).
pub const FASTEST_RATE: f64 = 4.0;

/// The rate per halving of the step a plain run's error falls at, from the flap angle at every
/// step of the run at h (`run_deg`), of its companion at 2·h and of a run at h/2 over the run's
/// first [`ORDER_WINDOW_SHARE`] (`half_deg`): |y(h) − y(2h)| / |y(h/2) − y(h)|
/// (RMS at the companion's instants the half-step run reaches), taken within first and second
/// order's [`LEAST_RATE`] … [`FASTEST_RATE`]; None
/// where it cannot be measured (no instant in common, or no difference at all). With it the
/// estimate is |Δ| / (s − 1) instead of first order's |Δ|: on the 28-s default experiment the
/// plain run's error falls 2.6, 3.2, 3.8 × per halving at 1, 2, 4 ms (the Coriolis forces
/// explicit), where the first-order estimate came out 1.55, 1.99 and 2.59 × the error and the
/// measured rate's 0.97, 0.89 and 0.93 × (the window's rate within 1 % of the whole run's).
pub fn plain_rate(run_deg: &[f64], companion_deg: &[f64], half_deg: &[f64]) -> Option<f64> {
    let (mut coarse_sq, mut fine_sq) = (0.0, 0.0);
    for (k, &b) in companion_deg.iter().enumerate() {
        let (Some(&a), Some(&c)) = (run_deg.get(2 * k), half_deg.get(4 * k)) else {
            break;
        };
        coarse_sq += (a - b).powi(2);
        fine_sq += (c - a).powi(2);
    }
    let measured = (coarse_sq / fine_sq).sqrt();
    (measured.is_finite() && coarse_sq > 0.0).then(|| measured.clamp(LEAST_RATE, FASTEST_RATE))
}
