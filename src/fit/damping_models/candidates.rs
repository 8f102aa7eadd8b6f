//! The damping laws a recording is compared against, each with the preset keys that switch it
//! on and the keys a fit frees, started from the damping the base preset's flap mode has.

use super::super::spec::{FitError, FreeKey};
use crate::model::{Override, Preset};
use crate::sim::ModalAnalysis;

crate::named_enum! {
    /// A damping law compared by `fit --damping-model`.
    pub enum Candidate ("damping model") {
        /// The paper's viscous grade (Eq. 3, 6): the CFC grade D_p freed.
        Viscous = "viscous",
        /// Rayleigh: α (mass) and β (stiffness) freed, the grades' dampers replaced.
        Rayleigh = "rayleigh",
        /// A constant loss factor η over its band (0.1–20 Hz unless the preset says otherwise).
        LossFactor = "loss-factor",
        /// The viscous grade with Coulomb friction in the flap bearing: D_p and T_f freed.
        Friction = "friction",
    }
}

impl Candidate {
    /// The candidates a `--damping-model` text names: every one for `auto`, else the one law;
    /// an unknown name is the one-line reason with the names allowed.
    pub fn named(text: &str) -> Result<Vec<Candidate>, String> {
        if text == "auto" {
            return Ok(Self::ALL.to_vec());
        }
        text.parse::<Candidate>().map(|c| vec![c]).map_err(|_| {
            format!(
                "{text}: allowed auto, {}",
                Self::ALL
                    .iter()
                    .map(|c| c.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
    }

    /// The preset keys that switch the law on (the base preset's `[damping]` model replaced).
    pub fn overrides(self) -> Vec<Override> {
        let model = match self {
            Self::Viscous | Self::Friction => "viscous",
            Self::Rayleigh => "rayleigh",
            Self::LossFactor => "loss-factor",
        };
        let mut o = vec![Override::text("damping.model", model)];
        if self != Self::Friction {
            // Each law on its own: a base preset's friction would bias the others' fits.
            o.push(Override::float("damping.bearing_friction_n_m", 0.0));
        }
        o
    }
}

/// The keys `candidate` frees, started so that its flap-mode damping ratio equals the base
/// preset's (ζ₀ at ω₀, the flap mode at 0 V): Rayleigh α = ζ₀·ω₀ and β = ζ₀/ω₀ (each half of
/// ζ₀), η = 2ζ₀ (at most half its largest, 0.2), T_f from a tenth of the torque that stops a 1° swing in one cycle.
pub fn candidate_keys(preset: &Preset, candidate: Candidate) -> Result<Vec<FreeKey>, FitError> {
    let modal = ModalAnalysis::at_voltage(preset, 0.0)
        .map_err(|e| FitError::Failed(format!("the base preset's flap mode: {e}")))?;
    let mode = modal.flap_mode();
    let zeta = mode.damping_ratio.clamp(0.005, 0.9);
    let omega = std::f64::consts::TAU * mode.natural_frequency_hz;
    let key = |key: &str, start: f64, lower: f64, upper: f64| FreeKey {
        key: key.to_string(),
        lower,
        upper,
        start: start.clamp(lower * 1.01, upper * 0.99),
    };
    let grade = preset.actuator.passive_damping_grade;
    // A decade either side: a recording of another law may pull the grade far.
    let grade_key = if grade > 0.0 {
        key(
            "actuator.passive_damping_grade",
            grade,
            grade / 10.0,
            grade * 10.0,
        )
    } else {
        key("actuator.passive_damping_grade", 1e3, 1.0, 1e6)
    };
    Ok(match candidate {
        Candidate::Viscous => vec![grade_key],
        Candidate::Rayleigh => vec![
            key(
                "damping.rayleigh_mass_per_s",
                zeta * omega,
                1e-3,
                0.99 * crate::model::validate::MAX_RAYLEIGH_MASS_PER_S,
            ),
            key("damping.rayleigh_stiffness_s", zeta / omega, 1e-5, 0.99),
        ],
        Candidate::LossFactor => {
            let most = crate::model::validate::MAX_LOSS_FACTOR;
            // Within the bounds' middle: a start at a bound leaves the solver no slope.
            vec![key(
                "damping.loss_factor",
                (2.0 * zeta).min(0.5 * most),
                1e-3,
                0.99 * most,
            )]
        }
        Candidate::Friction => {
            // A swing of amplitude A loses 4·T_f/k per cycle: T_f = k·A/40 loses a tenth of 1°.
            let linear = &modal.linear;
            let shape: Vec<f64> = mode.shape.clone();
            let flap = shape.first().copied().unwrap_or(1.0);
            let m: f64 = (0..shape.len())
                .map(|i| {
                    (0..shape.len())
                        .map(|j| shape[i] * linear.mass[(i, j)] * shape[j])
                        .sum::<f64>()
                })
                .sum::<f64>()
                / (flap * flap).max(1e-12);
            let k = omega * omega * m;
            let friction = k * 1f64.to_radians() / 40.0;
            vec![
                grade_key,
                key(
                    "damping.bearing_friction_n_m",
                    friction,
                    friction * 1e-3,
                    0.099,
                ),
            ]
        }
    })
}
