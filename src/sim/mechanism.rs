//! The built mechanism: the rapier world with its links, spring-dampers and loop closures, as
//! both cell builders make it and the simulation drives and reads it.

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::layout::PlanarMass;
use super::rapier_util::Dof;
use crate::model::CellFidelity;

/// One of the two bending actuators of the four-bar.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Actuator {
    /// A0A, clamped to the frame.
    A0A,
    /// AB, clamped to the flap.
    AB,
}

impl Actuator {
    /// Both, in the order of the snapshots' arrays.
    pub const BOTH: [Actuator; 2] = [Actuator::A0A, Actuator::AB];

    /// Index into per-actuator arrays (0 = A0A, 1 = AB).
    pub fn index(self) -> usize {
        match self {
            Self::A0A => 0,
            Self::AB => 1,
        }
    }

    /// The name used in CSV columns and on screen.
    pub fn name(self) -> &'static str {
        match self {
            Self::A0A => "A0A",
            Self::AB => "AB",
        }
    }
}

/// A traction spring-damper (the active layer) acting on a joint coordinate through a lever:
/// its extension is x4 = lever·(q − q_rest) and it is pulled towards the exciter stroke x3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Traction {
    /// k_l, N/m.
    pub stiffness_n_per_m: f64,
    /// d_l, N·s/m.
    pub damping_n_s_per_m: f64,
    /// x4 per unit of joint coordinate: ±e for a condensed cell (m/rad), 1 for a prismatic joint.
    pub lever: f64,
    /// Exciter stroke per volt of this cell, m/V.
    pub stroke_per_volt_m_per_v: f64,
}

/// One spring-damper on a one-DoF joint, in the joint's absolute coordinate (bend angle, rad,
/// or extension, m). Generalized force:
/// −K_p·(q − r) − C_p·q̇ − lever·[k_l·(x4 − x3) + d_l·(ẋ4 − ẋ3)].
#[derive(Clone, Debug, PartialEq)]
pub struct SpringDof {
    /// The multibody joint.
    pub joint: MultibodyJointHandle,
    /// Angular or linear coordinate.
    pub dof: Dof,
    /// Absolute coordinate at rapier's joint coordinate 0 (the built configuration).
    pub coord_at_zero: f64,
    /// Unstressed value of the coordinate (free curvature share; 0 for an extension).
    pub rest: f64,
    /// Passive stiffness K_p (N·m/rad or N/m).
    pub passive_stiffness: f64,
    /// Passive damping C_p (N·m·s/rad or N·s/m).
    pub passive_damping: f64,
    /// The active layer acting on this coordinate, if any.
    pub traction: Option<Traction>,
    /// Which actuator (0 = A0A, 1 = AB) and element (0-based) it belongs to.
    pub actuator: Actuator,
    /// Element index within the actuator.
    pub element: usize,
    /// Apparent inertia of the coordinate with all others free (1/diag(M⁻¹)), kg·m² or kg;
    /// limits the damper centring (see `Integrator::centering`). 0 until measured.
    pub effective_inertia: f64,
    /// Whether the damper may be centred (`Integrator::centering`): not on a joint whose links
    /// carry modes of their own with an inertia far below the armature −γ·C·dt/2 the centring
    /// adds — the full cell's, where every link between two springs is a rocker of 0.4–3 g, an
    /// interface link of 1e-5 kg or an MFC half-layer (1e-8 of what the traction damper's
    /// centring would add). The armature gives such a mode a negative inertia: it rings at the
    /// step rate, decaying over C/(4·K) whatever the step, and the run does not converge (the
    /// default full cell's runs 1/8 and 1/16 ms apart by more than 1/4 and 1/8 ms were; uncentred
    /// they halve with the step). The condensed cells' joints carry the traction spring in
    /// parallel (C/(4·K) ≈ 6 ms), and their runs converge.
    pub centred: bool,
}

impl SpringDof {
    /// Total stiffness K = K_p + k_l·lever².
    pub fn stiffness(&self) -> f64 {
        self.passive_stiffness
            + self
                .traction
                .map_or(0.0, |t| t.stiffness_n_per_m * t.lever * t.lever)
    }

