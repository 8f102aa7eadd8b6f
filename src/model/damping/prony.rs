//! A Prony series (generalised Maxwell model): E(ω) = E∞·(1 + Σ gᵢ·iωτᵢ/(1 + iωτᵢ)), each
//! branch a spring gᵢ·E∞ in series with a damper of relaxation time τᵢ.

use num_complex::Complex64;

/// One Maxwell branch relative to its layer's relaxed stiffness.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct MaxwellBranch {
    /// The branch's spring gᵢ = Eᵢ/E∞ (dimensionless).
    pub relative_modulus: f64,
    /// Its relaxation time τᵢ, s.
    pub time_s: f64,
}

impl MaxwellBranch {
    /// The branches of a series given as two equally long lists (a validated preset's).
    pub fn series(moduli: &[f64], times_s: &[f64]) -> Vec<Self> {
        moduli
            .iter()
            .zip(times_s)
            .map(|(&relative_modulus, &time_s)| Self {
                relative_modulus,
                time_s,
            })
            .collect()
    }
}

/// E(ω)/E∞ of a series at angular frequency `omega` (rad/s): storage (re) and loss (im).
pub fn complex_modulus_ratio(branches: &[MaxwellBranch], omega: f64) -> Complex64 {
    branches.iter().fold(Complex64::new(1.0, 0.0), |acc, b| {
        let iwt = Complex64::new(0.0, omega * b.time_s);
        acc + b.relative_modulus * iwt / (1.0 + iwt)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_branch_has_its_loss_peak_at_one_over_tau() {
        let b = [MaxwellBranch {
            relative_modulus: 0.4,
            time_s: 0.02,
        }];
        let peak = complex_modulus_ratio(&b, 1.0 / 0.02);
        assert!((peak.re - 1.2).abs() < 1e-12 && (peak.im - 0.2).abs() < 1e-12);
        assert!((complex_modulus_ratio(&b, 1e-9).re - 1.0).abs() < 1e-9);
        assert!((complex_modulus_ratio(&b, 1e9).re - 1.4).abs() < 1e-9);
    }
}
