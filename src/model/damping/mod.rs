//! Damping beyond the paper's viscous grade (its outlook, Sec. 8): a `[damping]` table that
//! picks the damping law of the layers — the paper's viscous grade (the default), Rayleigh
//! (α·mass + β·stiffness) or a constant loss factor η realised by a Prony series over a band —
//! with Coulomb friction in the flap bearing on top; and a `[viscoelastic]` table that gives
//! each layer a Prony series (generalised Maxwell), so that the cells stiffen and dissipate
//! with frequency and relax after a step.
//!
//! The preset's moduli stay the relaxed (static) ones, E∞, for viscoelastic layers; under the
//! loss-factor model they are the storage moduli in the band's middle. With both tables
//! absent, the static equilibrium, the start of every run and every output are the paper's
//! model bit for bit.

mod constant_loss;
mod prony;
mod response;
mod table;

pub use constant_loss::{ConstantLoss, constant_loss_series};
pub use prony::{MaxwellBranch, complex_modulus_ratio};
pub use response::{LayerResponse, layer_response};
pub use table::{DampingModel, DampingTable, ViscoelasticTable};

use super::params::Preset;

/// The layers' springs as the simulation builds them: the Maxwell branches of the passive
/// (CFC) and the active (MFC) layer, each relative to its layer's relaxed spring, and that
/// relaxed spring relative to the preset's modulus.
#[derive(Clone, Debug, PartialEq)]
pub struct LayerSprings {
    /// The CFC layer's branches.
    pub passive: Vec<MaxwellBranch>,
    /// The MFC layer's branches.
    pub active: Vec<MaxwellBranch>,
    /// E∞/E of both layers: 1 but under the loss-factor model, whose preset modulus is the
    /// storage modulus in its band's middle ([`ConstantLoss::relaxed_ratio`]).
    pub relaxed_ratio: f64,
}

impl Default for LayerSprings {
    /// Elastic layers at the preset's moduli.
    fn default() -> Self {
        Self {
            passive: Vec::new(),
            active: Vec::new(),
            relaxed_ratio: 1.0,
        }
    }
}

/// The layers' springs of `preset`: the `[viscoelastic]` table's branches (relative to the
/// preset's moduli, which are then the relaxed ones) and, under the loss-factor model, the
/// constant-loss series fitted over its band, with the relaxed springs softened so that the
/// storage modulus in the band's middle is the preset's.
pub fn layer_springs(preset: &Preset) -> LayerSprings {
    let v = &preset.viscoelastic;
    let mut passive = MaxwellBranch::series(&v.passive_moduli, &v.passive_times_s);
    let mut active = MaxwellBranch::series(&v.active_moduli, &v.active_times_s);
    let mut relaxed_ratio = 1.0;
    if preset.damping.model == DampingModel::LossFactor {
        let fit = constant_loss_series(&preset.damping);
        if !fit.branches.is_empty() {
            relaxed_ratio = fit.relaxed_ratio;
            // The table's branches keep their moduli against the softer relaxed spring.
            for b in passive.iter_mut().chain(active.iter_mut()) {
                b.relative_modulus /= relaxed_ratio;
            }
            passive.extend(fit.branches.iter().copied());
            active.extend(fit.branches);
        }
    }
    LayerSprings {
        passive,
        active,
        relaxed_ratio,
    }
}
