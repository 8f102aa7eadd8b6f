//! A running simulation: the rapier world of the mechanism driven by an excitation, stepped at
//! a fixed time step, with its state, energies and recorded time series.

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::build::{Link, Mechanism, SpringDof, WorldSettings, build};
use super::layout::Layout;
use super::piezo_drive::PiezoDrive;
use super::rapier_util::{joint_state, set_spring_damper};
use super::recorder::Recorder;
use super::statics::{Configuration, Statics, StaticsError};
use crate::excitation::Excitation;
use crate::model::{CellFidelity, Derived, Preset};

/// Shipped time step of the condensed model, s (see the accuracy table in the README).
pub const DEFAULT_DT_CONDENSED_S: f64 = 2.0e-3;
/// Shipped time step of the full-cell model, s.
pub const DEFAULT_DT_FULL_S: f64 = 1.0e-3;
/// Shipped damping compensation β: the dampers are set to C − β·K·dt, so that with β = 1 the
/// stiffness acts explicitly (no numerical damping) while the damping stays implicit.
pub const DEFAULT_DAMPING_COMPENSATION: f64 = 1.0;
/// Shipped damper centring γ (see [`Integrator`]).
pub const DEFAULT_DAMPING_CENTERING: f64 = 1.0;

/// Why a simulation could not be built or continued.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// No static equilibrium for the initial state.
    #[error(transparent)]
    Statics(#[from] StaticsError),
    /// The unstressed actuators do not meet at pin A.
    #[error(
        "geometry: the unstressed actuators miss each other at pin A by {gap_mm:.3} mm (allowed 0.5 mm); check [geometry]"
    )]
    Geometry {
        /// Gap, mm.
        gap_mm: f64,
    },
    /// The state became non-finite or its energy blew up.
    #[error("the simulation diverged at t = {time_s:.4} s ({reason}); try a smaller time step")]
    Diverged {
        /// Simulated time, s.
        time_s: f64,
        /// What was seen.
        reason: String,
    },
    /// The hysteresis model could not be built from the preset.
    #[error("hysteresis: {0}")]
    Hysteresis(String),
    /// A builder invariant failed (a defect, not the user's input).
    #[error("internal error while building the rapier world: {0}")]
    Internal(String),
}

/// Numerical options of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimOptions {
    /// Cell model.
    pub fidelity: CellFidelity,
    /// Time step, s.
    pub time_step_s: f64,
    /// Damping compensation β (0 = rapier's backward Euler springs, 1 = explicit stiffness).
    pub damping_compensation: f64,
    /// Damper centring γ (0 = implicit on the end-of-step velocity, 1 = trapezoidal).
    pub damping_centering: f64,
    /// PGS iterations for the loop closures.
    pub pgs_iterations: usize,
}

impl SimOptions {
    /// The options a preset's `[simulation]` table asks for, with the shipped defaults.
    pub fn from_preset(preset: &Preset) -> Self {
        let fidelity = preset.simulation.cells;
        let default_dt = match fidelity {
            CellFidelity::Condensed => DEFAULT_DT_CONDENSED_S,
            CellFidelity::Full => DEFAULT_DT_FULL_S,
        };
        // Never coarser than 20 steps per excitation period.
        let dt = preset
            .simulation
            .time_step_s
            .unwrap_or_else(|| default_dt.min(0.05 / preset.excitation.frequency_hz));
        Self {
            fidelity,
            time_step_s: dt,
            damping_compensation: DEFAULT_DAMPING_COMPENSATION,
            damping_centering: DEFAULT_DAMPING_CENTERING,
            pgs_iterations: 16,
        }
    }
}

/// How rapier's multibody integrator is used for the spring-dampers (all in one step of dt).
///
/// rapier integrates a joint spring K and damper d implicitly: M·Δv/dt = f − K·(q + dt·v⁺ − r) − d·v⁺,
/// then q⁺ = q + dt·v⁺. Setting the damper to d = C − β·K·dt removes β of the spring's implicit
/// velocity term (its numerical damping, ≈ ω·dt/2 per mode); β = 1 leaves the stiffness explicit
/// and the damping implicit, a symplectic-Euler (leapfrog) scheme for the elastic forces.
/// Its remaining first-order error is the damper acting on v⁺ (half a step late): an armature
/// of −γ·C·dt/2 turns that into the trapezoidal −C·(v + v⁺)/2 for γ = 1 (second order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integrator {
    /// Time step, s.
    pub dt_s: f64,
    /// Share β of the spring's implicit velocity term removed.
    pub beta: f64,
    /// Share γ of the damper centred by the armature correction.
    pub gamma: f64,
}

