//! A running simulation: the rapier world of the mechanism driven by an excitation, stepped at
//! a fixed time step, with its state, energies and recorded time series.

use glam::DVec2;

use super::build::build;
use super::damping::{BearingFriction, FrictionStep, MassProportional, SpringMemory};
use super::energy::{DofState, EnergyLedger};
pub use super::error::SimError;
use super::integrator::Integrator;
use super::layout::Layout;
use super::mechanism::{Mechanism, SpringDof, WorldSettings};
pub use super::options::SimOptions;
use super::piezo_drive::PiezoDrive;
use super::rapier_util::joint_state;
use super::recorder::Recorder;
use super::statics::Statics;
use crate::excitation::Excitation;
use crate::model::{CellFidelity, Derived, Preset};

mod command;
mod energy;
mod extra_damping;
mod pose;
mod recording;

/// The simulation of one preset with one excitation.
#[derive(Clone)]
pub struct Simulation {
    preset: Preset,
    layout: Layout,
    derived: Derived,
    options: SimOptions,
    drive: PiezoDrive,
    mech: Mechanism,
    time_s: f64,
    steps: u64,
    ledger: EnergyLedger,
    initial_mechanical_j: f64,
    initial_gravitational_j: f64,
    /// Stroke-equivalent voltage the state at t = 0 rests at (the thermal strain's at 0 V, or
    /// what the drive gave the voltage a settle held, hysteresis and all), V.
    rest_effective_v: f64,
    equilibrium_flap_angle_rad: f64,
    energy_scale_j: f64,
    dofs: Vec<DofState>,
    recorder: Recorder,
    record_every: u64,
    /// The multibodies' links are where the last `step` left them: nothing here moves a joint
    /// coordinate between steps (the drive changes only springs and dampers), so the next step
    /// may skip rapier's forward kinematics at its start (bit-identical, ~10 % of a step).
    kinematics_current: bool,
    /// The Maxwell branches of each spring (empty when no layer has any).
    memory: Vec<Option<SpringMemory>>,
    /// Each spring's exciter stroke change over the step being taken, m (with `memory`).
    stroke_changes: Vec<f64>,
    /// The effective voltage the Maxwell branches last saw, V: the rest's at the start, so that a
    /// signal that starts elsewhere (a step) strains them over the first step.
    branch_voltage_v: f64,
    /// Rayleigh's mass-proportional forces (α > 0).
    mass_damping: Option<MassProportional>,
    /// Coulomb friction in the bearing (T_f > 0), with what it set for the step being taken.
    friction: Option<(BearingFriction, FrictionStep)>,
}

impl Simulation {
    /// Builds the world of a validated preset at its static equilibrium (0 V, gravity,
    /// counterweight) with the preset's excitation.
    pub fn new(preset: &Preset) -> Result<Self, SimError> {
        Self::with_options(preset, SimOptions::from_preset(preset))
    }

    /// As [`Simulation::new`] with explicit numerical options.
    pub fn with_options(preset: &Preset, options: SimOptions) -> Result<Self, SimError> {
        options.validate().map_err(SimError::InvalidOptions)?;
        Self::build(preset, options)
    }

    /// As [`Simulation::with_options`] for an error estimate's companion, whose step may
    /// reach [`crate::sim::options::MAX_COMPANION_STEP_S`].
    pub fn companion_with_options(preset: &Preset, options: SimOptions) -> Result<Self, SimError> {
        options
            .validate_companion()
            .map_err(SimError::InvalidOptions)?;
        Self::build(preset, options)
    }

    fn build(preset: &Preset, options: SimOptions) -> Result<Self, SimError> {
        let layout = Layout::new(preset);
        let gap = layout.rest_gap_m();
        if gap.is_nan() || gap >= 5e-4 {
            return Err(SimError::Geometry { gap_mm: gap * 1e3 });
        }
        let derived = Derived::new(preset);
        let statics = Statics::new(&layout, derived.layer_offset_m, 0.0);
        let rest = statics.rest_configuration();
        let settings = WorldSettings {
            dt_s: options.time_step_s,
            pgs_iterations: options.pgs_iterations,
        };
        let (config, relax) = match options.fidelity {
            CellFidelity::Condensed => (statics.solve(&rest)?, false),
            // The full cell is built unstressed and relaxed to its own equilibrium.
            CellFidelity::Full => (rest, true),
        };
        let mech = build(preset, &layout, &config, options.fidelity, settings)
            .ok_or_else(|| SimError::Internal("invalid multibody topology".into()))?;
        let drive = PiezoDrive::new(preset, Excitation::from_params(&preset.excitation))
            .map_err(|e| SimError::Hysteresis(e.to_string()))?;
        let record_every =
            ((preset.simulation.output_interval_s / options.time_step_s).round() as u64).max(1);
        let rest_effective_v = drive.held_equivalent_v(0.0);
        let mut sim = Self {
            preset: preset.clone(),
            layout,
            derived,
            options,
            drive,
            mech,
            time_s: 0.0,
            steps: 0,
            ledger: EnergyLedger::default(),
            initial_mechanical_j: 0.0,
            initial_gravitational_j: 0.0,
            rest_effective_v,
            equilibrium_flap_angle_rad: 0.0,
            energy_scale_j: 0.0,
            dofs: Vec::new(),
            recorder: Recorder::default(),
            record_every,
            kinematics_current: false,
            memory: Vec::new(),
            stroke_changes: Vec::new(),
            branch_voltage_v: 0.0,
            mass_damping: None,
            friction: None,
        };
        sim.attach_extra_damping();
        sim.configure_passive_springs()?;
        if relax {
            sim.relax_to_equilibrium()?;
        }
        sim.start();
        // A move between two voltages starts at rest at the first one.
        let start_v = sim.drive.excitation().start_voltage_v();
        if start_v != 0.0 {
            let signal = sim.drive.excitation().clone();
            sim.settle_at(start_v)?;
            sim.drive.set_excitation(signal);
            sim.start();
        }
        Ok(sim)
    }

