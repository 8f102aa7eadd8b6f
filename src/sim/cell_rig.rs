//! A single active cell with a known tip mass: the active layer's prismatic joint pulled by
//! k_l, d_l towards x3(t) — the 1-DOF problem of Eq. 7–13, built and driven exactly as the
//! mechanism's cells are, to validate the rapier integration against [`crate::analytic`].

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::build::{SpringDof, Traction};
use super::layout::PlanarMass;
use super::piezo_drive::PiezoDrive;
use super::rapier_util::{
    Dof, insert_dynamic, joint_state, planar_pose, plate_mass_properties, prismatic_x,
};
use super::simulation::{Integrator, SimError};
use crate::excitation::Excitation;

/// The rig: ground, prismatic joint, tip mass.
pub struct CellRig {
    world: PhysicsWorld,
    spring: SpringDof,
    integrator: Integrator,
    time_s: f64,
}

impl CellRig {
    /// A cell of traction stiffness `k` (N/m), damping `d` (N·s/m) and stroke per volt `g`
    /// (m/V) carrying `tip_mass_kg`, stepped by `integrator`.
    pub fn new(k: f64, d: f64, g: f64, tip_mass_kg: f64, integrator: Integrator) -> Option<Self> {
        let dt = integrator.dt_s;
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = dt;
        world.integration_parameters.num_solver_iterations = 1;
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let mass = PlanarMass::point(tip_mass_kg, DVec2::ZERO);
        let tip = insert_dynamic(
            &mut world,
            planar_pose(DVec2::ZERO, 0.0),
            plate_mass_properties(&mass, 0.01, 0.001),
        );
        let joint = world.insert_multibody_joint(ground, tip, prismatic_x(DVec2::ZERO))?;
        {
            let PhysicsWorld {
                multibody_joints,
                bodies,
                ..
            } = &mut world;
            let (mb, _) = multibody_joints.get_mut(joint)?;
            mb.forward_kinematics(bodies, true);
        }
        let spring = SpringDof {
            joint,
            dof: Dof::Linear,
            coord_at_zero: 0.0,
            rest: 0.0,
            passive_stiffness: 0.0,
            passive_damping: 0.0,
            traction: Some(Traction {
                stiffness_n_per_m: k,
                damping_n_s_per_m: d,
                lever: 1.0,
                stroke_per_volt_m_per_v: g,
            }),
            actuator: 0,
            element: 0,
            effective_inertia: tip_mass_kg,
        };
        Some(Self {
            world,
            spring,
            integrator,
            time_s: 0.0,
        })
    }

    /// One step under `input`.
    pub fn step(&mut self, input: &Excitation) -> Result<(), SimError> {
        self.integrator.drive(
            &mut self.world,
            &self.spring,
            &PiezoDrive::linear(input.clone()),
            self.time_s,
        )?;
        self.world.step();
        self.time_s += self.integrator.dt_s;
        Ok(())
    }

    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Extension x4 of the active layer, m.
    pub fn extension_m(&self) -> f64 {
        joint_state(&self.world, self.spring.joint, Dof::Linear).map_or(f64::NAN, |(q, _)| q)
    }
}