impl Integrator {
    /// Centring γ_j actually used on a spring-damper: the global γ, limited so that explicit
    /// stiffness stays stable (per DoF: dt²·K < 2·M + (1 − γ)·C·dt, with a safety factor 2).
    pub fn centering(&self, s: &SpringDof) -> f64 {
        let (k, c, h) = (s.stiffness(), s.damping(), self.dt_s);
        if c <= 0.0 {
            return 0.0;
        }
        let limit = 1.0 - 2.0 * (h * h * k - 2.0 * s.effective_inertia) / (c * h);
        self.gamma * limit.clamp(0.0, 1.0)
    }

    /// When in the step [t, t+dt] to evaluate the exciter for the spring and for the damper term
    /// of a spring-damper with centring `gamma`.
    pub fn drive_times(&self, t: f64, gamma: f64) -> (f64, f64) {
        let dt = self.dt_s;
        (
            t + (1.0 - self.beta) * dt,
            t + (1.0 - 0.5 * self.beta - 0.5 * gamma).max(0.0) * dt,
        )
    }

    /// Sets a spring-damper for the step starting at `t`: stiffness K, the rest shifted by the
    /// exciter's pull (K·r' = K·r + lever·(k_l·x3 + d_l·ẋ3)), the compensated damping and the
    /// centring armature.
    pub fn drive(
        &self,
        world: &mut PhysicsWorld,
        s: &SpringDof,
        input: &PiezoDrive,
        t: f64,
    ) -> Result<(), SimError> {
        let gamma = self.centering(s);
        let (t_spring, t_damper) = self.drive_times(t, gamma);
        let (x3, x3_rate) = s.traction.map_or((0.0, 0.0), |tr| {
            let g = tr.stroke_per_volt_m_per_v;
            (
                g * input.effective_v(t_spring),
                g * input.effective_and_rate(t_damper).1,
            )
        });
        self.set(world, s, x3, x3_rate, gamma)
    }

    /// Sets a spring-damper with the exciter at (x3, ẋ3).
    pub fn set(
        &self,
        world: &mut PhysicsWorld,
        s: &SpringDof,
        x3: f64,
        x3_rate: f64,
        gamma: f64,
    ) -> Result<(), SimError> {
        let k = s.stiffness();
        let c = s.damping();
        let (drive_k, drive_d) = s.traction.map_or((0.0, 0.0), |t| {
            (t.lever * t.stiffness_n_per_m, t.lever * t.damping_n_s_per_m)
        });
        let rest = if k > 0.0 {
            s.rest + (drive_k * x3 + drive_d * x3_rate) / k
        } else {
            s.rest
        };
        let damping = c - self.beta * k * self.dt_s;
        let armature = -0.5 * gamma * c * self.dt_s;
        set_spring_damper(
            world,
            s.joint,
            s.dof,
            k,
            rest - s.coord_at_zero,
            damping,
            armature,
        )
        .ok_or_else(|| SimError::Internal("stale joint handle".into()))
    }
}

/// Numerical damping ratio the integrator adds to a mode of `frequency_hz`: the share 1 − β of
/// the springs' backward-Euler velocity term gives ζ_num ≈ (1 − β)·ω·dt/2.
pub fn numerical_damping_ratio(options: &SimOptions, frequency_hz: f64) -> f64 {
    (1.0 - options.damping_compensation).max(0.0)
        * std::f64::consts::TAU
        * frequency_hz
        * options.time_step_s
        / 2.0
}

/// Running totals for the energy balance, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyLedger {
    /// Work done by the exciters (linear motors) on the active layers.
    pub exciter_work_j: f64,
    /// Energy dissipated in all dampers.
    pub dissipated_j: f64,
}

