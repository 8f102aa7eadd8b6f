//! Identification of a free decay from a sampled signal: its mode (ω0, ζ) by a least-squares
//! fit (variable projection) and by the logarithmic decrement of its extrema.

use std::f64::consts::{PI, TAU};

use num_complex::Complex64;

use super::lsq::{LeastSquares, nelder_mead};
use super::spectrum::{dominant_frequency_hz, for_each_phasor, periodogram_peak};

/// A damped free oscillation y = c + e^{−σ(t−t0)}·(p·cos ω_d(t−t0) + q·sin ω_d(t−t0)).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct FreeDecay {
    /// Damped frequency f_d, Hz.
    pub damped_frequency_hz: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// Equilibrium the oscillation decays to (unit of the signal).
    pub equilibrium: f64,
    /// Amplitude at the window's start (unit of the signal).
    pub initial_amplitude: f64,
    /// RMS of the fit residual (unit of the signal).
    pub rms_residual: f64,
}

impl FreeDecay {
    /// Undamped natural frequency f0 = f_d/√(1 − ζ²), Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.damped_frequency_hz / (1.0 - self.damping_ratio.powi(2)).max(1e-12).sqrt()
    }

    /// Decay rate σ = ζ·ω0, 1/s.
    pub fn decay_rate_per_s(&self) -> f64 {
        self.damping_ratio * TAU * self.natural_frequency_hz()
    }
}

/// Why a signal could not be identified.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IdentifyError {
    /// Too few samples, or `t` and `y` of different lengths.
    #[error("need at least {needed} samples of equal length in t and y, got {got}")]
    TooShort {
        /// Samples needed.
        needed: usize,
        /// Samples given.
        got: usize,
    },
    /// No oscillation found (flat signal, or less than about one period).
    #[error("no oscillation to identify in the window (flat signal or less than one period)")]
    NoOscillation,
}

/// How [`decay_lsq`] gets the residual sum of squares.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Rss {
    /// From the normal equations, Σ(y − ȳ)² − xᵀb (one pass; what the search compares).
    FromNormalEquations,
    /// Summed over the residuals in a second pass (the value reported).
    Summed,
}

/// Residual sum of squares and linear coefficients (c, p, q) of a decay with given σ, ω_d over
/// the window (t, y, t0, the mean of y — computed once by the caller, not at every trial): the
/// 3 × 3 normal equations accumulated in one pass (phasor recurrence, about the mean of y so
/// that the sum of squares does not cancel), the residual from them or summed in a second
/// pass; the SVD of the whole system where the normal equations are ill-conditioned.
fn decay_lsq(
    (t, y, t0, mean): (&[f64], &[f64], f64, f64),
    sigma: f64,
    wd: f64,
    rss_from: Rss,
) -> Option<(Vec<f64>, f64)> {
    let s = Complex64::new(-sigma, wd);
    let n = y.len();
    if n == 0 {
        return None;
    }
    // The six distinct entries of the symmetric Gram matrix of (1, Re z, Im z), its right-hand
    // side and Σ(y − ȳ)², as scalars: this loop is the identification's inner loop.
    let (mut sr, mut si, mut srr, mut sri, mut sii) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut by, mut br, mut bi, mut syy) = (0.0, 0.0, 0.0, 0.0);
    for_each_phasor(t, t0, s, |k, z| {
        let (r, i, yc) = (z.re, z.im, y[k] - mean);
        sr += r;
        si += i;
        srr += r * r;
        sri += r * i;
        sii += i * i;
        by += yc;
        br += yc * r;
        bi += yc * i;
        syy += yc * yc;
    });
    let gram = nalgebra::Matrix3::new(n as f64, sr, si, sr, srr, sri, si, sri, sii);
    let rhs = nalgebra::Vector3::new(by, br, bi);
    let eig = gram.symmetric_eigen();
    let (lo, hi) = (eig.eigenvalues.min(), eig.eigenvalues.max());
    if hi.is_finite() && hi > 0.0 && lo > 1e-12 * hi {
        let x = eig.eigenvectors
            * nalgebra::Matrix3::from_diagonal(&eig.eigenvalues.map(|l| 1.0 / l))
            * eig.eigenvectors.transpose()
            * rhs;
        let coef = vec![x[0] + mean, x[1], x[2]];
        let rss = match rss_from {
            Rss::FromNormalEquations => (syy - x.dot(&rhs)).max(0.0),
            Rss::Summed => {
                let mut rss = 0.0;
                for_each_phasor(t, t0, s, |k, z| {
                    let r = y[k] - (coef[0] + coef[1] * z.re + coef[2] * z.im);
                    rss += r * r;
                });
                rss
            }
        };
        return Some((coef, rss));
    }
    decay_lsq_svd(t, y, t0, sigma, wd)
}