    /// Zero time, ledgers and recorder at the current (equilibrium) state.
    fn start(&mut self) {
        self.restart_extra_damping();
        self.time_s = 0.0;
        self.steps = 0;
        self.ledger = EnergyLedger::default();
        self.dofs = self.read_dofs();
        self.initial_gravitational_j = self.gravitational_energy_j();
        self.initial_mechanical_j = 0.0;
        let e = self.energies();
        // The state rests at `rest_effective_v`; a signal that starts elsewhere (a step) pulls
        // the layers at once: that jump is the exciters' work, not initial energy.
        let jump_j = e.elastic_j - self.elastic_energy_j(self.rest_effective_v);
        self.initial_mechanical_j = e.kinetic_j + e.elastic_j - jump_j + e.gravitational_j;
        self.ledger.exciter_work_j = jump_j;
        self.equilibrium_flap_angle_rad = self.flap_angle_rad();
        self.energy_scale_j = self.energy_scale_j();
        self.recorder = Recorder::new(self.column_names());
        let row = self.sample_row();
        self.recorder.push(row);
    }

    /// Sets stiffness, rest and damping of every spring for the current options (the active
    /// ones are refreshed every step), the MFCs pulled by their thermal strain alone.
    fn configure_passive_springs(&mut self) -> Result<(), SimError> {
        let held = self.drive.held_equivalent_v(0.0);
        for i in 0..self.mech.springs.len() {
            let s = self.mech.springs[i].clone();
            let x3 = s.traction.map_or(0.0, |t| t.stroke_per_volt_m_per_v * held);
            self.apply_spring(&s, x3, 0.0)?;
        }
        Ok(())
    }

    fn integrator(&self) -> Integrator {
        Integrator {
            dt_s: self.options.time_step_s,
            beta: self.options.damping_compensation,
            gamma: self.options.damping_centering,
        }
    }

    fn apply_spring(&mut self, s: &SpringDof, x3: f64, x3_rate: f64) -> Result<(), SimError> {
        let integrator = self.integrator();
        integrator.set(
            &mut self.mech.world,
            s,
            x3,
            x3_rate,
            integrator.centering(s),
        )
    }

    /// Holds `voltage_v` (the excitation becomes that held step), lets the mechanism settle with
    /// extra bearing damping until it is at rest, and restarts time at zero there: the static
    /// equilibrium of the built multibody model itself. Returns the flap angle, rad.
    pub fn settle_at(&mut self, voltage_v: f64) -> Result<f64, SimError> {
        self.drive.set_excitation(Excitation {
            waveform: crate::model::Waveform::Step,
            voltage_amplitude_v: voltage_v,
            step_from_v: voltage_v,
            shaped_by: None,
            ..self.drive.excitation().clone()
        });
        // The MFC's memory starts from the virgin state, raised to the held voltage; the
        // springs rest at the stroke that memory gives it (the voltage itself without one).
        self.drive.reset();
        self.drive.commit(0.0);
        let held = self.drive.effective_v(0.0);
        for i in 0..self.mech.springs.len() {
            let s = self.mech.springs[i].clone();
            let x3 = s.traction.map_or(0.0, |t| t.stroke_per_volt_m_per_v * held);
            self.apply_spring(&s, x3, 0.0)?;
        }
        self.relax_to_equilibrium()?;
        self.rest_effective_v = held;
        self.start();
        Ok(self.flap_angle_rad())
    }

    /// Runs with extra bearing damping (critical for the flap mode) until the mechanism is at rest.
    fn relax_to_equilibrium(&mut self) -> Result<(), SimError> {
        let inertia = self.layout.flap_mass.inertia_about(DVec2::ZERO);
        // Critical damping of the flap mode (its start value; 0.75 Hz if the modes fail).
        let f0 = super::modes::ModalAnalysis::at_voltage(&self.preset, 0.0)
            .map_or(0.75, |m| m.flap_mode().natural_frequency_hz);
        let relax_damping = 2.0 * inertia * std::f64::consts::TAU * f0;
        super::relax::relax_to_equilibrium(&mut self.mech, self.options.time_step_s, relax_damping)
    }

