//! Logarithmic creep of the piezo stroke (PI piezo tutorial):
//! `ΔL(t) = ΔL(t_ref)·[1 + γ·lg(t/t_ref)]`, γ ≈ 0.01–0.02 per decade, t_ref = 0.1 s.
//!
//! Realised as a bank of first-order lags `ż_j = (y − z_j)/τ_j` on the stroke-equivalent voltage
//! y (V). Chosen: **two lags per decade with half weight**, `τ_j = t_ref·10^(j/2)`, j = 0..2K−1
//! (so τ runs from t_ref to 10^(K−½)·t_ref), `w_j = ½`. Against one lag per decade this removes
//! the ±0.025-decade ripple; the step response follows the log law to within ≈0.03 of one
//! decade's increment on [t_ref, 10^(K−2)·t_ref] and within ≈0.1 up to 10^(K−1)·t_ref.
//!
//! Output `x = (1 − γ·S_ref)·y + γ·Σ w_j z_j`, `S_ref = Σ w_j (1 − exp(−t_ref/τ_j))`, so a step of
//! y to Y at t = 0 gives `x(t) = Y·[1 + γ·(S(t) − S_ref)]` and `x(t_ref) = Y` exactly. Each step
//! is the exact discretisation for y held at its end-of-interval value:
//! `z_j += (y − z_j)·α_j`, `α_j = 1 − exp(−Δt/τ_j)`. The inverse per interval is closed-form.

use super::{
    FIELD_CREEP, FIELD_CREEP_DECADES, FIELD_CREEP_TIME, HysteresisError, check_count, check_range,
};

/// The creep law: lag time constants (s), weights (dimensionless) and γ (per decade).
#[derive(Clone, Debug, PartialEq)]
pub struct CreepLaw {
    gamma: f64,
    direct: f64,
    time_constants_s: Vec<f64>,
    weights: Vec<f64>,
}

/// `α = 1 − exp(−Δt/τ)` without cancellation (dimensionless), Δt and τ in s.
#[inline]
fn alpha(dt_s: f64, tau_s: f64) -> f64 {
    -(-dt_s / tau_s).exp_m1()
}

impl CreepLaw {
    /// The law for `creep_per_decade` γ in [0, 0.05] (0 = off, no lags), `reference_time_s`
    /// t_ref in (0, 10] s and `decades` K in 1..=8 (2K lags).
    pub fn new(
        creep_per_decade: f64,
        reference_time_s: f64,
        decades: usize,
    ) -> Result<Self, HysteresisError> {
        check_range(
            FIELD_CREEP,
            creep_per_decade,
            0.0,
            false,
            0.05,
            "0 ≤ γ ≤ 0.05 per decade",
        )?;
        check_range(
            FIELD_CREEP_TIME,
            reference_time_s,
            0.0,
            true,
            10.0,
            "0 < t_ref ≤ 10 s",
        )?;
        check_count(FIELD_CREEP_DECADES, decades, 1, 8)?;
        if creep_per_decade == 0.0 {
            return Ok(Self {
                gamma: 0.0,
                direct: 1.0,
                time_constants_s: Vec::new(),
                weights: Vec::new(),
            });
        }
        let time_constants_s: Vec<f64> = (0..2 * decades)
            .map(|j| reference_time_s * 10f64.powf(j as f64 / 2.0))
            .collect();
        let weights = vec![0.5; time_constants_s.len()];
        let s_ref: f64 = time_constants_s
            .iter()
            .zip(&weights)
            .map(|(&tau, &w)| w * alpha(reference_time_s, tau))
            .sum();
        Ok(Self {
            gamma: creep_per_decade,
            direct: 1.0 - creep_per_decade * s_ref,
            time_constants_s,
            weights,
        })
    }

    /// Whether creep is off (γ = 0): the output is then exactly the input.
    pub fn is_off(&self) -> bool {
        self.weights.is_empty()
    }

    /// The lag time constants τ_j, s (empty when off).
    pub fn time_constants_s(&self) -> &[f64] {
        &self.time_constants_s
    }

    /// The instantaneous fraction `1 − γ·S_ref` of a step that appears at once (dimensionless).
    pub fn direct_fraction(&self) -> f64 {
        self.direct
    }

    /// The virgin lag states (all 0 V).
    pub fn virgin_state(&self) -> Vec<f64> {
        vec![0.0; self.weights.len()]
    }

