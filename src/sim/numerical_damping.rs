//! How much of the damping a run shows is numerical: the flap mode's damping ratio identified
//! from a short free decay of the rapier model at the run's time step, against the same at a
//! finer step. With the shipped scheme it is tiny; with rapier's backward-Euler
//! springs (β = 0) or a joint whose damping cannot carry the explicit stiffness it is not.

use super::error::SimError;
use super::modes::ModalAnalysis;
use super::options::SimOptions;
use super::simulation::Simulation;
use crate::analysis::identify_free_decay;
use crate::excitation::Excitation;
use crate::model::{CellFidelity, Preset, Waveform};

/// The flap mode's damping at two time steps.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct NumericalDamping {
    /// Time step of the run, s.
    pub time_step_s: f64,
    /// The finer reference step, s.
    pub reference_step_s: f64,
    /// ζ identified at the run's step.
    pub zeta_at_step: f64,
    /// ζ identified at the reference step.
    pub zeta_reference: f64,
    /// Damped frequency identified at the reference step, Hz.
    pub frequency_hz: f64,
}

impl NumericalDamping {
    /// ζ_num = ζ(dt) − ζ(dt_ref): the damping the integration adds (negative: removes).
    pub fn numerical(&self) -> f64 {
        self.zeta_at_step - self.zeta_reference
    }

    /// ζ_num as a share of the physical ζ.
    pub fn share(&self) -> f64 {
        self.numerical() / self.zeta_reference.abs().max(1e-12)
    }
}

/// (ζ, f_d) of the free decay after a 2 V step from the 0-V equilibrium at `options`' step,
/// over three periods of the linearised flap mode.
fn identified(
    preset: &Preset,
    options: SimOptions,
    periods_s: f64,
) -> Result<(f64, f64), SimError> {
    let mut sim = Simulation::with_options(preset, options)?;
    sim.set_excitation(Excitation {
        waveform: Waveform::Step,
        voltage_amplitude_v: 2.0,
        ..sim.excitation().clone()
    });
    sim.run_until(3.0 * periods_s)?;
    let r = sim.recorder();
    let (t, y) = (
        r.series("t_s").unwrap_or_default(),
        r.series("flap_deg").unwrap_or_default(),
    );
    let fit = identify_free_decay(&t, &y)
        .map_err(|e| SimError::Internal(format!("no free decay to identify: {e}")))?;
    Ok((fit.damping_ratio, fit.damped_frequency_hz))
}

/// Measures the numerical damping of the flap mode for `preset` run with `options`
/// (reference step: dt/4 for the condensed model, dt/2 for the full cell; the shipped scheme is
/// second order, so the reference's own error is a sixteenth or a quarter of the run's).
pub fn measure(preset: &Preset, options: SimOptions) -> Result<NumericalDamping, SimError> {
    let period = ModalAnalysis::at_voltage(preset, 0.0).map_or(1.0 / 0.75, |m| {
        1.0 / m.flap_mode().damped_frequency_hz.max(0.05)
    });
    let factor = match options.fidelity {
        CellFidelity::Condensed => 4.0,
        CellFidelity::Full => 2.0,
    };
    // Record densely enough for the identification at either step.
    let mut p = preset.clone();
    p.simulation.output_interval_s = options.time_step_s.max(1e-3);
    let (zeta_at_step, _) = identified(&p, options, period)?;
    let fine = SimOptions {
        time_step_s: options.time_step_s / factor,
        ..options
    };
    let (zeta_reference, frequency_hz) = identified(&p, fine, period)?;
    Ok(NumericalDamping {
        time_step_s: options.time_step_s,
        reference_step_s: fine.time_step_s,
        zeta_at_step,
        zeta_reference,
        frequency_hz,
    })
}
