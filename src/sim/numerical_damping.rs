//! How much of the damping a run shows is numerical. Two meters:
//!
//! - [`discrete_map`] (the default for the condensed model, microseconds): the integration
//!   scheme's one-step amplification matrix applied to the linearised mechanism at 0 V; its
//!   eigenvalues z give the discrete poles s = ln z / dt, whose flap-mode damping ratio is
//!   compared with the continuous pole's.
//! - [`measure_free_decay`]: the flap mode's damping ratio identified from a short free decay
//!   of the rapier model at the run's time step, against the same at a finer step (also the only
//!   meter for the full-cell model, which has no linearisation).
//!
//! With the shipped scheme ζ_num is tiny; with rapier's backward-Euler springs (β = 0) or a
//! joint whose damping cannot carry the explicit stiffness it is not.

use super::error::SimError;
use super::modes::ModalAnalysis;
use super::options::SimOptions;
use super::simulation::Simulation;
use crate::analysis::identify_free_decay;
use crate::excitation::Excitation;
use crate::model::{CellFidelity, Preset, Waveform};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// How a [`NumericalDamping`] was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MeterMethod {
    /// Eigenvalues of the scheme's one-step map on the linearised mechanism, against the
    /// continuous poles (reference step 0).
    DiscreteMap,
    /// Free decays of the rapier model identified at the run's step and at a finer one.
    FreeDecay,
}

/// The flap mode's damping at the run's time step and at a reference (finer, or continuous).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct NumericalDamping {
    /// How it was measured.
    pub method: MeterMethod,
    /// Time step of the run, s.
    pub time_step_s: f64,
    /// The finer reference step, s (0 = the continuous system).
    pub reference_step_s: f64,
    /// ζ identified at the run's step.
    pub zeta_at_step: f64,
    /// ζ at the reference step (the continuous ζ for [`MeterMethod::DiscreteMap`]).
    pub zeta_reference: f64,
    /// Damped frequency at the reference step, Hz.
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

