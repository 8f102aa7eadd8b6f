//! The residual vibration of a damped mode after a train of impulses (Singer & Seering):
//! V(ω, ζ) = e^(−ζω·t_N)·|Σ aᵢ·e^(ζω·tᵢ)·e^(iω_d·tᵢ)|, ω_d = ω√(1 − ζ²), a share of the
//! vibration one unit impulse leaves. It is what a shaper is designed to make small.

use num_complex::Complex64;

use crate::excitation::Impulse;

/// The complex residual C(ω) whose modulus is V, and its derivative dC/dω (ω in rad/s, times
/// in s). Normalised with the last impulse's time t_N, so that |C| is the vibration's
/// amplitude after the train relative to one unit impulse's at the same time.
pub fn residual_and_derivative(
    impulses: &[Impulse],
    omega_rad_s: f64,
    zeta: f64,
) -> (Complex64, Complex64) {
    let q = (1.0 - zeta * zeta).max(0.0).sqrt();
    let t_end = impulses.last().map_or(0.0, |i| i.time_s);
    let mut c = Complex64::new(0.0, 0.0);
    let mut dc = Complex64::new(0.0, 0.0);
    for i in impulses {
        let decay = (zeta * omega_rad_s * (i.time_s - t_end)).exp();
        let term = Complex64::from_polar(i.amplitude * decay, omega_rad_s * q * i.time_s);
        c += term;
        dc += term * Complex64::new(zeta * (i.time_s - t_end), q * i.time_s);
    }
    (c, dc)
}

/// The residual vibration V at `frequency_hz` for a mode of damping ratio `zeta` (an undamped
/// natural frequency f_n: the mode vibrates at f_n√(1 − ζ²)).
pub fn residual_vibration(impulses: &[Impulse], frequency_hz: f64, zeta: f64) -> f64 {
    residual_and_derivative(impulses, std::f64::consts::TAU * frequency_hz, zeta)
        .0
        .norm()
}

/// One point of a sensitivity curve.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SensitivityPoint {
    /// The mode's frequency over the design frequency.
    pub frequency_ratio: f64,
    /// Residual vibration at the designed ζ, share of the unshaped.
    pub residual: f64,
    /// At half the designed ζ.
    pub residual_half_zeta: f64,
    /// At 1.5 times the designed ζ.
    pub residual_one_and_half_zeta: f64,
}

/// The sensitivity curve of a shaper designed for `design_hz` and `zeta`: the residual over
/// `points` frequency ratios from `ratio_range.0` to `.1`, at ζ, 0.5·ζ and 1.5·ζ.
pub fn sensitivity_curve(
    impulses: &[Impulse],
    design_hz: f64,
    zeta: f64,
    ratio_range: (f64, f64),
    points: usize,
) -> Vec<SensitivityPoint> {
    let n = points.max(2);
    (0..n)
        .map(|k| {
            let r = ratio_range.0 + (ratio_range.1 - ratio_range.0) * k as f64 / (n - 1) as f64;
            let f = r * design_hz;
            SensitivityPoint {
                frequency_ratio: r,
                residual: residual_vibration(impulses, f, zeta),
                residual_half_zeta: residual_vibration(impulses, f, 0.5 * zeta),
                residual_one_and_half_zeta: residual_vibration(
                    impulses,
                    f,
                    (1.5 * zeta).min(0.999),
                ),
            }
        })
        .collect()
}

/// The width of the frequency band around the design frequency over which the residual at the
/// designed ζ stays ≤ `level`, as a share of the design frequency (the "insensitivity"), from
/// a scan at `1e-5` resolution refined by bisection at both ends.
pub fn insensitivity_width(impulses: &[Impulse], design_hz: f64, zeta: f64, level: f64) -> f64 {
    let v = |r: f64| residual_vibration(impulses, r * design_hz, zeta) - level;
    // Walk out from the design frequency to each edge; a hump that touches the level (the
    // extra-insensitive shapers') is inside, to the solver's precision.
    let step = 1e-3;
    let edge = |direction: f64| -> f64 {
        let mut r = 1.0;
        while v(r + direction * step) <= 1e-7 && (r - 1.0).abs() < 0.99 {
            r += direction * step;
        }
        // Bisect between r (inside) and r + step (outside).
        let (mut inside, mut outside) = (r, r + direction * step);
        for _ in 0..60 {
            let mid = 0.5 * (inside + outside);
            if v(mid) <= 0.0 {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        inside
    };
    edge(1.0) - edge(-1.0)
}