    /// Total damping C = C_p + d_l·lever².
    pub fn damping(&self) -> f64 {
        self.passive_damping
            + self
                .traction
                .map_or(0.0, |t| t.damping_n_s_per_m * t.lever * t.lever)
    }
}

/// A rigid link as the renderer and the energy bookkeeping need it.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The rapier body.
    pub body: RigidBodyHandle,
    /// What it is.
    pub kind: LinkKind,
    /// Length along its local x from its origin, m.
    pub length_m: f64,
    /// Its mass properties in its frame.
    pub mass: PlanarMass,
}

/// Kinds of links (for drawing).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    /// The flap plate with shaft and counterweight (origin at B0).
    Flap,
    /// A condensed actuator link: passive layer, with an MFC layer over `active` of its length.
    Condensed {
        /// Actuator index (0 = A0A, 1 = AB).
        actuator: Actuator,
        /// Element index of the joint at its origin.
        element: usize,
    },
    /// Passive rocker of a full cell.
    Rocker {
        /// Actuator index.
        actuator: Actuator,
        /// Element index.
        element: usize,
    },
    /// Interface link of a full cell.
    Interface {
        /// Actuator index.
        actuator: Actuator,
        /// Node index (end of element).
        element: usize,
    },
    /// One half of a full cell's MFC layer (the prismatic pair).
    ActiveLayer {
        /// Actuator index.
        actuator: Actuator,
        /// Element index.
        element: usize,
    },
}

/// The rapier world of a mechanism, cloneable: its sets (bodies, joints with their warm-start
/// impulses, islands) copied, its pipelines — workspaces that every step refills — made new, so
/// that a copy steps on bit for bit like the original (`tests/sim_snapshot.rs`).
pub struct World(pub PhysicsWorld);

impl std::ops::Deref for World {
    type Target = PhysicsWorld;
    fn deref(&self) -> &PhysicsWorld {
        &self.0
    }
}

impl std::ops::DerefMut for World {
    fn deref_mut(&mut self) -> &mut PhysicsWorld {
        &mut self.0
    }
}

impl Clone for World {
    fn clone(&self) -> Self {
        let w = &self.0;
        World(PhysicsWorld {
            gravity: w.gravity,
            integration_parameters: w.integration_parameters,
            physics_pipeline: PhysicsPipeline::new(),
            collision_pipeline: CollisionPipeline::new(),
            islands: w.islands.clone(),
            broad_phase: w.broad_phase.clone(),
            narrow_phase: w.narrow_phase.clone(),
            bodies: w.bodies.clone(),
            colliders: w.colliders.clone(),
            impulse_joints: w.impulse_joints.clone(),
            multibody_joints: w.multibody_joints.clone(),
            soft_bodies: w.soft_bodies.clone(),
            ccd_solver: CCDSolver::new(),
        })
    }
}

/// The built world and everything needed to drive and read it.
#[derive(Clone)]
pub struct Mechanism {
    /// The rapier world.
    pub world: World,
    /// Flap body (origin at B0, x along the flap).
    pub flap: RigidBodyHandle,
    /// Revolute joint B0.
    pub flap_joint: MultibodyJointHandle,
    /// Flap angle at joint coordinate 0, rad.
    pub flap_angle_at_zero: f64,
    /// Bearing damping, N·m·s/rad.
    pub bearing_damping: f64,
    /// All spring-dampers.
    pub springs: Vec<SpringDof>,
    /// Joints with neither spring nor damping (full cell: the active layer's pivots).
    pub free_joints: Vec<MultibodyJointHandle>,
    /// All links, for drawing and energies.
    pub links: Vec<Link>,
    /// Loop closures (pin A, and the full cell's per-cell loops): bodies and local anchors.
    pub closures: Vec<(RigidBodyHandle, DVec2, RigidBodyHandle, DVec2)>,
    /// The fidelity built.
    pub fidelity: CellFidelity,
}

/// Numerical settings of the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldSettings {
    /// Time step, s.
    pub dt_s: f64,
    /// PGS iterations per step for the loop closures.
    pub pgs_iterations: usize,
}
