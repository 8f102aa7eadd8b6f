//! Phasor sums over sampled signals: e^{s·t} along a time grid by recurrence (one complex
//! product a sample on a uniform grid), and the periodogram peak built on it.

use std::f64::consts::TAU;

use num_complex::Complex64;

/// Samples between re-anchoring a phasor recurrence on a directly evaluated value (bounds the
/// rounding drift of the recurrence to ≈ 64 ulp).
const REANCHOR: usize = 64;

/// The step of a uniform time grid (every sample within 1e-6 steps of t0 + k·h), if `t` is one.
fn uniform_step(t: &[f64]) -> Option<f64> {
    let n = t.len();
    if n < 2 {
        return None;
    }
    let h = (t[n - 1] - t[0]) / (n - 1) as f64;
    if !(h.is_finite() && h > 0.0) {
        return None;
    }
    let tol = 1e-6 * h;
    t.iter()
        .enumerate()
        .all(|(k, &tk)| (tk - t[0] - k as f64 * h).abs() <= tol)
        .then_some(h)
}

/// Calls `f(k, e^{s·(t_k − t0)})` for every sample: by the recurrence z_{k+1} = z_k·e^{s·h} on a
/// uniform grid (one complex product a sample, re-anchored every [`REANCHOR`] samples), by
/// direct evaluation otherwise.
pub(super) fn for_each_phasor(
    t: &[f64],
    t0: f64,
    s: Complex64,
    mut f: impl FnMut(usize, Complex64),
) {
    let direct = |tk: f64| (s * (tk - t0)).exp();
    match uniform_step(t) {
        Some(h) => {
            let step = (s * h).exp();
            let base = t[0];
            let mut z = Complex64::new(0.0, 0.0);
            for k in 0..t.len() {
                z = if k % REANCHOR == 0 {
                    direct(base + k as f64 * h)
                } else {
                    z * step
                };
                f(k, z);
            }
        }
        None => {
            for (k, &tk) in t.iter().enumerate() {
                f(k, direct(tk));
            }
        }
    }
}

/// The dominant frequency of `y − mean` in Hz (periodogram peak on a log grid, refined),
/// searched between `f_lo` and `f_hi`.
pub fn dominant_frequency_hz(t: &[f64], y: &[f64], f_lo: f64, f_hi: f64) -> Option<f64> {
    periodogram_peak(t, y, f_lo, f_hi, 400).map(|(f, _)| f)
}

/// The periodogram peak of `y − mean` on a log grid of `points` between `f_lo` and `f_hi`, Hz,
/// refined by golden section between its neighbours; with whether it lies inside the band
/// (not on its first or last grid point).
pub(super) fn periodogram_peak(
    t: &[f64],
    y: &[f64],
    f_lo: f64,
    f_hi: f64,
    points: usize,
) -> Option<(f64, bool)> {
    if t.len() < 8 || t.len() != y.len() || f_lo <= 0.0 || f_hi <= f_lo || points < 3 {
        return None;
    }
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let power = |f: f64| {
        let mut sum = Complex64::new(0.0, 0.0);
        for_each_phasor(t, 0.0, Complex64::new(0.0, -TAU * f), |k, z| {
            sum += (y[k] - mean) * z;
        });
        sum.norm_sqr()
    };
    let n = points;
    let grid: Vec<f64> = (0..n)
        .map(|i| f_lo * (f_hi / f_lo).powf(i as f64 / (n - 1) as f64))
        .collect();
    let powers: Vec<f64> = grid.iter().map(|&f| power(f)).collect();
    let best = (0..n).max_by(|&a, &b| powers[a].total_cmp(&powers[b]))?;
    if powers[best] <= 0.0 {
        return None;
    }
    // Golden-section refinement between the neighbouring grid points, one new power a step.
    let (mut a, mut b) = (grid[best.saturating_sub(1)], grid[(best + 1).min(n - 1)]);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut pc, mut pd) = (power(c), power(d));
    for _ in 0..40 {
        if pc > pd {
            b = d;
            (d, pd) = (c, pc);
            c = b - g * (b - a);
            pc = power(c);
        } else {
            a = c;
            (c, pc) = (d, pd);
            d = a + g * (b - a);
            pd = power(d);
        }
    }
    Some((0.5 * (a + b), best > 0 && best < n - 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_phasor_recurrence_matches_direct_evaluation_on_a_long_grid() {
        // Accumulated like a run's clock (t += dt), so the grid is uniform only to rounding.
        let mut t = vec![0.0f64; 20_000];
        for k in 1..t.len() {
            t[k] = t[k - 1] + 0.002;
        }
        assert!(uniform_step(&t).is_some());
        let s = Complex64::new(-0.7, TAU * 3.3);
        let mut worst = 0.0f64;
        for_each_phasor(&t, 1.0, s, |k, z| {
            let direct = (s * (t[k] - 1.0)).exp();
            worst = worst.max((z - direct).norm() / direct.norm());
        });
        // (Mostly the clock's own rounding: the recurrence follows t0 + k·h.)
        assert!(worst < 1e-9, "relative drift {worst:e}");
        // A non-uniform grid is evaluated directly.
        t[10] += 1e-4;
        assert!(uniform_step(&t).is_none());
    }
}