/// [`decay_lsq`] by the SVD of the whole system (robust to near-collinear columns).
fn decay_lsq_svd(t: &[f64], y: &[f64], t0: f64, sigma: f64, wd: f64) -> Option<(Vec<f64>, f64)> {
    let mut ls = LeastSquares::new(3);
    for (&ti, &yi) in t.iter().zip(y) {
        let tau = ti - t0;
        let e = (-sigma * tau).exp();
        ls.add_row(&[1.0, e * (wd * tau).cos(), e * (wd * tau).sin()], yi);
    }
    ls.solve()
}

/// The decay search stops when its simplex's residuals agree to this fraction: the residual is
/// quadratic about its minimum, so σ and f_d are then settled to about the square root of it
/// times the residual's share of the signal (well below 1e-6 of their values).
const SEARCH_SPREAD: f64 = 1e-10;

/// The search compares residuals plus this share of Σ(y − ȳ)² (which moves no minimum): the
/// residual from the normal equations carries a rounding noise of ~1e-15 of that sum, below
/// which the spread of a near-perfect fit could never fall.
const SEARCH_FLOOR: f64 = 1e-4;

/// How far from a hinted frequency the free decay's first search looks (a factor either side).
const HINT_BAND: f64 = 2.5;

/// Fits a damped free oscillation to the whole window (variable projection: σ and ω_d by
/// Nelder–Mead, equilibrium and amplitude by linear least squares).
pub fn fit_free_decay(t: &[f64], y: &[f64]) -> Result<FreeDecay, IdentifyError> {
    fit_free_decay_near(t, y, None)
}

/// [`fit_free_decay`], its frequency first searched within a factor [`HINT_BAND`] of
/// `hint_hz` (a damped frequency expected from a model, Hz) — a quarter of the search over the
/// whole band — and over the whole band if the peak lies on that window's edge.
fn fit_free_decay_near(
    t: &[f64],
    y: &[f64],
    hint_hz: Option<f64>,
) -> Result<FreeDecay, IdentifyError> {
    if t.len() < 16 || t.len() != y.len() {
        return Err(IdentifyError::TooShort {
            needed: 16,
            got: t.len().min(y.len()),
        });
    }
    let t0 = t[0];
    let span = t[t.len() - 1] - t0;
    let dt = span / (t.len() - 1) as f64;
    let f_lo = 0.7 / span;
    let f_hi = 0.25 / dt;
    let near = hint_hz
        .filter(|h| h.is_finite() && *h > 0.0)
        .map(|h| ((h / HINT_BAND).max(f_lo), (h * HINT_BAND).min(f_hi)))
        .filter(|(lo, hi)| hi > lo)
        .and_then(|(lo, hi)| periodogram_peak(t, y, lo, hi, 100))
        .and_then(|(f, inside)| inside.then_some(f));
    let f_guess = match near {
        Some(f) => f,
        None => dominant_frequency_hz(t, y, f_lo, f_hi).ok_or(IdentifyError::NoOscillation)?,
    };
    // Envelope decay guess from the RMS of the first and second halves about the final value.
    let mid = t.len() / 2;
    let tail_mean = y[mid..].iter().sum::<f64>() / (y.len() - mid) as f64;
    let rms = |s: &[f64]| {
        (s.iter().map(|v| (v - tail_mean).powi(2)).sum::<f64>() / s.len() as f64).sqrt()
    };
    let (r1, r2) = (rms(&y[..mid]), rms(&y[mid..]));
    let sigma_guess = if r1 > 0.0 && r2 > 0.0 && r1 > r2 {
        (r1 / r2).ln() / (0.5 * span)
    } else {
        0.1 * TAU * f_guess
    };
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let floor = SEARCH_FLOOR * y.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
    let window = (t, y, t0, mean);
    let cost = |p: &[f64]| {
        decay_lsq(
            window,
            p[0].abs(),
            TAU * p[1].abs(),
            Rss::FromNormalEquations,
        )
        .map_or(f64::INFINITY, |(_, rss)| rss + floor)
    };
    let best = nelder_mead(
        cost,
        &[sigma_guess, f_guess],
        &[0.3 * sigma_guess.max(0.05), 0.05 * f_guess],
        400,
        SEARCH_SPREAD,
    );
    let (sigma, fd) = (best[0].abs(), best[1].abs());
    let (coef, rss) =
        decay_lsq(window, sigma, TAU * fd, Rss::Summed).ok_or(IdentifyError::NoOscillation)?;
    let amplitude = coef[1].hypot(coef[2]);
    let rms_residual = (rss / t.len() as f64).sqrt();
    if amplitude <= 0.0 || !amplitude.is_finite() || amplitude < 3.0 * rms_residual.max(1e-300) {
        return Err(IdentifyError::NoOscillation);
    }
    let wd = TAU * fd;
    Ok(FreeDecay {
        damped_frequency_hz: fd,
        damping_ratio: sigma / (sigma * sigma + wd * wd).sqrt(),
        equilibrium: coef[0],
        initial_amplitude: amplitude,
        rms_residual,
    })
}

