//! What a layer's spring-damper does at a frequency: its complex stiffness relative to the
//! preset's modulus, k*(ω)/k = E′/E + i·E″/E, from the Maxwell branches and the viscous damper
//! of the chosen law (the grade's, or Rayleigh's β·k). Rayleigh's α acts on the masses, not on
//! the layers, and is not in it.

use num_complex::Complex64;

use super::{complex_modulus_ratio, layer_springs};
use crate::model::{Derived, Preset};

/// The layers' complex stiffness at one frequency, each relative to the preset's modulus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerResponse {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// CFC torsion spring of an active cell: k*/k_θ (re: storage, im: loss).
    pub passive: Complex64,
    /// MFC traction spring: k*/k_l.
    pub active: Complex64,
}

impl LayerResponse {
    /// The CFC layer's loss factor E″/E′ at this frequency.
    pub fn passive_loss_factor(&self) -> f64 {
        self.passive.im / self.passive.re
    }

    /// The MFC layer's loss factor E″/E′ at this frequency.
    pub fn active_loss_factor(&self) -> f64 {
        self.active.im / self.active.re
    }
}

/// The layers of `preset` (a validated one) at `frequency_hz`: the first active cell's springs
/// and dampers, the branches of [`layer_springs`].
pub fn layer_response(preset: &Preset, frequency_hz: f64) -> LayerResponse {
    let omega = std::f64::consts::TAU * frequency_hz;
    let derived = Derived::new(preset);
    let springs = layer_springs(preset);
    let (passive_viscous, active_viscous) = derived.first_active().map_or((0.0, 0.0), |el| {
        let ratio = |d: f64, k: f64| if k > 0.0 { d / k } else { 0.0 };
        (
            ratio(
                el.torsion_damping_n_m_s_per_rad,
                el.torsion_stiffness_n_m_per_rad,
            ),
            ratio(el.traction_damping_n_s_per_m, el.traction_stiffness_n_per_m),
        )
    });
    let relaxed = springs.relaxed_ratio;
    let with = |branches: &[super::MaxwellBranch], viscous: f64| {
        relaxed * (complex_modulus_ratio(branches, omega) + Complex64::new(0.0, omega * viscous))
    };
    LayerResponse {
        frequency_hz,
        passive: with(&springs.passive, passive_viscous),
        active: with(&springs.active, active_viscous),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::DampingModel;

    #[test]
    fn the_paper_s_grade_is_a_loss_growing_with_frequency_and_a_loss_factor_is_flat() {
        let plain = Preset::demonstrator();
        let (a, b) = (layer_response(&plain, 0.5), layer_response(&plain, 5.0));
        assert_eq!(a.passive.re, 1.0);
        assert!((b.passive_loss_factor() / a.passive_loss_factor() - 10.0).abs() < 1e-9);
        let mut loss = plain.clone();
        loss.damping.model = DampingModel::LossFactor;
        loss.damping.loss_factor = 0.05;
        for f in [0.2, 1.0, 10.0] {
            let r = layer_response(&loss, f);
            assert!(
                (r.passive_loss_factor() / 0.05 - 1.0).abs() < 0.05,
                "{f}: {r:?}"
            );
            assert!(
                (r.active_loss_factor() / 0.05 - 1.0).abs() < 0.05,
                "{f}: {r:?}"
            );
        }
    }
}