    fn read_dofs(&self) -> Vec<DofState> {
        self.mech
            .springs
            .iter()
            .map(|s| {
                let (q, v) = joint_state(&self.mech.world, s.joint, s.dof).unwrap_or((0.0, 0.0));
                DofState {
                    q: q + s.coord_at_zero,
                    v,
                }
            })
            .collect()
    }

    /// Advances one time step.
    pub fn step(&mut self) -> Result<(), SimError> {
        let dt = self.options.time_step_s;
        let t = self.time_s;
        let integrator = self.integrator();
        self.account_command_jump(t, dt);
        if self.memory.is_empty() {
            for s in self.mech.springs.iter().filter(|s| s.traction.is_some()) {
                integrator.drive(&mut self.mech.world, s, &self.drive, t)?;
            }
        } else {
            self.drive_with_memory(&integrator, t)?;
        }
        self.apply_extra_damping()?;
        if self.kinematics_current {
            self.mech.world.step_with_unchanged_kinematics();
        } else {
            self.mech.world.step();
            self.kinematics_current = true;
        }
        self.time_s = t + dt;
        self.steps += 1;
        let before = std::mem::take(&mut self.dofs);
        self.dofs = self.read_dofs();
        // The exciter's work over the step is evaluated from the drive's state at its start,
        // before the hysteresis commits the step's end.
        self.account_energy(&before, t, dt);
        self.account_extra_damping(&before, dt);
        self.drive.commit(self.time_s);
        self.check_divergence()?;
        if self.steps.is_multiple_of(self.record_every) {
            let row = self.sample_row();
            self.recorder.push(row);
        }
        Ok(())
    }

    /// Steps until `t_s` (at least one step if `t_s` is ahead).
    pub fn run_until(&mut self, t_s: f64) -> Result<(), SimError> {
        let dt = self.options.time_step_s;
        while self.time_s + 0.5 * dt < t_s {
            self.step()?;
        }
        Ok(())
    }

    fn check_divergence(&self) -> Result<(), SimError> {
        let phi = self.flap_angle_rad();
        let ke = self.kinetic_energy_j();
        // Relative to the mechanism's own energy scale and to what the exciters put in.
        let limit = 100.0 * (self.energy_scale_j + self.ledger.exciter_work_j.abs());
        let reason = if !phi.is_finite() || !ke.is_finite() {
            Some("non-finite state".to_string())
        } else if ke > limit {
            Some(format!(
                "kinetic energy {ke:.3e} J, more than 100 × the mechanism's energy scale"
            ))
        } else {
            None
        };
        match reason {
            Some(reason) => Err(SimError::Diverged {
                time_s: self.time_s,
                reason,
                suggested_dt_s: 0.25 * self.options.time_step_s,
            }),
            None => Ok(()),
        }
    }

    /// Range (min, max) of the compensation β and centring γ the joints actually run with.
    pub fn effective_scheme(&self) -> ((f64, f64), (f64, f64)) {
        let i = self.integrator();
        let fold = |f: &dyn Fn(&SpringDof) -> f64| {
            self.mech
                .springs
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                })
        };
        (fold(&|s| i.compensation(s)), fold(&|s| i.centering(s)))
    }

    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Time step, s.
    pub fn time_step_s(&self) -> f64 {
        self.options.time_step_s
    }

    /// Numerical options.
    pub fn options(&self) -> &SimOptions {
        &self.options
    }

    /// The preset simulated.
    pub fn preset(&self) -> &Preset {
        &self.preset
    }

    /// The planar layout.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Derived parameters.
    pub fn derived(&self) -> &Derived {
        &self.derived
    }

    /// Flap angle of the static equilibrium the run started from, rad.
    pub fn equilibrium_flap_angle_rad(&self) -> f64 {
        self.equilibrium_flap_angle_rad
    }

    /// The recorded time series.
    pub fn recorder(&self) -> &Recorder {
        &self.recorder
    }

    /// Ends the run, giving up its recorded time series.
    pub fn into_recorder(self) -> Recorder {
        self.recorder
    }

    /// Number of degrees of freedom of the multibody model.
    pub fn degrees_of_freedom(&self) -> usize {
        self.mech.springs.len() + self.mech.free_joints.len() + 1
    }

    /// Restarts from the initial equilibrium (rebuilds the world).
    pub fn reset(&mut self) -> Result<(), SimError> {
        let excitation = self.drive.excitation().clone();
        let mut fresh = Self::with_options(&self.preset, self.options)?;
        fresh.drive.set_excitation(excitation);
        *self = fresh;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both cell models keep their Coriolis forces explicit (`build`), not linearised into the
    /// acceleration matrix as rapier does by default.
    #[test]
    fn both_cell_models_keep_their_coriolis_forces_explicit() {
        for cells in ["condensed", "full"] {
            let preset = crate::model::load(None, &[format!("simulation.cells=\"{cells}\"")])
                .expect("the demonstrator");
            let sim = Simulation::with_options(&preset, SimOptions::from_preset(&preset))
                .expect("builds");
            assert!(
                !sim.mech.world.integration_parameters.implicit_coriolis,
                "{cells}"
            );
        }
    }
}
