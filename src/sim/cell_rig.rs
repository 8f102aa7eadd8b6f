//! A single condensed active element carrying a rotary inertia: the joint the mechanism is made
//! of (stiffness K = E_p·I/L + k_l·e², damping C = d_θ/2 + d_l·e², piezo moment
//! e·(k_l·x3 + d_l·ẋ3)), built and driven by the same [`Integrator`] the mechanism uses — with
//! no assumed inertia in the centring limit, as in the mechanism — so that its integration can
//! be checked against the exact 1-DOF solution of [`crate::analytic`].

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::error::SimError;
use super::integrator::Integrator;
use super::layout::PlanarMass;
use super::mechanism::{SpringDof, Traction};
use super::piezo_drive::PiezoDrive;
use super::rapier_util::{
    Dof, insert_dynamic, joint_state, planar_pose, plate_mass_properties, revolute_z,
};
use crate::analytic::Oscillator;
use crate::excitation::Excitation;
use crate::model::Element;

/// The rig: ground, one revolute joint with the element's spring-damper, a rotor.
pub struct CellRig {
    world: PhysicsWorld,
    spring: SpringDof,
    integrator: Integrator,
    inertia_kg_m2: f64,
    time_s: f64,
}

impl CellRig {
    /// The active element `el` (MFC at offset `layer_offset_m`, m) carrying a rotor of
    /// `inertia_kg_m2` about the joint, stepped by `integrator`.
    pub fn new(
        el: &Element,
        layer_offset_m: f64,
        inertia_kg_m2: f64,
        integrator: Integrator,
    ) -> Option<Self> {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = integrator.dt_s;
        world.integration_parameters.num_solver_iterations = 1;
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let rotor = PlanarMass {
            mass_kg: 1.0,
            com_m: DVec2::ZERO,
            inertia_kg_m2,
        };
        let body = insert_dynamic(
            &mut world,
            planar_pose(DVec2::ZERO, 0.0),
            plate_mass_properties(&rotor, 0.01, 0.001),
        );
        let joint = world.insert_multibody_joint(ground, body, revolute_z(DVec2::ZERO, 0.0))?;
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
            dof: Dof::Angular,
            coord_at_zero: 0.0,
            rest: 0.0,
            passive_stiffness: 0.5 * el.torsion_stiffness_n_m_per_rad,
            passive_damping: 0.5 * el.torsion_damping_n_m_s_per_rad,
            traction: Some(Traction {
                stiffness_n_per_m: el.traction_stiffness_n_per_m,
                damping_n_s_per_m: el.traction_damping_n_s_per_m,
                lever: layer_offset_m,
                stroke_per_volt_m_per_v: el.stroke_per_volt_m_per_v,
            }),
            actuator: super::mechanism::Actuator::A0A,
            element: 0,
            // As in the mechanism: no inertia assumed in the centring limit.
            effective_inertia: 0.0,
            centred: true,
        };
        let mut rig = Self {
            world,
            spring,
            integrator,
            inertia_kg_m2,
            time_s: 0.0,
        };
        rig.integrator
            .set(&mut rig.world, &rig.spring, 0.0, 0.0, 0.0)
            .ok()?;
        Some(rig)
    }

    /// The exact 1-DOF analogue: J·θ̈ + C·θ̇ + K·θ = e·(k_l·x3 + d_l·ẋ3), written for
    /// y = θ·K/(e·k_l) as ÿ + 2ζω0·ẏ + ω0²·y = ω0²·x3 + 2σζω0·ẋ3 with σ = d_l·K/(k_l·C).
    pub fn exact_oscillator(&self) -> Oscillator {
        let (k, c) = (self.spring.stiffness(), self.spring.damping());
        let t = self.spring.traction.unwrap_or(Traction {
            stiffness_n_per_m: 1.0,
            damping_n_s_per_m: 0.0,
            lever: 1.0,
            stroke_per_volt_m_per_v: 0.0,
        });
        Oscillator {
            omega0_rad_s: (k / self.inertia_kg_m2).sqrt(),
            damping_ratio: c / (2.0 * (k * self.inertia_kg_m2).sqrt()),
            forcing_damping_share: t.damping_n_s_per_m * k / (t.stiffness_n_per_m * c),
        }
    }

    /// Scale from the analogue's y (m of stroke) to the joint angle θ (rad): e·k_l/K.
    pub fn angle_per_stroke_rad_per_m(&self) -> f64 {
        self.spring.traction.map_or(0.0, |t| {
            t.lever * t.stiffness_n_per_m / self.spring.stiffness()
        })
    }

    /// The centring γ actually used on the joint (the global one, limited for stability).
    pub fn effective_centering(&self) -> f64 {
        self.integrator.centering(&self.spring)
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

    /// Joint angle θ, rad.
    pub fn angle_rad(&self) -> f64 {
        joint_state(&self.world, self.spring.joint, Dof::Angular).map_or(f64::NAN, |(q, _)| q)
    }
}