    /// Output x (V) and rate ẋ (V/s) after an interval `dt_s` (s) ending with input `y` (V),
    /// rate `y_rate` (V/s), from lag states `z` (V) without changing them (bit-identical to
    /// [`CreepLaw::step`]). `ẋ = (1 − γS_ref)·ẏ + γ·Σ w_j (y − z_j)/τ_j` with the updated z_j.
    pub fn peek(&self, z: &[f64], dt_s: f64, y: f64, y_rate: f64) -> (f64, f64) {
        if self.is_off() {
            return (y, y_rate);
        }
        let (mut lagged, mut pull) = (0.0, 0.0);
        for ((&z, &tau), &w) in z.iter().zip(&self.time_constants_s).zip(&self.weights) {
            let zn = z + (y - z) * alpha(dt_s, tau);
            lagged += w * zn;
            pull += w * (y - zn) / tau;
        }
        (
            self.direct * y + self.gamma * lagged,
            self.direct * y_rate + self.gamma * pull,
        )
    }

    /// Commits an interval `dt_s` (s) ending with input `y` (V): advances the lags `z` (V),
    /// returns the output x (V).
    pub fn step(&self, z: &mut [f64], dt_s: f64, y: f64) -> f64 {
        if self.is_off() {
            return y;
        }
        let mut lagged = 0.0;
        for ((z, &tau), &w) in z.iter_mut().zip(&self.time_constants_s).zip(&self.weights) {
            *z += (y - *z) * alpha(dt_s, tau);
            lagged += w * *z;
        }
        self.direct * y + self.gamma * lagged
    }

    /// The input y (V) and its rate (V/s) that make the output `x` (V, rate `x_rate` V/s) at the
    /// end of an interval `dt_s` (s), from lag states `z` without changing them:
    /// `y = (x − γΣ w_j (1 − α_j) z_j) / (1 − γS_ref + γΣ w_j α_j)`.
    pub fn peek_inverse(&self, z: &[f64], dt_s: f64, x: f64, x_rate: f64) -> (f64, f64) {
        if self.is_off() {
            return (x, x_rate);
        }
        let y = self.invert(z, dt_s, x);
        let mut pull = 0.0;
        for ((&z, &tau), &w) in z.iter().zip(&self.time_constants_s).zip(&self.weights) {
            let zn = z + (y - z) * alpha(dt_s, tau);
            pull += w * (y - zn) / tau;
        }
        (y, (x_rate - self.gamma * pull) / self.direct)
    }

    /// Commits the interval for the output `x` (V): returns the input y (V) and advances the lags
    /// `z` (V) with it, as [`CreepLaw::step`] would.
    pub fn step_inverse(&self, z: &mut [f64], dt_s: f64, x: f64) -> f64 {
        if self.is_off() {
            return x;
        }
        let y = self.invert(z, dt_s, x);
        for (z, &tau) in z.iter_mut().zip(&self.time_constants_s) {
            *z += (y - *z) * alpha(dt_s, tau);
        }
        y
    }

    /// The closed-form inverse of one interval (V), shared by the two inverse paths.
    fn invert(&self, z: &[f64], dt_s: f64, x: f64) -> f64 {
        let (mut held, mut gain) = (0.0, 0.0);
        for ((&z, &tau), &w) in z.iter().zip(&self.time_constants_s).zip(&self.weights) {
            let a = alpha(dt_s, tau);
            held += w * (1.0 - a) * z;
            gain += w * a;
        }
        (x - self.gamma * held) / (self.direct + self.gamma * gain)
    }