/// Energies of the current state, J (gravitational relative to the initial state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies {
    /// Kinetic energy of all links.
    pub kinetic_j: f64,
    /// Elastic energy of the torsion and traction springs.
    pub elastic_j: f64,
    /// Gravitational potential energy relative to t = 0.
    pub gravitational_j: f64,
    /// Dissipated so far.
    pub dissipated_j: f64,
    /// Exciter work so far.
    pub exciter_work_j: f64,
}

impl Energies {
    /// Exciter work − (kinetic + elastic + gravitational − initial) − dissipated: zero for an
    /// exact integration.
    pub fn residual_j(&self, initial_mechanical_j: f64) -> f64 {
        self.exciter_work_j
            - (self.kinetic_j + self.elastic_j + self.gravitational_j - initial_mechanical_j)
            - self.dissipated_j
    }
}

/// What the renderer needs of one instant: the flap angle and every element's bend and layer
/// state (both actuators, clamp to pin), in SI units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// Simulated time, s.
    pub time_s: f64,
    /// Input voltage, V.
    pub voltage_v: f64,
    /// Instantaneous excitation frequency, Hz (0 when off).
    pub frequency_hz: f64,
    /// Current cycle and number of cycles, while the burst runs.
    pub cycle: Option<(u32, u32)>,
    /// Flap angle φ, rad.
    pub flap_angle_rad: f64,
    /// Absolute bend angle of each element (free curvature + deformation), rad: [actuator][element].
    pub bends_rad: [Vec<f64>; 2],
    /// Active-layer extension x4 per element (0 for passive ones), m.
    pub extension_m: [Vec<f64>; 2],
    /// Exciter stroke x3 per element, m.
    pub stroke_m: [Vec<f64>; 2],
    /// Elastic moment of each element's passive layer, N·m.
    pub moment_n_m: [Vec<f64>; 2],
    /// Traction spring force per element k_l·(x4 − x3), N (0 for passive ones).
    pub traction_force_n: [Vec<f64>; 2],
}

/// State of one spring-damper coordinate at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct DofState {
    /// Absolute coordinate (bend angle rad or extension m).
    q: f64,
    /// Its rate.
    v: f64,
}

/// The simulation of one preset with one excitation.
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
    equilibrium_flap_angle_rad: f64,
    dofs: Vec<DofState>,
    recorder: Recorder,
    record_every: u64,
}

impl Simulation {
    /// Builds the world of a validated preset at its static equilibrium (0 V, gravity,
    /// counterweight) with the preset's excitation.
    pub fn new(preset: &Preset) -> Result<Self, SimError> {
        Self::with_options(preset, SimOptions::from_preset(preset))
    }