/// The extrema of a free oscillation about `equilibrium`: one per half period of `fd_hz`
/// (time, signed deviation).
pub fn extrema(t: &[f64], y: &[f64], equilibrium: f64, fd_hz: f64) -> Vec<(f64, f64)> {
    let half = 0.5 / fd_hz;
    let mut out = Vec::new();
    if t.is_empty() || !half.is_finite() || half <= 0.0 {
        return out;
    }
    // Windows of one half period, centred on the expected extrema: start at the first
    // zero crossing of the deviation (or the first sample).
    let dev: Vec<f64> = y.iter().map(|v| v - equilibrium).collect();
    let start = (1..dev.len())
        .find(|&i| dev[i - 1] * dev[i] < 0.0)
        .map_or(t[0], |i| t[i]);
    let mut w0 = start;
    while w0 + half <= t[t.len() - 1] + 1e-12 {
        let idx: Vec<usize> = (0..t.len())
            .filter(|&i| t[i] >= w0 && t[i] < w0 + half)
            .collect();
        if let Some(&i) = idx
            .iter()
            .max_by(|&&a, &&b| dev[a].abs().total_cmp(&dev[b].abs()))
        {
            // Skip window-edge maxima: a real extremum is interior.
            if i != idx[0] && i != idx[idx.len() - 1] {
                out.push(refine_peak(t, &dev, i, 0.1 * half).unwrap_or((t[i], dev[i])));
            }
        }
        w0 += half;
    }
    out
}

/// Vertex of a parabola fitted to the samples within ±`reach` s of sample `i`: a peak value
/// that averages out measurement noise instead of picking its largest excursion.
fn refine_peak(t: &[f64], y: &[f64], i: usize, reach: f64) -> Option<(f64, f64)> {
    let mut ls = LeastSquares::new(3);
    let (mut lo, mut hi) = (i, i);
    while lo > 0 && t[i] - t[lo - 1] <= reach {
        lo -= 1;
    }
    while hi + 1 < t.len() && t[hi + 1] - t[i] <= reach {
        hi += 1;
    }
    if hi - lo < 4 {
        return None;
    }
    for k in lo..=hi {
        let tau = t[k] - t[i];
        ls.add_row(&[1.0, tau, tau * tau], y[k]);
    }
    let (p, _) = ls.solve()?;
    if p[2] == 0.0 {
        return None;
    }
    let tau = (-p[1] / (2.0 * p[2])).clamp(-reach, reach);
    Some((t[i] + tau, p[0] + p[1] * tau + p[2] * tau * tau))
}

/// Logarithmic decrement: (damped frequency Hz, damping ratio) from the regression of
/// ln|extremum| and of the extrema times, with the equilibrium and frequency from a fit.
pub fn log_decrement(t: &[f64], y: &[f64]) -> Result<(f64, f64), IdentifyError> {
    let fit = fit_free_decay(t, y)?;
    log_decrement_about(t, y, &fit)
}

/// Logarithmic decrement about the equilibrium and period of an existing fit.
fn log_decrement_about(t: &[f64], y: &[f64], fit: &FreeDecay) -> Result<(f64, f64), IdentifyError> {
    let ex = extrema(t, y, fit.equilibrium, fit.damped_frequency_hz);
    if ex.len() < 3 {
        return Err(IdentifyError::NoOscillation);
    }
    // Peaks that sink into the measurement noise are biased upwards (the window maximum picks
    // the noise): the decrement uses only those well above it. The noise level comes from the
    // second differences, which a smooth oscillation hardly contributes to.
    let noise = if y.len() > 3 {
        let s: f64 = y
            .windows(3)
            .map(|w| (w[2] - 2.0 * w[1] + w[0]).powi(2))
            .sum();
        (s / (y.len() - 2) as f64 / 6.0).sqrt()
    } else {
        0.0
    };
    let mut amp = LeastSquares::new(2);
    let mut period = LeastSquares::new(2);
    for (k, &(tk, a)) in ex.iter().enumerate() {
        if a.abs() > 10.0 * noise {
            amp.add_row(&[1.0, tk], a.abs().ln());
        }
        period.add_row(&[1.0, k as f64], tk);
    }
    let (pa, _) = amp.solve().ok_or(IdentifyError::NoOscillation)?;
    let (pp, _) = period.solve().ok_or(IdentifyError::NoOscillation)?;
    let sigma = -pa[1];
    let wd = PI / pp[1];
    Ok((wd / TAU, sigma / (sigma * sigma + wd * wd).sqrt()))
}