/// (ζ, f_d) of the free decay after a 2 V step from the equilibrium the run starts at (0 V,
/// or a move's start voltage) at `options`' step,
/// over three periods of the linearised flap mode.
fn identified(
    preset: &Preset,
    options: SimOptions,
    periods_s: f64,
) -> Result<(f64, f64), SimError> {
    let mut sim = Simulation::with_options(preset, options)?;
    sim.set_excitation(Excitation {
        waveform: Waveform::Step,
        voltage_amplitude_v: sim.excitation().start_voltage_v() + 2.0,
        shaped_by: None,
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

/// The numerical damping of the flap mode for `preset` run with `options`: the discrete-map
/// meter for the condensed model, the free-decay meter for the full cell.
pub fn measure(preset: &Preset, options: SimOptions) -> Result<NumericalDamping, SimError> {
    match options.fidelity {
        CellFidelity::Condensed => discrete_map(preset, options),
        CellFidelity::Full => measure_free_decay(preset, options),
    }
}

/// Damping ratio of a pole s (1/s).
fn pole_zeta(s: Complex64) -> f64 {
    -s.re / s.norm().max(1e-300)
}

/// The scheme's one-step map for the condensed mechanism linearised at 0 V, in the independent
/// coordinates y (q = N·y) and rates w: state (y, w) → (y⁺, w⁺). Exactly what
/// [`super::integrator::Integrator`] makes rapier do: every joint spring K_j implicit
/// (K_j·(q + dt·v⁺)), its damper C_j − β_j·K_j·dt on v⁺, an armature −γ_j·C_j·dt/2, the
/// bearing's damper on v⁺, gravity and the closure's geometric stiffness explicit, pin A
/// enforced on v⁺; q⁺ = q + dt·v⁺.
pub fn one_step_map(
    linear: &super::linearize::LinearModel,
    options: SimOptions,
) -> Option<DMatrix<f64>> {
    let dt = options.time_step_s;
    let integrator = super::integrator::Integrator {
        dt_s: dt,
        beta: options.damping_compensation,
        gamma: options.damping_centering,
    };
    let dim = linear.mass.nrows();
    let e = linear.layer_offset_m;
    // Joint springs (implicit part), dampers and armatures on the planar coordinates' diagonal.
    let mut implicit = DMatrix::<f64>::zeros(dim, dim);
    let mut inertia = linear.mass.clone();
    implicit[(0, 0)] = dt * linear.damping[(0, 0)];
    let chains = [&linear.layout.frame_chain, &linear.layout.flap_chain];
    let mut index = 1;
    for chain in chains {
        for el in &chain.elements {
            // The same K, C as the rapier joint (SpringDof::stiffness/damping); the built
            // mechanism's apparent inertias are 0 (see condensed_cell.rs).
            let (k, c) = if el.active {
                (
                    el.condensed_stiffness_n_m_per_rad(e),
                    el.condensed_damping_n_m_s_per_rad(e),
                )
            } else {
                (
                    0.5 * el.torsion_stiffness_n_m_per_rad,
                    0.5 * el.torsion_damping_n_m_s_per_rad,
                )
            };
            let beta = integrator.compensation_of(k, c);
            let gamma = integrator.centering_of(k, c, 0.0);
            let d = c - beta * k * dt;
            implicit[(index, index)] = dt * d + dt * dt * k;
            inertia[(index, index)] -= 0.5 * gamma * c * dt;
            index += 1;
        }
    }
    if index != dim {
        return None;
    }
    let n = &linear.basis;
    let nt = n.transpose();
    let g = &nt * &inertia * n;
    let h = &g + &nt * &implicit * n;
    let kr = &linear.reduced_stiffness;
    let h_lu = h.lu();
    let hg = h_lu.solve(&g)?;
    let hk = h_lu.solve(kr)?;
    let m = n.ncols();
    let mut phi = DMatrix::<f64>::zeros(2 * m, 2 * m);
    // w⁺ = H⁻¹·(G·w − dt·K·y); y⁺ = y + dt·w⁺.
    let dw_dy = -dt * &hk;
    let y_y = DMatrix::<f64>::identity(m, m) + dt * &dw_dy;
    let y_w = dt * &hg;
    phi.view_mut((0, 0), (m, m)).copy_from(&y_y);
    phi.view_mut((0, m), (m, m)).copy_from(&y_w);
    phi.view_mut((m, 0), (m, m)).copy_from(&dw_dy);
    phi.view_mut((m, m), (m, m)).copy_from(&hg);
    Some(phi)
}

/// The flap mode's pole of the scheme at `options`' step (s = ln z / dt of the one-step map's
/// eigenvalue nearest the continuous flap pole `continuous`), 1/s.
fn discrete_flap_pole(
    linear: &super::linearize::LinearModel,
    options: SimOptions,
    continuous: Complex64,
) -> Option<Complex64> {
    let phi = one_step_map(linear, options)?;
    let dt = options.time_step_s;
    phi.complex_eigenvalues()
        .iter()
        .filter(|z| z.norm() > 0.0 && z.im > 0.0)
        .map(|z| z.ln() / dt)
        .min_by(|a, b| (a - continuous).norm().total_cmp(&(b - continuous).norm()))
}

/// The damping of `preset` that [`one_step_map`] does not model, if any: the Maxwell
/// branches' internal forces, Rayleigh's explicit mass-proportional forces, bearing friction.
fn outside_the_map(preset: &Preset) -> Option<&'static str> {
    let derived = crate::model::Derived::new(preset);
    if !derived.passive_branches.is_empty() || !derived.active_branches.is_empty() {
        Some("the layers' Maxwell branches (viscoelastic layers or the loss factor)")
    } else if derived.mass_damping_per_s > 0.0 {
        Some("Rayleigh's mass-proportional forces")
    } else if preset.damping.bearing_friction_n_m > 0.0 {
        Some("bearing friction")
    } else {
        None
    }
}

/// Discrete-map meter: ζ of the flap mode's pole of the scheme's one-step map at the run's step
/// against the continuous system's (condensed model linearised at 0 V). Exact for the linear
/// model, microseconds, any dt.
pub fn discrete_map(preset: &Preset, options: SimOptions) -> Result<NumericalDamping, SimError> {
    if let Some(what) = outside_the_map(preset) {
        return Err(SimError::OutsideOneStepMap(what));
    }
    let modal = ModalAnalysis::at_voltage(preset, 0.0)?;
    discrete_map_of(&modal, options)
}

/// [`discrete_map`] for an existing modal analysis at 0 V.
pub fn discrete_map_of(
    modal: &ModalAnalysis,
    options: SimOptions,
) -> Result<NumericalDamping, SimError> {
    let mode = modal.flap_mode();
    let tau = std::f64::consts::TAU;
    let wn = tau * mode.natural_frequency_hz;
    let continuous = Complex64::new(-mode.damping_ratio * wn, tau * mode.damped_frequency_hz);
    let pole = discrete_flap_pole(&modal.linear, options, continuous).ok_or_else(|| {
        SimError::Internal("the scheme's one-step map has no oscillating flap pole".into())
    })?;
    Ok(NumericalDamping {
        method: MeterMethod::DiscreteMap,
        time_step_s: options.time_step_s,
        reference_step_s: 0.0,
        zeta_at_step: pole_zeta(pole),
        zeta_reference: mode.damping_ratio,
        frequency_hz: mode.damped_frequency_hz,
    })
}

/// Free-decay meter: measures the numerical damping of the flap mode for `preset` run with
/// `options` from two free decays of the rapier model (reference step: dt/4 for the condensed model, dt/2 for the full cell; the shipped scheme is
/// second order, so the reference's own error is a sixteenth or a quarter of the run's).
pub fn measure_free_decay(
    preset: &Preset,
    options: SimOptions,
) -> Result<NumericalDamping, SimError> {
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
        method: MeterMethod::FreeDecay,
        time_step_s: options.time_step_s,
        reference_step_s: fine.time_step_s,
        zeta_at_step,
        zeta_reference,
        frequency_hz,
    })
}
