//! The specified-insensitivity (SI) shaper (Singhose, Seering & Singer 1997): the shortest
//! positive shaper whose residual stays ≤ V_tol over a whole band of frequencies. For a
//! duration T a linear program finds the amplitudes on a grid of times in [0, T] that minimise
//! the largest residual over the band (the modulus bounded through its projections on
//! `DIRECTIONS` directions); the shortest T that meets the tolerance is found by bisection.

use microlp::{ComparisonOp, OptimizationDirection, Problem};

use super::residual::residual_vibration;
use crate::excitation::Impulse;

/// Impulse times per design: the grid of the linear program over [0, T].
const TIME_POINTS: usize = 41;
/// Frequencies the band is held at in the linear program.
const BAND_POINTS: usize = 33;
/// Directions the residual's modulus is bounded on: |z| ≤ s / cos(π/L).
const DIRECTIONS: usize = 16;
/// Frequencies the finished shaper is checked at across the band.
const CHECK_POINTS: usize = 801;
/// Bisection steps on the duration (to 2⁻¹⁶ of the first bracket).
const BISECTIONS: usize = 16;

/// Why no SI shaper was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BandError {
    /// The band is empty or not positive.
    #[error("the band {low_hz} … {high_hz} Hz must have 0 < low < high")]
    Band {
        /// Lower end, Hz.
        low_hz: f64,
        /// Upper end, Hz.
        high_hz: f64,
    },
    /// No shaper within 16 damped periods holds the tolerance over the band.
    #[error(
        "no positive shaper within 16 periods holds V ≤ {tolerance} over {low_hz} … {high_hz} Hz at ζ = {zeta}"
    )]
    TooWide {
        /// Lower end, Hz.
        low_hz: f64,
        /// Upper end, Hz.
        high_hz: f64,
        /// Damping ratio.
        zeta: f64,
        /// Vibration tolerance.
        tolerance: f64,
    },
}

/// The largest residual of `impulses` over the band, at `points` frequencies.
pub fn largest_residual(
    impulses: &[Impulse],
    band_hz: (f64, f64),
    zeta: f64,
    points: usize,
) -> f64 {
    (0..points)
        .map(|k| {
            let f = band_hz.0 + (band_hz.1 - band_hz.0) * k as f64 / (points - 1).max(1) as f64;
            residual_vibration(impulses, f, zeta)
        })
        .fold(0.0, f64::max)
}

/// The amplitudes on the grid of duration `duration_s` that minimise the largest residual over
/// the band, with that (bounded) residual; None if the program fails.
fn best_on_grid(duration_s: f64, band_hz: (f64, f64), zeta: f64) -> Option<(Vec<Impulse>, f64)> {
    let mut lp = Problem::new(OptimizationDirection::Minimize);
    let times: Vec<f64> = (0..TIME_POINTS)
        .map(|j| duration_s * j as f64 / (TIME_POINTS - 1) as f64)
        .collect();
    let amps: Vec<_> = times.iter().map(|_| lp.add_var(0.0, (0.0, 1.0))).collect();
    let bound = lp.add_var(1.0, (0.0, f64::INFINITY));
    let sum: Vec<_> = amps.iter().map(|&a| (a, 1.0)).collect();
    lp.add_constraint(sum.as_slice(), ComparisonOp::Eq, 1.0);
    let q = (1.0 - zeta * zeta).max(0.0).sqrt();
    for k in 0..BAND_POINTS {
        let f = band_hz.0 + (band_hz.1 - band_hz.0) * k as f64 / (BAND_POINTS - 1) as f64;
        let omega = std::f64::consts::TAU * f;
        // Each grid impulse's share of C(ω), referred to the grid's end T.
        let terms: Vec<num_complex::Complex64> = times
            .iter()
            .map(|&t| {
                num_complex::Complex64::from_polar(
                    (zeta * omega * (t - duration_s)).exp(),
                    omega * q * t,
                )
            })
            .collect();
        for l in 0..DIRECTIONS {
            let phi = std::f64::consts::TAU * l as f64 / DIRECTIONS as f64;
            let (c, s) = (phi.cos(), phi.sin());
            let mut row: Vec<_> = amps
                .iter()
                .zip(&terms)
                .map(|(&a, z)| (a, c * z.re + s * z.im))
                .collect();
            row.push((bound, -1.0));
            lp.add_constraint(row.as_slice(), ComparisonOp::Le, 0.0);
        }
    }
    let solution = lp.solve().ok()?.into_solution().ok()?;
    let impulses: Vec<Impulse> = amps
        .iter()
        .zip(&times)
        .map(|(&a, &t)| Impulse {
            time_s: t,
            amplitude: solution.var_value(a),
        })
        .filter(|i| i.amplitude > 1e-9)
        .collect();
    let total: f64 = impulses.iter().map(|i| i.amplitude).sum();
    let impulses = impulses
        .into_iter()
        .map(|i| Impulse {
            amplitude: i.amplitude / total,
            ..i
        })
        .collect();
    Some((impulses, solution.objective()))
}

/// The SI shaper over `band_hz` (Hz, low < high) for modes of damping `zeta`, residual ≤
/// `tolerance` across the band (checked at 801 frequencies), the shortest found.
pub fn specified_insensitivity(
    band_hz: (f64, f64),
    zeta: f64,
    tolerance: f64,
) -> Result<Vec<Impulse>, BandError> {
    let (low_hz, high_hz) = band_hz;
    if !(low_hz > 0.0 && high_hz > low_hz && high_hz.is_finite()) {
        return Err(BandError::Band { low_hz, high_hz });
    }
    let feasible = |duration_s: f64| -> Option<Vec<Impulse>> {
        let (impulses, _) = best_on_grid(duration_s, band_hz, zeta)?;
        (largest_residual(&impulses, band_hz, zeta, CHECK_POINTS) <= tolerance).then_some(impulses)
    };
    let period_s = 2.0 / (low_hz + high_hz);
    // Nothing shorter than ZV's half period cancels; grow until the tolerance holds.
    let mut short = 0.4 * period_s;
    let mut long = 0.5 * period_s;
    let mut best = loop {
        if let Some(found) = feasible(long) {
            break found;
        }
        short = long;
        long *= 1.25;
        if long > 16.0 * period_s {
            return Err(BandError::TooWide {
                low_hz,
                high_hz,
                zeta,
                tolerance,
            });
        }
    };
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (short + long);
        match feasible(mid) {
            Some(found) => {
                long = mid;
                best = found;
            }
            None => short = mid,
        }
    }
    Ok(best)
}
