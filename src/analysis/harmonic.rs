//! The steady harmonic of a burst at its excitation frequency (mean, amplitude, phase), fitted
//! by linear least squares, optionally beside a known free mode.

use std::f64::consts::{PI, TAU};

use num_complex::Complex64;

use super::lsq::LeastSquares;
use super::spectrum::for_each_phasor;

/// Steady harmonic of a burst at a known excitation frequency.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct HarmonicFit {
    /// Mean value c (the "mean opening").
    pub mean: f64,
    /// Amplitude of the harmonic at the excitation frequency.
    pub amplitude: f64,
    /// Complex amplitude Y with harmonic = Re{Y·e^{iωt}} (real, imaginary part).
    pub phasor: (f64, f64),
    /// RMS of the fit residual.
    pub rms_residual: f64,
}

impl HarmonicFit {
    /// Phase lag behind an input whose harmonic is Re{X·e^{iωt}}, rad in (−π, π].
    pub fn phase_lag_rad(&self, input_phasor: Complex64) -> f64 {
        let y = Complex64::new(self.phasor.0, self.phasor.1);
        let lag = input_phasor.arg() - y.arg();
        (lag + PI).rem_euclid(TAU) - PI
    }
}

/// Least-squares fit of y = c + a·cos ωt + b·sin ωt (+ a free mode e^{−σt}(p cos ω_d t + q sin ω_d t)
/// when `free_mode` = (σ 1/s, f_d Hz) is given) at excitation frequency `frequency_hz`.
pub fn fit_harmonic(
    t: &[f64],
    y: &[f64],
    frequency_hz: f64,
    free_mode: Option<(f64, f64)>,
) -> Option<HarmonicFit> {
    let n = if free_mode.is_some() { 5 } else { 3 };
    if t.len() < 2 * n || t.len() != y.len() {
        return None;
    }
    let w = TAU * frequency_hz;
    let mut ls = LeastSquares::new(n);
    let mut forced = vec![Complex64::new(0.0, 0.0); t.len()];
    for_each_phasor(t, 0.0, Complex64::new(0.0, w), |k, z| forced[k] = z);
    let mut free = Vec::new();
    if let Some((sigma, fd)) = free_mode {
        free.resize(t.len(), Complex64::new(0.0, 0.0));
        for_each_phasor(t, 0.0, Complex64::new(-sigma, TAU * fd), |k, z| free[k] = z);
    }
    let mut row = vec![0.0; n];
    for (k, &yi) in y.iter().enumerate() {
        row[0] = 1.0;
        row[1] = forced[k].re;
        row[2] = forced[k].im;
        if let Some(z) = free.get(k) {
            row[3] = z.re;
            row[4] = z.im;
        }
        ls.add_row(&row, yi);
    }
    let (p, rss) = ls.solve()?;
    Some(HarmonicFit {
        mean: p[0],
        amplitude: p[1].hypot(p[2]),
        // a·cos + b·sin = Re{(a − i·b)·e^{iωt}}
        phasor: (p[1], -p[2]),
        rms_residual: (rss / t.len() as f64).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testing::noise;

    #[test]
    fn harmonic_fit_recovers_mean_amplitude_and_phase_beside_a_free_mode() {
        let (fe, mean, amp, lag) = (2.0, 10.0, 1.3, 2.5);
        let (sigma, fd) = (0.7, 0.74);
        let t: Vec<f64> = (0..2500).map(|i| i as f64 * 0.002).collect();
        let y: Vec<f64> = t
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                mean - amp * (TAU * fe * t - lag).cos()
                    + 4.0 * (-sigma * t).exp() * (TAU * fd * t).sin()
                    + 0.01 * amp * noise(i)
            })
            .collect();
        let fit = fit_harmonic(&t, &y, fe, Some((sigma, fd))).expect("fit");
        assert!((fit.mean - mean).abs() < 0.01 * mean, "{fit:?}");
        assert!((fit.amplitude / amp - 1.0).abs() < 0.01, "{fit:?}");
        let got = fit.phase_lag_rad(Complex64::new(-1.0, 0.0));
        assert!((got - lag).abs() < 0.01, "lag {got}");
    }
}