/// The free mode of a decay that may be mildly nonlinear (asymmetric swings, amplitude-
/// dependent period): frequency and damping from the logarithmic decrement of its extrema,
/// equilibrium, amplitude and residual from the least-squares fit. The decrement is robust
/// where a single damped sinusoid fits poorly.
pub fn identify_free_decay(t: &[f64], y: &[f64]) -> Result<FreeDecay, IdentifyError> {
    identify_free_decay_near(t, y, None)
}

/// [`identify_free_decay`] of a decay whose damped frequency a model expects near `hint_hz`
/// (Hz; None: no expectation): the same result, found with less search.
pub fn identify_free_decay_near(
    t: &[f64],
    y: &[f64],
    hint_hz: Option<f64>,
) -> Result<FreeDecay, IdentifyError> {
    let fit = fit_free_decay_near(t, y, hint_hz)?;
    match log_decrement_about(t, y, &fit) {
        Ok((fd, zeta)) if fd.is_finite() && zeta.is_finite() && fd > 0.0 => Ok(FreeDecay {
            damped_frequency_hz: fd,
            damping_ratio: zeta,
            ..fit
        }),
        _ => Ok(fit),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testing::noise;

    fn decay(f0: f64, zeta: f64, amp: f64, eq: f64, noise_rel: f64) -> (Vec<f64>, Vec<f64>) {
        let w0 = TAU * f0;
        let wd = w0 * (1.0 - zeta * zeta).sqrt();
        let t: Vec<f64> = (0..3000).map(|i| i as f64 * 0.002).collect();
        let y = t
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                eq + amp * (-zeta * w0 * t).exp() * (wd * t + 0.3).cos()
                    + noise_rel * amp * noise(i)
            })
            .collect();
        (t, y)
    }

    #[test]
    fn free_decay_fit_recovers_frequency_and_damping_with_one_percent_noise() {
        for (f0, zeta) in [(0.75, 0.15), (2.0, 0.05), (0.5, 0.3)] {
            let (t, y) = decay(f0, zeta, 5.0, 1.0, 0.01);
            let fit = fit_free_decay(&t, &y).expect("identifiable");
            assert!(
                (fit.natural_frequency_hz() / f0 - 1.0).abs() < 0.01,
                "f0 {f0}: {fit:?}"
            );
            assert!(
                (fit.damping_ratio / zeta - 1.0).abs() < 0.01,
                "zeta {zeta}: {fit:?}"
            );
            assert!((fit.equilibrium - 1.0).abs() < 0.05, "{fit:?}");
        }
    }

    #[test]
    fn a_hinted_search_finds_the_same_decay_and_a_wrong_hint_falls_back_to_the_whole_band() {
        for noise_rel in [0.0, 0.01] {
            let (t, y) = decay(0.75, 0.15, 5.0, 1.0, noise_rel);
            let plain = identify_free_decay(&t, &y).expect("identifiable");
            for hint in [0.74, 0.4, 1.5, 0.05, 20.0] {
                let near = identify_free_decay_near(&t, &y, Some(hint)).expect("identifiable");
                assert!(
                    (near.damped_frequency_hz / plain.damped_frequency_hz - 1.0).abs() < 1e-5
                        && (near.damping_ratio / plain.damping_ratio - 1.0).abs() < 1e-4,
                    "noise {noise_rel}, hint {hint} Hz: {near:?} against {plain:?}"
                );
            }
            // A window that misses the peak says so (its maximum is on its edge).
            let (f, inside) = periodogram_peak(&t, &y, 0.3, 2.0, 100).expect("a peak");
            assert!(
                inside && (f / plain.damped_frequency_hz - 1.0).abs() < 0.02,
                "{f}"
            );
            assert!(!periodogram_peak(&t, &y, 8.0, 50.0, 100).expect("a peak").1);
            assert!(!periodogram_peak(&t, &y, 0.02, 0.3, 100).expect("a peak").1);
        }
    }

    #[test]
    fn log_decrement_agrees_with_the_known_damping() {
        let (t, y) = decay(0.75, 0.15, 5.0, 0.0, 0.01);
        let (fd, zeta) = log_decrement(&t, &y).expect("identifiable");
        assert!(
            (fd / (0.75 * (1.0f64 - 0.0225).sqrt()) - 1.0).abs() < 0.01,
            "fd {fd}"
        );
        assert!((zeta / 0.15 - 1.0).abs() < 0.03, "zeta {zeta}");
    }

    #[test]
    fn a_flat_signal_is_reported_not_identified() {
        let t: Vec<f64> = (0..500).map(|i| i as f64 * 0.01).collect();
        let y = vec![2.0; 500];
        assert!(fit_free_decay(&t, &y).is_err());
    }
}