    /// The unit step response `x(t)/Y = 1 + γ·(S(t) − S_ref)` (dimensionless) at `t_s` (s) after
    /// a step at t = 0 (1 for all t when off).
    pub fn step_response(&self, t_s: f64) -> f64 {
        let s: f64 = self
            .time_constants_s
            .iter()
            .zip(&self.weights)
            .map(|(&tau, &w)| w * alpha(t_s, tau))
            .sum();
        self.direct + self.gamma * s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_follows_log_law_per_decade() {
        let law = CreepLaw::new(0.015, 0.1, 5).expect("valid");
        assert_eq!(law.time_constants_s().len(), 10);
        assert!((law.step_response(0.1) - 1.0).abs() < 1e-15, "x(t_ref) = Y");
        for &t in &[0.1, 1.0, 10.0] {
            let inc = (law.step_response(10.0 * t) - law.step_response(t)) / 0.015;
            assert!((inc - 1.0).abs() < 0.05, "decade from {t} s: {inc}");
        }
        // Within 0.1 decade-increments of the log law over [t_ref, 10^(K−1) t_ref].
        for k in 0..=80 {
            let t = 0.1 * 10f64.powf(k as f64 / 20.0);
            let dev = (law.step_response(t) - 1.0) / 0.015 - (t / 0.1).log10();
            assert!(dev.abs() < 0.1, "t = {t}: {dev}");
        }
    }

    #[test]
    fn rate_is_the_time_derivative() {
        let law = CreepLaw::new(0.02, 0.1, 4).expect("valid");
        let mut z = law.virgin_state();
        law.step(&mut z, 0.0, 1.0);
        law.step(&mut z, 0.3, 1.0);
        let h = 1e-6;
        let fd = (law.step_response(0.5 + h) - law.step_response(0.5 - h)) / (2.0 * h);
        let (x, rate) = law.peek(&z, 0.2, 1.0, 0.0);
        assert!((x - law.step_response(0.5)).abs() < 1e-14);
        assert!((rate - fd).abs() < 1e-7 * fd && fd > 0.0, "{rate} vs {fd}");
        // A ramping input adds (1 − γ S_ref)·ẏ.
        let (_, ramp) = law.peek(&z, 0.2, 1.0, 3.0);
        assert!((ramp - rate - 3.0 * law.direct_fraction()).abs() < 1e-14);
    }

    #[test]
    fn stepping_is_exact_and_inverse_closes() {
        let law = CreepLaw::new(0.02, 0.1, 3).expect("valid");
        let mut z = law.virgin_state();
        let mut zi = law.virgin_state();
        let mut t = 0.0;
        law.step(&mut z, 0.0, 1.0);
        for k in 1..=100 {
            let dt = 0.01 * k as f64;
            t += dt;
            let x = law.step(&mut z, dt, 1.0);
            assert!(
                (x - law.step_response(t)).abs() < 1e-13,
                "held step is exact at {t}"
            );
        }
        let mut z = law.virgin_state();
        for k in 0..500 {
            let x_d = (k as f64 * 0.37).sin() * 400.0 + 200.0;
            let y = law.step_inverse(&mut zi, 0.003, x_d);
            let x = law.step(&mut z, 0.003, y);
            assert!((x - x_d).abs() < 1e-12 * 600.0, "{x} vs {x_d}");
            let (_, dx) = law.peek(&z, 0.0, y, 5.0);
            let (_, dy) = law.peek_inverse(&zi, 0.0, x, dx);
            assert!((dy - 5.0).abs() < 1e-9, "rates are consistent: {dy}");
        }
    }

    #[test]
    fn model_step_to_750_v_creeps_by_gamma_per_decade() {
        use super::super::{HysteresisModel, HysteresisParams};
        let p = HysteresisParams {
            creep_per_decade: 0.015,
            creep_decades: 5,
            ..HysteresisParams::default()
        };
        let model = HysteresisModel::new(&p).expect("valid");
        let mut s = model.initial_state();
        let x0 = model.advance(&mut s, 0.0, 750.0);
        assert!(x0 < 750.0, "only part of the step is instantaneous: {x0}");
        let x: Vec<f64> = (0..=80)
            .map(|j| model.advance(&mut s, 0.1 * 10f64.powf(j as f64 / 20.0), 750.0))
            .collect();
        assert!((x[0] - 750.0).abs() < 1e-9, "x(t_ref) = Y: {}", x[0]);
        assert!(
            x.windows(2).all(|w| w[1] > w[0]),
            "monotone on [t_ref, 10^4 t_ref]"
        );
        for (d, pair) in x
            .iter()
            .step_by(20)
            .collect::<Vec<_>>()
            .windows(2)
            .take(3)
            .enumerate()
        {
            let inc = pair[1] - pair[0];
            println!(
                "creep increment over decade {d} (from {} s): {inc:.6} V = {:.4} γY",
                0.1 * 10f64.powi(d as i32),
                inc / (0.015 * 750.0)
            );
            assert!(
                (inc / (0.015 * 750.0) - 1.0).abs() < 0.15,
                "decade {d}: {inc}"
            );
        }
    }

    #[test]
    fn off_is_identity() {
        let law = CreepLaw::new(0.0, 0.1, 5).expect("valid");
        assert!(law.is_off());
        let mut z = law.virgin_state();
        assert_eq!(law.step(&mut z, 0.5, 321.5), 321.5);
        assert_eq!(law.peek(&z, 0.5, -7.25, 3.5), (-7.25, 3.5));
        assert_eq!(law.step_inverse(&mut z, 0.5, 12.0), 12.0);
        assert!(CreepLaw::new(0.06, 0.1, 5).is_err());
        assert!(CreepLaw::new(0.01, 0.0, 5).is_err());
        assert!(CreepLaw::new(0.01, 0.1, 9).is_err());
    }
}