    /// As [`Simulation::new`] with explicit numerical options.
    pub fn with_options(preset: &Preset, options: SimOptions) -> Result<Self, SimError> {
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
            equilibrium_flap_angle_rad: 0.0,
            dofs: Vec::new(),
            recorder: Recorder::default(),
            record_every,
        };
        sim.configure_passive_springs()?;
        if relax {
            sim.relax_to_equilibrium()?;
        }
        sim.start();
        Ok(sim)
    }

    /// Zero time, ledgers and recorder at the current (equilibrium) state.
    fn start(&mut self) {
        self.time_s = 0.0;
        self.steps = 0;
        self.ledger = EnergyLedger::default();
        self.dofs = self.read_dofs();
        self.initial_gravitational_j = self.gravitational_energy_j();
        self.initial_mechanical_j = 0.0;
        let e = self.energies();
        self.initial_mechanical_j = e.kinetic_j + e.elastic_j + e.gravitational_j;
        self.equilibrium_flap_angle_rad = self.flap_angle_rad();
        self.recorder = Recorder::new(self.column_names());
        let row = self.sample_row();
        self.recorder.push(row);
    }

    /// Sets stiffness, rest and damping of every spring for the current options (the active
    /// ones are refreshed every step).
    fn configure_passive_springs(&mut self) -> Result<(), SimError> {
        for i in 0..self.mech.springs.len() {
            let s = self.mech.springs[i].clone();
            self.apply_spring(&s, 0.0, 0.0)?;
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
            ..self.drive.excitation().clone()
        });
        // The MFC's memory starts from the virgin state, raised to the held voltage.
        self.drive.reset();
        self.drive.commit(0.0);
        for i in 0..self.mech.springs.len() {
            let s = self.mech.springs[i].clone();
            let x3 = s
                .traction
                .map_or(0.0, |t| t.stroke_per_volt_m_per_v * voltage_v);
            self.apply_spring(&s, x3, 0.0)?;
        }
        self.relax_to_equilibrium()?;
        self.start();
        Ok(self.flap_angle_rad())
    }

    /// Runs with extra bearing damping and the springs as set until the mechanism is at rest.
    fn relax_to_equilibrium(&mut self) -> Result<(), SimError> {
        let inertia = self.layout.flap_mass.inertia_about(DVec2::ZERO);
        // Critical damping of the flap mode (its start value; 0.75 Hz if the modes fail).
        let f0 = super::modes::ModalAnalysis::at_voltage(&self.preset, 0.0)
            .map_or(0.75, |m| m.flap_mode().natural_frequency_hz);
        let omega = std::f64::consts::TAU * f0;
        let relax_damping = 2.0 * inertia * omega;
        let bearing = self.mech.bearing_damping;
        self.set_bearing_damping(relax_damping)?;
        let dt = self.options.time_step_s;
        let max_steps = (20.0 / dt) as usize;
        for i in 0..max_steps {
            self.mech.world.step();
            if i % 100 == 99 {
                let ke: f64 = self
                    .mech
                    .links
                    .iter()
                    .map(|l| self.mech.world.bodies[l.body].kinetic_energy())
                    .sum();
                if !ke.is_finite() {
                    return Err(SimError::Diverged {
                        time_s: i as f64 * dt,
                        reason: "non-finite state while finding the equilibrium".into(),
                    });
                }
                if i as f64 * dt > 1.0 && ke < 1e-18 {
                    break;
                }
            }
        }
        self.set_bearing_damping(bearing)?;
        let PhysicsWorld {
            multibody_joints, ..
        } = &mut self.mech.world;
        let handles: Vec<MultibodyJointHandle> = std::iter::once(self.mech.flap_joint)
            .chain(self.mech.springs.iter().map(|s| s.joint))
            .collect();
        for h in handles {
            if let Some((mb, _)) = multibody_joints.get_mut(h) {
                mb.generalized_velocity_mut().fill(0.0);
            }
        }
        Ok(())
    }

    fn set_bearing_damping(&mut self, c: f64) -> Result<(), SimError> {
        set_spring_damper(
            &mut self.mech.world,
            self.mech.flap_joint,
            super::rapier_util::Dof::Angular,
            0.0,
            0.0,
            c,
            0.0,
        )
        .ok_or_else(|| SimError::Internal("stale flap joint".into()))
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
        for s in self.mech.springs.iter().filter(|s| s.traction.is_some()) {
            integrator.drive(&mut self.mech.world, s, &self.drive, t)?;
        }
        self.mech.world.step();
        self.time_s = t + dt;
        self.steps += 1;
        let before = std::mem::take(&mut self.dofs);
        self.dofs = self.read_dofs();
        // The exciter's work over the step is evaluated from the drive's state at its start,
        // before the hysteresis commits the step's end.
        self.account_energy(&before, t, dt);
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

    fn account_energy(&mut self, before: &[DofState], t: f64, dt: f64) {
        let tm = t + 0.5 * dt;
        let (u_mid, du_mid) = self.drive.effective_and_rate(tm);
        let mut dissipation = 0.0;
        let mut power = 0.0;
        for ((s, b), a) in self.mech.springs.iter().zip(before).zip(&self.dofs) {
            let rate = (a.q - b.q) / dt;
            dissipation += s.passive_damping * rate * rate;
            if let Some(tr) = s.traction {
                let q_mid = 0.5 * (a.q + b.q);
                let x4 = tr.lever * (q_mid - s.rest);
                let x4_rate = tr.lever * rate;
                let x3 = tr.stroke_per_volt_m_per_v * u_mid;
                let x3_rate = tr.stroke_per_volt_m_per_v * du_mid;
                let slip = x4_rate - x3_rate;
                dissipation += tr.damping_n_s_per_m * slip * slip;
                let force_on_layer =
                    tr.stiffness_n_per_m * (x3 - x4) + tr.damping_n_s_per_m * (x3_rate - x4_rate);
                power += force_on_layer * x3_rate;
            }
        }
        let flap_rate = self.flap_rate_rad_s();
        dissipation += self.mech.bearing_damping * flap_rate * flap_rate;
        self.ledger.dissipated_j += dissipation * dt;
        self.ledger.exciter_work_j += power * dt;
    }

    fn check_divergence(&self) -> Result<(), SimError> {
        let phi = self.flap_angle_rad();
        let ke = self.kinetic_energy_j();
        let reason = if !phi.is_finite() || !ke.is_finite() {
            Some("non-finite state".to_string())
        } else if phi.abs() > std::f64::consts::FRAC_PI_2 {
            Some(format!("flap angle {:.0}°", phi.to_degrees()))
        } else if ke > 1.0 {
            Some(format!("kinetic energy {ke:.3e} J"))
        } else {
            None
        };
        match reason {
            Some(reason) => Err(SimError::Diverged {
                time_s: self.time_s,
                reason,
            }),
            None => Ok(()),
        }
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

    /// The input signal.
    pub fn excitation(&self) -> &Excitation {
        self.drive.excitation()
    }

    /// Replaces the input signal (takes effect from the next step).
    pub fn set_excitation(&mut self, excitation: Excitation) {
        self.drive.set_excitation(excitation);
    }

    /// Flap angle φ (relative rotation in B0, counter-clockwise = open), rad.
    pub fn flap_angle_rad(&self) -> f64 {
        joint_state(
            &self.mech.world,
            self.mech.flap_joint,
            super::rapier_util::Dof::Angular,
        )
        .map_or(f64::NAN, |(q, _)| q + self.mech.flap_angle_at_zero)
    }

    /// Flap angular rate, rad/s.
    pub fn flap_rate_rad_s(&self) -> f64 {
        joint_state(
            &self.mech.world,
            self.mech.flap_joint,
            super::rapier_util::Dof::Angular,
        )
        .map_or(f64::NAN, |(_, v)| v)
    }

    /// Flap angle of the static equilibrium the run started from, rad.
    pub fn equilibrium_flap_angle_rad(&self) -> f64 {
        self.equilibrium_flap_angle_rad
    }

    /// Every link with its current planar pose (origin, angle).
    pub fn link_poses(&self) -> Vec<(&Link, DVec2, f64)> {
        self.mech
            .links
            .iter()
            .map(|l| {
                let p = self.mech.world.bodies[l.body].position();
                let angle = p.rotation.to_scaled_axis().z;
                (l, DVec2::new(p.translation.x, p.translation.y), angle)
            })
            .collect()
    }

    /// World position of a body-local point.
    fn world_point(&self, body: RigidBodyHandle, local: DVec2) -> DVec2 {
        let p = self.mech.world.bodies[body]
            .position()
            .transform_point(Vector::new(local.x, local.y, 0.0));
        DVec2::new(p.x, p.y)
    }

    /// Largest gap in any loop closure (pin A, full-cell loops), m.
    pub fn max_closure_error_m(&self) -> f64 {
        self.mech
            .closures
            .iter()
            .map(|(b1, a1, b2, a2)| {
                self.world_point(*b1, *a1)
                    .distance(self.world_point(*b2, *a2))
            })
            .fold(0.0, f64::max)
    }

    /// World positions of the element joints of the condensed model (A0A, then AB), m; empty
    /// for the full-cell model.
    pub fn joint_positions(&self) -> Vec<Vec<DVec2>> {
        if self.options.fidelity != CellFidelity::Condensed {
            return Vec::new();
        }
        (0..2)
            .map(|a| self.link_poses().iter().filter(|(l, _, _)| matches!(l.kind, super::build::LinkKind::Condensed { actuator, .. } if actuator == a)).map(|(_, p, _)| *p).collect())
            .collect()
    }

    fn kinetic_energy_j(&self) -> f64 {
        self.mech
            .links
            .iter()
            .map(|l| self.mech.world.bodies[l.body].kinetic_energy())
            .sum()
    }

    fn gravitational_energy_j(&self) -> f64 {
        let g = self.layout.gravity_m_s2;
        self.mech
            .links
            .iter()
            .map(|l| {
                // From the link's own mass model: rapier's world COM is stale before the first step.
                let com = self.world_point(l.body, l.mass.com_m);
                g * l.mass.mass_kg * com.y
            })
            .sum()
    }

    /// Energies of the current state.
    pub fn energies(&self) -> Energies {
        let u = self.drive.effective_v(self.time_s);
        let elastic = self
            .mech
            .springs
            .iter()
            .zip(&self.dofs)
            .map(|(s, d)| {
                let dq = d.q - s.rest;
                let mut e = 0.5 * s.passive_stiffness * dq * dq;
                if let Some(tr) = s.traction {
                    let slip = tr.lever * dq - tr.stroke_per_volt_m_per_v * u;
                    e += 0.5 * tr.stiffness_n_per_m * slip * slip;
                }
                e
            })
            .sum();
        Energies {
            kinetic_j: self.kinetic_energy_j(),
            elastic_j: elastic,
            gravitational_j: self.gravitational_energy_j() - self.initial_gravitational_j,
            dissipated_j: self.ledger.dissipated_j,
            exciter_work_j: self.ledger.exciter_work_j,
        }
    }

    /// Mechanical energy at t = 0 (kinetic + elastic), J.
    pub fn initial_mechanical_energy_j(&self) -> f64 {
        self.initial_mechanical_j
    }

    /// The recorded time series.
    pub fn recorder(&self) -> &Recorder {
        &self.recorder
    }

    /// Number of degrees of freedom of the multibody model.
    pub fn degrees_of_freedom(&self) -> usize {
        self.mech.springs.len() + self.mech.free_joints.len() + 1
    }

    fn actuator_name(a: usize) -> &'static str {
        if a == 0 { "A0A" } else { "AB" }
    }

    fn column_names(&self) -> Vec<String> {
        let mut c: Vec<String> = [
            "t_s",
            "voltage_v",
            "x3_m",
            "x4_m",
            "flap_deg",
            "flap_rate_deg_s",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for s in self.mech.springs.iter().filter(|s| s.traction.is_some()) {
            let a = Self::actuator_name(s.actuator);
            c.push(format!("x3_{a}_e{}_m", s.element + 1));
            c.push(format!("x4_{a}_e{}_m", s.element + 1));
        }
        for a in 0..2 {
            for j in 0..self.derived.elements.len() {
                c.push(format!("bend_{}_e{}_deg", Self::actuator_name(a), j + 1));
            }
        }
        for e in [
            "kinetic_j",
            "elastic_j",
            "gravitational_j",
            "dissipated_j",
            "exciter_work_j",
            "energy_residual_j",
            "voltage_command_v",
            "x3_free_m",
        ] {
            c.push(e.to_string());
        }
        c
    }

    /// Extension x4 of each active layer (the traction spring's end), m, with its exciter x3.
    fn active_layers(&self) -> Vec<(f64, f64)> {
        let u = self.drive.effective_v(self.time_s);
        self.mech
            .springs
            .iter()
            .zip(&self.dofs)
            .filter_map(|(s, d)| {
                s.traction
                    .map(|tr| (tr.stroke_per_volt_m_per_v * u, tr.lever * (d.q - s.rest)))
            })
            .collect()
    }

    /// Bend of each element (deformation from the unstressed shape), rad: [actuator][element].
    pub fn element_bends_rad(&self) -> Vec<Vec<f64>> {
        let n = self.derived.elements.len();
        let mut out = vec![vec![0.0; n]; 2];
        for (s, d) in self.mech.springs.iter().zip(&self.dofs) {
            if s.dof == super::rapier_util::Dof::Angular {
                out[s.actuator][s.element] += d.q - s.rest;
            }
        }
        out
    }

    fn sample_row(&self) -> Vec<f64> {
        let layers = self.active_layers();
        let (x3, x4) = layers.first().copied().unwrap_or((0.0, 0.0));
        let mut row = vec![
            self.time_s,
            self.drive.reference_v(self.time_s),
            x3,
            x4,
            self.flap_angle_rad().to_degrees(),
            self.flap_rate_rad_s().to_degrees(),
        ];
        for (x3, x4) in &layers {
            row.push(*x3);
            row.push(*x4);
        }
        for bends in self.element_bends_rad() {
            row.extend(bends.iter().map(|b| b.to_degrees()));
        }
        let e = self.energies();
        row.extend([
            e.kinetic_j,
            e.elastic_j,
            e.gravitational_j,
            e.dissipated_j,
            e.exciter_work_j,
            e.residual_j(self.initial_mechanical_j),
            self.drive.command(self.time_s).0,
            self.free_stroke_m(),
        ]);
        row
    }

    /// Free stroke of one MFC (all its active cells together) at the current time, m: the
    /// hysteretic stroke when the preset has hysteresis, else d33·U·L/t_IDE.
    pub fn free_stroke_m(&self) -> f64 {
        let per_volt: f64 = self
            .derived
            .elements
            .iter()
            .map(|e| e.stroke_per_volt_m_per_v)
            .sum();
        per_volt * self.drive.effective_v(self.time_s)
    }

    /// The voltage applied to the MFCs now, V (the compensated command, or the signal itself).
    pub fn command_voltage_v(&self) -> f64 {
        self.drive.command(self.time_s).0
    }

    /// The MFC drive (signal, hysteresis, compensation).
    pub fn drive(&self) -> &PiezoDrive {
        &self.drive
    }

    /// The current state for drawing.
    pub fn snapshot(&self) -> Snapshot {
        let n = self.derived.elements.len();
        let u = self.drive.effective_v(self.time_s);
        let mut snap = Snapshot {
            time_s: self.time_s,
            voltage_v: self.drive.command(self.time_s).0,
            frequency_hz: self.drive.excitation().frequency_at_hz(self.time_s),
            cycle: self.drive.excitation().cycle_of(self.time_s),
            flap_angle_rad: self.flap_angle_rad(),
            bends_rad: [
                self.layout.frame_chain.rest_bends_rad(),
                self.layout.flap_chain.rest_bends_rad(),
            ],
            extension_m: [vec![0.0; n], vec![0.0; n]],
            stroke_m: [vec![0.0; n], vec![0.0; n]],
            moment_n_m: [vec![0.0; n], vec![0.0; n]],
            traction_force_n: [vec![0.0; n], vec![0.0; n]],
        };
        for (s, d) in self.mech.springs.iter().zip(&self.dofs) {
            let (a, e) = (s.actuator.min(1), s.element.min(n.saturating_sub(1)));
            let dq = d.q - s.rest;
            if s.dof == super::rapier_util::Dof::Angular {
                snap.bends_rad[a][e] += dq;
                snap.moment_n_m[a][e] = s.passive_stiffness * dq;
            }
            if let Some(tr) = s.traction {
                let x3 = tr.stroke_per_volt_m_per_v * u;
                let x4 = tr.lever * dq;
                snap.extension_m[a][e] = x4;
                snap.stroke_m[a][e] = x3;
                snap.traction_force_n[a][e] = tr.stiffness_n_per_m * (x4 - x3);
            }
        }
        snap
    }

    /// Restarts from the initial equilibrium (rebuilds the world).
    pub fn reset(&mut self) -> Result<(), SimError> {
        let excitation = self.drive.excitation().clone();
        let mut fresh = Self::with_options(&self.preset, self.options)?;
        fresh.drive.set_excitation(excitation);
        *self = fresh;
        Ok(())
    }

    /// The static equilibrium flap angle of this preset at a held voltage (condensed statics), rad.
    pub fn static_flap_angle_rad(preset: &Preset, voltage_v: f64) -> Result<f64, SimError> {
        Ok(Self::static_configuration(preset, voltage_v)?.flap_angle_rad)
    }

    /// The condensed statics configuration at a held voltage (for checks and drawing).
    pub fn static_configuration(
        preset: &Preset,
        voltage_v: f64,
    ) -> Result<Configuration, SimError> {
        let layout = Layout::new(preset);
        let d = Derived::new(preset);
        let zero = Statics::new(&layout, d.layer_offset_m, 0.0);
        let start = zero.solve(&zero.rest_configuration())?;
        Ok(Statics::new(&layout, d.layer_offset_m, voltage_v).solve(&start)?)
    }
}
