//! The shapers with closed forms for any damping (Singer & Seering 1990; Singhose): ZV, ZVD,
//! ZVDD and MZV. With K = exp(−ζπ/√(1−ζ²)) and T_d = 1/(f_n√(1−ζ²)) the damped period:
//! ZV [1, K]/(1+K) at [0, T_d/2]; ZVD [1, 2K, K²]/(1+K)² at [0, T_d/2, T_d];
//! ZVDD [1, 3K, 3K², K³]/(1+K)³ at [0, T_d/2, T_d, 3T_d/2];
//! MZV [1 − 1/√2, (√2 − 1)·K₃, (1 − 1/√2)·K₃²]/Σ at [0, 3T_d/8, 3T_d/4], K₃ = exp(−3ζπ/(4√(1−ζ²))).

use crate::excitation::Impulse;

/// The damped period T_d of a mode of undamped natural frequency `f_hz` and damping `zeta`, s.
pub fn damped_period_s(f_hz: f64, zeta: f64) -> f64 {
    1.0 / (f_hz * (1.0 - zeta * zeta).sqrt())
}

/// K = exp(−ζπ/√(1−ζ²)): the decay of the mode over half a damped period.
pub fn half_period_decay(zeta: f64) -> f64 {
    (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp()
}

fn normalised(amplitudes: &[f64], times_s: &[f64]) -> Vec<Impulse> {
    let sum: f64 = amplitudes.iter().sum();
    amplitudes
        .iter()
        .zip(times_s)
        .map(|(&a, &t)| Impulse {
            time_s: t,
            amplitude: a / sum,
        })
        .collect()
}

/// The binomial shapers: ZV (`order` 1), ZVD (2), ZVDD (3): the coefficients of (1 + K·z)^order
/// at multiples of T_d/2.
pub fn zv_family(f_hz: f64, zeta: f64, order: u32) -> Vec<Impulse> {
    let k = half_period_decay(zeta);
    let half = 0.5 * damped_period_s(f_hz, zeta);
    let mut coefficients = vec![1.0];
    for _ in 0..order {
        let mut next = vec![0.0; coefficients.len() + 1];
        for (i, &c) in coefficients.iter().enumerate() {
            next[i] += c;
            next[i + 1] += c * k;
        }
        coefficients = next;
    }
    let times: Vec<f64> = (0..coefficients.len()).map(|i| i as f64 * half).collect();
    normalised(&coefficients, &times)
}

/// The modified ZV shaper (three impulses 3/8 of a damped period apart): shorter than ZVD,
/// more robust than ZV.
pub fn mzv(f_hz: f64, zeta: f64) -> Vec<Impulse> {
    let td = damped_period_s(f_hz, zeta);
    let k3 = (-0.75 * zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
    let a1 = 1.0 - std::f64::consts::FRAC_1_SQRT_2;
    let a2 = (std::f64::consts::SQRT_2 - 1.0) * k3;
    let a3 = a1 * k3 * k3;
    normalised(&[a1, a2, a3], &[0.0, 0.375 * td, 0.75 * td])
}
